#include "figure_scales.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace workcell::io {
namespace {

std::string Hex(double r, double g, double b) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", static_cast<int>(std::lround(r)),
                static_cast<int>(std::lround(g)), static_cast<int>(std::lround(b)));
  return buffer;
}

}  // namespace

std::array<double, 3> TrafficLightRgb(double t) {
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
  return t < 0.5 ? std::array<double, 3>{1.0, 2.0 * t, 0.0}
                 : std::array<double, 3>{2.0 - 2.0 * t, 1.0, 0.0};
}

std::string TrafficLightColour(double t) {
  // Pure yellow and green are too light on white: the SVG figures darken the scale by a fifth
  // (cell.glb keeps it full, lit by the viewer).
  const std::array<double, 3> c = TrafficLightRgb(t);
  return Hex(204 * c[0], 204 * c[1], 204 * c[2]);
}

std::string ViridisColour(double t) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0) * (kStops.size() - 1);
  const int k = std::min(static_cast<int>(t), static_cast<int>(kStops.size()) - 2);
  const double f = t - k;
  const auto mix = [&](int c) { return kStops[k][c] + f * (kStops[k + 1][c] - kStops[k][c]); };
  return Hex(mix(0), mix(1), mix(2));
}

double NiceStep(double span, double divisions, bool quarter) {
  const double raw = span / divisions;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0}) {
    if (m == 2.5 && !quarter) continue;
    if (m * magnitude >= raw) return m * magnitude;
  }
  return 10.0 * magnitude;
}

std::string Decimals(double value, int decimals) {
  // No "-0.00": what rounds to zero is written as zero.
  if (!(std::abs(value) >= 0.5 * std::pow(10.0, -decimals))) value = 0.0;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace workcell::io

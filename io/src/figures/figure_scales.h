#pragma once

#include <array>
#include <string>

namespace workcell::io {

/// The margin and index colour scale of the figures and of cell.glb: red at t = 0, yellow at
/// 0.5, green at 1 (t clamped to [0, 1]); components in [0, 1].
std::array<double, 3> TrafficLightRgb(double t);

/// TrafficLightRgb(t) as "#rrggbb".
std::string TrafficLightColour(double t);

/// A perceptually ordered colour map (viridis, 5 stops, linear in between), t clamped to [0, 1],
/// as "#rrggbb".
std::string ViridisColour(double t);

/// A tick step of 1, 2, 2.5 or 5 times a power of ten (1, 2 or 5 with `quarter` false) giving
/// about span / divisions ticks. span > 0.
double NiceStep(double span, double divisions = 8.0, bool quarter = true);

/// `value` with exactly `decimals` decimals ("0.50"): a legend's and an axis's numbers read
/// better aligned than FormatFixed's, which drops trailing zeros.
std::string Decimals(double value, int decimals);

}  // namespace workcell::io

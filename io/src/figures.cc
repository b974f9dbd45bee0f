#include "workcell/io/figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string_view>

#include "workcell/common/number_format.h"
#include "workcell/placement/check.h"
#include "workcell/placement/tessellation.h"

namespace workcell::io {
namespace {

constexpr double kPi = std::numbers::pi;

// Text for SVG (XML) content and attributes: the five markup characters as entities, control
// characters (not allowed in XML 1.0) dropped.
std::string XmlEscape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

// A perceptually ordered colour map (viridis, 5 stops, linear in between).
std::string MapColour(double t) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {{{68, 1, 84},
                                                                   {59, 82, 139},
                                                                   {33, 145, 140},
                                                                   {94, 201, 98},
                                                                   {253, 231, 37}}};
  t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const int k = std::min(static_cast<int>(t), static_cast<int>(kStops.size()) - 2);
  const double f = t - k;
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x",
                static_cast<int>(std::lround(kStops[k][0] + f * (kStops[k + 1][0] - kStops[k][0]))),
                static_cast<int>(std::lround(kStops[k][1] + f * (kStops[k + 1][1] - kStops[k][1]))),
                static_cast<int>(std::lround(kStops[k][2] + f * (kStops[k + 1][2] - kStops[k][2]))));
  return buffer;
}

double NiceStep(double span) {
  const double raw = span / 8.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= raw) return m * magnitude;
  }
  return 10.0 * magnitude;
}

}  // namespace

std::string HpaSvg(const hpa::HpaResult& result) {
  const hpa::PerformanceGrid& grid = result.grid;
  // Extent: every cell that holds a sample (the reachable plane), plus a margin.
  int i_max = 0, j_min = grid.n_z(), j_max = -1;
  for (int j = 0; j < grid.n_z(); ++j) {
    for (int i = 0; i < grid.n_r(); ++i) {
      if (grid.count(hpa::Half::kFront, i, j) + grid.count(hpa::Half::kBack, i, j) > 0) {
        i_max = std::max(i_max, i);
        j_min = std::min(j_min, j);
        j_max = std::max(j_max, j);
      }
    }
  }
  if (j_max < 0) {
    j_min = 0;
    j_max = grid.n_z() - 1;
  }
  const double cell = grid.cell();
  const double r_lo = 0.0, r_hi = (i_max + 1) * cell + 0.05;
  const double z_lo = grid.z0() + j_min * cell - 0.05, z_hi = grid.z0() + (j_max + 1) * cell + 0.05;
  const double plot_w = 620.0;
  const double scale = plot_w / (r_hi - r_lo);
  const double plot_h = (z_hi - z_lo) * scale;
  const double left = 70, top = 50, legend_w = 270;
  const double width = left + plot_w + legend_w, height = top + plot_h + 60;
  auto X = [&](double r) { return left + (r - r_lo) * scale; };
  auto Y = [&](double z) { return top + (z_hi - z) * scale; };
  auto num = [](double v) { return FormatFixed(v, 2); };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << num(left) << "\" y=\"24\" font-size=\"15\">High Performance Area: "
      << XmlEscape(result.robot) << " (" << ToString(result.options.index) << ", "
      << result.options.samples << " samples, cell " << FormatShortest(cell * 1000.0)
      << " mm)</text>\n";

  // Cells: grey where only samples below the lowest threshold fell, coloured by their largest
  // index value (relative to index_max) where it passes. Runs of equal colour share one rect.
  double h_low = result.index_max;
  for (const hpa::HpaProfile& p : result.profiles) h_low = std::min(h_low, p.h);
  const double w_max = result.index_max > 0.0 ? result.index_max : 1.0;
  svg << "<g shape-rendering=\"crispEdges\">\n";
  for (int j = j_min; j <= j_max; ++j) {
    std::string run_colour;
    int run_start = 0;
    for (int i = 0; i <= grid.n_r(); ++i) {
      std::string colour;
      if (i < grid.n_r() && grid.count(hpa::Half::kFront, i, j) + grid.count(hpa::Half::kBack, i, j) > 0) {
        const double w = grid.folded_max_index(i, j);
        colour = w > h_low ? MapColour(std::round(32.0 * w / w_max) / 32.0) : "#e4e4e4";
      }
      if (colour != run_colour) {
        if (!run_colour.empty()) {
          svg << "<rect x=\"" << num(X(run_start * cell)) << "\" y=\""
              << num(Y(grid.z0() + (j + 1) * cell)) << "\" width=\""
              << num((i - run_start) * cell * scale) << "\" height=\"" << num(cell * scale)
              << "\" fill=\"" << run_colour << "\"/>\n";
        }
        run_colour = colour;
        run_start = i;
      }
    }
  }
  svg << "</g>\n";

  // Boundaries, one colour per threshold: rough dashed, smoothed solid.
  static const std::array<const char*, 6> kLineColours = {"#d62728", "#ff7f0e", "#1f77b4",
                                                          "#e377c2", "#8c564b", "#17becf"};
  auto polyline = [&](const std::vector<Eigen::Vector2d>& pts, const char* colour, double w,
                      const char* dash) {
    if (pts.empty()) return;
    svg << "<polygon fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << num(w) << "\"";
    if (dash[0] != '\0') svg << " stroke-dasharray=\"" << dash << "\"";
    svg << " points=\"";
    for (const auto& p : pts) svg << num(X(p.x())) << "," << num(Y(p.y())) << " ";
    svg << "\"/>\n";
  };
  for (std::size_t k = 0; k < result.profiles.size(); ++k) {
    const char* colour = kLineColours[k % kLineColours.size()];
    for (const hpa::HpaLoop& loop : result.profiles[k].loops) {
      polyline(loop.rough, colour, 1.0, "4 3");
      polyline(loop.smoothed, colour, 2.2, "");
    }
  }

  // Axes with ticks in metres.
  svg << "<g stroke=\"black\" fill=\"none\">\n<rect x=\"" << num(left) << "\" y=\"" << num(top)
      << "\" width=\"" << num(plot_w) << "\" height=\"" << num(plot_h) << "\"/>\n</g>\n";
  const double step = NiceStep(std::max(r_hi - r_lo, z_hi - z_lo));
  for (double r = std::ceil(r_lo / step) * step; r <= r_hi + 1e-12; r += step) {
    svg << "<line x1=\"" << num(X(r)) << "\" y1=\"" << num(top + plot_h) << "\" x2=\""
        << num(X(r)) << "\" y2=\"" << num(top + plot_h + 5) << "\" stroke=\"black\"/>"
        << "<text x=\"" << num(X(r)) << "\" y=\"" << num(top + plot_h + 18)
        << "\" text-anchor=\"middle\">" << FormatFixed(r, 2) << "</text>\n";
  }
  for (double z = std::ceil(z_lo / step) * step; z <= z_hi + 1e-12; z += step) {
    svg << "<line x1=\"" << num(left - 5) << "\" y1=\"" << num(Y(z)) << "\" x2=\"" << num(left)
        << "\" y2=\"" << num(Y(z)) << "\" stroke=\"black\"/>"
        << "<text x=\"" << num(left - 8) << "\" y=\"" << num(Y(z) + 4)
        << "\" text-anchor=\"end\">" << FormatFixed(z, 2) << "</text>\n";
  }
  svg << "<text x=\"" << num(left + plot_w / 2) << "\" y=\"" << num(top + plot_h + 40)
      << "\" text-anchor=\"middle\">r: distance from the joint-1 axis [m]</text>\n";
  svg << "<text transform=\"translate(" << num(left - 48) << "," << num(top + plot_h / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">z: height along the joint-1 axis [m]</text>\n";

  // Legend: thresholds, line styles, colour bar.
  const double lx = left + plot_w + 20;
  double ly = top + 10;
  for (std::size_t k = 0; k < result.profiles.size(); ++k) {
    const hpa::HpaProfile& p = result.profiles[k];
    const char* colour = kLineColours[k % kLineColours.size()];
    svg << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 28)
        << "\" y2=\"" << num(ly) << "\" stroke=\"" << colour << "\" stroke-width=\"2.2\"/>"
        << "<text x=\"" << num(lx + 36) << "\" y=\"" << num(ly + 4) << "\">h = "
        << FormatShortest(p.threshold)
        << (result.options.threshold_mode == hpa::ThresholdMode::kRelative ? " w_max" : "")
        << (p.empty() ? " (empty)" : ", " + FormatFixed(p.area_m2, 3) + " m\u00b2") << "</text>\n";
    ly += 20;
  }
  svg << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 28)
      << "\" y2=\"" << num(ly) << "\" stroke=\"black\" stroke-width=\"2.2\"/><text x=\""
      << num(lx + 36) << "\" y=\"" << num(ly + 4) << "\">smoothed (Sec. 2.5)</text>\n";
  ly += 20;
  svg << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 28)
      << "\" y2=\"" << num(ly) << "\" stroke=\"black\" stroke-dasharray=\"4 3\"/><text x=\""
      << num(lx + 36) << "\" y=\"" << num(ly + 4) << "\">rough (Sec. 2.4)</text>\n";
  ly += 30;
  svg << "<text x=\"" << num(lx) << "\" y=\"" << num(ly) << "\">cell's largest index / w_max</text>\n";
  ly += 10;
  for (int k = 0; k <= 20; ++k) {
    svg << "<rect x=\"" << num(lx + k * 9) << "\" y=\"" << num(ly) << "\" width=\"9\" height=\"14\" "
        << "fill=\"" << MapColour(k / 20.0) << "\"/>";
  }
  svg << "\n<text x=\"" << num(lx) << "\" y=\"" << num(ly + 28) << "\">0</text><text x=\""
      << num(lx + 189) << "\" y=\"" << num(ly + 28) << "\" text-anchor=\"end\">1</text>\n";
  ly += 44;
  svg << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly) << "\" width=\"14\" height=\"14\" "
      << "fill=\"#e4e4e4\"/><text x=\"" << num(lx + 20) << "\" y=\"" << num(ly + 11)
      << "\">reached, below every threshold</text>\n";
  ly += 24;
  svg << "<text x=\"" << num(lx) << "\" y=\"" << num(ly + 8) << "\">w_max = "
      << FormatFixed(result.index_max, 4) << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

std::string CheckSvg(const placement::CheckResult& result, const placement::HpaRegion& region,
                     const std::vector<Outline>& outlines, const std::string& title) {
  auto num = [](double v) { return FormatFixed(v, 2); };
  // Extents of both views from the profiles and the points.
  double r_hi = region.max_r(), z_lo = 0.0, z_hi = 0.0;
  for (const placement::Loops* loops : {&region.front(), &region.back()}) {
    for (const auto& loop : *loops) {
      for (const auto& v : loop) {
        z_lo = std::min(z_lo, v.y());
        z_hi = std::max(z_hi, v.y());
      }
    }
  }
  for (const placement::CheckedPath& path : result.paths) {
    for (const placement::CheckedPoint& p : path.points) {
      r_hi = std::max(r_hi, p.r);
      z_lo = std::min(z_lo, p.z);
      z_hi = std::max(z_hi, p.z);
    }
  }
  for (const Outline& outline : outlines) {
    for (const auto& v : outline.xy_H) r_hi = std::max(r_hi, v.norm());
  }
  r_hi += 0.1;
  z_lo -= 0.1;
  z_hi += 0.1;
  const double panel = 420.0, top = 50.0, gap = 70.0, left = 60.0;
  const double side_scale = panel / std::max(r_hi, z_hi - z_lo);
  const double top_scale = panel / (2 * r_hi);
  const double width = left + 2 * panel + gap + 40, height = top + panel + 90;
  // Side view: (r, z) -> svg; top view: (x, y) of B -> svg, centred.
  auto SX = [&](double r) { return left + r * side_scale; };
  auto SY = [&](double z) { return top + (z_hi - z) * side_scale; };
  const double cx = left + panel + gap + panel / 2, cy = top + panel / 2;
  auto TX = [&](double x) { return cx + x * top_scale; };
  auto TY = [&](double y) { return cy - y * top_scale; };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << num(left) << "\" y=\"24\" font-size=\"15\">"
      << XmlEscape(title.empty() ? "Path check: " + result.scene : title) << " ("
      << result.points << " points, " << result.outside << " outside, worst margin "
      << FormatFixed(1000 * result.worst_margin, 1) << " mm)</text>\n";

  auto loops_path = [&](const placement::Loops& loops, const char* fill, const char* stroke) {
    for (const auto& loop : loops) {
      svg << "<polygon fill=\"" << fill << "\" stroke=\"" << stroke << "\" points=\"";
      for (const auto& v : loop) svg << num(SX(v.x())) << "," << num(SY(v.y())) << " ";
      svg << "\"/>\n";
    }
  };
  loops_path(region.front(), "#2ca02c33", "#2ca02c");
  loops_path(region.back(), "#1f77b433", "#1f77b4");

  // Top view: the reachable sectors as wedges out to the profiles' largest r.
  auto wedge = [&](const placement::AzimuthSector& sector, double radius, const char* fill) {
    if (sector.full()) {
      svg << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\""
          << num(radius * top_scale) << "\" fill=\"" << fill << "\"/>\n";
      return;
    }
    const double a = sector.begin(), b = sector.end();
    svg << "<path fill=\"" << fill << "\" d=\"M " << num(cx) << " " << num(cy) << " L "
        << num(TX(radius * std::cos(a))) << " " << num(TY(radius * std::sin(a))) << " A "
        << num(radius * top_scale) << " " << num(radius * top_scale) << " 0 "
        << (b - a > kPi ? 1 : 0) << " 0 " << num(TX(radius * std::cos(b))) << " "
        << num(TY(radius * std::sin(b))) << " Z\"/>\n";
  };
  wedge(region.front_sector(), placement::MaxR(region.front()), "#2ca02c33");
  wedge(region.back_sector(), placement::MaxR(region.back()), "#1f77b433");
  svg << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\"4\" fill=\"black\"/>\n";
  for (const Outline& outline : outlines) {
    svg << "<polygon fill=\"" << outline.colour << "\" fill-opacity=\"0.45\" stroke=\"#333\" "
        << "points=\"";
    for (const auto& v : outline.xy_H) svg << num(TX(v.x())) << "," << num(TY(v.y())) << " ";
    svg << "\"><title>" << XmlEscape(outline.name) << "</title></polygon>\n";
  }

  // Points in both views: inside green dots, outside red crosses.
  for (const placement::CheckedPath& path : result.paths) {
    for (const placement::CheckedPoint& p : path.points) {
      for (int view = 0; view < 2; ++view) {
        const double x = view == 0 ? SX(p.r) : TX(p.p_H.x());
        const double y = view == 0 ? SY(p.z) : TY(p.p_H.y());
        if (p.inside) {
          svg << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y)
              << "\" r=\"2.2\" fill=\"#1a7f1a\"/>\n";
        } else {
          svg << "<path stroke=\"#d62728\" stroke-width=\"1.6\" d=\"M " << num(x - 3) << " "
              << num(y - 3) << " L " << num(x + 3) << " " << num(y + 3) << " M " << num(x - 3)
              << " " << num(y + 3) << " L " << num(x + 3) << " " << num(y - 3) << "\"/>\n";
        }
      }
    }
  }

  // Frames, axes and labels.
  svg << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(panel)
      << "\" height=\"" << num(panel) << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<rect x=\"" << num(cx - panel / 2) << "\" y=\"" << num(top) << "\" width=\""
      << num(panel) << "\" height=\"" << num(panel) << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double r = 0.0; r <= r_hi; r += 0.5) {
    svg << "<text x=\"" << num(SX(r)) << "\" y=\"" << num(top + panel + 16)
        << "\" text-anchor=\"middle\">" << FormatFixed(r, 1) << "</text>\n";
  }
  for (double z = std::ceil(z_lo * 2) / 2; z <= z_hi; z += 0.5) {
    if (SY(z) > top + panel) continue;
    svg << "<text x=\"" << num(left - 6) << "\" y=\"" << num(SY(z) + 4)
        << "\" text-anchor=\"end\">" << FormatFixed(z, 1) << "</text>\n";
  }
  svg << "<text x=\"" << num(left + panel / 2) << "\" y=\"" << num(top + panel + 34)
      << "\" text-anchor=\"middle\">side view: r [m] (distance from joint 1), z [m] up</text>\n"
      << "<text x=\"" << num(cx) << "\" y=\"" << num(top + panel + 34)
      << "\" text-anchor=\"middle\">top view of the HPA frame: x right, y up (\u00b1"
      << FormatFixed(r_hi, 2) << " m)</text>\n";
  const double ly = top + panel + 58;
  svg << "<rect x=\"" << num(left) << "\" y=\"" << num(ly - 10) << "\" width=\"14\" height=\"12\" "
      << "fill=\"#2ca02c55\" stroke=\"#2ca02c\"/><text x=\"" << num(left + 20) << "\" y=\""
      << num(ly) << "\">front half-profile and the azimuths joint 1 turns it to</text>\n"
      << "<rect x=\"" << num(left) << "\" y=\"" << num(ly + 8) << "\" width=\"14\" height=\"12\" "
      << "fill=\"#1f77b455\" stroke=\"#1f77b4\"/><text x=\"" << num(left + 20) << "\" y=\""
      << num(ly + 18) << "\">back half-profile (reached over the base) and its azimuths</text>\n"
      << "<circle cx=\"" << num(cx - 150) << "\" cy=\"" << num(ly - 4)
      << "\" r=\"3\" fill=\"#1a7f1a\"/><text x=\"" << num(cx - 140) << "\" y=\"" << num(ly)
      << "\">inside</text>\n"
      << "<path stroke=\"#d62728\" stroke-width=\"1.6\" d=\"M " << num(cx - 153) << " "
      << num(ly + 11) << " L " << num(cx - 147) << " " << num(ly + 17) << " M " << num(cx - 153)
      << " " << num(ly + 17) << " L " << num(cx - 147) << " " << num(ly + 11)
      << "\"/><text x=\"" << num(cx - 140) << "\" y=\"" << num(ly + 18)
      << "\">outside (also: in the profile but in joint 1's dead sector)</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

std::string PlaceSvg(const placement::Scene& scene, const placement::PlacementResult& result, const placement::HpaRegion& region) {
  placement::Scene placed = scene;
  placed.X_WP = result.X_WP;
  placed.X_WB = result.X_WB;
  const Eigen::Isometry3d X_WH = placement::SceneHpaPose(placed);
  placement::CheckResult check = placement::CheckPaths(region, X_WH, result.X_WP, scene.paths, 0.005);
  check.scene = scene.path;
  std::vector<Outline> outlines;
  const Eigen::Isometry3d X_HW = X_WH.inverse();
  for (const placement::PlacedBody& body : placement::PlacedBodies(scene, result)) {
    std::vector<Eigen::Vector2d> xy;
    for (const Eigen::Vector3d& v : body.mesh_W.vertices) xy.push_back((X_HW * v).head<2>());
    outlines.push_back({body.name, placement::ConvexHull(xy), body.colour});
  }
  return CheckSvg(check, region, outlines,
                  std::string(result.feasible() ? "Placed" : "Best infeasible placement") + ": " +
                      scene.path);
}

}  // namespace workcell::io

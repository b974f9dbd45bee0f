#include "workcell/io/figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string_view>

#include "figure_scales.h"
#include "svg_writer.h"
#include "workcell/common/number_format.h"

namespace workcell::io {
namespace {

// 5000000 as "5,000,000".
std::string Thousands(std::int64_t n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return (n < 0 ? "-" : "") + out;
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
  const double left = 70, top = 66, legend_w = result.process ? 360 : 295;
  const double width = left + plot_w + legend_w, height = top + plot_h + 60;
  auto X = [&](double r) { return left + (r - r_lo) * scale; };
  auto Y = [&](double z) { return top + (z_hi - z) * scale; };

  SvgWriter svg({{"width", width},
                 {"height", height},
                 {"viewBox", SvgNumbers({0, 0, width, height})},
                 {"font-family", "sans-serif"},
                 {"font-size", 12}});
  svg.Element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}}).Newline();
  // The title on two lines, the robot's name (shortened past what the width holds) and the
  // settings, so that a long name does not run off the picture.
  const std::size_t max_name = static_cast<std::size_t>((width - left) / 8.5) - 24;
  std::string name = result.robot;
  if (name.size() > max_name) name = name.substr(0, max_name - 3) + "...";
  svg.Text({{"x", left}, {"y", 24}, {"font-size", 15}}, "High Performance Area: " + name)
      .Newline();
  svg.Text({{"x", left}, {"y", 44}, {"font-size", 12}},
           std::string(ToString(result.options.index)) + " index, " +
               Thousands(result.options.samples) + " samples, " +
               FormatShortest(cell * 1000.0) + " mm cells, " + std::to_string(result.options.lists) +
               " lists")
      .Newline();

  // Cells: grey where only samples below the lowest threshold fell, coloured by their largest
  // index value (relative to index_max) where it passes. Runs of equal colour share one rect.
  double h_low = result.index_max;
  for (const hpa::HpaProfile& p : result.profiles) h_low = std::min(h_low, p.h);
  const double w_max = result.index_max > 0.0 ? result.index_max : 1.0;
  const bool process_cells = result.process && result.process->grid.n_r() > 0;
  const hpa::PerformanceGrid& colour_grid = process_cells ? result.process->grid : grid;
  svg.BeginGroup({{"shape-rendering", "crispEdges"}}).Newline();
  for (int j = j_min; j <= j_max; ++j) {
    std::string run_colour;
    int run_start = 0;
    for (int i = 0; i <= grid.n_r(); ++i) {
      std::string colour;
      if (i < grid.n_r() && grid.count(hpa::Half::kFront, i, j) + grid.count(hpa::Half::kBack, i, j) > 0) {
        // With a process HPA, its cells' largest index (what the orientation leaves).
        const double w = colour_grid.folded_max_index(i, j);
        colour = w > h_low ? ViridisColour(std::round(32.0 * w / w_max) / 32.0) : "#e4e4e4";
      }
      if (colour != run_colour) {
        if (!run_colour.empty()) {
          // A third of a pixel over into the next row and run: crisp edges round each rect on
          // its own, which left a white hairline where two rounded the other way.
          svg.Element("rect", {{"x", X(run_start * cell)},
                               {"y", Y(grid.z0() + (j + 1) * cell)},
                               {"width", (i - run_start) * cell * scale + 0.35},
                               {"height", cell * scale + 0.35},
                               {"fill", run_colour}})
              .Newline();
        }
        run_colour = colour;
        run_start = i;
      }
    }
  }
  svg.End().Newline();

  // Boundaries, one colour per threshold: rough dashed, smoothed solid.
  static const std::array<const char*, 6> kLineColours = {"#d62728", "#ff7f0e", "#1f77b4",
                                                          "#e377c2", "#8c564b", "#17becf"};
  auto polyline = [&](const std::vector<Eigen::Vector2d>& pts, const char* colour, double w,
                      const char* dash) {
    if (pts.empty()) return;
    std::vector<Eigen::Vector2d> xy;
    for (const auto& p : pts) xy.emplace_back(X(p.x()), Y(p.y()));
    SvgAttributes attributes = {{"fill", "none"}, {"stroke", colour}, {"stroke-width", w}};
    if (dash[0] != '\0') attributes.emplace_back("stroke-dasharray", dash);
    attributes.emplace_back("points", SvgPoints(xy));
    svg.Element("polygon", attributes).Newline();
  };
  // With a process HPA: each threshold's process profile solid over the unconditioned one dashed
  // (the rough boundaries left out), so the reader sees what the orientation costs.
  const hpa::ProcessHpa* process = result.process ? &*result.process : nullptr;
  for (std::size_t k = 0; k < result.profiles.size(); ++k) {
    const char* colour = kLineColours[k % kLineColours.size()];
    for (const hpa::HpaLoop& loop : result.profiles[k].loops) {
      if (process != nullptr) {
        polyline(loop.smoothed, colour, 1.6, "7 4");
        continue;
      }
      // The rough boundary thin and dotted under the smoothed one, thick and solid.
      polyline(loop.rough, colour, 0.9, "1.5 2.5");
      polyline(loop.smoothed, colour, 2.6, "");
    }
    if (process == nullptr) continue;
    for (const hpa::HpaLoop& loop : process->profiles[k].loops) {
      polyline(loop.smoothed, "white", 5.0, "");
      polyline(loop.smoothed, colour, 2.6, "");
    }
  }

  // Axes with ticks in metres.
  svg.BeginGroup({{"stroke", "black"}, {"fill", "none"}}).Newline();
  svg.Element("rect", {{"x", left}, {"y", top}, {"width", plot_w}, {"height", plot_h}}).Newline();
  svg.End().Newline();
  // Ticks every 0.25 m for an arm of 1 to 3 m reach.
  const double step = NiceStep(std::max(r_hi - r_lo, z_hi - z_lo), 12.0);
  for (double r = std::ceil(r_lo / step) * step; r <= r_hi + 1e-12; r += step) {
    svg.Element("line", {{"x1", X(r)},
                         {"y1", top + plot_h},
                         {"x2", X(r)},
                         {"y2", top + plot_h + 5},
                         {"stroke", "black"}});
    svg.Text({{"x", X(r)}, {"y", top + plot_h + 18}, {"text-anchor", "middle"}}, Decimals(r, 2))
        .Newline();
  }
  for (double z = std::ceil(z_lo / step) * step; z <= z_hi + 1e-12; z += step) {
    svg.Element("line",
                {{"x1", left - 5}, {"y1", Y(z)}, {"x2", left}, {"y2", Y(z)}, {"stroke", "black"}});
    svg.Text({{"x", left - 8}, {"y", Y(z) + 4}, {"text-anchor", "end"}},
             Decimals(std::abs(z) < 1e-12 ? 0.0 : z, 2))
        .Newline();
  }
  svg.Text({{"x", left + plot_w / 2}, {"y", top + plot_h + 40}, {"text-anchor", "middle"}},
           "r: distance from the joint-1 axis [m]")
      .Newline();
  svg.Text({{"transform", "translate(" + SvgNumber(left - 48) + "," +
                              SvgNumber(top + plot_h / 2) + ") rotate(-90)"},
            {"text-anchor", "middle"}},
           result.X_BH.matrix() == Eigen::Matrix4d::Identity()
               ? "z: height along the joint-1 axis, 0 at the base frame B [m]"
               : "z: height along the joint-1 axis, 0 at the HPA frame H (X_BH) [m]")
      .Newline();

  // Legend: thresholds, line styles, colour bar; each entry a sample and its label on one line.
  const double lx = left + plot_w + 20;
  double ly = top + 10;
  auto legend_line = [&](const char* colour, const SvgAttribute& style) {
    svg.Element("line",
                {{"x1", lx}, {"y1", ly}, {"x2", lx + 28}, {"y2", ly}, {"stroke", colour}, style});
  };
  const auto area = [](const hpa::HpaProfile& p) {
    return p.empty() ? std::string("empty") : Decimals(p.area_m2, 3) + " m\u00b2";
  };
  for (std::size_t k = 0; k < result.profiles.size(); ++k) {
    const hpa::HpaProfile& p = result.profiles[k];
    legend_line(kLineColours[k % kLineColours.size()], {"stroke-width", 2.2});
    std::string label = "h = " + FormatShortest(p.threshold) +
                        (result.options.threshold_mode == hpa::ThresholdMode::kRelative ? " w_max" : "");
    if (process == nullptr) {
      label += p.empty() ? " (empty)" : ", " + area(p);
    } else {
      const hpa::HpaProfile& q = process->profiles[k];
      label += ": " + area(q) + " of " + area(p);
      if (!p.empty()) label += " (" + FormatFixed(100.0 * q.area_m2 / p.area_m2, 0) + " %)";
    }
    svg.Text({{"x", lx + 36}, {"y", ly + 4}}, label).Newline();
    ly += 20;
  }
  if (process == nullptr) {
    legend_line("black", {"stroke-width", 2.2});
    svg.Text({{"x", lx + 36}, {"y", ly + 4}}, "boundary, smoothed").Newline();
    ly += 20;
    svg.Element("line", {{"x1", lx}, {"y1", ly}, {"x2", lx + 28}, {"y2", ly}, {"stroke", "black"},
                         {"stroke-width", 0.9}, {"stroke-dasharray", "1.5 2.5"}});
    svg.Text({{"x", lx + 36}, {"y", ly + 4}}, "boundary through the cell centres").Newline();
  } else {
    const double tilt = process->cone.tilt * 180.0 / std::numbers::pi;
    legend_line("black", {"stroke-width", 2.6});
    svg.Text({{"x", lx + 36}, {"y", ly + 4}},
             std::string("tool axis ") + (process->cone.axis_H.z() < 0 ? "down" : "up") +
                 (tilt > 0 ? ", within " + FormatShortest(tilt) + "\u00b0" : ", exactly"))
        .Newline();
    ly += 20;
    legend_line("black", {"stroke-dasharray", "7 4"});
    svg.Text({{"x", lx + 36}, {"y", ly + 4}}, "any tool orientation").Newline();
  }
  ly += 30;
  svg.Text({{"x", lx}, {"y", ly}}, process_cells ? "cell's largest index, tool in the cone / w_max"
                                                 : "cell's largest index / w_max")
      .Newline();
  ly += 10;
  for (int k = 0; k <= 20; ++k) {
    svg.Element("rect", {{"x", lx + k * 9}, {"y", ly}, {"width", 9}, {"height", 14},
                         {"fill", ViridisColour(k / 20.0)}});
  }
  svg.Newline();
  svg.Text({{"x", lx}, {"y", ly + 28}}, "0");
  svg.Text({{"x", lx + 189}, {"y", ly + 28}, {"text-anchor", "end"}}, "1").Newline();
  ly += 44;
  svg.Element("rect", {{"x", lx}, {"y", ly}, {"width", 14}, {"height", 14}, {"fill", "#e4e4e4"}});
  svg.Text({{"x", lx + 20}, {"y", ly + 11}}, "reached, below every threshold").Newline();
  ly += 24;
  svg.Text({{"x", lx}, {"y", ly + 8}}, "w_max = " + FormatFixed(result.index_max, 4)).Newline();
  return svg.Finish();
}

}  // namespace workcell::io

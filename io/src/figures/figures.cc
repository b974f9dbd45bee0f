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

// hpa.svg's plot of the (r, z) plane: every cell that holds a sample (rows j_min to j_max,
// columns to i_max) and 0.05 m about it, 620 units wide at equal scale.
struct HpaPlot {
  int i_max = 0, j_min = 0, j_max = -1;
  double r_lo = 0.0, r_hi = 0.0, z_lo = 0.0, z_hi = 0.0;
  double left = 70, top = 66, plot_w = 620.0, plot_h = 0.0, scale = 1.0;
  double X(double r) const { return left + (r - r_lo) * scale; }
  double Y(double z) const { return top + (z_hi - z) * scale; }
};

HpaPlot PlotOf(const hpa::PerformanceGrid& grid) {
  HpaPlot plot;
  plot.j_min = grid.n_z();
  for (int j = 0; j < grid.n_z(); ++j) {
    for (int i = 0; i < grid.n_r(); ++i) {
      if (grid.count(hpa::Half::kFront, i, j) + grid.count(hpa::Half::kBack, i, j) > 0) {
        plot.i_max = std::max(plot.i_max, i);
        plot.j_min = std::min(plot.j_min, j);
        plot.j_max = std::max(plot.j_max, j);
      }
    }
  }
  if (plot.j_max < 0) {
    plot.j_min = 0;
    plot.j_max = grid.n_z() - 1;
  }
  const double cell = grid.cell();
  plot.r_hi = (plot.i_max + 1) * cell + 0.05;
  plot.z_lo = grid.z0() + plot.j_min * cell - 0.05;
  plot.z_hi = grid.z0() + (plot.j_max + 1) * cell + 0.05;
  plot.scale = plot.plot_w / (plot.r_hi - plot.r_lo);
  plot.plot_h = (plot.z_hi - plot.z_lo) * plot.scale;
  return plot;
}

// Cells: grey where only samples below the lowest threshold fell, coloured by their largest
// index value (relative to index_max) where it passes; with a process HPA, its cells' largest
// index (what the orientation leaves). Runs of equal colour share one rect.
void HpaCells(const hpa::HpaResult& result, const HpaPlot& plot, SvgWriter* svg) {
  const hpa::PerformanceGrid& grid = result.grid;
  const double cell = grid.cell();
  double h_low = result.index_max;
  for (const hpa::HpaProfile& p : result.profiles) h_low = std::min(h_low, p.h);
  const double w_max = result.index_max > 0.0 ? result.index_max : 1.0;
  const bool process_cells = result.process && result.process->grid.n_r() > 0;
  const hpa::PerformanceGrid& colour_grid = process_cells ? result.process->grid : grid;
  svg->BeginGroup({{"shape-rendering", "crispEdges"}}).Newline();
  for (int j = plot.j_min; j <= plot.j_max; ++j) {
    std::string run_colour;
    int run_start = 0;
    for (int i = 0; i <= grid.n_r(); ++i) {
      std::string colour;
      if (i < grid.n_r() &&
          grid.count(hpa::Half::kFront, i, j) + grid.count(hpa::Half::kBack, i, j) > 0) {
        const double w = colour_grid.folded_max_index(i, j);
        colour = w > h_low ? ViridisColour(std::round(32.0 * w / w_max) / 32.0) : "#e4e4e4";
      }
      if (colour == run_colour) continue;
      if (!run_colour.empty()) {
        // A third of a pixel over into the next row and run: crisp edges round each rect on
        // its own, which left a white hairline where two rounded the other way.
        svg->Element("rect", {{"x", plot.X(run_start * cell)},
                              {"y", plot.Y(grid.z0() + (j + 1) * cell)},
                              {"width", (i - run_start) * cell * plot.scale + 0.35},
                              {"height", cell * plot.scale + 0.35},
                              {"fill", run_colour}})
            .Newline();
      }
      run_colour = colour;
      run_start = i;
    }
  }
  svg->End().Newline();
}

// One colour per threshold.
constexpr std::array<const char*, 6> kLineColours = {"#d62728", "#ff7f0e", "#1f77b4",
                                                     "#e377c2", "#8c564b", "#17becf"};

// Boundaries: rough thin and dotted under the smoothed, thick and solid; with a process HPA,
// each threshold's process profile solid over the unconditioned one dashed (the rough
// boundaries left out), so the reader sees what the orientation costs.
void HpaBoundaries(const hpa::HpaResult& result, const HpaPlot& plot, SvgWriter* svg) {
  auto polyline = [&](const std::vector<Eigen::Vector2d>& pts, const char* colour, double w,
                      const char* dash) {
    if (pts.empty()) return;
    std::vector<Eigen::Vector2d> xy;
    for (const auto& p : pts) xy.emplace_back(plot.X(p.x()), plot.Y(p.y()));
    SvgAttributes attributes = {{"fill", "none"}, {"stroke", colour}, {"stroke-width", w}};
    if (dash[0] != '\0') attributes.emplace_back("stroke-dasharray", dash);
    attributes.emplace_back("points", SvgPoints(xy));
    svg->Element("polygon", attributes).Newline();
  };
  const hpa::ProcessHpa* process = result.process ? &*result.process : nullptr;
  for (std::size_t k = 0; k < result.profiles.size(); ++k) {
    const char* colour = kLineColours[k % kLineColours.size()];
    for (const hpa::HpaLoop& loop : result.profiles[k].loops) {
      if (process != nullptr) {
        polyline(loop.smoothed, colour, 1.6, "7 4");
        continue;
      }
      polyline(loop.rough, colour, 0.9, "1.5 2.5");
      polyline(loop.smoothed, colour, 2.6, "");
    }
    if (process == nullptr) continue;
    for (const hpa::HpaLoop& loop : process->profiles[k].loops) {
      polyline(loop.smoothed, "white", 5.0, "");
      polyline(loop.smoothed, colour, 2.6, "");
    }
  }
}

// The frame, ticks in metres (every 0.25 m for an arm of 1 to 3 m reach) and the axis titles.
void HpaAxes(const hpa::HpaResult& result, const HpaPlot& plot, SvgWriter* svg) {
  const double left = plot.left, top = plot.top, plot_w = plot.plot_w, plot_h = plot.plot_h;
  svg->BeginGroup({{"stroke", "black"}, {"fill", "none"}}).Newline();
  svg->Element("rect", {{"x", left}, {"y", top}, {"width", plot_w}, {"height", plot_h}}).Newline();
  svg->End().Newline();
  const double step = NiceStep(std::max(plot.r_hi - plot.r_lo, plot.z_hi - plot.z_lo), 12.0);
  for (double r = std::ceil(plot.r_lo / step) * step; r <= plot.r_hi + 1e-12; r += step) {
    svg->Element("line", {{"x1", plot.X(r)},
                          {"y1", top + plot_h},
                          {"x2", plot.X(r)},
                          {"y2", top + plot_h + 5},
                          {"stroke", "black"}});
    svg->Text({{"x", plot.X(r)}, {"y", top + plot_h + 18}, {"text-anchor", "middle"}},
              Decimals(r, 2))
        .Newline();
  }
  for (double z = std::ceil(plot.z_lo / step) * step; z <= plot.z_hi + 1e-12; z += step) {
    svg->Element("line", {{"x1", left - 5},
                          {"y1", plot.Y(z)},
                          {"x2", left},
                          {"y2", plot.Y(z)},
                          {"stroke", "black"}});
    svg->Text({{"x", left - 8}, {"y", plot.Y(z) + 4}, {"text-anchor", "end"}},
              Decimals(std::abs(z) < 1e-12 ? 0.0 : z, 2))
        .Newline();
  }
  svg->Text({{"x", left + plot_w / 2}, {"y", top + plot_h + 40}, {"text-anchor", "middle"}},
            "r: distance from the joint-1 axis [m]")
      .Newline();
  svg->Text({{"transform", "translate(" + SvgNumber(left - 48) + "," + SvgNumber(top + plot_h / 2) +
                               ") rotate(-90)"},
             {"text-anchor", "middle"}},
            result.X_BH.matrix() == Eigen::Matrix4d::Identity()
                ? "z: height along the joint-1 axis, 0 at the base frame B [m]"
                : "z: height along the joint-1 axis, 0 at the HPA frame H (X_BH) [m]")
      .Newline();
}

// The legend right of the plot: thresholds, line styles, the colour bar; each entry a sample and
// its label on one line.
void HpaLegend(const hpa::HpaResult& result, const HpaPlot& plot, SvgWriter* svg) {
  const hpa::ProcessHpa* process = result.process ? &*result.process : nullptr;
  const bool process_cells = process != nullptr && process->grid.n_r() > 0;
  const double lx = plot.left + plot.plot_w + 20;
  double ly = plot.top + 10;
  auto legend_line = [&](const char* colour, const SvgAttribute& style) {
    svg->Element("line",
                 {{"x1", lx}, {"y1", ly}, {"x2", lx + 28}, {"y2", ly}, {"stroke", colour}, style});
  };
  const auto area = [](const hpa::HpaProfile& p) {
    return p.empty() ? std::string("empty") : Decimals(p.area_m2, 3) + " m\u00b2";
  };
  for (std::size_t k = 0; k < result.profiles.size(); ++k) {
    const hpa::HpaProfile& p = result.profiles[k];
    legend_line(kLineColours[k % kLineColours.size()], {"stroke-width", 2.2});
    std::string label =
        "h = " + FormatShortest(p.threshold) +
        (result.options.threshold_mode == hpa::ThresholdMode::kRelative ? " w_max" : "");
    if (process == nullptr) {
      label += p.empty() ? " (empty)" : ", " + area(p);
    } else {
      const hpa::HpaProfile& q = process->profiles[k];
      label += ": " + area(q) + " of " + area(p);
      if (!p.empty()) label += " (" + FormatFixed(100.0 * q.area_m2 / p.area_m2, 0) + " %)";
    }
    svg->Text({{"x", lx + 36}, {"y", ly + 4}}, label).Newline();
    ly += 20;
  }
  if (process == nullptr) {
    legend_line("black", {"stroke-width", 2.2});
    svg->Text({{"x", lx + 36}, {"y", ly + 4}}, "boundary, smoothed").Newline();
    ly += 20;
    svg->Element("line", {{"x1", lx},
                          {"y1", ly},
                          {"x2", lx + 28},
                          {"y2", ly},
                          {"stroke", "black"},
                          {"stroke-width", 0.9},
                          {"stroke-dasharray", "1.5 2.5"}});
    svg->Text({{"x", lx + 36}, {"y", ly + 4}}, "boundary through the cell centres").Newline();
  } else {
    const double tilt = process->cone.tilt * 180.0 / std::numbers::pi;
    legend_line("black", {"stroke-width", 2.6});
    svg->Text({{"x", lx + 36}, {"y", ly + 4}},
              std::string("tool axis ") + (process->cone.axis_H.z() < 0 ? "down" : "up") +
                  (tilt > 0 ? ", within " + FormatShortest(tilt) + "\u00b0" : ", exactly"))
        .Newline();
    ly += 20;
    legend_line("black", {"stroke-dasharray", "7 4"});
    svg->Text({{"x", lx + 36}, {"y", ly + 4}}, "any tool orientation").Newline();
  }
  ly += 30;
  svg->Text({{"x", lx}, {"y", ly}}, process_cells ? "cell's largest index, tool in the cone / w_max"
                                                  : "cell's largest index / w_max")
      .Newline();
  ly += 10;
  for (int k = 0; k <= 20; ++k) {
    svg->Element("rect", {{"x", lx + k * 9},
                          {"y", ly},
                          {"width", 9},
                          {"height", 14},
                          {"fill", ViridisColour(k / 20.0)}});
  }
  svg->Newline();
  svg->Text({{"x", lx}, {"y", ly + 28}}, "0");
  svg->Text({{"x", lx + 189}, {"y", ly + 28}, {"text-anchor", "end"}}, "1").Newline();
  ly += 44;
  svg->Element("rect", {{"x", lx}, {"y", ly}, {"width", 14}, {"height", 14}, {"fill", "#e4e4e4"}});
  svg->Text({{"x", lx + 20}, {"y", ly + 11}}, "reached, below every threshold").Newline();
  ly += 24;
  svg->Text({{"x", lx}, {"y", ly + 8}}, "w_max = " + FormatFixed(result.index_max, 4)).Newline();
}

}  // namespace

std::string HpaSvg(const hpa::HpaResult& result) {
  const HpaPlot plot = PlotOf(result.grid);
  const double legend_w = result.process ? 360 : 295;
  const double width = plot.left + plot.plot_w + legend_w, height = plot.top + plot.plot_h + 60;
  SvgWriter svg({{"width", width},
                 {"height", height},
                 {"viewBox", SvgNumbers({0, 0, width, height})},
                 {"font-family", "sans-serif"},
                 {"font-size", 12}});
  svg.Element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}}).Newline();
  // The title on two lines, the robot's name (shortened past what the width holds) and the
  // settings, so that a long name does not run off the picture.
  const std::size_t max_name = static_cast<std::size_t>((width - plot.left) / 8.5) - 24;
  std::string name = result.robot;
  if (name.size() > max_name) name = name.substr(0, max_name - 3) + "...";
  svg.Text({{"x", plot.left}, {"y", 24}, {"font-size", 15}}, "High Performance Area: " + name)
      .Newline();
  svg.Text({{"x", plot.left}, {"y", 44}, {"font-size", 12}},
           std::string(ToString(result.options.index)) + " index, " +
               Thousands(result.options.samples) + " samples, " +
               FormatShortest(result.grid.cell() * 1000.0) + " mm cells, " +
               std::to_string(result.options.lists) + " lists")
      .Newline();
  HpaCells(result, plot, &svg);
  HpaBoundaries(result, plot, &svg);
  HpaAxes(result, plot, &svg);
  HpaLegend(result, plot, &svg);
  return svg.Finish();
}

}  // namespace workcell::io

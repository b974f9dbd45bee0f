#include "workcell/hpa/hpa_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "workcell/io/input_error.h"
#include "workcell/io/output_files.h"
#include "workcell/hpa/json_writer.h"
#include "workcell/hpa/pose.h"

namespace workcell::hpa {
namespace {

// Coordinates are written to the micrometre: far below any cell size, and stable bytes.
constexpr int kLengthDecimals = 6;
// Angles of the HPA frame's pose, in degrees.
constexpr int kAngleDecimals = 9;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

void WritePoints(JsonWriter* json, const std::vector<Eigen::Vector2d>& points) {
  json->BeginArray();
  for (const Eigen::Vector2d& p : points) json->NumberRow({p.x(), p.y()}, kLengthDecimals);
  json->EndArray();
}

// status, loops, lists_used, rough, smoothed and, for a split region, other_loops: the largest
// loop in rough/smoothed, the others (parts separated by rows without cells) after it.
// `with_area` adds the loops' total smoothed area first (the profile itself writes its own).
void WriteLoops(JsonWriter* json, const std::vector<HpaLoop>& loops, bool with_area) {
  static const HpaLoop kNone;
  const HpaLoop& main = loops.empty() ? kNone : loops.front();
  if (with_area) {
    double area = 0.0;
    for (const HpaLoop& loop : loops) area += loop.area_m2;
    json->Key("area_m2").Fixed(area, 9);
  }
  json->Key("status").String(loops.empty() ? "empty" : "ok");
  json->Key("loops").Integer(static_cast<long long>(loops.size()));
  json->Key("lists_used").Integer(main.lists);
  json->Key("rough");
  WritePoints(json, main.rough);
  json->Key("smoothed");
  WritePoints(json, main.smoothed);
  if (loops.size() > 1) {
    json->Key("other_loops").BeginArray();
    for (std::size_t k = 1; k < loops.size(); ++k) {
      json->BeginObject();
      json->Key("area_m2").Fixed(loops[k].area_m2, 9);
      json->Key("rough");
      WritePoints(json, loops[k].rough);
      json->Key("smoothed");
      WritePoints(json, loops[k].smoothed);
      json->EndObject();
    }
    json->EndArray();
  }
}

}  // namespace

std::string ThresholdLabel(double threshold) { return FormatShortest(threshold); }

std::string HpaJson(const HpaResult& result) {
  const HpaOptions& o = result.options;
  JsonWriter json;
  json.BeginObject();
  json.Key("robot").String(result.robot);
  json.Key("index").String(ToString(o.index));
  json.Key("threshold_mode").String(ToString(o.threshold_mode));
  json.Key("index_max").Number(result.index_max);
  json.Key("samples").Integer(o.samples);
  json.Key("seed").Integer(static_cast<long long>(o.seed));
  json.Key("cell").Number(o.cell);
  json.Key("lists").Integer(o.lists);
  json.Key("fit").String(ToString(o.fit));
  json.Key("kernel").String(ToString(o.kernel));
  if (result.X_BH.matrix() != Eigen::Matrix4d::Identity()) {
    // The (r, z) plane is the HPA frame H's, not B's: say where H is (absent when H = B).
    const Eigen::Vector3d xyz = result.X_BH.translation();
    Eigen::Vector3d rpy = RpyFromRotation(result.X_BH.linear()) * kDegPerRad;
    // Angles in (-180, 180]: a half turn reads 180 whatever the sign of a zero in the matrix.
    for (int e = 0; e < 3; ++e) {
      if (rpy[e] <= -180.0 + 1e-9) rpy[e] += 360.0;
    }
    json.Key("X_BH").BeginObject();
    json.Key("xyz").NumberRow({xyz.x(), xyz.y(), xyz.z()}, kLengthDecimals + 3);
    json.Key("rpy").NumberRow({rpy.x(), rpy.y(), rpy.z()}, kAngleDecimals);
    json.EndObject();
  }
  if (result.joint1_sense < 0) {
    // Joint 1 turns about -z: the profiles reach the azimuths [-q1_max, -q1_min].
    json.Key("joint1_sense").Integer(-1);
  }
  json.Key("profiles").BeginArray();
  for (const HpaProfile& profile : result.profiles) {
    json.BeginObject();
    json.Key("threshold").Number(profile.threshold);
    json.Key("h").Number(profile.h);
    json.Key("points").Integer(profile.points);
    json.Key("cells").Integer(profile.cells);
    json.Key("area_m2").Fixed(profile.area_m2, 9);
    WriteLoops(&json, profile.loops, false);
    json.Key("front").BeginObject();
    WriteLoops(&json, profile.front, true);
    json.EndObject();
    json.Key("back").BeginObject();
    WriteLoops(&json, profile.back, true);
    json.EndObject();
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.str();
}

std::string BoundaryCsv(const HpaProfile& profile) {
  std::string out = "loop,kind,index,r,z\n";
  for (std::size_t l = 0; l < profile.loops.size(); ++l) {
    const HpaLoop& loop = profile.loops[l];
    for (int kind = 0; kind < 2; ++kind) {
      const auto& points = kind == 0 ? loop.rough : loop.smoothed;
      for (std::size_t k = 0; k < points.size(); ++k) {
        out += std::to_string(l) + (kind == 0 ? ",rough," : ",smoothed,") + std::to_string(k) +
               "," + FormatFixed(points[k].x(), kLengthDecimals) + "," +
               FormatFixed(points[k].y(), kLengthDecimals) + "\n";
      }
    }
  }
  return out;
}

namespace {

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

std::string HpaSvg(const HpaResult& result) {
  const PerformanceGrid& grid = result.grid;
  // Extent: every cell that holds a sample (the reachable plane), plus a margin.
  int i_max = 0, j_min = grid.n_z(), j_max = -1;
  for (int j = 0; j < grid.n_z(); ++j) {
    for (int i = 0; i < grid.n_r(); ++i) {
      if (grid.count(Half::kFront, i, j) + grid.count(Half::kBack, i, j) > 0) {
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
      << JsonEscape(result.robot) << " (" << ToString(result.options.index) << ", "
      << result.options.samples << " samples, cell " << FormatShortest(cell * 1000.0)
      << " mm)</text>\n";

  // Cells: grey where only samples below the lowest threshold fell, coloured by their largest
  // index value (relative to index_max) where it passes. Runs of equal colour share one rect.
  double h_low = result.index_max;
  for (const HpaProfile& p : result.profiles) h_low = std::min(h_low, p.h);
  const double w_max = result.index_max > 0.0 ? result.index_max : 1.0;
  svg << "<g shape-rendering=\"crispEdges\">\n";
  for (int j = j_min; j <= j_max; ++j) {
    std::string run_colour;
    int run_start = 0;
    for (int i = 0; i <= grid.n_r(); ++i) {
      std::string colour;
      if (i < grid.n_r() && grid.count(Half::kFront, i, j) + grid.count(Half::kBack, i, j) > 0) {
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
    for (const HpaLoop& loop : result.profiles[k].loops) {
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
    const HpaProfile& p = result.profiles[k];
    const char* colour = kLineColours[k % kLineColours.size()];
    svg << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 28)
        << "\" y2=\"" << num(ly) << "\" stroke=\"" << colour << "\" stroke-width=\"2.2\"/>"
        << "<text x=\"" << num(lx + 36) << "\" y=\"" << num(ly + 4) << "\">h = "
        << FormatShortest(p.threshold)
        << (result.options.threshold_mode == ThresholdMode::kRelative ? " w_max" : "")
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

void WriteHpaOutputs(const HpaResult& result, const std::string& dir) {
  const std::filesystem::path out = io::PrepareOutputDir(dir);
  io::WriteTextFile(out / "hpa.json", HpaJson(result));
  io::WriteTextFile(out / "hpa.svg", HpaSvg(result));
  for (const HpaProfile& profile : result.profiles) {
    io::WriteTextFile(out / ("boundary_h" + ThresholdLabel(profile.threshold) + ".csv"),
              BoundaryCsv(profile));
  }
}

}  // namespace workcell::hpa

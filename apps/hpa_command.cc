#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli.h"
#include "commands.h"
#include "model_options.h"
#include "progress_bar.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/hpa_outputs.h"
#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/io/model_file.h"

namespace workcell::cli {
namespace {

const std::vector<OptionSpec> kSpecs = WithModelOptions({
    {"threshold", "h1,h2,..", "thresholds h of Eq. 6 (default 0.5); fractions of index_max"},
    {"threshold-mode", "MODE", "relative (default: h is a fraction of index_max) | absolute"},
    {"samples", "N", "Monte Carlo joint samples, Eq. 4 (default 2000000)"},
    {"cell", "M", "grid cell side in metres, Eq. 9 (default 0.01)"},
    {"lists", "N", "point lists N_l of the smoothing, Section 2.5 (default 100)"},
    {"seed", "S", "seed of the counter-based generator (default 1)"},
    {"index", "NAME", "yoshikawa (default) | inverse_condition | min_singular"},
    {"fit", "NAME", "line fit of the smoothing: tls (default, orthogonal) | ols (Eq. 15)"},
    {"kernel", "NAME", "sampling kernel: fast (default, SIMD) | reference (plain, one at a time)"},
    {"threads", "N", "worker threads (default 0: one per core); the result is the same"},
    {"out", "DIR", "output directory (default .): hpa.json, hpa.svg, boundary_h<h>.csv"},
    {"quiet", "", "no progress bar"},
});

}  // namespace

int RunHpa(const std::vector<std::string>& args) {
  if (WantsHelp(args)) {
    std::cout << Usage(
        "workcell hpa MODEL [--threshold 0.5,0.6,0.7] [--samples N] [--cell 0.01] [--lists 100]\n"
        "                          [--seed S] [--index yoshikawa] [--threads N] [--out DIR]\n"
        "                          [--base LINK] [--tip LINK] [--package-path DIR]",
        "Computes the High Performance Area of a 6R robot as in 'A Methodology to Determine the\n"
        "High Performance Area of 6R Industrial Robot': Monte Carlo joint samples with q1 = 0,\n"
        "a performance-index filter, the (r, z) grid, row-sweep boundary and least-squares\n"
        "smoothing. Several thresholds share one sampling pass. MODEL is a robot model file\n"
        "(models/*.yaml, a DH table) or a URDF (.urdf: the chain from --base to --tip). (r, z)\n"
        "are cylindrical coordinates about joint 1's axis; when that axis is not the base\n"
        "frame's +z (a URDF's joint 1 turning about -z, say), hpa.json gives the frame used as\n"
        "X_BH.",
        kSpecs);
    return 0;
  }
  const Arguments a("hpa", kSpecs, args);
  const std::string& input = a.OnlyPositional("MODEL");
  hpa::HpaOptions options;
  options.thresholds = a.GetDoubleList("threshold", options.thresholds);
  if (const auto mode = a.get("threshold-mode")) {
    const auto parsed = hpa::ThresholdModeFromString(*mode);
    if (!parsed) {
      throw InputError("workcell hpa: --threshold-mode: expected relative or absolute, found '" +
                       *mode + "'");
    }
    options.threshold_mode = *parsed;
  }
  options.samples = a.GetInt("samples", options.samples, 1);
  options.cell = a.GetDouble("cell", options.cell);
  options.lists = static_cast<int>(a.GetInt("lists", options.lists, 1));
  options.seed = static_cast<std::uint64_t>(a.GetInt("seed", 1, 0));
  options.threads = static_cast<int>(a.GetInt("threads", 0, 0));
  if (const auto index = a.get("index")) {
    const auto parsed = robot::PerformanceIndexFromString(*index);
    if (!parsed) {
      throw InputError("workcell hpa: --index: expected yoshikawa, inverse_condition or "
                       "min_singular, found '" + *index + "'");
    }
    options.index = *parsed;
  }
  if (const auto fit = a.get("fit")) {
    const auto parsed = hpa::LineFitFromString(*fit);
    if (!parsed) throw InputError("workcell hpa: --fit: expected tls or ols, found '" + *fit + "'");
    options.fit = *parsed;
  }
  if (const auto kernel = a.get("kernel")) {
    const auto parsed = hpa::SamplingKernelFromString(*kernel);
    if (!parsed) {
      throw InputError("workcell hpa: --kernel: expected fast or reference, found '" + *kernel +
                       "'");
    }
    options.kernel = *parsed;
  }
  std::string error;
  if (!options.IsValid(&error)) throw InputError("workcell hpa: --" + error);
  const std::string out = a.get("out").value_or(".");

  const robot::RobotModel model =
      io::LoadRobotModel(input, ModelLoadOptionsFrom(a, "hpa"));
  ProgressBar bar("sampling", !a.has("quiet"));
  const auto start = std::chrono::steady_clock::now();
  const hpa::HpaResult result = hpa::ComputeHpa(
      model, options, [&](std::int64_t done, std::int64_t total) { bar(done, total); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::WriteHpaOutputs(result, out);

  std::fprintf(stderr, "%s: %lld samples in %.3f s on %d threads (%s kernel), index_max %s\n",
               model.name.c_str(), static_cast<long long>(options.samples), seconds,
               result.options.threads, std::string(ToString(result.options.kernel)).c_str(),
               FormatShortest(result.index_max).c_str());
  std::printf("%-10s %-12s %8s %10s %6s  %s\n", "threshold", "h", "cells", "area_m2", "loops",
              "status");
  for (const hpa::HpaProfile& p : result.profiles) {
    std::printf("%-10s %-12s %8d %10.4f %6zu  %s\n", FormatShortest(p.threshold).c_str(),
                FormatFixed(p.h, 6).c_str(), p.cells, p.area_m2, p.loops.size(),
                p.empty() ? "empty" : "ok");
    if (p.empty()) {
      std::fprintf(stderr,
                   "threshold %s: no sample has an index above h = %s: the profile is empty "
                   "(lower the threshold)\n",
                   FormatShortest(p.threshold).c_str(), FormatShortest(p.h).c_str());
    } else if (p.loops.size() > 1) {
      std::fprintf(stderr,
                   "threshold %s: rows without cells split the region into %zu loops (largest "
                   "in 'rough'/'smoothed', the rest in 'other_loops')\n",
                   FormatShortest(p.threshold).c_str(), p.loops.size());
    }
  }
  std::printf("wrote %s/hpa.json, %s/hpa.svg and %zu boundary CSV file(s)\n", out.c_str(),
              out.c_str(), result.profiles.size());
  return 0;
}

}  // namespace workcell::cli

#include "workcell/cell/cell.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/check.h"
#include "workcell/placement/execution.h"
#include "workcell/robot/inverse_kinematics.h"
#include "workcell/robot/pose.h"

namespace workcell::cell {
namespace {

// The scene file's bound on lengths (io/scene_file.cc): within a kilometre.
constexpr double kMaxExtent = 1000.0;
// The capability map place computes beside a scene's HPA (SceneProfiles).
constexpr int kPlacementMapBins = 16;
constexpr double kPlacementMapCell = 0.04;

// " --tool X,Y,Z,ROLL,PITCH,YAW" (m, deg) of the scene's robot.tool for `workcell hpa`, or "".
std::string ToolFlag(const placement::Scene& scene) {
  if (!scene.tool.given) return "";
  constexpr double kDeg = std::numbers::pi / 180.0;
  const Eigen::Vector3d xyz = scene.robot.X_FT.translation();
  const Eigen::Vector3d rpy = robot::RpyFromRotation(scene.robot.X_FT.linear()) / kDeg;
  // Ten significant digits: the scene's own numbers (30 deg, not 29.999999999999996), well within
  // the chain record's rounding.
  std::string flag = " --tool ";
  for (int k = 0; k < 6; ++k) {
    char number[32];
    std::snprintf(number, sizeof(number), "%.10g", k < 3 ? xyz[k] : rpy[k - 3]);
    flag += (k > 0 ? "," : "") + std::string(number);
  }
  return flag;
}

// The scene's HPA profile set: read from its hpa.file, or computed with its settings. Computing
// takes about 0.1 s for 2,000,000 samples, so nothing is cached.
placement::HpaProfileSet SceneProfiles(const placement::Scene& scene,
                                       const hpa::ProgressCallback& progress,
                                       std::string* coverage_warning, bool with_placement) {
  if (!scene.hpa.file.empty()) {
    // Matched by kinematics and tool, not by name: a DH table and a URDF of one robot (named
    // differently) share an HPA; a renamed copy of another robot does not.
    const hpa::HpaResult saved = io::ReadHpaJson(scene.hpa.file);
    const hpa::ChainRecord robot = hpa::RecordChain(scene.robot);
    if (saved.chain.hash != robot.hash) {
      const std::vector<std::string> differences = hpa::ChainDifferences(robot, saved.chain);
      // Equal within twice the rounding but hashed apart: a value on a rounding boundary.
      if (!differences.empty()) {
        std::string what;  // one line, the differences joined
        for (const std::string& d : differences) what += (what.empty() ? " " : "; ") + d;
        throw InputError(scene.path + ": hpa.file: " + scene.hpa.file + " was computed for " +
                         "another chain or tool ('" + saved.robot + "', chain " +
                         saved.chain.hash + "; the scene's robot '" + scene.robot.name +
                         "' is " + robot.hash + "); here = the scene's robot, there = the " +
                         "file:" + what + "; compute the HPA for this robot (workcell hpa " +
                         scene.model_path + ToolFlag(scene) + ")");
      }
    }
    return io::ReadHpaProfile(saved, scene.hpa.file, scene.hpa.threshold);
  }
  hpa::HpaOptions options = scene.hpa.options;
  if (with_placement && placement::HasOrientation(scene)) {
    // The search's orientation preference: a capability map from the same samples. Coarse
    // (40 mm cells, 256 bins), so that a scene's 2,000,000 samples fill it: measured against
    // inverse kinematics as the search asks it (centres in the cone; docs/benchmarks.md) it agrees on 90.8
    // to 95.7 % of random points and axes and misses what inverse kinematics reaches on 1.3 to
    // 3.6 % of them, which is why the search ranks by it rather than requiring it.
    options.map_bins = kPlacementMapBins;
    options.map_cell = kPlacementMapCell;
  }
  const hpa::HpaResult result = hpa::ComputeHpa(scene.robot, options, progress);
  // As `workcell hpa` warns: the scene's sample count may be too low for its cell size.
  if (const hpa::HpaProfile* profile = hpa::FindProfile(result, scene.hpa.threshold)) {
    *coverage_warning = hpa::CoverageWarning(result, *profile);
  }
  return placement::ProfileSetFromResult(result, scene.hpa.threshold);
}

// Command-line overrides put into the scene, checked as the scene file's keys are; the settings
// used, with where they came from.
io::RunSettings ApplyOverrides(const CellOverrides& o, bool with_placement,
                               placement::Scene* scene) {
  placement::SceneHpa& hpa = scene->hpa;
  const bool saved = !hpa.file.empty();
  auto not_applicable = [&](const char* flag) {
    throw InputError(std::string(flag) + ": applies to an HPA computed from the scene's hpa: " +
                     "settings, but " + scene->path + " reads its HPA from hpa.file " + hpa.file +
                     " (drop " + flag + ", or hpa.file from the scene)");
  };
  if (saved && o.samples) not_applicable("--samples");
  if (saved && o.cell) not_applicable("--cell");
  if (saved && o.hpa_seed) not_applicable(o.hpa_seed_flag.c_str());
  if (saved && o.process_hpa) not_applicable("--process-hpa");
  if (o.process_hpa) {
    if (hpa.options.tool_cone) {
      throw InputError("--process-hpa: " + scene->path +
                       " gives hpa.tool_axis already: drop it, or --process-hpa");
    }
    try {
      hpa.options.tool_cone = placement::ProcessCone(*scene);
    } catch (const InputError& e) {
      throw InputError(std::string("--process-hpa: ") + e.what());
    }
  }
  auto length = [](const char* flag, double v) {
    if (!(std::abs(v) <= kMaxExtent)) {
      throw InputError(std::string(flag) + ": expected a length within " +
                       FormatNumber(kMaxExtent) + " m, found " + FormatNumber(v) + " m");
    }
    return v;
  };

  if (o.threshold) hpa.threshold = *o.threshold;
  if (o.samples) hpa.options.samples = *o.samples;
  if (o.cell) hpa.options.cell = length("--cell", *o.cell);
  if (o.hpa_seed) hpa.options.seed = static_cast<std::uint64_t>(*o.hpa_seed);
  placement::PlacementSettings& p = scene->placement;
  if (o.margin) p.margin = length("--margin", *o.margin);
  if (o.clearance) {
    p.clearance = length("--clearance", *o.clearance);
    if (p.clearance < 0.0) {
      throw InputError("--clearance: expected a length >= 0, found " + FormatNumber(p.clearance) +
                       " m");
    }
  }
  if (o.place_seed) p.seed = static_cast<std::uint64_t>(*o.place_seed);
  if (!saved) {
    hpa.options.thresholds = {hpa.threshold};
    // The scene's own values passed this check when it was read: a failure is an override's.
    try {
      hpa.options.RequireValid();
    } catch (const InputError& e) {
      throw InputError(WithFlagName(e, {"threshold", "samples", "cell"}));
    }
  }

  io::RunSettings settings;
  auto add = [&](std::string key, auto value, bool given, const char* flag, bool is_length) {
    io::RunSetting s;
    s.key = std::move(key);
    s.value = value;
    s.is_length = is_length;
    s.from_command_line = given;
    s.flag = flag;
    settings.push_back(std::move(s));
  };
  if (saved) add("hpa.file", hpa.file, false, "", false);
  add("hpa.threshold", hpa.threshold, o.threshold.has_value(), "--threshold", false);
  if (!saved) {
    add("hpa.samples", hpa.options.samples, o.samples.has_value(), "--samples", false);
    add("hpa.cell", hpa.options.cell, o.cell.has_value(), "--cell", true);
    add("hpa.seed", static_cast<std::int64_t>(hpa.options.seed), o.hpa_seed.has_value(),
        o.hpa_seed_flag.c_str(), false);
    if (const std::optional<hpa::ToolCone>& cone = hpa.options.tool_cone) {
      // The region is the process HPA of this cone.
      add("hpa.tool_axis", FormatNumber(cone->axis_H.x()) + "," + FormatNumber(cone->axis_H.y()) +
                               "," + FormatNumber(cone->axis_H.z()),
          o.process_hpa, "--process-hpa", false);
      add("hpa.tilt_deg", cone->tilt * 180.0 / std::numbers::pi, o.process_hpa, "--process-hpa",
          false);
      add("hpa.cone_sampling", std::string(hpa::ToString(hpa.options.cone_sampling)), false, "",
          false);
    }
  }
  // The inverse kinematics' class of the chain, which decides its solver (closed forms, or the
  // numerical one).
  const auto ik = std::make_unique<robot::IkData>(scene->robot);
  add("robot.ik", std::string(robot::ToString(ik->chain_class)), false, "", false);
  if (with_placement) {
    add("placement.margin", p.margin, o.margin.has_value(), "--margin", true);
    add("placement.clearance", p.clearance, o.clearance.has_value(), "--clearance", true);
    add("placement.seed", static_cast<std::int64_t>(p.seed), o.place_seed.has_value(), "--seed",
        false);
  }
  return settings;
}

}  // namespace

std::string DescribeSettings(const io::RunSettings& settings) {
  std::string text;
  for (const io::RunSetting& s : settings) {
    std::string value;
    if (const double* v = std::get_if<double>(&s.value)) {
      value = FormatNumber(*v) + (s.is_length ? " m" : "");
    } else if (const std::int64_t* n = std::get_if<std::int64_t>(&s.value)) {
      value = std::to_string(*n);
    } else {
      value = std::get<std::string>(s.value);
    }
    text += (text.empty() ? "" : ", ") + s.key + " " + value +
            (s.from_command_line ? " (" + s.flag + ")" : "");
  }
  return text;
}

namespace {

// A length flag larger than the robot's reach (robot::IkData::reach, the TCP's farthest from
// joint 1's origin) was most likely meant in millimetres: said, not refused (a clearance that
// large is a valid, if odd, request).
std::vector<std::string> LengthWarnings(const CellOverrides& o, const robot::RobotModel& robot) {
  const double reach = robot::IkData(robot).reach;
  std::vector<std::string> warnings;
  const std::pair<const char*, std::optional<double>> lengths[] = {
      {"--margin", o.margin}, {"--clearance", o.clearance}};
  for (const auto& [flag, value] : lengths) {
    if (value && std::abs(*value) > reach) {
      warnings.push_back(std::string(flag) + " " + FormatNumber(*value) +
                         " m is larger than the robot's reach " + FormatFixed(reach, 2) +
                         " m: lengths are in metres");
    }
  }
  return warnings;
}

}  // namespace

std::string WithFlagName(const InputError& error, const std::vector<std::string>& keys) {
  if (std::find(keys.begin(), keys.end(), error.key()) == keys.end()) return error.what();
  std::string flag = error.key();  // a key's underscores are the flag's dashes (--tool-axis)
  for (char& c : flag) c = c == '_' ? '-' : c;
  return "--" + flag + ": " + error.detail();
}

Cell LoadCell(const std::string& scene_path, const CellOverrides& overrides, bool with_placement,
              const SamplingProgress& sampling) {
  placement::Scene scene = io::LoadScene(scene_path);
  io::RunSettings settings = ApplyOverrides(overrides, with_placement, &scene);
  std::string coverage_warning;
  placement::HpaProfileSet profiles = [&] {
    try {
      return SceneProfiles(
          scene, sampling ? sampling(scene.hpa.options.samples) : hpa::ProgressCallback(),
          &coverage_warning, with_placement);
    } catch (const InputError& e) {
      // hpa::ComputeHpa names its option (InputError::key, "cell"): the flag when the value
      // came from the command line, else the scene key.
      const std::string what = e.what();
      // The saved HPA holds no profile of the threshold asked for.
      if (!scene.hpa.file.empty() && overrides.threshold) throw InputError("--threshold: " + what);
      for (const io::RunSetting& s : settings) {
        if (e.key().empty() || s.key != "hpa." + e.key()) continue;
        throw InputError(s.from_command_line ? s.flag + ": " + e.detail()
                                             : scene.path + ": hpa." + what);
      }
      throw;
    }
  }();
  if (with_placement) {
    placement::PlacementSettings& p = scene.placement;
    if (!p.objective_given) {
      // With a process what matters is the executed worst index, which needs the map.
      p.objective = placement::HasOrientation(scene) && profiles.grid
                        ? placement::Objective::kMaxIndex
                        : placement::Objective::kMaxMargin;
    }
    io::RunSetting s;
    s.key = "placement.objective";
    s.value = std::string(placement::ToString(p.objective)) +
              (p.objective_given ? "" : " (default)");
    settings.push_back(std::move(s));
  }
  placement::HpaRegion region = placement::SceneRegion(scene, profiles);
  std::vector<std::string> warnings = LengthWarnings(overrides, scene.robot);
  if (!coverage_warning.empty()) warnings.push_back(std::move(coverage_warning));
  return Cell{std::move(scene), std::move(profiles), std::move(region), std::move(settings),
              std::move(warnings)};
}

placement::ExecutionOptions ExecutionOptionsFor(const Cell& cell) {
  placement::ExecutionOptions options;
  options.index = cell.scene.hpa.options.index;
  options.index_max = cell.profiles.index_max;
  options.default_min_index = cell.profiles.h / cell.profiles.index_max;
  options.contact = cell.scene.tool.contact;
  return options;
}

}  // namespace workcell::cell

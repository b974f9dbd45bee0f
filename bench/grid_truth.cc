// Not a benchmark: the ground truth of a placement cell by exhaustive grid, for bench/cells/.
//
//   grid_truth SCENE [NAME=STEPS ...] [--threads N]
//
// Every varied value (the scene's placement.vary and bounds: workpiece.x, .y, .z, .yaw,
// robot.x, ...) on STEPS equal steps over its bounds, both ends included (default 9, yaw 13);
// NAME=LO:HI:STEPS narrows a value's grid to [LO, HI] (m, deg) inside its bounds. At each grid
// pose, as `workcell check` judges a scene: every path point at least placement.margin plus half
// an HPA cell inside the region (place's own allowance for the boundary), no collision closer
// than the clearance, the part on its support, and every path executing. Prints one JSON
// document: the grid, the poses that pass each stage, and the best by the scene's objective
// (max_index: the executed worst index; max_margin: the least margin; min_displacement: the
// distance from the scene's poses, a yaw radian as 0.5 m), with its values.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "workcell/hpa/hpa.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/check.h"
#include "workcell/placement/execution.h"
#include "workcell/placement/profile_set.h"
#include "workcell/placement/support.h"
#include "workcell/robot/pose.h"

namespace {

using namespace workcell;
using placement::Scene;

constexpr double kDeg = M_PI / 180.0;

struct Axis {
  std::string name;  // "workpiece.x"
  double lo = 0, hi = 0;
  int steps = 9;
  bool angle = false;
  double initial = 0;
  double At(int k) const { return steps == 1 ? lo : lo + (hi - lo) * k / (steps - 1); }
};

double Yaw(const Eigen::Isometry3d& X) { return robot::RpyFromRotation(X.linear()).z(); }

void SetYaw(Eigen::Isometry3d* X, double yaw) {
  Eigen::Vector3d rpy = robot::RpyFromRotation(X->linear());
  rpy.z() = yaw;
  X->linear() = robot::RotationFromRpy(rpy);
}

std::vector<Axis> Axes(const Scene& scene) {
  std::vector<Axis> axes;
  auto add = [&](const std::string& name, const std::optional<std::pair<double, double>>& b,
                 double initial, bool angle) {
    if (!b || !(b->second > b->first)) return;
    axes.push_back({name, b->first, b->second, angle ? 13 : 9, angle, initial});
  };
  const placement::Vary vary = scene.placement.vary;
  if (vary != placement::Vary::kBase) {
    const placement::Bounds& b = scene.workpiece_bounds;
    add("workpiece.x", b.x, scene.X_WP.translation().x(), false);
    add("workpiece.y", b.y, scene.X_WP.translation().y(), false);
    add("workpiece.z", b.z, scene.X_WP.translation().z(), false);
    add("workpiece.yaw", b.yaw, Yaw(scene.X_WP), true);
  }
  if (vary != placement::Vary::kWorkpiece) {
    const placement::Bounds& b = scene.robot_bounds;
    add("robot.x", b.x, scene.X_WB.translation().x(), false);
    add("robot.y", b.y, scene.X_WB.translation().y(), false);
    add("robot.z", b.z, scene.X_WB.translation().z(), false);
    add("robot.yaw", b.yaw, Yaw(scene.X_WB), true);
  }
  return axes;
}

// The scene with the grid's values at `values` (axes' order); a non-adjustable support sets
// the part's z from its top face, as the search does.
Scene Posed(const Scene& scene, const std::vector<Axis>& axes, const std::vector<double>& values,
            const std::optional<placement::SupportGeometry>& support) {
  Scene s = scene;
  if (support && !support->adjustable) s.X_WP.translation().z() = support->SupportedZ();
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string& n = axes[k].name;
    Eigen::Isometry3d* X = n.rfind("workpiece.", 0) == 0 ? &s.X_WP : &s.X_WB;
    const char c = n.back();
    if (n.size() > 4 && n.compare(n.size() - 4, 4, ".yaw") == 0) {
      SetYaw(X, values[k]);
    } else {
      X->translation()[c == 'x' ? 0 : c == 'y' ? 1 : 2] = values[k];
    }
  }
  return s;
}

[[noreturn]] void Usage(const std::string& why) {
  std::fprintf(stderr,
               "grid_truth: %s\nusage: grid_truth SCENE [NAME=STEPS | NAME=LO:HI:STEPS ...]\n",
               why.c_str());
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) Usage("expected a scene file");
  const Scene scene = io::LoadScene(argv[1]);
  std::vector<Axis> axes = Axes(scene);
  if (axes.empty()) Usage(std::string(argv[1]) + ": nothing varies");
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos)
      Usage("expected NAME=STEPS or NAME=LO:HI:STEPS, found '" + arg + "'");
    const std::string name = arg.substr(0, eq);
    auto it = std::find_if(axes.begin(), axes.end(), [&](const Axis& x) { return x.name == name; });
    if (it == axes.end()) Usage("'" + name + "' is not varied by the scene");
    const std::string spec = arg.substr(eq + 1);
    double lo = 0, hi = 0;
    int steps = 0;
    if (std::sscanf(spec.c_str(), "%lf:%lf:%d", &lo, &hi, &steps) == 3) {
      const double unit = it->angle ? kDeg : 1.0;
      it->lo = std::max(it->lo, lo * unit);
      it->hi = std::min(it->hi, hi * unit);
      it->steps = steps;
    } else if (std::sscanf(spec.c_str(), "%d", &steps) == 1) {
      it->steps = steps;
    } else {
      Usage("'" + arg + "': expected STEPS or LO:HI:STEPS");
    }
    if (it->steps < 1 || it->steps > 1000 || !(it->hi >= it->lo))
      Usage("'" + arg + "': empty grid");
  }

  const hpa::HpaResult hpa_result = hpa::ComputeHpa(scene.robot, scene.hpa.options);
  const placement::HpaProfileSet profiles =
      placement::ProfileSetFromResult(hpa_result, scene.hpa.threshold);
  const placement::HpaRegion region = placement::SceneRegion(scene, profiles);
  const double spacing = 0.5 * profiles.cell;
  const double required = scene.placement.margin + 0.5 * profiles.cell;
  std::optional<placement::SupportGeometry> support;
  if (scene.support >= 0) {
    support.emplace();
    std::string why;
    if (!placement::SupportGeometry::Make(scene, &*support, &why)) Usage(why);
  }
  placement::ExecutionOptions execution;
  execution.index = scene.hpa.options.index;
  execution.index_max = profiles.index_max;
  execution.default_min_index = profiles.h / profiles.index_max;
  execution.contact = scene.tool.contact;
  execution.stop_when_one_fails = true;
  const placement::Objective objective = scene.placement.objective;

  long total = 1;
  for (const Axis& a : axes) total *= a.steps;
  long inside = 0, clear = 0, executable = 0;
  double best = -std::numeric_limits<double>::infinity();
  std::vector<double> best_values;
  std::vector<int> k(axes.size(), 0);
  for (long n = 0; n < total; ++n) {
    long rest = n;
    std::vector<double> values(axes.size());
    for (std::size_t d = 0; d < axes.size(); ++d) {
      k[d] = static_cast<int>(rest % axes[d].steps);
      rest /= axes[d].steps;
      values[d] = axes[d].At(k[d]);
    }
    const Scene s = Posed(scene, axes, values, support);
    const placement::CheckResult c =
        placement::CheckPaths(region, placement::SceneHpaPose(s), s.X_WP, s.paths, spacing);
    if (c.worst_margin < required) continue;
    ++inside;
    if (!placement::CheckCollisions(s, spacing).ok()) continue;
    ++clear;
    double value = c.worst_margin;
    if (placement::HasOrientation(s)) {
      const placement::ExecutionResult e =
          placement::ExecutePaths(s, s.X_WB, s.X_WP, spacing, execution);
      if (!e.executable) continue;
      if (objective == placement::Objective::kMaxIndex) {
        value = std::numeric_limits<double>::infinity();
        for (const placement::PathExecution& p : e.paths) {
          if (p.checked) value = std::min(value, p.worst_index);
        }
      }
    }
    ++executable;
    if (objective == placement::Objective::kMinDisplacement) {
      double sum = 0.0;
      for (std::size_t d = 0; d < axes.size(); ++d) {
        const double dv = (values[d] - axes[d].initial) * (axes[d].angle ? 0.5 : 1.0);
        sum += dv * dv;
      }
      value = -std::sqrt(sum);  // larger is better here
    }
    if (value > best) {
      best = value;
      best_values = values;
    }
    if (n % 200 == 0) std::fprintf(stderr, "\rgrid_truth: %ld of %ld poses", n, total);
  }
  std::fprintf(stderr, "\rgrid_truth: %ld of %ld poses\n", total, total);
  std::printf("{\n  \"scene\": \"%s\",\n  \"objective\": \"%s\",\n  \"grid\": [", argv[1],
              std::string(placement::ToString(objective)).c_str());
  for (std::size_t d = 0; d < axes.size(); ++d) {
    const double unit = axes[d].angle ? 1.0 / kDeg : 1.0;
    std::printf("%s\n    {\"name\": \"%s\", \"from\": %.6g, \"to\": %.6g, \"steps\": %d}",
                d ? "," : "", axes[d].name.c_str(), axes[d].lo * unit, axes[d].hi * unit,
                axes[d].steps);
  }
  std::printf(
      "\n  ],\n  \"poses\": %ld,\n  \"inside\": %ld,\n  \"clear\": %ld,\n  \"executable\": %ld",
      total, inside, clear, executable);
  if (executable > 0) {
    const double shown = objective == placement::Objective::kMinDisplacement ? -best : best;
    std::printf(",\n  \"best\": %.6f,\n  \"values\": {", shown);
    for (std::size_t d = 0; d < axes.size(); ++d) {
      const double unit = axes[d].angle ? 1.0 / kDeg : 1.0;
      std::printf("%s\"%s\": %.6g", d ? ", " : "", axes[d].name.c_str(), best_values[d] * unit);
    }
    std::printf("}");
  }
  std::printf("\n}\n");
  return 0;
}

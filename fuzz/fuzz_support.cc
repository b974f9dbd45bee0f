#include "fuzz_support.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace workcell::fuzz {

namespace fs = std::filesystem;

const std::string& ScratchDir() {
  // Never destroyed, so that the exit handler that removes the folder can still name it.
  static const std::string* const dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto* pattern = new std::string(std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") +
                                    "/workcell-fuzz-XXXXXX");
    if (mkdtemp(pattern->data()) == nullptr) {
      std::perror(("fuzz: cannot make a scratch folder " + *pattern).c_str());
      std::abort();
    }
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(*dir, ec);
    });
    return pattern;
  }();
  return *dir;
}

std::string WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const fs::path path = fs::path(ScratchDir()) / name;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path.string();
}

void Broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: postcondition failed: %s\n", what.c_str());
  std::abort();
}

void RequireUsablePaths(const std::vector<placement::Polyline>& polylines) {
  if (polylines.empty()) Broken("LoadPaths returned no polyline");
  for (const placement::Polyline& polyline : polylines) {
    if (polyline.points_P.size() < 2) {
      Broken("LoadPaths returned " + polyline.name + " with " +
             std::to_string(polyline.points_P.size()) + " points");
    }
    for (const Eigen::Vector3d& p : polyline.points_P) {
      if (!p.allFinite()) Broken("LoadPaths returned a non-finite point in " + polyline.name);
    }
  }
}

void RequireUsableModel(const robot::RobotModel& model) {
  const std::string where = "model " + model.source;
  if (model.joints.empty()) Broken(where + " has no joint");
  for (const robot::RevoluteJoint& j : model.joints) {
    const std::string joint = where + ": joint " + j.name;
    if (!j.X_PJ.matrix().allFinite()) Broken(joint + ": non-finite X_PJ");
    if (!j.axis_J.allFinite() || std::abs(j.axis_J.norm() - 1.0) > 1e-9) {
      Broken(joint + ": axis is not a unit vector");
    }
    if (!std::isfinite(j.offset)) Broken(joint + ": non-finite offset");
    if (!std::isfinite(j.q_min) || !std::isfinite(j.q_max) || j.q_min > j.q_max) {
      Broken(joint + ": limits are not finite with q_min <= q_max");
    }
  }
  if (!model.X_NF.matrix().allFinite()) Broken(where + ": non-finite X_NF");
  if (!model.X_FT.matrix().allFinite()) Broken(where + ": non-finite X_FT");
  for (const robot::LinkCapsule& link : model.links) {
    if (!(link.radius > 0.0) || !std::isfinite(link.radius)) Broken(where + ": capsule radius");
  }
}

}  // namespace workcell::fuzz

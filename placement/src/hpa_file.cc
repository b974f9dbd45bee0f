#include "workcell/placement/hpa_file.h"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "workcell/hpa/json_writer.h"
#include "workcell/io/input_error.h"

namespace workcell::placement {
namespace {

using nlohmann::json;

bool SameThreshold(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, b); }

// Reads hpa.json values with "FILE: KEY: expected ..., found ..." messages.
class JsonReader {
 public:
  explicit JsonReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(path_ + ": " + key + ": " + what);
  }
  const json& At(const json& object, const char* name, const std::string& key) const {
    if (!object.is_object() || !object.contains(name)) Fail(key, "missing key");
    return object.at(name);
  }
  double Number(const json& value, const std::string& key) const {
    if (!value.is_number()) Fail(key, "expected a number, found " + value.dump());
    return value.get<double>();
  }
  std::vector<Eigen::Vector2d> Points(const json& value, const std::string& key) const {
    if (!value.is_array()) Fail(key, "expected a list of [r, z] points");
    std::vector<Eigen::Vector2d> points;
    for (std::size_t k = 0; k < value.size(); ++k) {
      const json& p = value[k];
      const std::string at = key + "[" + std::to_string(k) + "]";
      if (!p.is_array() || p.size() != 2) Fail(at, "expected [r, z], found " + p.dump());
      points.emplace_back(Number(p[0], at), Number(p[1], at));
    }
    return points;
  }
  // "smoothed" plus every other_loops[k].smoothed of one profile or half-profile object.
  Loops SmoothedOf(const json& object, const std::string& key) const {
    Loops loops;
    const auto first = Points(At(object, "smoothed", key + ".smoothed"), key + ".smoothed");
    if (!first.empty()) loops.push_back(first);
    if (object.contains("other_loops")) {
      const json& others = object.at("other_loops");
      for (std::size_t k = 0; k < others.size(); ++k) {
        const std::string at = key + ".other_loops[" + std::to_string(k) + "]";
        loops.push_back(Points(At(others[k], "smoothed", at + ".smoothed"), at + ".smoothed"));
      }
    }
    return loops;
  }

 private:
  std::string path_;
};

}  // namespace

Loops SmoothedLoops(const std::vector<hpa::HpaLoop>& loops) {
  Loops out;
  for (const hpa::HpaLoop& loop : loops) out.push_back(loop.smoothed);
  return out;
}

HpaProfileSet ProfileSetFromResult(const hpa::HpaResult& result, double threshold) {
  std::string available;
  for (const hpa::HpaProfile& profile : result.profiles) {
    if (SameThreshold(profile.threshold, threshold)) {
      HpaProfileSet set;
      set.robot = result.robot;
      set.threshold = profile.threshold;
      set.h = profile.h;
      set.cell = result.options.cell;
      set.index_max = result.index_max;
      set.folded = SmoothedLoops(profile.loops);
      set.front = SmoothedLoops(profile.front);
      set.back = SmoothedLoops(profile.back);
      set.grid = result.grid;
      return set;
    }
    available += (available.empty() ? "" : ", ") + FormatShortest(profile.threshold);
  }
  throw InputError("hpa: no profile for threshold " + FormatShortest(threshold) +
                   " (computed: " + available + ")");
}

HpaProfileSet ReadHpaProfile(const std::string& path, double threshold) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open HPA file (no such file or not readable)");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  const JsonReader r(path);
  HpaProfileSet set;
  const json& robot = r.At(root, "robot", "robot");
  if (!robot.is_string()) r.Fail("robot", "expected a string");
  set.robot = robot.get<std::string>();
  set.cell = r.Number(r.At(root, "cell", "cell"), "cell");
  set.index_max = r.Number(r.At(root, "index_max", "index_max"), "index_max");
  const json& profiles = r.At(root, "profiles", "profiles");
  if (!profiles.is_array()) r.Fail("profiles", "expected a list");
  std::string available;
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    const std::string key = "profiles[" + std::to_string(k) + "]";
    const json& p = profiles[k];
    const double t = r.Number(r.At(p, "threshold", key + ".threshold"), key + ".threshold");
    if (!SameThreshold(t, threshold)) {
      available += (available.empty() ? "" : ", ") + FormatShortest(t);
      continue;
    }
    set.threshold = t;
    set.h = r.Number(r.At(p, "h", key + ".h"), key + ".h");
    set.folded = r.SmoothedOf(p, key);
    if (!p.contains("front") || !p.contains("back")) {
      r.Fail(key, "no front/back half-profiles (the file predates them: compute it again)");
    }
    set.front = r.SmoothedOf(p.at("front"), key + ".front");
    set.back = r.SmoothedOf(p.at("back"), key + ".back");
    return set;
  }
  throw InputError(path + ": profiles: no profile for threshold " + FormatShortest(threshold) +
                   " (the file holds: " + (available.empty() ? "none" : available) + ")");
}

}  // namespace workcell::placement

#include "workcell/io/hpa_json.h"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>
#include <numbers>

#include "json_writer.h"
#include "workcell/common/input_error.h"
#include "workcell/robot/pose.h"

namespace workcell::io {
namespace {

// Coordinates are written to the micrometre: far below any cell size, and stable bytes.
constexpr int kLengthDecimals = 6;
// Angles of the HPA frame's pose, in degrees.
constexpr int kAngleDecimals = 9;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void WritePoints(JsonWriter* json, const std::vector<Eigen::Vector2d>& points) {
  json->BeginArray();
  for (const Eigen::Vector2d& p : points) json->NumberRow({p.x(), p.y()}, kLengthDecimals);
  json->EndArray();
}

// status, loops, lists_used, rough, smoothed and, for a split region, other_loops: the largest
// loop in rough/smoothed, the others (parts separated by rows without cells) after it.
// `with_area` adds the loops' total smoothed area first (the profile itself writes its own).
void WriteLoops(JsonWriter* json, const std::vector<hpa::HpaLoop>& loops, bool with_area) {
  static const hpa::HpaLoop kNone;
  const hpa::HpaLoop& main = loops.empty() ? kNone : loops.front();
  if (with_area) {
    double area = 0.0;
    for (const hpa::HpaLoop& loop : loops) area += loop.area_m2;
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
  placement::Loops SmoothedOf(const json& object, const std::string& key) const {
    placement::Loops loops;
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

std::string HpaJson(const hpa::HpaResult& result) {
  const hpa::HpaOptions& o = result.options;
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
    Eigen::Vector3d rpy = robot::RpyFromRotation(result.X_BH.linear()) * kDegPerRad;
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
  for (const hpa::HpaProfile& profile : result.profiles) {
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

placement::HpaProfileSet ReadHpaProfile(const std::string& path, double threshold) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open HPA file (no such file or not readable)");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  const JsonReader r(path);
  placement::HpaProfileSet set;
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

}  // namespace workcell::io

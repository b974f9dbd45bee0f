#include "workcell/io/reports.h"

#include <cstdio>
#include <numbers>
#include <string>

#include "json_writer.h"
#include "workcell/robot/pose.h"

namespace workcell::io {
namespace {

// Coordinates are written to the micrometre: far below any cell size, and stable bytes.
constexpr int kLengthDecimals = 6;
constexpr double kDeg = std::numbers::pi / 180.0;

void WritePose(JsonWriter* json, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d xyz = X.translation();
  const Eigen::Vector3d rpy = robot::RpyFromRotation(X.linear()) / kDeg;
  json->BeginObject();
  json->Key("xyz").NumberRow({xyz.x(), xyz.y(), xyz.z()}, 6);
  json->Key("rpy").NumberRow({rpy.x(), rpy.y(), rpy.z()}, 6);
  json->EndObject();
}

}  // namespace

std::string BoundaryCsv(const hpa::HpaProfile& profile) {
  std::string out = "loop,kind,index,r,z\n";
  for (std::size_t l = 0; l < profile.loops.size(); ++l) {
    const hpa::HpaLoop& loop = profile.loops[l];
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

std::string CheckJson(const placement::CheckResult& result) {
  JsonWriter json;
  json.BeginObject();
  json.Key("scene").String(result.scene);
  json.Key("inside").Bool(result.inside);
  json.Key("points").Integer(result.points);
  json.Key("outside").Integer(result.outside);
  json.Key("worst_margin").Fixed(result.worst_margin, kLengthDecimals);
  json.Key("spacing").Fixed(result.spacing, kLengthDecimals);
  json.Key("paths").BeginArray();
  for (const placement::CheckedPath& path : result.paths) {
    json.BeginObject();
    json.Key("name").String(path.name);
    json.Key("outside").Integer(path.outside);
    json.Key("worst_margin").Fixed(path.worst_margin, kLengthDecimals);
    json.Key("points").BeginArray();
    for (const placement::CheckedPoint& p : path.points) {
      json.BeginObject();
      json.Key("p_W").NumberRow({p.p_W.x(), p.p_W.y(), p.p_W.z()}, kLengthDecimals);
      json.Key("r").Fixed(p.r, kLengthDecimals);
      json.Key("z").Fixed(p.z, kLengthDecimals);
      json.Key("inside").Bool(p.inside);
      json.Key("margin").Fixed(p.margin, kLengthDecimals);
      json.EndObject();
    }
    json.EndArray();
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.str();
}

std::string CheckSummary(const placement::CheckResult& result) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-48s %7s %8s %17s\n", "path", "points", "outside",
                "worst margin [mm]");
  out += line;
  for (const placement::CheckedPath& path : result.paths) {
    std::string name = path.name;
    if (name.size() > 48) name = "..." + name.substr(name.size() - 45);
    std::snprintf(line, sizeof line, "%-48s %7zu %8d %17.1f\n", name.c_str(), path.points.size(),
                  path.outside, 1000.0 * path.worst_margin);
    out += line;
  }
  std::snprintf(line, sizeof line, "%-48s %7d %8d %17.1f\n", "all paths", result.points,
                result.outside, 1000.0 * result.worst_margin);
  out += line;
  out += result.inside ? "every path point lies in the HPA region\n"
                       : std::to_string(result.outside) + " path point(s) lie outside the HPA region\n";
  return out;
}

std::string PlacementJson(const placement::PlacementResult& result, const std::string& scene_name) {
  JsonWriter json;
  json.BeginObject();
  json.Key("scene").String(scene_name);
  json.Key("feasible").Bool(result.feasible());
  json.Key("objective").String(placement::ToString(result.objective));
  json.Key("value").Fixed(result.value, 6);
  json.Key("X_WP");
  WritePose(&json, result.X_WP);
  json.Key("X_WB");
  WritePose(&json, result.X_WB);
  json.Key("min_margin").Fixed(result.min_margin, 6);
  json.Key("min_clearance").Fixed(result.min_clearance, 6);
  json.Key("clearance_pair").String(result.clearance_pair);
  json.Key("min_index").Fixed(result.min_index, 6);
  json.Key("varied").BeginArray();
  for (const std::string& v : result.varied) json.String(v);
  json.EndArray();
  if (!result.feasible()) {
    json.Key("violated").String(result.violated);
    json.Key("violation").Fixed(result.violation, 6);
  }
  json.Key("evaluations").Integer(result.evaluations);
  json.Key("seconds").Fixed(result.seconds, 3);
  json.EndObject();
  return json.str();
}

std::string FkJson(const std::string& robot, const Eigen::Isometry3d& X_BT,
                   const robot::Jacobian& J, const robot::Indices& indices) {
  const Eigen::Vector3d rpy = robot::RpyFromRotation(X_BT.linear()) / kDeg;
  const Eigen::Vector3d xyz = X_BT.translation();
  JsonWriter json;
  json.BeginObject();
  json.Key("robot").String(robot);
  json.Key("X_BT").BeginObject();
  json.Key("xyz").NumberRow({xyz.x(), xyz.y(), xyz.z()}, 9);
  json.Key("rpy").NumberRow({rpy.x(), rpy.y(), rpy.z()}, 9);
  json.EndObject();
  json.Key("jacobian").BeginArray();
  for (int r = 0; r < 6; ++r) {
    std::vector<double> row(J.cols());
    for (int c = 0; c < J.cols(); ++c) row[c] = J(r, c);
    json.NumberRow(row, 9);
  }
  json.EndArray();
  json.Key("indices").BeginObject();
  json.Key("yoshikawa").Number(indices.yoshikawa);
  json.Key("inverse_condition").Number(indices.inverse_condition);
  json.Key("min_singular").Number(indices.min_singular);
  json.EndObject();
  json.EndObject();
  return json.str();
}

}  // namespace workcell::io

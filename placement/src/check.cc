#include "workcell/placement/check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "workcell/hpa/hpa_frame.h"
#include "workcell/hpa/json_writer.h"
#include "workcell/io/input_error.h"

namespace workcell::placement {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kLengthDecimals = 6;  // micrometres

}  // namespace

HpaProfileSet SceneProfiles(const Scene& scene, const hpa::ProgressCallback& progress) {
  if (!scene.hpa.file.empty()) {
    HpaProfileSet set = ReadHpaProfile(scene.hpa.file, scene.hpa.threshold);
    if (set.robot != scene.robot.name) {
      throw InputError(scene.path + ": hpa.file: " + scene.hpa.file + " was computed for '" +
                       set.robot + "', the scene's robot is '" + scene.robot.name + "'");
    }
    return set;
  }
  const hpa::HpaResult result = hpa::ComputeHpa(scene.robot, scene.hpa.options, progress);
  return ProfileSetFromResult(result, scene.hpa.threshold);
}

HpaRegion SceneRegion(const Scene& scene, const HpaProfileSet& profiles) {
  const hpa::RevoluteJoint& joint1 = scene.robot.joints.front();
  // A joint 1 about -z of H turns the arm to -q1.
  if (hpa::Joint1Sense(scene.robot) < 0) {
    return HpaRegion(profiles.front, profiles.back, -joint1.q_max, -joint1.q_min);
  }
  return HpaRegion(profiles.front, profiles.back, joint1.q_min, joint1.q_max);
}

Eigen::Isometry3d SceneHpaPose(const Scene& scene) { return scene.X_WB * hpa::HpaFrame(scene.robot); }

CheckResult CheckPaths(const HpaRegion& region, const Eigen::Isometry3d& X_WH,
                       const Eigen::Isometry3d& X_WP, const std::vector<Polyline>& paths,
                       double spacing) {
  CheckResult result;
  result.spacing = spacing;
  result.worst_margin = std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_HW = X_WH.inverse();
  for (const Polyline& polyline : paths) {
    CheckedPath path;
    path.name = polyline.name;
    path.worst_margin = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p_P : Densify(polyline, spacing)) {
      CheckedPoint point;
      point.p_W = X_WP * p_P;
      point.p_H = X_HW * point.p_W;
      point.r = std::hypot(point.p_H.x(), point.p_H.y());
      point.z = point.p_H.z();
      point.margin = region.SignedDistance(point.p_H);
      point.inside = region.Contains(point.p_H);
      path.outside += point.inside ? 0 : 1;
      path.worst_margin = std::min(path.worst_margin, point.margin);
      path.points.push_back(point);
    }
    result.points += static_cast<int>(path.points.size());
    result.outside += path.outside;
    result.worst_margin = std::min(result.worst_margin, path.worst_margin);
    result.paths.push_back(std::move(path));
  }
  result.inside = result.outside == 0;
  return result;
}

std::string CheckJson(const CheckResult& result) {
  JsonWriter json;
  json.BeginObject();
  json.Key("scene").String(result.scene);
  json.Key("inside").Bool(result.inside);
  json.Key("points").Integer(result.points);
  json.Key("outside").Integer(result.outside);
  json.Key("worst_margin").Fixed(result.worst_margin, kLengthDecimals);
  json.Key("spacing").Fixed(result.spacing, kLengthDecimals);
  json.Key("paths").BeginArray();
  for (const CheckedPath& path : result.paths) {
    json.BeginObject();
    json.Key("name").String(path.name);
    json.Key("outside").Integer(path.outside);
    json.Key("worst_margin").Fixed(path.worst_margin, kLengthDecimals);
    json.Key("points").BeginArray();
    for (const CheckedPoint& p : path.points) {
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

std::string CheckSummary(const CheckResult& result) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-48s %7s %8s %17s\n", "path", "points", "outside",
                "worst margin [mm]");
  out += line;
  for (const CheckedPath& path : result.paths) {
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

std::string CheckSvg(const CheckResult& result, const HpaRegion& region,
                     const std::vector<Outline>& outlines, const std::string& title) {
  auto num = [](double v) { return FormatFixed(v, 2); };
  // Extents of both views from the profiles and the points.
  double r_hi = region.max_r(), z_lo = 0.0, z_hi = 0.0;
  for (const Loops* loops : {&region.front(), &region.back()}) {
    for (const auto& loop : *loops) {
      for (const auto& v : loop) {
        z_lo = std::min(z_lo, v.y());
        z_hi = std::max(z_hi, v.y());
      }
    }
  }
  for (const CheckedPath& path : result.paths) {
    for (const CheckedPoint& p : path.points) {
      r_hi = std::max(r_hi, p.r);
      z_lo = std::min(z_lo, p.z);
      z_hi = std::max(z_hi, p.z);
    }
  }
  for (const Outline& outline : outlines) {
    for (const auto& v : outline.xy_H) r_hi = std::max(r_hi, v.norm());
  }
  r_hi += 0.1;
  z_lo -= 0.1;
  z_hi += 0.1;
  const double panel = 420.0, top = 50.0, gap = 70.0, left = 60.0;
  const double side_scale = panel / std::max(r_hi, z_hi - z_lo);
  const double top_scale = panel / (2 * r_hi);
  const double width = left + 2 * panel + gap + 40, height = top + panel + 90;
  // Side view: (r, z) -> svg; top view: (x, y) of B -> svg, centred.
  auto SX = [&](double r) { return left + r * side_scale; };
  auto SY = [&](double z) { return top + (z_hi - z) * side_scale; };
  const double cx = left + panel + gap + panel / 2, cy = top + panel / 2;
  auto TX = [&](double x) { return cx + x * top_scale; };
  auto TY = [&](double y) { return cy - y * top_scale; };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << num(left) << "\" y=\"24\" font-size=\"15\">"
      << JsonEscape(title.empty() ? "Path check: " + result.scene : title) << " ("
      << result.points << " points, " << result.outside << " outside, worst margin "
      << FormatFixed(1000 * result.worst_margin, 1) << " mm)</text>\n";

  auto loops_path = [&](const Loops& loops, const char* fill, const char* stroke) {
    for (const auto& loop : loops) {
      svg << "<polygon fill=\"" << fill << "\" stroke=\"" << stroke << "\" points=\"";
      for (const auto& v : loop) svg << num(SX(v.x())) << "," << num(SY(v.y())) << " ";
      svg << "\"/>\n";
    }
  };
  loops_path(region.front(), "#2ca02c33", "#2ca02c");
  loops_path(region.back(), "#1f77b433", "#1f77b4");

  // Top view: the reachable sectors as wedges out to the profiles' largest r.
  auto wedge = [&](const AzimuthSector& sector, double radius, const char* fill) {
    if (sector.full()) {
      svg << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\""
          << num(radius * top_scale) << "\" fill=\"" << fill << "\"/>\n";
      return;
    }
    const double a = sector.begin(), b = sector.end();
    svg << "<path fill=\"" << fill << "\" d=\"M " << num(cx) << " " << num(cy) << " L "
        << num(TX(radius * std::cos(a))) << " " << num(TY(radius * std::sin(a))) << " A "
        << num(radius * top_scale) << " " << num(radius * top_scale) << " 0 "
        << (b - a > kPi ? 1 : 0) << " 0 " << num(TX(radius * std::cos(b))) << " "
        << num(TY(radius * std::sin(b))) << " Z\"/>\n";
  };
  wedge(region.front_sector(), MaxR(region.front()), "#2ca02c33");
  wedge(region.back_sector(), MaxR(region.back()), "#1f77b433");
  svg << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\"4\" fill=\"black\"/>\n";
  for (const Outline& outline : outlines) {
    svg << "<polygon fill=\"" << outline.colour << "\" fill-opacity=\"0.45\" stroke=\"#333\" "
        << "points=\"";
    for (const auto& v : outline.xy_H) svg << num(TX(v.x())) << "," << num(TY(v.y())) << " ";
    svg << "\"><title>" << JsonEscape(outline.name) << "</title></polygon>\n";
  }

  // Points in both views: inside green dots, outside red crosses.
  for (const CheckedPath& path : result.paths) {
    for (const CheckedPoint& p : path.points) {
      for (int view = 0; view < 2; ++view) {
        const double x = view == 0 ? SX(p.r) : TX(p.p_H.x());
        const double y = view == 0 ? SY(p.z) : TY(p.p_H.y());
        if (p.inside) {
          svg << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y)
              << "\" r=\"2.2\" fill=\"#1a7f1a\"/>\n";
        } else {
          svg << "<path stroke=\"#d62728\" stroke-width=\"1.6\" d=\"M " << num(x - 3) << " "
              << num(y - 3) << " L " << num(x + 3) << " " << num(y + 3) << " M " << num(x - 3)
              << " " << num(y + 3) << " L " << num(x + 3) << " " << num(y - 3) << "\"/>\n";
        }
      }
    }
  }

  // Frames, axes and labels.
  svg << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(panel)
      << "\" height=\"" << num(panel) << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<rect x=\"" << num(cx - panel / 2) << "\" y=\"" << num(top) << "\" width=\""
      << num(panel) << "\" height=\"" << num(panel) << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double r = 0.0; r <= r_hi; r += 0.5) {
    svg << "<text x=\"" << num(SX(r)) << "\" y=\"" << num(top + panel + 16)
        << "\" text-anchor=\"middle\">" << FormatFixed(r, 1) << "</text>\n";
  }
  for (double z = std::ceil(z_lo * 2) / 2; z <= z_hi; z += 0.5) {
    if (SY(z) > top + panel) continue;
    svg << "<text x=\"" << num(left - 6) << "\" y=\"" << num(SY(z) + 4)
        << "\" text-anchor=\"end\">" << FormatFixed(z, 1) << "</text>\n";
  }
  svg << "<text x=\"" << num(left + panel / 2) << "\" y=\"" << num(top + panel + 34)
      << "\" text-anchor=\"middle\">side view: r [m] (distance from joint 1), z [m] up</text>\n"
      << "<text x=\"" << num(cx) << "\" y=\"" << num(top + panel + 34)
      << "\" text-anchor=\"middle\">top view of the HPA frame: x right, y up (\u00b1"
      << FormatFixed(r_hi, 2) << " m)</text>\n";
  const double ly = top + panel + 58;
  svg << "<rect x=\"" << num(left) << "\" y=\"" << num(ly - 10) << "\" width=\"14\" height=\"12\" "
      << "fill=\"#2ca02c55\" stroke=\"#2ca02c\"/><text x=\"" << num(left + 20) << "\" y=\""
      << num(ly) << "\">front half-profile and the azimuths joint 1 turns it to</text>\n"
      << "<rect x=\"" << num(left) << "\" y=\"" << num(ly + 8) << "\" width=\"14\" height=\"12\" "
      << "fill=\"#1f77b455\" stroke=\"#1f77b4\"/><text x=\"" << num(left + 20) << "\" y=\""
      << num(ly + 18) << "\">back half-profile (reached over the base) and its azimuths</text>\n"
      << "<circle cx=\"" << num(cx - 150) << "\" cy=\"" << num(ly - 4)
      << "\" r=\"3\" fill=\"#1a7f1a\"/><text x=\"" << num(cx - 140) << "\" y=\"" << num(ly)
      << "\">inside</text>\n"
      << "<path stroke=\"#d62728\" stroke-width=\"1.6\" d=\"M " << num(cx - 153) << " "
      << num(ly + 11) << " L " << num(cx - 147) << " " << num(ly + 17) << " M " << num(cx - 153)
      << " " << num(ly + 17) << " L " << num(cx - 147) << " " << num(ly + 11)
      << "\"/><text x=\"" << num(cx - 140) << "\" y=\"" << num(ly + 18)
      << "\">outside (also: in the profile but in joint 1's dead sector)</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace workcell::placement

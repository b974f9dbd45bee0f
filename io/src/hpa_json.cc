#include "workcell/io/hpa_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

#include "capability_map_file.h"
#include "file_util.h"
#include "json.h"
#include "performance_map.h"
#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/io/scene_settings.h"
#include "workcell/robot/pose.h"

namespace workcell::io {
namespace {

// Coordinates are written to the micrometre: far below any cell size, and stable bytes.
constexpr int kLengthDecimals = 6;
// Areas, in m^2.
constexpr int kAreaDecimals = 9;
// Angles of the HPA frame's pose, in degrees.
constexpr int kAngleDecimals = 9;
// Coverage, a share in [0, 1].
constexpr int kCoverageDecimals = 6;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// hpa.json nests 8 lists and objects deep (the root, profiles, a profile, front, other_loops,
// a loop, rough, a point); anything much deeper is not one, and is refused while parsing.
constexpr int kMaxDepth = 32;

// hpa.json names the sampling's options as a scene's hpa: section does (hpa/hpa_settings.h);
// the declarations' keys are string literals, so their data is terminated.
const char* Key(const Setting& setting) { return setting.key.data(); }

// The decimals of hpa.json's floats; the others (index_max, cell, threshold, h) are written in
// shortest round-trip form.
const JsonNumbers& HpaNumbers() {
  static const JsonNumbers numbers{{"rough", kLengthDecimals},     {"smoothed", kLengthDecimals},
                                   {"area_m2", kAreaDecimals},     {"xyz", kLengthDecimals + 3},
                                   {"rpy", kAngleDecimals},        {"rpy_deg", kAngleDecimals},
                                   {"coverage", kCoverageDecimals}};
  return numbers;
}

// ---------------------------------------------------------------------------------------------
// Writing

OrderedJson Points(const std::vector<Eigen::Vector2d>& points) {
  OrderedJson out = OrderedJson::array();
  for (const Eigen::Vector2d& p : points) out.push_back(OrderedJson::array({p.x(), p.y()}));
  return out;
}

// status, loops, lists_used, rough, smoothed and, for a split region, other_loops: the largest
// loop in rough/smoothed, the others (parts separated by rows without cells) after it.
// `with_area` adds the loops' total smoothed area first (the profile itself writes its own).
void WriteLoops(OrderedJson* out, const std::vector<hpa::HpaLoop>& loops, bool with_area) {
  static const hpa::HpaLoop kNone;
  OrderedJson& json = *out;
  const hpa::HpaLoop& main = loops.empty() ? kNone : loops.front();
  if (with_area) {
    double area = 0.0;
    for (const hpa::HpaLoop& loop : loops) area += loop.area_m2;
    json["area_m2"] = area;
  }
  json["status"] = loops.empty() ? "empty" : "ok";
  json["loops"] = static_cast<std::int64_t>(loops.size());
  json["lists_used"] = main.lists;
  json["rough"] = Points(main.rough);
  json["smoothed"] = Points(main.smoothed);
  if (loops.size() > 1) {
    OrderedJson others = OrderedJson::array();
    for (std::size_t k = 1; k < loops.size(); ++k) {
      OrderedJson other;
      other["area_m2"] = loops[k].area_m2;
      other["rough"] = Points(loops[k].rough);
      other["smoothed"] = Points(loops[k].smoothed);
      others.push_back(std::move(other));
    }
    json["other_loops"] = std::move(others);
  }
}

OrderedJson Vector3Json(const Eigen::Vector3d& v) {
  return OrderedJson::array({v.x(), v.y(), v.z()});
}

// A pose of the chain record: xyz_m and R exactly (shortest round-trip numbers, so a file read
// back writes the same bytes), rpy_deg for people, derived from R.
OrderedJson ExactPose(const Eigen::Isometry3d& X) {
  OrderedJson out;
  out["xyz_m"] = Vector3Json(X.translation());
  out["rpy_deg"] = Vector3Json(robot::RpyFromRotation(X.linear()) * kDegPerRad);
  OrderedJson R = OrderedJson::array();
  for (int row = 0; row < 3; ++row) R.push_back(Vector3Json(X.linear().row(row).transpose()));
  out["R"] = std::move(R);
  return out;
}

OrderedJson ChainJson(const hpa::ChainRecord& chain) {
  OrderedJson out;
  out["format"] = chain.format;
  if (!chain.base_link.empty() || !chain.tip_link.empty()) {
    out["base_link"] = chain.base_link;
    out["tip_link"] = chain.tip_link;
  }
  out["hash"] = chain.hash;
  out["X_FT"] = ExactPose(chain.X_FT);
  OrderedJson limits = OrderedJson::array();
  for (const Eigen::Vector2d& l : chain.limits)
    limits.push_back(OrderedJson::array({l.x(), l.y()}));
  out["limits_rad"] = std::move(limits);
  OrderedJson joints = OrderedJson::array();
  for (const hpa::ChainJointRecord& j : chain.joints) {
    OrderedJson joint;
    joint["axis_B"] = Vector3Json(j.axis_B);
    joint["point_B"] = Vector3Json(j.point_B);
    joint["limits_rad"] = OrderedJson::array({j.q_min, j.q_max});
    joints.push_back(std::move(joint));
  }
  out["joints_at_zero"] = std::move(joints);
  out["X_BT0"] = ExactPose(chain.X_BT0);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Reading

using Json = nlohmann::json;

// What a value is, for "expected ..., found ..." messages: numbers by their value, anything
// else by its kind, so that no user text (of any length or depth) goes into a message.
std::string Found(const Json& value) {
  switch (value.type()) {
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "a list of " + std::to_string(value.size());
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case Json::value_t::number_integer:
      return std::to_string(value.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return std::to_string(value.get<std::uint64_t>());
    case Json::value_t::number_float:
      return FormatShortest(value.get<double>());
    case Json::value_t::null:
      return "null";
    default:
      return "an unexpected value";
  }
}

// One value of the file, with its key ("profiles[0].front.smoothed[3]") for messages. Every
// accessor checks the type first: a mistyped value is an InputError naming file and key.
class Node {
 public:
  Node(const Json& value, std::string key, const std::string& path)
      : value_(value), key_(std::move(key)), path_(path) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_ + ": " + (key_.empty() ? "" : key_ + ": ") + what);
  }

  // The member `name` of this object, required.
  Node operator[](const char* name) const {
    std::optional<Node> member = Find(name);
    if (!member) Node(value_, Child(name), path_).Fail("missing key");
    return *member;
  }
  // The member `name` of this object, if present.
  std::optional<Node> Find(const char* name) const {
    if (!value_.is_object()) Fail("expected an object {...}, found " + Found(value_));
    const auto it = value_.find(name);
    if (it == value_.end()) return std::nullopt;
    return Node(*it, Child(name), path_);
  }
  // The list's element k (ListSize first).
  Node Element(std::size_t k) const {
    return Node(value_[k], key_ + "[" + std::to_string(k) + "]", path_);
  }
  // The size of this list, `expected` its description for a message.
  std::size_t ListSize(const char* expected) const {
    if (!value_.is_array()) Fail(std::string("expected ") + expected + ", found " + Found(value_));
    return value_.size();
  }

  double Number(double min = -std::numeric_limits<double>::infinity()) const {
    if (!value_.is_number()) Fail("expected a number, found " + Found(value_));
    const double x = value_.get<double>();
    if (!std::isfinite(x)) Fail("expected a finite number, found " + Found(value_));
    if (x < min) Fail("expected a number >= " + FormatNumber(min) + ", found " + Found(value_));
    return x;
  }
  double Positive() const {
    const double x = Number();
    if (x <= 0.0) Fail("expected a number > 0, found " + Found(value_));
    return x;
  }
  std::int64_t Integer(std::int64_t min, std::int64_t max) const {
    const std::string expected =
        "expected an integer >= " + std::to_string(min) +
        (max < std::numeric_limits<std::int64_t>::max() ? " and <= " + std::to_string(max) : "");
    if (value_.is_number_float()) {
      Fail(expected + " (no decimal point or exponent), found " + Found(value_));
    }
    if (!value_.is_number_integer()) Fail(expected + ", found " + Found(value_));
    if (value_.is_number_unsigned() &&
        value_.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) {
      Fail(expected + ", found " + Found(value_));
    }
    const std::int64_t n = value_.get<std::int64_t>();
    if (n < min || n > max) Fail(expected + ", found " + Found(value_));
    return n;
  }
  int Int(int min) const { return static_cast<int>(Integer(min, std::numeric_limits<int>::max())); }
  std::uint64_t Unsigned() const {
    if (!value_.is_number_unsigned()) {
      Fail(std::string("expected an integer >= 0") +
           (value_.is_number_float() ? " (no decimal point or exponent)" : "") + ", found " +
           Found(value_));
    }
    return value_.get<std::uint64_t>();
  }
  const std::string& String() const {
    if (!value_.is_string()) Fail("expected a string, found " + Found(value_));
    return value_.get_ref<const std::string&>();
  }
  // One of `names` (each with ToString(parse(name)) == name), parsed by `parse`.
  template <typename Parse>
  auto Name(Parse parse, const char* names) const {
    const auto parsed = parse(String());
    if (!parsed) Fail(std::string("expected ") + names + ", found an unknown name");
    return *parsed;
  }

  std::vector<Eigen::Vector2d> Points() const {
    const std::size_t n = ListSize("a list of [r, z] points");
    std::vector<Eigen::Vector2d> points;
    points.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Node p = Element(k);
      if (p.ListSize("[r, z]") != 2) p.Fail("expected [r, z], found " + Found(p.value_));
      points.emplace_back(p.Element(0).Number(), p.Element(1).Number());
    }
    return points;
  }
  Eigen::Vector3d Vector3(const char* expected) const {
    if (ListSize(expected) != 3) {
      Fail(std::string("expected ") + expected + ", found " + Found(value_));
    }
    return {Element(0).Number(), Element(1).Number(), Element(2).Number()};
  }

 private:
  std::string Child(const char* name) const { return key_.empty() ? name : key_ + "." + name; }

  const Json& value_;
  std::string key_;
  const std::string& path_;
};

// The loops of a profile or half-profile object: rough/smoothed (the largest loop) and
// other_loops, `total_area` the area of them all as the file gives it.
std::vector<hpa::HpaLoop> ReadLoops(const Node& object, double total_area) {
  hpa::HpaLoop main;
  main.rough = object["rough"].Points();
  main.smoothed = object["smoothed"].Points();
  if (const std::optional<Node> lists = object.Find("lists_used")) main.lists = lists->Int(0);
  std::vector<hpa::HpaLoop> loops;  // the others first; the largest goes in front at the end
  double other_area = 0.0;
  if (const std::optional<Node> others = object.Find("other_loops")) {
    const std::size_t n = others->ListSize("a list of loops");
    for (std::size_t k = 0; k < n; ++k) {
      const Node other = others->Element(k);
      hpa::HpaLoop loop;
      loop.area_m2 = other["area_m2"].Number(0.0);
      loop.rough = other["rough"].Points();
      loop.smoothed = other["smoothed"].Points();
      other_area += loop.area_m2;
      loops.push_back(std::move(loop));
    }
  }
  const bool none = main.rough.empty() && main.smoothed.empty() && loops.empty();
  std::size_t count = none ? 0 : loops.size() + 1;
  if (const std::optional<Node> n = object.Find("loops")) {
    count = static_cast<std::size_t>(n->Integer(0, std::numeric_limits<std::int64_t>::max()));
    if (count == 0 && !none) {
      n->Fail("expected " + std::to_string(loops.size() + 1) +
              " (rough, smoothed or other_loops hold points), found 0");
    }
    if (count > 0 && count != loops.size() + 1) {
      n->Fail("expected " + std::to_string(loops.size() + 1) +
              " (one more than other_loops holds), found " + std::to_string(count));
    }
  }
  if (const std::optional<Node> status = object.Find("status")) {
    const char* expected = count == 0 ? "empty" : "ok";
    if (status->String() != expected) {
      status->Fail(std::string("expected \"") + expected + "\" for " + std::to_string(count) +
                   " loop(s), found another string");
    }
  }
  if (count == 0) return {};
  // The file gives the total and the other loops' areas; the largest loop has the rest.
  main.area_m2 = std::max(0.0, total_area - other_area);
  loops.insert(loops.begin(), std::move(main));
  return loops;
}

Eigen::Isometry3d ReadExactPose(const Node& node) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = node["xyz_m"].Vector3("[x, y, z] in m");
  const Node R = node["R"];
  if (R.ListSize("a 3 x 3 rotation matrix") != 3) R.Fail("expected 3 rows of a rotation matrix");
  for (int row = 0; row < 3; ++row) {
    X.linear().row(row) = R.Element(row).Vector3("a row [r0, r1, r2]").transpose();
  }
  constexpr double kOrthonormal = 1e-6;
  if (!(X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).isZero(kOrthonormal) ||
      X.linear().determinant() < 0.0) {
    R.Fail("expected a rotation matrix (orthonormal, determinant +1)");
  }
  return X;
}

Eigen::Vector2d ReadLimits(const Node& node) {
  if (node.ListSize("[min, max] in rad") != 2) node.Fail("expected [min, max] in rad");
  const Eigen::Vector2d l(node.Element(0).Number(), node.Element(1).Number());
  if (l.x() > l.y()) node.Fail("expected min <= max");
  return l;
}

hpa::ChainRecord ReadChain(const Node& chain) {
  hpa::ChainRecord record;
  record.format = chain["format"].String();
  if (const std::optional<Node> base = chain.Find("base_link")) record.base_link = base->String();
  if (const std::optional<Node> tip = chain.Find("tip_link")) record.tip_link = tip->String();
  record.hash = chain["hash"].String();
  record.X_FT = ReadExactPose(chain["X_FT"]);
  const Node limits = chain["limits_rad"];
  const std::size_t n = limits.ListSize("a list of [min, max] per joint");
  for (std::size_t k = 0; k < n; ++k) record.limits.push_back(ReadLimits(limits.Element(k)));
  const Node joints = chain["joints_at_zero"];
  if (joints.ListSize("a list of joints") != n) {
    joints.Fail("expected " + std::to_string(n) + " joints (as limits_rad lists), found " +
                std::to_string(joints.ListSize("a list of joints")));
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Node joint = joints.Element(k);
    hpa::ChainJointRecord j;
    j.axis_B = joint["axis_B"].Vector3("a unit axis [x, y, z]");
    j.point_B = joint["point_B"].Vector3("[x, y, z] in m");
    const Eigen::Vector2d l = ReadLimits(joint["limits_rad"]);
    j.q_min = l.x();
    j.q_max = l.y();
    record.joints.push_back(j);
  }
  record.X_BT0 = ReadExactPose(chain["X_BT0"]);
  return record;
}

// The path of the file `node["file"]` names beside the hpa.json at `path` (a file name, no
// folder: the maps travel with their hpa.json).
std::string FileBeside(const Node& node, const std::string& path) {
  const std::string& file = node["file"].String();
  if (file.empty() || std::filesystem::path(file).has_parent_path()) {
    node["file"].Fail("expected a file name beside the hpa.json, found a path");
  }
  return (std::filesystem::path(path).parent_path() / file).string();
}

// The performance map file named by `node` ("performance_map"), beside the hpa.json at `path`.
hpa::PerformanceGrid ReadMap(const Node& node, const std::string& path) {
  const std::string map_path = FileBeside(node, path);
  const std::int64_t bytes = node["bytes"].Integer(0, std::numeric_limits<std::int64_t>::max());
  const std::string& checksum = node["fnv1a64"].String();
  if (std::string why; !internal::IsRegularFile(map_path, &why)) {
    node.Fail("the performance map " + map_path + " is missing (" + why +
              "): copy it beside the hpa.json, or compute the HPA again");
  }
  std::ifstream in(map_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string data = text.str();
  if (!in && !in.eof()) throw InputError(map_path + ": cannot read the performance map");
  if (static_cast<std::int64_t>(data.size()) != bytes || Fnv1a64Hex(data) != checksum) {
    node.Fail(map_path + " is not the map this hpa.json was written with (expected " +
              std::to_string(bytes) + " bytes with checksum " + checksum + ", found " +
              std::to_string(data.size()) + " bytes with " + Fnv1a64Hex(data) +
              "): compute the HPA again");
  }
  return ParsePerformanceMap(data, map_path);
}

// The capability map named by `node` ("capability_map"), beside the hpa.json at `path`, refused
// unless its own header matches what `result` (read from that hpa.json) was computed for.
hpa::CapabilityMap ReadCapability(const Node& node, const std::string& path,
                                  const hpa::HpaResult& result) {
  const std::string map_path = FileBeside(node, path);
  CapabilityMapHeader expected = HeaderOf(result);
  expected.cell = node["cell"].Positive();
  expected.bins_per_side = node["bins_per_side"].Int(hpa::DirectionBins::kMinPerSide);
  hpa::CapabilityMap map = ReadCapabilityMap(map_path, expected).map;
  // What this file states of the map besides: its bin count, and a lattice of the reach the
  // performance map's implies (each has ceil(reach / cell) half rows: reach lies in
  // ((h - 1) cell, h cell] for both).
  if (const std::optional<Node> bins = node.Find("bins");
      bins && bins->Int(1) != map.bins().size()) {
    bins->Fail("expected " + std::to_string(map.bins().size()) + " (" +
               std::to_string(map.bins().per_side()) + " bins a side, squared), found " +
               std::to_string(bins->Int(1)));
  }
  if (result.grid.n_r() > 0) {
    const int hg = result.grid.n_r() - 1, hm = map.half_rows();
    const double cg = result.grid.cell(), cm = map.cell();
    const double lo = std::max((hg - 1) * cg, (hm - 1) * cm), hi = std::min(hg * cg, hm * cm);
    if (!(lo < hi + 1e-9)) {
      node.Fail("the capability map " + map_path + " has " + std::to_string(hm) + " half rows of " +
                FormatShortest(cm) + " m, which no reach within " + FormatShortest((hg - 1) * cg) +
                " and " + FormatShortest(hg * cg) + " m (the performance map's " +
                std::to_string(hg) + " half rows of " + FormatShortest(cg) +
                " m) gives: compute the HPA again");
    }
  }
  return map;
}

hpa::HpaProfile ReadProfile(const Node& p) {
  hpa::HpaProfile profile;
  profile.threshold = p["threshold"].Positive();
  if (!p.Find("front") || !p.Find("back")) {
    p.Fail("no front/back half-profiles (the file predates them: compute it again)");
  }
  profile.h = p["h"].Number();
  profile.points = p["points"].Integer(0, std::numeric_limits<std::int64_t>::max());
  profile.cells = p["cells"].Int(0);
  profile.area_m2 = p["area_m2"].Number(0.0);
  // Required once "chain" is present (ReadResult checks): both came in the same version.
  if (const std::optional<Node> coverage = p.Find("coverage")) {
    profile.coverage = coverage->Number(0.0);
    if (profile.coverage > 1.0) coverage->Fail("expected a share in [0, 1], found more than 1");
  }
  profile.loops = ReadLoops(p, profile.area_m2);
  const auto half = [](const Node& object) {
    return ReadLoops(object, object["area_m2"].Number(0.0));
  };
  profile.front = half(p["front"]);
  profile.back = half(p["back"]);
  return profile;
}

// The text of a parser's exception without nlohmann's "[json.exception.parse_error.101] "
// prefix, shortened (it may quote the last token read) and valid UTF-8.
std::string ExceptionText(const Json::exception& e) {
  std::string_view text = e.what();
  if (const std::size_t end = text.find("] ");
      text.starts_with("[json.exception.") && end != std::string_view::npos) {
    text.remove_prefix(end + 2);
  }
  constexpr std::size_t kMaxLength = 200;
  if (text.size() <= kMaxLength) return ValidUtf8(text);
  return ValidUtf8(text.substr(0, kMaxLength)) + "...";
}

Json Parse(const std::string& path) {
  internal::CheckReadableFile(path, "hpa.json file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open hpa.json file for reading");
  // The parser itself does not recurse, but nothing deeper than an hpa.json is kept.
  const Json::parser_callback_t limit_depth = [&path](int depth, Json::parse_event_t event, Json&) {
    if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) &&
        depth >= kMaxDepth) {
      throw InputError(path + ": lists and objects nested more than " + std::to_string(kMaxDepth) +
                       " deep: not an hpa.json");
    }
    return true;
  };
  try {
    return Json::parse(in, limit_depth);
  } catch (const Json::exception& e) {
    // parse_error, or out_of_range for a number beyond a double ("1e999").
    throw InputError(path + ": not valid JSON: " + ExceptionText(e));
  }
}

hpa::HpaResult ReadResult(const Json& json, const std::string& path) {
  const Node root(json, "", path);
  if (!json.is_object()) root.Fail("expected an hpa.json object {...}, found " + Found(json));
  hpa::HpaResult result;
  hpa::HpaOptions& o = result.options;
  result.robot = root["robot"].String();
  o.index = root[Key(kHpaIndex)].Name(robot::PerformanceIndexFromString,
                                      "yoshikawa, inverse_condition or min_singular");
  o.threshold_mode =
      root[Key(kHpaThresholdMode)].Name(hpa::ThresholdModeFromString, "relative or absolute");
  result.index_max = root["index_max"].Number(0.0);
  o.samples = root[Key(kHpaSamples)].Integer(1, std::numeric_limits<std::int64_t>::max());
  o.seed = root[Key(kHpaSeed)].Unsigned();
  o.cell = root[Key(kHpaCell)].Positive();
  o.lists = root[Key(kHpaLists)].Int(1);
  if (const std::optional<Node> fit = root.Find(Key(kHpaFit))) {
    o.fit = fit->Name(hpa::LineFitFromString, "tls or ols");
  }
  if (const std::optional<Node> kernel = root.Find("kernel")) {
    o.kernel = kernel->Name(hpa::SamplingKernelFromString, "fast or reference");
  }
  o.threads = 0;  // not stored
  if (const std::optional<Node> X_BH = root.Find("X_BH")) {
    const Eigen::Vector3d xyz = (*X_BH)["xyz"].Vector3("[x, y, z] in m");
    const Eigen::Vector3d rpy = (*X_BH)["rpy"].Vector3("[roll, pitch, yaw] in degrees");
    result.X_BH = robot::PoseFromXyzRpy(xyz, rpy / kDegPerRad);
  }
  if (const std::optional<Node> sense = root.Find("joint1_sense")) {
    result.joint1_sense = static_cast<int>(sense->Integer(-1, 1));
    if (result.joint1_sense == 0) sense->Fail("expected 1 or -1, found 0");
  }
  const Node profiles = root["profiles"];
  const std::size_t n = profiles.ListSize("a list of profiles");
  if (n == 0) profiles.Fail("expected at least one profile, found none");
  o.thresholds.clear();
  for (std::size_t k = 0; k < n; ++k) {
    result.profiles.push_back(ReadProfile(profiles.Element(k)));
    o.thresholds.push_back(result.profiles.back().threshold);
  }
  // After the profiles, so that a broken file's first error stays where it was; an older file
  // is told to be computed again rather than read without what the region was made for.
  const std::optional<Node> chain = root.Find("chain");
  if (!chain) {
    root.Fail(
        "no \"chain\" (the robot, tool and limits it was computed for): the file predates "
        "them; compute it again with workcell hpa");
  }
  result.chain = ReadChain(*chain);
  if (const std::optional<Node> map = root.Find("performance_map")) {
    result.grid = ReadMap(*map, path);
    if (result.grid.cell() != o.cell) {
      (*map).Fail("the map's cell (" + FormatShortest(result.grid.cell()) +
                  " m) is not the file's cell (" + FormatShortest(o.cell) + " m)");
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!profiles.Element(k).Find("coverage")) profiles.Element(k)["coverage"];  // missing key
  }
  if (const std::optional<Node> node = root.Find("capability_map")) {
    result.capability = ReadCapability(*node, path, result);
    o.map_bins = result.capability->bins().per_side();
    o.map_cell = result.capability->cell();
  }
  if (const std::optional<Node> node = root.Find("process")) {
    hpa::ProcessHpa process;
    process.cone.axis_H = (*node)["tool_axis"].Vector3("[x, y, z], a unit vector in H");
    process.cone.tilt = (*node)["tilt_deg"].Number(0.0) / kDegPerRad;
    std::string why;
    if (!process.cone.IsValid(&why)) (*node).Fail(why);
    process.sampling =
        (*node)["sampling"].Name(hpa::ConeSamplingFromString, "conditioned or rejection");
    process.drawn = (*node)["drawn"].Integer(1, std::numeric_limits<std::int64_t>::max());
    process.accepted = (*node)["accepted"].Integer(0, process.drawn);
    process.index_max = (*node)["index_max"].Number(0.0);
    const Node list = (*node)["profiles"];
    if (list.ListSize("a list of profiles") != n) {
      list.Fail("expected one process profile per threshold (" + std::to_string(n) + "), found " +
                std::to_string(list.ListSize("a list of profiles")));
    }
    for (std::size_t k = 0; k < n; ++k) {
      process.profiles.push_back(ReadProfile(list.Element(k)));
      if (process.profiles.back().threshold != result.profiles[k].threshold) {
        list.Element(k)["threshold"].Fail("expected the threshold of profile " +
                                          std::to_string(k + 1) + ", " +
                                          FormatShortest(result.profiles[k].threshold));
      }
    }
    result.options.tool_cone = process.cone;
    result.options.cone_sampling = process.sampling;
    result.process = std::move(process);
  }
  return result;
}

}  // namespace

namespace {

OrderedJson ProfilesJson(const std::vector<hpa::HpaProfile>& list) {
  OrderedJson profiles = OrderedJson::array();
  for (const hpa::HpaProfile& profile : list) {
    OrderedJson p;
    p["threshold"] = profile.threshold;
    p["h"] = profile.h;
    p["points"] = profile.points;
    p["cells"] = profile.cells;
    p["area_m2"] = profile.area_m2;
    p["coverage"] = profile.coverage;
    WriteLoops(&p, profile.loops, false);
    WriteLoops(&p["front"], profile.front, true);
    WriteLoops(&p["back"], profile.back, true);
    profiles.push_back(std::move(p));
  }
  return profiles;
}

}  // namespace

std::string HpaJson(const hpa::HpaResult& result) {
  const hpa::HpaOptions& o = result.options;
  OrderedJson json;
  json["robot"] = result.robot;
  json[Key(kHpaIndex)] = ToString(o.index);
  json[Key(kHpaThresholdMode)] = ToString(o.threshold_mode);
  json["index_max"] = result.index_max;
  json[Key(kHpaSamples)] = o.samples;
  json[Key(kHpaSeed)] = o.seed;
  json[Key(kHpaCell)] = o.cell;
  json[Key(kHpaLists)] = o.lists;
  json[Key(kHpaFit)] = ToString(o.fit);
  json["kernel"] = ToString(o.kernel);
  if (result.X_BH.matrix() != Eigen::Matrix4d::Identity()) {
    // The (r, z) plane is the HPA frame H's, not B's: say where H is (absent when H = B).
    const Eigen::Vector3d xyz = result.X_BH.translation();
    Eigen::Vector3d rpy = robot::RpyFromRotation(result.X_BH.linear()) * kDegPerRad;
    // Angles in (-180, 180]: a half turn reads 180 whatever the sign of a zero in the matrix.
    for (int e = 0; e < 3; ++e) {
      if (rpy[e] <= -180.0 + 1e-9) rpy[e] += 360.0;
    }
    json["X_BH"]["xyz"] = {xyz.x(), xyz.y(), xyz.z()};
    json["X_BH"]["rpy"] = {rpy.x(), rpy.y(), rpy.z()};
  }
  if (result.joint1_sense < 0) {
    // Joint 1 turns about -z: the profiles reach the azimuths [-q1_max, -q1_min].
    json["joint1_sense"] = -1;
  }
  json["chain"] = ChainJson(result.chain);
  if (result.has_grid()) {
    // The performance map (what `max_index` needs) is too large for JSON: a binary file beside.
    const std::string map = PerformanceMapBytes(result.grid);
    json["performance_map"]["file"] = std::string(kPerformanceMapFile);
    json["performance_map"]["bytes"] = static_cast<std::int64_t>(map.size());
    json["performance_map"]["fnv1a64"] = Fnv1a64Hex(map);
  }
  if (result.capability.has_value()) {
    // The 4D capability map (io/src/capability_map_file.h): a binary file beside, with a header of
    // its own that reading checks against this file's chain and sampling.
    const hpa::CapabilityMap& map = *result.capability;
    OrderedJson& c = json["capability_map"];
    c["file"] = std::string(kCapabilityMapFile);
    c["cell"] = map.cell();
    c["bins_per_side"] = map.bins().per_side();
    c["bins"] = map.bins().size();
    c["bin_area_sr"] = map.bins().bin_area_sr();
  }
  json["profiles"] = ProfilesJson(result.profiles);
  if (result.process.has_value()) {
    // The process HPA: the condition, what was drawn and kept, and its profiles at the same h.
    const hpa::ProcessHpa& process = *result.process;
    OrderedJson& p = json["process"];
    p["tool_axis"] = Vector3Json(process.cone.axis_H);
    p["tilt_deg"] = process.cone.tilt * kDegPerRad;
    p["sampling"] = ToString(process.sampling);
    p["drawn"] = process.drawn;
    p["accepted"] = process.accepted;
    p["index_max"] = process.index_max;
    p["profiles"] = ProfilesJson(process.profiles);
  }
  return WriteJson(json, HpaNumbers());
}

hpa::HpaResult ReadHpaJson(const std::string& path) {
  const Json json = Parse(path);
  try {
    return ReadResult(json, path);
  } catch (const Json::exception& e) {
    // Every access above checks its type first; should one not, the file is still named.
    throw InputError(path + ": unexpected content: " + ExceptionText(e));
  }
}

placement::HpaProfileSet ReadHpaProfile(const std::string& path, double threshold) {
  return ReadHpaProfile(ReadHpaJson(path), path, threshold);
}

placement::HpaProfileSet ReadHpaProfile(const hpa::HpaResult& result, const std::string& path,
                                        double threshold) {
  if (hpa::FindProfile(result, threshold) == nullptr) {
    std::string available;
    for (const hpa::HpaProfile& p : result.profiles) {
      available += (available.empty() ? "" : ", ") + FormatShortest(p.threshold);
    }
    throw InputError(path + ": profiles: no profile for threshold " + FormatShortest(threshold) +
                     " (the file holds: " + available + ")");
  }
  return placement::ProfileSetFromResult(result, threshold);
}

}  // namespace workcell::io

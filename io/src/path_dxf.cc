#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "path_formats.h"
#include "workcell/common/input_error.h"

namespace workcell::io::internal {
namespace {

/// The DXF "arbitrary axis algorithm": the rotation from an entity's object coordinate system
/// (OCS, given by its extrusion direction) to world coordinates. LWPOLYLINE and 2D POLYLINE
/// vertices are in the OCS; a drawing mirrored in CAD has extrusion (0, 0, -1).
Eigen::Matrix3d OcsToWcs(const Eigen::Vector3d& extrusion) {
  const Eigen::Vector3d n = extrusion.normalized();
  constexpr double kLimit = 1.0 / 64.0;
  const Eigen::Vector3d ax = (std::abs(n.x()) < kLimit && std::abs(n.y()) < kLimit)
                                 ? Eigen::Vector3d::UnitY().cross(n).normalized()
                                 : Eigen::Vector3d::UnitZ().cross(n).normalized();
  const Eigen::Vector3d ay = n.cross(ax).normalized();
  Eigen::Matrix3d r;
  r << ax, ay, n;
  return r;
}

/// The most vertices, knots, control points or fit points one entity may declare. dxflib sizes
/// an entity's arrays by the count the file gives before it reads a single vertex
/// (`new double[4 * count]` in int arithmetic for an LWPOLYLINE, 3 * count for a SPLINE's
/// control and fit points and a LEADER's vertices), so a larger count overflows that product or
/// exhausts memory. Ten million vertices is far beyond any CAD path.
constexpr long kMaxDeclaredCount = 10'000'000;

/// What dxflib allocates from: the group codes that declare an entity's counts, by the entity
/// kind dxflib is reading; nullptr for any other group.
const char* DeclaredCount(const std::string& kind, unsigned int code) {
  if (kind == "LWPOLYLINE" && code == 90) return "vertex count";
  if (kind == "SPLINE" && code == 72) return "knot count";
  if (kind == "SPLINE" && code == 73) return "control point count";
  if (kind == "SPLINE" && code == 74) return "fit point count";
  if (kind == "LEADER" && code == 76) return "vertex count";
  // A polygon mesh's vertex counts and a smooth surface's densities: dxflib passes 71 and 72 on
  // as DL_PolylineData::m and n, counts a reader would allocate by.
  if (kind == "POLYLINE" && code >= 71 && code <= 74) return "mesh count";
  return nullptr;
}

/// Receives dxflib's callbacks. dxflib gives no line numbers and parses numbers leniently
/// ("abc" reads as 0, "1,5" as 1.5), so processCodeValuePair, which sees every group before the
/// entity it belongs to is reported, counts lines and checks the numbers itself. dxflib reports
/// an entity when it reads the group 0 of the next one, so the entity being reported is always
/// `previous_`, and `current_` is the one after it.
///
/// processCodeValuePair also sees each group before dxflib acts on it, so it rejects, by
/// throwing, the groups that dxflib would fail on: counts that overflow its arrays, a comment it
/// cannot parse (LoadDxfPaths runs dxflib's read loop itself so that nothing leaks when a
/// callback throws).
class DxfReader : public DL_CreationAdapter {
 public:
  DxfReader(std::string path, double length_scale)
      : path_(std::move(path)), length_scale_(length_scale) {}

  void processCodeValuePair(unsigned int code, const std::string& value) override {
    ++groups_;
    const int line = 2 * groups_;  // every group is a code line and a value line
    GuardDxflib(code, value, line);
    const std::string_view text = Trim(value);
    if (code == 0) {
      previous_ = current_;
      current_ = Entity{std::string(text), line - 1, 0, 0};
      if (text == "SECTION") {
        expect_section_name_ = true;
      } else if (text == "ENDSEC") {
        section_.clear();
      } else if (section_ == "ENTITIES" && text != "VERTEX" && text != "SEQEND") {
        ++found_[std::string(text)];
      }
      return;
    }
    if (code == 2 && expect_section_name_) {
      section_ = std::string(text);
      expect_section_name_ = false;
      return;
    }
    if (code == 10) ++current_.vertex_groups;
    if (code == 70 && ParseInt(text)) {
      std::from_chars(text.data() + (text.front() == '+' ? 1 : 0), text.data() + text.size(),
                      current_.flags);
    }
    if (in_block_ || !IsPathEntity(current_.kind)) return;
    const bool is_real = (code >= 10 && code <= 59) || (code >= 210 && code <= 239);
    const bool is_int = code >= 60 && code <= 99;
    const auto place = [&] {
      return path_ + ": line " + std::to_string(line) + ": " + current_.kind +
             " starting at line " + std::to_string(current_.line) + ": group code " +
             std::to_string(code);
    };
    if (is_real) {
      double number = 0.0;
      const NumberStatus status = ParseDouble(text, &number);
      if (status != NumberStatus::kOk) {
        Fail(place() +
             (status == NumberStatus::kNotFinite ? ": expected a finite number, found "
                                                 : ": expected a number, found ") +
             Quote(value));
      }
    } else if (is_int && !ParseInt(text)) {
      Fail(place() + ": expected an integer, found " + Quote(value));
    }
  }

  void addBlock(const DL_BlockData& /*data*/) override {
    FinishPolyline();
    in_block_ = true;
  }

  void endBlock() override { in_block_ = false; }

  void addLine(const DL_LineData& data) override {
    FinishPolyline();
    if (in_block_) return;  // block definitions are only drawn through INSERT, not expanded here
    placement::Polyline polyline;
    polyline.name = NameFor(getAttributes().getLayer());
    polyline.points_P.push_back(Eigen::Vector3d(data.x1, data.y1, data.z1) * length_scale_);
    polyline.points_P.push_back(Eigen::Vector3d(data.x2, data.y2, data.z2) * length_scale_);
    polylines_.push_back(std::move(polyline));
  }

  void addPolyline(const DL_PolylineData& data) override {
    FinishPolyline();
    if (in_block_) return;
    const bool lightweight = previous_.kind == "LWPOLYLINE";
    // Flags 16 and 64 are polygon and polyface meshes: surfaces, not paths.
    if (!lightweight && (data.flags & (16 | 64)) != 0) {
      --found_["POLYLINE"];
      ++found_["POLYLINE mesh"];
      return;
    }
    OpenPolyline open;
    open.kind = previous_.kind;
    open.line = previous_.line;
    open.layer = getAttributes().getLayer();
    open.expected_vertices = lightweight ? previous_.vertex_groups : -1;
    open.three_d = !lightweight && (data.flags & 8) != 0;
    open.polyline.name = NameFor(open.layer);
    open.polyline.closed = (data.flags & 1) != 0;
    if (!open.three_d) {
      // dxflib puts an LWPOLYLINE's group 38 in DL_PolylineData::elevation, but a 2D POLYLINE's
      // elevation is its group 30, which dxflib only passes on as the extrusion's elevation.
      open.elevation = lightweight ? data.elevation : getExtrusion()->getElevation();
      double direction[3];
      getExtrusion()->getDirection(direction);
      const Eigen::Vector3d extrusion(direction[0], direction[1], direction[2]);
      if (!(extrusion.norm() > 0.0)) {
        Fail(path_ + ": " + Place(open) +
             ": expected a non-zero extrusion direction (group codes 210, 220, 230)");
      }
      open.ocs_to_wcs = OcsToWcs(extrusion);
    }
    open_ = std::move(open);
  }

  void addVertex(const DL_VertexData& data) override {
    if (!open_) return;
    // A spline-fit POLYLINE also lists its spline frame control points (vertex flag 16), which
    // are not on the curve.
    if (previous_.kind == "VERTEX" && (previous_.flags & 16) != 0) return;
    Eigen::Vector3d p(data.x, data.y, data.z);
    if (!open_->three_d) {
      // A 2D vertex's z is the entity's elevation; the vertex's own group 30 is not used.
      p = open_->ocs_to_wcs * Eigen::Vector3d(data.x, data.y, open_->elevation);
    }
    open_->polyline.points_P.push_back(p * length_scale_);
    open_->bulges.push_back(data.bulge);
  }

  void endSequence() override { FinishPolyline(); }

  /// The polylines read, or throws the first problem found.
  std::vector<placement::Polyline> Result() {
    FinishPolyline();
    if (polylines_.empty()) {
      std::string found;
      for (const auto& [kind, count] : found_) {
        if (count <= 0) continue;
        found += (found.empty() ? "" : ", ") + std::to_string(count) + " " + kind;
      }
      std::string hint;
      if (found_.count("INSERT") != 0 && found_["INSERT"] > 0) {
        hint = " (paths inside blocks are not read: explode the INSERTs)";
      }
      throw InputError(path_ + ": ENTITIES: expected at least one LINE, LWPOLYLINE or POLYLINE " +
                       "entity, found " + (found.empty() ? "none" : found) + hint);
    }
    return std::move(polylines_);
  }

 private:
  struct Entity {
    std::string kind;
    int line = 0;           // line of the entity's group 0
    int flags = 0;          // group 70
    int vertex_groups = 0;  // number of group 10s (an LWPOLYLINE's vertices)
  };

  struct OpenPolyline {
    placement::Polyline polyline;
    std::string kind;
    std::string layer;
    int line = 0;
    int expected_vertices = -1;
    bool three_d = false;
    double elevation = 0.0;
    Eigen::Matrix3d ocs_to_wcs = Eigen::Matrix3d::Identity();
    std::vector<double> bulges;
  };

  /// Throws for a group that dxflib would fail on, before dxflib reads it. dxflib switches entity
  /// kind at every group 0 or 9 whose value is exactly a kind it knows, whatever the section:
  /// `dxflib_kind_` follows it the same way.
  void GuardDxflib(unsigned int code, const std::string& value, int line) {
    if (code == 999 && value == "dxflib") {
      // dxflib reads the version after a comment "dxflib " with substr(7), which throws
      // std::out_of_range when nothing follows.
      throw InputError(path_ + ": line " + std::to_string(line) + ": group code 999: expected " +
                       "a dxflib version after the comment 'dxflib' (dxflib cannot read it)");
    }
    if (code == 0 || code == 9) {
      dxflib_kind_ = value;
      dxflib_kind_line_ = line - 1;
      return;
    }
    if (const char* what = DeclaredCount(dxflib_kind_, code)) {
      // dxflib reads the count with strtol and keeps it in an int.
      errno = 0;
      const long count = std::strtol(value.c_str(), nullptr, 10);
      if (errno == ERANGE || count < 0 || count > kMaxDeclaredCount) {
        throw InputError(path_ + ": line " + std::to_string(line) + ": " + dxflib_kind_ +
                         " starting at line " + std::to_string(dxflib_kind_line_) +
                         ": group code " + std::to_string(code) + " (" + what +
                         "): expected 0 to " + std::to_string(kMaxDeclaredCount) +
                         " per entity, found " + Quote(value));
      }
    }
  }

  static bool IsPathEntity(const std::string& kind) {
    return kind == "LINE" || kind == "LWPOLYLINE" || kind == "POLYLINE" || kind == "VERTEX";
  }

  /// "<file>:<layer>"; an entity without a layer (group 8) names only the file.
  std::string NameFor(const std::string& layer) const {
    return layer.empty() ? path_ : path_ + ":" + layer;
  }

  static std::string Place(const OpenPolyline& open) {
    return open.kind + " at line " + std::to_string(open.line) + " on layer " + Quote(open.layer);
  }

  [[noreturn]] static void Fail(const std::string& message) { throw InputError(message); }

  void FinishPolyline() {
    if (!open_) return;
    OpenPolyline open = std::move(*open_);
    open_.reset();
    const std::size_t n = open.polyline.points_P.size();
    if (open.expected_vertices >= 0 && static_cast<std::size_t>(open.expected_vertices) != n) {
      // dxflib sizes an LWPOLYLINE by its group 90 and silently keeps only the last vertices.
      Fail(path_ + ": " + Place(open) + ": expected " + std::to_string(open.expected_vertices) +
           " vertices (group 10s), dxflib read " + std::to_string(n) +
           " (group 90 does not match the vertex count)");
    }
    if (n < 2) {
      Fail(path_ + ": " + Place(open) + ": expected at least 2 vertices, found " +
           std::to_string(n));
    }
    // A vertex's bulge makes the segment to the next vertex a circular arc.
    const std::size_t segments = open.polyline.closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) {
      if (open.bulges[i] != 0.0) {
        std::ostringstream bulge;
        bulge << open.bulges[i];
        Fail(path_ + ": " + Place(open) + ": vertex " + std::to_string(i + 1) +
             ": expected straight segments, found an arc (bulge " + bulge.str() +
             "); convert arcs to line segments in the CAD tool");
      }
    }
    DropRepeatedStart(&open.polyline);
    polylines_.push_back(std::move(open.polyline));
  }

  std::string path_;
  double length_scale_;
  int groups_ = 0;
  Entity current_;
  Entity previous_;
  std::string section_;
  bool expect_section_name_ = false;
  bool in_block_ = false;
  std::map<std::string, int> found_;  // entity kinds in ENTITIES, for the "no paths" message
  std::optional<OpenPolyline> open_;
  std::vector<placement::Polyline> polylines_;
  std::string dxflib_kind_;  // the entity kind dxflib is reading: the last group 0 or 9's value
  int dxflib_kind_line_ = 0;
};

}  // namespace

std::vector<placement::Polyline> LoadDxfPaths(const std::string& path, double length_scale) {
  {
    // dxflib reads ASCII DXF only and would report a binary DXF as empty.
    constexpr char kBinarySentinel[] = "AutoCAD Binary DXF";
    char head[sizeof kBinarySentinel - 1] = {};
    std::ifstream in(path, std::ios::binary);
    in.read(head, sizeof head);
    if (in && std::memcmp(head, kBinarySentinel, sizeof head) == 0) {
      throw InputError(path + ": expected an ASCII DXF, found a binary DXF (save as ASCII DXF)");
    }
  }
  // DL_Dxf::in(path) would leave its FILE open when a callback throws, so the file is opened
  // here and dxflib's read loop run as in() runs it. in() also resets the parser's state, which
  // DL_Dxf's constructor leaves unset: in() on an empty stream does that and reads nothing.
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rt"),
                                                             &std::fclose);
  if (!file) {
    throw InputError(path + ": expected an ASCII DXF file, found unreadable or non-DXF content");
  }
  DxfReader reader(path, length_scale);
  DL_Dxf dxf;
  std::istringstream nothing;
  dxf.in(nothing, &reader);
  while (dxf.readDxfGroups(file.get(), &reader)) {
  }
  return reader.Result();
}

}  // namespace workcell::io::internal

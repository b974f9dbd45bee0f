#include "workcell/io/path_file.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "file_util.h"
#include "workcell/common/check.h"
#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

using internal::AssimpFormats;
using internal::CheckReadableFile;
using internal::LowerExtension;
using internal::ToEigen;

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Helpers shared by the three readers.

/// `text` quoted for an error message: at most 60 characters, control bytes and non-ASCII bytes
/// shown as '?' so that a binary file read by mistake cannot garble the terminal.
std::string Quote(std::string_view text) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

std::string_view Trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

enum class NumberStatus { kOk, kNotANumber, kNotFinite };

/// Parses all of `text` (already trimmed) as a double. std::from_chars ignores the locale and
/// reports partial parses, which std::stod and atof do not. It accepts "inf" and "nan", which
/// come back as kNotFinite, as does a value outside the double range.
NumberStatus ParseDouble(std::string_view text, double* value) {
  // from_chars rejects a leading '+', which spreadsheets and CAD exports do write.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  if (ec == std::errc::result_out_of_range && ptr == end) return NumberStatus::kNotFinite;
  if (ec != std::errc() || ptr != end) return NumberStatus::kNotANumber;
  return std::isfinite(*value) ? NumberStatus::kOk : NumberStatus::kNotFinite;
}

bool ParseInt(std::string_view text) {
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  long long value = 0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

/// Drops the repeated first vertex of a polyline that is closed by repeating it, so that every
/// vertex appears once and the closing segment is implied by `closed`.
void DropRepeatedStart(placement::Polyline* polyline) {
  std::vector<Eigen::Vector3d>& p = polyline->points_P;
  if (polyline->closed && p.size() > 2 && p.back() == p.front()) p.pop_back();
}

// ---------------------------------------------------------------------------------------------
// CSV.

constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

std::vector<std::string_view> SplitFields(std::string_view row) {
  std::vector<std::string_view> fields;
  for (;;) {
    const std::size_t comma = row.find(',');
    fields.push_back(Trim(row.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    row.remove_prefix(comma + 1);
  }
}

/// True when `field` begins like a number, "1;2;3" and "2.5mm" included.
bool StartsNumeric(std::string_view field) {
  if (field.size() > 1 && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const std::from_chars_result result =
      std::from_chars(field.data(), field.data() + field.size(), value);
  return result.ptr != field.data();
}

/// A header row is the first non-blank row when none of its fields begins like a number, so
/// that a malformed first data row such as "1,2" or "1;2;3" is reported rather than skipped.
bool LooksLikeHeader(const std::vector<std::string_view>& fields) {
  return std::none_of(fields.begin(), fields.end(), StartsNumeric);
}

std::vector<placement::Polyline> LoadCsv(const std::string& path, double length_scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open path file for reading");
  placement::Polyline polyline;
  polyline.name = path;
  std::string line;
  int line_number = 0;
  bool seen_row = false;
  while (std::getline(in, line)) {
    ++line_number;
    std::string_view row = line;
    // A UTF-8 byte order mark, as spreadsheet programs write it.
    if (line_number == 1 && row.substr(0, 3) == "\xEF\xBB\xBF") row.remove_prefix(3);
    row = Trim(row);
    if (row.empty()) continue;
    const std::vector<std::string_view> fields = SplitFields(row);
    const bool first_row = !seen_row;
    seen_row = true;
    if (first_row && LooksLikeHeader(fields)) continue;
    const std::string place = path + ": line " + std::to_string(line_number) + ": ";
    if (fields.size() != 3) {
      throw InputError(place + "expected three numbers x,y,z, found " +
                       std::to_string(fields.size()) + (fields.size() == 1 ? " field" : " fields") +
                       " in " + Quote(row));
    }
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) {
      switch (ParseDouble(fields[i], &p[i])) {
        case NumberStatus::kOk:
          break;
        case NumberStatus::kNotANumber:
          throw InputError(place + "expected a number for " + kAxisNames[i] + ", found " +
                           Quote(fields[i]) + " in " + Quote(row));
        case NumberStatus::kNotFinite:
          throw InputError(place + "expected a finite number for " + kAxisNames[i] + ", found " +
                           Quote(fields[i]) + " in " + Quote(row));
      }
    }
    polyline.points_P.push_back(p * length_scale);
  }
  if (in.bad()) throw InputError(path + ": read error after line " + std::to_string(line_number));
  if (polyline.points_P.size() < 2) {
    throw InputError(path + ": expected at least 2 points (x,y,z rows), found " +
                     std::to_string(polyline.points_P.size()));
  }
  // A CSV has no closed flag: a last row repeating the first is how a loop is written.
  if (polyline.points_P.size() > 3 && polyline.points_P.back() == polyline.points_P.front()) {
    polyline.closed = true;
    DropRepeatedStart(&polyline);
  }
  return {std::move(polyline)};
}

// ---------------------------------------------------------------------------------------------
// DXF through dxflib.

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

/// Receives dxflib's callbacks. dxflib gives no line numbers and parses numbers leniently
/// ("abc" reads as 0, "1,5" as 1.5), so processCodeValuePair, which sees every group before the
/// entity it belongs to is reported, counts lines and checks the numbers itself. dxflib reports
/// an entity when it reads the group 0 of the next one, so the entity being reported is always
/// `previous_`, and `current_` is the one after it.
class DxfReader : public DL_CreationAdapter {
 public:
  DxfReader(std::string path, double length_scale)
      : path_(std::move(path)), length_scale_(length_scale) {}

  void processCodeValuePair(unsigned int code, const std::string& value) override {
    ++groups_;
    const int line = 2 * groups_;  // every group is a code line and a value line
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
      } else {
        open.ocs_to_wcs = OcsToWcs(extrusion);
      }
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
    if (!error_.empty()) throw InputError(error_);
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

  void Fail(const std::string& message) {
    // Throwing through dxflib would leak its FILE*: keep the first problem, throw at the end.
    if (error_.empty()) error_ = message;
  }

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
      return;
    }
    if (n < 2) {
      Fail(path_ + ": " + Place(open) + ": expected at least 2 vertices, found " +
           std::to_string(n));
      return;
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
        return;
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
  std::string error_;
};

std::vector<placement::Polyline> LoadDxf(const std::string& path, double length_scale) {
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
  DxfReader reader(path, length_scale);
  DL_Dxf dxf;
  if (!dxf.in(path, &reader)) {
    throw InputError(path + ": expected an ASCII DXF file, found unreadable or non-DXF content");
  }
  return reader.Result();
}

// ---------------------------------------------------------------------------------------------
// Mesh formats through assimp.

/// assimp's placeholder names, which name nothing the user wrote.
bool IsPlaceholderName(const std::string& name) {
  return name.empty() || name == "defaultobject" || name.front() == '<';
}

struct Chain {
  std::vector<unsigned int> indices;
  bool closed = false;
};

/// Joins the 2-index faces of one mesh, in file order, into chains: a segment continues the
/// current chain when it shares the chain's last vertex (either way round); a chain that comes
/// back to its first vertex is closed and ends there.
std::vector<Chain> ChainSegments(const std::vector<std::pair<unsigned int, unsigned int>>& segs) {
  std::vector<Chain> chains;
  Chain chain;
  const auto flush = [&] {
    if (!chain.indices.empty()) chains.push_back(std::move(chain));
    chain = Chain();
  };
  for (auto [a, b] : segs) {
    if (a == b) continue;  // a zero-length segment joins nothing
    if (!chain.indices.empty()) {
      const unsigned int tail = chain.indices.back();
      if (b == tail) std::swap(a, b);
      if (a != tail && chain.indices.size() == 2 &&
          (a == chain.indices.front() || b == chain.indices.front())) {
        // The first segment of the chain was written the other way round.
        std::reverse(chain.indices.begin(), chain.indices.end());
        if (b == chain.indices.back()) std::swap(a, b);
      }
      if (a == chain.indices.back()) {
        if (b == chain.indices.front() && chain.indices.size() >= 3) {
          chain.closed = true;
          flush();
        } else {
          chain.indices.push_back(b);
        }
        continue;
      }
      flush();
    }
    chain.indices = {a, b};
  }
  flush();
  return chains;
}

struct AssimpPathWalk {
  const std::string& path;
  const aiScene& scene;
  double length_scale;
  std::vector<placement::Polyline> polylines;
  bool any_lines = false;

  void Walk(const aiNode& node, const Eigen::Matrix4d& parent_T) {
    const Eigen::Matrix4d T = parent_T * ToEigen(node.mTransformation);
    for (unsigned int k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
      std::vector<std::pair<unsigned int, unsigned int>> segments;
      for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices == 2) segments.emplace_back(face.mIndices[0], face.mIndices[1]);
      }
      if (segments.empty()) continue;
      any_lines = true;
      const std::string mesh_name = mesh.mName.C_Str();
      const std::string node_name = node.mName.C_Str();
      const std::string own_name = !IsPlaceholderName(mesh_name)   ? mesh_name
                                   : !IsPlaceholderName(node_name) ? node_name
                                                                   : std::string();
      const std::string name = own_name.empty() ? path : path + ":" + own_name;
      for (const Chain& chain : ChainSegments(segments)) {
        placement::Polyline polyline;
        polyline.name = name;
        polyline.closed = chain.closed;
        for (unsigned int i : chain.indices) {
          const aiVector3D& v = mesh.mVertices[i];
          const Eigen::Vector3d p = (T * Eigen::Vector4d(v.x, v.y, v.z, 1.0)).head<3>();
          if (!p.allFinite()) {
            throw InputError(path + ": mesh " + Quote(own_name) + ": vertex " + std::to_string(i) +
                             ": expected finite coordinates");
          }
          polyline.points_P.push_back(p * length_scale);
        }
        polylines.push_back(std::move(polyline));
      }
    }
    for (unsigned int c = 0; c < node.mNumChildren; ++c) Walk(*node.mChildren[c], T);
  }
};

std::vector<placement::Polyline> LoadAssimp(Assimp::Importer& importer, const std::string& path,
                                 double length_scale) {
  // Keep a COLLADA file's own axes, as for OBJ and STL: the part frame is the file's frame.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // No aiProcess_Triangulate or SortByPType: line elements must stay 2-index faces, and
  // JoinIdenticalVertices makes consecutive segments share their vertex index.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    const std::string why = importer.GetErrorString();
    // aiProcess_ValidateDataStructure turns the empty scene that bytes which are no mesh give
    // into this message.
    if (why.find("mNumMeshes is 0") != std::string::npos) {
      throw InputError(path + ": expected a mesh file with line elements, found no meshes " +
                       "(is it really a " + LowerExtension(path) + " file?)");
    }
    throw InputError(path + ": expected a mesh file with line elements, assimp could not read " +
                     "it: " + why);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw InputError(path + ": expected a complete mesh file, assimp read an incomplete scene");
  }
  if (scene->mNumMeshes == 0 || scene->mRootNode == nullptr) {
    throw InputError(path + ": expected a mesh file with line elements, found no meshes");
  }
  AssimpPathWalk walk{path, *scene, length_scale, {}, false};
  walk.Walk(*scene->mRootNode, Eigen::Matrix4d::Identity());
  if (!walk.any_lines) {
    throw InputError(path + ": no line elements (paths need OBJ 'l' lines, a DXF or a CSV); " +
                     "found only faces or points");
  }
  return std::move(walk.polylines);
}

}  // namespace

std::vector<placement::Polyline> LoadPaths(const std::string& path, double length_scale) {
  WORKCELL_CHECK(length_scale > 0.0 && std::isfinite(length_scale));
  const std::string ext = LowerExtension(path);
  if (ext == ".csv" || ext == ".dxf") {
    CheckReadableFile(path, "path file");
    return ext == ".csv" ? LoadCsv(path, length_scale) : LoadDxf(path, length_scale);
  }
  // The extension is checked before the file, so that a typo in it is reported as such.
  Assimp::Importer importer;
  if (ext.empty() || !importer.IsExtensionSupported(ext.c_str())) {
    throw InputError(path + ": expected a path file .csv, .dxf or a mesh format assimp reads (" +
                     AssimpFormats(importer) + "), found " +
                     (ext.empty() ? std::string("no extension") : "extension " + Quote(ext)));
  }
  CheckReadableFile(path, "path file");
  return LoadAssimp(importer, path, length_scale);
}

}  // namespace workcell::io

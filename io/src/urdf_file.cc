// The URDF reader (urdfdom, and tinyxml for what urdfdom does not say):
// the chain from the base link to the tip link compiled into RevoluteJoints, and the collision
// meshes' files and poses as plain data.
#include "urdf_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ros_package.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <numbers>
#pragma GCC diagnostic pop

#include "workcell/common/input_error.h"
#include "workcell/robot/kinematics.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;
// How many link names an unknown-link message lists.
constexpr std::size_t kListedLinks = 12;

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string ReadText(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(path + ": cannot read the URDF file (" +
                     (fs::exists(path, ec) ? "not a regular file" : "no such file") + ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path + ": cannot read the URDF file");
  return text.str();
}

// How deeply XML elements may nest. TinyXML parses and frees elements recursively, so a
// deeply nested file would overflow the stack; a URDF nests five levels.
constexpr int kMaxXmlDepth = 1000;

// Throws unless the elements of `text` nest at most kMaxXmlDepth deep: a scan of the tags
// before TinyXML sees them (comments, CDATA, declarations and processing instructions skipped,
// quoted attribute values honoured). It only has to bound what TinyXML will recurse into, so
// text that is not well-formed is left for TinyXML to report.
void CheckXmlDepth(const std::string& path, const std::string& text) {
  int depth = 0;
  int line = 1;
  const std::size_t n = text.size();
  const auto skip_past = [&](std::size_t from, const char* end) {
    const std::size_t at = text.find(end, from);
    const std::size_t stop = at == std::string::npos ? n : at + std::strlen(end);
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(from),
                                        text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    return stop;
  };
  for (std::size_t i = 0; i < n;) {
    if (text[i] != '<') {
      if (text[i] == '\n') ++line;
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      i = skip_past(i, "-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_past(i, "]]>");
    } else if (text.compare(i, 2, "<?") == 0) {
      i = skip_past(i, "?>");
    } else if (text.compare(i, 2, "<!") == 0) {
      i = skip_past(i, ">");
    } else if (text.compare(i, 2, "</") == 0) {
      --depth;
      i = skip_past(i, ">");
    } else {
      // A start tag: its end is the first '>' outside quotes; "/>" closes it at once.
      std::size_t j = i + 1;
      char quote = 0;
      for (; j < n && (quote != 0 || text[j] != '>'); ++j) {
        if (text[j] == '\n') ++line;
        if (quote != 0) {
          if (text[j] == quote) quote = 0;
        } else if (text[j] == '"' || text[j] == '\'') {
          quote = text[j];
        }
      }
      const bool empty_element = j < n && text[j - 1] == '/';
      if (!empty_element && ++depth > kMaxXmlDepth) {
        throw InputError(path + ": line " + std::to_string(line) + ": XML elements nested more " +
                         "than " + std::to_string(kMaxXmlDepth) + " deep (a URDF needs five)");
      }
      i = j < n ? j + 1 : n;
    }
  }
}

std::string JointName(const TiXmlElement* joint) {
  const char* name = joint->Attribute("name");
  return name == nullptr ? "" : name;
}

// What the XML says that urdfdom does not report: revolute joints whose <limit> lacks lower or
// upper (urdfdom silently makes them 0).
struct XmlFacts {
  std::set<std::string> revolute_without_range;
};

// Checks that `text` is XML with a <robot> root, that its joints link the links into a tree,
// and that every revolute joint has a <limit>. urdfdom checks none of the tree: a link that is
// the child of two joints is linked under both, and joints that form a loop (a joint from a link
// to itself included) hold each other through shared pointers that are never freed; the walks
// below the base and above the tip would not end.
XmlFacts ScanXml(const std::string& path, const std::string& text) {
  CheckXmlDepth(path, text);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    const std::string where = doc.ErrorRow() > 0
                                  ? " (line " + std::to_string(doc.ErrorRow()) + ", column " +
                                        std::to_string(doc.ErrorCol()) + ")"
                                  : "";
    throw InputError(path + ": not an XML file: " + doc.ErrorDesc() + where);
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    throw InputError(path + ": not a URDF: expected a <robot> root element, found " +
                     (robot == nullptr ? std::string("none") : "<" + robot->ValueStr() + ">"));
  }
  XmlFacts facts;
  std::map<std::string, const TiXmlElement*> parent_joint;  // child link -> its joint
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const char* type = joint->Attribute("type");
    const char* name = joint->Attribute("name");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* child_link = child == nullptr ? nullptr : child->Attribute("link");
    if (child_link != nullptr) {
      const auto [first, inserted] = parent_joint.emplace(child_link, joint);
      if (!inserted) {
        throw InputError(path + ": link " + Quote(child_link) + " is the child of two joints, " +
                         Quote(JointName(first->second)) + " (line " +
                         std::to_string(first->second->Row()) + ") and " + Quote(JointName(joint)) +
                         " (line " + std::to_string(joint->Row()) +
                         "): the links of a URDF form a tree, each with one parent joint at most");
      }
    }
    if (type == nullptr || name == nullptr || std::string(type) != "revolute") continue;
    const TiXmlElement* limit = joint->FirstChildElement("limit");
    if (limit == nullptr) {
      throw InputError(path + ": joint " + Quote(name) + " (line " + std::to_string(joint->Row()) +
                       "): a revolute joint needs <limit lower=\"..\" upper=\"..\"> (radians), "
                       "found no <limit>");
    }
    if (limit->Attribute("lower") == nullptr || limit->Attribute("upper") == nullptr) {
      facts.revolute_without_range.insert(name);
    }
  }
  // Every link has one parent joint at most: following parents from any link either ends at a
  // root or comes back to a link met on the same walk, a loop.
  std::map<std::string, int> walk_of;  // link -> the walk that met it first
  int walk = 0;
  for (const auto& entry : parent_joint) {
    ++walk;
    for (std::string link = entry.first;;) {
      const auto [met, inserted] = walk_of.emplace(link, walk);
      if (!inserted) {
        if (met->second != walk) break;  // joins a walk already made: no loop through here
        throw InputError(path + ": the joints form a loop through link " + Quote(link) +
                         " (joint " + Quote(JointName(parent_joint.at(link))) + ", line " +
                         std::to_string(parent_joint.at(link)->Row()) +
                         "): the links of a URDF form a tree");
      }
      const auto up = parent_joint.find(link);
      if (up == parent_joint.end()) break;  // a root
      const TiXmlElement* parent = up->second->FirstChildElement("parent");
      const char* parent_link = parent == nullptr ? nullptr : parent->Attribute("link");
      if (parent_link == nullptr) break;  // urdfdom reports the joint
      link = parent_link;
    }
  }
  return facts;
}

// Collects what urdfdom logs through console_bridge while it is installed, instead of letting
// it print to stderr. console_bridge's handler is global: callers hold ConsoleMutex().
class LogCapture : public console_bridge::OutputHandler {
 public:
  LogCapture() { console_bridge::useOutputHandler(this); }
  ~LogCapture() override { console_bridge::restorePreviousOutputHandler(); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) Add(text);
  }
  void Add(const std::string& text) { errors_.push_back(text); }

  std::string Joined() const {
    if (errors_.empty()) return "urdfdom gave no reason";
    std::string out;
    for (const std::string& e : errors_) out += (out.empty() ? "" : "; ") + e;
    return out;
  }

 private:
  std::vector<std::string> errors_;
};

std::mutex& ConsoleMutex() {
  static std::mutex mutex;
  return mutex;
}

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& path, const std::string& text) {
  const std::lock_guard<std::mutex> lock(ConsoleMutex());
  LogCapture capture;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    capture.Add(e.what());
    model.reset();
  }
  if (!model) throw InputError(path + ": not a valid URDF: " + capture.Joined());
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

std::string JointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

bool IsRevolute(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
}

// "a, b, c (and 4 more)": the first kListedLinks link names, sorted.
std::string SomeLinkNames(const urdf::ModelInterface& urdf) {
  std::string out;
  std::size_t k = 0;
  for (const auto& [name, link] : urdf.links_) {
    if (k == kListedLinks) {
      out += " (and " + std::to_string(urdf.links_.size() - k) + " more)";
      break;
    }
    out += (k++ == 0 ? "" : ", ") + Quote(name);
  }
  return out;
}

urdf::LinkConstSharedPtr FindLink(const std::string& path, const urdf::ModelInterface& urdf,
                                  const std::string& name, const std::string& what) {
  urdf::LinkConstSharedPtr link = urdf.getLink(name);
  if (!link) {
    throw InputError(path + ": " + what + " link " + Quote(name) +
                     " not found; the file's links are " + SomeLinkNames(urdf));
  }
  return link;
}

// The leaf below `base` reached through the most revolute and continuous joints. Depth-first
// with a stack of its own: a chain may be as long as the file (the links form a tree: ScanXml).
urdf::LinkConstSharedPtr DefaultTip(const std::string& path, const urdf::LinkConstSharedPtr& base) {
  int best = -1;
  std::vector<urdf::LinkConstSharedPtr> leaders;
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack = {{base, 0}};
  while (!stack.empty()) {
    const auto [link, revolute] = stack.back();
    stack.pop_back();
    if (link->child_links.empty()) {
      if (revolute > best) {
        best = revolute;
        leaders.clear();
      }
      if (revolute == best) leaders.push_back(link);
      continue;
    }
    // Pushed in reverse so that children are visited in file order, as the leaders are listed.
    for (auto child = link->child_links.rbegin(); child != link->child_links.rend(); ++child) {
      stack.emplace_back(*child, revolute + (IsRevolute(*(*child)->parent_joint) ? 1 : 0));
    }
  }
  if (best <= 0) {
    throw InputError(path + ": no revolute chain: no revolute or continuous joint below link " +
                     Quote(base->name));
  }
  if (leaders.size() > 1) {
    std::string names;
    for (const auto& leaf : leaders) names += (names.empty() ? "" : ", ") + Quote(leaf->name);
    throw InputError(path + ": the tip link is ambiguous: leaves " + names +
                     " each end a chain of " + std::to_string(best) + " revolute joints below " +
                     Quote(base->name) + " (choose one as the tip link)");
  }
  return leaders.front();
}

// The joints from `base` down to `tip`, in order.
std::vector<urdf::JointConstSharedPtr> ChainJoints(const std::string& path,
                                                   const urdf::LinkConstSharedPtr& base,
                                                   const urdf::LinkConstSharedPtr& tip) {
  std::vector<urdf::JointConstSharedPtr> joints;
  std::string above;  // tip's ancestors, for the message
  for (urdf::LinkConstSharedPtr link = tip; link != base;) {
    if (!link->parent_joint) {
      throw InputError(path + ": tip link " + Quote(tip->name) + " is not below base link " +
                       Quote(base->name) + " (links from the tip up to the root: " + tip->name +
                       above + ")");
    }
    joints.push_back(link->parent_joint);
    link = link->getParent();
    above += " <- " + link->name;
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

// ---------------------------------------------------------------------------------------------
// Collision meshes.

// Every link rigidly attached to `anchor` (through fixed joints, either way), with its pose in
// the anchor's frame, anchor first.
std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> RigidCluster(
    const urdf::ModelInterface& urdf, const urdf::LinkConstSharedPtr& anchor) {
  std::vector<std::pair<urdf::LinkConstSharedPtr, Eigen::Isometry3d>> cluster = {
      {anchor, Eigen::Isometry3d::Identity()}};
  std::set<std::string> seen = {anchor->name};
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    const urdf::LinkConstSharedPtr link = cluster[k].first;
    const Eigen::Isometry3d X_AL = cluster[k].second;
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      if (joint->type != urdf::Joint::FIXED || seen.count(joint->child_link_name) > 0) continue;
      if (urdf::LinkConstSharedPtr child = urdf.getLink(joint->child_link_name)) {
        seen.insert(child->name);
        cluster.emplace_back(child, X_AL * ToIsometry(joint->parent_to_joint_origin_transform));
      }
    }
    const urdf::JointSharedPtr& up = link->parent_joint;
    if (up && up->type == urdf::Joint::FIXED && seen.count(up->parent_link_name) == 0) {
      if (urdf::LinkConstSharedPtr parent = urdf.getLink(up->parent_link_name)) {
        seen.insert(parent->name);
        cluster.emplace_back(parent,
                             X_AL * ToIsometry(up->parent_to_joint_origin_transform).inverse());
      }
    }
  }
  return cluster;
}

// The meshes of a rigid cluster's <collision> elements (Collision) or <visual> ones (Visual),
// poses in the anchor's frame. An unresolvable URI throws, or, with `missing`, is left out and
// named there.
template <typename Element>
std::vector<robot::LinkMesh> ClusterMeshes(
    const std::string& path, const urdf::ModelInterface& urdf,
    const urdf::LinkConstSharedPtr& anchor, PackageResolver* packages,
    std::vector<std::shared_ptr<Element>> urdf::Link::*elements, const char* kind,
    std::vector<std::string>* missing) {
  std::vector<robot::LinkMesh> meshes;
  for (const auto& [link, X_AL] : RigidCluster(urdf, anchor)) {
    for (const std::shared_ptr<Element>& element : (*link).*elements) {
      if (!element || !element->geometry || element->geometry->type != urdf::Geometry::MESH) {
        continue;
      }
      const auto& mesh = static_cast<const urdf::Mesh&>(*element->geometry);
      std::string why;
      const std::optional<std::string> file = packages->Resolve(mesh.filename, &why);
      if (!file) {
        const std::string what = path + ": link " + Quote(link->name) + ": " + kind + " mesh " +
                                 Quote(mesh.filename) + ": " + why;
        if (missing == nullptr) throw InputError(what);
        missing->push_back(what);
        continue;
      }
      robot::LinkMesh out;
      out.file = *file;
      out.X_LM = X_AL * ToIsometry(element->origin);
      out.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      meshes.push_back(std::move(out));
    }
  }
  return meshes;
}

std::vector<robot::LinkMesh> CollisionMeshes(const std::string& path,
                                             const urdf::ModelInterface& urdf,
                                             const urdf::LinkConstSharedPtr& anchor,
                                             PackageResolver* packages) {
  return ClusterMeshes(path, urdf, anchor, packages, &urdf::Link::collision_array, "collision",
                       nullptr);
}

// The chain's base link (options.base_link, default the root) and tip link (options.tip_link,
// default DefaultTip's leaf).
std::pair<urdf::LinkConstSharedPtr, urdf::LinkConstSharedPtr> ChainEnds(
    const std::string& path, const urdf::ModelInterface& urdf, const ModelLoadOptions& options) {
  const urdf::LinkConstSharedPtr base =
      options.base_link.empty() ? urdf.getRoot() : FindLink(path, urdf, options.base_link, "base");
  const urdf::LinkConstSharedPtr tip = options.tip_link.empty()
                                           ? DefaultTip(path, base)
                                           : FindLink(path, urdf, options.tip_link, "tip");
  return {base, tip};
}

}  // namespace

robot::RobotModel LoadUrdfModel(const std::string& path, const ModelLoadOptions& options) {
  const std::string text = ReadText(path);
  const XmlFacts facts = ScanXml(path, text);
  const urdf::ModelInterfaceSharedPtr urdf = ParseUrdf(path, text);

  const auto [base, tip] = ChainEnds(path, *urdf, options);
  const std::vector<urdf::JointConstSharedPtr> chain = ChainJoints(path, base, tip);

  robot::RobotModel model;
  model.name = urdf->getName().empty() ? fs::path(path).stem().string() : urdf->getName();
  model.source = path;
  std::vector<urdf::LinkConstSharedPtr> moving;            // child link of each revolute joint
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // fixed joints since the last one
  for (const urdf::JointConstSharedPtr& joint : chain) {
    const std::string where = path + ": joint " + Quote(joint->name) + " (" +
                              joint->parent_link_name + " -> " + joint->child_link_name + ")";
    X_PJ = X_PJ * ToIsometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) continue;
    if (!IsRevolute(*joint)) {
      throw InputError(where + " is " + JointTypeName(joint->type) + ": the chain from " +
                       Quote(base->name) + " to " + Quote(tip->name) +
                       " may hold revolute, continuous and fixed joints only (choose a base or "
                       "tip link that leaves it out)");
    }
    robot::RevoluteJoint out;
    out.name = joint->name;
    out.X_PJ = X_PJ;
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-12) {
      throw InputError(where + ": expected a non-zero <axis xyz>, found (" +
                       std::to_string(axis.x()) + ", " + std::to_string(axis.y()) + ", " +
                       std::to_string(axis.z()) + ")");
    }
    out.axis_J = axis.normalized();
    if (joint->type == urdf::Joint::CONTINUOUS) {
      out.q_min = -kPi;
      out.q_max = kPi;
    } else {
      if (!joint->limits || facts.revolute_without_range.count(joint->name) > 0) {
        throw InputError(where +
                         ": a revolute joint needs <limit lower=\"..\" upper=\"..\"> "
                         "(radians), found a <limit> without lower or upper");
      }
      out.q_min = joint->limits->lower;
      out.q_max = joint->limits->upper;
      if (!std::isfinite(out.q_min) || !std::isfinite(out.q_max) || out.q_min > out.q_max) {
        throw InputError(where + ": expected finite limits with lower <= upper, found lower " +
                         std::to_string(out.q_min) + ", upper " + std::to_string(out.q_max));
      }
    }
    model.joints.push_back(std::move(out));
    moving.push_back(urdf->getLink(joint->child_link_name));
    X_PJ = Eigen::Isometry3d::Identity();
  }
  model.X_NF = X_PJ;
  model.format = "urdf";
  model.base_link = base->name;
  model.tip_link = tip->name;
  if (model.joints.empty()) {
    throw InputError(path + ": no revolute chain: no revolute or continuous joint between " +
                     Quote(base->name) + " and " + Quote(tip->name));
  }
  if (model.num_joints() > robot::kMaxJoints) {
    throw InputError(path + ": the chain from " + Quote(base->name) + " to " + Quote(tip->name) +
                     " has " + std::to_string(model.num_joints()) +
                     " revolute joints, more than the " + std::to_string(robot::kMaxJoints) +
                     " supported");
  }

  PackageResolver packages(path, options.package_paths);
  model.base_meshes = CollisionMeshes(path, *urdf, base, &packages);
  for (const urdf::LinkConstSharedPtr& link : moving) {
    model.link_meshes.push_back(CollisionMeshes(path, *urdf, link, &packages));
  }
  return model;
}

std::vector<std::vector<robot::LinkMesh>> LoadUrdfVisualMeshes(const std::string& path,
                                                               const ModelLoadOptions& options,
                                                               std::vector<std::string>* missing) {
  const urdf::ModelInterfaceSharedPtr urdf = ParseUrdf(path, ReadText(path));
  const auto [base, tip] = ChainEnds(path, *urdf, options);
  PackageResolver packages(path, options.package_paths);
  std::vector<std::vector<robot::LinkMesh>> links;
  // The moving bodies as LoadUrdfModel has them: the child link of each joint that is not fixed.
  for (const urdf::JointConstSharedPtr& joint : ChainJoints(path, base, tip)) {
    if (joint->type == urdf::Joint::FIXED) continue;
    links.push_back(ClusterMeshes(path, *urdf, urdf->getLink(joint->child_link_name), &packages,
                                  &urdf::Link::visual_array, "visual", missing));
  }
  return links;
}

}  // namespace workcell::io

#include "ros_package.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#include <tinyxml.h>
#pragma GCC diagnostic pop

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

// How deep a package path or ROS_PACKAGE_PATH entry is searched for packages.
constexpr int kPackageSearchDepth = 3;

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// The <name> of dir/package.xml, or "" if there is none or it cannot be read.
std::string PackageName(const fs::path& dir) {
  std::error_code ec;
  const fs::path xml = dir / "package.xml";
  if (!fs::is_regular_file(xml, ec)) return "";
  TiXmlDocument doc;
  if (!doc.LoadFile(xml.string().c_str())) return "";
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr) return "";
  const TiXmlElement* name = root->FirstChildElement("name");
  if (name == nullptr || name->GetText() == nullptr) return "";
  std::string text = name->GetText();
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

bool HasPackageXml(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "package.xml", ec);
}

// Whether `dir` is package `name`: it holds a package.xml naming it, or is named so and holds one.
bool IsPackage(const fs::path& dir, const std::string& name) {
  if (!HasPackageXml(dir)) return false;
  return PackageName(dir) == name || dir.filename() == name;
}

// Searches `dir` and its subfolders, `depth` levels down, not descending into other packages.
std::optional<fs::path> Crawl(const fs::path& dir, const std::string& name, int depth) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  if (IsPackage(dir, name)) return dir;
  if (HasPackageXml(dir) || depth == 0) return std::nullopt;
  std::vector<fs::path> children;
  for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    const std::string leaf = it->path().filename().string();
    if (!leaf.empty() && leaf[0] != '.' && it->is_directory(ec)) children.push_back(it->path());
  }
  std::sort(children.begin(), children.end());
  for (const fs::path& child : children) {
    if (auto found = Crawl(child, name, depth - 1)) return found;
  }
  return std::nullopt;
}

std::vector<std::string> SplitColons(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t colon = text.find(':', start);
    const std::string part = text.substr(start, colon == std::string::npos ? colon : colon - start);
    if (!part.empty()) parts.push_back(part);
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return parts;
}

}  // namespace

PackageResolver::PackageResolver(const std::string& urdf_path,
                                 std::vector<std::string> package_paths)
    : urdf_dir_(fs::absolute(urdf_path).lexically_normal().parent_path()),
      package_paths_(std::move(package_paths)) {}

std::optional<fs::path> PackageResolver::Find(const std::string& name) {
  if (const auto it = cache_.find(name); it != cache_.end()) return it->second;
  std::optional<fs::path> found = Search(name);
  cache_[name] = found;
  return found;
}

std::optional<fs::path> PackageResolver::Search(const std::string& name) const {
  // 1. The URDF's ancestors, and their children named `name`.
  for (fs::path dir = urdf_dir_;; dir = dir.parent_path()) {
    if (IsPackage(dir, name)) return dir;
    if (IsPackage(dir / name, name)) return dir / name;
    if (dir == dir.parent_path()) break;
  }
  // 2. The package paths given, 3. ROS_PACKAGE_PATH.
  std::vector<std::string> roots;
  for (const std::string& entry : package_paths_) {
    for (const std::string& part : SplitColons(entry)) roots.push_back(part);
  }
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    for (const std::string& part : SplitColons(env)) roots.push_back(part);
  }
  for (const std::string& root : roots) {
    if (auto found = Crawl(fs::absolute(root).lexically_normal(), name, kPackageSearchDepth)) {
      return found;
    }
  }
  return std::nullopt;
}

std::optional<std::string> PackageResolver::Resolve(const std::string& uri, std::string* why) {
  auto fail = [&](const std::string& reason) -> std::optional<std::string> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  const std::string kPackage = "package://", kFile = "file://";
  fs::path file;
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    if (name.empty() || slash == std::string::npos || slash + 1 == rest.size()) {
      return fail("expected package://NAME/PATH, found no " +
                  std::string(name.empty() ? "package name" : "path after the package name"));
    }
    const std::optional<fs::path> package = Find(name);
    if (!package) {
      return fail("package " + Quote(name) +
                  " not found: no folder holding a package.xml that names it among the URDF's "
                  "ancestor folders (from " +
                  urdf_dir_.string() + " up), in the package paths or in ROS_PACKAGE_PATH");
    }
    file = *package / rest.substr(slash + 1);
  } else if (uri.rfind(kFile, 0) == 0) {
    file = uri.substr(kFile.size());
  } else if (const std::size_t scheme = uri.find("://"); scheme != std::string::npos) {
    return fail("unsupported URI scheme '" + uri.substr(0, scheme) +
                "://' (expected package://, file:// or a file name)");
  } else {
    file = uri;
  }
  if (file.empty()) return fail("empty file name");
  if (file.is_relative()) file = urdf_dir_ / file;
  file = file.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    return fail("resolves to " + file.string() + ", which " +
                (fs::exists(file, ec) ? "is not a regular file" : "does not exist"));
  }
  return file.string();
}

std::optional<std::string> ResolveMeshUri(const std::string& uri, const std::string& urdf_path,
                                          const std::vector<std::string>& package_paths,
                                          std::string* why) {
  PackageResolver packages(urdf_path, package_paths);
  return packages.Resolve(uri, why);
}

}  // namespace workcell::io

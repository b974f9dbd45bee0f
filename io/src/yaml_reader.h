#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <numbers>
#include <string>
#include <vector>

namespace workcell::io {

/// Lengths and angles of a file's `units: {length: m|cm|mm, angle: deg|rad}` block, as the
/// factors that convert the file's numbers to metres and radians.
struct Units {
  double length = 1.0;                    ///< metres by default
  double angle = std::numbers::pi / 180;  ///< degrees by default
};

/// Reads user-written YAML files: every accessor checks type and finiteness, and every failure
/// throws InputError as "FILE:LINE: KEY: expected ..., found ...".
class YamlReader {
 public:
  /// Parses `path`. @throws InputError for a missing file, a directory, or invalid YAML
  /// (with the line). `what` names the kind of file in messages ("model file", "scene").
  YamlReader(std::string path, const std::string& what);

  const YAML::Node& root() const { return root_; }
  const std::string& path() const { return path_; }

  /// @throws InputError "path:line: key: what".
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const;
  /// How a node reads in a message: 'text', a list, a mapping, nothing.
  static std::string Found(const YAML::Node& node);

  /// Throws unless `node` is a mapping whose keys are all in `allowed`.
  void RequireMap(const YAML::Node& node, const std::string& key,
                  std::initializer_list<const char*> allowed) const;
  void RequireMap(const YAML::Node& node, const std::string& key,
                  const std::vector<std::string>& allowed) const;
  /// map[name], throwing when it is absent or null; `key` is its full name for messages.
  YAML::Node Required(const YAML::Node& map, const char* name, const std::string& key) const;
  double Number(const YAML::Node& node, const std::string& key) const;
  std::string Text(const YAML::Node& node, const std::string& key) const;
  bool Bool(const YAML::Node& node, const std::string& key) const;
  /// A list of exactly `size` numbers, each multiplied by `scale`.
  std::vector<double> Numbers(const YAML::Node& node, const std::string& key, std::size_t size,
                              double scale = 1.0) const;
  Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& key, double scale) const;
  /// The `units` block of `map` (defaults when absent).
  Units ReadUnits(const YAML::Node& map) const;
  /// A length unit word at `node` (m, cm, mm, in) as metres per unit. @throws InputError.
  double LengthUnit(const YAML::Node& node, const std::string& key) const;

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace workcell::io

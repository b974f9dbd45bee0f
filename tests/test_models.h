#pragma once

// Shared by tests: paths of the shipped model files.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace workcell::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(WORKCELL_SOURCE_DIR) + "/" + relative;
}

/// Every model file shipped in models/, sorted.
inline std::vector<std::string> ShippedModels() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("models"))) {
    if (entry.path().extension() == ".yaml") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace workcell::test

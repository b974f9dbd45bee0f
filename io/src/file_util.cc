#include "file_util.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "workcell/common/input_error.h"

namespace workcell::io::internal {

namespace fs = std::filesystem;

std::string LowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void CheckReadableFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    throw InputError(path + ": cannot open " + what + ": no such file");
  }
  if (ec) throw InputError(path + ": cannot open " + what + ": " + ec.message());
  if (status.type() == fs::file_type::directory) {
    throw InputError(path + ": expected a " + what + ", found a directory");
  }
  if (status.type() != fs::file_type::regular) {
    throw InputError(path + ": expected a " + what + ", found a special file (not a regular file)");
  }
  if (!std::ifstream(path, std::ios::binary)) {
    throw InputError(path + ": cannot open " + what + " for reading (permissions?)");
  }
}

bool IsRegularFile(const std::string& path, std::string* why) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::regular) return true;
  if (status.type() == fs::file_type::not_found) {
    *why = "no such file";
  } else if (ec) {
    *why = ec.message();
  } else {
    *why = "not a regular file";
  }
  return false;
}

std::string AssimpFormats(const Assimp::Importer& importer) {
  std::string all;
  importer.GetExtensionList(all);
  const auto total = static_cast<int>(std::count(all.begin(), all.end(), ';')) + 1;
  std::string out;
  int shown = 0;
  for (const char* ext :
       {".obj", ".stl", ".ply", ".dae", ".gltf", ".glb", ".fbx", ".3ds", ".off"}) {
    if (!importer.IsExtensionSupported(ext)) continue;
    out += (shown == 0 ? "" : ", ") + std::string(ext);
    ++shown;
  }
  if (total > shown) out += " and " + std::to_string(total - shown) + " more";
  return out;
}

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

}  // namespace workcell::io::internal

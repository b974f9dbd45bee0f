#include "assimp_read.h"

#include <assimp/BaseImporter.h>
#include <assimp/importerdesc.h>

#include <cstddef>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "file_util.h"
#include "path_formats.h"
#include "workcell/common/input_error.h"

namespace workcell::io::internal {
namespace {

// assimp's ParsingUtils.h classes of characters.
bool IsLineEnd(char c) { return c == '\r' || c == '\n' || c == '\0' || c == '\f'; }
bool IsBlank(char c) { return c == ' ' || c == '\t'; }

std::string Lower(std::string text) {
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return text;
}

// The readers whose extension list holds an extension that ends the file name, as
// Importer::ReadFile gathers them.
std::vector<std::size_t> Claimants(const Assimp::Importer& importer, const std::string& path) {
  const std::string name = Lower(path);
  std::vector<std::size_t> claimants;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* desc = importer.GetImporterInfo(i);
    if (desc == nullptr || desc->mFileExtensions == nullptr) continue;
    std::istringstream extensions(desc->mFileExtensions);
    for (std::string ext; extensions >> ext;) {
      // Appended, not "." + ...: GCC 12 warns of a false overlap there (-Wrestrict, bug 105651).
      std::string suffix(1, '.');
      suffix += Lower(ext);
      if (name.size() >= suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        claimants.push_back(i);
        break;
      }
    }
  }
  return claimants;
}

}  // namespace

void CheckObjLineElements(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw InputError(path + ": cannot read the file");
  const std::size_t n = text.size();
  // Beyond the end assimp reads its cache's '\n' fill.
  const auto at = [&](std::size_t i) { return i < n ? text[i] : '\n'; };
  std::size_t pos = 0;
  int line = 1;  // of text[pos]
  std::string statement;
  while (pos < n) {
    const int statement_line = line;
    statement.clear();
    for (;;) {
      if (at(pos) == '\\' && IsLineEnd(at(pos + 1))) {
        for (++pos; at(pos) != '\n'; ++pos) {
        }
        ++pos;
        ++line;
      } else if (IsLineEnd(at(pos))) {
        break;
      }
      // After a continuation the next byte is taken whatever it is, as assimp does.
      statement.push_back(at(pos));
      if (at(pos) == '\n') ++line;
      ++pos;
      if (pos >= n) break;
    }
    if (at(pos) == '\n') ++line;
    ++pos;
    // getFace reads up to the first line end; the statement's first byte names it.
    const std::size_t end = [&] {
      std::size_t e = 0;
      while (e < statement.size() && !IsLineEnd(statement[e])) ++e;
      return e;
    }();
    if (end == 0 || statement[0] != 'l') continue;
    std::size_t i = 0;
    while (i < end && !IsBlank(statement[i])) ++i;  // the keyword ('l', or 'l' glued to more)
    int vertices = 0;
    while (i < end) {
      while (i < end && IsBlank(statement[i])) ++i;
      if (i == end) break;
      if (statement[i] != '/') ++vertices;
      while (i < end && !IsBlank(statement[i])) ++i;
    }
    if (vertices < 2) {
      throw InputError(path + ": line " + std::to_string(statement_line) + ": " +
                       Quote(statement.substr(0, end)) +
                       ": expected a line element ('l') of at least 2 vertices, found " +
                       std::to_string(vertices) +
                       " (assimp 5.2 writes outside its buffers on such a file)");
    }
  }
}

const aiScene* ReadAssimpScene(Assimp::Importer& importer, const std::string& path,
                               unsigned int flags) {
  const std::vector<std::size_t> claimants = Claimants(importer, path);
  if (claimants.size() != 1) {
    bool recognised = false;
    std::string names;
    for (std::size_t i : claimants) {
      const Assimp::BaseImporter* reader = importer.GetImporter(i);
      if (reader != nullptr && reader->CanRead(path, importer.GetIOHandler(), true)) {
        recognised = true;
        break;
      }
      names += (names.empty() ? "" : ", ") + std::string(importer.GetImporterInfo(i)->mName);
    }
    if (!recognised) {
      throw InputError(path + ": expected a " + LowerExtension(path) + " file that one of " +
                       "assimp's readers of the extension (" + names + ") recognises, found " +
                       "content none of them does");
    }
  }
  if (LowerExtension(path) == ".obj") CheckObjLineElements(path);
  return importer.ReadFile(path, flags);
}

}  // namespace workcell::io::internal

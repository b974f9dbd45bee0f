#include "workcell/io/output_files.h"

#include <fstream>
#include <system_error>

#include "workcell/common/input_error.h"

namespace workcell::io {

std::filesystem::path PrepareOutputDir(const std::string& dir) {
  const std::filesystem::path out(dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) {
    throw InputError(out.string() + ": cannot create output directory" +
                     (ec ? " (" + ec.message() + ")" : ""));
  }
  return out;
}

void WriteTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path.string() + ": cannot write file");
}

}  // namespace workcell::io

#pragma once

#include <filesystem>
#include <string>

namespace workcell::io {

/// Creates `dir` (and its parents) for a command's outputs.
/// @throws InputError naming the directory when it cannot be created.
std::filesystem::path PrepareOutputDir(const std::string& dir);

/// Writes `text` to `path`. @throws InputError naming the file when it cannot be written.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace workcell::io

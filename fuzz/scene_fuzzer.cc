// libFuzzer harness of the scene reader: io::LoadScene on scenes/fuzz/scene.yaml in the scratch
// folder, laid out like the repository so that the sample scenes of the seed corpus find what
// they name: models/ links to the repository's models, robots/ to ../shared/data/robots (when
// present), and scenes/fuzz/ holds a link to every path and mesh file of the sample scenes.
// The scene reader loads the model, path and mesh files it names, so their readers run too.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#include "fuzz_support.h"
#include "workcell/io/scene_file.h"

namespace {

namespace fs = std::filesystem;

void Link(const fs::path& target, const fs::path& link) {
  std::error_code ec;
  fs::create_directories(link.parent_path(), ec);
  fs::create_symlink(target, link, ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const fs::path scratch = workcell::fuzz::ScratchDir();
  const fs::path source = WORKCELL_SOURCE_DIR;
  Link(source / "models", scratch / "models");
  if (fs::is_directory(WORKCELL_SHARED_DIR "/data/robots")) {
    Link(WORKCELL_SHARED_DIR "/data/robots", scratch / "robots");
  }
  std::error_code ec;
  for (const fs::directory_entry& scene : fs::directory_iterator(source / "scenes", ec)) {
    for (const fs::directory_entry& file : fs::directory_iterator(scene.path(), ec)) {
      if (file.path().filename() == "scene.yaml") continue;
      Link(file.path(), scratch / "scenes" / "fuzz" / file.path().filename());
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = workcell::fuzz;
  const std::string path = fuzz::WriteInput(data, size, "scenes/fuzz/scene.yaml");
  fuzz::ExpectOnlyInputErrors([&] {
    const workcell::placement::Scene scene = workcell::io::LoadScene(path);
    fuzz::RequireUsableModel(scene.robot);
    fuzz::RequireUsablePaths(scene.paths);
  });
  return 0;
}

// libFuzzer harness of the URDF reader: io::LoadRobotModel on a .urdf file (urdfdom, TinyXML and
// the chain, tip and mesh logic of urdf_file.cc). `package://` meshes resolve against
// ../shared/data/robots when it is there, as the ROS-Industrial URDFs of the seed corpus need.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_support.h"
#include "workcell/io/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = workcell::fuzz;
  static const workcell::io::ModelLoadOptions options = [] {
    workcell::io::ModelLoadOptions o;
    const std::string robots = WORKCELL_SHARED_DIR "/data/robots";
    if (std::filesystem::is_directory(robots)) o.package_paths.push_back(robots);
    return o;
  }();
  const std::string path = fuzz::WriteInput(data, size, "robot.urdf");
  fuzz::ExpectOnlyInputErrors(
      [&] { fuzz::RequireUsableModel(workcell::io::LoadRobotModel(path, options)); });
  return 0;
}

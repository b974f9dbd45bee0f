# The region, scene loading, paths, meshes, collision and optimisation, built on workcell::hpa.
# assimp, dxflib, yaml-cpp (and later FCL, NLopt) are PRIVATE: none of their types cross the
# public headers.
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)

add_library(workcell_placement
  src/check.cc
  src/collision.cc
  src/file_util.cc
  src/hpa_file.cc
  src/mesh.cc
  src/optimizer.cc
  src/paths.cc
  src/placement_output.cc
  src/region.cc
  src/scene.cc)
add_library(workcell::placement ALIAS workcell_placement)
target_include_directories(workcell_placement PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(workcell_placement
  PUBLIC workcell::hpa
  PRIVATE assimp::assimp fcl NLopt::nlopt PkgConfig::DXFLIB yaml-cpp nlohmann_json::nlohmann_json)

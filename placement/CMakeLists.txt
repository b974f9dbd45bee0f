# The cell as plain data, the revolved region, the check, collision (FCL) and the placement
# search (NLopt). FCL and NLopt are PRIVATE: none of their types cross the public headers.
find_package(fcl REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

add_library(workcell_placement
  src/check.cc
  src/collision.cc
  src/execution.cc
  src/mesh_cache.cc
  src/optimizer.cc
  src/polyline.cc
  src/profile_set.cc
  src/region.cc
  src/scene.cc
  src/support.cc
  src/tessellation.cc
  src/triangle_bvh.cc)
add_library(workcell::placement ALIAS workcell_placement)
set_target_properties(workcell_placement PROPERTIES EXPORT_NAME placement)  # installed as workcell::placement
target_include_directories(workcell_placement PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_placement
  PUBLIC workcell::hpa workcell::robot
  PRIVATE fcl NLopt::nlopt Threads::Threads)
workcell_warnings(workcell_placement)

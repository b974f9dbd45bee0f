# The cell as plain data, the revolved region, the check, collision (FCL) and the placement
# search (NLopt). FCL and NLopt are PRIVATE: none of their types cross the public headers.
find_package(fcl REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

workcell_add_library(placement
  src/check.cc
  src/collision.cc
  src/execution.cc
  src/mesh_cache.cc
  src/optimizer.cc
  src/polyline.cc
  src/profile_set.cc
  src/region.cc
  src/objective.cc
  src/scene.cc
  src/support.cc
  src/tessellation.cc
  src/triangle_bvh.cc)
target_link_libraries(workcell_placement
  PUBLIC workcell::hpa workcell::robot
  PRIVATE fcl NLopt::nlopt Threads::Threads)

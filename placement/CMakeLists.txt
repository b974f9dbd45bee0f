# The region, scene loading, collision and optimisation stages build here on workcell::hpa.
# FCL, assimp and NLopt will be PRIVATE dependencies: none of their types cross the headers.
add_library(workcell_placement INTERFACE)
add_library(workcell::placement ALIAS workcell_placement)
target_include_directories(workcell_placement INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(workcell_placement INTERFACE workcell::hpa)

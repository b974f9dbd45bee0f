# The jobs a user asks for, over the libraries below: load a cell (scene, robot, tool, meshes,
# paths, its HPA matched or computed, the region), check it, place it. apps/ and any other front
# end (a binding, a batch study) call these.
add_library(workcell_cell
  src/cell.cc
  src/check_job.cc
  src/place_job.cc)
add_library(workcell::cell ALIAS workcell_cell)
set_target_properties(workcell_cell PROPERTIES EXPORT_NAME cell)  # installed as workcell::cell
target_include_directories(workcell_cell PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_cell PUBLIC workcell::io)
workcell_warnings(workcell_cell)

# File-format helpers shared by hpa, placement and apps: the InputError type, the YAML reader
# that turns every bad value into "FILE:LINE: KEY: expected ..., found ...", and output files.
add_library(workcell_io src/output_files.cc src/yaml_reader.cc)
add_library(workcell::io ALIAS workcell_io)
target_include_directories(workcell_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(workcell_io PUBLIC Eigen3::Eigen yaml-cpp)
target_compile_features(workcell_io PUBLIC cxx_std_20)

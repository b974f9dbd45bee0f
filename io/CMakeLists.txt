# Every file format: robot models (YAML, URDF with ROS package lookup), scenes, path files (CSV,
# DXF, assimp), meshes, hpa.json (written and read), reports, figures and the glTF export.
# The parsers (yaml-cpp, urdfdom, assimp, dxflib, nlohmann_json) are PRIVATE.
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)

workcell_add_library(io
  src/assimp_read.cc
  src/capability_map_file.cc
  src/file_util.cc
  src/gltf_export.cc
  src/hpa_json.cc
  src/hpa_outputs.cc
  src/hpa_report.cc
  src/json.cc
  src/mesh_file.cc
  src/model_file.cc
  src/output_files.cc
  src/path_assimp.cc
  src/path_csv.cc
  src/path_dxf.cc
  src/path_file.cc
  src/performance_map.cc
  src/placed_scene.cc
  src/reports.cc
  src/ros_package.cc
  src/scene_file.cc
  src/scene_settings.cc
  src/urdf_file.cc
  src/yaml_reader.cc
  src/figures/cell_figure.cc
  src/figures/elevation.cc
  src/figures/figure_scales.cc
  src/figures/figures.cc
  src/figures/figures_execution.cc
  src/figures/label_layout.cc
  src/figures/svg_writer.cc)
# urdfdom 3.0's config gives urdfdom::urdfdom_model, which brings console_bridge and tinyxml,
# both used directly by urdf_file.cc.
target_link_libraries(workcell_io
  PUBLIC workcell::placement workcell::hpa workcell::robot
  PRIVATE yaml-cpp urdfdom::urdfdom_model assimp::assimp PkgConfig::DXFLIB
          nlohmann_json::nlohmann_json)
workcell_fuzz_coverage(workcell_io)

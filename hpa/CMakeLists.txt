add_library(workcell_hpa
  src/boundary.cc
  src/fast_kernel.cc
  src/fast_kernel_lanes.cc
  src/grid.cc
  src/hpa_frame.cc
  src/hpa.cc
  src/hpa_output.cc
  src/json_writer.cc
  src/kinematics.cc
  src/performance_index.cc
  src/polygon.cc
  src/pose.cc
  src/robot_model.cc
  src/robot_model_loader.cc
  src/sampler.cc
  src/smoothing.cc
  src/urdf_loader.cc)
add_library(workcell::hpa ALIAS workcell_hpa)
target_include_directories(workcell_hpa PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Eigen types appear in the public headers; YAML is read through workcell::io in the model loader.
# URDF (urdfdom, Debian's urdfdom 3.0 config: imported target urdfdom::urdfdom_model, which brings
# console_bridge and tinyxml, both used directly by urdf_loader.cc) stays private to urdf_loader.cc.
find_package(urdfdom REQUIRED)
target_link_libraries(workcell_hpa
  PUBLIC Eigen3::Eigen workcell::io
  PRIVATE Threads::Threads urdfdom::urdfdom_model)
target_compile_features(workcell_hpa PUBLIC cxx_std_20)

# The fast kernel's translation unit alone gets the vectorising flags (no -ffast-math anywhere).
option(WORKCELL_NATIVE "Compile the fast sampling kernel for this machine's CPU (-march=native)" ON)
set(workcell_kernel_flags -O3 -fopenmp-simd)
if(WORKCELL_NATIVE)
  list(APPEND workcell_kernel_flags -march=native)
endif()
set_source_files_properties(src/fast_kernel_lanes.cc PROPERTIES COMPILE_OPTIONS "${workcell_kernel_flags}")

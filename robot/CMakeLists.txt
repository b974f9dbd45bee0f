# The robot: its kinematic model (one representation that DH tables and URDFs compile into),
# forward kinematics, the Jacobian, the performance indices and inverse kinematics. Eigen only; reads no files.
add_library(workcell_robot
  src/ik_three_parallel.cc
  src/inverse_kinematics.cc
  src/kinematics.cc
  src/performance_index.cc
  src/pose.cc
  src/robot_model.cc)
add_library(workcell::robot ALIAS workcell_robot)
set_target_properties(workcell_robot PROPERTIES EXPORT_NAME robot)  # installed as workcell::robot
target_include_directories(workcell_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(workcell_robot PUBLIC Eigen3::Eigen workcell::common)
workcell_warnings(workcell_robot)

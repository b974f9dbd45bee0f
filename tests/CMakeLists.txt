# One test program per source file, mirroring the source tree, plus end-to-end tests of the
# workcell command (apps/).
set(hpa_tests
  boundary
  fast_kernel
  grid
  hpa
  json_writer
  kinematics
  mh12_reference
  philox
  pose
  robot_model
  robot_model_loader
  sampler
  smoothing
  urdf_loader)
foreach(name IN LISTS hpa_tests)
  workcell_add_test(hpa_${name}_test hpa/${name}_test.cc LIBS workcell::hpa)
endforeach()

set(placement_tests
  check
  collision
  mesh
  optimizer
  paths
  region
  scene)
foreach(name IN LISTS placement_tests)
  workcell_add_test(placement_${name}_test placement/${name}_test.cc LIBS workcell::placement)
endforeach()

workcell_add_test(apps_workcell_test apps/workcell_test.cc LIBS workcell::hpa)

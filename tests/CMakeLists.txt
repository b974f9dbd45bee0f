# One test program per source file, mirroring hpa/src and apps/.
set(hpa_tests
  boundary
  fast_kernel
  grid
  hpa
  json_writer
  kinematics
  mh12_reference
  performance_index
  philox
  pose
  robot_model
  robot_model_loader
  sampler
  smoothing)
foreach(name IN LISTS hpa_tests)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hpa/${name}_test.cc)
    workcell_add_test(hpa_${name}_test hpa/${name}_test.cc LIBS workcell::hpa)
  endif()
endforeach()

workcell_add_test(apps_workcell_test apps/workcell_test.cc LIBS workcell::hpa)

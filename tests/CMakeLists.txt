# One test program per source file, mirroring the source tree, plus end-to-end tests of the
# workcell command (apps/).
foreach(name IN ITEMS kinematics pose robot_model)
  workcell_add_test(robot_${name}_test robot/${name}_test.cc LIBS workcell::robot workcell::io)
endforeach()

foreach(name IN ITEMS boundary fast_kernel grid hpa mh12_reference philox sampler smoothing)
  workcell_add_test(hpa_${name}_test hpa/${name}_test.cc LIBS workcell::hpa workcell::io)
endforeach()
# The kernel's and the generator's internal headers.
target_include_directories(hpa_philox_test PRIVATE ${PROJECT_SOURCE_DIR}/hpa/src)
target_include_directories(hpa_fast_kernel_test PRIVATE ${PROJECT_SOURCE_DIR}/hpa/src)

foreach(name IN ITEMS check collision optimizer polyline region)
  workcell_add_test(placement_${name}_test placement/${name}_test.cc LIBS workcell::placement workcell::io)
endforeach()

foreach(name IN ITEMS hpa_json json mesh_file model_file path_file reports scene_file urdf_file)
  workcell_add_test(io_${name}_test io/${name}_test.cc LIBS workcell::io)
endforeach()
# The serializer's private header, and nlohmann_json to parse what it writes.
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(io_json_test PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
foreach(name IN ITEMS hpa_json json reports)
  target_link_libraries(io_${name}_test PRIVATE nlohmann_json::nlohmann_json)
endforeach()

workcell_add_test(apps_workcell_test apps/workcell_test.cc LIBS workcell::io)

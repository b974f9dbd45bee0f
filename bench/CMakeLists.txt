# Google Benchmark programs (not ctest tests): ns per sample of each kernel and whole-process
# times, with ROS's KDL as the baseline when liborocos-kdl-dev is installed.
add_executable(hpa_kernel_bench hpa_kernel_bench.cc)
target_link_libraries(hpa_kernel_bench PRIVATE workcell::hpa workcell::io benchmark::benchmark Threads::Threads)
target_compile_definitions(hpa_kernel_bench PRIVATE WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# hpa's private headers (its kernels, sampler and agreement report).
target_include_directories(hpa_kernel_bench PRIVATE ${PROJECT_SOURCE_DIR}/hpa/src)
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(hpa_kernel_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(hpa_kernel_bench PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(hpa_kernel_bench PRIVATE WORKCELL_HAVE_KDL=1)
  message(STATUS "KDL found: the kernel benchmark includes the KDL baseline")
else()
  message(STATUS "KDL not found: the kernel benchmark runs without the KDL baseline")
endif()

add_executable(region_bench region_bench.cc)
target_link_libraries(region_bench PRIVATE workcell::placement workcell::io benchmark::benchmark)
target_compile_definitions(region_bench PRIVATE WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(ik_bench ik_bench.cc)
target_link_libraries(ik_bench PRIVATE workcell::robot workcell::io benchmark::benchmark)
target_compile_definitions(ik_bench PRIVATE WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(arm_collision_bench arm_collision_bench.cc)
target_link_libraries(arm_collision_bench PRIVATE workcell::placement workcell::io benchmark::benchmark)
target_include_directories(arm_collision_bench PRIVATE ${PROJECT_SOURCE_DIR}/io/src)  # mesh_file.h
target_compile_definitions(arm_collision_bench PRIVATE WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(capability_map_bench capability_map_bench.cc)
target_link_libraries(capability_map_bench PRIVATE workcell::hpa workcell::io benchmark::benchmark)
target_compile_definitions(capability_map_bench PRIVATE WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# hpa's private headers (its kernels, sampler and agreement report).
target_include_directories(capability_map_bench PRIVATE ${PROJECT_SOURCE_DIR}/hpa/src)

# Not a benchmark: docs/benchmarks.md's table of the capability map against inverse kinematics.
add_executable(map_agreement_report map_agreement_report.cc)
target_link_libraries(map_agreement_report PRIVATE workcell::hpa workcell::io)
target_compile_definitions(map_agreement_report PRIVATE WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# hpa's private headers (its kernels, sampler and agreement report).
target_include_directories(map_agreement_report PRIVATE ${PROJECT_SOURCE_DIR}/hpa/src)

# Not a benchmark: a placement cell's ground truth by exhaustive grid (bench/cells/*/truth.json).
add_executable(grid_truth grid_truth.cc)
target_link_libraries(grid_truth PRIVATE workcell::placement workcell::io)

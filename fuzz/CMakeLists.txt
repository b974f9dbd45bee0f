# libFuzzer harnesses, one per reader (WORKCELL_FUZZ=ON, clang only; the top-level CMakeLists
# builds every library with -fsanitize=address,undefined and the readers, io, with libFuzzer's
# coverage, workcell_fuzz_coverage). Each harness
# writes libFuzzer's bytes to a file with the reader's extension and calls the reader; run them
# with scripts/fuzz.sh, which also prepares their seed corpora and uses the dictionaries in dict/.
add_library(workcell_fuzz_support STATIC fuzz_support.cc)
target_link_libraries(workcell_fuzz_support PUBLIC workcell::io)
workcell_warnings(workcell_fuzz_support)
workcell_fuzz_coverage(workcell_fuzz_support)

foreach(name IN ITEMS model_yaml urdf scene dxf csv obj hpa_json capability_map)
  add_executable(fuzz_${name} ${name}_fuzzer.cc)
  target_link_libraries(fuzz_${name} PRIVATE workcell_fuzz_support)
  # The readers' private headers (path_file.h, capability_map_file.h).
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WORKCELL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  workcell_warnings(fuzz_${name})
endforeach()
# assimp's OBJ importer allocates a 16 MiB buffer per file: served from one reused block, so that
# the OBJ harness, and the scene harness whose sample scenes load OBJ meshes, are not bound by
# AddressSanitizer's fresh mapping of it (reused_large_block.cc).
target_sources(fuzz_obj PRIVATE reused_large_block.cc)
target_sources(fuzz_scene PRIVATE reused_large_block.cc)

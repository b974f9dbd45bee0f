# A downstream project built against an installed workcell (run_consumer_test.cmake installs
# the build tree to a temporary prefix and configures this with CMAKE_PREFIX_PATH=<prefix>).
# It checks what the package promises a consumer:
# - find_package(workcell) finds the package and every dependency its targets link;
# - the exported targets carry no build flags (warnings, -march=native) and point only into
#   the prefix for headers;
# - every installed header compiles on its own with only its library linked (so it includes
#   nothing that is not installed: a private header, a PRIVATE dependency's header);
# - a program using robot, hpa, placement, io and cell links and runs (ctest: workcell_consumer);
# - a program linking only workcell::cell checks and places a sample cell with the same output
#   sets as the installed command's `check` and `place` (ctest: cell_consumer);
# - the installed command runs (ctest: installed_workcell_fk).
cmake_minimum_required(VERSION 3.22)
project(workcell_consumer LANGUAGES CXX)

set(WORKCELL_REPO_DIR "" CACHE PATH "The workcell sources (models, scenes) the tests read")
set(WORKCELL_PREFIX "" CACHE PATH "Where workcell was installed: the package must come from there")
if(NOT WORKCELL_REPO_DIR OR NOT WORKCELL_PREFIX)
  message(FATAL_ERROR "set WORKCELL_REPO_DIR and WORKCELL_PREFIX")
endif()

find_package(workcell 0.1 REQUIRED)
message(STATUS "workcell ${workcell_VERSION} from ${workcell_DIR}")
get_filename_component(prefix "${WORKCELL_PREFIX}" REALPATH)
get_filename_component(found "${workcell_DIR}" REALPATH)
string(FIND "${found}/" "${prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "found workcell in ${workcell_DIR}, not under ${WORKCELL_PREFIX}")
endif()

set(libraries common robot hpa placement io cell)
foreach(name IN LISTS libraries)
  if(NOT TARGET workcell::${name})
    message(FATAL_ERROR "the package gives no target workcell::${name}")
  endif()
  foreach(property IN ITEMS INTERFACE_COMPILE_OPTIONS INTERFACE_COMPILE_DEFINITIONS
                            INTERFACE_LINK_OPTIONS)
    get_target_property(value workcell::${name} ${property})
    if(value)
      message(FATAL_ERROR "workcell::${name} exports ${property} '${value}': build flags leak to consumers")
    endif()
  endforeach()
  get_target_property(includes workcell::${name} INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir IN LISTS includes)
    get_filename_component(dir "${dir}" REALPATH)
    if(NOT dir STREQUAL "${prefix}/include")
      message(FATAL_ERROR "workcell::${name} exports the include directory ${dir}, not ${prefix}/include")
    endif()
  endforeach()
  get_target_property(links workcell::${name} INTERFACE_LINK_LIBRARIES)
  foreach(link IN LISTS links)
    if(link MATCHES "^-")
      message(FATAL_ERROR "workcell::${name} exports the link flag ${link}")
    endif()
  endforeach()
endforeach()
if(NOT TARGET workcell::workcell)
  message(FATAL_ERROR "the package gives no target workcell::workcell (the command)")
endif()

# Each installed header alone in a translation unit, twice (include guard), against its own
# library's target only.
foreach(name IN LISTS libraries)
  file(GLOB headers RELATIVE "${prefix}/include" "${prefix}/include/workcell/${name}/*.h")
  if(NOT headers)
    message(FATAL_ERROR "no headers installed in ${prefix}/include/workcell/${name}")
  endif()
  set(sources "")
  foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER "${header}" stem)
    set(source "${CMAKE_CURRENT_BINARY_DIR}/headers/${stem}.cc")
    file(CONFIGURE OUTPUT "${source}" CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
    list(APPEND sources "${source}")
  endforeach()
  add_library(headers_${name} OBJECT ${sources})
  target_link_libraries(headers_${name} PRIVATE workcell::${name})
endforeach()

add_executable(workcell_consumer main.cc)
target_link_libraries(workcell_consumer PRIVATE workcell::placement workcell::io workcell::cell)

# The cell library alone: its check and placement of a sample cell against the installed command's.
add_executable(cell_consumer cell_consumer.cc)
target_link_libraries(cell_consumer PRIVATE workcell::cell)

enable_testing()
add_test(NAME cell_consumer
  COMMAND cell_consumer "${WORKCELL_REPO_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/cell_out"
          $<TARGET_FILE:workcell::workcell>)
add_test(NAME workcell_consumer
  COMMAND workcell_consumer "${WORKCELL_REPO_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/out")
add_test(NAME installed_workcell_fk
  COMMAND workcell::workcell fk "${WORKCELL_REPO_DIR}/models/puma560.yaml"
          --joints 0,45,180,0,45,0 --deg)
# The model file's reference: Yoshikawa 0.078617 at this pose.
set_tests_properties(installed_workcell_fk PROPERTIES PASS_REGULAR_EXPRESSION "\"yoshikawa\": 0\\.07861")

# Installs workcell as the CMake package `workcell`:
#   <prefix>/include/workcell/{common,robot,hpa,placement,io,cell}/*.h   public headers
#   <prefix>/lib/libworkcell_{robot,hpa,placement,io,cell}.a             static libraries
#   <prefix>/bin/workcell                                            the command
#   <prefix>/lib/cmake/workcell/                                     workcellConfig.cmake, version,
#                                                                    targets
# Consumers write find_package(workcell) and link workcell::placement, workcell::io, ...; the
# installed command is the imported executable workcell::workcell. tests/consumer/ builds such
# a consumer against an installed tree.
#
# Nothing of the build's own flags is exported: warnings are PRIVATE (workcell_warnings) and
# -march=native is a property of one hpa source file. That file's object code is still compiled
# for the building machine's CPU: configure with -DWORKCELL_NATIVE=OFF for a package that is to
# run on other machines.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(workcell_install_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/workcell)

# The libraries, bottom up; each one's target is workcell_<name>, exported as workcell::<name>
# (workcell_add_library in the top CMakeLists.txt), and its headers are <name>/include/workcell/.
set(workcell_libraries common robot hpa placement io cell)
foreach(name IN LISTS workcell_libraries)
  install(TARGETS workcell_${name} EXPORT workcellTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # `include`, as the targets' $<INSTALL_INTERFACE:include> says.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${name}/include/
    DESTINATION include
    FILES_MATCHING PATTERN "*.h")
endforeach()

install(TARGETS workcell EXPORT workcellTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT workcellTargets
  NAMESPACE workcell::
  FILE workcellTargets.cmake
  DESTINATION ${workcell_install_cmakedir})

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/workcellConfig.cmake.in
  ${PROJECT_BINARY_DIR}/workcellConfig.cmake
  INSTALL_DESTINATION ${workcell_install_cmakedir})
# 0.x: a minor release may change the API.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/workcellConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/workcellConfig.cmake
  ${PROJECT_BINARY_DIR}/workcellConfigVersion.cmake
  DESTINATION ${workcell_install_cmakedir})

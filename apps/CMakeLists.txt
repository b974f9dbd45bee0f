# The `workcell` command: argument parsing (CLI11) and glue over the libraries. The commands live
# in an internal library apart from main.cc.
add_library(workcell_commands STATIC
  cell_options.cc
  check_command.cc
  command_line.cc
  fk_command.cc
  hpa_command.cc
  interrupt.cc
  model_options.cc
  place_command.cc
  progress_bar.cc
  verbose_log.cc)
target_include_directories(workcell_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(workcell_commands PUBLIC workcell::cell CLI11::CLI11)
# --version prints the project version.
target_compile_definitions(workcell_commands PRIVATE WORKCELL_VERSION="${PROJECT_VERSION}")
workcell_warnings(workcell_commands)

add_executable(workcell main.cc)
target_link_libraries(workcell PRIVATE workcell_commands)
workcell_warnings(workcell)

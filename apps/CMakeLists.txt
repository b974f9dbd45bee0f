# The `workcell` command: argument parsing and glue over the libraries. The commands live in an
# internal library so that tests can call the shared steps (LoadCell) directly.
add_library(workcell_commands STATIC
  cell.cc
  check_command.cc
  cli.cc
  fk_command.cc
  hpa_command.cc
  model_options.cc
  place_command.cc
  progress_bar.cc)
target_include_directories(workcell_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(workcell_commands PUBLIC workcell::io)
workcell_warnings(workcell_commands)

add_executable(workcell main.cc)
target_link_libraries(workcell PRIVATE workcell_commands)
workcell_warnings(workcell)

add_executable(workcell
  main.cc
  check_command.cc
  cell.cc
  cli.cc
  fk_command.cc
  hpa_command.cc
  model_options.cc
  place_command.cc
  progress_bar.cc)
target_link_libraries(workcell PRIVATE workcell::io)
workcell_warnings(workcell)

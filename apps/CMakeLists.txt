add_executable(workcell
  main.cc
  cli.cc
  fk_command.cc
  hpa_command.cc)
target_link_libraries(workcell PRIVATE workcell::hpa workcell::placement)

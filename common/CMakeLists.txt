# Header-only vocabulary every library shares: InputError (bad input, exit 2), WORKCELL_CHECK
# (preconditions, std::logic_error) and the number formatter of outputs and messages.
add_library(workcell_common INTERFACE)
add_library(workcell::common ALIAS workcell_common)
set_target_properties(workcell_common PROPERTIES EXPORT_NAME common)  # installed as workcell::common
target_include_directories(workcell_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(workcell_common INTERFACE cxx_std_20)

# Runs the real GUI executable (offscreen) beside the real CLI on the same session files.
add_executable(gui_cli_agreement_test gui_cli_agreement_test.cpp)
target_link_libraries(gui_cli_agreement_test PRIVATE kjosim_engine kjosim_catch_main kjosim_warnings)
target_compile_definitions(gui_cli_agreement_test PRIVATE
  KJOSIM_GUI="$<TARGET_FILE:kjosim>"
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gui_cli_agreement_test kjosim kjosim-cli)
add_test(NAME app.gui_cli_agreement COMMAND gui_cli_agreement_test)
set_tests_properties(app.gui_cli_agreement PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KJOSIM_PROFILES_DIR=${PROJECT_SOURCE_DIR}/profiles"
  TIMEOUT 300 LABELS long_numerics)

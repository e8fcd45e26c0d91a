# Runs the real kjosim-cli binary: exit codes, messages, files, determinism.
add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE kjosim_engine kjosim_catch_main kjosim_warnings)
target_compile_definitions(cli_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(cli_test kjosim-cli)
add_test(NAME cli.cli_test COMMAND cli_test)
set_tests_properties(cli.cli_test PROPERTIES TIMEOUT 300)

# A live-changed run and the CLI run of its recorded session: identical bytes.
add_executable(controller_changes_cli_test controller_changes_cli_test.cpp)
target_link_libraries(controller_changes_cli_test PRIVATE kjosim_engine kjosim_catch_main
  kjosim_warnings)
target_compile_definitions(controller_changes_cli_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(controller_changes_cli_test kjosim-cli)
add_test(NAME cli.controller_changes COMMAND controller_changes_cli_test)
set_tests_properties(cli.controller_changes PROPERTIES TIMEOUT 300)

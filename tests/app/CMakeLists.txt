# Runs the real GUI executable (offscreen) beside the real CLI on the same session files.
add_executable(gui_cli_agreement_test gui_cli_agreement_test.cpp)
target_link_libraries(gui_cli_agreement_test PRIVATE kjosim_engine kjosim_catch_main kjosim_warnings)
add_dependencies(gui_cli_agreement_test kjosim kjosim-cli)
add_test(NAME app.gui_cli_agreement COMMAND gui_cli_agreement_test)
set_tests_properties(app.gui_cli_agreement PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KJOSIM_PROFILES_DIR=${PROJECT_SOURCE_DIR}/profiles"
  TIMEOUT 300 LABELS long_numerics)

# kjosim(1) and kjosim-cli(1) against --help (both programs, every command), the installed
# pages' bytes, man's warnings; --help / --version of the GUI with no display.
add_executable(man_page_test man_page_test.cpp)
target_link_libraries(man_page_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(man_page_test PRIVATE
  KJOSIM_VERSION="${PROJECT_VERSION}")
add_dependencies(man_page_test kjosim kjosim-cli kjosim_man_pages)
add_test(NAME app.man_pages COMMAND man_page_test)
set_tests_properties(app.man_pages PROPERTIES TIMEOUT 120)

# kjosim --session S --report OUT.pdf headless (no display), read back with poppler-utils.
add_executable(report_cli_test report_cli_test.cpp)
target_link_libraries(report_cli_test PRIVATE kjosim_ui kjosim_engine kjosim_catch_main
  nlohmann_json::nlohmann_json kjosim_warnings)
add_dependencies(report_cli_test kjosim kjosim-cli)
add_test(NAME app.report_cli COMMAND report_cli_test)
set_tests_properties(app.report_cli PROPERTIES TIMEOUT 180)

# kjosim --report with --study DIR and --tune-report FILE (issue 15): the real kjosim-cli study /
# tune outputs in the PDF (pdftotext), refusals with exit 2 and no PDF.
add_executable(report_sections_cli_test report_sections_cli_test.cpp)
target_link_libraries(report_sections_cli_test PRIVATE kjosim_catch_main nlohmann_json::nlohmann_json
  kjosim_warnings)
add_dependencies(report_sections_cli_test kjosim kjosim-cli)
add_test(NAME app.report_sections COMMAND report_sections_cli_test)
set_tests_properties(app.report_sections PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KJOSIM_PROFILES_DIR=${PROJECT_SOURCE_DIR}/profiles"
  TIMEOUT 300)

# A scripted kjosim run (--quit-at-end, --quit-after) leaves the settings file byte for byte as
# it found it; with KJOSIM_USER_DIR the settings live there (issue 23 item 10).
add_executable(gui_settings_test gui_settings_test.cpp)
target_link_libraries(gui_settings_test PRIVATE kjosim_catch_main kjosim_warnings)
add_dependencies(gui_settings_test kjosim)
add_test(NAME app.gui_settings COMMAND gui_settings_test)
set_tests_properties(app.gui_settings PROPERTIES TIMEOUT 120)

# Offscreen GUI tests (QT_QPA_PLATFORM=offscreen): one executable, one ctest entry per room.
# The sources of the rooms that ThreadSanitizer checks (label tsan, below) are also the
# executable kjosim_ui_thread_tests, the only one the `tsan` preset builds.
set(KJOSIM_UI_THREAD_TEST_SOURCES
  ui_test_main.cpp
  sample_ring_test.cpp
  engine_bridge_test.cpp
  stress_test.cpp
  compare_runner_test.cpp
  rehearse_runner_test.cpp
  tune_runner_test.cpp
  worker_mailbox_test.cpp
  identify_runner_test.cpp
  protocol_bridge_test.cpp
)
add_executable(kjosim_ui_tests
  view_mode_test.cpp
  guide_test.cpp
  accessibility_test.cpp
  keyboard_test.cpp
  keyboard_workflows_test.cpp
  colour_test.cpp
  layout_pages_test.cpp
  ${KJOSIM_UI_THREAD_TEST_SOURCES}
  run_history_test.cpp
  live_chart_test.cpp
  channels_test.cpp
  profile_store_test.cpp
  main_window_test.cpp
  safety_test.cpp
  soak_test.cpp
  compare_claims_test.cpp
  control_laws_ui_test.cpp
  run_controls_test.cpp
  layout_test.cpp
  layout_small_test.cpp
  verdict_test.cpp
  approach_ui_test.cpp
  stop_keys_test.cpp
  session_files_test.cpp
  undo_test.cpp
  recovery_files_test.cpp
  field_variants_test.cpp
  problem_rows_test.cpp
  scenario_model_test.cpp
  run_controller_test.cpp
  rehearse_panel_test.cpp
  study_results_view_test.cpp
  study_results_map_test.cpp
  report_test.cpp
  report_sections_test.cpp
  report_words_test.cpp
  report_poses_test.cpp
  tune_panel_test.cpp
  long_session_ui_test.cpp
  device_preset_ui_test.cpp
  chart_legend_test.cpp
  layout_fit_test.cpp
  leg_scene_test.cpp
  leg_view_test.cpp
  replay_test.cpp
  leg_panel_test.cpp
  identify_dialog_test.cpp
  identify_chain_test.cpp
  report_identification_test.cpp
  protocol_tab_test.cpp
  protocol_timeline_test.cpp
  report_protocol_test.cpp
  language_test.cpp
  language_engine_test.cpp
  suggestions_test.cpp
  untranslated_test.cpp
  report_suggestions_test.cpp
)
# leg_panel_test reruns the GUI's pushed runs with the real kjosim-cli.
add_dependencies(kjosim_ui_tests kjosim-cli)
add_executable(kjosim_ui_thread_tests EXCLUDE_FROM_ALL ${KJOSIM_UI_THREAD_TEST_SOURCES})
foreach(exe kjosim_ui_tests kjosim_ui_thread_tests)
  set_target_properties(${exe} PROPERTIES AUTOMOC ON)
  target_link_libraries(${exe} PRIVATE kjosim_ui kjosim_engine Qt6::Test Catch2::Catch2
    nlohmann_json::nlohmann_json kjosim_warnings)
endforeach()

set(KJOSIM_UI_TSAN_ROOMS sample_ring engine_bridge stress_bridge compare_runner rehearse_runner
                          tune_runner worker_mailbox identify_runner protocol_bridge)
foreach(room sample_ring run_history live_chart channels engine_bridge profile_store main_window recovery
             stress_bridge stress_window soak compare_claims compare_runner control_laws_ui run_controls approach_ui
             layout verdict_ui stop_keys session_files undo recovery_files field_variants problem_rows
             scenario_model run_controller rehearse rehearse_runner study_results report
             tune_runner tune_panel long_session_ui device_preset_ui chart_legend
             worker_mailbox leg replay leg_panel identify identify_chain
             identify_runner protocol_bridge protocol_tab protocol_timeline report_protocol
             language untranslated view_mode guide accessibility keyboard suggestions_ui)
  # Under ThreadSanitizer the rooms labelled tsan (below) run from kjosim_ui_thread_tests, built
  # from the same test sources, so that build compiles 6 test files, not every room's.
  set(exe kjosim_ui_tests)
  if(KJOSIM_SANITIZE STREQUAL "thread" AND room IN_LIST KJOSIM_UI_TSAN_ROOMS)
    set(exe kjosim_ui_thread_tests)
  endif()
  add_test(NAME ui.${room} COMMAND ${exe} "[${room}]")
  set_tests_properties(ui.${room} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KJOSIM_PROFILES_DIR=${PROJECT_SOURCE_DIR}/profiles"
    TIMEOUT 180)
endforeach()
# The threaded code (SPSC buffer, engine thread bridge) is what ThreadSanitizer checks in CI
# (tools/dev.sh test). The window tests are left out there: Debian's Qt is not built with TSan,
# so its own event posting and paint thread pool show up as false reports.
# The bridge stress test drives the bridge without an event loop (no receivers, no queued
# events), so it is TSan-clean too; the window stress test is not (Qt's own internals).
# The comparison runner's worker never calls into Qt (a UI-thread timer takes its result).
# KJOSIM_UI_TSAN_ROOMS (above) lists these rooms.
foreach(room ${KJOSIM_UI_TSAN_ROOMS})
  set_tests_properties(ui.${room} PROPERTIES LABELS tsan)
endforeach()
# The study runner's threads never call into Qt either (a UI-thread timer reads their mailbox).
set_tests_properties(ui.rehearse_runner PROPERTIES RUN_SERIAL TRUE)
# The tune runner's neither (same mailbox); it and the Tune page time Cancel with every core busy.
set_tests_properties(ui.tune_runner ui.tune_panel PROPERTIES RUN_SERIAL TRUE)
# The protocol tab runs a session live (its rest is skipped while it runs): alone too.
set_tests_properties(ui.protocol_tab PROPERTIES RUN_SERIAL TRUE)
# The chain of issue 26 rehearses and tunes (every core) after its fit: alone too.
set_tests_properties(ui.identify_chain PROPERTIES RUN_SERIAL TRUE)
# Soak: the full simulated hour in a normal build (a few seconds); sanitizer builds run 10
# minutes of it, which still covers the bounded-memory window (minute 6 onwards).
if(KJOSIM_SANITIZE)
  set_property(TEST ui.soak APPEND PROPERTY ENVIRONMENT "KJOSIM_SOAK_SIM_S=600")
endif()
# The window tests time the UI event loop (Pause latency, longest stall while the engine races at
# max speed). Run alone: beside another test on a 2-core machine the paint of five charts was
# starved to 400 ms stalls, which measures the neighbour, not our UI thread.
# The bridge tests time pacing, pause latency and flushes; the stress tests and the stop keys run
# hundreds of real-time transitions; the run-controls and verdict tests time live runs too: the
# same reason, run alone too. The layout tests measure geometry (no timing): they run in parallel.
set_tests_properties(ui.main_window ui.engine_bridge ui.stress_bridge ui.stress_window
                     ui.stop_keys ui.run_controls ui.verdict_ui ui.scenario_model ui.run_controller
                     ui.rehearse ui.long_session_ui ui.device_preset_ui
                     PROPERTIES RUN_SERIAL TRUE)

# The layout tests again in German and in the pseudo locale (every text ~40 % longer): nothing
# may be cut at 1024x700 in a longer language either (docs/gui.md, "Languages"). Not the cases
# tagged [english], which read the English words.
foreach(language de pseudo)
  add_test(NAME ui.layout_${language} COMMAND kjosim_ui_tests "[layout]~[english]")
  set_tests_properties(ui.layout_${language} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KJOSIM_PROFILES_DIR=${PROJECT_SOURCE_DIR}/profiles;KJOSIM_TEST_LANGUAGE=${language}"
    TIMEOUT 180 LABELS layout_variants)
endforeach()

# The layout tests at 150 % and 200 % display scaling (issue 28 item 5): the smallest supported
# window, 1024x700 device-independent pixels (1536x1050 and 2048x1400 on the screen), still cuts
# nothing; Qt scales the fonts, the style's metrics and the charts' pens alike.
set(KJOSIM_SCALE_PERCENTS 150 200)
set(KJOSIM_SCALE_FACTORS 1.5 2)
foreach(percent factor IN ZIP_LISTS KJOSIM_SCALE_PERCENTS KJOSIM_SCALE_FACTORS)
  add_test(NAME ui.layout_scale${percent} COMMAND kjosim_ui_tests "[layout]")
  set_tests_properties(ui.layout_scale${percent} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KJOSIM_PROFILES_DIR=${PROJECT_SOURCE_DIR}/profiles;QT_SCALE_FACTOR=${factor}"
    TIMEOUT 180 LABELS layout_variants)
endforeach()
# The four variants (label layout_variants) measure geometry in other words and sizes over the
# code ui.layout already runs: the sanitizer stage of CI leaves them out (about a minute there).
# ui.untranslated reads words in the pseudo locale over code the other rooms run: the same label.
set_tests_properties(ui.untranslated PROPERTIES LABELS layout_variants)

# The clinic report's rehearsal and tuning sections and File > Export report… (issue 15); needs
# pdftotext and pdfimages (poppler-utils).
add_test(NAME ui.report_sections COMMAND kjosim_ui_tests "[report_sections]")
set_tests_properties(ui.report_sections PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KJOSIM_PROFILES_DIR=${PROJECT_SOURCE_DIR}/profiles"
  TIMEOUT 240)

# kjosim_ui: Qt Widgets + Qt Charts over the engine: windows, panels, charts and the engine
# thread bridge. A static library so the app and the offscreen tests link the same code.
add_library(kjosim_ui STATIC
  widgets/chart_events.h
  widgets/chart_legend.h
  run/channels.h
  run/chart_table.h
  run/charts_panel.h
  widgets/combo_fit.h
  run/compare.h
  setup/controller_panel.h
  setup/edit_history.h
  setup/edit_words.h
  run/engine_bridge.h
  setup/field_form.h
  widgets/frame_meter.h
  widgets/labels.h
  widgets/live_chart.h
  window/main_window.h
  run/metrics_panel.h
  setup/device_preset_box.h
  run/long_session_notice.h
  widgets/notice_strip.h
  run/previous_run_mark.h
  widgets/problem_words.h
  widgets/qt_text.h
  setup/profile_panel.h
  setup/profile_store.h
  run/recording_recovery.h
  run/recovery_bar.h
  report/report.h
  report/report_painter.h
  report/report_poses.h
  rehearse/rehearse_fields.h
  rehearse/rehearse_panel.h
  window/export_report.h
  report/report_study.h
  report/report_tuning.h
  report/report_identification.h
  run/run_controller.h
  run/run_controls_text.h
  run/run_history.h
  setup/run_reference.h
  run/run_tool_bar.h
  run/sample_ring.h
  setup/scenario_model.h
  setup/scenario_views.h
  setup/start_angle_default.h
  rehearse/study_runner.h
  rehearse/study_fan_chart.h
  rehearse/study_heat_map.h
  rehearse/study_percentile_table.h
  rehearse/study_nominal.h
  rehearse/study_results_view.h
  rehearse/study_scatter.h
  widgets/toolbar_fitter.h
  window/session_document.h
  window/setup_files.h
  setup/trajectory_panel.h
  setup/trajectory_preview.h
  tune/tune_box_editor.h
  tune/tune_panel.h
  tune/tuning_device_notice.h
  tune/tune_runner.h
  tune/tune_tables.h
  widgets/tuning_overlay_labels.h
  widgets/typing_guard.h
  run/verdict_banner.h
  window/window_chrome.h
  widgets/worker_mailbox.h
  widgets/job_page.h
  run/change_marks.h
  leg/leg_scene.h
  leg/leg_painter.h
  leg/leg_view.h
  leg/replay.h
  leg/leg_panel.h
  window/leg_tab.h
  identify/identify_dialog.h
  identify/identify_entry.h
  identify/identify_results.h
  identify/identify_runner.h
  identify/recording_picker.h
  identify/trace_points.h
  widgets/chart_events.cpp
  widgets/chart_legend.cpp
  run/chart_table.cpp
  run/charts_panel.cpp
  run/charts_panel_side.cpp
  run/charts_panel_setup.cpp
  run/change_marks.cpp
  leg/replay.cpp
  leg/leg_panel.cpp
  window/leg_tab.cpp
  widgets/job_page.cpp
  run/compare.cpp
  setup/controller_panel.cpp
  setup/edit_history.cpp
  setup/edit_words.cpp
  run/engine_bridge.cpp
  setup/field_form.cpp
  setup/field_form_builder.cpp
  widgets/frame_meter.cpp
  widgets/labels.cpp
  widgets/live_chart.cpp
  window/main_window.cpp
  window/main_window_exports.cpp
  run/metrics_panel.cpp
  setup/device_preset_box.cpp
  run/long_session_notice.cpp
  widgets/notice_strip.cpp
  run/previous_run_mark.cpp
  widgets/problem_words.cpp
  setup/profile_panel.cpp
  setup/profile_store.cpp
  run/recording_recovery.cpp
  run/recovery_bar.cpp
  report/report.cpp
  report/report_version.cpp
  report/report_painter.cpp
  report/report_poses.cpp
  report/report_sections.cpp
  report/report_sections.h
  rehearse/rehearse_fields.cpp
  rehearse/rehearse_panel.cpp
  window/export_report.cpp
  report/report_study.cpp
  report/report_tuning.cpp
  report/report_identification.cpp
  run/run_controller.cpp
  run/run_controls_text.cpp
  run/run_history.cpp
  setup/run_reference.cpp
  run/run_tool_bar.cpp
  run/sample_ring.cpp
  setup/scenario_model.cpp
  setup/scenario_views.cpp
  setup/start_angle_default.cpp
  rehearse/study_runner.cpp
  rehearse/study_fan_chart.cpp
  rehearse/study_heat_map.cpp
  rehearse/study_percentile_table.cpp
  rehearse/study_nominal.cpp
  rehearse/study_results_view.cpp
  rehearse/study_scatter.cpp
  widgets/toolbar_fitter.cpp
  window/session_document.cpp
  window/setup_files.cpp
  setup/trajectory_panel.cpp
  setup/trajectory_preview.cpp
  tune/tune_box_editor.cpp
  tune/tune_panel.cpp
  tune/tuning_device_notice.cpp
  tune/tune_runner.cpp
  tune/tune_tables.cpp
  widgets/typing_guard.cpp
  run/verdict_banner.cpp
  window/window_chrome.cpp
  widgets/worker_mailbox.cpp
  leg/leg_scene.cpp
  leg/leg_painter.cpp
  leg/leg_view.cpp
  identify/identify_dialog.cpp
  identify/identify_entry.cpp
  identify/identify_results.cpp
  identify/identify_runner.cpp
  identify/recording_picker.cpp
  identify/trace_points.cpp
  ${PROJECT_SOURCE_DIR}/resources/kjosim.qrc
)
set_target_properties(kjosim_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(kjosim_ui PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(kjosim_ui
  PUBLIC kjosim_engine Qt6::Widgets Qt6::Charts Threads::Threads
  PRIVATE kjosim_warnings)

# The report's header names the build: the version and the git revision at configure time
# ("unknown" outside a git checkout, e.g. a source tarball), compiled into one small file only
# (a new commit then recompiles that file, not the report writer).
find_package(Git QUIET)
set(KJOSIM_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=12
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE kjosim_git_out
    RESULT_VARIABLE kjosim_git_rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(kjosim_git_rc EQUAL 0 AND kjosim_git_out)
    set(KJOSIM_GIT_REVISION "${kjosim_git_out}")
  endif()
endif()
set_source_files_properties(report/report_version.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_DEFINITIONS
  "KJOSIM_VERSION=\"${PROJECT_VERSION}\";KJOSIM_GIT_REVISION=\"${KJOSIM_GIT_REVISION}\"")

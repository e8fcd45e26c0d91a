# kjosim_ui: Qt Widgets + Qt Charts over the engine: windows, panels, charts and the engine
# thread bridge. A static library so the app and the offscreen tests link the same code.
add_library(kjosim_ui STATIC
  include/kjosim/ui/chart_events.h
  include/kjosim/ui/chart_legend.h
  include/kjosim/ui/channels.h
  include/kjosim/ui/chart_table.h
  include/kjosim/ui/charts_panel.h
  include/kjosim/ui/combo_fit.h
  include/kjosim/ui/compare.h
  include/kjosim/ui/controller_panel.h
  include/kjosim/ui/edit_history.h
  include/kjosim/ui/edit_words.h
  include/kjosim/ui/engine_bridge.h
  include/kjosim/ui/field_form.h
  include/kjosim/ui/frame_meter.h
  include/kjosim/ui/labels.h
  include/kjosim/ui/live_chart.h
  include/kjosim/ui/main_window.h
  include/kjosim/ui/metrics_panel.h
  include/kjosim/ui/device_preset_box.h
  include/kjosim/ui/long_session_notice.h
  include/kjosim/ui/notice_strip.h
  include/kjosim/ui/previous_run_mark.h
  include/kjosim/ui/problem_words.h
  include/kjosim/ui/profile_panel.h
  include/kjosim/ui/profile_store.h
  include/kjosim/ui/recording_recovery.h
  include/kjosim/ui/recovery_bar.h
  include/kjosim/ui/report.h
  include/kjosim/ui/report_painter.h
  include/kjosim/ui/rehearse_fields.h
  include/kjosim/ui/rehearse_panel.h
  include/kjosim/ui/export_report.h
  include/kjosim/ui/report_study.h
  include/kjosim/ui/report_tuning.h
  include/kjosim/ui/run_controller.h
  include/kjosim/ui/run_controls_text.h
  include/kjosim/ui/run_history.h
  include/kjosim/ui/run_reference.h
  include/kjosim/ui/run_tool_bar.h
  include/kjosim/ui/sample_ring.h
  include/kjosim/ui/scenario_model.h
  include/kjosim/ui/scenario_views.h
  include/kjosim/ui/start_angle_default.h
  include/kjosim/ui/study_runner.h
  include/kjosim/ui/study_fan_chart.h
  include/kjosim/ui/study_heat_map.h
  include/kjosim/ui/study_percentile_table.h
  include/kjosim/ui/study_results_view.h
  include/kjosim/ui/study_scatter.h
  include/kjosim/ui/toolbar_fitter.h
  include/kjosim/ui/session_document.h
  include/kjosim/ui/setup_files.h
  include/kjosim/ui/trajectory_panel.h
  include/kjosim/ui/trajectory_preview.h
  include/kjosim/ui/tune_box_editor.h
  include/kjosim/ui/tune_panel.h
  include/kjosim/ui/tuning_device_notice.h
  include/kjosim/ui/tune_runner.h
  include/kjosim/ui/tune_tables.h
  include/kjosim/ui/typing_guard.h
  include/kjosim/ui/verdict_banner.h
  include/kjosim/ui/window_chrome.h
  include/kjosim/ui/worker_mailbox.h
  src/chart_events.cpp
  src/chart_legend.cpp
  src/chart_table.cpp
  src/charts_panel.cpp
  src/charts_panel_side.cpp
  src/compare.cpp
  src/controller_panel.cpp
  src/edit_history.cpp
  src/edit_words.cpp
  src/engine_bridge.cpp
  src/field_form.cpp
  src/field_form_builder.cpp
  src/frame_meter.cpp
  src/labels.cpp
  src/live_chart.cpp
  src/main_window.cpp
  src/main_window_exports.cpp
  src/metrics_panel.cpp
  src/device_preset_box.cpp
  src/long_session_notice.cpp
  src/notice_strip.cpp
  src/previous_run_mark.cpp
  src/problem_words.cpp
  src/profile_panel.cpp
  src/profile_store.cpp
  src/recording_recovery.cpp
  src/recovery_bar.cpp
  src/report.cpp
  src/report_painter.cpp
  src/report_sections.cpp
  src/report_sections.h
  src/rehearse_fields.cpp
  src/rehearse_panel.cpp
  src/export_report.cpp
  src/report_study.cpp
  src/report_tuning.cpp
  src/run_controller.cpp
  src/run_controls_text.cpp
  src/run_history.cpp
  src/run_reference.cpp
  src/run_tool_bar.cpp
  src/sample_ring.cpp
  src/scenario_model.cpp
  src/scenario_views.cpp
  src/start_angle_default.cpp
  src/study_runner.cpp
  src/study_fan_chart.cpp
  src/study_heat_map.cpp
  src/study_percentile_table.cpp
  src/study_results_view.cpp
  src/study_scatter.cpp
  src/toolbar_fitter.cpp
  src/session_document.cpp
  src/setup_files.cpp
  src/trajectory_panel.cpp
  src/trajectory_preview.cpp
  src/tune_box_editor.cpp
  src/tune_panel.cpp
  src/tuning_device_notice.cpp
  src/tune_runner.cpp
  src/tune_tables.cpp
  src/typing_guard.cpp
  src/verdict_banner.cpp
  src/window_chrome.cpp
  src/worker_mailbox.cpp
  ${PROJECT_SOURCE_DIR}/resources/kjosim.qrc
)
set_target_properties(kjosim_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(kjosim_ui PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(kjosim_ui
  PUBLIC kjosim_engine Qt6::Widgets Qt6::Charts Threads::Threads
  PRIVATE kjosim_warnings)

# The report's header names the build: the version and the git revision at configure time
# ("unknown" outside a git checkout, e.g. a source tarball).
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
set_source_files_properties(src/report.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
  COMPILE_DEFINITIONS
  "KJOSIM_VERSION=\"${PROJECT_VERSION}\";KJOSIM_GIT_REVISION=\"${KJOSIM_GIT_REVISION}\"")

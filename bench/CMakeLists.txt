# Benchmark executables: they print tables of figures; they are not tests (shared machines are
# noisy). Run them from a Release build: build/default/bench/<name>.
foreach(name fractional_bench closed_loop_bench plant_bench csv_bench study_bench identify_bench
    protocol_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kjosim_engine kjosim_warnings)
endforeach()
if(TARGET kjosim_ui)
  add_executable(chart_redraw_bench chart_redraw_bench.cpp)
  target_link_libraries(chart_redraw_bench PRIVATE kjosim_ui kjosim_engine kjosim_warnings)
  add_executable(leg_view_bench leg_view_bench.cpp)
  target_link_libraries(leg_view_bench PRIVATE kjosim_ui kjosim_engine kjosim_warnings)
  add_executable(leg_realtime_bench leg_realtime_bench.cpp)
  target_link_libraries(leg_realtime_bench PRIVATE kjosim_ui kjosim_engine kjosim_warnings)
  add_executable(report_bench report_bench.cpp)
  target_link_libraries(report_bench PRIVATE kjosim_ui kjosim_engine kjosim_warnings)
endif()

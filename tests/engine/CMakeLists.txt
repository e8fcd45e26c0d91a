# One test executable per engine header (STYLE: tests mirror the tree).
set(KJOSIM_ENGINE_TESTS
  approach_test
  control_laws_test
  controller_test
  controller_changes_test
  scenario_fields_test
  fractional_test
  human_torque_test
  external_torque_test
  simulator_external_torque_test
  leg_geometry_test
  io_test
  motion_io_test
  protocol_io_test
  identification_io_test
  file_io_test
  metrics_test
  simulator_test
  signals_test
  soak_test
  trajectory_test
  verdict_test
  phrase_test
  plant_test
  profile_test
  schema_test
  field_index_test
  study_test
  study_words_test
  study_presets_test
  study_stats_test
  study_folder_test
  problems_test
  data_location_test
  tune_test
  parallel_runs_test
  long_session_test
  saturated_adaptation_test
  device_presets_test
  device_test
  identify_test
  protocol_test
  recording_test
  suggestions_test
  text_fields_test
)
foreach(name ${KJOSIM_ENGINE_TESTS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kjosim_engine kjosim_catch_main kjosim_warnings)
  add_test(NAME engine.${name} COMMAND ${name})
  set_tests_properties(engine.${name} PROPERTIES TIMEOUT 300)
endforeach()

# The paper's claims (docs/paper-claims.md), one test case per row.
add_executable(paper_claims_test paper_claims_test.cpp)
target_link_libraries(paper_claims_test PRIVATE kjosim_engine kjosim_catch_main kjosim_warnings)
add_test(NAME engine.paper_claims COMMAND paper_claims_test)
# Six 200 s sessions among its runs (label long_numerics: not in the sanitizer suite).
set_tests_properties(engine.paper_claims PROPERTIES TIMEOUT 900 LABELS long_numerics)

# One test executable per engine header (STYLE: tests mirror the tree).
set(KJOSIM_ENGINE_TESTS
  controller_test
  fractional_test
  human_torque_test
  io_test
  metrics_test
  simulator_test
  soak_test
  trajectory_test
  verdict_test
  plant_test
  profile_test
)
foreach(name ${KJOSIM_ENGINE_TESTS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kjosim_engine kjosim_catch_main kjosim_warnings)
  target_compile_definitions(${name} PRIVATE KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
  add_test(NAME engine.${name} COMMAND ${name})
  set_tests_properties(engine.${name} PROPERTIES TIMEOUT 300)
endforeach()

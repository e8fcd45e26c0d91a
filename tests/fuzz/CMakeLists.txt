# Parser fuzzing. In every build: `replay` runs the corpus through the targets as ctest tests.
# With -DKJOSIM_BUILD_FUZZ=ON and clang: libFuzzer executables fuzz_<target> (tools/dev.sh fuzz).
add_library(kjosim_fuzz_targets STATIC fuzz_targets.cpp fuzz_emit.cpp)
target_link_libraries(kjosim_fuzz_targets PUBLIC kjosim_engine kjosim_cli_scripts PRIVATE kjosim_warnings)
if(KJOSIM_BUILD_FUZZ)
  target_compile_options(kjosim_fuzz_targets PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_executable(fuzz_replay replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE kjosim_fuzz_targets kjosim_warnings)
foreach(target profile trajectory session protocol csv motion recording emit)
  add_test(NAME fuzz.replay_${target}
           COMMAND fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${target})
  set_tests_properties(fuzz.replay_${target} PROPERTIES TIMEOUT 300)
endforeach()

if(KJOSIM_BUILD_FUZZ)
  foreach(target profile trajectory session protocol csv motion recording emit)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE KJOSIM_FUZZ_TARGET=${target}Target)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE kjosim_fuzz_targets kjosim_warnings)
  endforeach()
endif()

# Runs the real kjosim-cli binary: exit codes, messages, files, determinism.
add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE kjosim_engine kjosim_catch_main kjosim_warnings)
target_compile_definitions(cli_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(cli_test kjosim-cli)
add_test(NAME cli.cli_test COMMAND cli_test)
set_tests_properties(cli.cli_test PROPERTIES TIMEOUT 300)

# kjosim-cli paper: the data, figures, captions and claims of the paper's Figs. 3-9.
add_executable(paper_cli_test paper_cli_test.cpp)
target_link_libraries(paper_cli_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(paper_cli_test PRIVATE KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>")
add_dependencies(paper_cli_test kjosim-cli)
add_test(NAME cli.paper COMMAND paper_cli_test)
# Two full runs of the paper command (label long_numerics: not in the sanitizer suite).
set_tests_properties(cli.paper PROPERTIES TIMEOUT 900 LABELS long_numerics)

# Every README/doc example of program output rerun and compared (tools/check-docs.sh; after a
# deliberate change of output, `bash tools/check-docs.sh --update` rewrites the examples).
# The docs quote the portable Release build: other builds sum the fractional history in another
# order (no SIMD at -O0, FMA with -march=native), so their last digits differ by design.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT KJOSIM_NATIVE AND NOT KJOSIM_SANITIZE)
  add_test(NAME docs.examples
    COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-docs.sh --build ${CMAKE_BINARY_DIR})
  set_tests_properties(docs.examples PROPERTIES TIMEOUT 300)
endif()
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
# kjosim-cli study / study-merge: determinism, shards, worst-session reruns, bad files, cancel.
add_executable(study_cli_test study_cli_test.cpp)
target_link_libraries(study_cli_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(study_cli_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(study_cli_test kjosim-cli)
add_test(NAME cli.study COMMAND study_cli_test)
set_tests_properties(cli.study PROPERTIES TIMEOUT 300)
# kjosim-cli study / study-merge against failing writes and hostile folders and files: whole or
# nothing, no foreign folder replaced, cut or edited shard files refused (issue 22).
add_executable(study_integrity_test study_integrity_test.cpp)
target_link_libraries(study_integrity_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(study_integrity_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(study_integrity_test kjosim-cli)
add_test(NAME cli.study_integrity COMMAND study_integrity_test)
set_tests_properties(cli.study_integrity PROPERTIES TIMEOUT 300)
# kjosim-cli study --emit slurm|parallel (the scripts run task by task, GNU Parallel with a
# failing shard) and study-merge's refusals; the real one-node Slurm cluster is
# tools/cluster-check.sh.
add_executable(study_emit_test study_emit_test.cpp)
target_link_libraries(study_emit_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(study_emit_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(study_emit_test kjosim-cli)
add_test(NAME cli.study_emit COMMAND study_emit_test)
set_tests_properties(cli.study_emit PROPERTIES TIMEOUT 300)
# kjosim-cli profiles names the folder of the bundled profiles and the rule that found it.
add_executable(profiles_source_test profiles_source_test.cpp)
target_link_libraries(profiles_source_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(profiles_source_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(profiles_source_test kjosim-cli)
add_test(NAME cli.profiles_source COMMAND profiles_source_test)
set_tests_properties(cli.profiles_source PROPERTIES TIMEOUT 120)
# kjosim-cli tune: the tuned session and report, --jobs determinism, bad input, exit 4, Ctrl-C.
add_executable(tune_cli_test tune_cli_test.cpp)
target_link_libraries(tune_cli_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(tune_cli_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(tune_cli_test kjosim-cli)
add_test(NAME cli.tune COMMAND tune_cli_test)
set_tests_properties(cli.tune PROPERTIES TIMEOUT 300)
# kjosim-cli against hostile paths: planted links at the recorder's names, a link as the output,
# devices and FIFOs as outputs and inputs (issue 22; docs/robustness.md).
add_executable(hostile_paths_test hostile_paths_test.cpp)
target_link_libraries(hostile_paths_test PRIVATE kjosim_catch_main kjosim_warnings)
target_compile_definitions(hostile_paths_test PRIVATE
  KJOSIM_CLI="$<TARGET_FILE:kjosim-cli>"
  KJOSIM_TEST_PROFILES_DIR="${KJOSIM_BUNDLED_DIR}")
add_dependencies(hostile_paths_test kjosim-cli)
add_test(NAME cli.hostile_paths COMMAND hostile_paths_test)
set_tests_properties(cli.hostile_paths PROPERTIES TIMEOUT 300)
# The emitted scripts' quoting function and text check (app/script_text.h), with real bash.
add_executable(script_text_test script_text_test.cpp)
target_link_libraries(script_text_test PRIVATE kjosim_cli_scripts kjosim_catch_main kjosim_warnings)
add_test(NAME cli.script_text COMMAND script_text_test)
# The CLI prologue (app/cli_common.h): Ctrl-C guard and its restore, the shared option parsers.
add_executable(cli_common_test cli_common_test.cpp set_option_test.cpp)
target_link_libraries(cli_common_test PRIVATE kjosim_cli_common kjosim_catch_main kjosim_warnings)
add_test(NAME cli.cli_common COMMAND cli_common_test)

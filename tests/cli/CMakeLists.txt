# kjosim_cli_test(TARGET TEST [RUNS_CLI] [LIBS lib...] [SOURCES more.cpp...] [TIMEOUT s]
#                 [LABELS label]): the test executable TARGET from TARGET.cpp (and SOURCES),
# linked with LIBS and the Catch2 main, as the ctest TEST.
# RUNS_CLI: it runs the real kjosim-cli (built first) on the bundled profiles; the test finds both
# through tests/support/test_paths.h.
function(kjosim_cli_test target test)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "RUNS_CLI" "TIMEOUT;LABELS" "LIBS;SOURCES")
  add_executable(${target} ${target}.cpp ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} kjosim_catch_main kjosim_warnings)
  if(ARG_RUNS_CLI)
    add_dependencies(${target} kjosim-cli)
  endif()
  add_test(NAME ${test} COMMAND ${target})
  if(ARG_TIMEOUT)
    set_tests_properties(${test} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
  if(ARG_LABELS)
    set_tests_properties(${test} PROPERTIES LABELS ${ARG_LABELS})
  endif()
endfunction()

# Runs the real kjosim-cli binary: exit codes, messages, files, determinism.
kjosim_cli_test(cli_test cli.cli_test RUNS_CLI LIBS kjosim_engine TIMEOUT 300)

# kjosim-cli paper: the data, figures, captions and claims of the paper's Figs. 3-9.
# Two full runs of the paper command (label long_numerics: not in the sanitizer suite).
kjosim_cli_test(paper_cli_test cli.paper RUNS_CLI TIMEOUT 900 LABELS long_numerics)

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
kjosim_cli_test(controller_changes_cli_test cli.controller_changes RUNS_CLI LIBS kjosim_engine
  TIMEOUT 300)
# kjosim-cli run --session with external_torque (a live push replayed bit for bit), validate's
# words for its broken rules.
kjosim_cli_test(external_torque_cli_test cli.external_torque RUNS_CLI LIBS kjosim_engine
  TIMEOUT 300)
# kjosim-cli study / study-merge: determinism, shards, worst-session reruns, bad files, cancel.
kjosim_cli_test(study_cli_test cli.study RUNS_CLI TIMEOUT 300)
# kjosim-cli study --preset (a session rehearsed over a preset) and the identified preset's
# refusal for a table-based profile in study and tune.
kjosim_cli_test(study_preset_cli_test cli.study_preset RUNS_CLI LIBS kjosim_engine TIMEOUT 300)
# kjosim-cli identify on a recording of the bundled identification session: the profile and its
# report, a generic CSV, a window, bad files and options, planted links; and the chain identify ->
# study --preset identified-uncertainty -> tune -> kjosim --report (the GUI program, batch).
kjosim_cli_test(identify_cli_test cli.identify RUNS_CLI LIBS kjosim_engine TIMEOUT 300)
if(TARGET kjosim)
  add_dependencies(identify_cli_test kjosim)
endif()
# kjosim-cli study / study-merge against failing writes and hostile folders and files: whole or
# nothing, no foreign folder replaced, cut or edited shard files refused (issue 22).
kjosim_cli_test(study_integrity_test cli.study_integrity RUNS_CLI TIMEOUT 300)
# kjosim-cli study --emit slurm|parallel (the scripts run task by task, GNU Parallel with a
# failing shard) and study-merge's refusals; the real one-node Slurm cluster is
# tools/cluster-check.sh.
kjosim_cli_test(study_emit_test cli.study_emit RUNS_CLI TIMEOUT 300)
# kjosim-cli profiles names the folder of the bundled profiles and the rule that found it.
kjosim_cli_test(profiles_source_test cli.profiles_source RUNS_CLI TIMEOUT 120)
# kjosim-cli tune: the tuned session and report, --jobs determinism, bad input, exit 4, Ctrl-C.
kjosim_cli_test(tune_cli_test cli.tune RUNS_CLI TIMEOUT 300)
# kjosim-cli against hostile paths: planted links at the recorder's names, a link as the output,
# devices and FIFOs as outputs and inputs (issue 22; docs/robustness.md).
kjosim_cli_test(hostile_paths_test cli.hostile_paths RUNS_CLI TIMEOUT 300)
# The emitted scripts' quoting function and text check (app/script_text.h), with real bash.
kjosim_cli_test(script_text_test cli.script_text LIBS kjosim_cli_scripts)
# The CLI prologue (app/cli_common.h): Ctrl-C guard and its restore, the shared option parsers.
kjosim_cli_test(cli_common_test cli.cli_common LIBS kjosim_cli_common SOURCES set_option_test.cpp)

# Protocols and OpenSim motion files from the command line: bad files, run --protocol, .mot/.sto.
kjosim_cli_test(protocol_cli_test cli.protocol RUNS_CLI TIMEOUT 300)
# verdict_suggestions in the metrics JSON, and their edits through --set.
kjosim_cli_test(suggestions_cli_test cli.suggestions RUNS_CLI TIMEOUT 300)

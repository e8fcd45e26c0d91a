find_package(CLI11 2.1 REQUIRED)

# The text of the scripts `study --emit` writes, apart from the CLI so that the fuzz target of
# their quoting (tests/fuzz, target emit) links it alone.
add_library(kjosim_cli_scripts STATIC script_text.cpp study_scripts.cpp)
target_include_directories(kjosim_cli_scripts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kjosim_cli_scripts PUBLIC kjosim_engine PRIVATE kjosim_warnings)
if(KJOSIM_BUILD_FUZZ)
  target_compile_options(kjosim_cli_scripts PRIVATE -fsanitize=fuzzer-no-link)
endif()

# The prologue every command shares (cli_common.h: exit codes, Ctrl-C, shared option parsers),
# a library of its own so that tests/cli/cli_common_test.cpp links it alone.
add_library(kjosim_cli_common STATIC cli_common.cpp set_option.cpp)
target_include_directories(kjosim_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kjosim_cli_common PUBLIC kjosim_engine PRIVATE kjosim_warnings)

add_executable(kjosim-cli kjosim_cli.cpp paper_figures.cpp study_command.cpp
  study_emit.cpp study_shards_check.cpp tune_command.cpp identify_command.cpp device_option.cpp protocol_table.cpp cli_man_page.cpp man_page.cpp)
target_link_libraries(kjosim-cli PRIVATE kjosim_cli_common kjosim_cli_scripts kjosim_engine
  CLI11::CLI11 kjosim_warnings)
target_compile_definitions(kjosim-cli PRIVATE KJOSIM_VERSION="${PROJECT_VERSION}")

if(KJOSIM_BUILD_GUI AND TARGET kjosim_ui)
  add_executable(kjosim kjosim_gui.cpp gui_options.cpp man_page.cpp report_command.cpp)
  target_link_libraries(kjosim PRIVATE kjosim_ui kjosim_engine CLI11::CLI11 kjosim_warnings)
  target_compile_definitions(kjosim PRIVATE KJOSIM_VERSION="${PROJECT_VERSION}")
endif()

# The man pages, generated at build time by the programs themselves from the option definitions
# that --help prints (so they cannot drift), compressed as Debian installs them (gzip -9n: no
# name or time stamp, the same bytes every build). No display needed: --help-man of the GUI
# runs on a QCoreApplication. Leak checking is off for this one call (sanitizer builds).
find_program(KJOSIM_GZIP gzip REQUIRED)
set(KJOSIM_MAN_PAGES "")
foreach(program kjosim-cli kjosim)
  if(NOT TARGET ${program})
    continue()
  endif()
  set(page "${CMAKE_CURRENT_BINARY_DIR}/${program}.1")
  add_custom_command(OUTPUT "${page}.gz"
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DARGS=--help-man
            -DOUTPUT=${page} -P ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
    COMMAND "${KJOSIM_GZIP}" -9nf "${page}"
    DEPENDS ${program} ${PROJECT_SOURCE_DIR}/cmake/run_to_file.cmake
    COMMENT "Generating ${program}(1) from its option definitions"
    VERBATIM)
  list(APPEND KJOSIM_MAN_PAGES "${page}.gz")
endforeach()
add_custom_target(kjosim_man_pages ALL DEPENDS ${KJOSIM_MAN_PAGES})
set(KJOSIM_MAN_PAGES "${KJOSIM_MAN_PAGES}" PARENT_SCOPE)

# Catch2 v2 (Debian's catch2 package): one shared main, one executable per room.
add_library(kjosim_catch_main STATIC catch_main.cpp)
target_link_libraries(kjosim_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(engine)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(KJOSIM_BUILD_GUI AND TARGET kjosim_ui)
  add_subdirectory(ui)
  add_subdirectory(app)
  add_subdirectory(i18n)
endif()

# Every link of every Markdown file stays inside the repository and names a file that exists
# (tools/check-links.sh); the self-test shows the checker refuses each kind of bad link.
add_test(NAME docs.links COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-links.sh)
add_test(NAME docs.links_selftest
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs/check_links_test.sh
          ${PROJECT_SOURCE_DIR}/tools/check-links.sh)

# Every include of engine/ and ui/ keeps to the folder table of docs/architecture.md
# (tools/check-layers.sh); the self-test plants each kind of breach in a copy and sees it refused.
add_test(NAME docs.layers COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-layers.sh)
add_test(NAME docs.layers_selftest
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs/check_layers_test.sh
          ${PROJECT_SOURCE_DIR}/tools/check-layers.sh)

# Sanitizer builds run every test but those labelled long_numerics (tools/dev.sh, ctest preset
# `debug`), so they do not build the executables only those tests run: the paper's claims, the
# paper command's test and the GUI/CLI agreement test with the GUI app it starts. `cmake --build
# ... --target NAME` still builds any of them on request.
if(KJOSIM_SANITIZE)
  foreach(name paper_claims_test paper_cli_test gui_cli_agreement_test kjosim)
    if(TARGET ${name})
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
  endforeach()
endif()

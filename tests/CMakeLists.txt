# Catch2 v2 (Debian's catch2 package): one shared main, one executable per room.
add_library(kjosim_catch_main STATIC catch_main.cpp)
target_link_libraries(kjosim_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(engine)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(KJOSIM_BUILD_GUI AND TARGET kjosim_ui)
  add_subdirectory(ui)
  add_subdirectory(app)
endif()

# Every link of every Markdown file stays inside the repository and names a file that exists
# (tools/check-links.sh); the self-test shows the checker refuses each kind of bad link.
add_test(NAME docs.links COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-links.sh)
add_test(NAME docs.links_selftest
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs/check_links_test.sh
          ${PROJECT_SOURCE_DIR}/tools/check-links.sh)

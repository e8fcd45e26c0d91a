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

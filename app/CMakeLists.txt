find_package(CLI11 2.1 REQUIRED)

add_executable(kjosim-cli kjosim_cli.cpp paper_figures.cpp study_command.cpp
  study_emit.cpp study_shards_check.cpp)
target_link_libraries(kjosim-cli PRIVATE kjosim_engine CLI11::CLI11 kjosim_warnings)

if(KJOSIM_BUILD_GUI AND TARGET kjosim_ui)
  add_executable(kjosim kjosim_gui.cpp)
  target_link_libraries(kjosim PRIVATE kjosim_ui kjosim_engine CLI11::CLI11 kjosim_warnings)
endif()

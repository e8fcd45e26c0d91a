# kjosim_engine: C++17 + Eigen + nlohmann::json. No Qt.
add_library(kjosim_engine
  src/control_laws.cpp
  src/controller.cpp
  src/controller_changes.cpp
  src/control_law_pd.cpp
  src/fractional.cpp
  src/human_torque.cpp
  src/file_io.cpp
  src/io_csv.cpp
  src/io_documents.cpp
  src/io_json.cpp
  src/paper.cpp
  src/approach.cpp
  src/metrics.cpp
  src/plant.cpp
  src/problem.cpp
  src/device.cpp
  src/profile.cpp
  src/profile_folders.cpp
  src/recorder.cpp
  src/schema.cpp
  src/schema_doc.cpp
  src/session_io.cpp
  src/simulator.cpp
  src/study.cpp
  src/study_io.cpp
  src/device_presets.cpp
  src/study_presets.cpp
  src/study_folder.cpp
  src/study_results_io.cpp
  src/study_words.cpp
  src/study_stats.cpp
  src/sliding_mode_laws.cpp
  src/trajectory.cpp
  src/tune.cpp
  src/tune_io.cpp
  src/verdict.cpp
)
target_include_directories(kjosim_engine PUBLIC include)
# The gain tuner's optimisers (kjosim/tune.h): Debian's libnlopt-cxx-dev, found by its CMake
# config (cmake/nlopt_cxx/NLoptConfig.cmake, target NLopt::nlopt_cxx).
find_package(NLopt 2.7 CONFIG REQUIRED NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
target_link_libraries(kjosim_engine PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json NLopt::nlopt_cxx kjosim_warnings)
# The data lookup (kjosim/data_location.h) finds an installed share/kjosim relative to the
# executable: only this relative path is compiled in, no folder of the build machine.
file(RELATIVE_PATH KJOSIM_BINDIR_TO_DATADIR "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}")
target_compile_definitions(kjosim_engine PRIVATE KJOSIM_BINDIR_TO_DATADIR="${KJOSIM_BINDIR_TO_DATADIR}")
set_target_properties(kjosim_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# '#pragma omp simd' vectorises the fractional history's reductions (no OpenMP runtime needed);
# libm calls need not set errno (same results, fewer instructions around each call).
target_compile_options(kjosim_engine PRIVATE -fopenmp-simd -fno-math-errno)


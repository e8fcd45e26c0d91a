# kjosim_engine: C++17 + Eigen + nlohmann::json. No Qt.
# A control law is its own file, control/control_law_<token>.cpp: built without a line here.
file(GLOB KJOSIM_CONTROL_LAWS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/control/control_law_*.cpp)
add_library(kjosim_engine
  ${KJOSIM_CONTROL_LAWS}
  control/control_laws.cpp
  control/controller.cpp
  control/controller_changes.cpp
  control/scenario_fields.cpp
  control/fractional.cpp
  model/external_torque.cpp
  model/human_torque.cpp
  model/identification.cpp
  identify/fit_parts.cpp
  identify/identify.cpp
  identify/identify_io.cpp
  identify/recording.cpp
  identify/zero_phase.cpp
  model/leg_geometry.cpp
  io/file_io.cpp
  io/io_csv.cpp
  io/io_documents.cpp
  io/io_json.cpp
  io/motion_io.cpp
  io/protocol_io.cpp
  io/sto_recorder.cpp
  paper/compare_claims.cpp
  paper/paper.cpp
  paper/paper_claims.cpp
  model/approach.cpp
  model/protocol.cpp
  model/protocol_reference.cpp
  run/metrics.cpp
  run/parallel_runs.cpp
  model/plant.cpp
  schema/problem.cpp
  model/device.cpp
  model/profile.cpp
  io/profile_folders.cpp
  io/recorder.cpp
  schema/field_index.cpp
  schema/phrase.cpp
  schema/schema.cpp
  study/schema_doc.cpp
  io/session_io.cpp
  run/simulator.cpp
  run/simulator_external_torque.cpp
  run/simulator_protocol.cpp
  run/suggestions.cpp
  study/study.cpp
  study/study_envelope.cpp
  study/study_runs.cpp
  study/study_sampling.cpp
  study/study_io.cpp
  run/device_presets.cpp
  study/study_presets.cpp
  study/study_folder.cpp
  study/study_results_io.cpp
  study/study_words.cpp
  study/study_stats.cpp
  control/sliding_mode_laws.cpp
  model/trajectory.cpp
  tune/tune.cpp
  tune/tune_candidates.cpp
  tune/tune_judge.cpp
  tune/tune_options.cpp
  tune/tune_runs.cpp
  tune/tune_search.cpp
  tune/tune_io.cpp
  model/verdict.cpp
)
# Includes name the file from the repository root ("engine/run/simulator.h"): the include line
# says the folder, and the folders are the architecture (docs/architecture.md).
target_include_directories(kjosim_engine PUBLIC ${PROJECT_SOURCE_DIR})
# The gain tuner's optimisers (engine/tune/tune.h): Debian's libnlopt-cxx-dev, found by its CMake
# config (cmake/nlopt_cxx/NLoptConfig.cmake, target NLopt::nlopt_cxx).
# SHA-256 of a recording (engine/identify/recording.h): Debian's libssl-dev.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(NLopt 2.7 CONFIG REQUIRED NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
target_link_libraries(kjosim_engine PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json NLopt::nlopt_cxx OpenSSL::Crypto kjosim_warnings)
# The data lookup (engine/io/data_location.h) finds an installed share/kjosim relative to the
# executable: only this relative path is compiled in, no folder of the build machine.
file(RELATIVE_PATH KJOSIM_BINDIR_TO_DATADIR "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}")
target_compile_definitions(kjosim_engine PRIVATE KJOSIM_BINDIR_TO_DATADIR="${KJOSIM_BINDIR_TO_DATADIR}")
set_target_properties(kjosim_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# '#pragma omp simd' vectorises the fractional history's reductions (no OpenMP runtime needed);
# libm calls need not set errno (same results, fewer instructions around each call).
target_compile_options(kjosim_engine PRIVATE -fopenmp-simd -fno-math-errno)


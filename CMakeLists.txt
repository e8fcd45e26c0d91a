cmake_minimum_required(VERSION 3.25)
project(kjosim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KJOSIM_BUILD_GUI "Build the Qt desktop application" ON)
option(KJOSIM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(KJOSIM_BUILD_BENCH "Build the benchmark executables" ON)
set(KJOSIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")
option(KJOSIM_BUILD_FUZZ "Build the libFuzzer parser targets (needs clang)" OFF)
# ccache, when the machine has it, makes rebuilds and a second checkout's build cheap; it does not
# change what is compiled. KJOSIM_CCACHE=OFF turns it off.
option(KJOSIM_CCACHE "Compile through ccache when it is installed" ON)
if(KJOSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(KJOSIM_CCACHE_PROGRAM ccache)
  if(KJOSIM_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${KJOSIM_CCACHE_PROGRAM}")
  endif()
endif()
option(KJOSIM_NATIVE "Optimise for this machine's CPU (-march=native); results then differ in the last bits between CPUs" OFF)

# Our own code: warnings are errors. Third-party headers come in as SYSTEM includes.
add_library(kjosim_warnings INTERFACE)
target_compile_options(kjosim_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(KJOSIM_NATIVE)
  # On every target of ours alike: Eigen's alignment differs with the ISA, so mixing would break
  # its ABI. GCC 12 reports false array-bounds / maybe-uninitialized warnings inside Eigen's
  # AVX-512 kernels (not our code), so those are not errors in this build.
  target_compile_options(kjosim_warnings INTERFACE -march=native -Wno-array-bounds -Wno-maybe-uninitialized)
endif()
if(KJOSIM_SANITIZE)
  target_compile_options(kjosim_warnings INTERFACE -fsanitize=${KJOSIM_SANITIZE} -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=all)
  target_link_options(kjosim_warnings INTERFACE -fsanitize=${KJOSIM_SANITIZE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

include(GNUInstallDirs)
# The build tree's marker (its first line: the source folder, the build tree's data root). Nothing
# compiles a path of this machine in: the programs find their data through
# engine/io/data_location.h and the tests their files and programs through
# tests/support/test_paths.h, both by this file (and compile commands stay the same in every
# checkout, so a fresh clone hits the compiler cache).
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/kjosim-build-tree.txt" "${CMAKE_CURRENT_SOURCE_DIR}\n")

add_subdirectory(engine)
if(KJOSIM_BUILD_FUZZ)
  # libFuzzer's coverage instrumentation in the code the fuzz targets run: the engine (all the
  # parsers) and the targets themselves (tests/fuzz). The UI and the test executables of the same
  # build are not instrumented: they share the engine library, and with it they are the
  # sanitizer suite (tools/dev.sh), so the engine is compiled once for both. Without libFuzzer's
  # driver the coverage callbacks are the sanitizer runtime's no-ops.
  target_compile_options(kjosim_engine PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(kjosim_engine INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(KJOSIM_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Test)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(KJOSIM_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()
if(KJOSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# cmake --install and the Debian package (docs/packaging.md).
include(cmake/install.cmake)
include(cmake/packaging.cmake)

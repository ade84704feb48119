cmake_minimum_required(VERSION 3.22)
project(climbcover VERSION 0.1.0 LANGUAGES C CXX)  # C: for find_package(MPI), see below

# climbcover: full-coverage inspection paths for climbing robots on aircraft.
# Every dependency comes from Debian packages (tools/setup installs them).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(CLIMBCOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLIMBCOVER_BENCH "Build the benchmarks in tools/bench" ON)
if(CLIMBCOVER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets in tools/fuzzers (clang only; build-fuzz, see tools/fuzz).
# Everything is instrumented for coverage and ASan+UBSan; the fuzz
# executables add libFuzzer's main at link time.
option(CLIMBCOVER_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(CLIMBCOVER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CLIMBCOVER_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)  # imgcodecs: tests and bench_plot only
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
# RE2 (part rules): Debian ships only a pkg-config file for it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RE2 REQUIRED IMPORTED_TARGET re2)
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)
# VTK (pulled in by PCL's io component) names MPI::MPI_C in its targets.
find_package(MPI COMPONENTS C)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search features)
find_package(OpenMP)
find_package(GTest REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# PCL: we link its component libraries by name (src/cloud), not
# PCL_LIBRARIES, which drags in VTK targets that need MPI.

# One static library per pipeline stage, so the dependency graph of the code
# is the pipeline: core <- mesh <- cloud <- grid <- plan <- io/render <- cli.
add_subdirectory(src)
add_subdirectory(tools)

# Our own switch: a dependency's CMake config turns BUILD_TESTING off.
option(CLIMBCOVER_TESTS "Build the GoogleTest suite" ON)
if(CLIMBCOVER_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

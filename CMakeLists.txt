cmake_minimum_required(VERSION 3.20)
project(wetGranular VERSION 0.1.0 LANGUAGES CXX)

# An optimised build unless asked otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DEM_BUILD_BENCHMARKS "Build the benchmarks (benchmarks/, not run by ctest)" ON)
# On by default: the pair kernels' lanes take the build machine's vector width (8 doubles with
# AVX-512, 2 with the x86-64 baseline's SSE2; 1.21x on the dry flow here). OFF builds binaries that
# run on any x86-64 and give the same bits on each of them.
option(DEM_NATIVE "Tune for the build machine (-march=native)" ON)
option(DEM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; etc/robustness/fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# sqrt without the errno branch (no code here reads errno): one compare and jump less per square root.
add_compile_options(-fno-math-errno)
if(DEM_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native DEM_HAVE_MARCH_NATIVE)
  if(DEM_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native)
    # GCC 12's AVX-512 intrinsics start from _mm512_undefined_*(), which its -Wmaybe-uninitialized
    # reports once they are inlined (in Eigen's reductions and the pair loop's scan): false
    # positives inside the compiler's own header: 427 of the tuned build's 428 warnings.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      add_compile_options(-Wno-maybe-uninitialized)
    endif()
  else()
    message(STATUS "DEM_NATIVE: the compiler does not take -march=native; building for its default target")
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP COMPONENTS CXX)  # optional: threads in the pair loop and the integrator
find_package(MPI COMPONENTS CXX)     # optional: wetFlowSolver -parallel (Open MPI, libopenmpi-dev)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# The five executables land in bin/ at the top of the repository (docs/user/case-format.md).
set(DEM_BIN_DIR ${CMAKE_SOURCE_DIR}/bin)

add_subdirectory(libs)
add_subdirectory(applications)
if(DEM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(DEM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(DEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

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
# run on any x86-64; the time-loop applications then start their variant for the processor's
# x86-64 level (DEM_INSTRUCTION_SET_VARIANTS below), and DEM_INSTRUCTION_SET=baseline at run time
# gives the same bits on every x86-64.
option(DEM_NATIVE "Tune for the build machine (-march=native)" ON)
option(DEM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; etc/robustness/fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# sqrt without the errno branch (no code here reads errno): one compare and jump less per square root.
add_compile_options(-fno-math-errno)
include(CheckCXXCompilerFlag)
# Set by a portable build for the variants it builds of the time-loop applications (below): this
# build is then one x86-64 level's (-march=<level>), its executables go to bin/<level>/.
set(DEM_INSTRUCTION_SET_LEVEL "" CACHE STRING "internal: the x86-64 level of a portable build's variant")
mark_as_advanced(DEM_INSTRUCTION_SET_LEVEL)
set(DEM_NATIVE_ACTIVE OFF)
if(DEM_INSTRUCTION_SET_LEVEL)
  add_compile_options(-march=${DEM_INSTRUCTION_SET_LEVEL})
elseif(DEM_NATIVE)
  check_cxx_compiler_flag(-march=native DEM_HAVE_MARCH_NATIVE)
  if(DEM_HAVE_MARCH_NATIVE)
    set(DEM_NATIVE_ACTIVE ON)
    add_compile_options(-march=native)
  else()
    message(STATUS "DEM_NATIVE: the compiler does not take -march=native; building for its default target")
  endif()
endif()
# A processor newer than the compiler: GCC's -march=native then tunes for the closest family it
# knows, which may lack AVX-512 while the processor has it (GCC 12 on an AMD EPYC with AVX-512
# tunes for znver3). Generic tuning ran the dry flow 1.108x faster there (wet 0.994x;
# docs/performance.md, "Builds"). An -mtune in CMAKE_CXX_FLAGS is left as it is.
if(DEM_NATIVE_ACTIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_FLAGS MATCHES "-mtune=")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target OUTPUT_VARIABLE dem_native_target
                  ERROR_QUIET RESULT_VARIABLE dem_native_query)
  string(REGEX MATCH "-mtune=[ \t]+([A-Za-z0-9_.-]+)" dem_tune_line "${dem_native_target}")
  set(dem_native_tune "${CMAKE_MATCH_1}")
  string(REGEX MATCH "-mavx512f[ \t]+\\[enabled\\]" dem_native_avx512 "${dem_native_target}")
  set(dem_avx512_tunes knl knm skylake-avx512 cannonlake icelake-client icelake-server cascadelake cooperlake tigerlake
      rocketlake sapphirerapids graniterapids graniterapids-d emeraldrapids znver4 znver5)
  if(dem_native_query EQUAL 0 AND dem_native_avx512 AND dem_native_tune AND NOT dem_native_tune IN_LIST dem_avx512_tunes)
    add_compile_options(-mtune=generic)
    message(STATUS "DEM_NATIVE: AVX-512, but -march=native tunes for ${dem_native_tune}, a family without it: -mtune=generic")
  endif()
endif()
# GCC 12's AVX-512 intrinsics start from _mm512_undefined_*(), which its -Wmaybe-uninitialized
# reports once they are inlined (in Eigen's reductions and the pair loop's scan): false positives
# inside the compiler's own header: 427 of the tuned build's 428 warnings.
if((DEM_INSTRUCTION_SET_LEVEL OR DEM_NATIVE_ACTIVE) AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-maybe-uninitialized)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP COMPONENTS CXX)  # optional: threads in the pair loop and the integrator
find_package(MPI COMPONENTS CXX)     # optional: wetFlowSolver -parallel (Open MPI, libopenmpi-dev)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# The five executables land in bin/ at the top of the repository (docs/user/case-format.md); a
# level's variants in bin/<level>/.
set(DEM_BIN_DIR ${CMAKE_SOURCE_DIR}/bin)
if(DEM_INSTRUCTION_SET_LEVEL)
  set(DEM_BIN_DIR ${CMAKE_SOURCE_DIR}/bin/${DEM_INSTRUCTION_SET_LEVEL})
endif()

# A portable build (DEM_NATIVE OFF) on x86-64 also builds packGenerator, baseGlue and wetFlowSolver
# for these levels, and its own executables start the best one the processor runs
# (libs/app/include/dem/app/InstructionSet.hpp; docs/user/getting-started.md). Empty: none.
set(dem_default_variants "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  check_cxx_compiler_flag(-march=x86-64-v4 DEM_HAVE_MARCH_X86_64_V4)
  if(DEM_HAVE_MARCH_X86_64_V4)
    set(dem_default_variants "x86-64-v3;x86-64-v4")
  endif()
endif()
set(DEM_INSTRUCTION_SET_VARIANTS "${dem_default_variants}" CACHE STRING
    "x86-64 levels a portable build also builds the time-loop applications for (empty: none)")
foreach(level ${DEM_INSTRUCTION_SET_VARIANTS})
  if(NOT level MATCHES "^x86-64-v[34]$")
    message(FATAL_ERROR "DEM_INSTRUCTION_SET_VARIANTS: '${level}': expected x86-64-v3 or x86-64-v4 (a list, or empty for none)")
  endif()
endforeach()
if(DEM_NATIVE_ACTIVE OR DEM_INSTRUCTION_SET_LEVEL)
  set(DEM_VARIANTS_BUILT "")  # a native build, or a variant itself: no variants
else()
  set(DEM_VARIANTS_BUILT ${DEM_INSTRUCTION_SET_VARIANTS})
endif()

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

# libFuzzer targets (issue 7): the dictionary parser and the particle reader. Clang only, with
# -DDEM_BUILD_FUZZERS=ON; the whole build is then instrumented for coverage and AddressSanitizer/
# UndefinedBehaviorSanitizer. etc/robustness/fuzz configures, builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DEM_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(target DictionaryFuzzer ParticleFileFuzzer)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(DictionaryFuzzer PRIVATE dem::caseio)
target_link_libraries(ParticleFileFuzzer PRIVATE dem::vtkio)

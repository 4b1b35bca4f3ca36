# Case I/O: OpenFOAM-style dictionaries, case directories and time folders, atomic writes,
# plain-text tables and the command line shared by the five applications (docs/user/case-format.md).
add_library(dem_caseio
  src/AtomicFile.cpp
  src/AtomicDirectory.cpp
  src/Arguments.cpp
  src/CaseDirectory.cpp
  src/Dictionary.cpp
  src/DictionaryParser.cpp
  src/DictionaryText.cpp
  src/DictionaryWriter.cpp
  src/EditDistance.cpp
  src/GuardedMain.cpp
  src/InputFile.cpp
  src/Lexer.cpp
  src/NumberText.cpp
  src/Range.cpp
  src/Table.cpp
  src/TimeName.cpp
  src/TimeSelection.cpp)
add_library(dem::caseio ALIAS dem_caseio)
target_include_directories(dem_caseio
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dem_caseio PUBLIC dem::core Eigen3::Eigen Boost::program_options)

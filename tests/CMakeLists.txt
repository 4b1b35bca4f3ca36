include(GoogleTest)

# dem_add_test(<folder> <Name> [libraries...]) builds tests/<folder>/<Name>.cpp and registers each
# of its GoogleTest cases in ctest as <folder>:<Suite>.<Case>.
function(dem_add_test folder name)
  set(target test_${folder}_${name})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_definitions(${target} PRIVATE
    DEM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEM_BIN_DIR="${DEM_BIN_DIR}")
  gtest_discover_tests(${target} TEST_PREFIX "${folder}:" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${folder})
endfunction()

set(DEM_TEST_FOLDERS core contact neighbour boundary integrate setup solver caseio vtkio post applications etc tutorials robustness docs parallel
    CACHE STRING "The test folders to build (all by default)")
# A build folder configured before docs/ existed keeps the old default in its cache: give it the new one.
if(DEM_TEST_FOLDERS STREQUAL "core;contact;neighbour;boundary;integrate;setup;solver;caseio;vtkio;post;applications;etc;tutorials;robustness")
  set(DEM_TEST_FOLDERS core contact neighbour boundary integrate setup solver caseio vtkio post applications etc tutorials robustness docs
      CACHE STRING "The test folders to build (all by default)" FORCE)
endif()
if(DEM_TEST_FOLDERS STREQUAL "core;contact;neighbour;boundary;integrate;setup;solver;caseio;vtkio;post;applications;etc;tutorials;robustness;docs")
  set(DEM_TEST_FOLDERS core contact neighbour boundary integrate setup solver caseio vtkio post applications etc tutorials robustness docs parallel
      CACHE STRING "The test folders to build (all by default)" FORCE)
endif()
set(dem_test_needs_parallel dem::parallel)
# The library each test folder needs: a partial developer build (DEM_LIB_FOLDERS) skips the rest.
set(dem_test_needs_applications dem::application)
set(dem_test_needs_robustness dem::application)
set(dem_test_needs_docs dem::application)
set(dem_test_needs_post dem::post)
set(dem_test_needs_setup dem::setup)
set(dem_test_needs_caseio dem::caseio)
set(dem_test_needs_vtkio dem::vtkio)
foreach(folder ${DEM_TEST_FOLDERS})
  set(needed ${dem_test_needs_${folder}})
  if(needed AND NOT TARGET ${needed})
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# One thin main per application (docs/developer/architecture.md); the executables land in bin/.
function(dem_add_application name)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/${name}.cpp)
    return()
  endif()
  foreach(library ${ARGN})  # a partial developer build (DEM_LIB_FOLDERS) may leave some out
    if(NOT TARGET ${library})
      return()
    endif()
  endforeach()
  add_executable(${name} ${name}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${DEM_BIN_DIR})
endfunction()

dem_add_application(packGenerator dem::application)
dem_add_application(baseGlue      dem::application)
dem_add_application(wetFlowSolver dem::application)
if(TARGET wetFlowSolver AND TARGET dem::parallel)
  target_link_libraries(wetFlowSolver PRIVATE dem::parallel)  # -parallel: MPI
  target_compile_definitions(wetFlowSolver PRIVATE DEM_HAVE_MPI=1)
endif()
dem_add_application(layerProfile  dem::tools)
dem_add_application(forcePdf      dem::tools)
dem_add_application(steadyState   dem::tools)
dem_add_application(decomposeCase   dem::application)
dem_add_application(reconstructCase dem::application)
dem_add_application(caseDict        dem::tools)
dem_add_application(parameterStudy  dem::tools)

# A portable build's variants (DEM_VARIANTS_BUILT, the top CMakeLists.txt): this source tree built
# again for each x86-64 level, with only the time-loop applications, into bin/<level>/. The
# baseline's executables depend on them, so that what the tests run is complete.
if(DEM_VARIANTS_BUILT)
  include(ExternalProject)
  set(dem_variant_apps packGenerator baseGlue wetFlowSolver)
  foreach(level ${DEM_VARIANTS_BUILT})
    if(CMAKE_GENERATOR MATCHES "Makefiles")
      set(build_command $(MAKE) ${dem_variant_apps})  # under the top make's job server
    else()
      set(build_command ${CMAKE_COMMAND} --build <BINARY_DIR> --target ${dem_variant_apps})
    endif()
    ExternalProject_Add(variant-${level}
      SOURCE_DIR ${PROJECT_SOURCE_DIR}
      BINARY_DIR ${PROJECT_BINARY_DIR}/variant-${level}
      CMAKE_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS} -DDEM_NATIVE=OFF -DDEM_INSTRUCTION_SET_LEVEL=${level}
                 -DDEM_BUILD_TESTS=OFF -DDEM_BUILD_BENCHMARKS=OFF -DDEM_BUILD_FUZZERS=OFF
      # bin/<level>/ made again if it was removed since the variant was configured.
      BUILD_COMMAND ${CMAKE_COMMAND} -E make_directory ${DEM_BIN_DIR}/${level}
            COMMAND ${build_command}
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON)
    foreach(app ${dem_variant_apps})
      if(TARGET ${app})
        add_dependencies(${app} variant-${level})
      endif()
    endforeach()
  endforeach()
  string(REPLACE ";" "," dem_variant_list "${DEM_VARIANTS_BUILT}")
  message(STATUS "Portable build: the time-loop applications also for ${dem_variant_list} (bin/<level>/)")
endif()

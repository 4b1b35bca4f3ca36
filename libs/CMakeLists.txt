# One target per library; dependencies run one way (docs/developer/architecture.md):
# core <- simd <- contact, neighbour <- pairloop; boundary, integrate, pairloop <- solver; core <- setup;
# core <- caseio <- vtkio, post; app <- parallel (MPI); app, post <- tools; applications <- all.
set(DEM_LIB_FOLDERS core simd contact neighbour pairloop boundary integrate setup solver caseio vtkio post app parallel tools
    CACHE STRING "The library folders to build (all by default; for partial developer builds)")
# A build folder configured before libs/parallel, libs/tools or libs/simd and libs/pairloop existed keeps an old default in its cache: give it
# the new one.
if(DEM_LIB_FOLDERS STREQUAL "core;contact;neighbour;boundary;integrate;setup;solver;caseio;vtkio;post;app"
   OR DEM_LIB_FOLDERS STREQUAL "core;contact;neighbour;boundary;integrate;setup;solver;caseio;vtkio;post;app;parallel"
   OR DEM_LIB_FOLDERS STREQUAL "core;contact;neighbour;boundary;integrate;setup;solver;caseio;vtkio;post;app;parallel;tools")
  set(DEM_LIB_FOLDERS core simd contact neighbour pairloop boundary integrate setup solver caseio vtkio post app parallel tools
      CACHE STRING "The library folders to build (all by default; for partial developer builds)" FORCE)
endif()
foreach(lib ${DEM_LIB_FOLDERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()

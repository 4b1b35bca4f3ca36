# dem::vtkio tests. Most link VTK directly too, to inspect the files as a user's script would;
# PublicHeadersTest links dem::vtkio alone, to prove that VTK stays private to it.
foreach(name ParticleFileTest ContactFileTest CollectionTest BrokenFileTest)
  dem_add_test(vtkio ${name} dem::vtkio ${VTK_LIBRARIES})
  target_include_directories(test_vtkio_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
dem_add_test(vtkio PublicHeadersTest dem::vtkio)

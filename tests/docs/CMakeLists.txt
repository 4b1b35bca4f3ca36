# The documentation against the code (issue 27): the application pages against -help, the case
# format against the keywords the code reads, no citation of a document outside the repository,
# the relative links of README.md and docs/, and the README's size.
set(dem_check_docs ${CMAKE_CURRENT_SOURCE_DIR}/checkDocs.py)
foreach(check ApplicationPages:help-pages CaseFormatKeywords:keywords Citations:citations
              MarkdownLinks:links ReadmeSize:readme-size)
  string(REPLACE ":" ";" parts ${check})
  list(GET parts 0 name)
  list(GET parts 1 mode)
  set(extra)
  if(mode STREQUAL help-pages)
    set(extra ${DEM_BIN_DIR})
  endif()
  add_test(NAME docs:${name} COMMAND python3 ${dem_check_docs} ${PROJECT_SOURCE_DIR} ${mode} ${extra})
  set_tests_properties(docs:${name} PROPERTIES LABELS docs)
endforeach()

# Robustness from outside (issue #6): yaml-cpp's traps end to end, and the README's failure
# catalogue, one test per row (failure_catalogue.cmake). Arguments as in cli.cmake.
add_test(NAME cli.yaml_traps
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/yaml_traps.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(cli.yaml_traps PROPERTIES TIMEOUT 600 LABELS cli)

# One test per row of the README's failure catalogue (between <!-- section:failures --> and
# <!-- /section:failures -->), named failures.<row>: the row's first cell in lower case, words
# joined by '_'. failure_catalogue.sh knows how to cause each row's failure and checks the exit
# code and the example message that the row shows; a row it does not know fails, so the table
# and the tests cannot drift apart.
set(readme ${PROJECT_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${readme})
set(catalogue_rows "")
if(EXISTS ${readme})
  file(READ ${readme} readme_text)
  string(FIND "${readme_text}" "<!-- section:failures -->" section_start)
  string(FIND "${readme_text}" "<!-- /section:failures -->" section_end)
  if(section_start GREATER -1 AND section_end GREATER section_start)
    math(EXPR section_length "${section_end} - ${section_start}")
    string(SUBSTRING "${readme_text}" ${section_start} ${section_length} section)
    string(REGEX MATCHALL "\n\\| [A-Za-z][^|\n]* \\| [0-9]+ \\|" rows "${section}")
    foreach(row ${rows})
      string(REGEX REPLACE "^\n\\| ([^|]*[^ |]) +\\|.*" "\\1" name "${row}")
      string(TOLOWER "${name}" name)
      string(REGEX REPLACE "[^a-z0-9]+" "_" name "${name}")
      list(APPEND catalogue_rows ${name})
    endforeach()
  endif()
endif()
if(NOT catalogue_rows)
  # No catalogue (yet): one test that says so, rather than none that would pass unseen.
  set(catalogue_rows catalogue_missing)
endif()
foreach(row ${catalogue_rows})
  add_test(NAME failures.${row}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/failure_catalogue.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_VERSION} ${row})
  set_tests_properties(failures.${row} PROPERTIES TIMEOUT 300 LABELS failures)
endforeach()

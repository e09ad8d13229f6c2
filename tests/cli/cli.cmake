# End-to-end tests of the command line: each script drives the built `ascent` from outside, as a
# user or a batch job would, and checks exit statuses, streams and the files left behind.
# Arguments: the binary, the source tree (for missions/), the project version (for --version).
foreach(script usage validate solve failure invalid_input check check_junit interrupt targeting hostile)
  add_test(NAME cli.${script}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/${script}.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_VERSION})
  set_tests_properties(cli.${script} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()

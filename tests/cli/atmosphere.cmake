# `ascent atmosphere MODEL ALTITUDE...` from outside: the CSV it prints, and its refusals.
add_test(NAME cli.atmosphere
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/atmosphere.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_VERSION})
set_tests_properties(cli.atmosphere PROPERTIES TIMEOUT 120 LABELS cli)

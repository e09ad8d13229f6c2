# mission-resolved.yaml (issue 12, item 2): every shipped mission and good fixture that solves ok
# round-trips through it bit for bit, and a failed solve writes none (resolved.sh). Arguments as
# in cli.cmake: the binary, the source tree, the project version.
add_test(NAME cli.resolved
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/resolved.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(cli.resolved PROPERTIES TIMEOUT 600 LABELS cli)

# The independent re-flight (scripts/check/reflight.py, Debian's /usr/bin/python3 with
# python3-scipy, which scripts/setup.sh installs): the Delta III benchmark flown by `ascent solve`
# and again by scipy's DOP853 from the contract's equations must agree at every stage end and at
# the final state (reflight.sh). Arguments as in cli.cmake: the binary, the source tree, the
# project version.
add_test(NAME cli.reflight
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/reflight.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(cli.reflight PROPERTIES TIMEOUT 300 LABELS cli)

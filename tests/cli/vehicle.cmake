# The vehicle form and the payload capability from outside (issue #3 item 1, issue #4 item 5):
# --set on vehicle paths, the derived stages of motion in the outputs, the capability's outputs
# and its failure modes (vehicle.sh). Arguments as in cli.cmake.
add_test(NAME cli.vehicle
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/vehicle.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(cli.vehicle PROPERTIES TIMEOUT 300 LABELS cli)

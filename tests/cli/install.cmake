# cli.install: `cmake --install` of this build into a scratch prefix, then the installed ascent
# run from another folder (tests/cli/install.sh says what is checked).
add_test(NAME cli.install
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/install.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_VERSION} ${CMAKE_COMMAND})
set_tests_properties(cli.install PROPERTIES TIMEOUT 600 LABELS cli)

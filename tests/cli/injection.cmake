# The injection-analysis features from outside (issue #4): Newton's method and its failure modes
# (newton.sh), the launch site's injection table and text, and `ascent apogee` (injection.sh).
# Arguments as in cli.cmake: the binary, the source tree, the project version.
foreach(script newton injection)
  add_test(NAME cli.${script}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/${script}.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_VERSION})
  set_tests_properties(cli.${script} PROPERTIES TIMEOUT 300 LABELS cli)
endforeach()

# Fig. 3, 8 and 9 drawn by scripts/figures/fig3.py and fig8_fig9.py (Debian's python3-matplotlib;
# skipped, exit 77, without it).
add_test(NAME plots.injection
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/plots/run_injection_plots.sh
          $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plots/injection)
set_tests_properties(plots.injection PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS plots)

# `ascent stats` and scripts/plot/plot_sweep.py (issue 21, item 4):
#
# stats.cli    the command from outside (tests/cli/stats.sh): its JSON against numpy's percentiles and
#              scipy's binomial on the same CSVs, the 1705-row threshold of the order-statistic bound,
#              a real sweep's CSV read back, the text table, exit 2 for bad input.
# plots.sweep  plot_sweep.py's histogram and scatter of a synthetic sweep, the counts in the title,
#              its refusals (tests/plots/run_sweep_plots.sh); skipped (77) without matplotlib.
add_test(NAME stats.cli
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/stats.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(stats.cli PROPERTIES TIMEOUT 300 LABELS cli)
add_test(NAME plots.sweep
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/plots/run_sweep_plots.sh
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plots/sweep)
set_tests_properties(plots.sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS plots)
# stats.montecarlo  the README's Monte Carlo claim on 200 of its 1705 cases (tests/cli/montecarlo.sh):
#              every guided case inserts with p0.135/p99.865 errors within 1 km and 0.01 deg, and the
#              open-loop twin's spreads over the same draws are at least 20x wider.
add_test(NAME stats.montecarlo
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/montecarlo.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(stats.montecarlo PROPERTIES TIMEOUT 300 LABELS cli)

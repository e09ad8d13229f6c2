# `ascent export` (issue 24, item 3), tests/cli/export.sh: a 3-D run's KML (parsed by xml.etree)
# and CZML (parsed as JSON) compared point by point with its trajectory.csv; --out written whole;
# exit 2 for a planar run, a failed run and a bad --epoch.
add_test(NAME export.cli
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/export.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(export.cli PROPERTIES TIMEOUT 300 LABELS cli)

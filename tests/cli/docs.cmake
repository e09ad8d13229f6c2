# The README stays true to the program (scripts/docs/, tests/docs/):
#
# docs.mission_format       README's mission-format section == what schemas/mission.schema.json renders to;
#                           on failure it prints the diff and the command that regenerates the section.
# docs.mission_format_tool  the generator itself: every schema key gets a row, --check catches a change.
# docs.readme_outputs       the outputs the README quotes (solve Problem 1, check, study, rotation-study) == real runs.
# docs.readme_outputs_fig7  the same for fig7.py's output, the one that needs matplotlib.
# docs.readme               first screen, sections, links and images, the example mission solves and checks.
# docs.images               scripts/docs/make_images.sh draws every image the README embeds, each small.
# docs.readme_commands      every command block marked `<!-- run -->` in README.md and docs/*.md runs, twice.
# docs.readme_claims        excerpts quote their files; the runtime packages are those the binary links.
# docs.output_keys          every summary.json key and output column the shipped missions and the runs
#                           listed in tests/docs/check_output_keys.py emit is named in the README's Outputs.
#
# All run under Debian's /usr/bin/python3; only those needing matplotlib skip (77) without it, and
# CI fails on any skip (scripts/ci/check_skips.sh).
add_test(NAME docs.mission_format
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/docs/mission_format.py --check
          --readme ${PROJECT_SOURCE_DIR}/README.md)
add_test(NAME docs.mission_format_tool
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/test_mission_format.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs.readme_outputs
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/docs/readme_outputs.py $<TARGET_FILE:ascent> --check
          --readme ${PROJECT_SOURCE_DIR}/README.md --sections output-solve output-check output-study
          output-rotation-study output-paths)
add_test(NAME docs.readme_outputs_fig7
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/docs/readme_outputs.py $<TARGET_FILE:ascent> --check
          --readme ${PROJECT_SOURCE_DIR}/README.md --sections output-fig7)
add_test(NAME docs.readme
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/check_readme.py
          --root ${PROJECT_SOURCE_DIR} --ascent $<TARGET_FILE:ascent>)
add_test(NAME docs.output_keys
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/check_output_keys.py
          --root ${PROJECT_SOURCE_DIR} --ascent $<TARGET_FILE:ascent>)
add_test(NAME docs.readme_commands
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/run_readme_commands.py
          --root ${PROJECT_SOURCE_DIR} --ascent $<TARGET_FILE:ascent>)
add_test(NAME docs.readme_claims
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/check_readme_claims.py
          --root ${PROJECT_SOURCE_DIR} --ascent $<TARGET_FILE:ascent>)
add_test(NAME docs.images
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/docs/run_make_images.sh
          $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/docs/images)
set_tests_properties(docs.mission_format docs.mission_format_tool docs.readme_outputs docs.readme_outputs_fig7
  docs.readme docs.readme_commands docs.readme_claims docs.output_keys docs.images PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS docs)

# `ascent sweep` from outside (tests/sweep/*.sh): equality with a shell loop of `solve --set`,
# byte-identical output for any --jobs and across shards, failures as rows, the interrupt, the
# progress line, the GNU parallel and Slurm recipes; and shellcheck over every shell script.
# Arguments as for the CLI tests: the binary, the source tree, the project version.
foreach(script sweep_matches_solve sweep_jobs_and_shards sweep_failures sweep_interrupt sweep_progress sweep_tilt_starts
               sweep_optimises
               recipes)
  add_test(NAME sweep.${script}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/sweep/${script}.sh $<TARGET_FILE:ascent> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_VERSION})
  set_tests_properties(sweep.${script} PROPERTIES TIMEOUT 300 LABELS sweep)
endforeach()

add_test(NAME lint.shellcheck COMMAND bash ${PROJECT_SOURCE_DIR}/tests/sweep/shellcheck.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(lint.shellcheck PROPERTIES TIMEOUT 120 LABELS lint)

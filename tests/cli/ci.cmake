# CI's gate (.ci/run, scripts/ci/): a failing README test command stops CI before the sanitizer
# build, and an unexpected skip fails it (tests/ci/ci_gate.sh).
add_test(NAME ci.gate COMMAND bash ${PROJECT_SOURCE_DIR}/tests/ci/ci_gate.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(ci.gate PROPERTIES TIMEOUT 180 LABELS ci)

# The libFuzzer target over the front end (mission_fuzzer.cpp) and its ctests, label fuzz:
#  * fuzz.corpus: every seed run once (missions, fixtures, tests/fuzz/corpus findings);
#  * fuzz.pass: a fixed pass, ASCENT_FUZZ_RUNS executions with libFuzzer seed ASCENT_FUZZ_SEED,
#    about a minute on CI's 2 cores; repeatable, so it never fails by chance. Longer, timed
#    fuzzing: scripts/fuzz.sh.
add_executable(mission_fuzzer mission_fuzzer.cpp)
target_link_libraries(mission_fuzzer PRIVATE ascent_core)
target_link_options(mission_fuzzer PRIVATE -fsanitize=fuzzer)

set(ASCENT_FUZZ_RUNS 120000 CACHE STRING "Executions in the fixed fuzz pass (ctest fuzz.pass)")
set(ASCENT_FUZZ_SEED 20240607 CACHE STRING "libFuzzer -seed of the fixed fuzz pass")

set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME fuzz.corpus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:mission_fuzzer> ${PROJECT_SOURCE_DIR}
                 ${fuzz_work}/corpus regression)
add_test(NAME fuzz.pass
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:mission_fuzzer> ${PROJECT_SOURCE_DIR}
                 ${fuzz_work}/pass pass ${ASCENT_FUZZ_RUNS} ${ASCENT_FUZZ_SEED})
set_tests_properties(fuzz.corpus fuzz.pass PROPERTIES LABELS fuzz TIMEOUT 900)

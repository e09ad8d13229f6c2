# Throughput benchmarks, the instruction-count probe and the reference loop they measure the sweep
# against (see benchmarks.cpp, instruction_probe.cpp, reference_loop.h); scripts/bench/throughput.sh
# runs them. ctest runs only a smoke pass of the benchmarks, so they keep building and running (and
# the reference loop keeps agreeing with ascent bit for bit), and the instruction-count check of
# the throughput goal (instructions repeat exactly; wall-clock time is not asserted anywhere).
find_package(benchmark REQUIRED)

add_library(ascent_bench_workload STATIC run1_workload.cpp reference_loop.cpp)
target_link_libraries(ascent_bench_workload PUBLIC ascent_core)
target_compile_definitions(ascent_bench_workload PRIVATE ASCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(ascent_benchmarks benchmarks.cpp)
target_link_libraries(ascent_benchmarks PRIVATE ascent_bench_workload benchmark::benchmark)

add_executable(ascent_instruction_probe instruction_probe.cpp)
target_link_libraries(ascent_instruction_probe PRIVATE ascent_bench_workload)

add_test(NAME bench.smoke COMMAND ascent_benchmarks --benchmark_min_time=0.01)
set_tests_properties(bench.smoke PROPERTIES TIMEOUT 300 LABELS bench)

# The yardstick computes what ascent computes: every case of the benchmark's sweep, bit for bit.
add_test(NAME bench.reference_loop_agrees COMMAND ascent_instruction_probe agree 64)
set_tests_properties(bench.reference_loop_agrees PROPERTIES TIMEOUT 300 LABELS bench)

# The throughput goal, in instructions (callgrind counts repeat exactly): a sweep case costs at
# most 1/0.8 of what the same case costs in the reference loop.
# Not in a sanitizer build: there the counts are the sanitizers' instrumentation, not ascent's.
if(NOT (ASCENT_SANITIZE OR ASCENT_FUZZ))
  add_test(NAME bench.reference_ratio_instructions
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/bench/throughput.sh --build ${PROJECT_BINARY_DIR}
                   --instructions-only --check 0.8)
  set_tests_properties(bench.reference_ratio_instructions PROPERTIES TIMEOUT 300 LABELS bench)
endif()

# The optimiser's benchmark script runs and reports every shipped optimise mission as optimal (its
# timings are reported, never asserted).
add_test(NAME bench.optimize_smoke
         COMMAND bash -c "bash scripts/bench/optimize.sh --build '${PROJECT_BINARY_DIR}' --repeat 1 > '${CMAKE_CURRENT_BINARY_DIR}/optimize.md' && grep -c '| optimal |' '${CMAKE_CURRENT_BINARY_DIR}/optimize.md' | grep -qx 2"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(bench.optimize_smoke PROPERTIES TIMEOUT 300 LABELS bench)

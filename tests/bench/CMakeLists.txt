# Throughput benchmarks and the instruction-count probe (see benchmarks.cpp and
# instruction_probe.cpp); scripts/bench/throughput.sh runs both. ctest runs only a smoke pass of
# the benchmarks, so they keep building and running, and the instruction-count check of the
# RHS-bound goal (instructions repeat exactly; wall-clock time is not asserted anywhere).
find_package(benchmark REQUIRED)

add_library(ascent_bench_workload STATIC run1_workload.cpp)
target_link_libraries(ascent_bench_workload PUBLIC ascent_core)
target_compile_definitions(ascent_bench_workload PRIVATE ASCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(ascent_benchmarks benchmarks.cpp)
target_link_libraries(ascent_benchmarks PRIVATE ascent_bench_workload benchmark::benchmark)

add_executable(ascent_instruction_probe instruction_probe.cpp)
target_link_libraries(ascent_instruction_probe PRIVATE ascent_bench_workload)

add_test(NAME bench.smoke COMMAND ascent_benchmarks --benchmark_min_time=0.01)
set_tests_properties(bench.smoke PROPERTIES TIMEOUT 300 LABELS bench)

# The throughput goal, in instructions (callgrind counts repeat exactly): a sweep case costs at
# most 1/0.8 of what its right-hand-side evaluations alone cost (steps x 4 x RHS).
# Not in a sanitizer build: there the counts are the sanitizers' instrumentation, not ascent's.
if(NOT (ASCENT_SANITIZE OR ASCENT_FUZZ))
  add_test(NAME bench.rhs_bound_instructions
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/bench/throughput.sh --build ${PROJECT_BINARY_DIR}
                   --instructions-only --check 0.8)
  set_tests_properties(bench.rhs_bound_instructions PROPERTIES TIMEOUT 300 LABELS bench)
endif()

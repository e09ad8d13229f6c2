#!/usr/bin/env bash
# The README's performance table: the cost of one right-hand-side evaluation, one RK4 step, one
# converged Run 1 solve and one sweep case, in CPU time (Google Benchmark) and in instructions
# (callgrind, which repeat exactly where time on a shared machine does not), and the ratio of the
# sweep's throughput to the limit the bare right-hand side allows: steps x 4 x RHS cost per solve.
#
#   scripts/bench/throughput.sh [--build DIR] [--min-time SECONDS] [--instructions-only] [--check RATIO]
#
#   --build DIR          the CMake build folder (default: build), with ascent_benchmarks and
#                        ascent_instruction_probe built (cmake --build DIR)
#   --min-time SECONDS   Google Benchmark's --benchmark_min_time per repetition (default 1); of five
#                        repetitions the fastest is kept
#   --instructions-only  callgrind only: no timing (what ctest runs)
#   --check RATIO        exit 1 unless the instruction-count ratio of the sweep to its RHS-bound
#                        limit is at least RATIO (the goal is 0.8: within 20 %)
set -euo pipefail

build=build
min_time=1
timing=1
check=
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$2; shift ;;
    --min-time) min_time=$2; shift ;;
    --instructions-only) timing=0 ;;
    --check) check=$2; shift ;;
    *) sed -n '2,/^set -euo/{/^#/s/^# \{0,1\}//p}' "$0" >&2; exit 2 ;;
  esac
  shift
done
benchmarks=$build/tests/bench/ascent_benchmarks
probe=$build/tests/bench/ascent_instruction_probe
for binary in "$probe" "$benchmarks"; do
  [[ -x $binary ]] || { echo "throughput: $binary is not built (cmake --build $build)" >&2; exit 2; }
done
command -v valgrind >/dev/null || { echo "throughput: valgrind is not installed (Debian: valgrind)" >&2; exit 2; }
python=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/ascent-throughput.XXXXXX")
trap 'rm -rf "$work"' EXIT

# callgrind collects only inside the phase (the probe's client requests): Ir per pass or item.
instructions() {  # PHASE COUNT -> prints "IR_PER_CALL STEPS_PER_ITEM"
  local phase=$1 count=$2
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$work/$phase.out" \
    "$probe" "$phase" "$count" >"$work/$phase.txt" 2>"$work/$phase.err"
  "$python" - "$work/$phase" "$count" <<'PY'
import re, sys
base, count = sys.argv[1], int(sys.argv[2])
totals = [int(l.split()[1]) for l in open(base + ".out") if l.startswith("totals:")]
info = dict(l.split(None, 1) for l in open(base + ".txt"))
calls = int(info["calls_per_pass"]) * count
print(totals[0] / calls, info.get("steps_per_item", "0").strip())
PY
}
read -r ir_rhs _ < <(instructions rhs 20)
read -r ir_step _ < <(instructions step 20)
read -r ir_solve solve_steps < <(instructions solve 10)
read -r ir_case case_steps < <(instructions sweep 10)

if [[ $timing == 1 ]]; then
  # Five repetitions, the fastest kept: on a shared machine the noise only ever adds time.
  "$benchmarks" --benchmark_min_time="$min_time" --benchmark_repetitions=5 --benchmark_format=json \
    >"$work/bench.json" 2>"$work/bench.err"
fi

"$python" - "$work/bench.json" "$timing" "$ir_rhs" "$ir_step" "$ir_solve" "$solve_steps" "$ir_case" "$case_steps" "${check:-0}" <<'PY'
import json, sys
path, timing = sys.argv[1], sys.argv[2] == "1"
ir_rhs, ir_step, ir_solve, solve_steps, ir_case, case_steps, check = map(float, sys.argv[3:10])
ir_bound_solve = solve_steps * 4 * ir_rhs
ir_bound_case = case_steps * 4 * ir_rhs
rows = []
if timing:
    bench = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = b.get("run_name", b["name"])
        if name not in bench or b["cpu_time"] < bench[name]["cpu_time"]:
            bench[name] = b
    def ns(name):
        b = bench[name]
        return b["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[b["time_unit"]]
    rhs_free, rhs = ns("BM_RightHandSide"), ns("BM_RightHandSideChained")
    step, solve, solve_sweep = ns("BM_Rk4Step"), ns("BM_Run1Solve"), ns("BM_Run1SolveForSweep")
    sweep = bench["BM_SweepRun1/64/process_time"]
    per_second = sweep["items_per_second"]
    case_ns = 1e9 / per_second
    bound_case_ns = sweep["steps"] * 4 * rhs
    print("| figure | CPU time | instructions |")
    print("|---|---:|---:|")
    print(f"| one right-hand-side evaluation, each waiting for the last (as in RK4) | {rhs:.0f} ns | {ir_rhs:.0f} |")
    print(f"| one right-hand-side evaluation, independent calls overlapped | {rhs_free:.0f} ns | {ir_rhs:.0f} |")
    print(f"| one RK4 step (4 RHS + arithmetic) | {step:.0f} ns | {ir_step:.0f} |")
    print(f"| one converged Run 1 solve, as `solve` ({solve_steps:.0f} steps) | {solve / 1e3:.0f} µs | |")
    print(f"| one converged Run 1 solve, as a sweep case | {solve_sweep / 1e3:.0f} µs | {ir_solve / 1e6:.3f} M |")
    print(f"| one sweep case (row included), 1 worker | {case_ns / 1e3:.0f} µs | {ir_case / 1e6:.3f} M |")
    print(f"| RHS-bound limit per case: steps × 4 × RHS ({sweep['steps']:.0f} steps) | {bound_case_ns / 1e3:.0f} µs | {ir_bound_case / 1e6:.3f} M |")
    print(f"| **sweep throughput** | **{per_second:.0f} solves/s/core** | |")
    print(f"| **ratio to the RHS-bound limit** | **{bound_case_ns / case_ns:.2f}** | **{ir_bound_case / ir_case:.3f}** |")
else:
    print(f"instructions: RHS {ir_rhs:.0f}, RK4 step {ir_step:.0f}, Run 1 solve {ir_solve:.0f} ({solve_steps:.0f} steps, "
          f"RHS-bound {ir_bound_solve:.0f}, ratio {ir_bound_solve / ir_solve:.3f}), sweep case {ir_case:.0f} "
          f"(RHS-bound {ir_bound_case:.0f}, ratio {ir_bound_case / ir_case:.3f})")
if check > 0 and ir_bound_case / ir_case < check:
    print(f"FAIL: the sweep's instruction count is {ir_bound_case / ir_case:.3f} of its RHS-bound limit, below {check}",
          file=sys.stderr)
    sys.exit(1)
PY

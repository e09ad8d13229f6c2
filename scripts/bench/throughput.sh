#!/usr/bin/env bash
# The README's performance table: the cost of one right-hand-side evaluation, one RK4 step, one
# converged Run 1 solve (RK4 mesh and dopri5) and one sweep case, beside the same cases solved by a
# tight reference loop of the same algorithm (tests/bench/reference_loop.h), in CPU time (Google
# Benchmark) and in instructions (callgrind, which repeat exactly where time on a shared machine
# does not), and the ratio of the sweep's throughput to the reference loop's.
#
#   scripts/bench/throughput.sh [--build DIR] [--min-time SECONDS] [--instructions-only] [--check RATIO]
#
#   --build DIR          the CMake build folder (default: build), with ascent_benchmarks and
#                        ascent_instruction_probe built (cmake --build DIR)
#   --min-time SECONDS   Google Benchmark's --benchmark_min_time per repetition (default 1); of five
#                        repetitions the fastest is kept
#   --instructions-only  callgrind only: no timing (what ctest runs)
#   --check RATIO        exit 1 unless the reference loop's instructions per case are at least
#                        RATIO of the sweep's (the goal is 0.8: the sweep within 1/0.8 of the loop)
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
read -r ir_case _ < <(instructions sweep 50)
read -r ir_reference _ < <(instructions reference 50)

if [[ $timing == 1 ]]; then
  # Five repetitions, the fastest kept: on a shared machine the noise only ever adds time.
  "$benchmarks" --benchmark_min_time="$min_time" --benchmark_repetitions=5 --benchmark_format=json \
    >"$work/bench.json" 2>"$work/bench.err"
fi

"$python" - "$work/bench.json" "$timing" "$ir_rhs" "$ir_step" "$ir_solve" "$solve_steps" "$ir_case" "$ir_reference" "${check:-0}" <<'PY'
import json, sys
path, timing = sys.argv[1], sys.argv[2] == "1"
ir_rhs, ir_step, ir_solve, solve_steps, ir_case, ir_reference, check = map(float, sys.argv[3:10])
ir_ratio = ir_reference / ir_case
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
    step, solve, dopri5 = ns("BM_Rk4Step"), ns("BM_Run1Solve"), ns("BM_Run1Dopri5Solve")
    sweep = bench["BM_SweepRun1/64/process_time"]["items_per_second"]
    reference = bench["BM_ReferenceLoopRun1/64"]["items_per_second"]
    print("| figure | CPU time | instructions |")
    print("|---|---:|---:|")
    print(f"| one right-hand-side evaluation, each waiting for the last (as in RK4) | {rhs:.0f} ns | {ir_rhs:.0f} |")
    print(f"| one right-hand-side evaluation, independent calls overlapped | {rhs_free:.0f} ns | {ir_rhs:.0f} |")
    print(f"| one RK4 step (4 RHS + arithmetic): {1e9 / step / 1e6:.2f} M steps/s | {step:.0f} ns | {ir_step:.0f} |")
    print(f"| one converged Run 1 solve, as `solve` (RK4 mesh, trajectory and budget) | {solve / 1e3:.0f} µs | |")
    print(f"| Run 1 with dopri5 (`problem-1-dopri5.yaml`), as `solve` | {dopri5 / 1e6:.2f} ms | |")
    print(f"| one sweep case (row included), 1 worker | {1e6 / sweep:.0f} µs | {ir_case / 1e6:.3f} M |")
    print(f"| the same case in the reference loop | {1e6 / reference:.0f} µs | {ir_reference / 1e6:.3f} M |")
    print(f"| **sweep throughput, 1 worker** | **{sweep:.0f} solves/s** | |")
    print(f"| **reference loop** | **{reference:.0f} solves/s** | |")
    print(f"| **ratio sweep / reference loop** | **{sweep / reference:.2f}** | **{ir_ratio:.3f}** |")
else:
    print(f"instructions: RHS {ir_rhs:.0f}, RK4 step {ir_step:.0f}, Run 1 solve {ir_solve:.0f}, sweep case "
          f"{ir_case:.0f}, reference loop case {ir_reference:.0f}, ratio {ir_ratio:.3f}")
if check > 0 and ir_ratio < check:
    print(f"FAIL: a sweep case costs {ir_case:.0f} instructions, the reference loop's {ir_reference:.0f}: "
          f"ratio {ir_ratio:.3f}, below {check}", file=sys.stderr)
    sys.exit(1)
PY

#!/usr/bin/env bash
# `ascent stats FILE.csv [--column NAME]... [--format text|json]` (interface.md, "Dispersions and
# Monte Carlo statistics") from outside. Where the expected numbers come from: numpy and scipy,
# computed independently here on the same CSV: np.quantile's default linear method at the
# contract's q (0.00135, 0.5, 0.99865: np.quantile, not np.percentile, whose q = 99.865 / 100 is one
# ulp from 0.99865), np.mean, np.std(ddof=1), and the order-statistic bound as
# scipy.stats.binom.ppf(0.9, n, 0.99865) (the 0-based index of the smallest bounding value, null
# when it is n). Percentiles, min, max and the bound must be the same doubles (the same
# arithmetic); mean and sd within 1e-12 relative (numpy sums pairwise, ascent in order).
# Then: 1704 ok rows bound nothing, 1705 bound by the largest; a real sweep's CSV; the text
# table; exit 2 for a missing file and an unknown column, one error line each.
source "$(dirname "$0")/lib.sh"

cd "$SCRATCH" || exit 1

# 1710 rows: 5 failed (every 342nd; a reason with a comma, so quoted), one ok row with an empty
# field; normal values of three spreads.
"$PYTHON" - big.csv 1710 <<'PY'
import random, sys
rng = random.Random(1705)
n = int(sys.argv[2])
with open(sys.argv[1], "w", newline="") as f:
    f.write("case,environment.density_scale,status,reason,final_perigee_altitude_km,final_inclination_deg\n")
    for case in range(1, n + 1):
        scale = rng.gauss(1.0, 0.05 / 3)
        if case % 342 == 0:
            f.write(f'{case},{scale!r},failed,"ground impact, t = {case} s",,\n')
        elif case == 17:
            f.write(f"{case},{scale!r},ok,,{rng.gauss(200.0, 2.0)!r},\n")
        else:
            f.write(f"{case},{scale!r},ok,,{rng.gauss(200.0, 2.0)!r},{rng.gauss(51.6, 0.003)!r}\n")
PY

compare_with_numpy() {  # CSV JSON
  "$PYTHON" - "$1" "$2" <<'PY'
import csv, json, math, sys
import numpy as np
from scipy.stats import binom
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
got = json.load(open(sys.argv[2]))
ok = [r for r in rows if r["status"] == "ok"]
failed = [r for r in rows if r["status"] == "failed"]
assert (got["rows"], got["ok"], got["failed"]) == (len(rows), len(ok), len(failed)), got
reasons = {}
for r in failed:
    reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
assert got["reasons"] == reasons, got["reasons"]
numeric = [c for c in rows[0] if c not in ("case", "status", "reason")]
assert list(got["columns"]) == numeric, list(got["columns"])
for c in numeric:
    x = np.sort(np.array([float(r[c]) for r in ok if r[c] != ""]))
    s = got["columns"][c]
    assert s["n"] == len(x), (c, s["n"], len(x))
    assert math.isclose(s["mean"], np.mean(x), rel_tol=1e-12), (c, s["mean"], np.mean(x))
    assert math.isclose(s["sd"], np.std(x, ddof=1), rel_tol=1e-12), (c, s["sd"], np.std(x, ddof=1))
    exact = {"min": x[0], "max": x[-1], "p0.135": np.quantile(x, 0.00135), "p50": np.quantile(x, 0.5),
             "p99.865": np.quantile(x, 0.99865)}
    for key, want in exact.items():
        assert s[key] == float(want), (c, key, s[key], float(want))
    k = int(binom.ppf(0.9, len(x), 0.99865))
    want = float(x[k]) if k < len(x) else None
    assert s["p99.865_at_90"] == want, (c, len(x), k, s["p99.865_at_90"], want)
print("matches numpy and scipy:", ", ".join(f"{c} n={got['columns'][c]['n']}" for c in numeric), file=sys.stderr)
PY
}

run big_json "$ASCENT" stats big.csv --format json
expect_status big_json 0
compare_with_numpy big.csv "$SCRATCH/big_json.out" || fail "stats big.csv differs from numpy"
# 1705 ok rows: the largest bounds the 99.865th percentile; the inclination's 1704 do not.
[[ $(json_field "$SCRATCH/big_json.out" 'd["columns"]["final_perigee_altitude_km"]["n"]') == 1705 ]] ||
  fail "perigee n is not 1705"
json_field "$SCRATCH/big_json.out" \
  'd["columns"]["final_perigee_altitude_km"]["p99.865_at_90"] == d["columns"]["final_perigee_altitude_km"]["max"]' |
  grep -qx True || fail "the largest of 1705 values is not the bound"
json_field "$SCRATCH/big_json.out" 'd["columns"]["final_inclination_deg"]["p99.865_at_90"]' | grep -qx None ||
  fail "1704 values bound the 99.865th percentile"

# A larger sample, where the bound is below the largest value (binom.ppf: 2880 values, x_2878).
"$PYTHON" - bigger.csv <<'PY'
import random, sys
rng = random.Random(2880)
with open(sys.argv[1], "w") as f:
    f.write("case,status,reason,value\n")
    for case in range(1, 2881):
        f.write(f"{case},ok,,{rng.uniform(-1, 1)!r}\n")
PY
run bigger "$ASCENT" stats bigger.csv --format json
expect_status bigger 0
compare_with_numpy bigger.csv "$SCRATCH/bigger.out" || fail "stats bigger.csv differs from numpy"

# --column picks and orders; standard input reads as a file does.
run picked "$ASCENT" stats --column final_inclination_deg --column environment.density_scale --format json - <big.csv
expect_status picked 0
[[ $(json_field "$SCRATCH/picked.out" 'list(d["columns"])') == "['final_inclination_deg', 'environment.density_scale']" ]] ||
  fail "--column: $(json_field "$SCRATCH/picked.out" 'list(d["columns"])')"

# The text table: the counts, a line per reason, one row per column.
run text "$ASCENT" stats big.csv
expect_status text 0
[[ $(out text | head -1) == "rows 1710, ok 1705, failed 5" ]] || fail "text: $(out text | head -1)"
expect_out_contains text "  1 failed: ground impact, t = 342 s"
grep -qE '^column +n +mean +sd +min +p0\.135 +p50 +p99\.865 +max +p99\.865_at_90$' "$SCRATCH/text.out" ||
  fail "text header: $(out text)"
grep -qE '^final_inclination_deg +1704 .* -$' "$SCRATCH/text.out" || fail "text inclination row: $(out text)"

# A real sweep's CSV, read back: three cases of Problem 1, the third failed (a burn of 121 s ends
# lighter than coast1 begins), its reason quoted for its comma.
run sweep "$ASCENT" sweep "$PROBLEM1" --vary burn1.duration=119s:121s:1s --jobs 1 --out sweep.csv
expect_status sweep 1
run sweep_stats "$ASCENT" stats sweep.csv --format json
expect_status sweep_stats 0
compare_with_numpy sweep.csv "$SCRATCH/sweep_stats.out" || fail "stats sweep.csv differs from numpy"
[[ $(json_field "$SCRATCH/sweep_stats.out" 'd["failed"]') == 1 ]] || fail "the sweep's failed case is not counted"

# Exit 2: a missing file, an unknown column; one error line each, nothing on stdout.
run missing "$ASCENT" stats no-such.csv
expect_status missing 2
expect_err_is_one_error_line missing
expect_err_contains missing "no-such.csv: found no such file"
expect_out_empty missing
run unknown "$ASCENT" stats big.csv --column final_apogee_altitude_km
expect_status unknown 2
expect_err_is_one_error_line unknown
expect_err_contains unknown "found no column 'final_apogee_altitude_km', expected one of case, environment.density_scale"
expect_out_empty unknown
run text_column "$ASCENT" stats big.csv --column reason
expect_status text_column 2
expect_err_contains text_column "big.csv:343:4: found 'ground impact, t = 342 s' in column 'reason'"
printf 'case,status\n1,ok\n"2,ok\n' >broken.csv
run broken "$ASCENT" stats broken.csv
expect_status broken 2
expect_err_contains broken "broken.csv:3:1: found a quoted field that never closes"

finish

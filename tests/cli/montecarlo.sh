#!/usr/bin/env bash
# The README's Monte Carlo claim (issue 21, "Done when"), held on a smaller sample without any
# clock: missions/guided/iss-inclination-wind.yaml flown under the README's dispersions (flown
# thrust 3 % and Isp 1 % at 3 sigma on both vehicle stages, payload 1 % and burn1's tilt 5 % at
# 3 sigma, density sigma 5 %), 200 cases of the 1705 with the same seed. Every case must insert,
# and `ascent stats --format json`'s p0.135 and p99.865 of the three insertion errors must stay
# within the issue's 1 km and 0.01 deg (the full run's are 1e-3 km and 1e-7 deg: the bound is the
# requirement, not a pin of our own output). Then the open-loop twin flies the same draws: its
# perigee, apogee and inclination spreads (p99.865 - p0.135) must be at least 20x the guided ones
# (the issue's figure; the full run's ratios are 1e6 and more), and the twin must not fail either,
# so the comparison is over the same cases.
source "$(dirname "$0")/lib.sh"

cd "$SCRATCH" || exit 1
GUIDED="$SOURCE_DIR/missions/guided/iss-inclination-wind.yaml"
OPEN="$SOURCE_DIR/missions/guided/iss-inclination-wind-open-loop.yaml"
VARY=(--vary "vehicle.first.thrust_scale=disperse(3%)" --vary "vehicle.second.thrust_scale=disperse(3%)"
  --vary "vehicle.first.isp_scale=disperse(1%)" --vary "vehicle.second.isp_scale=disperse(1%)"
  --vary "vehicle.payload=disperse(1%)" --vary "burn1.tilt.amplitude=disperse(5%)"
  --vary "environment.density_scale=normal(1,0.05)")

run guided_sweep "$ASCENT" sweep "$GUIDED" "${VARY[@]}" --samples 200 --seed 21 --jobs 2 --out guided.csv
expect_status guided_sweep 0
run open_sweep "$ASCENT" sweep "$OPEN" "${VARY[@]}" --samples 200 --seed 21 --jobs 2 --out open.csv
expect_status open_sweep 0
COLUMNS_=(--column final_perigee_altitude_km --column final_apogee_altitude_km --column final_inclination_deg)
run guided_stats "$ASCENT" stats guided.csv "${COLUMNS_[@]}" --column perigee_error_km \
  --column apogee_error_km --column inclination_error_deg --format json
expect_status guided_stats 0
run open_stats "$ASCENT" stats open.csv "${COLUMNS_[@]}" --format json
expect_status open_stats 0

"$PYTHON" - "$SCRATCH/guided_stats.out" "$SCRATCH/open_stats.out" <<'PY' || fail "the Monte Carlo claim (above)"
import json, sys
guided, open_loop = (json.load(open(p)) for p in sys.argv[1:3])
bad = []
for name, s in (("guided", guided), ("open-loop", open_loop)):
    if s["rows"] != 200 or s["ok"] != 200 or s["failed"] != 0:
        bad.append(f"{name}: {s['ok']} of {s['rows']} cases ok, expected 200 of 200 ({s['reasons']})")
for column, limit in (("perigee_error_km", 1.0), ("apogee_error_km", 1.0), ("inclination_error_deg", 0.01)):
    c = guided["columns"][column]
    for tail in ("p0.135", "p99.865"):
        if not abs(c[tail]) <= limit:
            bad.append(f"guided {column} {tail} = {c[tail]}, expected within {limit}")
for column in ("final_perigee_altitude_km", "final_apogee_altitude_km", "final_inclination_deg"):
    width = {n: s["columns"][column]["p99.865"] - s["columns"][column]["p0.135"]
             for n, s in (("guided", guided), ("open", open_loop))}
    if not width["open"] >= 20 * width["guided"]:
        bad.append(f"{column}: open-loop spread {width['open']} not 20x the guided {width['guided']}")
    print(f"{column}: guided spread {width['guided']:.3g}, open-loop {width['open']:.3g}")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY

finish

#!/usr/bin/env bash
# `ascent atmosphere MODEL ALTITUDE...`: CSV on stdout (header
# altitude_km,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_m_s, one row per altitude in
# the order given), exit 0; a bad MODEL or ALTITUDE is exit 2 with one error line and no output.
#
# References: us1976 against /work/shared/reference/us1976.md (the 1976 standard's table:
# z = 0, 10, 86 km), to its 5e-5 relative; the exponential model against its formula
# p = 101325 e^(-h/H), rho = 1.225 e^(-h/H), c = sqrt(1.4 p / rho) (to 1e-12, rounding only); the
# tabulated model against its own rows (exact) and log-linear between them; vacuum: p = rho = 0,
# T and c empty (undefined). Interface: interface.md, "More models".
source "$(dirname "$0")/lib.sh"

header="altitude_km,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_m_s"

run us "$ASCENT" atmosphere us1976 0 "10 km" 86km
expect_status us 0
[[ $(head -1 "$SCRATCH/us.out") == "$header" ]] || fail "us1976: header is '$(head -1 "$SCRATCH/us.out")'"
[[ $(wc -l <"$SCRATCH/us.out") == 4 ]] || fail "us1976: expected a header and 3 rows: $(out us)"
"$PYTHON" - "$SCRATCH/us.out" <<'PY' || fail "us1976 rows differ from the standard's table"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
table = {0.0: (101325, 1.22500, 340.294), 10.0: (26499.9, 0.413510, 299.532), 86.0: (0.373380, 6.95782e-6, 274.096)}
ok = True
for r in rows:
    z = float(r["altitude_km"])
    p, rho, a = table[z]
    for name, want in (("pressure_pa", p), ("density_kg_m3", rho), ("speed_of_sound_m_s", a)):
        got = float(r[name])
        if abs(got / want - 1) > 5e-5:
            print(f"z={z} {name}: {got} vs {want}", file=sys.stderr); ok = False
if abs(float(rows[0]["temperature_k"]) - 288.15) > 1e-9: ok = False
sys.exit(0 if ok else 1)
PY

run exp "$ASCENT" atmosphere '{model: exponential, density: 1.225 kg/m^3, scale_height: 7.5 km}' 7500
expect_status exp 0
"$PYTHON" - "$SCRATCH/exp.out" <<'PY' || fail "exponential row differs from its formula: $(out exp)"
import csv, math, sys
r = list(csv.DictReader(open(sys.argv[1])))[0]
p, rho = 101325 / math.e, 1.225 / math.e
want = {"altitude_km": 7.5, "pressure_pa": p, "density_kg_m3": rho, "speed_of_sound_m_s": math.sqrt(1.4 * p / rho)}
sys.exit(0 if all(abs(float(r[k]) / v - 1) < 1e-12 for k, v in want.items()) else 1)
PY

printf 'altitude_km,pressure_pa,density_kg_m3\n0,100000,1.2\n10,25000,0.4\n' >"$SCRATCH/atmo.csv"
run table bash -c 'cd "$1" && "$2" atmosphere "{model: table, file: atmo.csv}" 0 5km 10km 11km' _ "$SCRATCH" "$ASCENT"
expect_status table 0
expect_out_contains table "11,,0,0,"  # above the last row: vacuum
"$PYTHON" - "$SCRATCH/table.out" <<'PY' || fail "table rows are not the file's, or 5 km not their geometric mean: $(out table)"
import csv, math, sys
rows = {x["altitude_km"]: x for x in csv.DictReader(open(sys.argv[1]))}
r0, r5 = rows["0"], rows["5"]
ok = r0["pressure_pa"] == "100000" and r0["density_kg_m3"] == "1.2"  # a row comes back exactly
ok = ok and abs(float(r0["temperature_k"]) / (100000 / (1.2 * 8314.32 / 28.9644)) - 1) < 1e-12  # T = p / (rho R_air)
ok = ok and abs(float(r5["pressure_pa"]) / math.sqrt(100000 * 25000) - 1) < 1e-12
ok = ok and abs(float(r5["density_kg_m3"]) / math.sqrt(1.2 * 0.4) - 1) < 1e-12
sys.exit(0 if ok else 1)
PY

run vac "$ASCENT" atmosphere vacuum 1000
expect_status vac 0
expect_out_contains vac "1,,0,0,"

# Refusals: exit 2, one error line, nothing on stdout.
run unknown "$ASCENT" atmosphere standard 0
expect_status unknown 2
expect_out_empty unknown
expect_err_is_one_error_line unknown
expect_err_contains unknown "expected one of rally6, vacuum, us1976"

run missing "$ASCENT" atmosphere '{model: exponential, density: 1.225}' 0
expect_status missing 2
expect_err_contains missing "atmosphere.scale_height"

run kind "$ASCENT" atmosphere us1976 "5 s"
expect_status kind 2
expect_out_empty kind
expect_err_contains kind "ALTITUDE: found \"5 s\" (a time)"

run nothing "$ASCENT" atmosphere us1976
expect_status nothing 2

finish

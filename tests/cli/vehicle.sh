#!/usr/bin/env bash
# The vehicle form (missions/vehicle/table6-problem-1.yaml) and the payload capability
# (missions/vehicle/table6-payload-capability.yaml) as a user runs them.
# References: interface.md (paths vehicle.payload and vehicle.STAGE_ID.FIELD serve --set; exit 1
# for a mission that runs but fails, with summary.json holding the reason and no trajectory);
# Table 6 of the report for the masses (400000, 136000, 120000, 10000 lb = 181436.948,
# 61688.56232, 54431.0844, 4535.9237 kg). A payload change moves every stage of motion's mass
# (the report's IMA): 2000 lb = 907.18474 kg on each. Masses compared to 1e-6 kg.
source "$(dirname "$0")/lib.sh"
TABLE6="$SOURCE_DIR/missions/vehicle/table6-problem-1.yaml"
CAPABILITY="$SOURCE_DIR/missions/vehicle/table6-payload-capability.yaml"

# The derived stages of motion, in summary.json and in the text report.
run table6 "$ASCENT" solve "$TABLE6" --out "$SCRATCH/table6" --format json
expect_status table6 0
summary="$SCRATCH/table6/summary.json"
masses='[round(s["initial_mass_kg"], 6) for s in d["vehicle"]["stages_of_motion"]]'
[[ $(json_field "$summary" "$masses") == "[181436.948, 61688.56232, 54431.0844, 4535.9237]" ]] ||
  fail "derived masses: $(json_field "$summary" "$masses")"
[[ $(json_field "$summary" '[s["dropped"] for s in d["vehicle"]["stages_of_motion"]]') == "[[], [], ['first'], ['second']]" ]] ||
  fail "drops: $(json_field "$summary" '[s["dropped"] for s in d["vehicle"]["stages_of_motion"]]')"
# mission_resolved holds the derived values as well as the vehicle.
[[ $(json_field "$summary" 'round(d["mission_resolved"]["stages"][2]["initial_mass"], 6)') == 54431.0844 ]] ||
  fail "mission_resolved lacks the derived mass"
[[ $(json_field "$summary" 'd["mission_resolved"]["stages"][3]["drop"]') == second ]] || fail "mission_resolved lacks the drop"
run table6_text "$ASCENT" solve "$TABLE6" --out "$SCRATCH/table6-text"
expect_out_contains table6_text "stages of motion, derived from the vehicle (payload 4535.9237 kg)"

# --set vehicle.payload: every stage mass moves by the change.
run heavier "$ASCENT" solve "$TABLE6" --out "$SCRATCH/heavier" --format json --set 'vehicle.payload=12000 lb'
expect_status heavier 0
shift_expr='[round(b["initial_mass_kg"] - a["initial_mass_kg"], 6) for a, b in zip(d0["vehicle"]["stages_of_motion"], d["vehicle"]["stages_of_motion"])]'
shifts=$("$PYTHON" -c 'import json,sys; d0=json.load(open(sys.argv[1])); d=json.load(open(sys.argv[2])); print(eval(sys.argv[3]))' \
  "$summary" "$SCRATCH/heavier/summary.json" "$shift_expr")
[[ $shifts == "[907.18474, 907.18474, 907.18474, 907.18474]" ]] || fail "payload shifts: $shifts"
# --set vehicle.STAGE_ID.FIELD
run isp "$ASCENT" solve "$TABLE6" --out "$SCRATCH/isp" --format json --set 'vehicle.second.isp=320 s'
expect_status isp 0
[[ $(json_field "$SCRATCH/isp/summary.json" 'round(d["vehicle"]["stages"][1]["burn_time_s"], 6)') == 152.727273 ]] ||
  fail "burn time at 320 s: $(json_field "$SCRATCH/isp/summary.json" 'd["vehicle"]["stages"][1]')"
run typo "$ASCENT" solve "$TABLE6" --out "$SCRATCH/typo" --set 'vehicle.second.ips=320 s'
expect_status typo 2
expect_err_contains typo "(did you mean vehicle.second.isp?)"

# The capability: found, and in both outputs.
run cap "$ASCENT" solve "$CAPABILITY" --out "$SCRATCH/cap" --format json
expect_status cap 0
[[ $(json_field "$SCRATCH/cap/summary.json" 'abs(d["capability"]["payload_kg"] - 4581.05) < 2') == True ]] ||
  fail "capability: $(json_field "$SCRATCH/cap/summary.json" 'd["capability"]["payload_kg"]')"
[[ $(json_field "$SCRATCH/cap/summary.json" 'd["capability"]["condition"], d["capability"]["minimum_km"]') == "('min_perigee_altitude', 185.2)" ]] ||
  fail "capability condition"
[[ -f $SCRATCH/cap/trajectory.csv ]] || fail "the capability's flight wrote no trajectory"
expect_err_contains cap "capability trial 1: payload 2267.96185 kg reaches"
run cap_text "$ASCENT" solve "$CAPABILITY" --out "$SCRATCH/cap-text"
expect_out_contains cap_text "payload capability: 4581."

# Its failure modes: exit 1, a reason, summary.json only.
run low "$ASCENT" solve "$CAPABILITY" --out "$SCRATCH/low" --set 'capability.bracket=[15000 lb, 20000 lb]'
expect_status low 1
expect_err_contains low "ascent: table6-payload-capability: solve failed: the bracket's lower payload 6803.89 kg does not reach the goal"
expect_entries "$SCRATCH/low" "summary.json"
[[ $(json_field "$SCRATCH/low/summary.json" 'd["status"], d["termination"]') == "('failed', 'capability_not_bracketed')" ]] ||
  fail "low: $(json_field "$SCRATCH/low/summary.json" 'd["termination"]')"
run high "$ASCENT" solve "$CAPABILITY" --out "$SCRATCH/high" --set 'capability.bracket=[1000 lb, 5000 lb]'
expect_status high 1
expect_err_contains high "the bracket's upper payload 2267.96 kg still reaches the goal"
[[ $(json_field "$SCRATCH/high/summary.json" 'len(d["capability"]["trials"])') == 2 ]] || fail "high: trials"
run reversed "$ASCENT" solve "$CAPABILITY" --out "$SCRATCH/reversed" --set 'capability.bracket=[5000 lb, 1000 lb]'
expect_status reversed 2

# ascent check runs every vehicle mission's expect block.
run check "$ASCENT" check "$SOURCE_DIR/missions/vehicle"
expect_status check 0
expect_out_contains check "4 passed, 0 failed"

finish

#!/usr/bin/env bash
# The launch site's outputs and `ascent apogee`, from outside. Reference: interface.md ("Launch
# site, injection and orbit"; "Outputs of solve": written atomically, nothing but the summary on
# exit 1) and the report's Earth-rotation example as the reference page computes it:
# - a due-east launch from 28.5 deg keeps the inclination at the latitude (Eq. 26: cos i =
#   sin 90 deg cos L0) and the azimuth at 90 deg, exactly as printed (12 significant digits);
# - injection-table.csv has one row per launch azimuth, the first equal to the summary's injection;
# - `ascent apogee` at 185.2 km and 8.2458407605 km/s (the reference page's 8.246 km/s: v' +
#   v0 = 7.833 + 0.41284) gives vis-viva's 1062.71 nmi (hand computation in
#   tests/unit/analysis/orbit_elements_test.cpp), below circular (7.79304 km/s) an empty apogee.
source "$(dirname "$0")/lib.sh"
MISSION="$SOURCE_DIR/missions/rally6/fig7-two-goals.yaml"

run list "$ASCENT" solve "$MISSION" --out "$SCRATCH/runs/list" --set 'launch_site.azimuth=[90 deg, 0 deg, 270 deg]'
expect_status list 0
expect_entries "$SCRATCH/runs/list" "injection-table.csv mission-resolved.yaml summary.json trajectory.csv"
table="$SCRATCH/runs/list/injection-table.csv"
[[ $(head -1 "$table") == "launch_azimuth_deg,inertial_speed_km_s,inertial_flight_path_angle_rad,inertial_azimuth_deg,inclination_deg,semi_major_axis_km,eccentricity,perigee_altitude_km,apogee_altitude_km,period_s,orbit,rotation_speed_km_s" ]] ||
  fail "header: $(head -1 "$table")"
[[ $(tail -n +2 "$table" | cut -d, -f1 | tr '\n' ' ') == "90 0 270 " ]] || fail "azimuths: $(cut -d, -f1 "$table" | tr '\n' ' ')"
[[ $(sed -n 2p "$table" | cut -d, -f4,5,11) == "90,28.5,closed" ]] || fail "due east: $(sed -n 2p "$table")"
[[ $(sed -n 4p "$table" | cut -d, -f11) == "suborbital" ]] || fail "due west is not suborbital: $(sed -n 4p "$table")"
summary="$SCRATCH/runs/list/summary.json"
[[ $(json_field "$summary" 'd["injection"]["launch_azimuth_deg"], d["injection"]["inclination_deg"], d["injection"]["orbit"]') == "(90, 28.5, 'closed')" ]] ||
  fail "summary injection: $(json_field "$summary" 'd["injection"]')"
[[ $(json_field "$summary" '"(ascent rotation-study)" in d["injection"]["note"]') == True ]] || fail "no note"
row_speed=$(sed -n 2p "$table" | cut -d, -f2)
[[ $(json_field "$summary" 'repr(d["injection"]["inertial_speed_km_s"])') == "$row_speed" ]] ||
  fail "the first row's speed $row_speed is not the summary's"
expect_out_contains list "injection, latitude 28.5 deg, rotation speed "
expect_out_contains list "(ascent rotation-study)"

# A failed run writes no injection table.
run failed "$ASCENT" solve "$MISSION" --out "$SCRATCH/runs/failed" --set targets.1.max_iterations=1
expect_status failed 1
expect_entries "$SCRATCH/runs/failed" "summary.json"

# Invalid launch sites: exit 2, nothing written.
run latitude "$ASCENT" solve "$MISSION" --out "$SCRATCH/runs/latitude" --set 'launch_site.latitude=95 deg'
expect_status latitude 2
expect_err_contains latitude "launch_site.latitude: found \"95 deg\", expected a latitude from -90 deg to 90 deg"
run step "$ASCENT" solve "$MISSION" --out "$SCRATCH/runs/step" --set 'launch_site.azimuth={from: 0 deg, to: 10 deg, step: 0 deg}'
expect_status step 2
expect_err_contains step "launch_site.azimuth.step: found \"0 deg\", expected an angle greater than 0"
[[ ! -e $SCRATCH/runs/latitude && ! -e $SCRATCH/runs/step ]] || fail "an invalid mission wrote output"

run apogee "$ASCENT" apogee --perigee-altitude 185.2km --speed 7.79km/s,8.2458407605km/s
expect_status apogee 0
[[ $(out apogee) == $'perigee_speed_km_s,apogee_altitude_km,apogee_altitude_nmi\n7.79,,\n8.2458407605,'* ]] ||
  fail "apogee output: $(out apogee)"
nmi=$(sed -n 3p "$SCRATCH/apogee.out" | cut -d, -f3)
# Escape speed at 185.2 km is sqrt(2) x 7.79304 = 11.02097 km/s: just below it the apogee is
# finite, at 11.1 km/s the orbit is open and the fields are empty, as the README says.
run escape "$ASCENT" apogee --perigee-altitude 185.2km --speed 11.02km/s,11.1km/s
expect_status escape 0
[[ $(out escape | sed -n 2p) == 11.02,[0-9]*,[0-9]* && $(out escape | sed -n 3p) == "11.1,," ]] ||
  fail "apogee at escape speed: $(out escape)"
"$PYTHON" -c 'import sys; sys.exit(abs(float(sys.argv[1]) - 1062.71) > 0.01)' "$nmi" || fail "apogee $nmi nmi, expected 1062.71"
run range "$ASCENT" apogee --perigee-altitude 100nmi --speed 7.8km/s:8.0km/s:0.1km/s
[[ $(out range | cut -d, -f1 | tr '\n' ' ') == "perigee_speed_km_s 7.8 7.9 8 " ]] || fail "range: $(out range)"
run bad_speed "$ASCENT" apogee --perigee-altitude 185.2km --speed 7.8:8.6
expect_status bad_speed 2
expect_err_is_one_error_line bad_speed
expect_err_contains bad_speed "ascent: --speed: found \"7.8:8.6\" (2 parts), expected a range start:stop:step"
expect_out_empty bad_speed
run bad_altitude "$ASCENT" apogee --perigee-altitude 185.2s --speed 8km/s
expect_status bad_altitude 2
expect_err_contains bad_altitude "ascent: --perigee-altitude: found \"185.2s\" (a time), expected a length"

finish

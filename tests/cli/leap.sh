#!/usr/bin/env bash
# CLI test of `leapflap leap` and `leapflap export mjcf` on the paper's vehicle
# (examples/paper.ini): the JSON keys of issue #3 with one JSON object on
# stdout, the CSV columns, the figures, spring sizing for the paper's 10 m/s,
# ERRATA #4's two readings of the wind-up, a spring too weak to leave the
# ground (exit 1 with a reason), bad input (exit 2 with a message), and the
# MJCF export (well-formed XML).
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/paper.ini

# --help: usage with units, exit 0
"$CLI" leap --help >help.txt 2>&1 && ok || bad "leap --help exit code"
grep -q "m/s" help.txt && grep -q "N\*m/rad" help.txt && ok || bad "leap --help lacks units"
"$CLI" export --help >help2.txt 2>&1 && grep -q "rad" help2.txt && ok || bad "export --help"

# the paper's vehicle: one JSON object on stdout, every key of issue #3
"$CLI" leap --config "$INI" --out out --json >leap.json 2>leap.err
rc=$?
[ $rc -eq 0 ] && ok || bad "leap exit $rc: $(cat leap.err)"
keys=()
for k in liftoff_time_s liftoff_speed_m_s liftoff_angle_deg stance_time_s peak_grf_bw \
    spring_energy_J kinetic_energy_liftoff_J energy_efficiency apex_height_m range_m; do
    keys+=("isinstance(j['$k'], float) and math.isfinite(j['$k'])")
done
# the kinetic energy of the CoM's motion is part of the rigid vehicle's at lift-off
jq_ok leap.json "j['lifted_off'] is True" "${keys[@]}" \
    "abs(j['liftoff_angle_deg'] - 45.0) < 1.0" \
    "0 < j['energy_efficiency'] <= 1" \
    "abs(j['spring_energy_stored_J'] - 5.832) < 1e-9" \
    "j['stop_moved'] is True and abs(j['stop_deg'] - 5.0) < 0.01" \
    "abs(j['liftoff_state']['mass_kg'] - 0.066) < 1e-6" \
    "0.5*j['liftoff_state']['mass_kg']*j['liftoff_speed_m_s']**2 <= j['kinetic_energy_liftoff_J'] + 1e-12"

# the CSV: issue #3's columns, finite numbers, stance then air
head -n 1 out/leap.csv >hdr.txt
for c in t_s x_m z_m pitch_rad vx_m_s vz_m_s q_rad_s crank_rad spring_angle_rad spring_torque_Nm \
    grf_n_N grf_t_N grf_n_bw grf_t_bw kinetic_J spring_J gravity_J mu_rad; do
    grep -q "\b$c\b" hdr.txt && ok || bad "leap.csv lacks column $c"
done
python3 - out/leap.csv <<'EOF' && ok || bad "leap.csv content"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) > 100
assert all(math.isfinite(float(v)) for r in rows for v in r.values())
ph = [int(r["phase"]) for r in rows]
assert ph[0] == 0 and ph[-1] == 1 and ph == sorted(ph)
t = [float(r["t_s"]) for r in rows]
assert all(b >= a for a, b in zip(t, t[1:]))
EOF
for f in leap_fig10.svg leap_trajectory.svg leap_speed.svg leap_energy.svg leap_grf.svg \
    leap_stance.svg; do
    [ -s "out/$f" ] && grep -q "<svg" "out/$f" && ok || bad "figure $f missing"
done

# --no-figures, human output
"$CLI" leap --config "$INI" --out out2 --no-figures >text.txt 2>&1 && ok || bad "leap text run"
grep -q "lift-off speed" text.txt && ok || bad "text output"
[ ! -e out2/leap_fig10.svg ] && ok || bad "--no-figures wrote a figure"

# spring sizing for the paper's 10 m/s
"$CLI" leap --config "$INI" --out out3 --no-figures --json --target-speed 10 >size.json 2>size.err
[ $? -eq 0 ] && ok || bad "target-speed run: $(cat size.err)"
jq_ok size.json "j['sizing']['found'] is True and abs(j['liftoff_speed_m_s'] - 10) < 1e-5" \
    "j['sizing']['stiffness_Nm_per_radian'] > 1.6"
"$CLI" leap --config "$INI" --out out3 --no-figures --json --target-speed 7 --size windup >sizew.json 2>/dev/null
jq_ok sizew.json "j['sizing']['param'] == 'windup' and abs(j['liftoff_speed_m_s'] - 7) < 1e-5"

# ERRATA #4: the printed wind-up 2.6 rad stores 5.408 J
"$CLI" leap --config "$INI" --out out4 --no-figures --json --set spring.windup_rad=2.6 >w26.json 2>/dev/null
jq_ok w26.json "abs(j['spring_energy_stored_J'] - 5.408) < 1e-9"
"$CLI" leap --config "$INI" --out out4 --no-figures --json --set spring.windup_deg=154.6986 >wdeg.json 2>/dev/null
jq_ok wdeg.json "abs(j['spring_energy_stored_J'] - 5.832) < 1e-4"

# a spring too weak to leave the ground: exit 1, a reason, valid JSON, no hang
rc_is 1 "no lift-off" timeout 60 "$CLI" leap --config "$INI" --out out5 --no-figures --json \
    --set spring.stiffness_Nm_per_radian=0.006
jq_ok out.txt "j['lifted_off'] is False and 'no lift-off' in j['reason']" \
    "j['liftoff_speed_m_s'] is None"

# bad input: exit 2 with a message naming the quantity
rc_is 2 "mass_kg" "$CLI" leap --config "$INI" --out out6 --set body.mass_kg=-0.01
rc_is 2 "stiffness_Nm_per_radian" "$CLI" leap --config "$INI" --out out6 --set spring.stiffness_Nm_per_radian=0
rc_is 2 "cannot be assembled" "$CLI" leap --config "$INI" --out out6 --set leg.crank_mm=30.10 \
    --set leg.coupler_mm=53.11 --set leg.rocker_mm=48.01 --set leap.crouch_deg=1 --set leap.stop_deg=150
rc_is 2 "unknown option" "$CLI" leap --bogus
rc_is 2 "target-speed" "$CLI" leap --target-speed -3
rc_is 2 "" "$CLI" leap --config "$INI" --set leap.nonsense=1

# export mjcf: well-formed XML with the vehicle's parts
"$CLI" export mjcf --config "$INI" --out mj --json >mj.json 2>mj.err
[ $? -eq 0 ] && ok || bad "export mjcf: $(cat mj.err)"
jq_ok mj.json "j['format'] == 'mjcf' and j['bytes'] > 1000"
python3 - mj/leapflap_leap.xml <<'EOF' && ok || bad "MJCF not well-formed or incomplete"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "mujoco"
names = {b.get("name") for b in root.iter("body")}
assert {"foot", "crank", "coupler", "airframe", "rocker"} <= names
joints = {j.get("name"): j for j in root.iter("joint")}
assert float(joints["O2"].get("stiffness")) == 1.6
assert root.find("equality/connect[@name='B']") is not None
EOF
"$CLI" export mjcf --config "$INI" --stdout >mj2.xml 2>/dev/null && grep -q "<mujoco" mj2.xml && ok || bad "export --stdout"
rc_is 2 "unknown export format" "$CLI" export urdf --config "$INI"
rc_is 2 "choose one" "$CLI" export mjcf --stdout --json
# a tolerance too small to mean anything is refused, not met as 'input angle = inf'
rc_is 2 "\[leap\] atol = 1e-300: out of range (allowed: \[1e-16, 1\]" "$CLI" leap --config "$INI" \
    --set leap.atol=1e-300 --out tiny_atol
rc_is 2 "give a plain file name" "$CLI" export mjcf --file . --out exp_dot
rc_is 2 "give a plain file name" "$CLI" export mjcf --file .. --out exp_dot
rc_is 2 "without leading or trailing blanks" "$CLI" export mjcf --file "leg.xml " --out exp_dot
rc_is 2 "give a plain file name" "$CLI" export mjcf --file sub/leg.xml --out exp_dot

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

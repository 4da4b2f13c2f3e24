#!/usr/bin/env bash
# CLI test of `leapflap fly` and `leapflap trim`: one JSON object on stdout with
# the keys of issue #5, the CSV columns (t, x, z, u, w, pitch, rates, airspeed,
# lift, thrust, leg force) with finite numbers, the figures, a glide that
# reaches its steady state, wings flapping on the ground (no lift-off), a trim
# that converges (periodicity residual, Floquet multipliers, verdict) and one
# that cannot (exit 1, found false, the reason), bad input (exit 2).
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/paper.ini
VEH=(--set flight.mass_kg=0.066 --set flight.pitch_inertia_kg_m2=1.2e-4)

# --help with units
"$CLI" fly --help >help.txt 2>&1 && grep -q "m/s" help.txt && grep -q "(rad)" help.txt && ok ||
    bad "fly --help"
"$CLI" trim --help >help2.txt 2>&1 && grep -q "m/s" help2.txt && grep -q "Hz" help2.txt && ok ||
    bad "trim --help"

# the paper's leap, flown: JSON keys, outcome in words with the time
"$CLI" fly --config "$INI" --out fly --json >fly.json 2>fly.err
[ $? -eq 0 ] && ok || bad "fly exit: $(cat fly.err)"
jq_ok fly.json "j['command'] == 'fly' and j['start'] == 'leap'" \
    "set(j['steady']) >= {'reached', 'speed_m_s', 'climb_rate_m_s', 'time_s'}" \
    "isinstance(j['steady']['reached'], bool)" \
    "j['leap']['lifted_off'] is True and abs(j['leap']['liftoff_speed_m_s'] - 8.07) < 0.05" \
    "j['outcome'] in ('steady','time_limit','crash','stall','diverged','no_liftoff','grounded')" \
    "'t = ' in j['reason']" \
    "set(j['handover']) >= {'wings_carry_weight', 'carry_time_s', 'max_carry_fraction'}" \
    "j['files'][0] == 'fly.csv'"
python3 - fly/fly.csv <<'PY' && ok || bad "fly.csv columns or content"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
need = ["t_s", "x_m", "z_m", "u_m_s", "w_m_s", "pitch_rad", "q_rad_s", "vz_m_s", "airspeed_m_s",
        "lift_N", "thrust_N", "leg_fx_N", "leg_fz_N"]
assert all(c in rows[0] for c in need), rows[0].keys()
assert len(rows) > 100
for r in rows:
    for k, v in r.items():
        if k != "phase":
            assert math.isfinite(float(v)), (k, v)
assert rows[0]["phase"] == "stance" and rows[-1]["phase"] != "stance"
t = [float(r["t_s"]) for r in rows]
assert all(b >= a for a, b in zip(t, t[1:]))
assert max(float(r["leg_fz_N"]) for r in rows if r["phase"] == "stance") > 10
PY
for f in fly_displacement.svg fly_speed.svg fly_handover.svg; do
    [ -s "fly/$f" ] && grep -q "<svg" "fly/$f" && ok || bad "figure $f missing"
done

# a glide from a given state with the wings held still: steady, numbers in JSON
"$CLI" fly --config "$INI" --out glide --json --no-figures "${VEH[@]}" --set flight.start=given \
    --set flight.z0_m=800 --set flight.speed0_m_s=11 --set drive.schedule=off \
    --set flight.t_end_s=80 >glide.json 2>glide.err
[ $? -eq 0 ] && ok || bad "glide exit: $(cat glide.err)"
jq_ok glide.json "j['outcome'] == 'steady' and j['steady']['reached'] is True" \
    "8 < j['steady']['speed_m_s'] < 14 and -3 < j['steady']['climb_rate_m_s'] < 0" \
    "j['steady']['path_angle_deg'] < 0"
[ ! -e glide/fly_speed.svg ] && ok || bad "--no-figures wrote a figure"

# the wings flapping at rest on the ground: no lift-off, in words
"$CLI" fly --config "$INI" --out ground --json --no-figures --set flight.start=ground \
    --set wing.frequency_hz=12 --set flight.t_end_s=2 >ground.json 2>/dev/null
jq_ok ground.json "j['outcome'] == 'no_liftoff' and 'no lift-off' in j['reason']" \
    "j['handover']['max_carry_fraction'] < 1"

# trim: 5 Hz, a requested speed and climb rate, solving for frequency and theta_a
"$CLI" trim --config "$INI" --out trim --json "${VEH[@]}" --set trim.condition=speed_climb \
    --set trim.unknowns=frequency_theta_a --set trim.speed_m_s=10.5 \
    --set trim.climb_rate_m_s=-1.3 >trim.json 2>trim.err
[ $? -eq 0 ] && ok || bad "trim exit: $(cat trim.err)"
jq_ok trim.json "j['trim']['found'] is True and j['trim']['residual'] < 1e-8" \
    "abs(j['trim']['mean_speed_m_s'] - 10.5) < 1e-6 and abs(j['trim']['mean_climb_m_s'] + 1.3) < 1e-6" \
    "isinstance(j['trim']['frequency_hz'], float) and isinstance(j['trim']['theta_a_deg'], float)" \
    "len(j['trim']['floquet_multipliers']) >= 4" \
    "j['trim']['stable'] == (max(m['abs'] for m in j['trim']['floquet_multipliers']) < 1)" \
    "(not j['trim']['stable']) or j['trim']['verify_drift'] < 1e-6"
for f in trim_orbit.csv trim_floquet.csv trim_floquet.svg trim_orbit_displacement.svg; do
    [ -s "trim/$f" ] && ok || bad "trim file $f missing"
done

# a trim that cannot converge: exit 1, found false and why
rc_is 1 "trim not found" "$CLI" trim --config "$INI" --out trim2 --json "${VEH[@]}" \
    --set trim.condition=level --set trim.speed_m_s=9 --set trim.max_iter=3 \
    --set trim.settle_periods=5
jq_ok out.txt "j['trim']['found'] is False and len(j['trim']['reason']) > 20" \
    "j['trim']['floquet_multipliers'] is None"

# bad input: exit 2 with a message naming the quantity
rc_is 2 "unknown option" "$CLI" fly --bogus
rc_is 2 "t_end_s" "$CLI" fly --config "$INI" --set flight.t_end_s=-1
rc_is 2 "unknowns" "$CLI" trim --config "$INI" --set trim.condition=level --set trim.unknowns=frequency
rc_is 2 "z0_m" "$CLI" fly --config "$INI" --set flight.start=given --set flight.z0_m=0.01
rc_is 2 "--dt" "$CLI" fly --dt -1
# flapping fast from the ground: the height rises back through the ground right after a
# lift-off at the normal force's zero; the flight goes on (CVODE once stopped there with
# "Root found at and very near t")
rc_is 0 "" "$CLI" fly --config "$INI" --set flight.t_end_s=1 --set flight.start=ground \
    --set wing.frequency_hz=100 --out f100 --no-figures --json --quiet
jq_ok out.txt "j['outcome'] == 'no_liftoff' and 'at most 31.5 % of the weight' in j['reason']"
# a leap that does not leave the ground: nothing flies, exit 1 as for `leapflap leap`
rc_is 1 "no lift-off from the leap: at the crouch" "$CLI" fly --config "$INI" --set body.mass_kg=100 \
    --out heavy --no-figures
grep -q "no lift-off: no lift-off\|from the leap: no lift-off" err.txt && bad "reason said twice" || ok
# trim has no start: DeLaurier's model (dynamic_stall = off) is allowed although
# [flight] start = leap would refuse it for a flight from rest
rc_is 0 "" "$CLI" trim --config "$INI" --set mst.dynamic_stall=off --set trim.condition=speed_climb \
    --set trim.unknowns=frequency_theta_a --set trim.speed_m_s=10.5 --set trim.climb_rate_m_s=-1.3 \
    --no-figures --out trim_ds --json --quiet
jq_ok out.txt "j['trim']['found'] is True and abs(j['trim']['mean_speed_m_s'] - 10.5) < 1e-6" \
    "len(j['trim']['floquet_multipliers']) == 4"
rc_is 2 "unknowns include the tail incidence but there is no tail" "$CLI" trim --config "$INI" \
    --set tail.enabled=off --set trim.condition=speed --set trim.unknowns=tail_incidence --out trim_nt
# a failed continuation names only what the condition asks for
rc_is 1 "of the way to the requested climb 0.000 m/s" "$CLI" trim --config "$INI" \
    --set trim.condition=climb --set trim.unknowns=frequency --set trim.max_iter=3 --out trim_cl \
    --no-figures
rc_is 2 "starts beyond the tumbling limit" "$CLI" fly --config "$INI" --set flight.start=given \
    --set flight.pitch0_deg=180 --set flight.speed0_m_s=8 --out p180
# shorter than one flap cycle: the cycle means were not obtained, null rather than 0
rc_is 0 "" "$CLI" fly --config "$INI" --set flight.t_end_s=0.1 --out short --no-figures --json --quiet
jq_ok out.txt "j['last_cycle_speed_m_s'] is None and j['last_cycle_climb_m_s'] is None" \
    "j['handover']['max_carry_fraction'] is None" \
    "'no complete flap cycle in 0.1 s' in j['reason'] and 'nan' not in j['reason']"
rc_is 0 "" "$CLI" fly --config "$INI" --set flight.start=ground --set flight.t_end_s=0.1 --out short_g \
    --no-figures --json --quiet
jq_ok out.txt "j['outcome'] == 'no_liftoff' and 'no complete flap cycle' in j['reason']" \
    "'nan' not in j['reason']"
# a series that would not fit in memory is an input error, before anything is written
rm -rf huge
rc_is 2 "gives 1e+10 samples .*the limit is 1 GiB" "$CLI" fly --config "$INI" --dt 1e-9 --out huge
[ ! -e huge ] && ok || bad "fly --dt 1e-9 created its output directory"
rc_is 2 "gives 1e+301 samples" "$CLI" fly --config "$INI" --dt 1e-300 --out huge

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

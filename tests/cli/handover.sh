#!/usr/bin/env bash
# CLI test of the lift-off pitch rate and the momentum-conserving hand-over
# (docs/leap.md "A leg that need not spin the body", docs/flight.md "Hand-over
# equations"): the leap JSON's angular momentum and pitch rate, the CSV's
# h_kg_m2_s column (its last stance row = the JSON's momentum, the lock keeps
# it), the fly JSON's hand-over bookkeeping for conserve and none,
# examples/liftoff.ini's lift-off (|q| <= 5 rad/s, ~8 m/s, ~45 deg), the leap
# sweep's metrics, and a bad liftoff_rotation (exit 2, the valid choices).
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
PAPER=$SRC/examples/paper.ini
LIFT=$SRC/examples/liftoff.ini

"$CLI" leap --config "$PAPER" --out lp --no-figures --json >lp.json 2>lp.err && ok ||
    bad "leap paper.ini: $(cat lp.err)"
jq_ok lp.json "j['liftoff_pitch_rate_rad_s'] < -80" \
    "abs(j['liftoff_state']['angular_momentum_kg_m2_s'] - j['liftoff_state']['inertia_kg_m2'] * j['liftoff_pitch_rate_rad_s']) < 1e-12" \
    "abs(j['liftoff_state']['momentum_x_N_s'] - j['liftoff_state']['mass_kg'] * j['liftoff_state']['vx_m_s']) < 1e-12" \
    "abs(j['liftoff_state']['kinetic_before_lock_J'] - j['kinetic_energy_liftoff_J'] - j['lock_loss_J']) < 1e-12"
# the CSV: H of the chain at the last stance row = the JSON's (the lock keeps it), = I q in the air
python3 - lp/leap.csv lp.json <<'P' && ok || bad "leap.csv h_kg_m2_s"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
j = json.load(open(sys.argv[2]))
st = [r for r in rows if r['phase'] == '0']
air = [r for r in rows if r['phase'] == '1']
H = j['liftoff_state']['angular_momentum_kg_m2_s']
assert abs(float(st[-1]['h_kg_m2_s']) - H) <= 1e-8 * abs(H), (st[-1]['h_kg_m2_s'], H)
assert abs(float(air[0]['h_kg_m2_s']) - H) <= 1e-8 * abs(H)
assert float(st[0]['h_kg_m2_s']) == 0.0  # at rest in the crouch
P

# examples/liftoff.ini: no spin
"$CLI" leap --config "$LIFT" --out ll --no-figures --json >ll.json 2>ll.err && ok ||
    bad "leap liftoff.ini: $(cat ll.err)"
jq_ok ll.json "abs(j['liftoff_pitch_rate_rad_s']) <= 5" \
    "7.5 < j['liftoff_speed_m_s'] < 8.5" "abs(j['liftoff_angle_deg'] - 45) < 2" \
    "abs(j['liftoff_state']['pitch_deg'] - j['liftoff_angle_deg']) < 1"

# fly: the hand-over's bookkeeping
"$CLI" fly --config "$LIFT" --set flight.t_end_s=0.2 --json >fc.json 2>fc.err && ok ||
    bad "fly liftoff.ini: $(cat fc.err)"
jq_ok fc.json "j['handover']['liftoff_rotation'] == 'conserve'" \
    "abs(j['handover']['after']['momentum_x_N_s'] - j['handover']['before']['momentum_x_N_s']) < 1e-14" \
    "abs(j['handover']['after']['momentum_z_N_s'] - j['handover']['before']['momentum_z_N_s']) < 1e-14" \
    "abs(j['handover']['after']['angular_momentum_kg_m2_s'] - j['handover']['before']['angular_momentum_kg_m2_s']) < 1e-16" \
    "abs(j['handover']['after']['pitch_rate_rad_s']) <= 5" \
    "abs(j['handover']['kinetic_change_J'] + j['handover']['lock_loss_J'] + j['handover']['rotation_removed_J']) < 1e-14"
"$CLI" fly --config "$PAPER" --set flight.t_end_s=0.2 --json >fn.json 2>fn.err && ok ||
    bad "fly paper.ini: $(cat fn.err)"
jq_ok fn.json "j['handover']['liftoff_rotation'] == 'none'" \
    "j['handover']['after']['angular_momentum_kg_m2_s'] == 0" \
    "j['handover']['rotation_removed_J'] > 0.3" \
    "abs(j['handover']['kinetic_change_J'] + j['handover']['lock_loss_J'] + j['handover']['rotation_removed_J']) < 1e-14"

# the leap sweep reports the pitch rate and the angular momentum
"$CLI" sweep --config "$PAPER" --stage leap --vary body.com_y_mm=-10,10 --out sw --quiet \
    --no-figures >/dev/null 2>sw.err && ok || bad "sweep: $(cat sw.err)"
head -n 1 sw/sweep.csv | grep -q 'liftoff_pitch_rate_rad_s,liftoff_angular_momentum_kg_m2_s' &&
    ok || bad "sweep.csv lacks the pitch-rate columns: $(head -n 1 sw/sweep.csv)"

# bad input: an unknown mode names the valid ones
rc_is 2 "conserve" "$CLI" fly --config "$PAPER" --set flight.liftoff_rotation=spin

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

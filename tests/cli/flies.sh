#!/usr/bin/env bash
# The design that flies (examples/flies.ini, docs/flies.md): from rest on the ground it
# leaps, lifts off, is captured and reaches steady flight (steady.reached, mean climb >= 0)
# within 10 s, holds it to 30 s with every actuator within the [control] limits, and the
# energy balance closes with the controller and the motor limits on. The same vehicle with
# the capture mode off (the LQR from lift-off) does not fly: the capture is what it takes.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/flies.ini

"$CLI" fly --config "$INI" --out on --json >on.json 2>on.err
[ $? -eq 0 ] && ok || bad "fly flies.ini exit: $(cat on.err)"
jq_ok on.json "j['outcome'] == 'steady' and j['steady']['reached']" \
    "j['steady']['time_s'] <= 10" \
    "j['steady']['climb_rate_m_s'] >= 0" \
    "abs(j['steady']['speed_m_s'] - 10) < 0.1" \
    "j['flight_time_s'] >= 30 - 1e-9" \
    "j['leap']['lifted_off'] and abs(j['handover']['after']['pitch_rate_rad_s']) <= 5" \
    "-20 <= j['control']['elevator_min_deg'] <= j['control']['elevator_max_deg'] <= 20" \
    "0 <= j['control']['frequency_min_hz'] <= j['control']['frequency_max_hz'] <= 10 + 1e-9" \
    "j['control']['max_elevator_rate_deg_s'] <= 400 + 1e-9" \
    "j['control']['max_frequency_rate_hz_s'] <= 15 + 1e-9" \
    "j['control']['max_cycle_elec_power_W'] <= 6" \
    "abs(j['energy']['final_J'] - j['energy']['initial_J'] - j['energy']['work_aero_J'] - j['energy']['work_ground_J']) <= 1e-5"
# the launch sequence as flown: launch (0), then capture (2), then the loops (1), in order
python3 - on/fly.csv <<'PY' && ok || bad "fly.csv control_mode sequence or limits"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
modes = [int(float(r["control_mode"])) for r in rows]
seq = [m for i, m in enumerate(modes) if i == 0 or m != modes[i - 1]]
assert seq == [0, 2, 1], seq
for r in rows:
    assert abs(float(r["elevator_rad"])) <= math.radians(20) + 1e-9
    assert abs(float(r["elevator_rate_rad_s"])) <= math.radians(400) * (1 + 1e-6)
    assert 0 <= float(r["frequency_hz"]) <= 10 + 1e-9
PY

# without the capture the LQR designed about the 10 m/s orbit meets the lift-off state far
# outside its range and the vehicle hits the ground
"$CLI" fly --config "$INI" --set control.capture=off --set flight.t_end_s=10 --json \
    >off.json 2>off.err
jq_ok off.json "j['outcome'] in ('crash', 'grounded') and not j['steady']['reached']"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

#!/usr/bin/env bash
# CLI test of [control] in `leapflap fly` (docs/control.md): with the controller on, fly.csv
# gains the actuator columns and the JSON a control object whose actuator figures respect
# the limits; with it off (the default) neither appears; bad [control] input exits 2, a
# design that cannot hold the orbit exits 1 with the reason.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/controlled.ini

"$CLI" fly --config "$INI" --set flight.t_end_s=3 --out on --json >on.json 2>on.err
[ $? -eq 0 ] && ok || bad "fly with [control] exit: $(cat on.err)"
jq_ok on.json "j['command'] == 'fly' and 'control' in j" \
    "j['control']['engage_time_s'] == 0 and j['control']['updates'] >= 10" \
    "-20 <= j['control']['elevator_min_deg'] <= j['control']['elevator_max_deg'] <= 20" \
    "0 < j['control']['frequency_min_hz'] <= j['control']['frequency_max_hz'] <= 10" \
    "j['control']['max_elevator_rate_deg_s'] <= 400 + 1e-9" \
    "j['control']['max_frequency_rate_hz_s'] <= 15 + 1e-9" \
    "set(j['control']['time_at_limit_s']) == {'elevator_travel', 'elevator_rate', 'frequency_max', 'power', 'frequency_rate'}"
python3 - on/fly.csv <<'PY' && ok || bad "fly.csv control columns or content"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cols = ["elevator_rad", "elevator_cmd_rad", "elevator_rate_rad_s", "frequency_cmd_hz",
        "frequency_rate_hz_s", "elec_power_W", "control_mode"]
assert all(c in rows[0] for c in cols), rows[0].keys()
assert len(rows) > 100
for r in rows:
    for c in cols:
        assert math.isfinite(float(r[c])), (c, r[c])
    assert abs(float(r["elevator_rad"])) <= math.radians(20) + 1e-9
    assert abs(float(r["elevator_rate_rad_s"])) <= math.radians(400) + 1e-9
    assert 0 <= float(r["frequency_hz"]) <= 10 + 1e-9
PY

# off: the columns and the object are absent
"$CLI" fly --config "$INI" --set control.enabled=off --set flight.t_end_s=1 --out off --json \
    >off.json 2>off.err
[ $? -eq 0 ] && ok || bad "fly without [control] exit: $(cat off.err)"
jq_ok off.json "'control' not in j"
head -1 off/fly.csv | grep -q elevator && bad "fly.csv has control columns with control off" || ok

# bad input and a model failure
rc_is 2 "elevator_rate" "$CLI" fly --config "$INI" --set control.elevator_rate_deg_s=-1
rc_is 2 "start_on_trim" "$CLI" fly --config "$INI" --set flight.start=leap
rc_is 1 "frequency_max_hz" "$CLI" fly --config "$INI" --set control.frequency_max_hz=3

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

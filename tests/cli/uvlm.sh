#!/usr/bin/env bash
# CLI test of the vortex-lattice wing (wing.model = uvlm): `leapflap aero` on
# examples/wing-uvlm.ini (shortened), the strip table adding up to the wing's
# lift, the [uvlm] keys in `config keys`, bad [uvlm] values (exit 2 naming the
# key), and fly / trim refusing the model in words (exit 2).
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/wing-uvlm.ini
SHORT=(--set sim.cycles=2 --set sim.steps_per_cycle=40 --set uvlm.chordwise_panels=3 --set uvlm.spanwise_panels=6)

rc_is 0 "wing model uvlm" "$CLI" aero --config "$INI" "${SHORT[@]}" --out run --json --no-figures
cp out.txt run.json
jq_ok run.json "j['mean_lift_N'] > 0 and j['mean_power_W'] > 0 and j['mean_thrust_N'] > 0"
jq_ok run.json "j['strip_forces'] == 192"
[ "$(wc -l < run/aero.csv)" -eq 82 ] && ok || bad "aero.csv rows"
grep -qi "nan\|inf" run/aero.csv run/aero_strips.csv && bad "non-finite values in CSV" || ok
python3 - run/aero.csv run/aero_strips.csv <<'EOF' && ok || bad "strip sums"
import csv, sys
L = {r['t_s']: float(r['lift_N']) for r in csv.DictReader(open(sys.argv[1]))}
T = {r['t_s']: float(r['thrust_N']) for r in csv.DictReader(open(sys.argv[1]))}
s, u = {}, {}
for r in csv.DictReader(open(sys.argv[2])):
    s[r['t_s']] = s.get(r['t_s'], 0.0) + float(r['dL_N'])
    u[r['t_s']] = u.get(r['t_s'], 0.0) + float(r['dT_N'])
sys.exit(0 if all(abs(s[t] - L[t]) < 1e-9 and abs(u[t] - T[t]) < 1e-9 for t in L) else 1)
EOF
# the thread count does not change a bit
rc_is 0 "" "$CLI" aero --config "$INI" "${SHORT[@]}" --set uvlm.threads=2 --out run2 --json --no-figures --quiet
cmp -s run/aero.csv run2/aero.csv && ok || bad "threads change aero.csv"
# MST stays the default
rc_is 0 "" "$CLI" config keys
grep -q "uvlm.spanwise_panels" out.txt && grep -q "wing.model" out.txt && ok || bad "config keys"
rc_is 0 "" "$CLI" config dump
grep -q "^model = mst" out.txt && ok || bad "default model"
# bad input: exit 2 naming the key
rc_is 2 "chordwise_panels = 0: out of range" "$CLI" aero --config "$INI" --set uvlm.chordwise_panels=0
rc_is 2 "model = vortex: unknown choice" "$CLI" aero --config "$INI" --set wing.model=vortex
rc_is 2 "planform = strips" "$CLI" aero --config "$INI" --set wing.planform=strips --set wing.area_m2=0 --set wing.aspect_ratio=0 --set wing.chord_table_m=0.05,0.05,0.05,0.05,0.05,0.05,0.05,0.05,0.05,0.05,0.05,0.05
rc_is 2 "speed_m_s" "$CLI" aero --config "$INI" --set flight.speed_m_s=0
# a time-stepping model: fly and trim refuse it in words
rc_is 2 "wing.model = uvlm" "$CLI" fly --config "$SRC/examples/paper.ini" --set wing.model=uvlm --out fly
rc_is 2 "wing.model = uvlm" "$CLI" trim --config "$SRC/examples/paper.ini" --set wing.model=uvlm
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

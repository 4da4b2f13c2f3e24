#!/usr/bin/env bash
# CLI test of `leapflap aero` and `leapflap size`: the paper's MST case
# (examples/wing.ini), the CSV columns and the 192 strip forces, the JSON keys,
# the figures, U = 0, exit code 2 with a message on bad input, and the weight
# determination 0.660 N of the paper's section 5.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/wing.ini

# --help: usage with units, exit 0
rc_is 0 "" "$CLI" aero --help
grep -q "m/s" out.txt && grep -q "rad" out.txt && grep -q "CT_mean" out.txt && ok || bad "aero --help"
rc_is 0 "" "$CLI" size --help
grep -q "kg/m^3" out.txt && grep -q "0.660 N" out.txt && ok || bad "size --help"

# the paper's case: one JSON object on stdout, nothing else
rc_is 0 "aspect ratio 4.800" "$CLI" aero --config "$INI" --out run --json
cp out.txt run.json
jq_ok run.json "all(k in j for k in ['mean_lift_N','mean_thrust_N','mean_power_W','CL_mean','CT_mean','efficiency'])"
jq_ok run.json "j['strip_forces'] == 192 and j['planform']['strips'] == 12"
jq_ok run.json "abs(j['planform']['aspect_ratio'] - 4.8) < 1e-3 and abs(j['planform']['area_m2'] - 0.0121) < 1e-6"
jq_ok run.json "j['lift_downstroke_max_abs_N'] > j['lift_upstroke_max_abs_N'] and j['mean_lift_N'] > 0"
jq_ok run.json "abs(j['CL_mean'] - j['mean_lift_N'] / (0.5 * 1.25 * 100 * j['planform']['area_m2'])) < 1e-9"
[ "$(head -n 1 run/aero.csv)" = "t_s,lift_N,thrust_N,power_W,CL,CT" ] && ok || bad "aero.csv header"
[ "$(wc -l < run/aero.csv)" -eq 802 ] && ok || bad "aero.csv rows"
head -n 1 run/aero_strips.csv | grep -q "^t_s,wing,strip,y_m,chord_m,dNc_N,dNa_N,dTs_N,dDc_N,dDf_N,dN_N,dL_N,dT_N,attached$" && ok || bad "strip header"
[ "$(wc -l < run/aero_strips.csv)" -eq $((801 * 24 + 1)) ] && ok || bad "strip rows"
grep -qi "nan\|inf" run/aero.csv run/aero_strips.csv && bad "non-finite values in CSV" || ok
# the strips' lift adds up to the wing's lift at every sample
python3 - run/aero.csv run/aero_strips.csv <<'EOF' && ok || bad "strip sums"
import csv, sys
L = {r['t_s']: float(r['lift_N']) for r in csv.DictReader(open(sys.argv[1]))}
s = {}
for r in csv.DictReader(open(sys.argv[2])):
    s[r['t_s']] = s.get(r['t_s'], 0.0) + float(r['dL_N'])
sys.exit(0 if all(abs(s[t] - L[t]) < 1e-7 for t in L) else 1)
EOF
for f in aero_coefficients.svg aero_span_loads.svg; do
    grep -q "</svg>" "run/$f" && ok || bad "figure $f"
done

# DeLaurier's model alone (dynamic_stall off) runs and differs
rc_is 0 "" "$CLI" aero --config "$INI" --set mst.dynamic_stall=off --out off --json --no-figures --quiet
cp out.txt off.json
jq_ok off.json "j['dynamic_stall'] == False and j['mean_lift_N'] > 0"
[ ! -e off/aero_coefficients.svg ] && ok || bad "--no-figures wrote a figure"

# U = 0 with the extension: finite, coefficients and efficiency reported as undefined
rc_is 0 "" "$CLI" aero --config "$INI" --set flight.speed_m_s=0 --out u0 --json --no-figures --quiet
cp out.txt u0.json
jq_ok u0.json "j['CL_mean'] is None and j['efficiency'] is None and 'efficiency_note' in j and math.isfinite(j['mean_power_W']) and j['mean_power_W'] > 0"
rc_is 0 "" "$CLI" aero --config "$INI" --set flight.speed_m_s=0.05 --out u5 --json --no-figures --quiet
grep -qi "nan" u5/aero.csv && bad "NaN at 0.05 m/s" || ok

# bad input: exit 2 and a message naming the quantity
rc_is 2 "dynamic_stall" "$CLI" aero --config "$INI" --set flight.speed_m_s=0 --set mst.dynamic_stall=off --out x
rc_is 2 "span_m" "$CLI" aero --set wing.span_m=0 --out x
rc_is 2 "strips" "$CLI" aero --set wing.strips=0 --out x
rc_is 2 "gives 1000000001 samples of 12 strips .*the limit is 1 GiB" "$CLI" aero --config "$INI" \
    --set sim.cycles=10000 --set sim.steps_per_cycle=100000 --out x
rc_is 2 "frequency_hz" "$CLI" aero --set wing.frequency_hz=-1 --out x
rc_is 2 "contradicts" "$CLI" aero --config "$INI" --set wing.span_m=0.45 --set wing.area_m2=0.0121 --out x
rc_is 2 "unknown option" "$CLI" aero --bogus
rc_is 2 "" "$CLI" aero --set wing.no_such_key=1

# the weight determination: 1/2 0.873 1.25 10^2 0.0121 = 0.660 N, and its inverse
rc_is 0 "" "$CLI" size --config "$INI" --json --quiet
cp out.txt size.json
jq_ok size.json "abs(j['weight_N'] - 0.660206) < 1e-6 and j['solved_for'] == 'weight'"
rc_is 0 "" "$CLI" size --config "$INI" --weight 0.660 --json --quiet
cp out.txt size2.json
jq_ok size2.json "abs(j['speed_m_s'] - 9.99844) < 1e-5 and j['solved_for'] == 'speed'"
rc_is 0 "" "$CLI" size --cl 0.873 --density 1.25 --area 0.0121 --speed 10
grep -q "0.660206 N" out.txt && ok || bad "size text output"
rc_is 2 "must be > 0" "$CLI" size --area -1
# options are range-checked like the keys they set, never inf or null
rc_is 2 "speed_m_s = 1e300: out of range (allowed: \[0, 200\] m/s)" "$CLI" size --speed 1e300
rc_is 2 "density_kg_m3 = 1e9: out of range" "$CLI" size --density 1e9
rc_is 2 "lift_coefficient = 50: out of range" "$CLI" size --cl 50
rc_is 2 "weight_N = 2e6: out of range" "$CLI" size --weight 2e6
rc_is 2 "--area = 1e+09 m^2: out of range (allowed: (0, 1000\] m^2)" "$CLI" size --area 1e9
rc_is 2 "--mass = 1e+09 kg: out of range" "$CLI" size --mass 1e9
rc_is 2 "not both" "$CLI" size --speed 10 --weight 0.66
# a weight in the file asks for the speed; --speed then asks for the weight instead
rc_is 0 "" "$CLI" size --set size.weight_N=0.660206 --cl 0.873 --density 1.25 --area 0.0121 --json --quiet
jq_ok out.txt "abs(j['speed_m_s'] - 10) < 1e-5 and j['solved_for'] == 'speed'"
rc_is 0 "" "$CLI" size --set size.weight_N=0.66 --cl 0.873 --density 1.25 --area 0.0121 --speed 10 --json --quiet
jq_ok out.txt "abs(j['weight_N'] - 0.660206) < 1e-6 and j['solved_for'] == 'weight'"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

#!/usr/bin/env bash
# CLI test of `leapflap synth function|motion`: JSON keys and values against
# spec/linkage.md (E2 round trip, E3 sign case, M1 standard-form dyads, the
# same linkage by circle points and by inversion), figures, exit code 2 on
# bad input. Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
KEYS='["ground","crank","coupler","rocker","grashof","grashof_margin","barker_type","barker_code"]'

# E2: the E1 linkage back from three precision pairs (outputs printed to 4 decimals).
rc_is 0 "" "$CLI" synth function --input-deg 20,45,70 --output-deg 121.6967,112.4337,109.4723 \
    --ground 6 --json --out f --quiet
cp out.txt e2.json
jq_ok e2.json \
    "all(k in j for k in $KEYS + ['K1','K2','K3'])" \
    'abs(j["K1"] - 3) < 1e-4 and abs(j["K2"] - 2/3) < 1e-4 and abs(j["K3"] - 2) < 1e-4' \
    'abs(j["crank"] - 2) < 1e-4 and abs(j["coupler"] - 7) < 1e-3 and abs(j["rocker"] - 9) < 1e-3 and j["ground"] == 6' \
    'abs(j["K1U"] - 2/3) < 1e-4 and abs(j["K2U"] - 3) < 1e-4 and abs(j["K3U"] + 2) < 1e-4' \
    'j["barker_code"] == "GCRR" and j["branch"] == "open"'
check "E2 figure" test -s f/synth-function.svg

# E3: y = log10 x at Chebyshev points; Norton form gives a negative rocker (datum flip).
rc_is 0 "K2 < 0" "$CLI" synth function --input-deg 49.019237886,75,100.980762114 \
    --output-deg 143.419,187.64713,220.57725 --ground 1 --json --no-figures
cp out.txt e3.json
jq_ok e3.json \
    'j["rocker_flipped"] is True and j["crank_flipped"] is False and abs(j["rocker_signed"] + 1.92051) < 5e-4 and abs(j["coupler"] - 2.86801) < 5e-4'

# More than three pairs: least squares.
rc_is 0 "" "$CLI" synth function --input-deg 20,30,45,60,70 \
    --output-deg 121.6967,117.5765,112.4337,110.0000,109.4723 --ground 6 --json --no-figures --quiet
cp out.txt ls.json
jq_ok ls.json \
    'j["least_squares"] is True and j["residual_rms"] > 0 and len(j["points"]) == 5'

# M1: standard-form dyads (Norton Ex. 5-2 data).
POSES="0,0,210;-1.236,2.138,147.5;-2.5,2.931,110.2"
rc_is 0 "" "$CLI" synth motion --poses "$POSES" --free-deg 30,60,-10,25 --json --out m --quiet
cp out.txt m1.json
jq_ok m1.json \
    "all(k in j for k in $KEYS + ['fixed_pivots','moving_pivots'])" \
    'len(j["fixed_pivots"]) == 2 and all(len(p) == 2 for p in j["fixed_pivots"] + j["moving_pivots"]) and len(j["moving_pivots"]) == 2' \
    'abs(j["crank"] - 3.3888) < 5e-5 and abs(j["rocker"] - 2.8755) < 5e-5 and abs(j["coupler"] - 1.9767) < 5e-5 and abs(j["ground"] - 4.0898) < 5e-5' \
    'abs(j["fixed_pivots"][0][0] + 2.16418) < 5e-6 and abs(j["fixed_pivots"][0][1] + 1.27780) < 5e-6 and abs(j["fixed_pivots"][1][0] - 1.80064) < 5e-6 and abs(j["fixed_pivots"][1][1] + 0.27441) < 5e-6' \
    'j["barker_code"] == "GRCR" and j["pose_error"]["position"] < 1e-12'
check "M1 figure" test -s m/synth-motion.svg

# The same linkage by circle points (moving pivots of M1) and by inversion (fixed pivots of M1).
MOV=$(python3 -c "import json; j=json.load(open('m1.json')); print(';'.join('%.17g,%.17g' % tuple(p) for p in j['moving_pivots']))")
FIX=$(python3 -c "import json; j=json.load(open('m1.json')); print(';'.join('%.17g,%.17g' % tuple(p) for p in j['fixed_pivots']))")
rc_is 0 "" "$CLI" synth motion --poses "$POSES" --moving-pivots "$MOV" --json --no-figures --quiet
cp out.txt cp.json
check "circle points = dyads" python3 -c "
import json; a=json.load(open('cp.json')); b=json.load(open('m1.json'))
assert a['method'] == 'circle_points'
assert all(abs(x-y) < 1e-9 for p,q in zip(a['fixed_pivots'], b['fixed_pivots']) for x,y in zip(p,q))"
rc_is 0 "" "$CLI" synth motion --poses "$POSES" --fixed-pivots="$FIX" --json --no-figures --quiet
cp out.txt inv.json
check "inversion = dyads" python3 -c "
import json; a=json.load(open('inv.json')); b=json.load(open('m1.json'))
assert a['method'] == 'inversion'
assert all(abs(x-y) < 1e-9 for p,q in zip(a['moving_pivots'], b['moving_pivots']) for x,y in zip(p,q))"

# Bad input: exit code 2 and a clear message.
rc_is 2 "same input angle" "$CLI" synth function --input-deg 20,20,70 --output-deg 35,45,60 --no-figures
rc_is 2 "one output per input" "$CLI" synth function --input-deg 20,30,70 --output-deg 35,45 --no-figures
rc_is 2 "at least 3" "$CLI" synth function --input-deg 20,30 --output-deg 35,45 --no-figures
rc_is 2 "must be finite and > 0" "$CLI" synth function --input-deg 20,35,50 --output-deg 35,45,60 --ground 0 --no-figures
rc_is 2 "required" "$CLI" synth function --input-deg 20,35,50 --no-figures
rc_is 2 "collinear" "$CLI" synth motion --poses "0,0,10;1,0.5,10;2,1,10" --moving-pivots "0.2,0.7;1.5,-0.3" --no-figures
rc_is 2 "coincide" "$CLI" synth motion --poses "0,0,10;0,0,10;2,1,40" --fixed-pivots "0,0;3,0" --no-figures
rc_is 2 "exactly one of" "$CLI" synth motion --poses "$POSES" --free-deg 30,60,-10,25 --fixed-pivots "0,0;3,0"
rc_is 2 "expected 3" "$CLI" synth motion --poses "0,0;1,1,3;2,2,4" --free-deg 30,60,-10,25
rc_is 2 "exactly three" "$CLI" synth motion --poses "0,0,1;1,1,3" --free-deg 30,60,-10,25
rc_is 2 "four angles" "$CLI" synth motion --poses "$POSES" --free-deg 30,60,-10
# Output = input + 30 deg: cos(th2 - th4) is constant, K1 = K2 = 0 exactly (the solve gives
# ~1e-15 noise); before: exit 0 with links of 1e15. No finite four-bar: exit 2, nothing written.
rc_is 2 "both are zero to within rounding" "$CLI" synth function \
    --input-deg 10,20,30 --output-deg 40,50,60 --out degen
check "degenerate: says why" grep -q "no four-bar with finite links generates these pairs (the Norton output is the input plus a constant 30 deg" err.txt
check "degenerate: no files" test ! -e degen
rc_is 2 "zero to within rounding" "$CLI" synth function --input-deg 10,20,30,45,60 \
    --output-deg 40,50,60,75,90 --no-figures
# --ground is range-checked (before: 1e150 gave "b^2 = -nan <= 0"); inside the range the
# design scales with it: E2 at ground 6e90 is E2 times 1e90.
rc_is 2 "^leapflap synth function: error: --ground: ground length = 1e+150: must lie in \[1e-100, 1e+100\]" \
    "$CLI" synth function --input-deg 10,20,30 --output-deg 40,50,60 --ground 1e150 --no-figures
rc_is 2 "--ground: ground length = 1e-150: must lie in" "$CLI" synth function --input-deg 20,45,70 \
    --output-deg 121.6967,112.4337,109.4723 --ground 1e-150 --no-figures
rc_is 0 "" "$CLI" synth function --input-deg 20,45,70 --output-deg 121.6967,112.4337,109.4723 \
    --ground 6e90 --json --no-figures --quiet
cp out.txt e2big.json
check "E2 at 6e90: no null" bash -c '! grep -q null e2big.json'
jq_ok e2big.json \
    'abs(j["crank"] / 1e90 - 2) < 1e-4 and abs(j["coupler"] / 1e90 - 7) < 1e-3 and abs(j["rocker"] / 1e90 - 9) < 1e-3' \
    'j["branch"] == "open" and j["max_error_deg"] < 1e-9 and j["barker_code"] == "GCRR"'
# motion: pose and pivot coordinates are range-checked too
rc_is 2 "--poses: coordinate 1e+200: must be finite with magnitude at most 1e+100" "$CLI" synth \
    motion --poses "1e200,0,210;-1.236,2.138,147.5;-2.5,2.931,110.2" --free-deg 30,60,-10,25
rc_is 2 "--fixed-pivots: coordinate -1e+101" "$CLI" synth motion --poses "$POSES" \
    --fixed-pivots "0,0;-1e101,0" --no-figures
rc_is 2 "unknown subcommand" "$CLI" synth path
rc_is 0 "" "$CLI" synth --help

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

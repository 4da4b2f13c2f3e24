#!/usr/bin/env bash
# CLI test of `leapflap linkage`: JSON keys and values against spec/linkage.md
# (E1 = Norton Example 4-1, the paper's two legs of §3.1), the CSV, the
# figure, configuration input, and exit code 2 on bad input.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"

# The paper's graphical leg: non-Grashof by +0.20 mm, RRR3, toggles at +-2.497 deg.
rc_is 0 "" "$CLI" linkage --ground 35 --crank 30.10 --coupler 53.11 --rocker 48.01 --json \
    --out g --quiet
cp out.txt g.json
jq_ok g.json \
    'all(k in j for k in ["ground","crank","coupler","rocker","grashof","grashof_margin","barker_type","barker_code"])' \
    'j["grashof"] is False and j["barker_type"] == 7 and j["barker_code"] == "RRR3"' \
    'abs(j["grashof_margin"] - 0.20) < 1e-9 and j["crank"] == 30.10' \
    'len(j["range"]["intervals_deg"]) == 1 and abs(j["range"]["intervals_deg"][0][0] - 2.497) < 5e-4 and abs(j["range"]["intervals_deg"][0][1] - 357.503) < 5e-4'
check "graphical csv" test -s g/linkage.csv
check "csv header" grep -q '^branch,theta2_deg,theta3_deg,theta4_deg,h3,h4,dh3_per_rad,dh4_per_rad,mu_deg,coupler_x,coupler_y$' g/linkage.csv
check "csv no nan" bash -c '! grep -qi nan g/linkage.csv'
check "figure" test -s g/linkage.svg
# a pose that cannot be assembled (graphical set at crank 0 deg) is an input error
rc_is 2 "cannot be assembled" "$CLI" linkage --ground 35 --crank 30.10 --coupler 53.11 \
    --rocker 48.01 --input-deg 0 --no-figures

# The analytical leg: Grashof by 0.01 mm, GCRR; transmission angle 0.355 deg at crank 0.
rc_is 0 "" "$CLI" linkage --ground 35 --crank 30.08 --coupler 53.06 --rocker 48.15 \
    --input-deg 0 --json --no-figures --quiet
cp out.txt a.json
jq_ok a.json \
    'j["grashof"] is True and j["barker_type"] == 2 and j["barker_code"] == "GCRR" and abs(j["grashof_margin"] + 0.01) < 1e-9' \
    'all(k in j[b] for b in ("open","crossed") for k in ("theta3_rad","theta4_rad"))' \
    'abs(j["open"]["mu_deg"] - 0.355) < 5e-4' \
    'j["range"]["full_rotation"] is True and j["rotates"]["crank"] is True'

# Norton Example 4-1: open 88.84/117.29 deg, crossed -115.21/-143.66 deg.
rc_is 0 "" "$CLI" linkage --ground 6 --crank 2 --coupler 7 --rocker 9 --input-deg 30 --json \
    --out e1 --quiet
cp out.txt e1.json
jq_ok e1.json \
    'abs(math.degrees(j["open"]["theta3_rad"]) - 88.84) < 0.01 and abs(math.degrees(j["open"]["theta4_rad"]) - 117.29) < 0.01' \
    'abs(math.degrees(j["crossed"]["theta3_rad"]) + 115.21) < 0.01 and abs(math.degrees(j["crossed"]["theta4_rad"]) + 143.66) < 0.01' \
    'abs(j["open"]["h4"] + 0.399173) < 1e-6'
check "E1 figure" test -s e1/linkage.svg

# The CSV's rate columns are the derivatives of its angle columns (E1, crank-rocker,
# open branch, 0.25 deg steps): central differences of theta3/theta4 and of h3/h4.
rc_is 0 "" "$CLI" linkage --ground 6 --crank 2 --coupler 7 --rocker 9 --steps 1441 \
    --no-figures --out e1csv --quiet
check "CSV rates = derivatives of CSV angles" python3 - e1csv/linkage.csv <<'PY'
import csv, math, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["branch"] == "open"]
assert len(rows) > 1000, len(rows)
worst = 0.0
for i in range(1, len(rows) - 1):
    a, b, c = rows[i - 1], rows[i], rows[i + 1]
    dt = math.radians(float(c["theta2_deg"]) - float(a["theta2_deg"]))
    for k in ("3", "4"):
        dth = math.remainder(math.radians(float(c["theta%s_deg" % k]) - float(a["theta%s_deg" % k])), 2 * math.pi)
        worst = max(worst, abs(dth / dt - float(b["h" + k])) / (1 + abs(float(b["h" + k]))))
        dh = (float(c["h" + k]) - float(a["h" + k])) / dt
        worst = max(worst, abs(dh - float(b["dh%s_per_rad" % k])) / (1 + abs(float(b["dh%s_per_rad" % k]))))
assert worst < 1e-4, worst
PY

# Lengths from the configuration: [leg] in metres, _mm spellings accepted.
rc_is 0 "" "$CLI" linkage --set leg.crank_mm=30.10 --set leg.coupler_mm=53.11 \
    --set leg.rocker_mm=48.01 --json --no-figures --quiet --out cfg
cp out.txt c.json
jq_ok c.json \
    'abs(j["crank"] - 0.0301) < 1e-15 and abs(j["grashof_margin"] - 0.0002) < 1e-12 and j["barker_code"] == "RRR3"'

# Default leg masses: 8 x 6 mm carbon tubes (1550 kg/m^3) over the link lengths + 4 x 1.3 g joints.
rc_is 0 "" "$CLI" linkage --json --no-figures --quiet --out cfg
cp out.txt mass.json
jq_ok mass.json \
    'abs(j["masses"]["total_kg"] - (1550*math.pi*(0.008**2-0.006**2)/4*(0.035+0.03008+0.05306+0.04815) + 4*0.0013)) < 1e-12' \
    'abs(j["masses"]["coupler"]["com_m"] - 0.05306/2) < 1e-12'

# Bad input: exit code 2 with a message naming the problem.
rc_is 2 "crank length = 0" "$CLI" linkage --ground 6 --crank 0 --coupler 7 --rocker 9 --no-figures
# --rtol is [leg] grashof_rtol and has its range
rc_is 2 "\-\-rtol: \[leg\] grashof_rtol = 0.05: out of range (allowed: \[0, 0.01\]" "$CLI" linkage \
    --ground 35 --crank 30.08 --coupler 53.06 --rocker 48.15 --rtol 0.05 --no-figures
rc_is 2 "crank length = -2" "$CLI" linkage --ground 6 --crank -2 --coupler 7 --rocker 9 --no-figures
rc_is 2 "rocker is missing" "$CLI" linkage --ground 6 --crank 2 --coupler 7 --no-figures
rc_is 2 "" "$CLI" linkage --ground 6 --crank x --coupler 7 --rocker 9 --no-figures
rc_is 2 "unknown option" "$CLI" linkage --bogus
rc_is 2 "" "$CLI" linkage --set leg.crank_m=-1 --no-figures
# A chain that cannot be assembled at any crank angle (rocker longer than the other three
# together) is an input error, with or without --input-deg, and nothing is written.
rc_is 2 "cannot be assembled at any crank angle: its longest link, the rocker (10), is longer than the other three together (3); nothing written (no linkage.csv, no linkage.svg)" \
    "$CLI" linkage --ground 1 --crank 1 --coupler 1 --rocker 10 --out noasm
check "unassemblable: no files" test ! -e noasm
rc_is 2 "cannot be assembled at any crank angle" "$CLI" linkage --ground 1 --crank 1 --coupler 1 \
    --rocker 10 --input-deg 30 --json --out noasm
check "unassemblable: no JSON on stdout" test ! -s out.txt
# A flat chain (ground = the other three together) assembles at crank 0 deg only, locked:
# no range to tabulate (exit 2, nothing written), but its pose there is an answer.
rc_is 2 "is flat: its longest link, the ground (3), equals the other three together, so it assembles only at crank angle 0 deg" \
    "$CLI" linkage --ground 3 --crank 1 --coupler 1 --rocker 1 --out flat
check "flat: no files" test ! -e flat
rc_is 0 "" "$CLI" linkage --ground 3 --crank 1 --coupler 1 --rocker 1 --input-deg 0 --json \
    --no-figures --quiet
cp out.txt flat.json
jq_ok flat.json 'j["open"]["at_toggle"] is True and j["range"]["intervals_deg"] == [[0, 0]]'

# Lengths outside [1e-100, 1e100] are an input error naming the option and the range
# (before: 1e200 gave null angles, 1e308 a NaN margin and an empty CSV, exit 0); so is a
# chain whose longest link is more than 1e12 times its shortest.
rc_is 2 "^leapflap linkage: error: --ground: ground length = 1e+200: must lie in \[1e-100, 1e+100\]" \
    "$CLI" linkage --ground 1e200 --crank 1e200 --coupler 1e200 --rocker 1e200 --input-deg 30 --json
rc_is 2 "--rocker: rocker length = 1e+308: must lie in" "$CLI" linkage --ground 1e99 --crank 1e99 \
    --coupler 1e99 --rocker 1e308 --out big
check "out of range: no files" test ! -e big
rc_is 2 "--crank: crank length = 1e-200: must lie in \[1e-100, 1e+100\]" "$CLI" linkage \
    --ground 1 --crank 1e-200 --coupler 1 --rocker 1 --no-figures
rc_is 2 "1e+13 times the shortest" "$CLI" linkage --ground 1 --crank 1e-13 --coupler 1 --rocker 1 \
    --no-figures
# Inside the range the answer does not depend on the unit: the rhombus at 1e-90, 1 and 1e90
# turns fully (change points at 0 and 180 deg) and at crank 30 deg is far from a toggle;
# E1 at 1e90 gives the E1 angles and a full CSV without NaN.
for L in 1e-90 1 1e90; do
    rc_is 0 "" "$CLI" linkage --ground $L --crank $L --coupler $L --rocker $L --input-deg 30 \
        --json --no-figures --quiet
    cp out.txt rh$L.json
    check "rhombus $L: no null" bash -c "! grep -q null rh$L.json"
    jq_ok rh$L.json \
        'j["barker_code"] == "S3X" and j["range"]["full_rotation"] is True and j["range"]["toggles_deg"] == [0, 180]' \
        'j["open"]["at_toggle"] is False and abs(j["open"]["mu_deg"] - 30) < 1e-9 and abs(j["open"]["theta4_deg"] - 30) < 1e-9' \
        "abs(j['open']['B'][0] / $L - (math.cos(math.radians(30)) + 1)) < 1e-12"
done
rc_is 0 "" "$CLI" linkage --ground 6e90 --crank 2e90 --coupler 7e90 --rocker 9e90 --input-deg 30 \
    --json --out e1big --quiet
cp out.txt e1big.json
jq_ok e1big.json \
    'abs(j["open"]["theta3_deg"] - 88.84) < 0.01 and abs(j["open"]["theta4_deg"] - 117.29) < 0.01 and abs(j["open"]["h4"] + 0.399173) < 1e-6' \
    'abs(j["grashof_margin"] / 1e90 + 2) < 1e-9'
rc_is 0 "" "$CLI" linkage --ground 6e90 --crank 2e90 --coupler 7e90 --rocker 9e90 --out e1big \
    --no-figures --quiet
check "E1 at 1e90: full CSV (header + 2 x 361 rows), no NaN" bash -c \
    "[ \$(wc -l < e1big/linkage.csv) -eq 723 ] && ! grep -qi 'nan\|inf' e1big/linkage.csv"

rc_is 0 "" "$CLI" linkage --help
check "help lists units" grep -q 'deg' out.txt

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

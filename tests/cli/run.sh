#!/usr/bin/env bash
# CLI test of the main job `leapflap run --config examples/paper.ini`: it
# finishes, every paper case has its row with the paper's value beside ours
# and a reason where they differ, the files are written without NaN, and the
# outcomes are the model's: no lift-off from flapping alone, lift-off speeds as
# sized, the ballistic leap's numbers those of the leap stage. Then the cases
# run away from the paper's: the progress lines name the values flown, the
# paper column keeps the paper's values and the verdict says the inputs
# differ; results not obtained (no lift-off, a flight shorter than a flap
# cycle) are null in the JSON, "n/a" in the CSV and words in the note, never 0.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/paper.ini

"$CLI" run --help >help.txt 2>&1 && grep -q "m/s" help.txt && grep -q "Hz" help.txt && ok ||
    bad "run --help"
"$CLI" run --config "$INI" --out out --json >run.json 2>run.err
rc=$?
[ $rc -eq 0 ] && ok || bad "run exit $rc: $(tail -c 400 run.err)"
grep -q "paper" run.err && ok || bad "no table on stderr"
python3 - run.json out <<'PY' && ok || bad "run.json content"
import json, math, os, sys
j = json.load(open(sys.argv[1]))
out = sys.argv[2]
assert j["command"] == "run" and j["failures"] == 0
ids = [c["id"] for c in j["cases"]]
assert ids == ["ballistic", "no_leap", "case1", "case1b", "case2"], ids
assert all(c["ran"] for c in j["cases"])
rows = j["comparison"]
by = {}
for r in rows:
    by.setdefault(r["case"], []).append(r)
    assert r["verdict"] in ("reproduced", "differs")
    assert r["ours"] is not None or r.get("ours_text")       # a number or words, never NaN
    if r["verdict"] == "differs":
        assert len(r["note"]) > 40, r                        # where we differ, why
assert {"ballistic", "no_leap", "case1", "case1b", "case2"} <= set(by)
paper = {(r["case"], r["quantity"].split(" after")[0]): r["paper"] for r in rows}
assert paper[("case1", "flight speed")] == 7.8 and paper[("case1", "climb rate")] == 4.8
assert paper[("case2", "flight speed")] == 8.2 and paper[("case2", "climb rate")] == 4.5
assert paper[("ballistic", "peak launch velocity")] == 12.2
assert paper[("ballistic", "apex height")] == 0.86
nl = [c for c in j["cases"] if c["id"] == "no_leap"][0]
assert nl["lift_off_at_any_frequency"] is False and nl["frequencies"] == 18
for c in j["cases"]:
    if c["id"].startswith("case"):
        assert abs(c["leap"]["liftoff_speed_m_s"] - c["requested_liftoff_m_s"]) < 0.01
        assert "t = " in c["reason"]
        assert c["steady"]["reached"] in (True, False)
        assert "other_liftoff_rotation" in c
for f in j["files"]:
    assert os.path.getsize(os.path.join(out, f)) > 0, f
for f in os.listdir(out):
    if f.endswith(".csv") or f.endswith(".json"):
        txt = open(os.path.join(out, f)).read().lower()
        assert "nan" not in txt.replace("nanosec", ""), f
PY
for f in run_case1_displacement.svg run_case2_displacement.svg run_case2_handover.svg \
    run_no_leap.svg run_summary.csv run_summary.json; do
    [ -s "out/$f" ] && ok || bad "missing out/$f"
done
# the summary file is the JSON printed on stdout
cmp -s run.json out/run_summary.json && ok || bad "run_summary.json differs from stdout"
# the default cases are the paper's: their progress lines and titles say so
grep -q "case case1: 8.8 m/s leap, 1 Hz, theta_a 4.5 deg (paper 6.2, Fig. 13 text)" run.err &&
    ok || bad "case1 progress line: $(grep 'case case1:' run.err)"
jq_ok run.json "all(c['inputs_are_papers'] for c in j['cases'] if c['id'].startswith('case'))" \
    "[c['paper_inputs']['liftoff_m_s'] for c in j['cases'] if 'paper_inputs' in c] == [8.8, 10, 9.2]" \
    "'inputs differ' not in [c['title'] for c in j['cases']]"

# cases run away from the paper's inputs: the progress line shows what is flown,
# the paper column the paper's value, the verdict that the case is not the paper's
"$CLI" run --config "$INI" --set run.case1_liftoff_m_s=100 --set run.case2_liftoff_m_s=9.5 \
    --set run.case2_hz=7 --no-figures --out moved --json >moved.json 2>moved.err
[ $? -eq 0 ] && ok || bad "run with moved cases: $(tail -c 300 moved.err)"
grep -q "case case2: 9.5 m/s leap, 7 Hz" moved.err && ok ||
    bad "case2 progress line: $(grep 'case case2:' moved.err)"
grep -q "case case1: 100 m/s leap, 1 Hz" moved.err && ok ||
    bad "case1 progress line: $(grep 'case case1:' moved.err)"
grep -q "case case1b: 10 m/s leap, 1 Hz, theta_a 4.5 deg (Fig. 13 caption" moved.err && ok ||
    bad "case1b progress line: $(grep 'case case1b:' moved.err)"
grep -q "9.2 m/s leap, 5 Hz" moved.err && grep -q "inputs differ from the paper's" moved.err &&
    ok || bad "the moved case's progress line does not name the paper's case"
jq_ok moved.json "j['failures'] == 0" \
    "{r['case']: r for r in j['comparison'] if r['quantity'].startswith('lift-off')}['case1']['paper'] == 8.8" \
    "abs({r['case']: r for r in j['comparison'] if r['quantity'].startswith('lift-off')}['case1']['ours'] - 100) < 0.1" \
    "{r['case']: r for r in j['comparison'] if r['quantity'].startswith('lift-off')}['case2']['paper'] == 9.2" \
    "[r['paper'] for r in j['comparison'] if r['case'] == 'case2'][:2] == [8.2, 4.5]" \
    "all(r['verdict'] == 'inputs differ' for r in j['comparison'] if r['case'] in ('case1', 'case2'))" \
    "all('Inputs differ from the paper' in r['note'] for r in j['comparison'] if r['case'] in ('case1', 'case2'))" \
    "'frequency 7 Hz (the paper' in [r for r in j['comparison'] if r['case'] == 'case2'][0]['note']" \
    "all(r['verdict'] != 'inputs differ' for r in j['comparison'] if r['case'] == 'case1b')" \
    "[c['inputs_are_papers'] for c in j['cases'] if 'inputs_are_papers' in c] == [False, True, False]" \
    "[c for c in j['cases'] if c['id'] == 'case2'][0]['title'].startswith('9.5 m/s leap, 7 Hz')"
grep -q '^case1,"lift-off speed, 1 Hz case",m/s,8.8,99.9[0-9]*,inputs differ,' moved/run_summary.csv &&
    ok || bad "run_summary.csv case1 lift-off row: $(grep '^case1,"lift-off' moved/run_summary.csv)"

# no lift-off (a 100 kg body): the ballistic results are null / n/a / words, never 0;
# the leap that never lifts off is a failure (exit 1, as `leap` says), with the JSON
"$CLI" run --config "$INI" --set body.mass_kg=100 --no-figures --out heavy --json \
    >heavy.json 2>heavy.err
[ $? -eq 1 ] && grep -q "ballistic case: no lift-off" heavy.err && ok ||
    bad "run with a 100 kg body: $(tail -c 300 heavy.err)"
jq_ok heavy.json "j['cases'][0]['id'] == 'ballistic' and j['cases'][0]['lifted_off'] is False" \
    "all(j['cases'][0][k] is None for k in ('liftoff_speed_m_s', 'liftoff_angle_deg', 'peak_speed_m_s', 'stance_time_s', 'apex_height_m', 'peak_kinetic_J', 'range_m'))" \
    "len([r for r in j['comparison'] if r['case'] == 'ballistic']) == 5" \
    "all(r['ours'] is None and r['ours_text'] == 'n/a: no lift-off' for r in j['comparison'] if r['case'] == 'ballistic')" \
    "all('no lift-off' in r['note'] and r['paper'] is not None for r in j['comparison'] if r['case'] == 'ballistic')" \
    "not any(__import__('re').search(r'(?<![0-9.])0\.00 m/s', r['note']) for r in j['comparison'] if r['case'] == 'ballistic')"
cmp -s heavy.json heavy/run_summary.json && ok || bad "heavy: run_summary.json differs from stdout"

# a flight shorter than a flap cycle (0.5 s at 1 Hz): no cycle means, said in words
"$CLI" run --config "$INI" --set run.t_end_s=0.5 --no-figures --out short --json \
    >short.json 2>short.err
[ $? -eq 0 ] && ok || bad "run with t_end_s 0.5: $(tail -c 300 short.err)"
jq_ok short.json \
    "all(r['ours'] is None and r['ours_text'] == 'n/a: no complete flap cycle in 0.5 s' for r in j['comparison'] if r['case'] in ('case1', 'case1b') and not r['quantity'].startswith('lift-off'))" \
    "all(r['verdict'] == 'not computed' for r in j['comparison'] if r['case'] in ('case1', 'case1b') and not r['quantity'].startswith('lift-off'))" \
    "all(c['last_cycle_speed_m_s'] is None and c['last_cycle_climb_m_s'] is None and c['handover']['max_carry_fraction'] is None for c in j['cases'] if c['id'] in ('case1', 'case1b'))" \
    "all('no complete flap cycle in 0.5 s' in c['reason'] and 'airspeed is' not in c['reason'] for c in j['cases'] if c['id'] in ('case1', 'case1b'))" \
    "not any(__import__('re').search(r'(?<![0-9.])0\.00 m/s|at most 0 %', r['note']) for r in j['comparison'])" \
    "[c for c in j['cases'] if c['id'] == 'case2'][0]['last_cycle_speed_m_s'] > 0"
# the files of both: valid JSON, CSV of 7 columns throughout, no NaN, no fake 0
python3 - heavy short <<'PY' && ok || bad "run_summary.csv / reproduction of the degenerate runs"
import csv, json, os, sys
for out in sys.argv[1:]:
    json.load(open(os.path.join(out, "run_summary.json")))
    rows = list(csv.reader(open(os.path.join(out, "run_summary.csv"))))
    assert rows[0] == ["case", "quantity", "unit", "paper", "ours", "verdict", "note"], rows[0]
    assert all(len(r) == 7 for r in rows), out
    for r in rows[1:]:
        if out == "heavy" and r[0] == "ballistic" or out == "short" and r[0] in (
                "case1", "case1b") and not r[1].startswith("lift-off"):
            assert r[4].startswith("n/a"), r
            assert r[4] != "0", r
    for f in os.listdir(out):
        if f.endswith(".csv") or f.endswith(".json"):
            txt = open(os.path.join(out, f)).read().lower()
            assert "nan" not in txt.replace("nanosec", ""), (out, f)
# the reproduction table of the short run says it in words too
md = open("short/reproduction.md").read()
for line in md.splitlines():
    if "after an 8.8 m/s leap" in line or "after a 10 m/s leap" in line:
        assert "| 0 m/s |" not in line and "airspeed is 0.00 m/s" not in line, line
PY

# bad input
"$CLI" run --bogus >/dev/null 2>err.txt
[ $? -eq 2 ] && grep -q "unknown option" err.txt && ok || bad "run --bogus"
"$CLI" run --config "$INI" --set run.no_leap_min_hz=20 --out bad >/dev/null 2>err.txt
[ $? -eq 2 ] && grep -q "no_leap_min_hz" err.txt && ok || bad "run with min > max frequency"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

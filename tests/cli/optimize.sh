#!/usr/bin/env bash
# leapflap optimize end to end, on the leap of the default vehicle (cheap: the
# flight after it tumbles within 0.05 s):
# - maximise the lift-off speed over the spring stiffness with a cap on the peak
#   leg force, checked against a sweep of the same key (the constrained optimum
#   lies between the last grid value that meets the cap and the first that does
#   not, and beats every grid value that meets it); best.ini reproduces the
#   optimum through `leapflap fly`;
# - a multistart gives the same result on 1 and 2 threads;
# - a run killed with kill -9 and run again replays the journal and ends with the
#   same result and the same set of journal records; a line cut by the kill is
#   dropped;
# - an infeasible problem names the constraint never met; failed evaluations are
#   recorded with their reason;
# - bad input (unknown metric or key, bad bounds or expressions) exits 2 with the
#   valid names.
# Usage: optimize.sh CLI SOURCE_DIR WORK_DIR
. "$(dirname "$0")/testlib.bash" "$@"

k=spring.stiffness_Nm_per_radian
prob=(--free "$k=1.6:3.5" --maximize leap.liftoff_speed_m_s --require 'leap.peak_leg_force_N<=200')

# ---- help ---------------------------------------------------------------------------
rc_is 0 "" "$CLI" optimize --help
check "help names --free" grep -q -- "--free KEY=LO:HI" out.txt
check "help names the journal" grep -q "journal.jsonl" out.txt
"$CLI" --help | grep -q "optimize" && ok || bad "leapflap --help lists optimize"

# ---- a real metric against a sweep of the same key --------------------------------------
rc_is 0 "best leap.liftoff_speed_m_s" "$CLI" optimize "${prob[@]}" --out o1 --json
cp out.txt o1.json
"$CLI" sweep --stage full --vary "$k=1.6:3.5:39" --out sw --quiet --no-figures
check "sweep ran" test -f sw/sweep.csv
python3 - o1.json sw/sweep.csv <<'EOF' && ok || bad "optimum against the sweep"
import csv, json, sys
j = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
key = "spring.stiffness_Nm_per_radian"
feas = [r for r in rows if float(r["peak_leg_force_N"]) <= 200]
infe = [r for r in rows if float(r["peak_leg_force_N"]) > 200]
best = max(float(r["liftoff_speed_m_s"]) for r in feas)
kf = max(float(r[key]) for r in feas)   # last stiffness meeting the cap (force rises with k)
ki = min(float(r[key]) for r in infe)
x = j["free"][key]["value"]
v = j["objective"]["value"]
print("optimum k = %.9f (grid: %.3f feasible, %.3f not), speed %.9f (grid best %.9f), %d evaluations"
      % (x, kf, ki, v, best, j["evaluations"]), file=sys.stderr)
assert j["feasible"] and j["evaluated_command"] == "fly" and j["algorithm"] == "cobyla"
assert kf < x < ki, (kf, x, ki)
assert v >= best, (v, best)
assert j["evaluations"] <= 100 and j["failed"] == 0 and j["replayed"] == 0
assert j["objective"]["baseline"] == float(rows[0]["liftoff_speed_m_s"])  # start 1: the configured k
assert j["files"] == ["journal.jsonl", "best.ini", "convergence.svg"]
EOF
check "figure" grep -q "<svg" o1/convergence.svg
# best.ini is a configuration fly accepts, and reproduces the optimum bit for bit
"$CLI" fly --config o1/best.ini --json --quiet --no-figures --out fly1 >fly1.json
jq_ok fly1.json \
    "abs(j['leap']['liftoff_speed_m_s'] - json.load(open('o1.json'))['objective']['value']) == 0" \
    "j['leap']['peak_leg_force_N'] <= 200 * (1 + 1e-6)"
# one journal line per evaluation after the header, each with x, status, f, c, feasible, note
jq_ok o1.json "len(open('o1/journal.jsonl').read().splitlines()) == j['evaluations'] + 1"
python3 - o1/journal.jsonl <<'EOF' && ok || bad "journal records"
import json, sys
lines = open(sys.argv[1]).read().splitlines()
h = json.loads(lines[0])
assert h["journal"] == "leapflap optimize journal" and len(h["problem"]) == 16
for l in lines[1:]:
    r = json.loads(l)
    assert set(r) >= {"start", "eval", "x", "status", "f", "objective", "c", "feasible", "note"}
    assert r["status"] == "ok" and r["objective"] == -r["f"] and len(r["x"]) == 1
EOF

# ---- the same result on 1 and 2 threads (a multistart) ------------------------------------
two=(--free "$k=1.6:3.5" --free spring.windup_deg=120:170 --maximize max_height_m
    --require 'leap.peak_leg_force_N<=200' --algorithm bobyqa --starts 3 --max-evals 60 --quiet)
rc_is 0 "" "$CLI" optimize "${two[@]}" --threads 1 --out m1 --json
cp out.txt m1.json
rc_is 0 "" "$CLI" optimize "${two[@]}" --threads 2 --out m2 --json
cp out.txt m2.json
check "threads: same result" cmp -s m1.json m2.json
check "threads: same journal records" cmp -s <(tail -n +2 m1/journal.jsonl | sort) \
    <(tail -n +2 m2/journal.jsonl | sort)
jq_ok m1.json "len(j['starts']) == 3" "j['feasible']" \
    "all(s['evaluations'] <= 60 + 5 for s in j['starts'])"

# ---- kill -9 and resume ---------------------------------------------------------------------
long=(--free "$k=1.6:3.5" --free spring.windup_deg=120:170 --maximize max_height_m
    --require 'leap.peak_leg_force_N<=200' --algorithm isres --max-evals 200 --seed 5 --quiet)
rc_is 0 "" "$CLI" optimize "${long[@]}" --out ref --json
cp out.txt ref.json
"$CLI" optimize "${long[@]}" --out killed --json >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1500); do
    n=$( (wc -l <killed/journal.jsonl) 2>/dev/null || echo 0)
    [ "$n" -ge 40 ] && break
    sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
n=$(($(wc -l <killed/journal.jsonl) - 1))
if [ "$n" -ge 20 ] && [ "$n" -lt 200 ]; then ok; else bad "killed mid-run: $n records"; fi
printf '{"start":0,"eval":99999,"x":[1.7' >>killed/journal.jsonl # a line cut by the kill
rc_is 0 "" "$CLI" optimize "${long[@]}" --out killed --json
cp out.txt resumed.json
python3 - ref.json resumed.json "$n" <<'EOF' && ok || bad "resumed result"
import json, sys
a, b, n = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), int(sys.argv[3])
print("killed after %d of %d evaluations; resumed: %d replayed" % (n, a["evaluations"], b["replayed"]),
      file=sys.stderr)
assert b["replayed"] >= n and a["replayed"] == 0
for d in (a, b):
    d.pop("replayed")
assert a == b
EOF
check "resume: the same journal records" cmp -s <(tail -n +2 ref/journal.jsonl | sort) \
    <(tail -n +2 killed/journal.jsonl | sort)
# a finished run again: every evaluation replayed, nothing appended
before=$(wc -l <killed/journal.jsonl)
rc_is 0 "" "$CLI" optimize "${long[@]}" --out killed --json
jq_ok out.txt "j['replayed'] == j['evaluations'] == 200"
check "nothing appended" [ "$(wc -l <killed/journal.jsonl)" -eq "$before" ]
# another problem in the same --out is refused
rc_is 2 "belongs to another problem" "$CLI" optimize --free "$k=1.6:3.5" \
    --minimize max_height_m --out killed

# ---- infeasible, failed evaluations -----------------------------------------------------------
rc_is 1 "never met: leap.peak_leg_force_N <= 50" "$CLI" optimize --free "$k=1.6:3.5" \
    --maximize max_height_m --require 'leap.peak_leg_force_N<=50' --max-evals 30 --out inf
check "infeasible: no best.ini" test ! -e inf/best.ini
rc_is 1 "never met: steady.reached == true" "$CLI" optimize --free "$k=1.6:3.5" \
    --maximize max_height_m --require steady.reached --max-evals 20 --out inf2 --json
jq_ok out.txt "not j['feasible']" "j['constraints'][0]['never_met']"
rc_is 1 "steady.climb_rate_m_s is null in this run (diverged" "$CLI" optimize \
    --free "$k=1.6:3.5" --maximize steady.climb_rate_m_s --max-evals 10 --out nul
rc_is 1 "every one of the 3 evaluations failed" "$CLI" optimize --free "$k=1.6:3.5" \
    --maximize steady.climb_rate_m_s --max-evals 10 --max-failures 3 --out nul3 --json
jq_ok out.txt "j['evaluations'] == 3" "j['starts'][0]['stop'] == 'FORCED_STOP'"
python3 - nul/journal.jsonl <<'EOF' && ok || bad "failed evaluations in the journal"
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1]).read().splitlines()[1:]]
assert recs and all(r["status"] == "model" and not r["feasible"] and "f" not in r for r in recs)
assert all("steady.climb_rate_m_s is null" in r["reason"] for r in recs)
EOF

# ---- bad input: exit 2, clear messages -----------------------------------------------------------
rc_is 2 "unknown metric" "$CLI" optimize --free "$k=1.6:3.5" --maximize leap.speed --out bad
check "metric list" grep -q "leap.liftoff_speed_m_s" err.txt
check "metric list: numbers" grep -q "max_height_m" err.txt
rc_is 2 "a boolean is not an objective" "$CLI" optimize --free "$k=1.6:3.5" \
    --maximize steady.reached --out bad
rc_is 2 "unknown metric 'leap.nope'" "$CLI" optimize "${prob[@]}" --require 'leap.nope>=1' \
    --out bad
check "metric list with booleans" grep -q "steady.reached" err.txt
# the actuators' histories are metrics when [control] is on (constraints on actuator limits),
# and unknown names when it is off
rc_is 2 "unknown metric 'control.elevator_max_deg'" "$CLI" optimize "${prob[@]}" \
    --require 'control.elevator_max_deg<=19' --out bad
rc_is 0 "best steady.time_s" "$CLI" optimize --config "$SRC/examples/flies.ini" \
    --free control.capture_pitch_rad=0.15:0.25 --minimize steady.time_s --require steady.reached \
    --require 'control.elevator_max_deg<=19' --require 'control.time_at_limit_s.elevator_travel<=0' \
    --max-evals 3 --out ctl --json
cp out.txt ctl.json
jq_ok ctl.json "j['feasible']" "j['evaluations'] == 3"
rc_is 2 "--free spring.stifness: unknown key" "$CLI" optimize --free spring.stifness=1:2 \
    --maximize max_height_m --out bad
check "key list" grep -q "stiffness_Nm_per_radian" err.txt
rc_is 2 "there is no section \[sprung\]" "$CLI" optimize --free sprung.stiffness=1:2 \
    --maximize max_height_m --out bad
check "section list" grep -q " spring" err.txt
rc_is 2 "LO 3.5 must be less than HI 1.6" "$CLI" optimize --free "$k=3.5:1.6" \
    --maximize max_height_m --out bad
rc_is 2 "expected SECTION.KEY=LO:HI" "$CLI" optimize --free "$k=1.6:3.5:4" \
    --maximize max_height_m --out bad
rc_is 2 "expected SECTION.KEY=LO:HI" "$CLI" optimize --free "$k=2" --maximize max_height_m \
    --out bad
rc_is 2 "stiffness_Nm_per_radian" "$CLI" optimize --free "$k=-1:2" --maximize max_height_m \
    --out bad
check "range named" grep -q "(0, 10000\]" err.txt
rc_is 2 "is not a number" "$CLI" optimize --free "$k=1.6:abc" --maximize max_height_m --out bad
rc_is 2 "whole-number key" "$CLI" optimize --free wing.strips=4:20 --maximize max_height_m \
    --out bad
rc_is 2 "the value 'abc'" "$CLI" optimize "${prob[@]}" --require 'leap.peak_leg_force_N<=abc' \
    --out bad
rc_is 2 "steady.reached is a boolean" "$CLI" optimize "${prob[@]}" --require 'steady.reached<=3' \
    --out bad
rc_is 2 "is a number: compare it" "$CLI" optimize "${prob[@]}" --require leap.peak_leg_force_N \
    --out bad
rc_is 2 "scale after @" "$CLI" optimize "${prob[@]}" --require 'max_height_m>=0@-1' --out bad
rc_is 2 "unknown algorithm 'nelder'" "$CLI" optimize "${prob[@]}" --algorithm nelder --out bad
rc_is 2 "the evaluated command is fly" "$CLI" optimize "${prob[@]}" --command leap --out bad
rc_is 2 "nothing to optimise" "$CLI" optimize --maximize max_height_m --out bad
rc_is 2 "no objective" "$CLI" optimize --free "$k=1.6:3.5" --out bad
rc_is 2 "not two" "$CLI" optimize --free "$k=1.6:3.5" --maximize max_height_m \
    --minimize range_m --out bad
rc_is 2 "--max-evals 0" "$CLI" optimize "${prob[@]}" --max-evals 0 --out bad
check "bad input writes nothing" test ! -e bad

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

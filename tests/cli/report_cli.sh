#!/usr/bin/env bash
# The report command without a browser (runs under ASan too):
#  - options, help with units, exit codes (2 for bad input, unknown options, a bad --sweep:
#    found before anything is computed, nothing written);
#  - a write that fails part-way (file size limit) leaves no cut-off file or temporary;
#  - --json is one JSON object on stdout and holds the same table as reproduction.csv/.md;
#  - the "paper" column holds the numbers printed in the paper (listed here from its text);
#  - every difference is ours - paper, every verdict follows from its stated criterion;
#  - the leap rows equal what `leapflap leap` computes for the same configuration, the
#    arithmetic rows equal hand arithmetic (1/2 k theta^2, k theta, m g);
#  - the page is self-contained and the same input gives the same bytes.
# usage: report_cli.sh CLI SOURCE_DIR WORK_DIR
set -uo pipefail
cli=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
ini="$src/examples/paper.ini"
pass=0; fail=0
ok()  { echo "ok: $*"; pass=$((pass + 1)); }
bad() { echo "FAIL: $*"; fail=$((fail + 1)); }
expect_rc() { # expected-code description command...
  local want=$1 what=$2; shift 2
  "$@" > "$work/out.txt" 2> "$work/err.txt"; local rc=$?
  if [ "$rc" -eq "$want" ]; then ok "$what (exit $rc)"; else bad "$what: exit $rc, expected $want: $(head -c 300 "$work/err.txt")"; fi
}
short=(--set run.t_end_s=3 --set run.no_leap_count=3 --set run.no_leap_time_s=1)

expect_rc 0 "report --help" "$cli" report --help
if grep -q '\[m/s\]' "$work/out.txt" && grep -q '\[deg\]' "$work/out.txt" && grep -q -- '--sweep' "$work/out.txt"; then
  ok "help names the units and --sweep"; else bad "help lacks units or --sweep"; fi
expect_rc 2 "unknown option" "$cli" report --bogus --out "$work/x"
expect_rc 2 "unknown configuration key" "$cli" report --config "$ini" --set wing.no_such_key=1 --out "$work/x"
# a bad --sweep is found before anything is computed or written: exit 2, a message naming
# the path and what is wrong, no output directory, and an earlier report left as it was
printf 'a,b\n1,2\n' > "$work/notasweep.csv"
printf 'case,wing.frequency_hz,status,mean_lift_N,message\n' > "$work/header_only.csv"
printf 'case,wing.frequency_hz,status,mean_lift_N,message\n0,5,ok,0.1,""\n1,10,ok\n' > "$work/cut.csv"
mkdir -p "$work/unfinished" "$work/plain_dir" "$work/dir_csv/sweep.csv"
: > "$work/unfinished/sweep.manifest"
mkdir -p "$work/old"; echo "earlier page" > "$work/old/index.html"
for s in "$work/none.csv:No such file" "$src/examples/paper.ini:not a leapflap sweep CSV" \
  "$work/notasweep.csv:not a leapflap sweep CSV" "/dev/null:is empty" "$work/header_only.csv:no cases" \
  "$work/cut.csv:line 3 .* has 3 fields" "$work/plain_dir:has no sweep.csv" \
  "$work/unfinished:has not finished" "$work/dir_csv:Is a directory"; do
  path=${s%%:*}; why=${s#*:}
  rm -rf "$work/x"
  expect_rc 2 "--sweep $path" "$cli" report --config "$ini" --sweep "$path" --out "$work/x"
  if grep -q -- "$path" "$work/err.txt" && grep -q -- "$why" "$work/err.txt" && [ "$(grep -c error "$work/err.txt")" -eq 1 ]; then
    ok "--sweep $path: one message naming it ($why)"; else bad "--sweep $path message: $(cat "$work/err.txt")"; fi
  if [ -e "$work/x" ]; then bad "--sweep $path: $work/x written: $(ls -a "$work/x" | tr '\n' ' ')"; else ok "--sweep $path: nothing written"; fi
  # without --quiet, each section announces itself before it is computed
  if grep -q "report section\|wrote" "$work/err.txt"; then
    bad "--sweep $path: the report was computed: $(head -c 300 "$work/err.txt")"; else ok "--sweep $path: nothing computed"; fi
done
expect_rc 2 "a bad --sweep into an earlier report's directory" "$cli" report --config "$ini" --quiet --json \
  --sweep "$work/cut.csv" --out "$work/old"
if [ "$(ls -A "$work/old")" = "index.html" ] && [ "$(cat "$work/old/index.html")" = "earlier page" ]; then
  ok "the earlier report is untouched"; else bad "the earlier report changed: $(ls -A "$work/old")"; fi
if python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j["exit_code"] == 2 and "report" not in j else 1)' "$work/out.txt"; then
  ok "--json of a bad --sweep: exit_code 2, no report object"; else bad "--json of a bad --sweep: $(head -c 300 "$work/out.txt")"; fi

expect_rc 0 "report of examples/paper.ini" "$cli" report --config "$ini" "${short[@]}" --out "$work/r" --json
cp "$work/out.txt" "$work/report.json"
"$cli" leap --config "$ini" --json --no-figures --out "$work/leap" > "$work/leap.json" 2> "$work/leap.err" ||
  bad "leapflap leap failed: $(head -c 300 "$work/leap.err")"

if python3 - "$work/report.json" "$work/r" "$work/leap.json" <<'PY'
import csv, json, math, re, sys
j = json.load(open(sys.argv[1]))            # fails if stdout is not exactly one JSON object
rep = j["report"]
rows = rep["reproduction"]
csvrows = list(csv.DictReader(open(sys.argv[2] + "/reproduction.csv", newline="")))
md = [l for l in open(sys.argv[2] + "/reproduction.md") if l.startswith("| R")]
fails = []
def check(cond, msg):
    if not cond:
        fails.append(msg)
check(len(rows) >= 35, "only %d rows" % len(rows))
check(len(csvrows) == len(rows) == len(md), "json %d, csv %d, md %d rows" % (len(rows), len(csvrows), len(md)))
check(rep["figures"] >= 20 and rep["figures_failed"] == 0, "figures %s failed %s" % (rep["figures"], rep["figures_failed"]))
for r, c in zip(rows, csvrows):
    check(r["id"] == c["id"] and r["verdict"] == c["verdict"] and r["paper"] == c["paper"], "csv row " + r["id"])

# the paper's numbers, from its text (section: words -> value)
paper = [("vehicle mass: body 55 g", 66.0), ("leg mass", 11.0), ("30-gram", 30.0), ("total weight", 0.660),
         ("maximum twist", 2.6), ("preload torque", 4.32), ("elastic energy", 5.832),
         ("10 m/s design lift-off", 1.6), ("peak launch velocity", 12.2), ("leap angle", 45.0),
         ("time to reach the peak", 0.25), ("five milliseconds", 0.005), ("maximum height", 0.86),
         ("peak kinetic energy", 0.81862), ("ground reaction in body weights", 4.0),
         ("weight carried", 0.660), ("lift coefficient at the angle", 0.873), ("aspect ratio", 4.8),
         ("mean chord", 0.0752), ("8 per strip", 192.0), ("flight speed after an 8.8", 7.8),
         ("climb rate after an 8.8", 4.8), ("flight speed after a 10", 7.8), ("climb rate after a 10", 4.8),
         ("steady flight speed after a 9.2", 8.2), ("steady climb rate after a 9.2", 4.5)]
for words, value in paper:
    hit = [r for r in rows if words in r["quantity"]]
    check(len(hit) == 1, "%d rows for %r" % (len(hit), words))
    for r in hit:
        check(r["paper_value"] is not None and abs(r["paper_value"] - value) <= 1e-9 * value,
              "%s: paper value %s, the paper says %s" % (r["id"], r["paper_value"], value))

verdicts = ("reproduced", "differs", "cannot be reproduced", "not computed")
for r in rows:
    check(r["verdict"] in verdicts, r["id"] + " verdict " + r["verdict"])
    check(r["note"].strip() != "" or r["verdict"] == "reproduced", r["id"] + " has no note")
    p, o = r["paper_value"], r["ours_value"]
    if p is not None and o is not None:
        check(abs(r["difference"] - (o - p)) <= 1e-9 * max(1.0, abs(p)), r["id"] + " difference")
        if p != 0:
            check(abs(r["relative_difference"] - (o - p) / abs(p)) <= 1e-9, r["id"] + " relative")
        m = re.match(r"reproduced if within ([0-9.]+) %", r["criterion"])
        if m:
            inside = abs(o - p) <= float(m.group(1)) / 100 * abs(p) + 1e-12
            check((r["verdict"] == "reproduced") == inside, "%s: verdict %s but |rel| %.4g vs %s %%" % (
                r["id"], r["verdict"], abs(o - p) / abs(p), m.group(1)))
    if o is None and r["criterion"].startswith("reproduced if"):
        check(r["verdict"] != "reproduced", r["id"] + " reproduced without a value")

def row(words):
    return [r for r in rows if words in r["quantity"]][0]
# the leap rows against `leapflap leap` on the same configuration
lp = json.load(open(sys.argv[3]))
if lp.get("lifted_off"):
    for words, key, scale in [("peak launch velocity", "liftoff_speed_m_s", 1.0),
                              ("leap angle", "liftoff_angle_deg", 1.0),
                              ("five milliseconds", "stance_time_s", 1.0),
                              ("maximum height", "apex_height_m", 1.0),
                              ("ground reaction in body weights", "peak_grf_bw", 1.0)]:
        o, l = row(words)["ours_value"], lp[key] * scale
        # peak launch velocity is max(stance peak, lift-off) >= the lift-off speed
        if words == "peak launch velocity":
            check(o >= l * (1 - 1e-9), "%s: %s below leap's %s" % (words, o, l))
        else:
            check(o is not None and abs(o - l) <= 1e-6 * max(abs(l), 1e-12), "%s: report %s, leap %s" % (words, o, l))
# hand arithmetic: spring energy and preload from the configured k and twist, weight = m g
k_twist = row("maximum twist")["ours_value"]
e = row("elastic energy")["ours_value"]; t = row("preload torque")["ours_value"]
k = t / k_twist
check(abs(e - 0.5 * k * k_twist ** 2) <= 1e-9 * e, "spring energy %s != 1/2 k theta^2" % e)
mass_g = row("vehicle mass: body 55 g")["ours_value"]
check(abs(row("total weight")["ours_value"] - mass_g * 1e-3 * 9.81) <= 1e-9, "weight != m g")
check(row("8 per strip")["ours_value"] == 2 * 12 * 8, "strip force count")
for f in fails:
    print("FAIL:", f)
print("%d rows checked, %d problems" % (len(rows), len(fails)))
sys.exit(1 if fails else 0)
PY
then ok "table: paper values, arithmetic, verdicts, agreement with leapflap leap"; else bad "table checks"; fi

# docs/reproduction.md quotes the table of the full run: it must still be what the code says
"$cli" report --config "$ini" --quiet --no-figures --out "$work/full" > /dev/null 2> "$work/full.err" ||
  bad "full report failed: $(head -c 300 "$work/full.err")"
if cmp -s <(grep '^| R' "$work/full/reproduction.md") <(grep '^| R' "$src/docs/reproduction.md"); then
  ok "docs/reproduction.md holds the current table (regenerate it from the report if not)"
else
  bad "docs/reproduction.md is stale: $(diff <(grep '^| R' "$work/full/reproduction.md") <(grep '^| R' "$src/docs/reproduction.md") | head -c 400)"
fi

if awk -F, 'NR>1 {print $6","$8","$9","$10}' "$work/r/reproduction.csv" | grep -qi nan; then
  bad "reproduction.csv has NaN numbers"; else ok "no NaN in reproduction.csv"; fi
if grep -Eiq '(src|href)="(https?:)?//|@import|url\((https?:)?//' "$work/r/index.html"; then
  bad "index.html refers to the network"; else ok "index.html refers to no network resource"; fi
n_svg=$(grep -o '<svg class="plot"' "$work/r/index.html" | wc -l)
if [ "$n_svg" -ge 20 ]; then ok "$n_svg inline SVG figures"; else bad "only $n_svg inline SVG figures"; fi
if ls -a "$work/r" | grep -q '^\.report-figures'; then bad "temporary figure directory left behind"; else ok "no temporary files left"; fi

# sweep maps: a real 2 x 2 grid (maps), a real Latin-hypercube sweep (scatter), and a
# one-axis CSV with a failed case whose message holds a comma (lines)
"$cli" sweep --config "$ini" --stage aero --quiet --vary wing.frequency_hz=5:15:2 \
  --vary wing.theta_a_deg=0:10:2 --out "$work/grid" > /dev/null 2>&1 || bad "grid sweep failed"
"$cli" sweep --config "$ini" --stage aero --quiet --samples 6 --seed 3 --vary wing.frequency_hz=5:15 \
  --vary wing.theta_a_deg=0:10 --out "$work/lhs" > /dev/null 2>&1 || bad "LHS sweep failed"
printf 'case,wing.frequency_hz,status,mean_lift_N,message\n0,5,ok,0.1,""\n1,10,model,,"stalled, at 2 s"\n2,15,ok,0.3,""\n' \
  > "$work/one.csv"
for s in grid:sweep-map-1 lhs:sweep-plot-1 one.csv:sweep-plot-1; do
  path=${s%%:*}; fig=${s#*:}
  "$cli" report --config "$ini" "${short[@]}" --quiet --sweep "$work/$path" --out "$work/s_${path%.csv}" \
    > /dev/null 2> "$work/s.err"
  rc=$?
  if [ $rc -eq 0 ] && grep -q "data-fig=\"$fig\"" "$work/s_${path%.csv}/index.html"; then
    ok "sweep $path: $fig drawn"
  else
    bad "sweep $path: exit $rc, $fig missing: $(head -c 300 "$work/s.err")"
  fi
done
if grep -q "stalled, at 2 s" "$work/s_one/index.html"; then ok "a failed case's message is shown whole"; else bad "failed case message"; fi
# a real sweep directory whose sweep.csv is not merged yet (manifest and chunks only)
cp -r "$work/grid" "$work/grid_unfinished" && rm -f "$work/grid_unfinished/sweep.csv"
rm -rf "$work/x"
expect_rc 2 "--sweep of an unfinished sweep directory" "$cli" report --config "$ini" --quiet \
  --sweep "$work/grid_unfinished" --out "$work/x"
if grep -q "grid_unfinished.*has not finished" "$work/err.txt" && [ ! -e "$work/x" ]; then
  ok "unfinished sweep: named, nothing written"; else bad "unfinished sweep: $(cat "$work/err.txt"; ls -a "$work/x" 2>&1)"; fi

# a write that fails part-way (file size limit, as a full disk): exit 1, the file named,
# no cut-off index.html, no temporary file; every file that is there is complete
rm -rf "$work/lim"; mkdir -p "$work/lim"
( trap '' XFSZ; ulimit -f 100; "$cli" report --config "$ini" "${short[@]}" --quiet --out "$work/lim" ) \
  > /dev/null 2> "$work/lim.err"
rc=$?
if [ $rc -eq 1 ] && grep -q "index.html.*File too large" "$work/lim.err"; then
  ok "report over the file size limit: exit 1, index.html named"; else bad "report over the limit: exit $rc: $(head -c 400 "$work/lim.err")"; fi
if [ -e "$work/lim/index.html" ]; then bad "a cut-off index.html was left"; else ok "no index.html left"; fi
if ls -A "$work/lim" | grep -q '^\.'; then bad "temporary files left: $(ls -A "$work/lim" | tr '\n' ' ')"; else ok "no temporary files left over the limit"; fi
for f in "$work/lim"/reproduction.csv "$work/lim"/reproduction.md; do
  if [ ! -e "$f" ] || cmp -s "$f" "$work/r/${f##*/}"; then ok "${f##*/} absent or complete"; else bad "${f##*/} differs from the full run"; fi
done
# figures (the sweep's map, ~50 kB, beside a 1 kB sweep.csv): over the limit the map is
# reported and absent, never left cut off, and no temporary file stays behind
rm -rf "$work/maplim"
( trap '' XFSZ; ulimit -f 20; "$cli" sweep --config "$ini" --stage aero --vary wing.frequency_hz=5:15:2 \
  --vary wing.theta_a_deg=0:10:2 --out "$work/maplim" ) > /dev/null 2> "$work/maplim.err"
if grep -q "maplim/map_mean_lift_N.svg: cannot write (File too large)" "$work/maplim.err"; then
  ok "a map over the limit is reported"; else bad "map over the limit: $(head -c 400 "$work/maplim.err")"; fi
if [ -e "$work/maplim/map_mean_lift_N.svg" ]; then bad "a cut-off map was left ($(wc -c < "$work/maplim/map_mean_lift_N.svg") bytes)"; else ok "no cut-off map left"; fi
if cmp -s "$work/maplim/sweep.csv" "$work/grid/sweep.csv"; then ok "the sweep's CSV is whole"; else bad "sweep.csv under the limit differs"; fi
if ls -A "$work/maplim" | grep -q '^\.'; then bad "temporary files left: $(ls -A "$work/maplim" | tr '\n' ' ')"; else ok "no temporary figure left"; fi

"$cli" report --config "$ini" "${short[@]}" --out "$work/r2" --quiet > /dev/null 2>&1
if cmp -s "$work/r/index.html" "$work/r2/index.html" && cmp -s "$work/r/reproduction.csv" "$work/r2/reproduction.csv"; then
  ok "the same input gives the same bytes"; else bad "two runs of the same report differ"; fi

# a leap case moved off the paper's inputs is not compared with the paper's value
"$cli" report --config "$ini" "${short[@]}" --set run.case1_liftoff_m_s=9 --out "$work/moved" --quiet > /dev/null 2>&1
moved_rows=$(grep -c "Not the paper's case: the inputs differ (lift-off 9 m/s (the paper's 8.8 m/s))" "$work/moved/reproduction.md")
if [ "$moved_rows" -eq 3 ] && grep "R29 " "$work/moved/reproduction.md" | grep -q "inputs differ"; then
  ok "moved case: 3 rows not compared"; else bad "moved case: $moved_rows rows with the note"; fi

# a run shorter than one flap cycle at 1 Hz: the 1 Hz rows are 'not computed', never 'differs'
"$cli" report --config "$ini" --set run.t_end_s=0.5 --set run.no_leap_count=2 --set run.no_leap_time_s=1 --out "$work/short" --quiet > /dev/null 2>&1
short_rows=$(grep -c "no complete flap cycle by t = 0.50 s |  | \*\*not computed\*\*" "$work/short/reproduction.md")
if [ "$short_rows" -eq 5 ]; then ok "short run: 5 rows not computed"; else bad "short run: $short_rows rows 'not computed' (expected 5)"; fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

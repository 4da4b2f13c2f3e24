#!/usr/bin/env bash
# CLI test of `leapflap validate`: --help, the table, the JSON (parses; every verdict is
# the comparison error <= bound, recomputed here; the Scherer rows of every wing model with
# both C_d0 scorings; MST + Beddoes-Leishman within the issue's 0.08), exit codes.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"

rc_is 0 "" "$CLI" validate --help
check "help text" grep -q "usage: leapflap validate" out.txt
rc_is 2 "unknown option" "$CLI" validate --bogus
rc_is 0 "" "$CLI" validate --quiet
check "table" grep -q "aero.scherer.mst_bl.cd0_057 .* PASS" out.txt
"$CLI" validate --json --quiet > v.json
check "json written" test -s v.json
jq_ok v.json "j['cases'] == len(j['results']) and j['fail'] == 0 and j['pass'] + j['skip'] == j['cases']"
jq_ok v.json "all(r['verdict'] in ('PASS', 'FAIL', 'SKIP') for r in j['results'])"
# every computed verdict is error <= bound (relative errors: |ours - ref| / |ref|)
jq_ok v.json "all((r['verdict'] == 'PASS') == (r['error'] <= r['bound']) and abs(r['error'] - (abs(r['ours'] - r['reference']) / (abs(r['reference']) if r['relative'] else 1))) <= 1e-12 * max(1, r['error']) for r in j['results'] if r['verdict'] != 'SKIP')"
jq_ok v.json "all(any(r['id'] == 'aero.scherer.%s.cd0_%s' % (m, c) for r in j['results']) for m in ('mst_delaurier', 'mst_ext', 'mst_bl') for c in ('057', '027'))"
jq_ok v.json "[r for r in j['results'] if r['id'] == 'aero.scherer.mst_bl.cd0_057'][0]['ours'] <= 0.08"
jq_ok v.json "all(any(r['id'].startswith(p) for r in j['results']) for p in ('linkage.norton41', 'linkage.freudenstein', 'leap.d1.torque', 'aero.theodorsen', 'aero.garrick', 'aero.glide'))"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

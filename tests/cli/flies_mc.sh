#!/usr/bin/env bash
# The short Monte Carlo of the design that flies (bench/flies_mc.sh with 8 Latin-hypercube
# cases over mass +-10 %, spring +-10 %, body drag +-20 % and a 1 m/s gust at a random
# instant; docs/flies.md gives the full run): every case gives a result, the cases are the
# sweep engine's hypercube (each value inside its interval, one per stratum), and at least
# half of the perturbed vehicles end steady on the design orbit.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
bash "$SRC/bench/flies_mc.sh" "$CLI" 8 1 2 mc > mc.txt 2>mc.err
[ $? -eq 0 ] && ok || bad "flies_mc.sh exit: $(cat mc.err)"
grep -q "no result" mc.txt && bad "a case gave no result: $(grep 'no result' mc.txt)" || ok
python3 - mc/cases.txt mc.txt <<'PY' && ok || bad "hypercube or success rate: $(tail -1 mc.txt)"
import re, sys
cases = [list(map(float, l.split()[1:])) for l in open(sys.argv[1])]
assert len(cases) == 8
lo = [48.4, 1.44, 3.2e-4, 6.4e-4, 0.0]
hi = [61.6, 1.76, 4.8e-4, 9.6e-4, 30.0]
for a in range(5):
    strata = sorted(int((c[a] - lo[a]) / (hi[a] - lo[a]) * 8) for c in cases)
    assert strata == list(range(8)), (a, strata)
m = re.search(r"success (\d+) / 8", open(sys.argv[2]).read())
assert m and int(m.group(1)) >= 4, m
PY
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

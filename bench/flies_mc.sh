#!/usr/bin/env bash
# Monte Carlo of the design that flies (examples/flies.ini, docs/flies.md): N Latin-hypercube
# cases (the sweep engine's, `leapflap sweep --samples`) over the body mass +-10 % of the
# 66 g vehicle (+-6.6 g on the 55 g body), the spring stiffness +-10 %, both body drag areas
# +-20 % and the instant of a 1 m/s upward 1-cosine gust (0.5 s) in [0, 30] s; each case is
# flown from rest for 30 s with `leapflap fly`. Success: steady at 30 s on the design orbit
# (the loops engaged, airspeed within 1 m/s of its 10 m/s) with mean climb >= -steady_tol
# (0.02 m/s); also counted: climb >= 0.
# usage: bench/flies_mc.sh LEAPFLAP N [SEED] [JOBS] [OUTDIR]
# prints one line per case and "success S / N (climb >= 0: C / N)"; exit 0.
set -euo pipefail
cli=$1; n=$2; seed=${3:-1}; jobs=${4:-2}; out=${5:-flies-mc}
src=$(cd "$(dirname "$0")/.." && pwd)
ini=$src/examples/flies.ini
rm -rf "$out"; mkdir -p "$out"
# the sample points: a leap-only sweep draws the Latin hypercube (cheap) and lists the values
"$cli" sweep --config "$ini" --stage leap --samples "$n" --seed "$seed" --threads 1 --quiet \
    --no-figures --out "$out/lhs" \
    --vary body.mass_g=48.4:61.6 --vary spring.stiffness_Nm_per_radian=1.44:1.76 \
    --vary flight.body_cda_m2=3.2e-4:4.8e-4 --vary flight.body_cda_legs_m2=6.4e-4:9.6e-4 \
    --vary flight.gust_start_s=0:30 >/dev/null
python3 - "$out/lhs/sweep.csv" > "$out/cases.txt" <<'PY'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    print(r["case"], r["body.mass_g"], r["spring.stiffness_Nm_per_radian"],
          r["flight.body_cda_m2"], r["flight.body_cda_legs_m2"], r["flight.gust_start_s"])
PY
export cli ini out
one() {
    set -- $1
    "$cli" fly --config "$ini" --set body.mass_g="$2" --set spring.stiffness_Nm_per_radian="$3" \
        --set flight.body_cda_m2="$4" --set flight.body_cda_legs_m2="$5" \
        --set flight.gust_shape=one_minus_cosine --set flight.gust_speed_m_s=1 \
        --set flight.gust_start_s="$6" --json > "$out/case_$1.json" 2>/dev/null || true
}
export -f one
tr '\n' '\0' < "$out/cases.txt" | xargs -0 -P "$jobs" -I{} bash -c 'one "{}"'
python3 - "$out" "$n" <<'PY'
import json, sys
out, n = sys.argv[1], int(sys.argv[2])
cases = [l.split() for l in open(out + "/cases.txt")]
ok = strict = 0
for c in cases:
    try:
        j = json.load(open("%s/case_%s.json" % (out, c[0])))
    except Exception as e:
        print("case %s: no result (%s)" % (c[0], e)); continue
    s = j["steady"]
    good = (j["outcome"] == "steady" and s["reached"] and s["climb_rate_m_s"] >= -0.02 and
            (j["control"].get("engage_time_s") is not None and
             j["control"]["engage_time_s"] >= 0) and abs(s["speed_m_s"] - 10) <= 1)
    ok += good; strict += good and s["climb_rate_m_s"] >= 0
    print("case %s mass %.1f g k %.3f cda %.2e/%.2e gust %.1f s: %s%s" % (
        c[0], float(c[1]), float(c[2]), float(c[3]), float(c[4]), float(c[5]), j["outcome"],
        " V %.2f climb %+.4f" % (s["speed_m_s"], s["climb_rate_m_s"]) if s["reached"] else
        " (" + j["reason"] + ")"))
print("success %d / %d (climb >= 0: %d / %d)" % (ok, n, strict, n))
PY

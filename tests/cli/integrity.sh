#!/usr/bin/env bash
# Nothing lost, nothing silently wrong (issue 18): damaged sweep chunks are
# recomputed, interrupts leave no temporary files, a full disk names the file,
# one sweep per directory, a strict INI reader, honest exit codes.
. "$(dirname "$0")/testlib.bash" "$@"
cli=$CLI
X=$SRC/examples
# bg COMMAND...: run in the background with SIGINT at its default (a script's background
# jobs start with SIGINT ignored, and leapflap keeps an ignored signal ignored)
bg() {
    python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])' "$@" &
}
# a small flight sweep: 16 cases in 8 chunks of 2
A=(--config "$X/paper.ini" --set flight.start=given --stage flight --vary wing.frequency_hz=6:18:4
    --vary flight.speed0_m_s=4:12:2 --vary wing.theta_a_deg=0,5 --chunk 2 --no-figures -q)

# ---- 1. a damaged chunk is found by its checksum and computed again ----------
check "clean sweep" "$cli" sweep "${A[@]}" --out d
cp d/sweep.csv clean.csv
check "the trailer carries a CRC-32" grep -q ' crc32=[0-9a-f]\{8\}$' d/chunks/c000000007.csv
# one digit of one value (the issue's sed, on whichever value the row has)
python3 - d/chunks/c000000007.csv <<'PY'
import sys
p = sys.argv[1]
lines = open(p).read().split("\n")
f = lines[1].split(",")
for k in range(len(f) - 1, 0, -1):           # change the last digit of a number field
    if f[k][-1:].isdigit():
        f[k] = f[k][:-1] + str((int(f[k][-1]) + 1) % 10)
        break
lines[1] = ",".join(f)
open(p, "w").write("\n".join(lines))
PY
rc_is 0 "c000000007.csv fails its check" "$cli" sweep "${A[@]}" --out d --json
check "digit change: sweep.csv as clean" cmp -s d/sweep.csv clean.csv
jq_ok out.txt 'j["computed"] == 2' # the damaged chunk, computed again
# ten random bits flipped over the chunk files (seeded), and sweep.csv deleted
python3 - d/chunks <<'PY'
import os, random, sys
d = sys.argv[1]
files = sorted(os.path.join(d, n) for n in os.listdir(d) if n.endswith(".csv"))
rng = random.Random(18)
for _ in range(10):
    p = rng.choice(files)
    b = bytearray(open(p, "rb").read())
    i = rng.randrange(len(b))
    b[i] ^= 1 << rng.randrange(8)
    open(p, "wb").write(bytes(b))
PY
rm d/sweep.csv
rc_is 0 "fails its check" "$cli" sweep "${A[@]}" --out d
check "bit flips: sweep.csv as clean" cmp -s d/sweep.csv clean.csv
# a chunk without a checksum (an older leapflap's) is recomputed too
sed -i 's/ crc32=[0-9a-f]*$//' d/chunks/c000000003.csv
rc_is 0 "no checksum" "$cli" sweep "${A[@]}" --out d
check "old chunk: sweep.csv as clean" cmp -s d/sweep.csv clean.csv

# ---- 5. a second sweep on the same directory is refused in words -------------
B=(--config "$X/paper.ini" --set flight.start=given --stage flight --vary wing.frequency_hz=6:18:8
    --vary flight.speed0_m_s=4:12:8 --chunk 1 --threads 1 --no-figures -q)
bg "$cli" sweep "${B[@]}" --out two >first.out 2>first.err
first=$!
for _ in $(seq 1 600); do [ -s two/sweep.lock ] || ! kill -0 "$first" 2>/dev/null && break; sleep 0.1; done
rc_is 2 "in use by another sweep" "$cli" sweep "${B[@]}" --out two
check "the refusal names the first process" grep -q "process $first holds" err.txt
# then SIGTERM stops the first: exit 143, no temporary file, its claims for the next run
kill -TERM "$first"
wait "$first"
frc=$?
check "the first sweep, terminated: 143 (rc $frc: $(tail -c 300 first.err))" [ "$frc" -eq 143 ]
check "it says so" grep -q "interrupted by SIGTERM" first.err
check "no temporary file left by the sweep" [ -z "$(ls -a two two/chunks | grep '\.tmp\.')" ]
check "and no sweep.csv from an interrupted sweep" [ ! -e two/sweep.csv ]

# ---- 2. SIGINT / SIGTERM remove the run's temporary files --------------------
# interrupt `leap` while it writes a large trajectory
interrupt() {
    local sig=$1 code=$2 dir=$3
    shift 3
    bg "$cli" "$@" --out "$dir" --no-figures -q >/dev/null 2>int.err
    local pid=$! i
    for i in $(seq 1 1200); do
        ls -a "$dir" 2>/dev/null | grep -q '\.tmp\.' && break
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    kill -"$sig" "$pid"
    wait "$pid"
    local rc=$?
    if [ "$rc" -ne "$code" ]; then
        bad "$* interrupted by SIG$sig: exit $rc, expected $code ($(cat int.err))"
    elif ls -a "$dir" | grep -q '\.tmp\.'; then
        bad "$* interrupted by SIG$sig left $(ls -a "$dir" | grep '\.tmp\.')"
    elif ! grep -q "interrupted by SIG$sig" int.err; then
        bad "no word of the interrupt: $(cat int.err)"
    else
        ok
    fi
}
interrupt INT 130 o leap --set leap.stance_dt_s=3e-8
# a later run into the same directory removes the temporaries of dead processes
true &
dead=$!
wait "$dead"
mkdir -p stale
: >"stale/.leap.csv.tmp.$dead"
: >"stale/.other.csv.tmp.$$" # this shell runs: kept
rc_is 0 "" "$cli" leap --config "$X/paper.ini" --out stale --no-figures -q
check "a dead process's temporary is removed" [ ! -e "stale/.leap.csv.tmp.$dead" ]
check "a live process's temporary is kept" [ -e "stale/.other.csv.tmp.$$" ]

# ---- 3. run on a full disk names run_summary.json and leaves nothing ---------
mkdir -p full
if mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
    head -c 1M /dev/zero >full/fill 2>/dev/null
    mkdir -p full/r
    rc_is 1 "run_summary.json failed: No space left on device" \
        "$cli" run --config "$X/paper.ini" --out full/r --no-figures -q
    check "no temporary file on the full disk" [ -z "$(ls -A full/r)" ]
    umount full
else
    echo "note: cannot mount a small tmpfs here (not root?): full-disk test skipped"
fi

# ---- 4. the INI reader refuses what it cannot read ---------------------------
printf '[wing]\rspan_m = 0.3\r' >cr.ini
rc_is 2 "cr.ini:1: carriage return (CR) without a line feed" "$cli" config dump --config cr.ini
printf '[wing]\r\nspan_m = 0.3\r\n' >crlf.ini
"$cli" config dump --config crlf.ini >dump.txt 2>&1
check "CR LF lines are read" grep -q '^span_m = 0.3 ' dump.txt
printf '[wing]\nspan_m = 0.3\n[wing] garbage\n' >tail.ini
rc_is 2 "tail.ini:3: text after the ']'" "$cli" config dump --config tail.ini
printf '[wing] ; a comment\nspan_m = 0.3\n' >comment.ini
rc_is 0 "" "$cli" config dump --config comment.ini
printf '[wing]\nspan_m = 0.3\n\n[nosuch]\n; nothing here\n' >empty.ini
rc_is 2 "empty.ini:4: unknown section \[nosuch\]" "$cli" config dump --config empty.ini
printf '[wing]\n[nosuch]\n[leg]\n' >empty2.ini
rc_is 2 "empty2.ini:2: unknown section \[nosuch\]" "$cli" config dump --config empty2.ini
# control characters from the file are escaped in the message
printf '\033[2J = 1\n' >esc.ini
rc_is 2 'x1b\[2J' "$cli" config dump --config esc.ini
check "no raw escape in the message" [ "$(tr -d -c '\033' <err.txt | wc -c)" -eq 0 ]

# ---- the run's exit status is honest: no lift-off is a failure, as in leap ---
rc_is 1 "ballistic case: no lift-off" "$cli" run --config "$X/paper.ini" \
    --set spring.stiffness_Nm_per_radian=0.001 --no-figures -q --json --out weak
jq_ok out.txt 'j["failures"] >= 1' 'j["cases"][0]["lifted_off"] is False'

# ---- the smaller ones ---------------------------------------------------------
# a 10^9-case grid starts at once in little memory (no map of 10^9 values); an
# address-space limit keeps a regression from taking the machine's memory
# (not under ASan, which reserves terabytes of address space)
if ! ldd "$cli" 2>/dev/null | grep -q libasan; then
    (
        ulimit -v 2000000
        exec python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execvp(sys.argv[1], sys.argv[1:])' timeout --preserve-status -s INT 6 "$cli" sweep --config "$X/wing.ini" --stage aero \
            --vary wing.frequency_hz=1:10:1000 --vary flight.speed_m_s=1:10:1000 \
            --vary air.density_kg_m3=1:1.2:1000 --chunk 2 --threads 1 -q --out big
    ) >big.out 2>big.err
    brc=$?
    check "10^9 grid: interrupted (130), not failed (rc $brc: $(head -c 300 big.err))" \
        [ "$brc" -eq 130 ]
    check "10^9 grid: chunks written within seconds" [ -e big/chunks/c000000000.csv ]
    (
        ulimit -v 2000000
        exec "$cli" sweep --samples 1000000000 --vary wing.frequency_hz=1:10 --stage aero \
            --out biglhs -q
    ) >big.out 2>big.err
    brc=$?
    check "10^9 LHS refused in words (rc $brc: $(head -c 300 big.err))" \
        [ "$brc" -eq 2 ] && grep -q "would need 16 GB of memory" big.err
fi
rc_is 2 "at most 250000 cells" timeout 20 "$cli" sweep --stage aero \
    --vary wing.frequency_hz=1:10:1000 --vary flight.speed_m_s=1:10:1000 --map mean_lift_N \
    --out bigmap -q
# config keys prints bounds that the parser takes back
"$cli" config keys >keys.tsv
hi=$(awk -F'\t' '$1 == "wing.amplitude_rad" { print $5 }' keys.tsv | sed 's/.*, //; s/[])]$//')
rc_is 0 "" "$cli" config dump --set "wing.amplitude_rad=$hi"
check "the bound is pi/2 in full ($hi)" [ "$hi" = 1.5707963267948966 ]
# a degenerate frequency: what was set and why it cannot run, not an internal name
rc_is 2 "wing.frequency_hz = 1e-300 Hz: one flap cycle would last 1e+300 s" \
    "$cli" aero --config "$X/wing.ini" --set wing.frequency_hz=1e-300 --no-figures -q --out deg
check "no internal function name" [ "$(grep -c lf_wing_eval err.txt)" -eq 0 ]
# a single-valued option given twice is refused
rc_is 2 "option --rocker is given twice" "$cli" linkage --ground 60 --crank 20 --coupler 50 \
    --rocker 48 --rocker 49
rc_is 2 "option --out is given twice" "$cli" leap --out a --out b
rc_is 0 "" "$cli" config dump --set wing.span_m=0.3 --set wing.span_m=0.31 # --set repeats

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

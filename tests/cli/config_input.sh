#!/usr/bin/env bash
# How the CLI reads its configuration input: --config given several times is
# applied in order (then the --sets); a directory, a file with NUL bytes, an
# over-large file or an endless stream is an error naming the file (and line)
# that never hangs; a key given twice in one file, under any unit spelling, is
# an error naming both lines; inline comments start with ';' or '#'; numbers
# are decimal, overflow is out of range, and a key in another unit shows its
# range in that unit.
# Args: CLI SOURCE_DIR WORK_DIR
. "$(dirname "$0")/testlib.bash" "$@"

# dump_val KEY: the value of the first KEY in dump.ini
dump_val() { grep -E "^$1 = " dump.ini | head -1 | sed -E "s/^$1 = ([^ ]*).*/\1/"; }

# ---- several --config files: applied in order, --set after all -------------
printf '[air]\ndensity_kg_m3 = 1.5\n' >a.ini
printf '[wing]\nspan_m = 0.3\n' >b.ini
printf '[air]\ndensity_kg_m3 = 1.7\n[wing]\nspan_mm = 200\n' >c.ini
"$CLI" config dump --config a.ini --config b.ini >dump.ini 2>err.txt
check "two --config exit 0" [ $? -eq 0 ]
check "the first file is applied" [ "$(dump_val density_kg_m3)" = 1.5 ]
check "the second file is applied" [ "$(dump_val span_m)" = 0.3 ]
"$CLI" config dump --config a.ini --config=c.ini --config b.ini >dump.ini 2>err.txt
check "a later file overrides an earlier one" [ "$(dump_val density_kg_m3)" = 1.7 ]
check "the last file wins" [ "$(dump_val span_m)" = 0.3 ]
"$CLI" config dump --set air.density_kg_m3=1.9 --config a.ini --config c.ini >dump.ini 2>err.txt
check "--set applies after every --config" [ "$(dump_val density_kg_m3)" = 1.9 ]
rc_is 2 "nosuch.ini: cannot open" "$CLI" config dump --config a.ini --config nosuch.ini
printf '[wing]\nspan_m = -1\n' >bad.ini
rc_is 2 "bad.ini:2: \[wing\] span_m = -1: out of range" "$CLI" config dump --config a.ini --config bad.ini

# ---- what is not a configuration file ---------------------------------------
mkdir -p adir
for cmd in "config dump" leap run fly; do
    # shellcheck disable=SC2086
    rc_is 2 "adir: is a directory" timeout 60 "$CLI" $cmd --config adir --out out_dir
done
check "a refused config writes nothing" [ -z "$(ls -A out_dir 2>/dev/null)" ]
printf '[air]\ndensity_kg_m3 = 1.5\0garbage\n' >nul.ini
rc_is 2 "nul.ini:2: contains a NUL byte" "$CLI" config dump --config nul.ini
head -c 100000 /dev/zero >zeros.ini
rc_is 2 "zeros.ini:1: contains a NUL byte" "$CLI" config dump --config zeros.ini
rc_is 2 "/dev/zero:1: contains a NUL byte" timeout 20 "$CLI" config dump --config /dev/zero
# an endless text stream stops at the size limit
rc_is 2 "too large for a configuration file (at most 1 MiB)" \
    timeout 30 bash -c "yes '; a comment' | \"\$0\" config dump --config /dev/stdin" "$CLI"
awk 'BEGIN { for (i = 0; i < 20000; i++) print "; a comment line of some sixty characters, over and over" }' >big.ini
rc_is 2 "big.ini: [0-9]* bytes: too large for a configuration file" "$CLI" config dump --config big.ini
# text on a pipe is fine
printf '[air]\ndensity_kg_m3 = 1.4\n' >p.ini
"$CLI" config dump --config <(cat p.ini) >dump.ini 2>err.txt
check "a config on a pipe is read" [ "$(dump_val density_kg_m3)" = 1.4 ]

# ---- a key given twice in one file -------------------------------------------
printf '[air]\ndensity_kg_m3 = 1.5\n[wing]\nspan_m = 0.3\n[air]\ndensity_kg_m3 = 1.6\n' >dup.ini
rc_is 2 "dup.ini:6: \[air\] density_kg_m3 is given twice (first on line 2)" \
    "$CLI" config dump --config dup.ini
printf '[wing]\namplitude_deg = 20\namplitude_rad = 0.3\n' >dup2.ini
rc_is 2 "dup2.ini:3: \[wing\] amplitude_rad sets the same parameter as amplitude_deg on line 2" \
    "$CLI" config dump --config dup2.ini
rc_is 0 "" "$CLI" config dump --config a.ini --config a.ini --set air.density_kg_m3=1.1 \
    --set air.density_kg_m3=1.2

# ---- inline comments -----------------------------------------------------------
printf '[air] # the air\ndensity_kg_m3 = 1.5 # kg/m^3\n[wing]\nspan_m = 0.3 ; metres\n' >cm.ini
"$CLI" config dump --config cm.ini >dump.ini 2>err.txt
check "'#' inline comment accepted" [ "$(dump_val density_kg_m3)" = 1.5 ]
check "';' inline comment accepted" [ "$(dump_val span_m)" = 0.3 ]
"$CLI" config dump --config dump.ini >dump2.ini 2>err.txt
check "the dump still reads back" cmp -s dump.ini dump2.ini

# ---- numbers and their messages -----------------------------------------------
rc_is 2 "\[wing\] amplitude_deg = 20=3: not a number (allowed: \[0, 90\] deg = \[0, 1.57" \
    "$CLI" config dump --set wing.amplitude_deg=20=3
rc_is 2 "amplitude_deg = 120: out of range (allowed: \[0, 90\] deg = " \
    "$CLI" config dump --set wing.amplitude_deg=120
rc_is 2 "span_mm = 0: out of range (allowed: (0, 100000\] mm = (0, 100\] m)" \
    "$CLI" config dump --set wing.span_mm=0
rc_is 2 "span_m = 1e999: out of range: too large to represent (allowed: (0, 100\] m)" \
    "$CLI" config dump --set wing.span_m=1e999
rc_is 2 "span_m = 1e-400: out of range: nonzero but too small to represent (allowed: (0, 100\] m)" \
    "$CLI" config dump --set wing.span_m=1e-400
rc_is 2 "strips = 0x10: not a decimal number" "$CLI" config dump --set wing.strips=0x10
printf '[wing]\nspan_m = 0x1p-2\n' >hex.ini
rc_is 2 "hex.ini:2: \[wing\] span_m = 0x1p-2: not a decimal number" "$CLI" config dump --config hex.ini

# numeric options are read like numeric keys: decimal only, overflow named as such, one message
rc_is 2 "is not a decimal number (hexadecimal" "$CLI" size --speed 0x10
rc_is 2 "out of range: too large to represent" "$CLI" size --speed 1e999
rc_is 2 "out of range: nonzero but too small" "$CLI" size --speed 1e-400
rc_is 2 "'nan' is not a finite number" "$CLI" fly --dt nan
[ "$(wc -l <err.txt)" -eq 1 ] && ok || bad "fly --dt nan: more than one message: $(cat err.txt)"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

#!/usr/bin/env bash
# The CLI's common behaviour: help for every command, version, exit codes,
# config dump reading back, errors that name file:line, key, value and range.
# Args: CLI SOURCE_DIR WORK_DIR
set -u
cli=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"; cd "$work"
pass=0; fail=0
ok()   { pass=$((pass + 1)); }
bad()  { fail=$((fail + 1)); echo "FAIL: $*" >&2; }
check() { if eval "$2"; then ok; else bad "$1"; fi; }

"$cli" --help > help.txt; check "--help exits 0" "[ $? = 0 ]"
check "--help lists commands" "grep -q 'Commands:' help.txt"
"$cli" --version > ver.txt; check "--version" "[ $? = 0 ] && grep -Eq '^leapflap [0-9]+\.[0-9]+\.[0-9]+' ver.txt"
"$cli" --version extra > /dev/null 2> err.txt; check "--version with an argument exits 2" "[ $? = 2 ] && grep -q 'takes no arguments' err.txt"
"$cli" > /dev/null 2>&1; check "no command exits 2" "[ $? = 2 ]"
"$cli" frobnicate > /dev/null 2> err.txt; check "unknown command exits 2" "[ $? = 2 ] && grep -q \"unknown command 'frobnicate'\" err.txt"

for c in $(awk '/^Commands:/{f=1;next} f && NF == 0 {exit} f {print $1}' help.txt); do
  "$cli" help "$c" > "h_$c.txt" 2>&1; rc=$?
  check "help $c exits 0" "[ $rc = 0 ]"
  check "help $c prints usage" "grep -qi 'usage' h_$c.txt"
  "$cli" "$c" --help > /dev/null 2>&1; check "$c --help exits 0" "[ $? = 0 ]"
done

# config dump: reads back to the same text; in SI with units
"$cli" config dump --config "$src/examples/paper.ini" > d1.ini; check "dump exits 0" "[ $? = 0 ]"
"$cli" config dump --config d1.ini > d2.ini; check "dump reads back unchanged" "cmp -s d1.ini d2.ini"
check "dump has units" "grep -q '^span_m = .* ; \[m\]' d1.ini"
check "dump lines fit the reader" "[ \$(awk '{ if (length(\$0) > m) m = length(\$0) } END { print m }' d1.ini) -lt 200 ]"
"$cli" config dump --set wing.span_mm=300 | grep -q '^span_m = 0.3 ' ; check "--set with _mm spelling" "[ $? = 0 ]"

# bad input: exit 2 and a message naming where, key, value and range
printf '[wing]\nspan_m = 0.3\nstrips = 0\n' > bad.ini
"$cli" config dump --config bad.ini > out.txt 2> err.txt; rc=$?
check "bad value exits 2" "[ $rc = 2 ]"
check "bad value message" "grep -q 'bad.ini:3: \[wing\] strips = 0: out of range (allowed: \[1, 200\])' err.txt"
check "nothing on stdout on error" "[ ! -s out.txt ]"
"$cli" config dump --set wing.span_m=-1 > /dev/null 2> err.txt
check "bad --set exits 2 with range" "[ $? = 2 ] && grep -q -- '--set: \[wing\] span_m = -1: out of range' err.txt"
"$cli" config dump --config nosuch.ini > /dev/null 2> err.txt
check "missing file exits 2" "[ $? = 2 ] && grep -q 'nosuch.ini: cannot open' err.txt"
"$cli" config dump --set nodot > /dev/null 2> err.txt
check "malformed --set" "[ $? = 2 ] && grep -q 'expected section.key=value' err.txt"
"$cli" leap --config bad.ini --out leapout > /dev/null 2>&1
check "a command with a bad config exits 2 and writes nothing" "[ $? = 2 ] && [ -z \"\$(ls -A leapout 2>/dev/null)\" ]"
"$cli" config dump --bogus > /dev/null 2>&1; check "unknown option exits 2" "[ $? = 2 ]"

# docs/config.md is the generated key table: it must match the code
"$cli" config keys --markdown > keys.md
sed -n '/^| section |/,$p' "$src/docs/config.md" > keys_doc.md
check "docs/config.md matches 'config keys --markdown' (regenerate it)" "cmp -s keys.md keys_doc.md"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]

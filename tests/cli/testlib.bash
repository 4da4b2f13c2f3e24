# Shared helpers of the CLI test scripts: source it first thing, as
#   . "$(dirname "$0")/testlib.bash" "$@"  (not *.sh: CTest runs every tests/cli/*.sh)
# It takes the scripts' arguments (the leapflap binary, the source dir, a
# fresh work dir), enters the work dir, and defines the counters and checks.
# The scripts end with: echo "$pass passed, $fail failed"; [ "$fail" -eq 0 ]
set -u
CLI=$1
SRC=$2
WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL: $*" >&2; fail=$((fail + 1)); }
# jq_ok FILE EXPR...: python expressions over j = the JSON object in FILE,
# all checked by one interpreter (python's start-up is slow on some machines).
# Each expression must come back "ok"; an interpreter that dies or answers
# fewer (or more) lines than there are expressions is a failure too.
JQ_PY='
import json, math, sys
try:
    j = json.load(open(sys.argv[1]))
    err = ""
except Exception as e:
    j, err = None, " (" + str(e) + ")"
for expr in sys.argv[2:]:
    try:
        good = j is not None and bool(eval(expr))
    except Exception:
        good = False
    print("ok" if good else "false: " + expr + err)
'
jq_ok() {
    local f=$1 line out rc n=0
    shift
    out=$(python3 -c "$JQ_PY" "$f" "$@")
    rc=$?
    while IFS= read -r line; do
        [ -n "$line" ] || continue
        n=$((n + 1))
        case $line in
        ok) ok ;;
        *) bad "$f: $line" ;;
        esac
    done <<< "$out"
    if [ "$rc" -ne 0 ] || [ "$n" -ne "$#" ]; then
        bad "$f: the JSON checker exited $rc after $n of $# answers"
    fi
}
# rc_is CODE PATTERN COMMAND...: exit code, and PATTERN in stderr
rc_is() {
    local code=$1 pat=$2
    shift 2
    "$@" >out.txt 2>err.txt
    local rc=$?
    if [ "$rc" -ne "$code" ]; then
        bad "exit $rc, expected $code: $* ($(head -c 300 err.txt))"
    elif [ -n "$pat" ] && ! grep -q -- "$pat" err.txt; then
        bad "message /$pat/ not in: $(cat err.txt)"
    else
        ok
    fi
}
# check NAME COMMAND...: the command must succeed
check() {
    local name=$1
    shift
    if "$@"; then ok; else bad "$name"; fi
}

#!/usr/bin/env bash
# testlib.bash's jq_ok must fail when the JSON checker dies before printing or
# answers fewer lines than it was given expressions, and pass a true expression.
# Args: CLI SOURCE_DIR WORK_DIR (as every tests/cli/*.sh; the CLI is not used)
. "$(dirname "$0")/testlib.bash" "$@"
echo '{"a": 1, "b": [1, 2]}' > j.json
mkdir -p fake
# counts FAKE_PYTHON EXPR...: "pass fail" of one jq_ok call (FAKE_PYTHON: a python3
# replacement for this call, or "" for the real one)
counts() {
    local fake=$1
    shift
    (
        pass=0 fail=0
        if [ -n "$fake" ]; then
            printf '#!/bin/sh\n%s\n' "$fake" > fake/python3 && chmod +x fake/python3
            PATH="$PWD/fake:$PATH"
        fi
        jq_ok j.json "$@" 2> /dev/null
        echo "$pass $fail"
    )
}
want() { # label, got, wanted
    if [ "$2" = "$3" ]; then ok; else bad "$1: pass/fail $2, want $3"; fi
}
want "true expressions" "$(counts "" "j['a'] == 1" "len(j['b']) == 2")" "2 0"
want "a false expression" "$(counts "" "j['a'] == 2")" "0 1"
want "checker dies before printing" "$(counts "exit 1" "j['a'] == 1")" "0 1"
want "checker killed before printing" "$(counts 'kill -9 $$' "j['a'] == 1")" "0 1"
want "checker answers one of two" "$(counts "echo ok" "j['a'] == 1" "j['a'] == 1")" "1 1"
want "checker answers ok but fails" "$(counts "echo ok; exit 3" "j['a'] == 1")" "1 1"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

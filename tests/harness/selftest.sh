#!/usr/bin/env bash
# The C harness (tests/lf_test.h) fails a test function that makes no check and a
# program that runs none, and passes one real check.  usage: selftest.sh VACUOUS_BINARY
set -u
bin=$1
fail=0
expect() { # mode, wanted exit code, wanted text on stderr (or empty)
  local out rc
  out=$("$bin" "$1" 2>&1)
  rc=$?
  if [ "$rc" -ne "$2" ] || { [ -n "$3" ] && ! grep -qF "$3" <<< "$out"; }; then
    echo "harness selftest: mode $1: exit $rc (want $2), output: $out" >&2
    fail=1
  else
    echo "harness selftest: mode $1: exit $rc as wanted"
  fi
}
expect empty 1 "[checks_nothing] made no check"
expect none 1 "no check ran"
expect one 0 "1 passed, 0 failed"
exit $fail

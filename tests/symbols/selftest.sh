#!/usr/bin/env bash
# check_symbols.sh must fail, naming each one, on a library with a symbol outside the
# policy, an lf_ global that no public header declares, and an internal one exported.
# usage: selftest.sh NM CC AR INCLUDE_DIR GENERATED_INCLUDE_DIR CLI_OBJECT...
set -u
nm=$1 cc=$2 ar=$3 inc=$4 geninc=$5
shift 5
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/bad.c" <<'C'
int gtk_outside_policy(void);
int lf_not_in_a_header(void);
int lfi_aero_exported(void);
int lfi_nostage_helper(void);
int gtk_outside_policy(void) { return 1; }
int lf_not_in_a_header(void) { return 2; }
int lfi_aero_exported(void) { return 3; }
int lfi_nostage_helper(void) { return 4; }
C
"$cc" -c -fPIC "$tmp/bad.c" -o "$tmp/bad.o" && "$ar" rcs "$tmp/libbad.a" "$tmp/bad.o" &&
  "$cc" -shared "$tmp/bad.o" -o "$tmp/libbad.so" || { echo "selftest: cannot build" >&2; exit 1; }
bash "$here/check_symbols.sh" "$nm" "$cc" "$inc" "$geninc" "$tmp/libbad.a" "$tmp/libbad.so" "$@" \
  2> "$tmp/err"
rc=$?
cat "$tmp/err"
fail=0
[ "$rc" -eq 1 ] || { echo "selftest: check_symbols.sh returned $rc, want 1" >&2; fail=1; }
for want in "libbad.a: gtk_outside_policy is outside the policy" \
            "libbad.a: lf_not_in_a_header is lf_ but not declared" \
            "libbad.a: lfi_nostage_helper is outside the policy" \
            "libbad.so: lfi_aero_exported is outside the policy" \
            "libbad.so: gtk_outside_policy is outside the policy"; do
  grep -qF "$want" "$tmp/err" || { echo "selftest: no message '$want'" >&2; fail=1; }
done
if grep -qF "lfi_aero_exported is outside" <(grep libbad.a "$tmp/err"); then
  echo "selftest: lfi_aero_ in the static library was refused" >&2; fail=1
fi
# an umbrella header that misses a header
mkdir -p "$tmp/inc/leapflap"
cp "$inc"/leapflap/*.h "$tmp/inc/leapflap/"
grep -v 'leapflap/sweep.h' "$inc/leapflap/leapflap.h" > "$tmp/inc/leapflap/leapflap.h"
bash "$here/check_symbols.sh" "$nm" "$cc" "$tmp/inc" "$geninc" "$tmp/libbad.a" "$tmp/libbad.so" \
  "$@" 2> "$tmp/err2" > /dev/null
grep -qF "leapflap/leapflap.h does not include leapflap/sweep.h" "$tmp/err2" ||
  { echo "selftest: the missing umbrella include was not reported" >&2; fail=1; }
[ "$fail" -eq 0 ] && echo "selftest: every violation reported"
exit $fail

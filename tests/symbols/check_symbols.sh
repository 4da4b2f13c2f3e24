#!/usr/bin/env bash
# The prefix policy (docs/symbols.md), checked on the built artefacts with nm:
#   libleapflap.so  exports only lf_ names declared in include/leapflap/*.h;
#   libleapflap.a   defines as global only those and lfi_<stage>_ internals;
#   the CLI's objects define as global only cli_ names (and main);
#   leapflap/leapflap.h includes every public header.
# usage: check_symbols.sh NM CC INCLUDE_DIR GENERATED_INCLUDE_DIR STATIC_LIB SHARED_LIB CLI_OBJECT...
# (GENERATED_INCLUDE_DIR: the build tree's include/, which holds leapflap/version.h)
set -u
nm=$1 cc=$2 inc=$3 geninc=$4 static=$5 shared=$6
shift 6
stages='aero|cfg|ctrl|flight|leap|link|api|model|num|ode|optim|repro|sweep'
fail=0
bad() { echo "symbol policy: $*" >&2; fail=1; }

# Every identifier in the public headers' code (comments stripped by the preprocessor).
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
for h in "$inc"/leapflap/*.h "$geninc"/leapflap/*.h; do echo "#include \"leapflap/$(basename "$h")\""; done > "$tmp/all.c"
if ! "$cc" -E -P -I"$inc" -I"$geninc" "$tmp/all.c" -o "$tmp/all.i"; then
  echo "symbol policy: cannot preprocess the public headers" >&2
  exit 1
fi
grep -oE '\blf_[A-Za-z0-9_]+' "$tmp/all.i" | sort -u > "$tmp/public"
# The umbrella header includes every public header (each guarded by LEAPFLAP_<NAME>_H).
echo '#include "leapflap/leapflap.h"' > "$tmp/umbrella.c"
if "$cc" -E -dM -I"$inc" -I"$geninc" "$tmp/umbrella.c" -o "$tmp/umbrella.dM"; then
  for h in "$inc"/leapflap/*.h "$geninc"/leapflap/*.h; do
    name=$(basename "$h" .h | tr '[:lower:]' '[:upper:]')
    grep -q "^#define LEAPFLAP_${name}_H\b" "$tmp/umbrella.dM" ||
      bad "leapflap/leapflap.h does not include leapflap/$(basename "$h")"
  done
else
  bad "cannot preprocess leapflap/leapflap.h"
fi
[ -s "$tmp/public" ] || { echo "symbol policy: no lf_ name in the public headers" >&2; exit 1; }

declare -A public=()
while read -r sym; do public[$sym]=1; done < "$tmp/public"

# $1: label, then the symbol names on stdin; $2: extended regex of allowed non-public names.
check() {
  local label=$1 allowed=$2 n=0 sym
  while read -r sym; do
    n=$((n + 1))
    sym=${sym#__odr_asan.} # AddressSanitizer's one-definition-rule marker of a global
    case $sym in
      lf_*) [ -n "${public[$sym]:-}" ] || bad "$label: $sym is lf_ but not declared in include/leapflap/" ;;
      *) [[ $sym =~ ^($allowed)$ ]] || bad "$label: $sym is outside the policy" ;;
    esac
  done
  [ "$n" -gt 0 ] || bad "$label: nm listed no symbols"
  echo "$label: $n global symbols checked"
}

# Shared library: the dynamic symbol table, defined entries only; nothing internal.
"$nm" -D --defined-only "$shared" > "$tmp/so.nm" || { bad "nm failed on $shared"; exit 1; }
awk 'NF >= 3 {print $3}' "$tmp/so.nm" | sed 's/@.*//' | sort -u > "$tmp/so.sym"
check "$shared" 'a^' < "$tmp/so.sym"
# Static library: every global (external or weak) definition of every member.
"$nm" -g --defined-only "$static" > "$tmp/a.nm" || { bad "nm failed on $static"; exit 1; }
awk 'NF >= 3 {print $3}' "$tmp/a.nm" | sort -u > "$tmp/a.sym"
check "$static" "lfi_($stages)_[A-Za-z0-9_]+" < "$tmp/a.sym"
# The command-line tool's objects (OpenMP names a critical section .gomp_critical_user_NAME;
# the sanitizer build's cli/plot.c defines LeakSanitizer's hook, whose name is the runtime's).
"$nm" -g --defined-only "$@" > "$tmp/cli.nm" || { bad "nm failed on the CLI objects"; exit 1; }
awk 'NF >= 3 {print $3}' "$tmp/cli.nm" | sort -u > "$tmp/cli.sym"
check "CLI objects" \
  'main|cli_[A-Za-z0-9_]+|\.gomp_critical_user_cli_[A-Za-z0-9_]+|__(a|l|ub)san_default_(options|suppressions)' \
  < "$tmp/cli.sym"
exit $fail

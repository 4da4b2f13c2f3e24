#!/usr/bin/env bash
# Set up a fresh Debian machine and pass every test: the README's second command.
#   1. install the Debian packages (idempotent)
#   2. release build with -Wall -Wextra -Werror, ctest
#   3. the install test: cmake --install into a prefix, compile a program through pkg-config
#   4. clang-format check of every C file
#   5. ASan + UBSan build, ctest again
#   6. bounded libFuzzer run of the configuration parser
# Environment: LEAPFLAP_JOBS (default: nproc), LEAPFLAP_SKIP_SANITIZE=1, LEAPFLAP_FUZZ_SECONDS (60).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
jobs=${LEAPFLAP_JOBS:-$(nproc)}

bash scripts/install-deps.sh --with-browser

step() { printf '\n=== %s ===\n' "$*"; }

step "release build (-Werror)"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DLEAPFLAP_WERROR=ON
cmake --build build/release -j"$jobs"

step "tests (release)"
ctest --test-dir build/release --output-on-failure -j"$jobs"

step "install test (pkg-config and CMake package)"
bash tests/install/check_install.sh "$root/build/release" "$root/build/install-test"

step "clang-format"
files=$(git ls-files '*.c' '*.h' 2>/dev/null || find include src cli tests bench fuzz -name '*.[ch]')
if ! clang-format --dry-run --Werror $files; then
  echo "clang-format: the files above differ from .clang-format; run: clang-format -i <file>" >&2
  exit 1
fi
echo "clang-format: $(echo "$files" | wc -w) files clean"

if [ "${LEAPFLAP_SKIP_SANITIZE:-0}" != 1 ]; then
  step "ASan + UBSan build and tests"
  cmake -S . -B build/sanitize -DCMAKE_BUILD_TYPE=Debug -DLEAPFLAP_WERROR=ON -DLEAPFLAP_SANITIZE=ON \
        -DCMAKE_C_FLAGS=-O1 -DLEAPFLAP_BROWSER_TESTS=OFF
  cmake --build build/sanitize -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/sanitize --output-on-failure -j"$jobs" -LE nosanitize
fi

step "fuzz the configuration parser and the sweep manifest and chunk readers (libFuzzer, bounded)"
bash fuzz/run.sh "${LEAPFLAP_FUZZ_SECONDS:-60}"

step "all test stages passed"

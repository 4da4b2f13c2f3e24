#!/usr/bin/env bash
# Build the libFuzzer targets with clang (libFuzzer + ASan + UBSan) and run
# them for a bounded time in all: the configuration parser (half the time),
# seeded with the malformed-config corpus and the example configs, then the
# sweep's manifest and chunk readers (a quarter each), seeded with
# tests/data/sweep_manifest and tests/data/sweep_chunk.
# Usage: fuzz/run.sh [SECONDS]   (total, default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
cmake -S . -B build/fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_BUILD_TYPE=Debug -DLEAPFLAP_FUZZ=ON \
  -DLEAPFLAP_MPI=OFF -DBUILD_TESTING=OFF \
  -DCMAKE_C_FLAGS="-O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build/fuzz -j"$(nproc)" --target fuzz_config fuzz_sweep_manifest fuzz_sweep_chunk
run() { # NAME SECONDS SEED_DIR...
    local name=$1 t=$2
    shift 2
    local corpus=build/fuzz/corpus_$name
    mkdir -p "$corpus"
    for d in "$@"; do cp "$d" "$corpus"/ 2>/dev/null || true; done
    ASAN_OPTIONS=detect_leaks=1 ./build/fuzz/fuzz/"$name" -max_total_time="$t" -max_len=4096 \
      -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 15
    echo "fuzz: $name ran ${t}s without a crash"
}
half=$((secs / 2))
quarter=$(((secs - half) / 2))
[ "$half" -gt 0 ] || half=1
[ "$quarter" -gt 0 ] || quarter=1
run fuzz_config "$half" tests/data/config_bad/*.ini examples/*.ini
run fuzz_sweep_manifest "$quarter" tests/data/sweep_manifest/*.manifest
run fuzz_sweep_chunk "$quarter" tests/data/sweep_chunk/*.csv

#!/usr/bin/env bash
# The vortex-lattice wing's force, moment and power histories (the paper's wing,
# 4 x 8 panels, 20 steps) against the independent NumPy implementation
# bench/uvlm_numpy.py, to 1e-9 relative: runs bench/bench_uvlm --quick (which
# also prints a small steps-per-second table; timing is not checked).
# Arguments: path of the leapflap binary, source dir, work dir.
set -u
CLI=$1
WORK=$3
BENCH=$(dirname "$CLI")/bench/bench_uvlm
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
if [ ! -x "$BENCH" ]; then
    echo "FAIL: $BENCH not built" >&2
    echo "0 passed, 1 failed"
    exit 1
fi
if "$BENCH" --quick >bench.txt 2>&1; then
    cat bench.txt
    echo "1 passed, 0 failed"
else
    cat bench.txt >&2
    echo "0 passed, 1 failed"
    exit 1
fi

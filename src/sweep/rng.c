/* SPDX-License-Identifier: MIT */
/* The sweep's private random generator and hash: no global state. */
#include "sweep/sweep_internal.h"

uint64_t lfi_sweep_rng_next(lfi_sweep_rng *r)
{
    uint64_t z = (r->state += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

double lfi_sweep_rng_uniform(lfi_sweep_rng *r)
{
    return (double)(lfi_sweep_rng_next(r) >> 11) * 0x1.0p-53;
}

uint64_t lfi_sweep_rng_below(lfi_sweep_rng *r, uint64_t n)
{
    /* Accept only draws below the largest multiple of n, so every residue is
     * equally likely. */
    uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t x;
    do {
        x = lfi_sweep_rng_next(r);
    } while (x >= limit);
    return x % n;
}

uint64_t lfi_sweep_fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= UINT64_C(0x100000001b3);
    }
    return h;
}

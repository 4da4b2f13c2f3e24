/* SPDX-License-Identifier: MIT */
/* Internals of the sweep stage: the generic core (a sweep over copies of any
 * struct that can bind its parameter tables, so the engine can be tested on a
 * small fixture struct), the private random generator and the hash. */
#ifndef LF_SWEEP_INTERNAL_H
#define LF_SWEEP_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "leapflap/sweep.h"

/* Bind the parameter tables of the struct at @p obj into @p cfg (initialised
 * by the callee) without changing its values: lf_model_bind for a model. */
typedef lf_status (*lfi_sweep_bind_fn)(void *obj, lf_config *cfg, lf_error *err);

/* Start a sweep over copies of the @p size bytes at @p base, bound by @p bind.
 * lf_sweep_create is this with lf_model. The case evaluators then receive a
 * pointer to such a copy (converted to const lf_model *; a fixture evaluator
 * converts it back). */
lf_status lfi_sweep_create_generic(const void *base, size_t size, lfi_sweep_bind_fn bind,
                                   lf_sweep **out, lf_error *err);

/* Size of the swept struct (sizeof(lf_model) for lf_sweep_create). */
size_t lfi_sweep_object_size(const lf_sweep *s);

/* Fill @p obj (size bytes) with case @p i: the base plus the case's overrides. */
lf_status lfi_sweep_case_object(const lf_sweep *s, long i, void *obj, lf_error *err);

/* SplitMix64 (Steele, Lea, Flood 2014; Vigna's splitmix64.c): the state is
 * the caller's, so there is no global generator. */
typedef struct lfi_sweep_rng {
    uint64_t state;
} lfi_sweep_rng;

uint64_t lfi_sweep_rng_next(lfi_sweep_rng *r);
/* Uniform double in [0, 1) from the top 53 bits. */
double lfi_sweep_rng_uniform(lfi_sweep_rng *r);
/* Uniform integer in [0, n), n >= 1, without modulo bias (rejection). */
uint64_t lfi_sweep_rng_below(lfi_sweep_rng *r, uint64_t n);

/* 64-bit FNV-1a: start with LFI_SWEEP_FNV_OFFSET and feed bytes. */
#define LFI_SWEEP_FNV_OFFSET UINT64_C(0xcbf29ce484222325)
uint64_t lfi_sweep_fnv1a(uint64_t h, const void *data, size_t n);

#endif

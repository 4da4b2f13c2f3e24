/* SPDX-License-Identifier: MIT */
/* The state vectors of the integrators (src/ode/ only; it includes SUNDIALS).
 *
 * Why: Debian's libsundials 6.4.1 is compiled without optimisation (-O0, every
 * local variable kept on the stack), and CVODE spent about a third of a flight
 * step in the serial N_Vector's loops (measured with perf and callgrind;
 * docs/performance.md). The vectors made here are ordinary N_VNew_Serial
 * vectors (same content, clone, destroy and data pointer) whose arithmetic
 * operations are replaced by the project's own, compiled with the project's
 * optimisation. Clones made by CVODE inherit them (N_VCopyOps). */
#ifndef LF_ODE_NVEC_H
#define LF_ODE_NVEC_H

#include <nvector/nvector_serial.h>

/* A serial vector of @p n elements with the project's arithmetic; NULL when
 * out of memory (as N_VNew_Serial). */
N_Vector lfi_ode_nvec_new(int n, SUNContext ctx);

/* The same with the baseline (avx2 = 0) or the AVX2 compilation (1; taken only where
 * lfi_num_vmath_vectorised(), else the baseline) of the operations: tests compare both. */
N_Vector lfi_ode_nvec_new_variant(int n, SUNContext ctx, int avx2);

/* Fill a serial vector's operation table with the project's arithmetic. */
void lfi_ode_nvec_set_ops_generic(N_Vector_Ops o);
#ifdef LF_AVX2_VARIANTS
void lfi_ode_nvec_set_ops_avx2(N_Vector_Ops o);
#endif

#endif

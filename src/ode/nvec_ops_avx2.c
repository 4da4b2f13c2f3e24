/* SPDX-License-Identifier: MIT */
/* nvec_ops.c compiled a second time with -mavx2 (CMakeLists.txt):
 * lfi_ode_nvec_set_ops_avx2, chosen at run time by nvec.c where the processor has
 * AVX2. Empty on other processors. */
#if defined(LF_AVX2_VARIANTS)
#define LF_NVEC_SUFFIX _avx2
#include "nvec_ops.c"
#else
typedef int lfi_ode_nvec_no_avx2; /* (ISO C: a translation unit is not empty) */
#endif

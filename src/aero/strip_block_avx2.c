/* SPDX-License-Identifier: MIT */
/* strip_block.c compiled a second time with -mavx2 (CMakeLists.txt): the *_avx2
 * functions, chosen at run time by mst.c where the processor has AVX2. Empty on
 * other processors. */
#if defined(LF_AVX2_VARIANTS)
#define LFI_AERO_BLK_SUFFIX _avx2
#include "strip_block.c"
#else
typedef int lfi_aero_no_avx2_blocks; /* (ISO C: a translation unit is not empty) */
#endif

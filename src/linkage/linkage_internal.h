/* SPDX-License-Identifier: MIT */
/* Internal helpers of the linkage stage (not installed). */
#ifndef LF_LINKAGE_INTERNAL_H
#define LF_LINKAGE_INTERNAL_H

#include "leapflap/linkage.h"

#define LFI_LINK_PI 3.14159265358979323846

/* Allowed link lengths (any one unit) and the largest ratio longest/shortest, checked by
 * lf_fourbar_check and for the ground of function generation; the CLI names its options
 * against the same bounds. Inside the range the analysis is scale-free (fourbar.c normalises
 * extreme magnitudes by a power of two); the bounds keep derived lengths, squares and sums
 * finite, and a larger ratio is a degenerate chain whose short link is below the closure
 * tolerances. */
#define LFI_LINK_LENGTH_MIN 1e-100
#define LFI_LINK_LENGTH_MAX 1e100
#define LFI_LINK_LENGTH_RATIO_MAX 1e12

/* "ground", "crank", "coupler", "rocker" for link numbers 1..4. */
const char *lfi_link_name(int link);

/* x wrapped into (-pi, pi]. */
double lfi_link_wrap_pi(double x);

#endif

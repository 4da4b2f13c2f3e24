/* SPDX-License-Identifier: MIT */
/* Internal helpers of the linkage stage (not installed). */
#ifndef LF_LINKAGE_INTERNAL_H
#define LF_LINKAGE_INTERNAL_H

#include "leapflap/linkage.h"

#define LFI_LINK_PI 3.14159265358979323846

/* The allowed link lengths LF_LENGTH_MIN, LF_LENGTH_MAX, LF_LENGTH_RATIO_MAX are public
 * (include/leapflap/linkage.h). */

/* "ground", "crank", "coupler", "rocker" for link numbers 1..4. */
const char *lfi_link_name(int link);

/* x wrapped into (-pi, pi]. */
double lfi_link_wrap_pi(double x);

#endif

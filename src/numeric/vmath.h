/* SPDX-License-Identifier: MIT */
/* Elementary functions over arrays, for the strip kernel: out[i] = f(in[i])
 * for i < n. On x86-64 processors with AVX2 they are glibc's vector math
 * library (libmvec: four doubles per call, within 4 ulp of the exact value,
 * seven to eight times cheaper than libm's scalar atan2, sin and cos);
 * elsewhere libm's scalar functions. Every element goes through the same
 * function whatever n and its position (a short tail is padded to a full
 * vector), so a strip's result does not depend on how many strips are
 * evaluated together. Results differ in the last bits between the two
 * implementations, i.e. between machines with and without AVX2. */
#ifndef LF_VMATH_H
#define LF_VMATH_H

/* 1 when the vector implementation is in use on this machine. */
int lfi_num_vmath_vectorised(void);

void lfi_num_vatan2(int n, const double *y, const double *x, double *out);
void lfi_num_vsin(int n, const double *a, double *out);
void lfi_num_vcos(int n, const double *a, double *out);
void lfi_num_vexp(int n, const double *a, double *out);
void lfi_num_vlog(int n, const double *a, double *out);

#endif

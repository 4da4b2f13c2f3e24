/* SPDX-License-Identifier: MIT */
/* Array math on libmvec (x86-64 with AVX2) or libm (see vmath.h). */
#include "numeric/vmath.h"

#include <math.h>
#include <string.h>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(LF_NO_MVEC)
#define LF_VMATH_X86 1
#include <immintrin.h>

/* glibc's libmvec, AVX2 variants (x86_64 vector function ABI names); declared for the
 * AVX2 target, as their callers below are (clang refuses a 256-bit vector argument
 * across functions of different targets). */
#define LF_AVX2 __attribute__((target("avx2")))
LF_AVX2 __m256d _ZGVdN4vv_atan2(__m256d y, __m256d x);
LF_AVX2 __m256d _ZGVdN4v_sin(__m256d a);
LF_AVX2 __m256d _ZGVdN4v_cos(__m256d a);
LF_AVX2 __m256d _ZGVdN4v_exp(__m256d a);
LF_AVX2 __m256d _ZGVdN4v_log(__m256d a);

/* Four lanes at a time; the tail of 1-3 elements padded with @p pad. */
#define LF_VLOOP1(FN, pad)                                                                         \
    do {                                                                                           \
        int i = 0;                                                                                 \
        for (; i + 4 <= n; i += 4) {                                                               \
            _mm256_storeu_pd(out + i, FN(_mm256_loadu_pd(a + i)));                                 \
        }                                                                                          \
        if (i < n) {                                                                               \
            double ta[4] = {pad, pad, pad, pad}, to[4];                                            \
            memcpy(ta, a + i, sizeof(double) * (size_t)(n - i));                                   \
            _mm256_storeu_pd(to, FN(_mm256_loadu_pd(ta)));                                         \
            memcpy(out + i, to, sizeof(double) * (size_t)(n - i));                                 \
        }                                                                                          \
    } while (0)

LF_AVX2 static void v_atan2(int n, const double *y, const double *x, double *out)
{
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        _mm256_storeu_pd(out + i, _ZGVdN4vv_atan2(_mm256_loadu_pd(y + i), _mm256_loadu_pd(x + i)));
    }
    if (i < n) {
        double ty[4] = {0, 0, 0, 0}, tx[4] = {1, 1, 1, 1}, to[4];
        memcpy(ty, y + i, sizeof(double) * (size_t)(n - i));
        memcpy(tx, x + i, sizeof(double) * (size_t)(n - i));
        _mm256_storeu_pd(to, _ZGVdN4vv_atan2(_mm256_loadu_pd(ty), _mm256_loadu_pd(tx)));
        memcpy(out + i, to, sizeof(double) * (size_t)(n - i));
    }
}

LF_AVX2 static void v_sin(int n, const double *a, double *out)
{
    LF_VLOOP1(_ZGVdN4v_sin, 0.0);
}

LF_AVX2 static void v_cos(int n, const double *a, double *out)
{
    LF_VLOOP1(_ZGVdN4v_cos, 0.0);
}

LF_AVX2 static void v_exp(int n, const double *a, double *out)
{
    LF_VLOOP1(_ZGVdN4v_exp, 0.0);
}

LF_AVX2 static void v_log(int n, const double *a, double *out)
{
    LF_VLOOP1(_ZGVdN4v_log, 1.0);
}

int lfi_num_vmath_vectorised(void)
{
    /* glibc runs its AVX2 kernels only where FMA is usable too */
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 1 : 0;
}
#else
int lfi_num_vmath_vectorised(void)
{
    return 0;
}
#endif

void lfi_num_vatan2(int n, const double *y, const double *x, double *out)
{
#ifdef LF_VMATH_X86
    if (lfi_num_vmath_vectorised()) {
        v_atan2(n, y, x, out);
        return;
    }
#endif
    for (int i = 0; i < n; i++) {
        out[i] = atan2(y[i], x[i]);
    }
}

#ifdef LF_VMATH_X86
#define LF_VDISPATCH(vfn)                                                                          \
    if (lfi_num_vmath_vectorised()) {                                                              \
        vfn(n, a, out);                                                                            \
        return;                                                                                    \
    }
#else
#define LF_VDISPATCH(vfn)
#endif

void lfi_num_vsin(int n, const double *a, double *out)
{
    LF_VDISPATCH(v_sin)
    for (int i = 0; i < n; i++) {
        out[i] = sin(a[i]);
    }
}

void lfi_num_vcos(int n, const double *a, double *out)
{
    LF_VDISPATCH(v_cos)
    for (int i = 0; i < n; i++) {
        out[i] = cos(a[i]);
    }
}

void lfi_num_vexp(int n, const double *a, double *out)
{
    LF_VDISPATCH(v_exp)
    for (int i = 0; i < n; i++) {
        out[i] = exp(a[i]);
    }
}

void lfi_num_vlog(int n, const double *a, double *out)
{
    LF_VDISPATCH(v_log)
    for (int i = 0; i < n; i++) {
        out[i] = log(a[i]);
    }
}

/* SPDX-License-Identifier: MIT */
/* The project's vector arithmetic (src/ode/nvec_ops.c, both compilations) against SUNDIALS' own
 * N_Vector_Serial, bit for bit (a NaN matches any NaN): every operation, on
 * vectors of several lengths holding zeros of both signs, infinities,
 * negatives, tiny and huge values, with the scalars that select
 * N_Vector_Serial's special cases (+-1, a == b, a == -b, +-0) and with the
 * output aliasing either input. The integrators' results depend on
 * these being identical, not merely close. */
#include "lf_test.h"
#include "numeric/vmath.h"
#include "ode/nvec.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <sundials/sundials_context.h>

#define MAXN 64

/* deterministic values of both signs over many magnitudes, with exact zeros */
static void fill(double *v, int n, uint64_t seed)
{
    uint64_t s = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    for (int i = 0; i < n; i++) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        double u = (double)(s >> 11) / 9007199254740992.0; /* [0, 1) */
        int kind = (int)((s >> 3) % 8);
        if (kind == 0) {
            v[i] = 0.0;
        } else if (kind == 2 && i % 3 == 0) {
            v[i] = -0.0;
        } else if (kind == 2 && i % 3 == 1 && seed % 2 == 0) {
            v[i] = (s >> 9) % 2 ? INFINITY : -INFINITY;
        } else {
            v[i] = (u - 0.5) * pow(10.0, (double)((int)((s >> 7) % 13) - 6));
            if (kind == 1) {
                v[i] = -v[i] * 1e-3;
            }
        }
    }
}

typedef struct pair {
    N_Vector ref[3], ours[3]; /* x, y, z of N_Vector_Serial and of lfi_ode_nvec_new */
    int n;
} pair;

static void set(pair *p, int which, const double *v)
{
    memcpy(N_VGetArrayPointer(p->ref[which]), v, sizeof(double) * (size_t)p->n);
    memcpy(N_VGetArrayPointer(p->ours[which]), v, sizeof(double) * (size_t)p->n);
}

/* the same bits, or both NaN (a NaN's sign may differ: nvec.c multiplies by -1 where
 * N_Vector_Serial negates) */
static int same_double(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0 || (isnan(a) && isnan(b));
}

static int same(pair *p, int which)
{
    const double *a = N_VGetArrayPointer(p->ref[which]), *b = N_VGetArrayPointer(p->ours[which]);
    for (int i = 0; i < p->n; i++) {
        if (!same_double(a[i], b[i])) {
            return 0;
        }
    }
    return 1;
}

/* reset x, y, z of both from the same data */
static void reset(pair *p, uint64_t seed)
{
    double v[MAXN];
    for (int k = 0; k < 3; k++) {
        fill(v, p->n, seed + (uint64_t)k);
        set(p, k, v);
    }
}

static void check_linear_sum(pair *p, uint64_t seed)
{
    static const double coef[] = {1.0, -1.0, 0.0, -0.0, 2.5, -2.5, 0.3, -0.3, 1e-7};
    const int nc = (int)(sizeof coef / sizeof coef[0]);
    for (int i = 0; i < nc; i++) {
        for (int j = 0; j < nc; j++) {
            double a = coef[i], b = coef[j];
            /* z = a x + b y; then the aliased forms y = a x + b y and x = a x + b y */
            for (int alias = 0; alias < 3; alias++) {
                reset(p, seed);
                N_Vector *r = p->ref, *o = p->ours;
                int out = alias == 0 ? 2 : (alias == 1 ? 1 : 0);
                N_VLinearSum(a, r[0], b, r[1], r[out]);
                N_VLinearSum(a, o[0], b, o[1], o[out]);
                LF_CHECK(same(p, out));
            }
        }
    }
}

static void check_elementwise(pair *p, uint64_t seed)
{
    N_Vector *r = p->ref, *o = p->ours;
    static const double scal[] = {1.0, -1.0, 0.0, 3.75, -1e-9};
    for (int k = 0; k < 5; k++) {
        double c = scal[k];
        reset(p, seed);
        N_VScale(c, r[0], r[2]);
        N_VScale(c, o[0], o[2]);
        LF_CHECK(same(p, 2));
        N_VScale(c, r[0], r[0]); /* in place */
        N_VScale(c, o[0], o[0]);
        LF_CHECK(same(p, 0));
        N_VConst(c, r[2]);
        N_VConst(c, o[2]);
        LF_CHECK(same(p, 2));
        reset(p, seed);
        N_VAddConst(r[0], c, r[2]);
        N_VAddConst(o[0], c, o[2]);
        LF_CHECK(same(p, 2));
        N_VCompare(fabs(c), r[0], r[2]);
        N_VCompare(fabs(c), o[0], o[2]);
        LF_CHECK(same(p, 2));
    }
    reset(p, seed);
    N_VProd(r[0], r[1], r[2]);
    N_VProd(o[0], o[1], o[2]);
    LF_CHECK(same(p, 2));
    N_VDiv(r[0], r[1], r[2]); /* zeros in y: inf and nan, compared as bits */
    N_VDiv(o[0], o[1], o[2]);
    LF_CHECK(same(p, 2));
    N_VAbs(r[0], r[2]);
    N_VAbs(o[0], o[2]);
    LF_CHECK(same(p, 2));
    N_VInv(r[1], r[2]);
    N_VInv(o[1], o[2]);
    LF_CHECK(same(p, 2));
    reset(p, seed);
    LF_CHECK(N_VInvTest(r[1], r[2]) == N_VInvTest(o[1], o[2]));
    LF_CHECK(same(p, 2));
    reset(p, seed);
    LF_CHECK(N_VConstrMask(r[0], r[1], r[2]) == N_VConstrMask(o[0], o[1], o[2]));
    LF_CHECK(same(p, 2));
}

static void check_reductions(pair *p, uint64_t seed)
{
    N_Vector *r = p->ref, *o = p->ours;
    reset(p, seed);
    LF_CHECK(same_double(N_VDotProd(r[0], r[1]), N_VDotProd(o[0], o[1])));
    LF_CHECK(same_double(N_VMaxNorm(r[0]), N_VMaxNorm(o[0])));
    LF_CHECK(same_double(N_VWrmsNorm(r[0], r[1]), N_VWrmsNorm(o[0], o[1])));
    LF_CHECK(same_double(N_VWrmsNormMask(r[0], r[1], r[2]), N_VWrmsNormMask(o[0], o[1], o[2])));
    LF_CHECK(same_double(N_VMin(r[0]), N_VMin(o[0])));
    LF_CHECK(same_double(N_VWL2Norm(r[0], r[1]), N_VWL2Norm(o[0], o[1])));
    LF_CHECK(same_double(N_VL1Norm(r[0]), N_VL1Norm(o[0])));
    LF_CHECK(same_double(N_VMinQuotient(r[0], r[1]), N_VMinQuotient(o[0], o[1])));
    LF_CHECK(same_double(N_VWSqrSumLocal(r[0], r[1]), N_VWSqrSumLocal(o[0], o[1])));
    LF_CHECK(
        same_double(N_VWSqrSumMaskLocal(r[0], r[1], r[2]), N_VWSqrSumMaskLocal(o[0], o[1], o[2])));
    /* fused operations (disabled in both: SUNDIALS composes them of the above) */
    double c[3] = {0.5, -1.0, 2.0};
    N_VLinearCombination(3, c, r, r[2]);
    N_VLinearCombination(3, c, o, o[2]);
    LF_CHECK(same(p, 2));
    reset(p, seed);
    N_Vector ry[2] = {r[1], r[2]}, oy[2] = {o[1], o[2]};
    N_VScaleAddMulti(2, c, r[0], ry, ry);
    N_VScaleAddMulti(2, c, o[0], oy, oy);
    LF_CHECK(same(p, 1) && same(p, 2));
}

static void against_serial(int avx2)
{
    SUNContext ctx = NULL;
    LF_CHECK(SUNContext_Create(NULL, &ctx) == 0);
    static const int lengths[] = {1, 2, 7, 23, 64};
    for (int li = 0; li < 5; li++) {
        pair p = {{NULL}, {NULL}, lengths[li]};
        N_Vector r0 = N_VNew_Serial(p.n, ctx), o0 = lfi_ode_nvec_new_variant(p.n, ctx, avx2);
        LF_CHECK(r0 && o0);
        if (!r0 || !o0) {
            break;
        }
        /* clones carry the operations (CVODE makes its vectors by cloning) */
        for (int k = 0; k < 3; k++) {
            p.ref[k] = N_VClone(r0);
            p.ours[k] = N_VClone(o0);
        }
        LF_CHECK(p.ours[0]->ops->nvlinearsum == o0->ops->nvlinearsum);
        LF_CHECK(p.ours[0]->ops->nvlinearsum != r0->ops->nvlinearsum);
        LF_CHECK(N_VGetLength(p.ours[0]) == p.n);
        for (uint64_t seed = 1; seed <= 6; seed++) {
            check_linear_sum(&p, seed);
            check_elementwise(&p, seed);
            check_reductions(&p, seed);
        }
        for (int k = 0; k < 3; k++) {
            N_VDestroy(p.ref[k]);
            N_VDestroy(p.ours[k]);
        }
        N_VDestroy(r0);
        N_VDestroy(o0);
    }
    SUNContext_Free(&ctx);
}

/* both compilations of the operations (src/ode/nvec_ops.c) */
static void test_against_serial(void)
{
    against_serial(0);
#ifdef LF_AVX2_VARIANTS
    if (lfi_num_vmath_vectorised()) {
        against_serial(1);
    } else {
        printf("  (no AVX2+FMA on this processor: the AVX2 operations are not run here)\n");
    }
#endif
}

int main(void)
{
    LF_RUN(test_against_serial);
    LF_TEST_MAIN_END();
}

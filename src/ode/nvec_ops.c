/* SPDX-License-Identifier: MIT */
/* The arithmetic of the project's serial N_Vectors (nvec.h). Compiled twice,
 * like the strip kernel: as it is (lfi_ode_nvec_set_ops_generic) and, on x86-64,
 * by nvec_ops_avx2.c with -mavx2 (lfi_ode_nvec_set_ops_avx2); nvec.c chooses at
 * run time. Both give the same bits (element-wise operations, no FMA
 * contraction, sums in element order).
 *
 * Each operation computes exactly what N_Vector_Serial 6.4.1 computes, element
 * by element with the same roundings, so that results do not change, only the
 * time (for every value but NaN, whose sign bit may differ where N_Vector_Serial
 * negates and this multiplies by -1); tests/test_nvec.c compares both
 * compilations with N_Vector_Serial bit for bit, including its special cases
 * (unit coefficients, a == b, a == -b, aliased arguments). The fused and
 * vector-array operations stay disabled, as they are by default in
 * N_Vector_Serial, so CVODE composes them of these. */
#include "ode/nvec.h"

#include <float.h>
#include <math.h>

#ifndef LF_NVEC_SUFFIX
#define LF_NVEC_SUFFIX _generic
#endif
#define LF_NV_CAT2(a, b) a##b
#define LF_NV_CAT(a, b) LF_NV_CAT2(a, b)

/* No fused multiply-add: N_Vector_Serial's a x + b y rounds twice (also
 * -ffp-contract=off in CMakeLists.txt). */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

static inline double *nv_data(N_Vector v)
{
    return NV_DATA_S(v);
}

static inline long nv_len(N_Vector v)
{
    return (long)NV_LENGTH_S(v);
}

/* z = a x + b y. N_Vector_Serial's special cases all reduce to that formula
 * (multiplying by +-1 is exact) except a == b and a == -b away from +-1,
 * which it computes as a (x + y) and a (x - y). */
static void nv_linearsum(double a, N_Vector x, double b, N_Vector y, N_Vector z)
{
    const double *xd = nv_data(x), *yd = nv_data(y);
    double *zd = nv_data(z);
    const long n = nv_len(z);
    int unit = a == 1.0 || a == -1.0 || b == 1.0 || b == -1.0;
    if (!unit && a == b) {
        for (long i = 0; i < n; i++)
            zd[i] = a * (xd[i] + yd[i]);
    } else if (!unit && a == -b) {
        for (long i = 0; i < n; i++)
            zd[i] = a * (xd[i] - yd[i]);
    } else {
        for (long i = 0; i < n; i++)
            zd[i] = (a * xd[i]) + (b * yd[i]);
    }
}

static void nv_const(double c, N_Vector z)
{
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = c;
}

static void nv_prod(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = nv_data(x), *yd = nv_data(y);
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = xd[i] * yd[i];
}

static void nv_div(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = nv_data(x), *yd = nv_data(y);
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = xd[i] / yd[i];
}

/* z = c x (copying and negating are the same product bit for bit) */
static void nv_scale(double c, N_Vector x, N_Vector z)
{
    const double *xd = nv_data(x);
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = c * xd[i];
}

static void nv_abs(N_Vector x, N_Vector z)
{
    const double *xd = nv_data(x);
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = fabs(xd[i]);
}

static void nv_inv(N_Vector x, N_Vector z)
{
    const double *xd = nv_data(x);
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = 1.0 / xd[i];
}

static void nv_addconst(N_Vector x, double b, N_Vector z)
{
    const double *xd = nv_data(x);
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = xd[i] + b;
}

static double nv_dotprod(N_Vector x, N_Vector y)
{
    const double *xd = nv_data(x), *yd = nv_data(y);
    double sum = 0.0;
    for (long i = 0, n = nv_len(x); i < n; i++)
        sum += xd[i] * yd[i];
    return sum;
}

static double nv_maxnorm(N_Vector x)
{
    const double *xd = nv_data(x);
    double max = 0.0;
    for (long i = 0, n = nv_len(x); i < n; i++)
        if (fabs(xd[i]) > max)
            max = fabs(xd[i]);
    return max;
}

static double nv_wsqrsum(N_Vector x, N_Vector w)
{
    const double *xd = nv_data(x), *wd = nv_data(w);
    double sum = 0.0;
    for (long i = 0, n = nv_len(x); i < n; i++) {
        double p = xd[i] * wd[i];
        sum += p * p;
    }
    return sum;
}

static double nv_wsqrsummask(N_Vector x, N_Vector w, N_Vector id)
{
    const double *xd = nv_data(x), *wd = nv_data(w), *idd = nv_data(id);
    double sum = 0.0;
    for (long i = 0, n = nv_len(x); i < n; i++) {
        if (idd[i] > 0.0) {
            double p = xd[i] * wd[i];
            sum += p * p;
        }
    }
    return sum;
}

static double nv_wrmsnorm(N_Vector x, N_Vector w)
{
    return sqrt(nv_wsqrsum(x, w) / (double)nv_len(x));
}

static double nv_wrmsnormmask(N_Vector x, N_Vector w, N_Vector id)
{
    return sqrt(nv_wsqrsummask(x, w, id) / (double)nv_len(x));
}

static double nv_min(N_Vector x)
{
    const double *xd = nv_data(x);
    double min = xd[0];
    for (long i = 1, n = nv_len(x); i < n; i++)
        if (xd[i] < min)
            min = xd[i];
    return min;
}

static double nv_wl2norm(N_Vector x, N_Vector w)
{
    return sqrt(nv_wsqrsum(x, w));
}

static double nv_l1norm(N_Vector x)
{
    const double *xd = nv_data(x);
    double sum = 0.0;
    for (long i = 0, n = nv_len(x); i < n; i++)
        sum += fabs(xd[i]);
    return sum;
}

static void nv_compare(double c, N_Vector x, N_Vector z)
{
    const double *xd = nv_data(x);
    double *zd = nv_data(z);
    for (long i = 0, n = nv_len(z); i < n; i++)
        zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0;
}

static sunbooleantype nv_invtest(N_Vector x, N_Vector z)
{
    const double *xd = nv_data(x);
    double *zd = nv_data(z);
    sunbooleantype ok = SUNTRUE;
    for (long i = 0, n = nv_len(x); i < n; i++) {
        if (xd[i] == 0.0)
            ok = SUNFALSE;
        else
            zd[i] = 1.0 / xd[i];
    }
    return ok;
}

static sunbooleantype nv_constrmask(N_Vector c, N_Vector x, N_Vector m)
{
    const double *cd = nv_data(c), *xd = nv_data(x);
    double *md = nv_data(m);
    int violated = 0;
    for (long i = 0, n = nv_len(x); i < n; i++) {
        md[i] = 0.0;
        if (cd[i] == 0.0)
            continue;
        if ((fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) ||
            (fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0)) {
            md[i] = 1.0;
            violated = 1;
        }
    }
    return violated ? SUNFALSE : SUNTRUE;
}

static double nv_minquotient(N_Vector num, N_Vector den)
{
    const double *nd = nv_data(num), *dd = nv_data(den);
    double min = DBL_MAX;
    int first = 1;
    for (long i = 0, n = nv_len(num); i < n; i++) {
        if (dd[i] == 0.0)
            continue;
        double q = nd[i] / dd[i];
        if (first) {
            min = q;
            first = 0;
        } else {
            min = min < q ? min : q; /* SUNMIN: a tie (+0 against -0) takes q */
        }
    }
    return min;
}

void LF_NV_CAT(lfi_ode_nvec_set_ops, LF_NVEC_SUFFIX)(N_Vector_Ops o)
{
    o->nvlinearsum = nv_linearsum;
    o->nvconst = nv_const;
    o->nvprod = nv_prod;
    o->nvdiv = nv_div;
    o->nvscale = nv_scale;
    o->nvabs = nv_abs;
    o->nvinv = nv_inv;
    o->nvaddconst = nv_addconst;
    o->nvdotprod = nv_dotprod;
    o->nvmaxnorm = nv_maxnorm;
    o->nvwrmsnorm = nv_wrmsnorm;
    o->nvwrmsnormmask = nv_wrmsnormmask;
    o->nvmin = nv_min;
    o->nvwl2norm = nv_wl2norm;
    o->nvl1norm = nv_l1norm;
    o->nvcompare = nv_compare;
    o->nvinvtest = nv_invtest;
    o->nvconstrmask = nv_constrmask;
    o->nvminquotient = nv_minquotient;
    o->nvdotprodlocal = nv_dotprod;
    o->nvmaxnormlocal = nv_maxnorm;
    o->nvminlocal = nv_min;
    o->nvl1normlocal = nv_l1norm;
    o->nvinvtestlocal = nv_invtest;
    o->nvconstrmasklocal = nv_constrmask;
    o->nvminquotientlocal = nv_minquotient;
    o->nvwsqrsumlocal = nv_wsqrsum;
    o->nvwsqrsummasklocal = nv_wsqrsummask;
}

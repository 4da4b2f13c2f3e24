/* SPDX-License-Identifier: MIT */
/* The array functions of numeric/vmath.h against libm (within 4 ulp, libmvec's
 * documented bound), the independence of each element's result from the
 * array's length and its position in it, and the strip kernel's batch
 * functions against its one-strip functions, bit for bit. */
#include "aero/aero_internal.h"
#include "lf_test.h"
#include "numeric/vmath.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define N 203

/* |a - b| in units of the last place of b */
static double ulps(double a, double b)
{
    if (a == b) {
        return 0;
    }
    double u = nextafter(fabs(b), INFINITY) - fabs(b);
    return fabs(a - b) / u;
}

static void test_against_libm(void)
{
    double x[N], y[N], pos[N], r[N];
    for (int i = 0; i < N; i++) {
        x[i] = 7.0 * sin(0.731 * i + 0.2) * (i % 5 == 0 ? 1e-3 : 1.0);
        y[i] = 3.0 * cos(1.37 * i) - (i % 7 == 0 ? 2.0 : 0.0);
        pos[i] = 1e-6 + fabs(x[i]) * 1e3;
    }
    x[0] = 0.0;
    y[1] = 0.0;
    double worst[5] = {0};
    lf_vatan2(N, y, x, r);
    for (int i = 0; i < N; i++) {
        worst[0] = fmax(worst[0], ulps(r[i], atan2(y[i], x[i])));
    }
    lf_vsin(N, x, r);
    for (int i = 0; i < N; i++) {
        worst[1] = fmax(worst[1], fabs(r[i] - sin(x[i])) <= 1e-300 ? 0 : ulps(r[i], sin(x[i])));
    }
    lf_vcos(N, x, r);
    for (int i = 0; i < N; i++) {
        worst[2] = fmax(worst[2], ulps(r[i], cos(x[i])));
    }
    lf_vexp(N, x, r);
    for (int i = 0; i < N; i++) {
        worst[3] = fmax(worst[3], ulps(r[i], exp(x[i])));
    }
    lf_vlog(N, pos, r);
    for (int i = 0; i < N; i++) {
        worst[4] = fmax(worst[4], ulps(r[i], log(pos[i])));
    }
    printf("vmath (%s): largest difference from libm in ulp: atan2 %g, sin %g, cos %g, exp %g, "
           "log %g\n",
           lf_vmath_vectorised() ? "libmvec AVX2" : "libm", worst[0], worst[1], worst[2], worst[3],
           worst[4]);
    for (int k = 0; k < 5; k++) {
        LF_CHECK(worst[k] <= 4.0);
    }
    /* special values keep their meaning */
    double a[4] = {0.0, 1.0, -1.0, 0.5}, o[4];
    lf_vlog(1, a + 1, o);
    LF_CHECK(o[0] == 0.0);
    lf_vexp(1, a, o);
    LF_CHECK(o[0] == 1.0);
    double yy[3] = {0.0, 1.0, -1.0}, xx[3] = {1.0, 0.0, 0.0};
    lf_vatan2(3, yy, xx, o);
    LF_CHECK(o[0] == 0.0);
    LF_CHECK_NEAR(o[1], M_PI / 2, 1e-15);
    LF_CHECK_NEAR(o[2], -M_PI / 2, 1e-15);
}

/* each element's value whatever the length of the array and the offset in it */
static void test_position_independent(void)
{
    double x[N], y[N], full[N], part[N];
    for (int i = 0; i < N; i++) {
        x[i] = 0.1 + 2.9 * fabs(sin(0.37 * i));
        y[i] = cos(0.91 * i);
    }
    lf_vatan2(N, y, x, full);
    for (int off = 0; off < 9; off++) {
        for (int n = 1; off + n <= 20; n++) {
            lf_vatan2(n, y + off, x + off, part);
            LF_CHECK(memcmp(part, full + off, sizeof(double) * (size_t)n) == 0);
        }
    }
    lf_vsin(N, x, full);
    for (int n = 1; n <= 9; n++) {
        lf_vsin(n, x + 3, part);
        LF_CHECK(memcmp(part, full + 3, sizeof(double) * (size_t)n) == 0);
    }
    lf_vlog(N, x, full);
    for (int n = 1; n <= 9; n++) {
        lf_vlog(n, x + 5, part);
        LF_CHECK(memcmp(part, full + 5, sizeof(double) * (size_t)n) == 0);
    }
}

/* lfa_strips_pre/post on 40 strips (three blocks) equal lfa_strip_pre/post strip by strip */
static void test_batch_equals_single(void)
{
    lf_air_def air;
    lf_mst_def mst;
    lf_air_default(&air);
    lf_mst_default(&mst);
    lfa_consts k;
    lfa_consts_init(&k, &air, &mst, 4.8);
    LF_CHECK(k.ext == 1);
    enum { NS = 40 };
    double c[NS], X[NS], thdd[NS];
    lfa_kin s[NS];
    lfa_trig tr[NS];
    for (int i = 0; i < NS; i++) {
        c[i] = 0.05 + 0.004 * i;
        X[i] = i % 3 == 0 ? 1.0 : 0.1 * i - 0.3; /* some outside [0, 1]: clamped */
        lfa_kin ki = {6.0 + 0.3 * i,        2 * LFA_PI * 15,    0.1, 0.12,
                      0.12 + 0.02 * sin(i), 3.0 * cos(i),       0,   1.5,
                      -2.0 + 0.4 * i,       30.0 * sin(0.5 * i)};
        s[i] = ki;
        double d = ki.theta - ki.theta_a;
        lfa_trig t = {cos(ki.theta), sin(ki.theta), cos(d), sin(d)};
        tr[i] = t;
        thdd[i] = 50.0 * cos(0.7 * i);
    }
    lfa_pre pb[NS], p1;
    lfa_strip ob[NS], o1;
    lfa_strips_pre(&k, NS, c, 0.02, s, tr, X, pb);
    lfa_strips_post(&k, NS, pb, thdd, ob);
    for (int i = 0; i < NS; i++) {
        lfa_strip_pre(&k, c[i], 0.02, &s[i], &tr[i], &X[i], &p1);
        lfa_strip_post(&k, &p1, thdd[i], &o1);
        LF_CHECK(memcmp(&p1, &pb[i], offsetof(lfa_pre, has_state)) == 0);
        LF_CHECK(p1.has_state == pb[i].has_state);
        LF_CHECK(memcmp(&o1, &ob[i], sizeof o1) == 0);
    }
}

int main(void)
{
    LF_RUN(test_against_libm);
    LF_RUN(test_position_independent);
    LF_RUN(test_batch_equals_single);
    LF_TEST_MAIN_END();
}

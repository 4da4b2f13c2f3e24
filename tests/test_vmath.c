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
    lfi_num_vatan2(N, y, x, r);
    for (int i = 0; i < N; i++) {
        worst[0] = fmax(worst[0], ulps(r[i], atan2(y[i], x[i])));
    }
    lfi_num_vsin(N, x, r);
    for (int i = 0; i < N; i++) {
        worst[1] = fmax(worst[1], fabs(r[i] - sin(x[i])) <= 1e-300 ? 0 : ulps(r[i], sin(x[i])));
    }
    lfi_num_vcos(N, x, r);
    for (int i = 0; i < N; i++) {
        worst[2] = fmax(worst[2], ulps(r[i], cos(x[i])));
    }
    lfi_num_vexp(N, x, r);
    for (int i = 0; i < N; i++) {
        worst[3] = fmax(worst[3], ulps(r[i], exp(x[i])));
    }
    lfi_num_vlog(N, pos, r);
    for (int i = 0; i < N; i++) {
        worst[4] = fmax(worst[4], ulps(r[i], log(pos[i])));
    }
    printf("vmath (%s): largest difference from libm in ulp: atan2 %g, sin %g, cos %g, exp %g, "
           "log %g\n",
           lfi_num_vmath_vectorised() ? "libmvec AVX2" : "libm", worst[0], worst[1], worst[2],
           worst[3], worst[4]);
    for (int k = 0; k < 5; k++) {
        LF_CHECK(worst[k] <= 4.0);
    }
    /* special values keep their meaning */
    double a[4] = {0.0, 1.0, -1.0, 0.5}, o[4];
    lfi_num_vlog(1, a + 1, o);
    LF_CHECK(o[0] == 0.0);
    lfi_num_vexp(1, a, o);
    LF_CHECK(o[0] == 1.0);
    double yy[3] = {0.0, 1.0, -1.0}, xx[3] = {1.0, 0.0, 0.0};
    lfi_num_vatan2(3, yy, xx, o);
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
    lfi_num_vatan2(N, y, x, full);
    for (int off = 0; off < 9; off++) {
        for (int n = 1; off + n <= 20; n++) {
            lfi_num_vatan2(n, y + off, x + off, part);
            LF_CHECK(memcmp(part, full + off, sizeof(double) * (size_t)n) == 0);
        }
    }
    lfi_num_vsin(N, x, full);
    for (int n = 1; n <= 9; n++) {
        lfi_num_vsin(n, x + 3, part);
        LF_CHECK(memcmp(part, full + 3, sizeof(double) * (size_t)n) == 0);
    }
    lfi_num_vlog(N, x, full);
    for (int n = 1; n <= 9; n++) {
        lfi_num_vlog(n, x + 5, part);
        LF_CHECK(memcmp(part, full + 5, sizeof(double) * (size_t)n) == 0);
    }
}

/* 40 strips (three blocks of up to LFI_AERO_BLOCK) of varied kinematics, states (some outside
 * [0, 1]: clamped) and pitch accelerations. */
enum { NS = 40 };
typedef struct strips40 {
    double c[NS], X[NS];
    lfi_aero_kin s[NS];
    lfi_aero_trig tr[NS];
} strips40;

/* @p degenerate: every fifth strip of the extension's edge cases instead: at rest in still
 * air (U = 0 and no motion: no relative flow at all), or pitched so far (theta_bar = 3
 * rad) that the dynamic flow angle needs the wrap into (-pi, pi]. */
static void make_strips(strips40 *t, int degenerate)
{
    for (int i = 0; i < NS; i++) {
        t->c[i] = 0.05 + 0.004 * i;
        t->X[i] = i % 3 == 0 ? 1.0 : 0.1 * i - 0.3;
        lfi_aero_kin ki = {
            6.0 + 0.3 * i, 2 * LFI_AERO_PI * 15, 0.1, 0.12,           0.12 + 0.02 * sin(i),
            3.0 * cos(i),  50.0 * cos(0.7 * i),  1.5, -2.0 + 0.4 * i, 30.0 * sin(0.5 * i)};
        if (degenerate && i % 5 == 1) {
            lfi_aero_kin still = {0, 2 * LFI_AERO_PI * 15, 0.1, 0.12, 0.12, 0, 0, 0, 0, 0};
            ki = still;
        } else if (degenerate && i % 5 == 3) {
            ki.theta_bar = 3.0;
            ki.theta = 3.0 + 0.02 * sin(i);
        }
        t->s[i] = ki;
        double d = ki.theta - ki.theta_a;
        lfi_aero_trig tr = {cos(ki.theta), sin(ki.theta), cos(d), sin(d)};
        t->tr[i] = tr;
    }
}

/* The kernel's constants for AR 4.8: the defaults in either model, or (variant 1-5) the
 * extension with one term switched to its other branch. */
enum { NVARIANT = 6 };
static void kernel_consts_variant(lfi_aero_consts *k, int dynamic_stall, int variant)
{
    lf_air_def air;
    lf_mst_def mst;
    lf_air_default(&air);
    lf_mst_default(&mst);
    mst.dynamic_stall = dynamic_stall;
    if (variant == 1) {
        mst.stall_width_rad = 0; /* DeLaurier's switch */
    } else if (variant == 2) {
        mst.tau1 = 0; /* quasi-static separation: no states */
    } else if (variant == 3) {
        mst.tau2 = 0; /* no rate lag */
    } else if (variant == 4) {
        mst.cdf_coef = 0; /* no friction */
    } else if (variant == 5) {
        mst.finite_ar_cd90 = 0; /* 2-D post-stall normal force */
    }
    lfi_aero_consts_init(k, &air, &mst, 4.8);
    LF_CHECK(k->ext == dynamic_stall);
}

static void kernel_consts(lfi_aero_consts *k, int dynamic_stall)
{
    kernel_consts_variant(k, dynamic_stall, 0);
}

/* lfi_aero_strips_eval on 40 strips (three blocks) equals lfi_aero_strip_eval strip by strip: a
 * strip's result does not depend on the block's length or its position in it */
static void test_batch_equals_single(void)
{
    for (int ds = 0; ds <= 1; ds++) {
        lfi_aero_consts k;
        kernel_consts(&k, ds);
        strips40 t;
        make_strips(&t, 0);
        lfi_aero_strip ob[NS], o1;
        lfi_aero_strips_eval(&k, NS, t.c, 0.02, t.s, t.tr, t.X, ob);
        for (int i = 0; i < NS; i++) {
            lfi_aero_strip_eval(&k, t.c[i], 0.02, &t.s[i], &t.X[i], &o1);
            LF_CHECK(memcmp(&o1, &ob[i], sizeof o1) == 0);
            LF_CHECK(isfinite(o1.power) && isfinite(o1.comp[LF_STRIP_DN]));
        }
    }
}

/* Both compilations of the kernel on one block of m strips (starting at strip m of @p t,
 * so that each length mixes other strips); 1 when every field agrees bit for bit. */
static int blocks_agree(const lfi_aero_consts *k, const strips40 *t, int m, int withx)
{
    int same = 1;
#ifdef LF_AVX2_VARIANTS
    lfi_aero_blk b1, b2;
    lfi_aero_blk_out o1, o2;
    double thdd[LFI_AERO_BLOCK];
    memset(&b1, 0, sizeof b1);
    memset(&o1, 0, sizeof o1);
    memset(&o2, 0, sizeof o2);
    b1.n = m;
    b1.dy = 0.02;
    for (int i = 0; i < m; i++) {
        int j = (i * 7 + m) % NS;
        lfi_aero_blk_set(&b1, i, t->c[j], &t->s[j], &t->tr[j]);
        thdd[i] = t->s[j].thetaddot;
    }
    b2 = b1;
    const double *X = withx ? t->X + m : NULL;
    if (k->ext) {
        lfi_aero_blk_pre_generic(k, &b1, X);
        lfi_aero_blk_pre_avx2(k, &b2, X);
    }
    same = same && memcmp(&b1, &b2, sizeof b1) == 0;
    lfi_aero_blk_post_generic(k, &b1, thdd, &o1);
    lfi_aero_blk_post_avx2(k, &b1, thdd, &o2);
    const lfi_aero_blk_frame f = {cos(0.3), sin(0.3), cos(0.1), sin(0.1), 0.25};
    lfi_aero_blk_wing_generic(k, &f, &b1, t->c, &o1);
    lfi_aero_blk_wing_avx2(k, &f, &b1, t->c, &o2);
    same = same && memcmp(&o1, &o2, sizeof o1) == 0;
#else
    (void)k;
    (void)t;
    (void)m;
    (void)withx;
#endif
    return same;
}

/* The kernel's AVX2 compilation gives the same bits as the baseline one, on every field of
 * the first part and of the results (strip_block.c): both models; in the extension each
 * term's other branch (a step separation curve, no states, no rate lag, no friction, the
 * 2-D post-stall force) and the edge-case strips; with and without states; blocks of every
 * length. */
static void test_avx2_equals_generic(void)
{
#ifdef LF_AVX2_VARIANTS
    if (!lfi_num_vmath_vectorised()) {
        printf("  (no AVX2+FMA on this processor: the AVX2 kernel is not run here)\n");
        return;
    }
    long compared = 0;
    for (int ds = 0; ds <= 1; ds++) {
        for (int v = 0; v < (ds ? NVARIANT : 1); v++) {
            lfi_aero_consts k;
            kernel_consts_variant(&k, ds, v);
            strips40 t;
            make_strips(&t, ds); /* DeLaurier's model divides by U: no strips at rest */
            for (int withx = 0; withx <= ds; withx++) {
                for (int m = 1; m <= LFI_AERO_BLOCK; m++) {
                    LF_CHECK(blocks_agree(&k, &t, m, withx));
                    compared++;
                }
            }
        }
    }
    LF_CHECK(compared == (1 + NVARIANT * 2) * LFI_AERO_BLOCK);
#else
    printf("  (built without the AVX2 kernel)\n");
#endif
}

/* The extension on its edge-case strips (at rest in still air, a flow angle that needs the
 * wrap) gives finite loads in every variant, a strip at rest in still air none, and in
 * blocks what it gives one strip at a time. (Its
 * exception flags are not checked: the vectorised loops compute values they then do not
 * choose, docs/numerics.md.) */
static void test_edge_strips(void)
{
    for (int v = 0; v < NVARIANT; v++) {
        lfi_aero_consts k;
        kernel_consts_variant(&k, 1, v);
        strips40 t;
        make_strips(&t, 1);
        lfi_aero_strip o[NS];
        lfi_aero_strips_eval(&k, NS, t.c, 0.02, t.s, t.tr, t.X, o);
        for (int i = 0; i < NS; i++) {
            LF_CHECK(isfinite(o[i].power) && isfinite(o[i].comp[LF_STRIP_DN]) &&
                     isfinite(o[i].dfx) && isfinite(o[i].couple) && isfinite(o[i].alpha_le));
        }
        LF_CHECK(o[1].comp[LF_STRIP_DN] == 0 && o[1].dfx == 0 && o[1].power == 0);
        /* in blocks exactly as one at a time, the edge cases included */
        for (int i = 0; i < NS; i++) {
            lfi_aero_strip o1;
            lfi_aero_strip_eval(&k, t.c[i], 0.02, &t.s[i], &t.X[i], &o1);
            LF_CHECK(memcmp(&o1, &o[i], sizeof o1) == 0);
        }
    }
}

int main(void)
{
    LF_RUN(test_against_libm);
    LF_RUN(test_position_independent);
    LF_RUN(test_batch_equals_single);
    LF_RUN(test_avx2_equals_generic);
    LF_RUN(test_edge_strips);
    LF_TEST_MAIN_END();
}

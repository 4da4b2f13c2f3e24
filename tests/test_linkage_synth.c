/* SPDX-License-Identifier: MIT */
/* Precision-point synthesis against the worked examples of spec §1.4 and
 * §2.4 (E2 round trip, E3 sign case, E4, Chebyshev, M1 dyads, M2 inversion),
 * cross-checks between the three motion-generation methods, defects,
 * property tests on random linkages, and bad input. */
#include <math.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "lf_test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static const lf_fourbar E1 = {6.0, 2.0, 7.0, 9.0};

static unsigned long rng_state = 987654321u;
static double urand(double lo, double hi)
{
    rng_state = rng_state * 6364136223846793005ul + 1442695040888963407ul;
    return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

static double wrap(double x)
{
    return remainder(x, 2 * PI);
}

/* E2: Freudenstein round trip on the E1 linkage, and the convention switch. */
static void test_e2_round_trip(void)
{
    double t2[3] = {20 * DEG, 45 * DEG, 70 * DEG}, t4[3];
    const double printed[3] = {121.6967, 112.4337, 109.4723}; /* spec E2 */
    for (int j = 0; j < 3; j++) {
        lf_fourbar_kin k;
        LF_CHECK(lf_fourbar_position(&E1, LF_BRANCH_OPEN, t2[j], &k, NULL) == LF_OK);
        t4[j] = k.theta_rad[LF_ROCKER];
        LF_CHECK_NEAR(t4[j] / DEG, printed[j], 1e-4);
    }
    lf_fgen g;
    lf_error err;
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 6.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    LF_CHECK_NEAR(g.K1, 3.0, 1e-9);
    LF_CHECK_NEAR(g.K2, 2.0 / 3.0, 1e-9);
    LF_CHECK_NEAR(g.K3, 2.0, 1e-9);
    LF_CHECK_NEAR(g.fb.crank_m, 2.0, 1e-9);
    LF_CHECK_NEAR(g.fb.coupler_m, 7.0, 1e-9);
    LF_CHECK_NEAR(g.fb.rocker_m, 9.0, 1e-9);
    LF_CHECK(!g.crank_flipped && !g.rocker_flipped && !g.least_squares);
    LF_CHECK(g.branch == LF_BRANCH_OPEN);
    LF_CHECK(g.max_error_rad < 1e-9 && g.residual_rms < 1e-12);
    LF_CHECK(!g.defects.circuit && !g.defects.branch && !g.defects.order);
    /* with the printed (4-decimal) outputs: to 1e-4 */
    double t4p[3];
    for (int j = 0; j < 3; j++) {
        t4p[j] = printed[j] * DEG;
    }
    LF_CHECK(lf_fgen_synth(t2, t4p, 3, 6.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    LF_CHECK_NEAR(g.K1, 3.0, 1e-4);
    LF_CHECK_NEAR(g.fb.coupler_m, 7.0, 1e-3);
    /* Uicker form of the same linkage: (2/3, 3, -2) */
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 6.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    LF_CHECK_NEAR(g.K1U, 2.0 / 3.0, 1e-9);
    LF_CHECK_NEAR(g.K2U, 3.0, 1e-9);
    LF_CHECK_NEAR(g.K3U, -2.0, 1e-9);
    double r2, r3, r4;
    LF_CHECK(lf_fgen_uicker_lengths(2.0 / 3.0, 3.0, -2.0, 6.0, &r2, &r3, &r4, &err) == LF_OK);
    LF_CHECK_NEAR(r2, 2.0, 1e-12);
    LF_CHECK_NEAR(r3, 7.0, 1e-12);
    LF_CHECK_NEAR(r4, 9.0, 1e-12);
    /* output angles given in Uicker's datum (B->O4 = Norton + 180): same linkage */
    double t4u[3];
    for (int j = 0; j < 3; j++) {
        t4u[j] = t4[j] + PI;
    }
    LF_CHECK(lf_fgen_synth(t2, t4u, 3, 6.0, LF_FGEN_UICKER, &g, &err) == LF_OK);
    LF_CHECK_NEAR(g.K1, 3.0, 1e-9);
    LF_CHECK_NEAR(g.K3U, -2.0, 1e-9);
    LF_CHECK_NEAR(g.fb.coupler_m, 7.0, 1e-9);
    LF_CHECK(!g.rocker_flipped);
}

/* E3: Chebyshev points for log10 on [1, 2] and the sign case. */
static void test_e3_chebyshev_sign(void)
{
    double x[3];
    lf_error err;
    LF_CHECK(lf_chebyshev_points(1.0, 2.0, 3, x, &err) == LF_OK);
    LF_CHECK_NEAR(x[0], 1.0670, 5e-5);
    LF_CHECK_NEAR(x[1], 1.5000, 1e-12);
    LF_CHECK_NEAR(x[2], 1.9330, 5e-5);
    double t2[3], t4[3];
    for (int j = 0; j < 3; j++) {
        t2[j] = (45 + 60 * (x[j] - 1)) * DEG;
        t4[j] = (135 + 90 * log10(x[j]) / log10(2.0)) * DEG;
    }
    LF_CHECK_NEAR(t2[0] / DEG, 49.019, 5e-4);
    LF_CHECK_NEAR(t4[1] / DEG, 187.647, 5e-4);
    LF_CHECK_NEAR(t4[2] / DEG, 220.577, 5e-4);
    lf_fgen g;
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    LF_CHECK_NEAR(g.K1, 0.54029, 5e-6);
    LF_CHECK_NEAR(g.K2, -0.52069, 5e-6);
    LF_CHECK_NEAR(g.K3, 0.01567, 5e-6);
    LF_CHECK_NEAR(g.crank_signed_m, 1.85086, 5e-6);
    LF_CHECK_NEAR(g.rocker_signed_m, -1.92051, 5e-6);
    LF_CHECK_NEAR(g.fb.coupler_m, 2.86801, 5e-6);
    LF_CHECK(g.rocker_flipped && !g.crank_flipped);
    /* taking |c| before b^2 would give another coupler: the sign matters */
    double a = g.crank_signed_m, c = fabs(g.rocker_signed_m);
    double wrong = sqrt(a * a + c * c + 1 - 2 * a * c * g.K3);
    LF_CHECK(fabs(wrong - 2.86801) > 0.01);
    /* the flipped linkage really generates the function */
    LF_CHECK(g.branch >= 0 && g.max_error_rad < 1e-9);
    /* Uicker form on the same numbers: all lengths positive */
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1.0, LF_FGEN_UICKER, &g, &err) == LF_OK);
    LF_CHECK_NEAR(g.K1U, 0.52069, 5e-6);
    LF_CHECK_NEAR(g.K2U, 0.54029, 5e-6);
    LF_CHECK_NEAR(g.K3U, 0.01567, 5e-6);
    LF_CHECK_NEAR(g.fb.crank_m, 1.85086, 5e-6);
    LF_CHECK_NEAR(g.fb.coupler_m, 2.86801, 5e-6);
    LF_CHECK_NEAR(g.fb.rocker_m, 1.92051, 5e-6);
    LF_CHECK(!g.rocker_flipped && !g.crank_flipped);
    /* n = 5 Chebyshev: cos 18 deg, cos 54 deg */
    double x5[5];
    LF_CHECK(lf_chebyshev_points(-1, 1, 5, x5, &err) == LF_OK);
    LF_CHECK_NEAR(x5[0], -cos(18 * DEG), 1e-15);
    LF_CHECK_NEAR(x5[1], -cos(54 * DEG), 1e-15);
    LF_CHECK_NEAR(x5[2], 0.0, 1e-15);
}

/* E4: coordinate three positions (20, 35, 50) -> (35, 45, 60). */
static void test_e4(void)
{
    double t2[3] = {20 * DEG, 35 * DEG, 50 * DEG}, t4[3] = {35 * DEG, 45 * DEG, 60 * DEG};
    lf_fgen g;
    lf_error err;
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    LF_CHECK_NEAR(g.K1, 0.63992, 5e-6);
    LF_CHECK_NEAR(g.K2, 0.75146, 5e-6);
    LF_CHECK_NEAR(g.K3, 1.14788, 5e-6);
    LF_CHECK_NEAR(g.fb.crank_m, 1.56271, 5e-6);
    LF_CHECK_NEAR(g.fb.coupler_m, 0.66239, 5e-6);
    LF_CHECK_NEAR(g.fb.rocker_m, 1.33074, 5e-6);
}

/* Least squares: exact data are recovered; noisy data give the normal-equation
 * solution (an independent 3x3 Cramer solve). */
static void test_least_squares(void)
{
    double t2[7], t4[7], x[7];
    lf_error err;
    lf_chebyshev_points(10 * DEG, 80 * DEG, 7, x, &err);
    for (int j = 0; j < 7; j++) {
        lf_fourbar_kin k;
        t2[j] = x[j];
        lf_fourbar_position(&E1, LF_BRANCH_OPEN, t2[j], &k, NULL);
        t4[j] = k.theta_rad[LF_ROCKER];
    }
    lf_fgen g;
    LF_CHECK(lf_fgen_synth(t2, t4, 7, 6.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    LF_CHECK(g.least_squares);
    LF_CHECK_NEAR(g.fb.crank_m, 2.0, 1e-9);
    LF_CHECK_NEAR(g.fb.coupler_m, 7.0, 1e-9);
    LF_CHECK_NEAR(g.fb.rocker_m, 9.0, 1e-9);
    LF_CHECK(g.residual_rms < 1e-12);
    /* y = log10 x on [1, 2] with 6 points: not exactly generable */
    double xs[6];
    lf_chebyshev_points(1, 2, 6, xs, &err);
    for (int j = 0; j < 6; j++) {
        t2[j] = (45 + 60 * (xs[j] - 1)) * DEG;
        t4[j] = (135 + 90 * log10(xs[j]) / log10(2.0)) * DEG;
    }
    LF_CHECK(lf_fgen_synth(t2, t4, 6, 1.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    double N[3][3] = {{0}}, y[3] = {0};
    for (int j = 0; j < 6; j++) {
        double row[3] = {cos(t4[j]), -cos(t2[j]), 1}, rhs = cos(t2[j] - t4[j]);
        for (int p = 0; p < 3; p++) {
            for (int q = 0; q < 3; q++) {
                N[p][q] += row[p] * row[q];
            }
            y[p] += row[p] * rhs;
        }
    }
#define DET3(M)                                                                                    \
    ((M)[0][0] * ((M)[1][1] * (M)[2][2] - (M)[1][2] * (M)[2][1]) -                                 \
     (M)[0][1] * ((M)[1][0] * (M)[2][2] - (M)[1][2] * (M)[2][0]) +                                 \
     (M)[0][2] * ((M)[1][0] * (M)[2][1] - (M)[1][1] * (M)[2][0]))
    double D = DET3(N), Kc[3];
    for (int i = 0; i < 3; i++) {
        double M[3][3];
        memcpy(M, N, sizeof M);
        for (int r = 0; r < 3; r++) {
            M[r][i] = y[r];
        }
        Kc[i] = DET3(M) / D;
    }
    LF_CHECK_NEAR(g.K1, Kc[0], 1e-8);
    LF_CHECK_NEAR(g.K2, Kc[1], 1e-8);
    LF_CHECK_NEAR(g.K3, Kc[2], 1e-8);
    LF_CHECK(g.residual_rms > 1e-6);
    /* the generated function is close to the target at the points */
    LF_CHECK(g.max_error_rad < 1 * DEG);
}

/* Property: random linkages and three (or five) input angles on one branch:
 * synthesis recovers the linkage, which passes through its precision points. */
static void test_fgen_property(void)
{
    int n = 0, bad = 0;
    for (int i = 0; i < 3000; i++) {
        lf_fourbar fb = {1.0, urand(0.2, 3), urand(0.2, 3), urand(0.2, 3)};
        lf_branch br = (lf_branch)(i & 1);
        int np = i % 3 == 0 ? 5 : 3;
        double t2[5], t4[5];
        lf_fourbar_range r;
        lf_fourbar_range_of(&fb, &r, NULL);
        int ok = r.nintervals > 0;
        for (int j = 0; j < np && ok; j++) {
            lf_fourbar_kin k;
            int q = r.nintervals == 2 && urand(0, 1) < 0.5;
            t2[j] = urand(r.lo_rad[q], r.hi_rad[q]);
            ok = lf_fourbar_position(&fb, br, t2[j], &k, NULL) == LF_OK && k.toggle_margin > 0.05;
            t4[j] = k.theta_rad[LF_ROCKER];
        }
        if (!ok) {
            continue;
        }
        lf_fgen g;
        lf_status s = lf_fgen_synth(t2, t4, np, 1.0, LF_FGEN_NORTON, &g, NULL);
        if (s == LF_ESINGULAR) {
            continue; /* nearly coinciding angles */
        }
        n++;
        if (s != LF_OK || fabs(g.fb.crank_m - fb.crank_m) > 1e-6 * fb.crank_m ||
            fabs(g.fb.coupler_m - fb.coupler_m) > 1e-6 * fb.coupler_m ||
            fabs(g.fb.rocker_m - fb.rocker_m) > 1e-6 * fb.rocker_m || g.branch != (int)br ||
            g.max_error_rad > 1e-7 || g.crank_flipped || g.rocker_flipped) {
            bad++;
            continue;
        }
        for (int j = 0; j < np; j++) {
            lf_fourbar_kin k;
            if (lf_fourbar_position(&g.fb, (lf_branch)g.branch, t2[j], &k, NULL) != LF_OK ||
                fabs(wrap(k.theta_rad[LF_ROCKER] - t4[j])) > 1e-7) {
                bad++;
            }
        }
    }
    LF_CHECK(n > 1500);
    LF_CHECK(bad == 0);
}

/* M1: three-position synthesis with standard-form dyads (Norton Ex. 5-2 data). */
static const lf_pose M1[3] = {
    {0.0, 0.0, 210 * DEG}, {-1.236, 2.138, 147.5 * DEG}, {-2.500, 2.931, 110.2 * DEG}};

static void test_m1_dyads(void)
{
    const double fr[4] = {30 * DEG, 60 * DEG, -10 * DEG, 25 * DEG};
    lf_mgen m;
    lf_error err;
    LF_CHECK(lf_mgen_dyads(M1, fr, &m, &err) == LF_OK);
    LF_CHECK_NEAR(m.fb.crank_m, 3.3888, 5e-5);
    LF_CHECK_NEAR(m.fb.rocker_m, 2.8755, 5e-5);
    LF_CHECK_NEAR(m.fb.coupler_m, 1.9767, 5e-5);
    LF_CHECK_NEAR(m.fb.ground_m, 4.0898, 5e-5);
    LF_CHECK_NEAR(m.ground_angle_rad / DEG, 14.20, 5e-3);
    LF_CHECK_NEAR(m.o2_m[0], -2.16418, 5e-6);
    LF_CHECK_NEAR(m.o2_m[1], -1.27780, 5e-6);
    LF_CHECK_NEAR(m.o4_m[0], 1.80064, 5e-6);
    LF_CHECK_NEAR(m.o4_m[1], -0.27441, 5e-6);
    /* crank angles in the fixed frame 30.49, 60.49, 90.49 deg: increments beta */
    for (int j = 0; j < 3; j++) {
        LF_CHECK_NEAR((m.theta2_rad[j] + m.ground_angle_rad) / DEG, 30.49 + 30 * j, 5e-3);
    }
    LF_CHECK_NEAR(wrap(m.theta4_rad[1] - m.theta4_rad[0]), -10 * DEG, 1e-12);
    LF_CHECK_NEAR(wrap(m.theta4_rad[2] - m.theta4_rad[0]), 25 * DEG, 1e-12);
    /* every pose reproduced, every link length constant */
    LF_CHECK(m.pose_error_m < 1e-12 && m.pose_error_rad < 1e-12);
    for (int j = 0; j < 3; j++) {
        LF_CHECK_NEAR(hypot(m.a_m[j][0] - m.o2_m[0], m.a_m[j][1] - m.o2_m[1]), 3.38882, 5e-6);
        LF_CHECK_NEAR(hypot(m.b_m[j][0] - m.o4_m[0], m.b_m[j][1] - m.o4_m[1]), 2.875454, 5e-6);
        LF_CHECK_NEAR(hypot(m.b_m[j][0] - m.a_m[j][0], m.b_m[j][1] - m.a_m[j][1]), 1.976694, 5e-6);
    }
    lf_fourbar_class c;
    LF_CHECK(lf_fourbar_classify(&m.fb, LF_GRASHOF_RTOL_DEFAULT, &c, &err) == LF_OK);
    LF_CHECK_NEAR(c.grashof_margin_m, 6.0665 - 6.2643, 2e-4);
    LF_CHECK(strcmp(c.barker_code, "GRCR") == 0);

    /* the same circle points give the same centre points (§2.1 == §2.2) */
    lf_mgen m2;
    double mv[2][2] = {{m.a_m[0][0], m.a_m[0][1]}, {m.b_m[0][0], m.b_m[0][1]}};
    LF_CHECK(lf_mgen_circle_points(M1, (const double(*)[2])mv, &m2, &err) == LF_OK);
    LF_CHECK_NEAR(m2.o2_m[0], m.o2_m[0], 1e-12);
    LF_CHECK_NEAR(m2.o2_m[1], m.o2_m[1], 1e-12);
    LF_CHECK_NEAR(m2.o4_m[0], m.o4_m[0], 1e-12);
    LF_CHECK_NEAR(m2.o4_m[1], m.o4_m[1], 1e-12);
    /* and inversion of those fixed pivots gives back the moving pivots */
    double fx[2][2] = {{m.o2_m[0], m.o2_m[1]}, {m.o4_m[0], m.o4_m[1]}};
    LF_CHECK(lf_mgen_inversion(M1, (const double(*)[2])fx, &m2, &err) == LF_OK);
    LF_CHECK_NEAR(m2.a_m[0][0], m.a_m[0][0], 1e-12);
    LF_CHECK_NEAR(m2.a_m[0][1], m.a_m[0][1], 1e-12);
    LF_CHECK_NEAR(m2.b_m[0][0], m.b_m[0][0], 1e-12);
    LF_CHECK_NEAR(m2.b_m[0][1], m.b_m[0][1], 1e-12);
}

/* M2: inversion on the E1 linkage, poses of A at th2 = 30, 60, 90 (open). */
static void test_m2_inversion(void)
{
    lf_pose P[3];
    double B1[2] = {0, 0};
    const double th3[3] = {88.8372, 73.9886, 66.3813};
    for (int j = 0; j < 3; j++) {
        lf_fourbar_kin k;
        LF_CHECK(lf_fourbar_position(&E1, LF_BRANCH_OPEN, (30 + 30 * j) * DEG, &k, NULL) == LF_OK);
        LF_CHECK_NEAR(k.theta_rad[LF_COUPLER] / DEG, th3[j], 1e-4);
        P[j] = (lf_pose){k.ax_m, k.ay_m, k.theta_rad[LF_COUPLER]};
        if (j == 0) {
            B1[0] = k.bx_m;
            B1[1] = k.by_m;
        }
    }
    LF_CHECK_NEAR(P[0].x_m, 1.73205, 5e-6);
    LF_CHECK_NEAR(P[1].y_m, 1.73205, 5e-6);
    LF_CHECK_NEAR(P[2].x_m, 0.0, 1e-12);
    lf_mgen m;
    lf_error err;
    const double fixed[2][2] = {{0, 0}, {6, 0}};
    LF_CHECK(lf_mgen_inversion(P, fixed, &m, &err) == LF_OK);
    /* moving pivots: A at P (coupler frame (0, 0)), B at (7, 0) in the coupler frame */
    LF_CHECK_NEAR(m.a_m[0][0], P[0].x_m, 1e-12);
    LF_CHECK_NEAR(m.a_m[0][1], P[0].y_m, 1e-12);
    double c = cos(P[0].angle_rad), s = sin(P[0].angle_rad);
    double bx = m.b_m[0][0] - P[0].x_m, by = m.b_m[0][1] - P[0].y_m;
    LF_CHECK_NEAR(c * bx + s * by, 7.0, 1e-12);
    LF_CHECK_NEAR(-s * bx + c * by, 0.0, 1e-12);
    LF_CHECK_NEAR(m.b_m[0][0], B1[0], 1e-12);
    LF_CHECK_NEAR(m.fb.crank_m, 2.0, 1e-12);
    LF_CHECK_NEAR(m.fb.coupler_m, 7.0, 1e-12);
    LF_CHECK_NEAR(m.fb.rocker_m, 9.0, 1e-12);
    LF_CHECK_NEAR(m.fb.ground_m, 6.0, 1e-12);
    for (int j = 0; j < 3; j++) {
        LF_CHECK(m.branch[j] == LF_BRANCH_OPEN);
        LF_CHECK_NEAR(m.theta2_rad[j], (30 + 30 * j) * DEG, 1e-12);
    }
    LF_CHECK(!m.defects.circuit && !m.defects.branch && !m.defects.order);
    /* circle points: the images of A and of B have centres O2 and O4 */
    const double mv[2][2] = {{P[0].x_m, P[0].y_m}, {B1[0], B1[1]}};
    LF_CHECK(lf_mgen_circle_points(P, mv, &m, &err) == LF_OK);
    LF_CHECK_NEAR(m.o2_m[0], 0.0, 1e-12);
    LF_CHECK_NEAR(m.o2_m[1], 0.0, 1e-12);
    LF_CHECK_NEAR(m.o4_m[0], 6.0, 1e-12);
    LF_CHECK_NEAR(m.o4_m[1], 0.0, 1e-12);
    /* the images of O2 in the coupler frame (spec M2) */
    const double img[3][2] = {{-1.0349, 1.7114}, {-1.9407, 0.4835}, {-1.8325, -0.8013}};
    for (int j = 0; j < 3; j++) {
        double cj = cos(P[j].angle_rad), sj = sin(P[j].angle_rad);
        double qx = cj * (0 - P[j].x_m) + sj * (0 - P[j].y_m);
        double qy = -sj * (0 - P[j].x_m) + cj * (0 - P[j].y_m);
        LF_CHECK_NEAR(qx, img[j][0], 5e-5);
        LF_CHECK_NEAR(qy, img[j][1], 5e-5);
    }
}

/* Property: random linkages, three poses of a random coupler point on one
 * branch; all three methods recover the linkage and reproduce the poses. */
static void test_mgen_property(void)
{
    int n = 0, bad = 0;
    for (int i = 0; i < 2000; i++) {
        lf_fourbar fb = {urand(0.3, 3), urand(0.3, 3), urand(0.3, 3), urand(0.3, 3)};
        lf_branch br = (lf_branch)(i & 1);
        double p = urand(0.1, 2), de = urand(-PI, PI), ox = urand(-2, 2), oy = urand(-2, 2);
        double phi = urand(-PI, PI);
        lf_pose P[3];
        double A1[2] = {0}, B1[2] = {0}, th2[3];
        lf_fourbar_range r;
        lf_fourbar_range_of(&fb, &r, NULL);
        int ok = r.nintervals > 0;
        int q = r.nintervals == 2 && urand(0, 1) < 0.5;
        for (int j = 0; j < 3 && ok; j++) {
            lf_fourbar_kin k;
            lf_point_kin pt;
            th2[j] = urand(r.lo_rad[q], r.hi_rad[q]);
            ok = lf_fourbar_position(&fb, br, th2[j], &k, NULL) == LF_OK && k.toggle_margin > 0.05;
            if (!ok) {
                break;
            }
            lf_fourbar_link_point(&fb, &k, LF_COUPLER, p, de, &pt, NULL);
            /* place the ground at (ox, oy) rotated by phi */
            double c = cos(phi), s = sin(phi);
            P[j] = (lf_pose){ox + c * pt.x_m - s * pt.y_m, oy + s * pt.x_m + c * pt.y_m,
                             k.theta_rad[LF_COUPLER] + phi};
            if (j == 0) {
                A1[0] = ox + c * k.ax_m - s * k.ay_m;
                A1[1] = oy + s * k.ax_m + c * k.ay_m;
                B1[0] = ox + c * k.bx_m - s * k.by_m;
                B1[1] = oy + s * k.bx_m + c * k.by_m;
            }
        }
        if (!ok || fabs(wrap(th2[1] - th2[0])) < 0.1 || fabs(wrap(th2[2] - th2[0])) < 0.1 ||
            fabs(wrap(th2[2] - th2[1])) < 0.1) {
            continue;
        }
        double O[2][2] = {{ox, oy}, {ox + fb.ground_m * cos(phi), oy + fb.ground_m * sin(phi)}};
        double M[2][2] = {{A1[0], A1[1]}, {B1[0], B1[1]}};
        lf_mgen r1, r2, r3;
        if (lf_mgen_circle_points(P, (const double(*)[2])M, &r1, NULL) != LF_OK ||
            lf_mgen_inversion(P, (const double(*)[2])O, &r2, NULL) != LF_OK) {
            continue; /* ill-conditioned (nearly collinear images) */
        }
        /* dyads with the crank/rocker rotations of the linkage itself */
        lf_fourbar_kin k0, k1, k2;
        lf_fourbar_position(&fb, br, th2[0], &k0, NULL);
        lf_fourbar_position(&fb, br, th2[1], &k1, NULL);
        lf_fourbar_position(&fb, br, th2[2], &k2, NULL);
        double fr[4] = {th2[1] - th2[0], th2[2] - th2[0],
                        k1.theta_rad[LF_ROCKER] - k0.theta_rad[LF_ROCKER],
                        k2.theta_rad[LF_ROCKER] - k0.theta_rad[LF_ROCKER]};
        if (lf_mgen_dyads(P, fr, &r3, NULL) != LF_OK) {
            continue;
        }
        n++;
        const lf_mgen *rr[3] = {&r1, &r2, &r3};
        for (int method = 0; method < 3; method++) {
            const lf_mgen *res = rr[method];
            double sc = 1e-7;
            if (fabs(res->fb.crank_m - fb.crank_m) > sc ||
                fabs(res->fb.coupler_m - fb.coupler_m) > sc ||
                fabs(res->fb.rocker_m - fb.rocker_m) > sc ||
                fabs(res->fb.ground_m - fb.ground_m) > sc || res->pose_error_m > 1e-9 ||
                res->pose_error_rad > 1e-9) {
                bad++;
            }
            for (int j = 0; j < 3; j++) {
                if (res->branch[j] != br || fabs(wrap(res->theta2_rad[j] - th2[j])) > 1e-7) {
                    bad++;
                }
            }
        }
    }
    LF_CHECK(n > 1000);
    LF_CHECK(bad == 0);
}

/* Defects: circuit (crank-rocker poses on two branches), branch and order. */
static void test_defects(void)
{
    lf_defects d;
    lf_error err;
    /* E1 is a crank-rocker: open, crossed, open = circuit defect */
    double t[3] = {30 * DEG, 60 * DEG, 90 * DEG};
    lf_branch b_mix[3] = {LF_BRANCH_OPEN, LF_BRANCH_CROSSED, LF_BRANCH_OPEN};
    lf_branch b_open[3] = {LF_BRANCH_OPEN, LF_BRANCH_OPEN, LF_BRANCH_OPEN};
    LF_CHECK(lf_fourbar_defects(&E1, t, b_mix, 3, &d, &err) == LF_OK);
    LF_CHECK(d.circuit && !d.branch);
    LF_CHECK(lf_fourbar_defects(&E1, t, b_open, 3, &d, &err) == LF_OK);
    LF_CHECK(!d.circuit && !d.branch && !d.order && d.direction == +1);
    double tr[3] = {90 * DEG, 60 * DEG, 30 * DEG};
    LF_CHECK(lf_fourbar_defects(&E1, tr, b_open, 3, &d, &err) == LF_OK);
    LF_CHECK(!d.order && d.direction == -1);
    /* four positions out of cyclic order on a full-turn crank */
    double t4[4] = {0, 90 * DEG, 45 * DEG, 180 * DEG};
    lf_branch b4[4] = {0, 0, 0, 0};
    LF_CHECK(lf_fourbar_defects(&E1, t4, b4, 4, &d, &err) == LF_OK);
    LF_CHECK(d.order);
    /* the paper's graphical leg (triple rocker, one interval 2.5 .. 357.5 deg) */
    const lf_fourbar g = {35, 30.10, 53.11, 48.01};
    double tg[3] = {60 * DEG, 30 * DEG, 90 * DEG};
    LF_CHECK(lf_fourbar_defects(&g, tg, b_open, 3, &d, &err) == LF_OK);
    LF_CHECK(d.order && !d.circuit && !d.branch);
    double tg2[3] = {-60 * DEG, 90 * DEG, 180 * DEG}; /* -60 = 300: not monotone in 2.5..357.5 */
    LF_CHECK(lf_fourbar_defects(&g, tg2, b_open, 3, &d, &err) == LF_OK);
    LF_CHECK(d.order);
    LF_CHECK(lf_fourbar_defects(&g, t, b_mix, 3, &d, &err) == LF_OK);
    LF_CHECK(d.branch && !d.circuit);
    /* Grashof double-rocker GRCR driven by its crank: two intervals = two circuits */
    const lf_fourbar dr = {3, 2.5, 1, 3.5};
    lf_fourbar_range r;
    lf_fourbar_range_of(&dr, &r, NULL);
    LF_CHECK(r.nintervals == 2);
    double m0 = 0.5 * (r.lo_rad[0] + r.hi_rad[0]), m1 = 0.5 * (r.lo_rad[1] + r.hi_rad[1]);
    double td[3] = {m0 - 0.01, m0 + 0.01, m1};
    LF_CHECK(lf_fourbar_defects(&dr, td, b_open, 3, &d, &err) == LF_OK);
    LF_CHECK(d.circuit);
    /* motion generation reports the circuit defect of mixed poses */
    lf_pose P[3];
    double B1[2] = {0};
    for (int j = 0; j < 3; j++) {
        lf_fourbar_kin k;
        lf_fourbar_position(&E1, b_mix[j], t[j], &k, NULL);
        P[j] =
            (lf_pose){k.ax_m + 1.0 * cos(k.theta_rad[LF_COUPLER] + 0.5),
                      k.ay_m + 1.0 * sin(k.theta_rad[LF_COUPLER] + 0.5), k.theta_rad[LF_COUPLER]};
        if (j == 0) {
            B1[0] = k.bx_m;
            B1[1] = k.by_m;
        }
    }
    const double fixed[2][2] = {{0, 0}, {6, 0}};
    lf_mgen m;
    LF_CHECK(lf_mgen_inversion(P, fixed, &m, &err) == LF_OK);
    LF_CHECK(m.defects.circuit);
    LF_CHECK(m.pose_error_m < 1e-12);
    LF_CHECK_NEAR(m.b_m[0][0], B1[0], 1e-12);
    /* function generation flags pairs that need two branches */
    double o4[3];
    for (int j = 0; j < 3; j++) {
        lf_fourbar_kin k;
        lf_fourbar_position(&E1, b_mix[j], t[j], &k, NULL);
        o4[j] = k.theta_rad[LF_ROCKER];
    }
    lf_fgen fg;
    LF_CHECK(lf_fgen_synth(t, o4, 3, 6.0, LF_FGEN_NORTON, &fg, &err) == LF_OK);
    LF_CHECK(fg.defects.circuit && fg.branch == -1);
    LF_CHECK_NEAR(fg.fb.coupler_m, 7.0, 1e-9);
}

/* Bad input: coinciding precision points, collinear circle points, ... */
static void test_bad_input(void)
{
    lf_error err;
    lf_fgen g;
    double t2[3] = {20 * DEG, 20 * DEG, 70 * DEG}, t4[3] = {35 * DEG, 45 * DEG, 60 * DEG};
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1.0, LF_FGEN_NORTON, &g, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "precision points 1 and 2 have the same input angle") != NULL);
    t2[1] = 35 * DEG;
    t4[2] = 35 * DEG;
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1.0, LF_FGEN_NORTON, &g, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "same output angle") != NULL);
    LF_CHECK(lf_fgen_synth(t2, t4, 2, 1.0, LF_FGEN_NORTON, &g, &err) == LF_EINVAL);
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 0.0, LF_FGEN_NORTON, &g, &err) == LF_EINVAL);
    LF_CHECK(lf_fgen_synth(t2, t4, 3, -1.0, LF_FGEN_NORTON, &g, &err) == LF_EINVAL);
    double r2, r3, r4;
    LF_CHECK(lf_fgen_uicker_lengths(1, 1, -10, 1, &r2, &r3, &r4, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "<= 0") != NULL);
    /* lengths beyond the double range: not inf with LF_OK */
    LF_CHECK(lf_fgen_uicker_lengths(1e-320, 1e-320, 1, 1, &r2, &r3, &r4, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "K1U = ") && strstr(err.msg, "beyond the double range"));
    LF_CHECK(lf_fgen_uicker_lengths(1e-160, 1e-160, 1, 1, &r2, &r3, &r4, &err) == LF_EINVAL);
    LF_CHECK(lf_fgen_uicker_lengths(0.5, 0.25, 1, 1, &r2, &r3, &r4, &err) == LF_OK);
    LF_CHECK(r2 == 4.0 && r4 == 2.0 && r3 == sqrt(37.0));
    /* Chebyshev spacing whose midpoint or half width overflows */
    double xc[3];
    LF_CHECK(lf_chebyshev_points(-1.7e308, 1.7e308, 3, xc, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "-1.7e+308") != NULL);
    LF_CHECK(lf_chebyshev_points(1.7e308, 1.7e308, 3, xc, &err) == LF_EINVAL);
    LF_CHECK(lf_chebyshev_points(-1e307, 1e307, 3, xc, &err) == LF_OK);
    LF_CHECK(isfinite(xc[0]) && isfinite(xc[1]) && isfinite(xc[2]) && xc[0] < xc[2]);
    /* defects: no positions, a non-finite angle, an unknown branch label */
    lf_defects d;
    double t3[3] = {30 * DEG, 60 * DEG, 90 * DEG};
    lf_branch b3[3] = {LF_BRANCH_OPEN, LF_BRANCH_OPEN, LF_BRANCH_OPEN};
    LF_CHECK(lf_fourbar_defects(&E1, t3, b3, 0, &d, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "n = 0") != NULL);
    LF_CHECK(lf_fourbar_defects(&E1, t3, b3, -1, &d, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "n = -1") != NULL);
    t3[1] = NAN;
    LF_CHECK(lf_fourbar_defects(&E1, t3, b3, 3, &d, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "theta2[1]") != NULL);
    t3[1] = 60 * DEG;
    b3[2] = (lf_branch)5;
    LF_CHECK(lf_fourbar_defects(&E1, t3, b3, 3, &d, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "branch[2] = 5") != NULL);
    b3[2] = LF_BRANCH_OPEN;
    LF_CHECK(lf_fourbar_defects(&E1, t3, b3, 3, &d, &err) == LF_OK);

    /* circumcentre: collinear and coinciding points */
    const double col[3][2] = {{0, 0}, {1, 1}, {2, 2}}, same[3][2] = {{0, 0}, {1, 1}, {0, 0}};
    double c[2];
    LF_CHECK(lf_circumcenter(col, c, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "collinear") != NULL);
    LF_CHECK(lf_circumcenter(same, c, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "coincide") != NULL);
    const double tri[3][2] = {{1, 0}, {0, 1}, {-1, 0}};
    LF_CHECK(lf_circumcenter(tri, c, &err) == LF_OK);
    LF_CHECK_NEAR(c[0], 0, 1e-15);
    LF_CHECK_NEAR(c[1], 0, 1e-15);

    /* pure translation along a line: images of any circle point are collinear */
    const lf_pose tp[3] = {{0, 0, 0.3}, {1, 0.5, 0.3}, {2, 1, 0.3}};
    const double mv[2][2] = {{0.2, 0.7}, {1.5, -0.3}};
    lf_mgen m;
    LF_CHECK(lf_mgen_circle_points(tp, mv, &m, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "collinear") != NULL);
    /* coinciding poses */
    const lf_pose cp[3] = {{0, 0, 0.3}, {0, 0, 0.3}, {2, 1, 0.9}};
    LF_CHECK(lf_mgen_circle_points(cp, mv, &m, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "poses 1 and 2 coincide") != NULL);
    LF_CHECK(lf_mgen_inversion(cp, mv, &m, &err) == LF_ESINGULAR);
    /* a fixed pivot chosen on the coupler point itself: zero-length crank */
    const double fx[2][2] = {{0, 0}, {3, 0}};
    const lf_pose zp[3] = {{0, 0, 0}, {0, 0, 0.5}, {0, 0, 1.0}};
    LF_CHECK(lf_mgen_inversion(zp, fx, &m, &err) != LF_OK);
    /* singular dyad: beta equal to alpha makes W and Z inseparable */
    const double fr[4] = {M1[1].angle_rad - M1[0].angle_rad, M1[2].angle_rad - M1[0].angle_rad,
                          -10 * DEG, 25 * DEG};
    LF_CHECK(lf_mgen_dyads(M1, fr, &m, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "singular") != NULL);
}

/* Output = input + constant: cos(th2 - th4) is constant, K1 = K2 = 0 exactly, and the solve
 * returns rounding noise (~1e-15). That is reported as no finite four-bar (before: success
 * with links of 1e15), for three pairs and for least squares; a real but long design just
 * off it is still found. The ground is range-checked, and the result is scale-free. */
static void test_degenerate(void)
{
    lf_error err;
    lf_fgen g;
    double t2[5] = {10 * DEG, 20 * DEG, 30 * DEG, 40 * DEG, 55 * DEG}, t4[5];
    for (int j = 0; j < 5; j++) {
        t4[j] = t2[j] + 30 * DEG;
    }
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1.0, LF_FGEN_NORTON, &g, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "both are zero to within rounding") != NULL);
    LF_CHECK(strstr(err.msg, "no four-bar with finite links generates these pairs") != NULL);
    LF_CHECK(strstr(err.msg, "input plus a constant 30 deg") != NULL);
    LF_CHECK(lf_fgen_synth(t2, t4, 5, 1.0, LF_FGEN_NORTON, &g, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "zero to within rounding") != NULL);
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1e-50, LF_FGEN_NORTON, &g, &err) == LF_EASSEMBLY);
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1e50, LF_FGEN_NORTON, &g, &err) == LF_EASSEMBLY);
    /* K1 = 0 alone (an infinitely long crank): cos(th2 - th4) = 0.2 - 0.5 cos th2 */
    double u2[3] = {40 * DEG, 70 * DEG, 100 * DEG}, u4[3];
    for (int j = 0; j < 3; j++) {
        u4[j] = u2[j] - acos(0.2 - 0.5 * cos(u2[j]));
    }
    LF_CHECK(lf_fgen_synth(u2, u4, 3, 1.0, LF_FGEN_NORTON, &g, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "K1 is zero to within rounding") != NULL);
    LF_CHECK(strstr(err.msg, "so the crank would be infinitely long") != NULL);
    LF_CHECK(strstr(err.msg, "constant") == NULL);
    /* off the degenerate case by 1e-3 deg: long (about 6700 d) but finite links */
    t4[2] += 1e-3 * DEG;
    LF_CHECK(lf_fgen_synth(t2, t4, 3, 1.0, LF_FGEN_NORTON, &g, &err) == LF_OK);
    LF_CHECK(g.fb.crank_m > 1e3 && g.fb.crank_m < 1e5 && g.branch >= 0);
    LF_CHECK(g.max_error_rad < 1e-9);

    /* the ground length: range-checked, and the lengths scale with it */
    const double e2i[3] = {20 * DEG, 45 * DEG, 70 * DEG};
    const double e2o[3] = {121.6967 * DEG, 112.4337 * DEG, 109.4723 * DEG};
    LF_CHECK(lf_fgen_synth(e2i, e2o, 3, 1e150, LF_FGEN_NORTON, &g, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "ground length = 1e+150: must lie in [1e-100, 1e+100]") != NULL);
    LF_CHECK(lf_fgen_synth(e2i, e2o, 3, 1e-101, LF_FGEN_NORTON, &g, &err) == LF_EINVAL);
    lf_fgen g6;
    LF_CHECK(lf_fgen_synth(e2i, e2o, 3, 6.0, LF_FGEN_NORTON, &g6, &err) == LF_OK);
    const double grounds[] = {6e-95, 6e-30, 6e30, 6e90};
    for (int i = 0; i < 4; i++) {
        double sc = grounds[i] / 6.0;
        LF_CHECK(lf_fgen_synth(e2i, e2o, 3, grounds[i], LF_FGEN_NORTON, &g, &err) == LF_OK);
        LF_CHECK_REL(g.fb.crank_m / sc, g6.fb.crank_m, 1e-12);
        LF_CHECK_REL(g.fb.coupler_m / sc, g6.fb.coupler_m, 1e-12);
        LF_CHECK_REL(g.fb.rocker_m / sc, g6.fb.rocker_m, 1e-12);
        LF_CHECK(isfinite(g.coupler_sq_m2) && g.coupler_sq_m2 > 0);
        LF_CHECK(g.branch == g6.branch);
        LF_CHECK_NEAR(g.max_error_rad, g6.max_error_rad, 1e-12);
    }
}

int main(void)
{
    LF_RUN(test_e2_round_trip);
    LF_RUN(test_e3_chebyshev_sign);
    LF_RUN(test_e4);
    LF_RUN(test_least_squares);
    LF_RUN(test_fgen_property);
    LF_RUN(test_m1_dyads);
    LF_RUN(test_m2_inversion);
    LF_RUN(test_mgen_property);
    LF_RUN(test_defects);
    LF_RUN(test_bad_input);
    LF_RUN(test_degenerate);
    LF_TEST_MAIN_END();
}

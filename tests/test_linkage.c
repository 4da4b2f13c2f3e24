/* SPDX-License-Identifier: MIT */
/* Four-bar analysis against published and independently computed values:
 * Norton Example 4-1 (spec E1), finite differences, the paper's two leg
 * linkages (spec §3.1), Barker classes, inversion, masses. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/linkage.h"
#include "lf_test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static const lf_fourbar E1 = {6.0, 2.0, 7.0, 9.0}; /* d, a, b, c */

/* Norton Example 4-1 (spec §1.4 E1): a=2, b=7, c=9, d=6, th2=30 deg. */
static void test_e1_position(void)
{
    lf_fourbar_kin k;
    lf_error err;
    LF_CHECK(lf_fourbar_position(&E1, LF_BRANCH_OPEN, 30 * DEG, &k, &err) == LF_OK);
    LF_CHECK_NEAR(k.theta_rad[LF_COUPLER] / DEG, 88.84, 0.01);
    LF_CHECK_NEAR(k.theta_rad[LF_ROCKER] / DEG, 117.29, 0.01);
    LF_CHECK_NEAR(k.mu_rad / DEG, 28.45, 0.01);
    LF_CHECK(lf_fourbar_position(&E1, LF_BRANCH_CROSSED, 30 * DEG, &k, &err) == LF_OK);
    LF_CHECK_NEAR(k.theta_rad[LF_COUPLER] / DEG, -115.21, 0.01);
    LF_CHECK_NEAR(k.theta_rad[LF_ROCKER] / DEG, -143.66, 0.01);
    LF_CHECK_NEAR(k.mu_rad / DEG, 28.45, 0.01);
}

/* Spec E1 extension: w2 = 10 rad/s, alpha2 = 0. */
static void test_e1_rates(void)
{
    lf_fourbar_kin k;
    lf_error err;
    LF_CHECK(lf_fourbar_kinematics(&E1, LF_BRANCH_OPEN, 30 * DEG, 10.0, 0.0, &k, &err) == LF_OK);
    LF_CHECK_NEAR(k.omega_rad_s[LF_COUPLER], -5.9910, 1e-4);
    LF_CHECK_NEAR(k.omega_rad_s[LF_ROCKER], -3.9917, 1e-4);
    LF_CHECK_NEAR(k.alpha_rad_s2[LF_COUPLER], 26.080, 1e-3);
    LF_CHECK_NEAR(k.alpha_rad_s2[LF_ROCKER], 53.331, 1e-3);
    LF_CHECK(lf_fourbar_kinematics(&E1, LF_BRANCH_CROSSED, 30 * DEG, 10.0, 0.0, &k, &err) == LF_OK);
    LF_CHECK_NEAR(k.omega_rad_s[LF_COUPLER], -0.6624, 1e-4);
    LF_CHECK_NEAR(k.omega_rad_s[LF_ROCKER], -2.6616, 1e-4);
    LF_CHECK_NEAR(k.alpha_rad_s2[LF_COUPLER], 77.920, 1e-3);
    LF_CHECK_NEAR(k.alpha_rad_s2[LF_ROCKER], 50.669, 1e-3);
}

/* Deterministic pseudo-random numbers (no global state beyond this file). */
static unsigned long rng_state = 12345u;
static double urand(double lo, double hi)
{
    rng_state = rng_state * 6364136223846793005ul + 1442695040888963407ul;
    return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

static double wrap(double x)
{
    return remainder(x, 2 * PI);
}

/* Independent solver: Norton's half-angle quadratic (spec §4.1). */
static void norton_closed(const lf_fourbar *fb, double t2, int crossed, double *t3, double *t4,
                          int *ok)
{
    lf_freudenstein_k K;
    lf_fourbar_k(fb, &K);
    double A = cos(t2) - K.K1 - K.K2 * cos(t2) + K.K3, B = -2 * sin(t2);
    double C = K.K1 - (K.K2 + 1) * cos(t2) + K.K3;
    double D = cos(t2) - K.K1 + K.K4 * cos(t2) + K.K5, E = -2 * sin(t2);
    double F = K.K1 + (K.K4 - 1) * cos(t2) + K.K5;
    double d1 = B * B - 4 * A * C, d2 = E * E - 4 * D * F;
    *ok = d1 >= 0 && d2 >= 0;
    if (!*ok) {
        return;
    }
    double sg = crossed ? 1.0 : -1.0;
    *t4 = 2 * atan2(-B + sg * sqrt(d1), 2 * A);
    *t3 = 2 * atan2(-E + sg * sqrt(d2), 2 * D);
}

static void random_fourbar(lf_fourbar *fb)
{
    fb->ground_m = urand(0.2, 3);
    fb->crank_m = urand(0.2, 3);
    fb->coupler_m = urand(0.2, 3);
    fb->rocker_m = urand(0.2, 3);
}

/* Property: both branches close the loop and agree with Norton's formula. */
static void test_random_closure(void)
{
    int n = 0, bad_loop = 0, bad_norton = 0, bad_assembly = 0;
    for (int i = 0; i < 20000; i++) {
        lf_fourbar fb;
        random_fourbar(&fb);
        double t2 = urand(-PI, PI);
        for (int br = 0; br < 2; br++) {
            lf_fourbar_kin k;
            int asm_expected = lf_fourbar_assemblable(&fb, t2);
            lf_status s = lf_fourbar_position(&fb, (lf_branch)br, t2, &k, NULL);
            double n3, n4;
            int ok;
            norton_closed(&fb, t2, br, &n3, &n4, &ok);
            if ((s == LF_OK) != ok || (s == LF_OK) != asm_expected) {
                /* only allowed within rounding of a toggle */
                if (s == LF_OK && k.toggle_margin > 1e-6) {
                    bad_assembly++;
                }
                continue;
            }
            if (s != LF_OK) {
                continue;
            }
            n++;
            double t3 = k.theta_rad[LF_COUPLER], t4 = k.theta_rad[LF_ROCKER];
            double rx =
                fb.crank_m * cos(t2) + fb.coupler_m * cos(t3) - fb.rocker_m * cos(t4) - fb.ground_m;
            double ry = fb.crank_m * sin(t2) + fb.coupler_m * sin(t3) - fb.rocker_m * sin(t4);
            if (hypot(rx, ry) > 1e-12 * 12) {
                bad_loop++;
            }
            /* the quadratic loses accuracy near toggles (sqrt of a small discriminant) */
            double tol = k.toggle_margin > 1e-3 ? 1e-9 : 1e-4;
            if (fabs(wrap(n3 - t3)) > tol || fabs(wrap(n4 - t4)) > tol) {
                bad_norton++;
            }
        }
    }
    LF_CHECK(n > 10000);
    LF_CHECK(bad_loop == 0);
    LF_CHECK(bad_norton == 0);
    LF_CHECK(bad_assembly == 0);
}

/* Velocity/acceleration and coefficients against central differences. */
static void test_rates_fd(void)
{
    int n = 0, bad = 0;
    const double hstep = 1e-5;
    for (int i = 0; i < 2000; i++) {
        lf_fourbar fb;
        random_fourbar(&fb);
        double t2 = urand(-PI, PI), w2 = urand(-20, 20), a2 = urand(-50, 50);
        lf_branch br = (lf_branch)(i & 1);
        lf_fourbar_kin k0, km, kp;
        if (lf_fourbar_kinematics(&fb, br, t2, w2, a2, &k0, NULL) != LF_OK ||
            k0.toggle_margin < 0.05) {
            continue;
        }
        /* motion th2(t) = t2 + w2 t + a2 t^2 / 2, differentiated in time */
        double dt = hstep / (fabs(w2) + 1.0);
        double tm = t2 - w2 * dt + 0.5 * a2 * dt * dt, tp = t2 + w2 * dt + 0.5 * a2 * dt * dt;
        if (lf_fourbar_kinematics(&fb, br, tm, w2 - a2 * dt, a2, &km, NULL) != LF_OK ||
            lf_fourbar_kinematics(&fb, br, tp, w2 + a2 * dt, a2, &kp, NULL) != LF_OK) {
            continue;
        }
        n++;
        for (int L = LF_COUPLER; L <= LF_ROCKER; L++) {
            double w_fd = wrap(kp.theta_rad[L] - km.theta_rad[L]) / (2 * dt);
            double a_fd = (kp.omega_rad_s[L] - km.omega_rad_s[L]) / (2 * dt);
            double sc_w = fabs(k0.omega_rad_s[L]) + 1.0, sc_a = fabs(k0.alpha_rad_s2[L]) + 1.0;
            if (fabs(w_fd - k0.omega_rad_s[L]) > 1e-4 * sc_w ||
                fabs(a_fd - k0.alpha_rad_s2[L]) > 1e-4 * sc_a) {
                bad++;
            }
            /* coefficients in the input angle */
            lf_fourbar_kin hm, hp;
            lf_fourbar_position(&fb, br, t2 - hstep, &hm, NULL);
            lf_fourbar_position(&fb, br, t2 + hstep, &hp, NULL);
            double h_fd = wrap(hp.theta_rad[L] - hm.theta_rad[L]) / (2 * hstep);
            double dh_fd = (hp.h[L] - hm.h[L]) / (2 * hstep);
            if (fabs(h_fd - k0.h[L]) > 1e-4 * (fabs(k0.h[L]) + 1) ||
                fabs(dh_fd - k0.dh_per_rad[L]) > 1e-4 * (fabs(k0.dh_per_rad[L]) + 1)) {
                bad++;
            }
        }
        /* a point on each moving link: velocity, acceleration, k and k' */
        for (int L = LF_CRANK; L <= LF_ROCKER; L++) {
            double p = urand(0, 2), de = urand(-PI, PI);
            lf_point_kin P0, Pm, Pp, Qm, Qp;
            lf_fourbar_kin hm, hp;
            lf_fourbar_link_point(&fb, &k0, L, p, de, &P0, NULL);
            lf_fourbar_link_point(&fb, &km, L, p, de, &Pm, NULL);
            lf_fourbar_link_point(&fb, &kp, L, p, de, &Pp, NULL);
            lf_fourbar_position(&fb, br, t2 - hstep, &hm, NULL);
            lf_fourbar_position(&fb, br, t2 + hstep, &hp, NULL);
            lf_fourbar_link_point(&fb, &hm, L, p, de, &Qm, NULL);
            lf_fourbar_link_point(&fb, &hp, L, p, de, &Qp, NULL);
            double sv = hypot(P0.vx_m_s, P0.vy_m_s) + 1, sa = hypot(P0.ax_m_s2, P0.ay_m_s2) + 1;
            double sk = hypot(P0.kx_m, P0.ky_m) + 1, sdk = hypot(P0.dkx_m, P0.dky_m) + 1;
            if (hypot((Pp.x_m - Pm.x_m) / (2 * dt) - P0.vx_m_s,
                      (Pp.y_m - Pm.y_m) / (2 * dt) - P0.vy_m_s) > 1e-4 * sv ||
                hypot((Pp.vx_m_s - Pm.vx_m_s) / (2 * dt) - P0.ax_m_s2,
                      (Pp.vy_m_s - Pm.vy_m_s) / (2 * dt) - P0.ay_m_s2) > 1e-4 * sa ||
                hypot((Qp.x_m - Qm.x_m) / (2 * hstep) - P0.kx_m,
                      (Qp.y_m - Qm.y_m) / (2 * hstep) - P0.ky_m) > 1e-4 * sk ||
                hypot((Qp.kx_m - Qm.kx_m) / (2 * hstep) - P0.dkx_m,
                      (Qp.ky_m - Qm.ky_m) / (2 * hstep) - P0.dky_m) > 1e-4 * sdk) {
                bad++;
            }
        }
    }
    LF_CHECK(n > 500);
    LF_CHECK(bad == 0);
}

/* E1 rates against central differences explicitly (spec §7 item 2). */
static void test_e1_fd(void)
{
    const double h = 1e-5;
    for (int br = 0; br < 2; br++) {
        lf_fourbar_kin k0, km, kp;
        lf_fourbar_kinematics(&E1, (lf_branch)br, 30 * DEG, 10.0, 0.0, &k0, NULL);
        lf_fourbar_kinematics(&E1, (lf_branch)br, 30 * DEG - 10.0 * h, 10.0, 0.0, &km, NULL);
        lf_fourbar_kinematics(&E1, (lf_branch)br, 30 * DEG + 10.0 * h, 10.0, 0.0, &kp, NULL);
        for (int L = LF_COUPLER; L <= LF_ROCKER; L++) {
            LF_CHECK_REL((kp.theta_rad[L] - km.theta_rad[L]) / (2 * h), k0.omega_rad_s[L], 1e-4);
            LF_CHECK_REL((kp.omega_rad_s[L] - km.omega_rad_s[L]) / (2 * h), k0.alpha_rad_s2[L],
                         1e-4);
        }
    }
}

/* Spec D1: generalised inertia from h and the CoM coefficients k_G. */
static void test_d1_inertia(void)
{
    lf_fourbar_kin k;
    LF_CHECK(lf_fourbar_position(&E1, LF_BRANCH_OPEN, 30 * DEG, &k, NULL) == LF_OK);
    LF_CHECK_NEAR(k.h[LF_ROCKER], -0.399173, 1e-6);
    const double m[5] = {0, 0, 0.2, 0.7, 0.9};
    double J = 0, Jp = 0;
    for (int L = LF_CRANK; L <= LF_ROCKER; L++) {
        double len = lf_fourbar_length(&E1, L), I = m[L] * len * len / 12;
        lf_point_kin G;
        lf_fourbar_link_point(&E1, &k, L, len / 2, 0.0, &G, NULL);
        J += m[L] * (G.kx_m * G.kx_m + G.ky_m * G.ky_m) + I * k.h[L] * k.h[L];
        Jp += 2 * (m[L] * (G.kx_m * G.dkx_m + G.ky_m * G.dky_m) + I * k.h[L] * k.dh_per_rad[L]);
    }
    LF_CHECK_NEAR(J, 8.004082, 1e-6);
    /* spec's J' = -20.63007 came from finite-difference accelerations (1.7 ppm) */
    LF_CHECK_REL(Jp, -20.63007, 5e-6);
    /* and J' is dJ/dth2: central difference of J */
    double Jpm[2];
    for (int s = 0; s < 2; s++) {
        lf_fourbar_kin ks;
        lf_fourbar_position(&E1, LF_BRANCH_OPEN, 30 * DEG + (s ? 1e-5 : -1e-5), &ks, NULL);
        Jpm[s] = 0;
        for (int L = LF_CRANK; L <= LF_ROCKER; L++) {
            double len = lf_fourbar_length(&E1, L), I = m[L] * len * len / 12;
            lf_point_kin G;
            lf_fourbar_link_point(&E1, &ks, L, len / 2, 0.0, &G, NULL);
            Jpm[s] += m[L] * (G.kx_m * G.kx_m + G.ky_m * G.ky_m) + I * ks.h[L] * ks.h[L];
        }
    }
    LF_CHECK_REL((Jpm[1] - Jpm[0]) / 2e-5, Jp, 1e-7);
}

/* The paper's two legs (spec §3.1, ERRATA #2-3). */
static void test_paper_linkages(void)
{
    const lf_fourbar graph = {35, 30.10, 53.11, 48.01}, anal = {35, 30.08, 53.06, 48.15};
    lf_fourbar_class c;
    lf_error err;
    LF_CHECK(lf_fourbar_classify(&graph, LF_GRASHOF_RTOL_DEFAULT, &c, &err) == LF_OK);
    LF_CHECK_NEAR(c.grashof_margin_m, 0.20, 1e-9);
    LF_CHECK(c.grashof == 0 && c.barker_class == 2 && c.barker_type == 7);
    LF_CHECK(strcmp(c.barker_code, "RRR3") == 0);
    LF_CHECK(!c.rotates[LF_CRANK] && !c.rotates[LF_COUPLER] && !c.rotates[LF_ROCKER]);
    LF_CHECK(lf_fourbar_classify(&anal, LF_GRASHOF_RTOL_DEFAULT, &c, &err) == LF_OK);
    LF_CHECK_NEAR(c.grashof_margin_m, -0.01, 1e-9);
    LF_CHECK(c.grashof == 1 && c.barker_class == 1 && c.barker_type == 2);
    LF_CHECK(strcmp(c.barker_code, "GCRR") == 0);
    LF_CHECK(c.rotates[LF_CRANK] && !c.rotates[LF_COUPLER] && !c.rotates[LF_ROCKER]);
    /* a 1e-3 relative tolerance turns both into change points, SCRR (type 10) */
    LF_CHECK(lf_fourbar_classify(&anal, 1e-3, &c, &err) == LF_OK && c.barker_type == 10);
    LF_CHECK(lf_fourbar_classify(&graph, 1e-2, &c, &err) == LF_OK && c.barker_type == 10);

    /* graphical: toggles at +-2.497 deg, usable 2.50..357.50 on one interval */
    lf_fourbar_range r;
    LF_CHECK(lf_fourbar_range_of(&graph, &r, &err) == LF_OK);
    LF_CHECK(!r.full_rotation && r.nintervals == 1);
    LF_CHECK_NEAR(r.lo_rad[0] / DEG, 2.497, 5e-4);
    LF_CHECK_NEAR(r.hi_rad[0] / DEG, 360 - 2.497, 5e-4);
    lf_fourbar_kin k;
    LF_CHECK(lf_fourbar_position(&graph, LF_BRANCH_OPEN, 0.0, &k, &err) == LF_EASSEMBLY);
    LF_CHECK(lf_fourbar_position(&graph, LF_BRANCH_OPEN, r.lo_rad[0], &k, &err) == LF_OK);
    LF_CHECK_NEAR(k.mu_rad, 0.0, 1e-5);
    LF_CHECK_NEAR(k.toggle_margin, 0.0, 1e-5);
    /* the two branches meet at the toggle */
    lf_fourbar_kin kc;
    LF_CHECK(lf_fourbar_position(&graph, LF_BRANCH_CROSSED, r.lo_rad[0], &kc, &err) == LF_OK);
    LF_CHECK_NEAR(kc.theta_rad[LF_ROCKER], k.theta_rad[LF_ROCKER], 1e-5);

    /* analytical: full rotation, mu = 0.355 deg at th2 = 0, 79.87 deg at 180 */
    LF_CHECK(lf_fourbar_range_of(&anal, &r, &err) == LF_OK);
    LF_CHECK(r.full_rotation);
    LF_CHECK(lf_fourbar_position(&anal, LF_BRANCH_OPEN, 0.0, &k, &err) == LF_OK);
    LF_CHECK_NEAR(k.mu_rad / DEG, 0.355, 5e-4);
    /* coupler and rocker nearly overlap there: th3 and th4 both within 4 deg of the ground */
    LF_CHECK(fabs(k.theta_rad[LF_COUPLER]) < 4 * DEG && fabs(k.theta_rad[LF_ROCKER]) < 4 * DEG);
    LF_CHECK(lf_fourbar_position(&anal, LF_BRANCH_OPEN, PI, &k, &err) == LF_OK);
    LF_CHECK_NEAR(k.mu_rad / DEG, 79.87, 5e-3);
    /* rocker swing 1.80 .. 153.46 deg between the limit positions */
    LF_CHECK(r.nlimits == 4);
    int found_ext = 0, found_fold = 0;
    for (int i = 0; i < r.nlimits; i++) {
        if (r.limit_branch[i] != LF_BRANCH_OPEN) {
            continue;
        }
        lf_fourbar_kin kl;
        LF_CHECK(lf_fourbar_position(&anal, LF_BRANCH_OPEN, r.limit_theta2_rad[i], &kl, &err) ==
                 LF_OK);
        LF_CHECK_NEAR(kl.theta_rad[LF_ROCKER], r.limit_theta4_rad[i], 1e-9);
        LF_CHECK_NEAR(kl.h[LF_ROCKER], 0.0, 1e-7); /* an output extreme */
        if (r.limit_extended[i]) {
            found_ext = fabs(r.limit_theta4_rad[i] / DEG - 1.80) < 5e-3;
        } else {
            found_fold = fabs(r.limit_theta4_rad[i] / DEG - 153.46) < 5e-3;
        }
    }
    LF_CHECK(found_ext && found_fold);
}

/* One example per Barker type (spec §3 table), lengths (d, a, b, c). */
static void test_barker_all(void)
{
    static const struct {
        lf_fourbar fb;
        int type;
        const char *code;
        int rot2, rot3, rot4;
    } cases[] = {
        {{1, 3, 3.5, 2.5}, 1, "GCCC", 1, 1, 1},  {{3, 1, 3.5, 2.5}, 2, "GCRR", 1, 0, 0},
        {{3, 2.5, 1, 3.5}, 3, "GRCR", 0, 1, 0},  {{3, 2.5, 3.5, 1}, 4, "GRRC", 0, 0, 1},
        {{5, 2, 3, 3.5}, 5, "RRR1", 0, 0, 0},    {{2, 5, 3, 3.5}, 6, "RRR2", 0, 0, 0},
        {{2, 3, 5, 3.5}, 7, "RRR3", 0, 0, 0},    {{2, 3, 3.5, 5}, 8, "RRR4", 0, 0, 0},
        {{1, 3, 3.5, 1.5}, 9, "SCCC", 1, 1, 1},  {{3, 1, 3.5, 1.5}, 10, "SCRR", 1, 0, 0},
        {{3, 1.5, 1, 3.5}, 11, "SRCR", 0, 1, 0}, {{3, 1.5, 3.5, 1}, 12, "SRRC", 0, 0, 1},
        {{3, 1, 3, 1}, 13, "S2X", 1, 0, 1},      {{2, 2, 2, 2}, 14, "S3X", 1, 0, 1},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        lf_fourbar_class c;
        LF_CHECK(lf_fourbar_classify(&cases[i].fb, LF_GRASHOF_RTOL_DEFAULT, &c, NULL) == LF_OK);
        LF_CHECK(c.barker_type == cases[i].type);
        LF_CHECK(strcmp(c.barker_code, cases[i].code) == 0);
        LF_CHECK(c.rotates[LF_CRANK] == cases[i].rot2);
        LF_CHECK(c.rotates[LF_COUPLER] == cases[i].rot3);
        LF_CHECK(c.rotates[LF_ROCKER] == cases[i].rot4);
        if (c.barker_type != cases[i].type) {
            fprintf(stderr, "  case %zu: got type %d (%s)\n", i, c.barker_type, c.barker_code);
        }
        /* the crank's full rotation agrees with the range analysis */
        lf_fourbar_range r;
        LF_CHECK(lf_fourbar_range_of(&cases[i].fb, &r, NULL) == LF_OK);
        LF_CHECK(r.full_rotation == cases[i].rot2);
    }
}

/* Numerical check of "fully rotates": sweep the free joint angle of each
 * inversion and see whether the chain closes everywhere. */
static void test_rotation_numeric(void)
{
    int bad = 0;
    for (int i = 0; i < 3000; i++) {
        lf_fourbar fb;
        random_fourbar(&fb);
        lf_fourbar_class c;
        lf_fourbar_classify(&fb, LF_GRASHOF_RTOL_DEFAULT, &c, NULL);
        if (fabs(c.grashof_margin_m) < 1e-3) {
            continue;
        }
        int full = 1;
        for (int j = 0; j < 720 && full; j++) {
            full = lf_fourbar_assemblable(&fb, j * PI / 360);
        }
        if (full != c.rotates[LF_CRANK]) {
            bad++;
        }
        lf_fourbar_inv inv;
        lf_fourbar_invert(&fb, LF_GROUND, LF_ROCKER, &inv, NULL);
        full = 1;
        for (int j = 0; j < 720 && full; j++) {
            full = lf_fourbar_assemblable(&inv.chain, j * PI / 360);
        }
        if (full != c.rotates[LF_ROCKER]) {
            bad++;
        }
    }
    LF_CHECK(bad == 0);
}

/* Range: interiors assemble, outside does not, toggles have zero margin. */
static void test_range_random(void)
{
    int bad = 0;
    for (int i = 0; i < 3000; i++) {
        lf_fourbar fb;
        random_fourbar(&fb);
        lf_fourbar_range r;
        lf_fourbar_range_of(&fb, &r, NULL);
        for (int j = 0; j < r.ntoggles; j++) {
            lf_fourbar_kin k;
            if (lf_fourbar_position(&fb, LF_BRANCH_OPEN, r.toggle_rad[j], &k, NULL) != LF_OK ||
                k.toggle_margin > 1e-5) {
                bad++;
            }
        }
        for (int j = 0; j < 200; j++) {
            double t = -PI + 2 * PI * (j + 0.5) / 200;
            int inside = r.full_rotation;
            for (int q = 0; q < r.nintervals && !inside; q++) {
                inside = (t >= r.lo_rad[q] && t <= r.hi_rad[q]) ||
                         (t + 2 * PI >= r.lo_rad[q] && t + 2 * PI <= r.hi_rad[q]);
            }
            lf_fourbar_kin k;
            int ok = lf_fourbar_position(&fb, LF_BRANCH_CROSSED, t, &k, NULL) == LF_OK;
            if (ok != inside) {
                bad++;
            }
        }
    }
    LF_CHECK(bad == 0);
}

/* Tracker: keeps its branch, reports toggles, refuses to jump a gap. */
static void test_tracker(void)
{
    const lf_fourbar graph = {35, 30.10, 53.11, 48.01};
    lf_fourbar_tracker t;
    lf_error err;
    unsigned ev;
    lf_fourbar_kin k;
    LF_CHECK(lf_fourbar_track_init(&t, &graph, LF_BRANCH_OPEN, 10 * DEG, &err) == LF_OK);
    int nt = 0;
    for (int j = 11; j <= 350; j++) {
        LF_CHECK(lf_fourbar_track(&t, j * DEG, &k, &ev, &err) == LF_OK);
        nt += (ev & LF_TRACK_TOGGLE) != 0;
        LF_CHECK(k.branch == LF_BRANCH_OPEN);
    }
    LF_CHECK(nt == 0);
    /* 350 -> 365 deg jumps over the gap around 0: error, tracker unchanged */
    LF_CHECK(lf_fourbar_track(&t, 365 * DEG, &k, &ev, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "cannot be assembled") != NULL);
    LF_CHECK_NEAR(t.theta2_rad, 350 * DEG, 1e-12);
    /* step onto the toggle and back: reported, branch kept */
    lf_fourbar_range r;
    lf_fourbar_range_of(&graph, &r, NULL);
    LF_CHECK(lf_fourbar_track(&t, r.hi_rad[0], &k, &ev, &err) == LF_OK);
    LF_CHECK(ev & LF_TRACK_TOGGLE);
    LF_CHECK(lf_fourbar_track(&t, 350 * DEG, &k, &ev, &err) == LF_OK);
    LF_CHECK((ev & LF_TRACK_REVERSED) && k.branch == LF_BRANCH_OPEN);

    /* parallelogram (change point at th2 = 0 and pi): passing it is reported */
    const lf_fourbar par = {2, 1, 2, 1};
    LF_CHECK(lf_fourbar_track_init(&t, &par, LF_BRANCH_CROSSED, -5 * DEG, &err) == LF_OK);
    LF_CHECK(lf_fourbar_track(&t, 5 * DEG, &k, &ev, &err) == LF_OK);
    LF_CHECK(ev & LF_TRACK_TOGGLE);
    LF_CHECK(k.branch == LF_BRANCH_CROSSED);
    LF_CHECK(lf_fourbar_track(&t, 10 * DEG, &k, &ev, &err) == LF_OK);
    LF_CHECK(!(ev & LF_TRACK_TOGGLE));
}

/* Inversion: the inverted chain reproduces the original shape and rates. */
static void test_inversion(void)
{
    int bad = 0, n = 0;
    for (int i = 0; i < 2000; i++) {
        lf_fourbar fb;
        random_fourbar(&fb);
        int fixed = 1 + i % 4, input = (i / 4) % 2 ? fixed % 4 + 1 : (fixed + 2) % 4 + 1;
        lf_fourbar_inv inv;
        if (lf_fourbar_invert(&fb, fixed, input, &inv, NULL) != LF_OK) {
            bad++;
            continue;
        }
        lf_fourbar_kin ko, ki;
        lf_branch br = (lf_branch)(i & 1);
        double t2 = urand(-PI, PI);
        if (lf_fourbar_position(&fb, br, t2, &ko, NULL) != LF_OK || ko.toggle_margin < 1e-3) {
            continue;
        }
        double tin;
        lf_branch bin;
        if (lf_fourbar_inv_from_original(&inv, &ko, &tin, &bin, NULL) != LF_OK ||
            lf_fourbar_position(&inv.chain, bin, tin, &ki, NULL) != LF_OK) {
            bad++;
            continue;
        }
        if (ki.toggle_margin < 1e-6) {
            continue; /* inverted chain at its own toggle: coefficients unbounded */
        }
        n++;
        double th[5], h[5], dh[5];
        for (int L = 1; L <= 4; L++) {
            lf_fourbar_inv_link(&inv, &ki, L, &th[L], &h[L], &dh[L], NULL);
        }
        /* shape: relative angles agree */
        for (int L = 2; L <= 4; L++) {
            if (fabs(wrap((th[L] - th[1]) - (ko.theta_rad[L] - ko.theta_rad[1]))) > 1e-9) {
                bad++;
            }
        }
        /* rates: h_inv = (h_k - h_f) / (h_i - h_f) in original coefficients */
        double hf = ko.h[fixed], hi = ko.h[input];
        for (int L = 1; L <= 4; L++) {
            double expect = (ko.h[L] - hf) / (hi - hf);
            if (fabs(h[L] - expect) > 1e-7 * (1 + fabs(expect))) {
                bad++;
            }
        }
        /* a point on each original link: distance to the other link's point */
        double pp[5][2];
        for (int L = 1; L <= 4; L++) {
            lf_point_kin a, b;
            lf_fourbar_inv_point(&inv, &ki, L, 0.3 * L, 0.2 * L, &a, NULL);
            lf_fourbar_link_point(&fb, &ko, L, 0.3 * L, 0.2 * L, &b, NULL);
            pp[L][0] = a.x_m;
            pp[L][1] = a.y_m;
            (void)b;
        }
        lf_point_kin po[5];
        for (int L = 1; L <= 4; L++) {
            lf_fourbar_link_point(&fb, &ko, L, 0.3 * L, 0.2 * L, &po[L], NULL);
        }
        for (int L = 2; L <= 4; L++) {
            double di = hypot(pp[L][0] - pp[1][0], pp[L][1] - pp[1][1]);
            double dn = hypot(po[L].x_m - po[1].x_m, po[L].y_m - po[1].y_m);
            if (fabs(di - dn) > 1e-9) {
                bad++;
            }
        }
        /* the fixed link does not move in the inverted frame */
        if (h[fixed] != 0.0 || fabs(h[input] - 1.0) > 1e-12) {
            bad++;
        }
    }
    LF_CHECK(n > 1000);
    LF_CHECK(bad == 0);
    lf_fourbar_inv inv;
    lf_error err;
    LF_CHECK(lf_fourbar_invert(&E1, LF_GROUND, LF_COUPLER, &inv, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "not adjacent") != NULL);
}

/* Hollow-tube link masses against a direct volume quadrature. */
static void test_masses(void)
{
    lf_leg_def def;
    lf_leg_default(&def);
    def.joint_mass_kg = 0;
    lf_leg_mass lm;
    lf_error err;
    LF_CHECK(lf_leg_masses(&def, &lm, &err) == LF_OK);
    /* quadrature of rho * volume and rho * int (x^2 + y^2) dV over the coupler tube */
    double L = def.coupler_m, R = def.od_m[LF_COUPLER] / 2, r0 = def.id_m[LF_COUPLER] / 2;
    double m = 0, I = 0;
    const int nr = 200, nphi = 64, nx = 200;
    for (int ir = 0; ir < nr; ir++) {
        double rr = r0 + (R - r0) * (ir + 0.5) / nr, dr = (R - r0) / nr;
        for (int ip = 0; ip < nphi; ip++) {
            double phi = 2 * PI * (ip + 0.5) / nphi, y = rr * cos(phi);
            for (int ix = 0; ix < nx; ix++) {
                double x = -L / 2 + L * (ix + 0.5) / nx, dV = rr * dr * (2 * PI / nphi) * (L / nx);
                m += def.density_kg_m3 * dV;
                I += def.density_kg_m3 * dV * (x * x + y * y);
            }
        }
    }
    LF_CHECK_REL(lm.link[LF_COUPLER].mass_kg, m, 1e-9);
    LF_CHECK_REL(lm.link[LF_COUPLER].inertia_kg_m2, I, 1e-4);
    LF_CHECK_NEAR(lm.link[LF_COUPLER].com_x_m, L / 2, 1e-15);
    /* point masses: parallel axis, end masses only (tube density tiny) */
    def.density_kg_m3 = 1e-12;
    def.joint_mass_kg = 0.002;
    def.point_mass_kg[LF_CRANK] = 0.004;
    def.point_frac[LF_CRANK] = 0.25;
    LF_CHECK(lf_leg_masses(&def, &lm, &err) == LF_OK);
    double a = def.crank_m;
    /* 1 g at 0, 1 g at a, 4 g at a/4: total 6 g, CoM = (a + a) / 6 = a/3 */
    LF_CHECK_REL(lm.link[LF_CRANK].mass_kg, 0.006, 1e-6);
    LF_CHECK_REL(lm.link[LF_CRANK].com_x_m, a / 3, 1e-6);
    double Iexp =
        0.001 * (a / 3) * (a / 3) + 0.001 * (2 * a / 3) * (2 * a / 3) + 0.004 * (a / 12) * (a / 12);
    LF_CHECK_REL(lm.link[LF_CRANK].inertia_kg_m2, Iexp, 1e-6);
    /* defaults: tube 8 x 6 mm, 1550 kg/m^3, 1.3 g per joint: 10.87 g (paper: 11 g) */
    lf_leg_default(&def);
    LF_CHECK(lf_leg_masses(&def, &lm, &err) == LF_OK);
    double tube =
        1550 * PI * (0.008 * 0.008 - 0.006 * 0.006) / 4 * (0.035 + 0.03008 + 0.05306 + 0.04815);
    LF_CHECK_REL(lm.total_kg, tube + 4 * 0.0013, 1e-12);
    LF_CHECK_NEAR(lm.total_kg, 0.011, 0.0005);
    /* bad inner diameter */
    def.id_m[LF_ROCKER] = 0.009;
    LF_CHECK(lf_leg_masses(&def, &lm, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "rocker_id_m") != NULL);
}

/* Bad input gets a clear error. */
static void test_bad_input(void)
{
    lf_error err;
    lf_fourbar_kin k;
    lf_fourbar fb = {6, 0, 7, 9};
    LF_CHECK(lf_fourbar_position(&fb, LF_BRANCH_OPEN, 0.1, &k, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "crank length = 0") != NULL);
    fb.crank_m = -2;
    LF_CHECK(lf_fourbar_position(&fb, LF_BRANCH_OPEN, 0.1, &k, &err) == LF_EINVAL);
    fb.crank_m = NAN;
    LF_CHECK(lf_fourbar_position(&fb, LF_BRANCH_OPEN, 0.1, &k, &err) == LF_EINVAL);
    lf_fourbar_class c;
    LF_CHECK(lf_fourbar_classify(&fb, 1e-9, &c, &err) == LF_EINVAL);
    /* a pose that cannot be assembled names the distance and its range */
    const lf_fourbar tr = {2, 3, 5, 3.5};
    LF_CHECK(lf_fourbar_position(&tr, LF_BRANCH_OPEN, 0.0, &k, &err) == LF_EASSEMBLY);
    LF_CHECK(strstr(err.msg, "cannot be assembled at input angle 0 deg") != NULL);
    LF_CHECK(strstr(err.msg, "[1.5, 8.5]") != NULL);
    /* velocities at a toggle are singular */
    lf_fourbar_range r;
    lf_fourbar_range_of(&tr, &r, NULL);
    LF_CHECK(lf_fourbar_kinematics(&tr, LF_BRANCH_OPEN, r.lo_rad[0], 1, 0, &k, &err) ==
             LF_ESINGULAR);
}

/* The analysis is scale-free over the whole allowed length range [1e-100, 1e100]: the
 * rhombus, E1 and the analytical leg scaled by s give the class, range, angles, rates and
 * coefficients of s = 1, the margin and the points times s (before, 1e90 overflowed the
 * closure triangle's area and 1e-200 underflowed it: a rhombus "at a toggle"). */
static void test_scale_invariance(void)
{
    const lf_fourbar base[3] = {{1, 1, 1, 1}, {6, 2, 7, 9}, {35, 30.08, 53.06, 48.15}};
    /* powers of two for all (exact scaling), decimal scales for the chains away from a change
     * point (the rhombus' limit positions at its change point hang on the last bit) */
    const double scales[] = {0x1p-330, 0x1p-200, 0x1p-70, 0x1p70, 0x1p200, 0x1p320,
                             1e-100,   1e-60,    1e-19,   1e20,   1e90,    1.1e99 / 48.15};
    for (int bi = 0; bi < 3; bi++) {
        const lf_fourbar *f1 = &base[bi];
        lf_fourbar_class c1;
        lf_fourbar_range r1;
        lf_fourbar_kin k1[2], v1[2];
        lf_freudenstein_k K1;
        LF_CHECK(lf_fourbar_classify(f1, 1e-9, &c1, NULL) == LF_OK);
        LF_CHECK(lf_fourbar_range_of(f1, &r1, NULL) == LF_OK);
        lf_fourbar_k(f1, &K1);
        for (int b = 0; b < 2; b++) {
            LF_CHECK(lf_fourbar_position(f1, (lf_branch)b, 30 * DEG, &k1[b], NULL) == LF_OK);
            LF_CHECK(lf_fourbar_kinematics(f1, (lf_branch)b, 30 * DEG, 10, 3, &v1[b], NULL) ==
                     LF_OK);
        }
        for (size_t si = 0; si < sizeof scales / sizeof scales[0]; si++) {
            double sc = scales[si];
            if (bi == 0 && si >= 6) {
                continue;
            }
            lf_fourbar fs = {f1->ground_m * sc, f1->crank_m * sc, f1->coupler_m * sc,
                             f1->rocker_m * sc};
            lf_fourbar_class cs;
            lf_fourbar_range rs;
            lf_error err;
            LF_CHECK(lf_fourbar_classify(&fs, 1e-9, &cs, &err) == LF_OK);
            LF_CHECK(cs.barker_type == c1.barker_type && cs.grashof == c1.grashof);
            LF_CHECK(cs.rotates[LF_CRANK] == c1.rotates[LF_CRANK] &&
                     cs.rotates[LF_COUPLER] == c1.rotates[LF_COUPLER] &&
                     cs.rotates[LF_ROCKER] == c1.rotates[LF_ROCKER]);
            LF_CHECK(isfinite(cs.grashof_margin_m));
            LF_CHECK_NEAR(cs.grashof_margin_m / sc, c1.grashof_margin_m, 1e-12 * f1->coupler_m);
            lf_freudenstein_k Ks;
            lf_fourbar_k(&fs, &Ks);
            LF_CHECK_REL(Ks.K3, K1.K3, 1e-12);
            LF_CHECK_REL(Ks.K5, K1.K5, 1e-12);
            LF_CHECK(lf_fourbar_range_of(&fs, &rs, &err) == LF_OK);
            LF_CHECK(rs.full_rotation == r1.full_rotation && rs.nintervals == r1.nintervals &&
                     rs.ntoggles == r1.ntoggles && rs.nlimits == r1.nlimits);
            for (int q = 0; q < rs.nintervals && q < r1.nintervals; q++) {
                LF_CHECK_NEAR(rs.lo_rad[q], r1.lo_rad[q], 1e-12);
                LF_CHECK_NEAR(rs.hi_rad[q], r1.hi_rad[q], 1e-12);
            }
            for (int q = 0; q < rs.nlimits && q < r1.nlimits; q++) {
                LF_CHECK_NEAR(rs.limit_theta4_rad[q], r1.limit_theta4_rad[q], 1e-12);
            }
            for (int b = 0; b < 2; b++) {
                lf_fourbar_kin k, v;
                LF_CHECK(lf_fourbar_position(&fs, (lf_branch)b, 30 * DEG, &k, &err) == LF_OK);
                for (int L = LF_COUPLER; L <= LF_ROCKER; L++) {
                    LF_CHECK_NEAR(k.theta_rad[L], k1[b].theta_rad[L], 1e-12);
                    LF_CHECK_NEAR(k.h[L], k1[b].h[L], 1e-12);
                    LF_CHECK_NEAR(k.dh_per_rad[L], k1[b].dh_per_rad[L], 1e-11);
                }
                LF_CHECK_NEAR(k.mu_rad, k1[b].mu_rad, 1e-12);
                LF_CHECK_NEAR(k.toggle_margin, k1[b].toggle_margin, 1e-12);
                LF_CHECK(k.toggle_margin > 0.1); /* 30 deg from the rhombus' change point */
                double len = f1->coupler_m;
                LF_CHECK_NEAR(k.bx_m / sc, k1[b].bx_m, 1e-12 * len);
                LF_CHECK_NEAR(k.by_m / sc, k1[b].by_m, 1e-12 * len);
                LF_CHECK(lf_fourbar_kinematics(&fs, (lf_branch)b, 30 * DEG, 10, 3, &v, &err) ==
                         LF_OK);
                LF_CHECK_NEAR(v.omega_rad_s[LF_ROCKER], v1[b].omega_rad_s[LF_ROCKER], 1e-11);
                LF_CHECK_NEAR(v.alpha_rad_s2[LF_ROCKER], v1[b].alpha_rad_s2[LF_ROCKER], 1e-9);
                lf_point_kin p, p1;
                LF_CHECK(lf_fourbar_link_point(&fs, &v, LF_COUPLER, 0.5 * fs.coupler_m, 0.3, &p,
                                               &err) == LF_OK);
                LF_CHECK(lf_fourbar_link_point(f1, &v1[b], LF_COUPLER, 0.5 * f1->coupler_m, 0.3,
                                               &p1, &err) == LF_OK);
                LF_CHECK_NEAR(p.ax_m_s2 / sc, p1.ax_m_s2, 1e-9 * len);
                LF_CHECK_NEAR(p.ky_m / sc, p1.ky_m, 1e-12 * len);
            }
        }
    }
}

/* Lengths outside [1e-100, 1e100] or spanning more than 1e12 are rejected, naming the
 * link, the value and the allowed range; chains that cannot close have an empty range. */
static void test_length_limits(void)
{
    lf_error err;
    lf_fourbar_kin k;
    lf_fourbar fb = {1e101, 1e101, 1e101, 1e101};
    LF_CHECK(lf_fourbar_check(&fb, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "ground length = 1e+101: must lie in [1e-100, 1e+100]") != NULL);
    fb = (lf_fourbar){1e-90, 1e-90, 1e-101, 1e-90};
    LF_CHECK(lf_fourbar_position(&fb, LF_BRANCH_OPEN, 0.5, &k, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "coupler length = 1e-101: must lie in") != NULL);
    fb = (lf_fourbar){1, 1e-13, 1, 1};
    LF_CHECK(lf_fourbar_check(&fb, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "longest link (ground 1) is 1e+13 times the shortest (crank") != NULL);
    fb = (lf_fourbar){1, 1e-12, 1, 1}; /* the largest ratio allowed */
    LF_CHECK(lf_fourbar_check(&fb, &err) == LF_OK);
    LF_CHECK(lf_fourbar_position(&fb, LF_BRANCH_OPEN, 0.5, &k, &err) == LF_OK);
    LF_CHECK(isfinite(k.theta_rad[LF_ROCKER]) && isfinite(k.h[LF_ROCKER]));
    fb = (lf_fourbar){1e100, 1e100, 1e100, 1e100};
    LF_CHECK(lf_fourbar_check(&fb, &err) == LF_OK);
    /* the longest link longer than the other three together: no crank angle assembles */
    const lf_fourbar open_chain = {1, 1, 1, 10};
    lf_fourbar_range r;
    LF_CHECK(lf_fourbar_range_of(&open_chain, &r, &err) == LF_OK && r.nintervals == 0);
    LF_CHECK(lf_fourbar_position(&open_chain, LF_BRANCH_OPEN, 0.5, &k, &err) == LF_EASSEMBLY);
}

/* Corrupted inversions and kinematic states, overflowing rates and tube
 * dimensions beyond the [leg] table: LF_EINVAL naming the argument, never
 * an out-of-bounds read or a non-finite result returned with LF_OK. */
static void test_robustness(void)
{
    lf_error err;
    lf_fourbar_inv inv;
    LF_CHECK(lf_fourbar_invert(&E1, 3, 4, &inv, &err) == LF_OK);
    lf_fourbar_kin k;
    LF_CHECK(lf_fourbar_kinematics(&inv.chain, LF_BRANCH_OPEN, 0.7, 1.0, 0.0, &k, &err) == LF_OK);
    double th = 0, h = 0, dh = 0;
    LF_CHECK(lf_fourbar_inv_link(&inv, &k, 2, &th, &h, &dh, &err) == LF_OK);
    lf_fourbar_inv bad = inv;
    bad.role[2] = 77;
    LF_CHECK(lf_fourbar_inv_link(&bad, &k, 2, &th, &h, &dh, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "role[2]") != NULL && strstr(err.msg, "77") != NULL);
    lf_point_kin pt;
    LF_CHECK(lf_fourbar_inv_point(&bad, &k, 2, 0.5, 0.0, &pt, &err) == LF_EINVAL);
    bad = inv;
    bad.role[1] = -3;
    LF_CHECK(lf_fourbar_inv_link(&bad, &k, 1, &th, &h, &dh, &err) == LF_EINVAL);
    bad = inv;
    bad.fixed = 9;
    lf_fourbar_kin ko;
    LF_CHECK(lf_fourbar_position(&E1, LF_BRANCH_OPEN, 0.4, &ko, &err) == LF_OK);
    lf_branch br;
    LF_CHECK(lf_fourbar_inv_from_original(&bad, &ko, &th, &br, &err) == LF_EINVAL);
    LF_CHECK(lf_fourbar_inv_from_original(&inv, &ko, &th, &br, &err) == LF_OK);
    ko.theta_rad[3] = NAN;
    LF_CHECK(lf_fourbar_inv_from_original(&inv, &ko, &th, &br, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "theta_rad[3]") != NULL);
    /* a non-finite state entry: LF_EINVAL, not a NaN point */
    LF_CHECK(lf_fourbar_kinematics(&E1, LF_BRANCH_OPEN, 0.3, 1.0, 0.0, &k, &err) == LF_OK);
    LF_CHECK(lf_fourbar_link_point(&E1, &k, LF_COUPLER, 1.0, 0.2, &pt, &err) == LF_OK);
    k.theta_rad[3] = NAN;
    LF_CHECK(lf_fourbar_link_point(&E1, &k, LF_COUPLER, 1.0, 0.2, &pt, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "theta_rad[3]") != NULL);
    /* rates beyond the double range */
    LF_CHECK(lf_fourbar_kinematics(&E1, LF_BRANCH_OPEN, 0.3, 1e160, 0.0, &k, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "1e+160") != NULL);
    LF_CHECK(lf_fourbar_kinematics(&E1, LF_BRANCH_OPEN, 0.3, 1e100, 0.0, &k, &err) == LF_OK);
    /* tube dimensions against the [leg] table */
    lf_leg_def def;
    lf_leg_default(&def);
    lf_leg_mass lm;
    LF_CHECK(lf_leg_validate(&def, &err) == LF_OK);
    def.od_m[2] = 1e200;
    LF_CHECK(lf_leg_validate(&def, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "crank_od_m") != NULL && strstr(err.msg, "1e+200") != NULL);
    LF_CHECK(lf_leg_masses(&def, &lm, &err) == LF_EINVAL);
    lf_leg_default(&def);
    def.point_mass_kg[LF_ROCKER] = 1e300;
    LF_CHECK(lf_leg_masses(&def, &lm, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "rocker_point_mass_kg") != NULL);
    lf_leg_default(&def);
    def.density_kg_m3 = 1e308;
    LF_CHECK(lf_leg_masses(&def, &lm, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "density_kg_m3") != NULL);
    /* every row of the [leg] table is checked: NaN in a double (a length: by the four-bar
     * check, any unit), -1 in the branch */
    int nrows = 0;
    for (size_t i = 0; i < lf_leg_table.nrows; i++) {
        const lf_param *p = &lf_leg_table.rows[i];
        lf_leg_default(&def);
        if (p->type == LF_PT_DOUBLE) {
            double v = NAN;
            memcpy((char *)&def + p->offset, &v, sizeof v);
        } else {
            int v = -1;
            memcpy((char *)&def + p->offset, &v, sizeof v);
        }
        char want[64];
        int is_length = strcmp(p->key, "ground_m") == 0 || strcmp(p->key, "crank_m") == 0 ||
                        strcmp(p->key, "coupler_m") == 0 || strcmp(p->key, "rocker_m") == 0;
        if (is_length) {
            snprintf(want, sizeof want, "four-bar: %.*s length = nan", (int)strlen(p->key) - 2,
                     p->key);
        } else {
            snprintf(want, sizeof want, "[leg] %s = ", p->key);
        }
        LF_CHECK(lf_leg_validate(&def, &err) == LF_EINVAL && strstr(err.msg, want) == err.msg);
        if (strstr(err.msg, want) != err.msg) {
            fprintf(stderr, "  want '%s', got: %s\n", want, err.msg);
        }
        nrows++;
    }
    LF_CHECK(nrows >= 20); /* the table is there: 25 rows when this was written */
}

int main(void)
{
    LF_RUN(test_e1_position);
    LF_RUN(test_e1_rates);
    LF_RUN(test_e1_fd);
    LF_RUN(test_d1_inertia);
    LF_RUN(test_random_closure);
    LF_RUN(test_rates_fd);
    LF_RUN(test_paper_linkages);
    LF_RUN(test_barker_all);
    LF_RUN(test_rotation_numeric);
    LF_RUN(test_range_random);
    LF_RUN(test_tracker);
    LF_RUN(test_inversion);
    LF_RUN(test_masses);
    LF_RUN(test_bad_input);
    LF_RUN(test_scale_invariance);
    LF_RUN(test_length_limits);
    LF_RUN(test_robustness);
    LF_TEST_MAIN_END();
}

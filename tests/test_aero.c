/* SPDX-License-Identifier: MIT */
/* The strip kernel against analytic results: the modified Theodorsen function
 * table (spec 3.1 item 2), the steady glide (spec 3.1 item 1: finite-wing lift
 * slope and elliptic induced drag), Garrick's plunging-plate thrust and
 * efficiency, symmetry and conservation identities, low-speed behaviour of
 * the extension, and continuity across the stall boundary. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "lf_test.h"

#define DEG (LFI_AERO_PI / 180.0)

/* ---- helpers ---- */

static void defaults(lf_wing_def *w, lf_air_def *a, lf_mst_def *m)
{
    lf_wing_default(w);
    lf_air_default(a);
    lf_mst_default(m);
}

static lf_wing *make(const lf_wing_def *w, const lf_air_def *a, const lf_mst_def *m)
{
    lf_wing *wg = NULL;
    lf_error e;
    lf_status s = lf_wing_create(w, a, m, &wg, &e);
    if (s != LF_OK) {
        fprintf(stderr, "lf_wing_create: %s\n", e.msg);
    }
    return wg;
}

/* Loads at time t at speed U (level, theta_a from the def), states NULL. */
static lf_aero_loads eval_at(const lf_wing *wg, double U, double t, double *strips)
{
    lf_aero_input in = {0};
    lf_aero_loads ld;
    lf_error e;
    in.t_s = t;
    in.u_air_m_s = U;
    lf_wing_flap(wg, t, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
    if (lf_wing_eval(wg, &in, NULL, NULL, &ld, strips, &e) != LF_OK) {
        fprintf(stderr, "lf_wing_eval: %s\n", e.msg);
        memset(&ld, 0, sizeof ld);
        ld.lift_N = NAN;
    }
    return ld;
}

/* ---- modified Theodorsen function, spec 3.1 item 2 ---- */

static void test_ck_table(void)
{
    static const double k[5] = {0.05, 0.10, 0.20, 0.50, 1.00};
    static const double F[5] = {0.9929, 0.9734, 0.9140, 0.7703, 0.6982};
    static const double G[5] = {-0.0483, -0.0908, -0.1469, -0.1570, -0.1032};
    static const double Gk[5] = {-0.9654, -0.9084, -0.7346, -0.3141, -0.1032};
    for (int i = 0; i < 5; i++) {
        double f, g, gk;
        lf_jones_ck(NULL, 4.8, k[i], &f, &g, &gk);
        LF_CHECK_NEAR(f, F[i], 6e-5); /* the table has four decimals */
        LF_CHECK_NEAR(g, G[i], 6e-5);
        LF_CHECK_NEAR(gk, Gk[i], 6e-5);
    }
    double f, g, gk;
    lf_jones_ck(NULL, 3.0, 0.5, &f, &g, NULL);
    LF_CHECK_NEAR(f, 0.8406, 6e-5);
    LF_CHECK_NEAR(g, -0.1398, 6e-5);
    /* limits: k -> 0: F' = 1, G' = 0, G'/k = -C1/C2; k -> inf: F' = 1 - C1 (C1 0.33708, C2
     * 0.34183 at AR 4.8) */
    lf_jones_ck(NULL, 4.8, 0, &f, &g, &gk);
    LF_CHECK_NEAR(f, 1, 1e-15);
    LF_CHECK_NEAR(g, 0, 1e-15);
    LF_CHECK_NEAR(gk, -0.33708 / 0.34183, 5e-5);
    lf_jones_ck(NULL, 4.8, 1e8, &f, &g, NULL);
    LF_CHECK_NEAR(f, 1 - 0.33708, 1e-5);
    LF_CHECK_NEAR(g, 0, 1e-8);
}

/* The ends of the domain: finite limits, never NaN from inf / inf, and NaN
 * only outside the domain. */
static void test_ck_limits(void)
{
    double f = -1, g = -1, gk = -1;
    lf_jones_ck(NULL, 0.0, 0.0, &f, &g, &gk);
    LF_CHECK(f == 1.0 && g == 0.0 && gk == 0.0);
    lf_jones_ck(NULL, 0.0, 0.7, &f, &g, &gk);
    LF_CHECK(f == 1.0 && g == 0.0 && gk == 0.0);
    /* continuous with a tiny aspect ratio, and finite for a subnormal one */
    double f1, g1, gk1;
    lf_jones_ck(NULL, 1e-12, 0.7, &f1, &g1, &gk1);
    LF_CHECK_NEAR(f1, 1.0, 1e-12);
    LF_CHECK_NEAR(g1, 0.0, 1e-11);
    lf_jones_ck(NULL, 1e-320, 0.7, &f1, &g1, &gk1);
    LF_CHECK(isfinite(f1) && isfinite(g1) && isfinite(gk1));
    /* AR = inf: the two-dimensional constants, matching a huge AR */
    lf_jones_ck(NULL, INFINITY, 0.3, &f, &g, &gk);
    lf_jones_ck(NULL, 1e300, 0.3, &f1, &g1, &gk1);
    LF_CHECK(isfinite(f) && isfinite(g) && isfinite(gk));
    LF_CHECK_NEAR(f, f1, 1e-15);
    LF_CHECK_NEAR(g, g1, 1e-15);
    /* k^2 beyond the double range: F' = 1 - C1 */
    lf_jones_ck(NULL, 4.8, 1e200, &f, &g, &gk);
    LF_CHECK_NEAR(f, 1 - 0.33708, 1e-5);
    LF_CHECK(g == 0.0 && gk == 0.0);
    lf_jones_ck(NULL, 4.8, INFINITY, &f, &g, &gk);
    LF_CHECK_NEAR(f, 1 - 0.33708, 1e-5);
    /* outside the domain: NaN */
    lf_jones_ck(NULL, -1.0, 0.5, &f, &g, &gk);
    LF_CHECK(isnan(f) && isnan(g) && isnan(gk));
    lf_jones_ck(NULL, NAN, 0.5, &f, &g, &gk);
    LF_CHECK(isnan(f) && isnan(g) && isnan(gk));
    /* a regular point is unchanged */
    lf_jones_ck(NULL, 4.8, 0.5, &f, &g, &gk);
    LF_CHECK_NEAR(f, 0.7703, 6e-5);
}

/* The sample count in a wider type: no int overflow, capped; size results
 * that leave the double range are errors naming the inputs. */
static void test_counts_and_size_overflow(void)
{
    lf_aero_case_def c;
    lf_aero_case_default(&c);
    c.cycles = 3;
    c.steps_per_cycle = 40;
    LF_CHECK(lf_aero_run_samples(&c) == 121);
    c.cycles = 10000;
    c.steps_per_cycle = 100000;
    LF_CHECK(lf_aero_run_samples(&c) == 1000000001);
    c.cycles = INT_MAX;
    c.steps_per_cycle = INT_MAX;
    LF_CHECK(lf_aero_run_samples(&c) == INT_MAX);
    c.cycles = -3;
    c.steps_per_cycle = 40;
    LF_CHECK(lf_aero_run_samples(&c) == 0);
    LF_CHECK(lf_aero_run_samples(NULL) == 0);
    lf_error e;
    double W = -1, V = -1;
    LF_CHECK(lf_size_weight(1e200, 1e200, 1e200, 1, &W, &e) == LF_EINVAL);
    LF_CHECK(W == -1 && strstr(e.msg, "size.lift_coefficient = 1e+200") != NULL);
    LF_CHECK(strstr(e.msg, "flight.speed_m_s = 1e+200") != NULL);
    LF_CHECK(lf_size_speed(1e-200, 1e-200, 1e200, 1e-200, &V, &e) == LF_EINVAL);
    LF_CHECK(V == -1 && strstr(e.msg, "size.weight_N = 1e+200") != NULL);
    LF_CHECK(lf_size_speed(1e200, 1e200, 1e-200, 1e200, &V, &e) == LF_EINVAL); /* V = 0 */
    LF_CHECK(lf_size_weight(0.873, 1.25, 10, 0.0121, &W, &e) == LF_OK);
    LF_CHECK(W == 0.5 * 0.873 * 1.25 * 10 * 10 * 0.0121);
    LF_CHECK(lf_size_speed(0.873, 1.25, W, 0.0121, &V, &e) == LF_OK);
    LF_CHECK_NEAR(V, 10, 1e-12);
}

/* ---- steady glide, spec 3.1 item 1 ---- */

/* CL and CD = -T/(qS) of the rigid, non-flapping AR 4.8 elliptical wing at rho 1.225, U 10. */
static void glide(int ext, double thbar, double alpha0, double eta, double *CL, double *CD)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    defaults(&w, &a, &m);
    w.span_m = 0.3;
    w.area_m2 = 0;
    w.aspect_ratio = 4.8;
    w.amplitude_rad = 0;
    w.theta_a_rad = thbar;
    a.density_kg_m3 = 1.225;
    m.dynamic_stall = ext;
    m.alpha0_rad = alpha0;
    m.eta_s = eta;
    m.cdf_coef = 0; /* no friction: the chordwise force is suction and camber only */
    lf_wing *wg = make(&w, &a, &m);
    lf_wing_info info;
    lf_wing_get_info(wg, &info);
    lf_aero_loads ld = eval_at(wg, 10, 0.0123, NULL);
    double qS = 0.5 * 1.225 * 100 * info.area_m2;
    *CL = ld.lift_N / qS;
    *CD = -ld.thrust_N / qS;
    lf_wing_free(wg);
}

static void test_glide(void)
{
    double CL, CD;
    /* theta_bar 4 deg, alpha0 0, eta_s 1: CL 0.30957 (linear 0.30963), CD 0.006370 */
    glide(0, 4 * DEG, 0, 1, &CL, &CD);
    LF_CHECK_NEAR(CL, 0.30957, 5e-6);
    LF_CHECK_NEAR(CD, 0.006370, 5e-7);
    double ar = 4.8, CLlin = 2 * LFI_AERO_PI * ar / (ar + 2) * 4 * DEG;
    LF_CHECK_NEAR(CLlin, 0.30963, 5e-6);
    LF_CHECK_REL(CL, CLlin, 3e-4);                        /* equal to leading order */
    LF_CHECK_REL(CD, CL * CL / (LFI_AERO_PI * ar), 3e-3); /* elliptic induced drag */
    /* theta_bar 3 deg, alpha0 2 deg, eta_s 1: CL 0.38666, CD 0.009929 vs 0.009914 */
    glide(0, 3 * DEG, 2 * DEG, 1, &CL, &CD);
    LF_CHECK_NEAR(CL, 0.38666, 5e-6);
    LF_CHECK_NEAR(CD, 0.009929, 5e-7);
    LF_CHECK_REL(CD, CL * CL / (LFI_AERO_PI * ar), 3e-3);
    /* eta_s 0.98: CD 0.010018 */
    glide(0, 3 * DEG, 2 * DEG, 0.98, &CL, &CD);
    LF_CHECK_NEAR(CD, 0.010018, 5e-7);
    /* the extension agrees with DeLaurier to leading order in the angle */
    double CLe, CDe;
    glide(1, 4 * DEG, 0, 1, &CLe, &CDe);
    glide(0, 4 * DEG, 0, 1, &CL, &CD);
    fprintf(stderr, "glide 4 deg: off CL %.6f CD %.7f, on CL %.6f CD %.7f\n", CL, CD, CLe, CDe);
    LF_CHECK_REL(CLe, CL, 2e-3);
    LF_CHECK_REL(CDe, CD, 1e-2);
}

/* ---- Garrick's plunging plate (2-D limit, small amplitude) ---- */

/* Mean thrust and power coefficients of a plate of chord c plunging h = h0 cos(wt) (down +),
 * attached, no friction, eta_s = 1, AR -> infinity. */
static void plunge(int ext, double kred, double h0c, double *CT, double *CP)
{
    lf_air_def a = {1.225, 1.5e-5};
    lf_mst_def m;
    lf_mst_default(&m);
    m.dynamic_stall = ext;
    m.alpha0_rad = 0;
    m.eta_s = 1;
    m.cdf_coef = 0;
    m.cmac = 0;
    m.stall_max_rad = 1.5;
    m.stall_min_rad = -1.5;
    lfi_aero_consts k;
    lfi_aero_consts_init(&k, &a, &m, 1e9);
    const double U = 10, c = 0.1, dy = 1, om = 2 * kred * U / c, h0 = h0c * c;
    const int M = 64;
    double T = 0, P = 0;
    for (int j = 0; j < M; j++) {
        double t = 2 * LFI_AERO_PI / om * j / M;
        lfi_aero_kin s = {0};
        s.U = U;
        s.omega = om;
        s.hdot = -h0 * om * sin(om * t);
        s.hddot = -h0 * om * om * cos(om * t);
        lfi_aero_strip o;
        lfi_aero_strip_eval(&k, c, dy, &s, NULL, &o);
        T += o.dfx / M; /* theta = 0: thrust is the chordwise force */
        P += o.power / M;
    }
    double q = 0.5 * 1.225 * U * U * c * dy;
    *CT = T / q;
    *CP = P / (q * U);
}

static void test_garrick(void)
{
    static const double ks[3] = {0.1, 0.5, 1.0};
    for (int ext = 0; ext < 2; ext++) {
        for (int i = 0; i < 3; i++) {
            double CT, CP, F, G;
            const double h0c = 0.002;
            plunge(ext, ks[i], h0c, &CT, &CP);
            /* 2-D Jones/Scherer fit constants: C1 -> 0.5, C2 -> 0.181 */
            lf_mst_def m;
            lf_mst_default(&m);
            lf_jones_ck(&m, 1e9, ks[i], &F, &G, NULL);
            double CTg = 4 * LFI_AERO_PI * ks[i] * ks[i] * h0c * h0c * (F * F + G * G);
            double CPg = 4 * LFI_AERO_PI * ks[i] * ks[i] * h0c * h0c * F;
            LF_CHECK_REL(CT, CTg, 1e-3);
            LF_CHECK_REL(CP, CPg, 1e-3);
            LF_CHECK_REL(CT / CP, (F * F + G * G) / F, 1e-3); /* Garrick's efficiency */
        }
    }
}

/* ---- symmetry and conservation ---- */

static void test_symmetry(void)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    for (int ext = 0; ext < 2; ext++) {
        defaults(&w, &a, &m);
        w.theta_a_rad = 0;
        m.alpha0_rad = 0;
        m.cmac = 0;
        m.dynamic_stall = ext;
        m.tau1 = 0; /* quasi-static separation: the loads are a function of time alone */
        m.tau2 = 0;
        lf_wing *wg = make(&w, &a, &m);
        const int N = lf_wing_strips(wg);
        double *st = malloc(sizeof(double) * 2 * N * LF_STRIP_NCOMP);
        const double Tp = 1 / w.frequency_hz;
        double maxerr = 0, scale = 0, mean = 0;
        for (int j = 0; j < 40; j++) {
            double t = Tp * j / 80.0;
            lf_aero_loads l1 = eval_at(wg, 10, t, st);
            lf_aero_loads l2 = eval_at(wg, 10, t + Tp / 2, NULL);
            scale = fmax(scale, fabs(l1.lift_N));
            maxerr = fmax(maxerr, fabs(l1.lift_N + l2.lift_N));     /* L(t+T/2) = -L(t) */
            maxerr = fmax(maxerr, fabs(l1.thrust_N - l2.thrust_N)); /* T(t+T/2) = T(t) */
            maxerr = fmax(maxerr, fabs(l1.power_W - l2.power_W) / 10);
            mean += (l1.lift_N + l2.lift_N) / 80;
            /* the two wings mirror each other and the strips add up to the totals */
            double sl = 0, stt = 0, mirror = 0;
            for (int i = 0; i < 2 * N; i++) {
                sl += st[i * LF_STRIP_NCOMP + LF_STRIP_DL];
                stt += st[i * LF_STRIP_NCOMP + LF_STRIP_DT];
            }
            for (int i = 0; i < N * LF_STRIP_NCOMP; i++) {
                mirror = fmax(mirror, fabs(st[i] - st[N * LF_STRIP_NCOMP + i]));
            }
            LF_CHECK_NEAR(sl, l1.lift_N, 1e-13);
            LF_CHECK_NEAR(stt, l1.thrust_N, 1e-13);
            LF_CHECK(mirror == 0);
            for (int i = 0; i < N; i++) {
                const double *s = &st[i * LF_STRIP_NCOMP];
                LF_CHECK_NEAR(s[LF_STRIP_DN], s[LF_STRIP_DNC] + s[LF_STRIP_DNA], 1e-15);
            }
        }
        LF_CHECK(scale > 0.1);
        LF_CHECK_NEAR(maxerr, 0, 1e-12 * scale);
        LF_CHECK_NEAR(mean, 0, 1e-13);
        free(st);
        lf_wing_free(wg);
    }
}

/* Input power of a rigid wing is the work of the drive against the air's hinge moment:
 * P = -2 betadot M_hinge (both wings), attached or separated. */
static void test_power_identity(void)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    for (int ext = 0; ext < 2; ext++) {
        defaults(&w, &a, &m);
        w.amplitude_rad = 35 * DEG; /* strips separate on both strokes */
        m.dynamic_stall = ext;
        lf_wing *wg = make(&w, &a, &m);
        double worst = 0, scale = 0;
        for (int j = 0; j < 50; j++) {
            lf_aero_input in = {0};
            lf_aero_loads ld;
            in.t_s = j / (50 * w.frequency_hz);
            in.u_air_m_s = 10;
            lf_wing_flap(wg, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
            lf_wing_eval(wg, &in, NULL, NULL, &ld, NULL, NULL);
            worst = fmax(worst, fabs(ld.power_W + 2 * in.betadot_rad_s * ld.hinge_moment_Nm));
            scale = fmax(scale, fabs(ld.power_W));
        }
        LF_CHECK(scale > 0.1);
        LF_CHECK_NEAR(worst, 0, 1e-12 * scale);
        lf_wing_free(wg);
    }
}

/* Only the relative wind matters: tilting the body by a with the wing incidence reduced by a
 * gives the same lift, thrust, power and hinge moment, and body forces rotated by a. */
static void test_frame_invariance(void)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    for (int ext = 0; ext < 2; ext++) {
        defaults(&w, &a, &m);
        w.mean_dihedral_rad = 10 * DEG;
        m.dynamic_stall = ext;
        lf_wing *w1 = make(&w, &a, &m);
        const double ab = 7 * DEG, U = 9;
        w.theta_a_rad -= ab;
        lf_wing *w2 = make(&w, &a, &m);
        for (int j = 0; j < 7; j++) {
            lf_aero_input in = {0};
            lf_aero_loads l1, l2;
            in.t_s = j * 0.0097;
            in.q_rad_s = 0.3;
            in.qdot_rad_s2 = -2;
            lf_wing_flap(w1, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
            in.u_air_m_s = U;
            lf_wing_eval(w1, &in, NULL, NULL, &l1, NULL, NULL);
            in.u_air_m_s = U * cos(ab);
            in.w_air_m_s = U * sin(ab);
            lf_wing_eval(w2, &in, NULL, NULL, &l2, NULL, NULL);
            LF_CHECK_NEAR(l2.lift_N, l1.lift_N, 1e-12);
            LF_CHECK_NEAR(l2.thrust_N, l1.thrust_N, 1e-12);
            LF_CHECK_NEAR(l2.power_W, l1.power_W, 1e-12);
            LF_CHECK_NEAR(l2.hinge_moment_Nm, l1.hinge_moment_Nm, 1e-13);
            LF_CHECK_NEAR(l2.airspeed_m_s, U, 1e-13);
            LF_CHECK_NEAR(l2.theta_a_rad, l1.theta_a_rad, 1e-14);
            /* FRD body axes: X = T cos a + L sin a, Z = T sin a - L cos a */
            LF_CHECK_NEAR(l2.fx_N, l2.thrust_N * cos(ab) + l2.lift_N * sin(ab), 1e-12);
            LF_CHECK_NEAR(l2.fz_N, l2.thrust_N * sin(ab) - l2.lift_N * cos(ab), 1e-12);
            LF_CHECK_NEAR(l1.fz_N, -l1.lift_N, 1e-12);
        }
        lf_wing_free(w1);
        lf_wing_free(w2);
    }
}

/* ---- low speed: finite, continuous to U = 0, physical ---- */

static int finite_loads(const lf_aero_loads *l)
{
    return isfinite(l->fx_N) && isfinite(l->fz_N) && isfinite(l->my_Nm) && isfinite(l->lift_N) &&
           isfinite(l->thrust_N) && isfinite(l->power_W) && isfinite(l->hinge_moment_Nm);
}

static void test_low_speed(void)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    defaults(&w, &a, &m);
    lf_wing *wg = make(&w, &a, &m);
    const int N = lf_wing_strips(wg), ns = lf_wing_nstates(wg);
    LF_CHECK(ns == N);
    double x[LF_WING_MAX_STRIPS], xd[LF_WING_MAX_STRIPS], st[2 * LF_WING_MAX_STRIPS * 8];
    lf_wing_init_states(wg, x);
    for (int i = 0; i < N; i++) {
        x[i] = 0.3 + 0.05 * i; /* partly separated */
    }
    double worst_cont = 0, scale = 0, Pmean = 0;
    for (int j = 0; j < 64; j++) {
        double t = j / (64 * w.frequency_hz);
        lf_aero_input in = {0};
        in.t_s = t;
        lf_wing_flap(wg, t, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
        lf_aero_loads l0, l1, l5;
        LF_CHECK(lf_wing_eval(wg, &in, x, xd, &l0, st, NULL) == LF_OK);
        int ok = finite_loads(&l0);
        for (int i = 0; i < ns; i++) {
            ok = ok && isfinite(xd[i]);
        }
        for (int i = 0; i < 2 * N * LF_STRIP_NCOMP; i++) {
            ok = ok && isfinite(st[i]);
        }
        LF_CHECK(ok);
        in.u_air_m_s = 1e-7;
        lf_wing_eval(wg, &in, x, xd, &l1, NULL, NULL);
        in.u_air_m_s = 0.05;
        lf_wing_eval(wg, &in, x, xd, &l5, NULL, NULL);
        LF_CHECK(finite_loads(&l5));
        scale = fmax(scale, fabs(l0.fz_N));
        worst_cont = fmax(worst_cont, fabs(l1.fz_N - l0.fz_N) + fabs(l1.fx_N - l0.fx_N) +
                                          fabs(l1.power_W - l0.power_W));
        Pmean += l0.power_W / 64;
    }
    LF_CHECK(scale > 0.01);
    LF_CHECK_NEAR(worst_cont, 0, 1e-4 * scale); /* continuous at U = 0 */
    LF_CHECK(Pmean > 0);                        /* flapping in still air costs power */
    /* at rest (no flow, no flapping) there is no load and no state change */
    lf_aero_input rest = {0};
    lf_aero_loads lr;
    LF_CHECK(lf_wing_eval(wg, &rest, x, xd, &lr, NULL, NULL) == LF_OK);
    LF_CHECK(lr.fx_N == 0 && lr.fz_N == 0 && lr.power_W == 0 && xd[0] == 0);
    /* the whole cycle run at 0.05 m/s and at 0 */
    lf_aero_case_def c;
    lf_aero_case_default(&c);
    c.cycles = 3;
    lf_aero_summary sm;
    lf_error e;
    double us[2] = {0.05, 0};
    for (int k = 0; k < 2; k++) {
        c.speed_m_s = us[k];
        LF_CHECK(lf_aero_run(wg, &c, &sm, NULL, &e) == LF_OK);
        LF_CHECK(isfinite(sm.mean_lift_N) && isfinite(sm.mean_thrust_N) &&
                 isfinite(sm.mean_power_W) && isfinite(sm.CL_mean));
        LF_CHECK(sm.mean_power_W > 0);
        fprintf(stderr, "U = %g m/s: mean lift %.5f N, thrust %.5f N, power %.4f W\n", us[k],
                sm.mean_lift_N, sm.mean_thrust_N, sm.mean_power_W);
    }
    LF_CHECK(sm.efficiency_valid == 0 && sm.CL_mean == 0);
    lf_wing_free(wg);
    /* DeLaurier's small-angle model refuses U = 0 with a message naming the switch */
    m.dynamic_stall = 0;
    wg = make(&w, &a, &m);
    lf_aero_input in = {0};
    lf_aero_loads ld;
    LF_CHECK(lf_wing_eval(wg, &in, NULL, NULL, &ld, NULL, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "dynamic_stall") != NULL && strstr(e.msg, "U = 0") != NULL);
    in.u_air_m_s = 0.05; /* small but positive: finite */
    lf_wing_flap(wg, 0.01, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
    LF_CHECK(lf_wing_eval(wg, &in, NULL, NULL, &ld, NULL, &e) == LF_OK && finite_loads(&ld));
    lf_wing_free(wg);
}

/* ---- the stall boundary ---- */

/* Largest change of the glide lift coefficient between neighbouring pitch angles theta_a =
 * 5..25 deg in steps of h (deg). */
static double glide_max_jump(int ext, double h)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    defaults(&w, &a, &m);
    w.amplitude_rad = 0;
    m.dynamic_stall = ext;
    m.tau1 = 0;
    m.tau2 = 0;
    double prev = NAN, jump = 0;
    for (double th = 5; th <= 25; th += h) {
        w.theta_a_rad = th * DEG;
        lf_wing *wg = make(&w, &a, &m);
        lf_aero_loads ld = eval_at(wg, 10, 0, NULL);
        double cl = ld.lift_N / (0.5 * a.density_kg_m3 * 100 * 0.0121);
        if (!isnan(prev)) {
            jump = fmax(jump, fabs(cl - prev));
        }
        prev = cl;
        lf_wing_free(wg);
    }
    return jump;
}

/* Largest change of L(t) between neighbouring samples over the paper case, with states. */
static double history_max_jump(int ext, int spc)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    defaults(&w, &a, &m);
    w.amplitude_rad = 30 * DEG;
    m.dynamic_stall = ext;
    lf_wing *wg = make(&w, &a, &m);
    lf_aero_case_def c;
    lf_aero_case_default(&c);
    c.cycles = 2;
    c.steps_per_cycle = spc;
    int n = lf_aero_run_samples(&c);
    double *L = malloc(sizeof(double) * n), *X = malloc(sizeof(double) * n * 12);
    lf_aero_series ser = {0};
    ser.lift_N = L;
    ser.attached = X;
    lf_aero_summary sm;
    lf_aero_run(wg, &c, &sm, &ser, NULL);
    double jump = 0;
    for (int j = spc; j < n - 1; j++) {
        jump = fmax(jump, fabs(L[j + 1] - L[j]));
    }
    LF_CHECK(sm.min_attached_fraction < 0.5); /* the case does cross the stall boundary */
    free(L);
    free(X);
    lf_wing_free(wg);
    return jump;
}

static void test_stall_continuity(void)
{
    /* quasi-static: with the extension the lift is continuous in the angle (the jump shrinks
     * with the step); DeLaurier's switch jumps whatever the step */
    double on1 = glide_max_jump(1, 0.02), on2 = glide_max_jump(1, 0.01);
    double off1 = glide_max_jump(0, 0.02), off2 = glide_max_jump(0, 0.01);
    fprintf(stderr, "glide CL max step: on %.5f / %.5f, off %.5f / %.5f\n", on1, on2, off1, off2);
    LF_CHECK(on2 < 0.6 * on1);
    LF_CHECK(on1 < 0.02);
    LF_CHECK(off2 > 0.2 && off1 > 0.2);
    /* in time, with the separation state: L(t) is continuous */
    double h1 = history_max_jump(1, 400), h2 = history_max_jump(1, 800);
    double d1 = history_max_jump(0, 400), d2 = history_max_jump(0, 800);
    fprintf(stderr, "L(t) max step: on %.5f / %.5f N, off %.5f / %.5f N\n", h1, h2, d1, d2);
    LF_CHECK(h2 < 0.6 * h1);
    LF_CHECK(d2 > 0.8 * d1);
}

/* With zero time constants and a step curve the separation reduces to DeLaurier's switch. */
static void test_switch_reduction(void)
{
    LF_CHECK(lfi_aero_sep_curve(13 * DEG, -13 * DEG, 13 * DEG, 0) == 1.0);
    LF_CHECK(lfi_aero_sep_curve(nextafter(13 * DEG, 1), -13 * DEG, 13 * DEG, 0) == 0.0);
    LF_CHECK(lfi_aero_sep_curve(-13 * DEG, -13 * DEG, 13 * DEG, 0) == 1.0);
    LF_CHECK(lfi_aero_sep_curve(nextafter(-13 * DEG, -1), -13 * DEG, 13 * DEG, 0) == 0.0);
    LF_CHECK_NEAR(lfi_aero_sep_curve(14 * DEG, -13 * DEG, 13 * DEG, 2 * DEG), 0.5, 1e-12);
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    defaults(&w, &a, &m);
    w.amplitude_rad = 30 * DEG;
    m.tau1 = 0;
    m.tau2 = 0;
    m.stall_width_rad = 0;
    lf_wing *wg = make(&w, &a, &m);
    LF_CHECK(lf_wing_nstates(wg) == 0);
    int n0 = 0, n1 = 0, other = 0;
    for (int j = 0; j < 40; j++) {
        lf_aero_input in = {0};
        lf_aero_loads ld;
        double X[LF_WING_MAX_STRIPS];
        in.t_s = j / (40 * w.frequency_hz);
        in.u_air_m_s = 10;
        lf_wing_flap(wg, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
        lfi_aero_wing_eval(wg, &in, NULL, NULL, &ld, NULL, X, NULL);
        for (int i = 0; i < 12; i++) {
            n0 += X[i] == 0;
            n1 += X[i] == 1;
            other += X[i] != 0 && X[i] != 1;
        }
    }
    LF_CHECK(n0 > 0 && n1 > 0 && other == 0);
    lf_wing_free(wg);
}

/* The split evaluation the flight stage uses (prepare once per instant, finish at the trial
 * pitch accelerations of the apparent-mass coupling) gives exactly lf_wing_eval's loads and
 * state derivatives, also when one preparation is finished several times. */
static void test_split_eval(void)
{
    for (int ext = 0; ext < 2; ext++) {
        for (int twist = 0; twist < 2; twist++) {
            lf_wing_def w;
            lf_air_def a;
            lf_mst_def m;
            defaults(&w, &a, &m);
            m.dynamic_stall = ext;
            w.amplitude_rad = 30 * DEG;
            w.twist_rad_per_m = twist ? 2.0 : 0.0;
            lf_wing *wg = make(&w, &a, &m);
            int ns = lf_wing_nstates(wg);
            LF_CHECK(ns == (ext ? w.strips : 0));
            lfi_aero_wing_cache *cache = malloc(sizeof *cache);
            int same = 0, total = 0;
            for (int j = 0; j < 25; j++) {
                lf_aero_input in = {0};
                in.t_s = j / (25 * w.frequency_hz);
                in.u_air_m_s = 6 + 0.2 * j;
                in.w_air_m_s = 0.5 - 0.05 * j;
                in.q_rad_s = 0.3 * sin(j);
                lf_wing_flap(wg, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
                double x[LF_WING_MAX_STRIPS], xd0[LF_WING_MAX_STRIPS], xd1[LF_WING_MAX_STRIPS];
                for (int i = 0; i < ns; i++) {
                    x[i] = (i % 5) * 0.26 - 0.02; /* includes values outside [0, 1] */
                }
                LF_CHECK(lfi_aero_wing_prepare(wg, &in, ns ? x : NULL, cache, NULL) == LF_OK);
                const double qd[3] = {0.0, 150.0 * cos(j), -40.0};
                for (int r = 0; r < 3; r++) {
                    lf_aero_loads l0, l1;
                    memset(xd0, 0, sizeof xd0);
                    memset(xd1, 0, sizeof xd1);
                    in.qdot_rad_s2 = qd[r];
                    LF_CHECK(lf_wing_eval(wg, &in, ns ? x : NULL, xd0, &l0, NULL, NULL) == LF_OK);
                    lfi_aero_wing_finish(wg, cache, qd[r], xd1, &l1, NULL, NULL);
                    same += memcmp(&l0, &l1, sizeof l0) == 0 && memcmp(xd0, xd1, sizeof xd0) == 0;
                    total++;
                }
            }
            LF_CHECK(same == total);
            /* the input check is the same too */
            lf_aero_input bad = {0};
            bad.u_air_m_s = NAN;
            lf_error e;
            LF_CHECK(lfi_aero_wing_prepare(wg, &bad, NULL, cache, &e) == LF_EINVAL);
            LF_CHECK(strstr(e.msg, "u_air_m_s") != NULL);
            free(cache);
            lf_wing_free(wg);
        }
    }
}

/* Linear dynamic twist theta_w = -tau y sin(wt) is nose-down on the downstroke (pitfall P3):
 * with tau = Gamma w / U it cancels the plunge angle hdot/U = y Gamma w sin(wt) / U of every
 * strip, so at low reduced frequency the lift oscillation almost vanishes; the opposite twist
 * doubles it. */
static double lift_swing(int ext, double tau)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    defaults(&w, &a, &m);
    w.frequency_hz = 2;
    w.amplitude_rad = 15 * DEG;
    w.theta_a_rad = 0;
    w.twist_rad_per_m = tau;
    m.dynamic_stall = ext;
    m.stall_max_rad = 1.5;
    m.stall_min_rad = -1.5;
    lf_wing *wg = make(&w, &a, &m);
    double lo = 1e300, hi = -1e300;
    for (int j = 0; j < 64; j++) {
        lf_aero_loads ld = eval_at(wg, 10, j / (64 * w.frequency_hz), NULL);
        lo = fmin(lo, ld.lift_N);
        hi = fmax(hi, ld.lift_N);
    }
    lf_wing_free(wg);
    return hi - lo;
}

static void test_twist_feathering(void)
{
    const double tau = 15 * DEG * 2 * LFI_AERO_PI * 2 / 10; /* Gamma w / U, rad/m */
    for (int ext = 0; ext < 2; ext++) {
        double rigid = lift_swing(ext, 0), feather = lift_swing(ext, tau);
        double anti = lift_swing(ext, -tau);
        fprintf(stderr, "twist: lift swing rigid %.5f N, feathering %.5f N, opposite %.5f N\n",
                rigid, feather, anti);
        LF_CHECK(feather < 0.08 * rigid); /* residual: the 3/4-chord pitch-rate term, ~5 % */
        LF_CHECK(anti > 1.8 * rigid);
    }
}

int main(void)
{
    LF_RUN(test_twist_feathering);
    LF_RUN(test_ck_table);
    LF_RUN(test_ck_limits);
    LF_RUN(test_counts_and_size_overflow);
    LF_RUN(test_glide);
    LF_RUN(test_garrick);
    LF_RUN(test_symmetry);
    LF_RUN(test_power_identity);
    LF_RUN(test_frame_invariance);
    LF_RUN(test_low_speed);
    LF_RUN(test_stall_continuity);
    LF_RUN(test_switch_reduction);
    LF_RUN(test_split_eval);
    LF_TEST_MAIN_END();
}

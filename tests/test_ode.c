/* SPDX-License-Identifier: MIT */
/* The CVODE wrapper and RK4 against closed-form solutions, conservation laws,
 * the analytic impact times of a bouncing ball and an independent RK4 solution
 * of the stiff Robertson problem. */
#include "lf_test.h"
#include "ode/ode.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double G = 9.81;
static const double PI = 3.14159265358979323846;

/* ---- right-hand sides ---------------------------------------------------- */

static int rhs_decay(double t, const double *y, double *yd, void *u)
{
    (void)t;
    yd[0] = -*(const double *)u * y[0];
    return 0;
}

/* x'' = -w^2 x as (x, v) */
static int rhs_osc(double t, const double *y, double *yd, void *u)
{
    (void)t;
    const double w = *(const double *)u;
    yd[0] = y[1];
    yd[1] = -w * w * y[0];
    return 0;
}

/* vertical free fall (z, vz) */
static int rhs_fall(double t, const double *y, double *yd, void *u)
{
    (void)t;
    (void)u;
    yd[0] = y[1];
    yd[1] = -G;
    return 0;
}

static int root_ground(double t, const double *y, double *g, void *u)
{
    (void)t;
    (void)u;
    g[0] = y[0];
    return 0;
}

/* the same crossing seen by two functions of opposite sign, and one that never fires */
static int root_three(double t, const double *y, double *g, void *u)
{
    (void)u;
    g[0] = y[0];
    g[1] = -3.0 * y[0];
    g[2] = t - 100.0;
    return 0;
}

static int root_x(double t, const double *y, double *g, void *u)
{
    (void)t;
    (void)u;
    g[0] = y[0];
    return 0;
}

/* Robertson's chemical kinetics (stiff) */
static int rhs_robertson(double t, const double *y, double *yd, void *u)
{
    (void)t;
    (void)u;
    yd[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    yd[2] = 3e7 * y[1] * y[1];
    yd[1] = -yd[0] - yd[2];
    return 0;
}

/* fails (non-recoverably) after t = 0.5 */
static int rhs_fail(double t, const double *y, double *yd, void *u)
{
    (void)u;
    if (t > 0.5)
        return -1;
    yd[0] = -y[0];
    return 0;
}

static int rhs_fail_at_once(double t, const double *y, double *yd, void *u)
{
    (void)t;
    (void)y;
    (void)yd;
    (void)u;
    return -1;
}

static int rhs_recoverable_always(double t, const double *y, double *yd, void *u)
{
    (void)t;
    (void)y;
    (void)yd;
    (void)u;
    return 1;
}

/* a derivative that becomes NaN past t = 0.3 */
static int rhs_nan(double t, const double *y, double *yd, void *u)
{
    (void)u;
    yd[0] = t > 0.3 ? NAN : -y[0];
    return 0;
}

/* y' = y cos t, y = exp(sin t) */
static int rhs_expsin(double t, const double *y, double *yd, void *u)
{
    (void)u;
    yd[0] = y[0] * cos(t);
    return 0;
}

/* ---- tests ---------------------------------------------------------------- */

static void test_decay(void)
{
    for (int m = 0; m < 2; m++) {
        double k = 2.0, y0 = 1.0, y = 0, t = 0;
        lfi_ode_opts o;
        lfi_ode_opts_default(&o);
        o.rtol = 1e-10;
        o.atol = 1e-14;
        o.method = m == 0 ? LFI_ODE_ADAMS : LFI_ODE_BDF;
        lf_error err = {0};
        lfi_ode *ode = lfi_ode_create(1, rhs_decay, &k, &o, 0.0, &y0, &err);
        LF_CHECK(ode != NULL);
        if (!ode)
            return;
        double maxerr = 0;
        for (int i = 1; i <= 50; i++) {
            int ev = 99;
            LF_CHECK(lfi_ode_advance(ode, 0.1 * i, &t, &y, &ev, NULL, &err) == LF_OK);
            LF_CHECK(ev == -1);
            LF_CHECK_NEAR(t, 0.1 * i, 0.0);
            maxerr = fmax(maxerr, fabs(y - exp(-k * t)));
        }
        fprintf(stderr, "decay (%s): max |y - exp(-kt)| = %.3g over t in [0, 5]\n",
                m == 0 ? "Adams" : "BDF", maxerr);
        LF_CHECK(maxerr < 1e-8);
        long nst = 0, nfe = 0;
        lfi_ode_stats(ode, &nst, &nfe);
        LF_CHECK(nst > 0 && nfe >= nst);
        lfi_ode_free(ode);
    }
}

static void test_oscillator(void)
{
    for (int m = 0; m < 3; m++) { /* Adams+Newton, BDF+Newton, Adams+fixed point */
        double w = 3.0, y0[2] = {1.0, 0.0}, y[2], t = 0;
        lfi_ode_opts o;
        lfi_ode_opts_default(&o);
        /* BDF damps oscillations (its global error here is ~100 rtol, measured
         * 1.2e-8 at rtol 1e-10): it needs a 10x tighter rtol for the same
         * accuracy, which is why Adams is the default for mechanics. */
        o.rtol = m == 1 ? 1e-11 : 1e-10;
        o.atol = 1e-12;
        o.method = m == 1 ? LFI_ODE_BDF : LFI_ODE_ADAMS;
        o.iteration = m == 2 ? LFI_ODE_FIXEDPOINT : LFI_ODE_NEWTON;
        lf_error err = {0};
        lfi_ode *ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, y0, &err);
        LF_CHECK(ode != NULL);
        if (!ode)
            return;
        const double E0 = 0.5 * w * w; /* 1/2 v^2 + 1/2 w^2 x^2 */
        double maxerr = 0, maxdE = 0;
        for (int i = 1; i <= 100; i++) { /* 10 s, ~4.8 periods */
            LF_CHECK(lfi_ode_advance(ode, 0.1 * i, &t, y, NULL, NULL, &err) == LF_OK);
            maxerr = fmax(maxerr, fabs(y[0] - cos(w * t)));
            maxerr = fmax(maxerr, fabs(y[1] + w * sin(w * t)) / w);
            double E = 0.5 * y[1] * y[1] + 0.5 * w * w * y[0] * y[0];
            maxdE = fmax(maxdE, fabs(E - E0) / E0);
        }
        fprintf(stderr, "oscillator (%s, rtol %g): max error %.3g, max |dE/E| %.3g over 10 s\n",
                m == 1 ? "BDF" : (m == 2 ? "Adams, fixed point" : "Adams"), o.rtol, maxerr, maxdE);
        LF_CHECK(maxerr < 1e-8);
        if (m != 1) {
            LF_CHECK(maxdE < 1e-8);
        } else { /* BDF is dissipative on an undamped oscillator: energy only decreases */
            double E = 0.5 * y[1] * y[1] + 0.5 * w * w * y[0] * y[0];
            LF_CHECK(E < E0);
        }
        lfi_ode_free(ode);
    }
}

/* The corrector's convergence coefficient: a looser test (1 instead of CVODE's 0.1) stops
 * the fixed-point iteration sooner, so fewer right-hand sides per step. The iteration error
 * then adds to the truncation error: on this smooth oscillator the global error grows from
 * 2.2e-9 to 1.6e-8 (measured) at rtol 1e-10, so the bound for coef 1 is 1e-7, not the
 * 1e-8 of the default; the trade is measured for the flight in docs/performance.md. A bad
 * value is refused in words. */
static void test_conv_coef(void)
{
    double per_step[2] = {0, 0};
    const double coef[2] = {0.1, 1.0};
    for (int k = 0; k < 2; k++) {
        double w = 3.0, y0[2] = {1.0, 0.0}, y[2], t = 0;
        lfi_ode_opts o;
        lfi_ode_opts_default(&o);
        o.rtol = 1e-10;
        o.atol = 1e-12;
        o.iteration = LFI_ODE_FIXEDPOINT;
        o.nonlin_conv_coef = coef[k];
        lf_error err = {0};
        lfi_ode *ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, y0, &err);
        LF_CHECK(ode != NULL);
        if (!ode)
            return;
        double maxerr = 0;
        for (int i = 1; i <= 100; i++) {
            LF_CHECK(lfi_ode_advance(ode, 0.1 * i, &t, y, NULL, NULL, &err) == LF_OK);
            maxerr = fmax(maxerr, fabs(y[0] - cos(w * t)));
        }
        long nst = 0, nfe = 0;
        lfi_ode_stats(ode, &nst, &nfe);
        per_step[k] = (double)nfe / (double)nst;
        fprintf(stderr, "conv coef %g: %ld steps, %.2f rhs per step, max error %.3g\n", coef[k],
                nst, per_step[k], maxerr);
        LF_CHECK(maxerr < (k == 0 ? 1e-8 : 1e-7));
        lfi_ode_free(ode);
    }
    LF_CHECK(per_step[1] < per_step[0]);
    const double bad[2] = {-1.0, NAN};
    for (int k = 0; k < 2; k++) {
        double w = 3.0, y0[2] = {1.0, 0.0};
        lfi_ode_opts o;
        lfi_ode_opts_default(&o);
        o.nonlin_conv_coef = bad[k];
        lf_error err = {0};
        lfi_ode *ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, y0, &err);
        LF_CHECK(ode == NULL && strstr(err.msg, "nonlin_conv_coef") != NULL);
        lfi_ode_free(ode);
    }
}

/* Per-component absolute tolerances: a loose atol on one component costs
 * fewer steps and stays within its own tolerance; a tight one is unchanged;
 * bad input is refused with a message; the setting survives a reinit. */
static void test_vector_tolerances(void)
{
    double w = 3.0, y0[2] = {1.0, 0.0}, y[2], t = 0;
    long steps[2] = {0, 0};
    double maxerr[2] = {0, 0};
    for (int m = 0; m < 2; m++) {
        lfi_ode_opts o;
        lfi_ode_opts_default(&o);
        o.rtol = 1e-10;
        o.atol = 1e-12;
        lf_error err = {0};
        lfi_ode *ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, y0, &err);
        LF_CHECK(ode != NULL);
        if (!ode)
            return;
        if (m == 1) {
            const double atol[2] = {1e-12, 1e-12};
            LF_CHECK(lfi_ode_set_tolerances(ode, 1e-6, atol, &err) == LF_OK);
            const double bad[2] = {1e-12, -1.0};
            lf_error e2 = {0};
            LF_CHECK(lfi_ode_set_tolerances(ode, 1e-6, bad, &e2) != LF_OK && e2.msg[0] != '\0');
            LF_CHECK(lfi_ode_reinit(ode, 0.0, y0, &err) == LF_OK); /* keeps the tolerances */
        }
        for (int i = 1; i <= 50; i++) {
            LF_CHECK(lfi_ode_advance(ode, 0.1 * i, &t, y, NULL, NULL, &err) == LF_OK);
            maxerr[m] = fmax(maxerr[m], fabs(y[0] - cos(w * t)));
        }
        lfi_ode_stats(ode, &steps[m], NULL);
        lfi_ode_free(ode);
    }
    fprintf(stderr,
            "vector tolerances: rtol 1e-10: %ld steps, error %.3g; rtol 1e-6: %ld steps, "
            "error %.3g\n",
            steps[0], maxerr[0], steps[1], maxerr[1]);
    LF_CHECK(steps[1] < steps[0]); /* the looser tolerance was applied */
    LF_CHECK(maxerr[0] < 1e-8);
    LF_CHECK(maxerr[1] < 1e-3); /* and the looser solution is still an approximation */
    LF_CHECK(maxerr[1] > maxerr[0]);
}

static void test_ball_drop(void)
{
    const double h = 1.0;
    double y0[2] = {h, 0.0}, y[2], t = 0;
    lfi_ode_opts o;
    lfi_ode_opts_default(&o);
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.nroots = 1;
    o.roots = root_ground;
    int dir = -1;
    o.root_dir = &dir;
    lf_error err = {0};
    lfi_ode *ode = lfi_ode_create(2, rhs_fall, NULL, &o, 0.0, y0, &err);
    LF_CHECK(ode != NULL);
    if (!ode)
        return;
    int ev = -7, evs[1] = {7};
    LF_CHECK(lfi_ode_advance(ode, 10.0, &t, y, &ev, evs, &err) == LF_OK);
    const double tex = sqrt(2.0 * h / G);
    fprintf(stderr, "ball drop: t_hit = %.15f s, exact %.15f s, diff %.3g s\n", t, tex, t - tex);
    LF_CHECK(ev == 0);
    LF_CHECK(evs[0] == -1);
    LF_CHECK_NEAR(t, tex, 1e-9);
    LF_CHECK_NEAR(y[0], 0.0, 1e-9);
    LF_CHECK_NEAR(y[1], -sqrt(2.0 * G * h), 1e-8);
    lfi_ode_free(ode);
}

/* x = cos t: falls through 0 at pi/2, rises through 0 at 3 pi/2 */
static void test_direction_filter(void)
{
    const double expect[3] = {1.5 * PI, 0.5 * PI, 0.5 * PI};
    const int dirs[3] = {+1, -1, 0};
    const int sign[3] = {+1, -1, -1};
    for (int k = 0; k < 3; k++) {
        double w = 1.0, y0[2] = {1.0, 0.0}, y[2], t = 0;
        lfi_ode_opts o;
        lfi_ode_opts_default(&o);
        o.rtol = 1e-10;
        o.atol = 1e-12;
        o.nroots = 1;
        o.roots = root_x;
        o.root_dir = &dirs[k];
        lf_error err = {0};
        lfi_ode *ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, y0, &err);
        LF_CHECK(ode != NULL);
        if (!ode)
            return;
        int ev = -1, evs[1] = {0};
        LF_CHECK(lfi_ode_advance(ode, 6.0, &t, y, &ev, evs, &err) == LF_OK);
        LF_CHECK(ev == 0);
        LF_CHECK(evs[0] == sign[k]);
        LF_CHECK_NEAR(t, expect[k], 1e-8);
        lfi_ode_free(ode);
    }
}

static void test_simultaneous_events(void)
{
    double y0[2] = {1.0, 0.0}, y[2], t = 0;
    lfi_ode_opts o;
    lfi_ode_opts_default(&o);
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.nroots = 3;
    o.roots = root_three;
    lf_error err = {0};
    lfi_ode *ode = lfi_ode_create(2, rhs_fall, NULL, &o, 0.0, y0, &err);
    LF_CHECK(ode != NULL);
    if (!ode)
        return;
    int ev = -1, evs[3] = {5, 5, 5};
    LF_CHECK(lfi_ode_advance(ode, 10.0, &t, y, &ev, evs, &err) == LF_OK);
    LF_CHECK(ev == 0);      /* the lowest index that fired */
    LF_CHECK(evs[0] == -1); /* z falls through 0 */
    LF_CHECK(evs[1] == +1); /* -3 z rises through 0 at the same instant */
    LF_CHECK(evs[2] == 0);  /* t - 100 has not fired */
    LF_CHECK_NEAR(t, sqrt(2.0 / G), 1e-9);
    lfi_ode_free(ode);
}

/* Bounces with restitution e: impact k (k >= 1) at
 * t_k = t_1 (1 + 2 e + ... + 2 e^(k-1)), apex between impacts e^(2k) h. */
static void test_bounce_reinit(void)
{
    const double h = 1.0, e = 0.8;
    double y0[2] = {h, 0.0}, y[2], t = 0;
    lfi_ode_opts o;
    lfi_ode_opts_default(&o);
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.nroots = 1;
    o.roots = root_ground;
    int dir = -1;
    o.root_dir = &dir;
    lf_error err = {0};
    lfi_ode *ode = lfi_ode_create(2, rhs_fall, NULL, &o, 0.0, y0, &err);
    LF_CHECK(ode != NULL);
    if (!ode)
        return;
    const double t1 = sqrt(2.0 * h / G);
    double texact = t1, term = 2.0 * t1;
    long nst_prev = 0;
    for (int k = 1; k <= 4; k++) {
        int ev = -1;
        LF_CHECK(lfi_ode_advance(ode, 100.0, &t, y, &ev, NULL, &err) == LF_OK);
        LF_CHECK(ev == 0);
        LF_CHECK_NEAR(t, texact, 1e-9);
        LF_CHECK_NEAR(y[1], -sqrt(2.0 * G * h) * pow(e, k - 1), 1e-8);
        double yb[2] = {0.0, -e * y[1]};
        LF_CHECK(lfi_ode_reinit(ode, t, yb, &err) == LF_OK);
        /* the next apex: vz = 0 at t + vz0/g, height e^(2k) h */
        double tap = t + yb[1] / G, ya[2];
        LF_CHECK(lfi_ode_advance(ode, tap, &t, ya, &ev, NULL, &err) == LF_OK);
        LF_CHECK(ev == -1);
        LF_CHECK_REL(ya[0], pow(e, 2 * k) * h, 1e-8);
        term *= e;
        texact += term;
        long nst = 0;
        lfi_ode_stats(ode, &nst, NULL);
        LF_CHECK(nst > nst_prev); /* counters accumulate over re-initialisations */
        nst_prev = nst;
    }
    lfi_ode_free(ode);
}

static void test_robertson(void)
{
    /* independent reference: classical RK4 with h = 2e-5 s (h * |lambda_max| < 0.1) */
    double yr[3] = {1.0, 0.0, 0.0};
    lf_error err = {0};
    LF_CHECK(lfi_ode_rk4(3, rhs_robertson, NULL, 0.0, 40.0, 2000000, yr, &err) == LF_OK);

    double y0[3] = {1.0, 0.0, 0.0}, y[3], t = 0;
    lfi_ode_opts o;
    lfi_ode_opts_default(&o);
    o.method = LFI_ODE_BDF;
    o.rtol = 1e-8;
    o.atol = 1e-14;
    lfi_ode *ode = lfi_ode_create(3, rhs_robertson, NULL, &o, 0.0, y0, &err);
    LF_CHECK(ode != NULL);
    if (!ode)
        return;
    LF_CHECK(lfi_ode_advance(ode, 40.0, &t, y, NULL, NULL, &err) == LF_OK);
    fprintf(stderr, "Robertson t=40: BDF %.10g %.10g %.10g, RK4 %.10g %.10g %.10g\n", y[0], y[1],
            y[2], yr[0], yr[1], yr[2]);
    /* literature (Hairer & Wanner II; SUNDIALS cvRoberts_dns): 0.7158, 9.186e-6, 0.2842 */
    LF_CHECK_REL(y[0], yr[0], 1e-6);
    LF_CHECK_REL(y[1], yr[1], 1e-5);
    LF_CHECK_REL(y[2], yr[2], 1e-6);
    LF_CHECK_NEAR(y[0], 0.7158, 1e-4);
    LF_CHECK_NEAR(y[1], 9.186e-6, 1e-9);
    LF_CHECK_NEAR(y[2], 0.2842, 1e-4);
    LF_CHECK_NEAR(y[0] + y[1] + y[2], 1.0, 1e-8); /* mass conservation */
    /* far into the stiff regime, where an explicit method would need ~1e9 steps */
    LF_CHECK(lfi_ode_advance(ode, 4e5, &t, y, NULL, NULL, &err) == LF_OK);
    long nst = 0;
    lfi_ode_stats(ode, &nst, NULL);
    fprintf(stderr, "Robertson to t=4e5 with BDF: %ld steps, y1 = %.6g\n", nst, y[0]);
    LF_CHECK(nst < 5000);
    LF_CHECK_NEAR(y[0] + y[1] + y[2], 1.0, 1e-7);
    LF_CHECK(y[1] > 0.0);
    lfi_ode_free(ode);
}

/* A one-state integration from y = 1 that must fail with both phrases in the message. */
static void expect_failure(lfi_ode_rhs_fn rhs, double tout, const char *flag, const char *phrase)
{
    double y0 = 1.0, y = 0, t = 0;
    lf_error err = {0};
    lfi_ode *ode = lfi_ode_create(1, rhs, NULL, NULL, 0.0, &y0, &err);
    LF_CHECK(ode != NULL);
    if (!ode)
        return;
    LF_CHECK(lfi_ode_advance(ode, tout, &t, &y, NULL, NULL, &err) == LF_ESOLVER);
    LF_CHECK(strstr(err.msg, flag) != NULL);
    LF_CHECK(strstr(err.msg, phrase) != NULL);
    if (!strstr(err.msg, phrase))
        fprintf(stderr, "  message was: %s\n", err.msg);
    lfi_ode_free(ode);
}

static void test_failures(void)
{
    double y0 = 1.0, y = 0, t = 0;
    lf_error err = {0};
    lfi_ode *ode = lfi_ode_create(1, rhs_fail, NULL, NULL, 0.0, &y0, &err);
    LF_CHECK(ode != NULL);
    if (ode) {
        lf_status st = lfi_ode_advance(ode, 2.0, &t, &y, NULL, NULL, &err);
        fprintf(stderr, "failing RHS message: %s\n", err.msg);
        LF_CHECK(st == LF_ESOLVER);
        LF_CHECK(err.code == LF_ESOLVER);
        LF_CHECK(strstr(err.msg, "CV_RHSFUNC_FAIL") != NULL);
        /* the message names the last good time and the time the RHS failed */
        double tgood = -1, tbad = -1;
        const char *p = strstr(err.msg, "failed at t = ");
        const char *q = strstr(err.msg, "returned -1 at t = ");
        LF_CHECK(p && sscanf(p, "failed at t = %lf", &tgood) == 1);
        LF_CHECK(q && sscanf(q, "returned -1 at t = %lf", &tbad) == 1);
        LF_CHECK(tgood > 0.0 && tgood <= 0.5);
        LF_CHECK(tbad > 0.5 && tbad < 2.0);
        lfi_ode_free(ode);
    }

    expect_failure(rhs_fail_at_once, 1.0, "CV_RHSFUNC_FAIL", "returned -1 at t = 0 s");
    expect_failure(rhs_recoverable_always, 1.0, "CV_FIRST_RHSFUNC_ERR", "returned 1");

    ode = lfi_ode_create(1, rhs_nan, NULL, NULL, 0.0, &y0, &err);
    LF_CHECK(ode != NULL);
    if (ode) {
        LF_CHECK(lfi_ode_advance(ode, 0.2, &t, &y, NULL, NULL, &err) == LF_OK);
        LF_CHECK_NEAR(y, exp(-0.2), 1e-7);
        LF_CHECK(lfi_ode_advance(ode, 1.0, &t, &y, NULL, NULL, &err) == LF_ESOLVER);
        fprintf(stderr, "NaN RHS message: %s\n", err.msg);
        LF_CHECK(strstr(err.msg, "non-finite derivative of state 0") != NULL);
        lfi_ode_free(ode);
    }

    /* too few steps allowed */
    lfi_ode_opts o;
    lfi_ode_opts_default(&o);
    o.max_steps = 10;
    double w = 50.0, yo[2] = {1.0, 0.0}, yy[2];
    ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, yo, &err);
    LF_CHECK(ode != NULL);
    if (ode) {
        LF_CHECK(lfi_ode_advance(ode, 10.0, &t, yy, NULL, NULL, &err) == LF_ESOLVER);
        LF_CHECK(strstr(err.msg, "CV_TOO_MUCH_WORK") != NULL);
        lfi_ode_free(ode);
    }

    /* invalid input is LF_EINVAL naming the quantity */
    lfi_ode_opts_default(&o);
    o.rtol = 0.0;
    LF_CHECK(lfi_ode_create(1, rhs_decay, &w, &o, 0.0, &y0, &err) == NULL);
    LF_CHECK(err.code == LF_EINVAL && strstr(err.msg, "rtol") != NULL);
    lfi_ode_opts_default(&o);
    o.nroots = 2;
    LF_CHECK(lfi_ode_create(1, rhs_decay, &w, &o, 0.0, &y0, &err) == NULL);
    LF_CHECK(err.code == LF_EINVAL && strstr(err.msg, "nroots") != NULL);
    double ynan = NAN;
    LF_CHECK(lfi_ode_create(1, rhs_decay, &w, NULL, 0.0, &ynan, &err) == NULL);
    LF_CHECK(err.code == LF_EINVAL && strstr(err.msg, "y0[0]") != NULL);
    LF_CHECK(lfi_ode_create(0, rhs_decay, &w, NULL, 0.0, &y0, &err) == NULL);
    LF_CHECK(err.code == LF_EINVAL);
}

static void test_step_and_stop(void)
{
    double w = 1.0, y0[2] = {1.0, 0.0}, y[2], t = 0;
    lfi_ode_opts o;
    lfi_ode_opts_default(&o);
    o.rtol = 1e-10;
    o.atol = 1e-12;
    lf_error err = {0};
    lfi_ode *ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, y0, &err);
    LF_CHECK(ode != NULL);
    if (!ode)
        return;
    /* single steps: strictly increasing, never past tout, each on the solution */
    int nsteps = 0, mono = 1, onsol = 1;
    double tprev = 0.0;
    while (t < 1.0 && nsteps < 100000) {
        LF_CHECK(lfi_ode_step(ode, 1.0, &t, y, NULL, NULL, &err) == LF_OK);
        mono &= t > tprev && t <= 1.0;
        onsol &= fabs(y[0] - cos(t)) < 1e-8;
        tprev = t;
        nsteps++;
    }
    LF_CHECK(mono);
    LF_CHECK(onsol);
    LF_CHECK(nsteps > 2);
    LF_CHECK_NEAR(t, 1.0, 0.0);
    /* a stop time cuts an advance short, exactly */
    LF_CHECK(lfi_ode_set_stop_time(ode, 1.3, &err) == LF_OK);
    LF_CHECK(lfi_ode_advance(ode, 2.0, &t, y, NULL, NULL, &err) == LF_OK);
    LF_CHECK_NEAR(t, 1.3, 0.0);
    LF_CHECK_NEAR(y[0], cos(1.3), 1e-8);
    /* ... and, once passed, no longer applies */
    LF_CHECK(lfi_ode_advance(ode, 2.0, &t, y, NULL, NULL, &err) == LF_OK);
    LF_CHECK_NEAR(t, 2.0, 0.0);
    LF_CHECK_NEAR(y[0], cos(2.0), 1e-8);
    LF_CHECK(lfi_ode_set_max_step(ode, -1.0, &err) == LF_EINVAL);
    /* advancing to the current time hands back the state without a CVODE error */
    LF_CHECK(lfi_ode_advance(ode, t, &t, y, NULL, NULL, &err) == LF_OK);
    LF_CHECK_NEAR(y[0], cos(2.0), 1e-8);
    lfi_ode_free(ode);

    /* a step limit set after creation: 0.1 s in steps of at most 1 ms */
    ode = lfi_ode_create(2, rhs_osc, &w, &o, 0.0, y0, &err);
    LF_CHECK(ode != NULL);
    if (!ode)
        return;
    LF_CHECK(lfi_ode_set_max_step(ode, 1e-3, &err) == LF_OK);
    LF_CHECK(lfi_ode_advance(ode, 0.1, &t, y, NULL, NULL, &err) == LF_OK);
    long n1 = 0;
    lfi_ode_stats(ode, &n1, NULL);
    LF_CHECK(n1 >= 100);
    lfi_ode_free(ode);
}

static void test_rk4_order(void)
{
    double e[3];
    int n[3] = {100, 200, 400};
    lf_error err = {0};
    for (int k = 0; k < 3; k++) {
        double y = 1.0;
        LF_CHECK(lfi_ode_rk4(1, rhs_expsin, NULL, 0.0, 3.0, n[k], &y, &err) == LF_OK);
        e[k] = fabs(y - exp(sin(3.0)));
    }
    double r1 = e[0] / e[1], r2 = e[1] / e[2];
    fprintf(stderr, "RK4 errors %.3g %.3g %.3g, ratios %.3f %.3f (4th order: 16)\n", e[0], e[1],
            e[2], r1, r2);
    LF_CHECK(r1 > 15.0 && r1 < 17.0);
    LF_CHECK(r2 > 15.0 && r2 < 17.0);
    double y = 1.0;
    LF_CHECK(lfi_ode_rk4(1, rhs_fail, NULL, 0.0, 1.0, 10, &y, &err) == LF_ESOLVER);
    LF_CHECK(strstr(err.msg, "returned -1") != NULL);
    LF_CHECK(lfi_ode_rk4(1, rhs_expsin, NULL, 0.0, 1.0, 0, &y, &err) == LF_EINVAL);
}

/* Integrators in parallel threads share nothing: identical bytes. */
static void test_threads(void)
{
    enum { NT = 8 };
    double out[NT][2];
    int ok[NT];
#pragma omp parallel for num_threads(4)
    for (int i = 0; i < NT; i++) {
        double w = 3.0, y0[2] = {1.0, 0.0}, t = 0;
        lf_error err = {0};
        lfi_ode *ode = lfi_ode_create(2, rhs_osc, &w, NULL, 0.0, y0, &err);
        ok[i] = ode && lfi_ode_advance(ode, 5.0, &t, out[i], NULL, NULL, &err) == LF_OK;
        lfi_ode_free(ode);
    }
    for (int i = 0; i < NT; i++) {
        LF_CHECK(ok[i]);
        LF_CHECK(memcmp(out[i], out[0], sizeof out[0]) == 0);
    }
    LF_CHECK_NEAR(out[0][0], cos(15.0), 1e-7);
}

int main(void)
{
    LF_RUN(test_decay);
    LF_RUN(test_oscillator);
    LF_RUN(test_conv_coef);
    LF_RUN(test_vector_tolerances);
    LF_RUN(test_ball_drop);
    LF_RUN(test_direction_filter);
    LF_RUN(test_simultaneous_events);
    LF_RUN(test_bounce_reinit);
    LF_RUN(test_robertson);
    LF_RUN(test_failures);
    LF_RUN(test_step_and_stop);
    LF_RUN(test_rk4_order);
    LF_RUN(test_threads);
    LF_TEST_MAIN_END();
}

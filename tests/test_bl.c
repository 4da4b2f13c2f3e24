/* SPDX-License-Identifier: MIT */
/* The Beddoes-Leishman strip model (mst.dynamic_stall = beddoes_leishman, src/aero/bl.c)
 * against things outside it (spec aero-uvlm-dynstall.md section 8.1):
 *  - T-B1: the attached-flow indicial response to a step in angle: exactly the finite-span
 *    one-state lag AR/(AR+2) (1 - C1 exp(-C2 s)); in the 2-D limit against Wagner's
 *    function (R. T. Jones' approximation, spec table);
 *  - T-B2/T-B3: the steady-periodic response to a small sinusoidal plunge equals DeLaurier's
 *    C'(k) (lf_jones_ck) and, in 2-D, lies near Theodorsen's exact C(k) (spec table);
 *  - Garrick's plunging-plate thrust and power (small amplitude, attached);
 *  - T-B5: at quasi-steady rates the loop reproduces the static curve, stall included;
 *  - a dynamic-stall loop (flat plate, 10 + 10 sin deg, k = 0.1): lift overshoot beyond the
 *    static maximum, vortex lift, hysteresis;
 *  - finite at zero airspeed, frozen at rest; the wing's 5 N states; bad input.
 * Every bound is what the model achieves (rounded up), stated beside it. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "leapflap/validate.h"
#include "lf_test.h"
#include "ode/ode.h"

#define DEG (LFI_AERO_PI / 180.0)
#define NS LF_BL_STATES_PER_STRIP

static void bl_consts(lfi_aero_consts *k, double ar, double alpha1_deg)
{
    lf_air_def a = {1.225, 1.5e-5};
    lf_mst_def m;
    lf_mst_default(&m);
    m.dynamic_stall = LF_DYNSTALL_BL;
    m.alpha0_rad = 0;
    m.cmac = 0;
    m.cdf_coef = 0;
    m.eta_s = 1;
    if (alpha1_deg > 0) {
        m.bl_alpha1_rad = alpha1_deg * DEG;
        m.bl_cn1 = m.bl_cn2 = 2 * LFI_AERO_PI * sin(alpha1_deg * DEG);
    }
    lfi_aero_consts_init(k, &a, &m, ar);
}

/* A strip of chord 1 at U = 1 (lambda = 2/s: s = 2 t), pitching theta(t) = th0 + th1 sin(w t)
 * about its leading edge and plunging hdot = hd1 cos(w t) (down +). */
typedef struct harn {
    const lfi_aero_consts *k;
    double th0, th1, hd1, w;
} harn;

static void kin(const harn *h, double t, lfi_aero_kin *s)
{
    memset(s, 0, sizeof *s);
    s->U = 1;
    s->omega = h->w > 0 ? h->w : 1;
    s->theta = h->th0 + h->th1 * sin(h->w * t);
    s->thetadot = h->th1 * h->w * cos(h->w * t);
    s->thetaddot = -h->th1 * h->w * h->w * sin(h->w * t);
    s->phidot = s->thetadot;
    s->hdot = h->hd1 * cos(h->w * t);
    s->hddot = -h->hd1 * h->w * sin(h->w * t);
}

static int rhs(double t, const double *y, double *yd, void *u)
{
    const harn *h = u;
    lfi_aero_kin s;
    lfi_aero_strip o;
    kin(h, t, &s);
    lfi_aero_bl_strip_eval(h->k, 1, 1, &s, y, &o, yd);
    return 0;
}

static void eval(const harn *h, double t, const double *y, lfi_aero_strip *o)
{
    lfi_aero_kin s;
    kin(h, t, &s);
    lfi_aero_bl_strip_eval(h->k, 1, 1, &s, y, o, NULL);
}

/* normal-force coefficient of a strip output (chord 1, width 1, rho 1.225, V ~ U = 1) */
static double cn_of(const lfi_aero_strip *o)
{
    return o->comp[LF_STRIP_DN] / (0.5 * 1.225);
}

/* T-B1: a step in angle from rest */
static void test_indicial(void)
{
    const double ars[2] = {4.8, 1e9};
    /* Jones' approximation of Wagner's function (spec 8.1 table) */
    static const double s_tab[8] = {0, 0.25, 1, 2, 5, 10, 20, 50};
    static const double phi_j[8] = {0.5,     0.52607, 0.59417, 0.66550,
                                    0.79383, 0.87864, 0.93275, 0.98304};
    for (int a = 0; a < 2; a++) {
        lfi_aero_consts k;
        bl_consts(&k, ars[a], 0);
        harn h = {&k, 0.5 * DEG, 0, 0, 0};
        double y[NS];
        lfi_aero_bl_init(1, y);
        double worst = 0, worst_w = 0, t = 0;
        for (int j = 0; j < 8; j++) {
            const double tj = s_tab[j] / 2;
            if (tj > t) {
                LF_CHECK(lfi_ode_rk4(NS, rhs, &h, t, tj, 2000, y, NULL) == LF_OK);
                t = tj;
            }
            lfi_aero_strip o;
            eval(&h, t, y, &o);
            const double r = o.alpha_eff / (k.arfac * h.th0);
            worst = fmax(worst, fabs(r - (1 - k.c1 * exp(-k.c2 * s_tab[j]))));
            worst_w = fmax(worst_w, fabs(r - phi_j[j]));
        }
        /* the one-state lag (B4) exactly (RK4 error) */
        LF_CHECK_NEAR(worst, 0, 1e-9);
        if (a == 1) {
            /* 2-D: Scherer's fit of Jones' function, 1 - 0.5 exp(-0.181 s), against Wagner:
             * what the fit achieves is 0.054 (at s = 20) */
            fprintf(stderr,
                    "indicial 2-D: |alpha_E/alpha - phi_Wagner| <= %.4f over s in [0, 50]\n",
                    worst_w);
            LF_CHECK(worst_w < 0.055);
            LF_CHECK(worst_w > 0.04); /* (the fit is not Wagner's function) */
        }
    }
}

/* Steady-periodic phasor of alpha_E over alpha_34 for a small plunge at reduced frequency kr
 * (U = 1, c = 1: w = 2 kr), after 12 cycles. */
static double complex phasor(const lfi_aero_consts *k, double kr, double *CT, double *CP)
{
    const double w = 2 * kr, hd1 = 1e-3;
    harn h = {k, 0, 0, hd1, w};
    double y[NS];
    lfi_aero_bl_init(1, y);
    const int M = 256, cyc = 12;
    const double T = 2 * LFI_AERO_PI / w, dt = T / M;
    double complex E = 0, A = 0;
    double Tm = 0, Pm = 0;
    for (int j = 0; j < cyc * M; j++) {
        const double t = j * dt;
        if (j >= (cyc - 1) * M) {
            lfi_aero_strip o;
            eval(&h, t, y, &o);
            const double a34 = atan(hd1 * cos(w * t));
            E += o.alpha_eff * cexp(-I * w * t);
            A += a34 * cexp(-I * w * t);
            Tm += o.dfx / M;
            Pm += o.power / M;
        }
        lfi_ode_rk4(NS, rhs, &h, t, t + dt, 4, y, NULL);
    }
    if (CT) {
        *CT = Tm / (0.5 * 1.225);
    }
    if (CP) {
        *CP = Pm / (0.5 * 1.225);
    }
    return E / A / k->arfac;
}

/* T-B2, T-B3: harmonic response = C'(k); 2-D near Theodorsen; Garrick's thrust and power */
static void test_harmonic(void)
{
    static const double ks[3] = {0.1, 0.5, 1.0};
    /* Theodorsen's exact C(k) (spec 8.1 table) at k = 0.1, 0.5, 1.0 */
    static const double Fx[3] = {0.8319, 0.5979, 0.5394}, Gx[3] = {-0.1723, -0.1507, -0.1003};
    const double ars[2] = {4.8, 1e9};
    double worst_t = 0;
    for (int a = 0; a < 2; a++) {
        lfi_aero_consts k;
        bl_consts(&k, ars[a], 0);
        for (int i = 0; i < 3; i++) {
            double F, G, CT, CP;
            lf_mst_def m;
            lf_mst_default(&m);
            lf_jones_ck(&m, ars[a], ks[i], &F, &G, NULL);
            const double complex C = phasor(&k, ks[i], &CT, &CP);
            LF_CHECK_NEAR(creal(C), F, 2e-4);
            LF_CHECK_NEAR(cimag(C), G, 2e-4);
            if (a == 1) {
                worst_t = fmax(worst_t, fmax(fabs(creal(C) - Fx[i]), fabs(cimag(C) - Gx[i])));
                /* Garrick (spec G1) with the model's own F', G': thrust and power of the
                 * plunging plate (h0/c = hd1 / w) */
                const double h0 = 1e-3 / (2 * ks[i]);
                const double CTg = 4 * LFI_AERO_PI * ks[i] * ks[i] * h0 * h0 * (F * F + G * G);
                const double CPg = 4 * LFI_AERO_PI * ks[i] * ks[i] * h0 * h0 * F;
                fprintf(stderr, "plunge k %.1f: CT %.4e Garrick %.4e, CP %.4e Garrick %.4e\n",
                        ks[i], CT, CTg, CP, CPg);
                LF_CHECK_REL(CT, CTg, 3e-4); /* achieved 1e-4 */
                LF_CHECK_REL(CP, CPg, 3e-4);
            }
        }
    }
    /* what the Scherer/Jones constants achieve against Theodorsen: 0.0512 (F at k = 0.1) */
    fprintf(stderr, "2-D harmonic response vs Theodorsen C(k): max |dF|, |dG| = %.4f\n", worst_t);
    LF_CHECK(worst_t < 0.052);
}

/* quasi-static states at the instant (what x = NULL uses) */
static void qs_states(const lfi_aero_consts *k, const harn *h, double t, double *y)
{
    lfi_aero_strip o;
    eval(h, t, NULL, &o);
    const double a = o.alpha_eff / k->arfac; /* alpha_34 + alpha0 in steady flow */
    lfi_aero_bl_init(1, y);
    y[1] = k->c1 * a;
    y[2] = 2 * LFI_AERO_PI * sin(k->arfac * a);
    y[0] = lfi_aero_bl_fst(k, y[2] / (2 * LFI_AERO_PI));
}

/* T-B5: alpha = 10 + 10 sin deg at k = 0.001: C_n within 1 % of the static curve */
static void test_quasi_static(void)
{
    lfi_aero_consts k;
    bl_consts(&k, 1e9, 0);
    const double w = 2 * 0.001;
    harn h = {&k, 10 * DEG, 10 * DEG, 0, w};
    double y[NS];
    qs_states(&k, &h, 0, y);
    const int M = 400;
    const double T = 2 * LFI_AERO_PI / w, dt = T / M;
    double worst = 0, cmax = 0, fmn = 1;
    for (int j = 0; j <= M; j++) {
        const double t = j * dt;
        lfi_aero_strip o, q;
        eval(&h, t, y, &o);
        eval(&h, t, NULL, &q);
        worst = fmax(worst, fabs(cn_of(&o) - cn_of(&q)));
        cmax = fmax(cmax, fabs(cn_of(&q)));
        fmn = fmin(fmn, q.X);
        lfi_ode_rk4(NS, rhs, &h, t, t + dt, 40, y, NULL);
    }
    fprintf(stderr,
            "quasi-static loop: max |Cn - Cn_static| = %.5f of max Cn %.4f (f down to %.3f)\n",
            worst, cmax, fmn);
    LF_CHECK(fmn < 0.2); /* the loop reaches deep stall */
    LF_CHECK(worst < 0.01 * cmax);
}

/* A dynamic-stall loop, flat plate, 10 + 10 sin deg at k = 0.1 (period 31.4 semichords) */
static void test_dynamic_loop(void)
{
    lfi_aero_consts k;
    bl_consts(&k, 1e9, 0);
    const double w = 2 * 0.1;
    harn h = {&k, 10 * DEG, 10 * DEG, 0, w};
    double y[NS];
    qs_states(&k, &h, 0, y);
    const int M = 720, cyc = 4;
    const double T = 2 * LFI_AERO_PI / w, dt = T / M;
    double cn_dyn = 0, cn_st = 0, x5max = 0, up15 = NAN, dn15 = NAN, prev_a = NAN;
    for (int j = 0; j < cyc * M; j++) {
        const double t = j * dt;
        if (j >= (cyc - 1) * M) {
            lfi_aero_strip o, q;
            eval(&h, t, y, &o);
            eval(&h, t, NULL, &q);
            cn_dyn = fmax(cn_dyn, cn_of(&o));
            cn_st = fmax(cn_st, cn_of(&q));
            x5max = fmax(x5max, y[3]);
            const double a = h.th0 + h.th1 * sin(w * t);
            if (!isnan(prev_a) && (prev_a - 15 * DEG) * (a - 15 * DEG) <= 0) {
                if (a > prev_a) {
                    up15 = cn_of(&o);
                } else {
                    dn15 = cn_of(&o);
                }
            }
            prev_a = a;
        }
        lfi_ode_rk4(NS, rhs, &h, t, t + dt, 4, y, NULL);
    }
    fprintf(stderr,
            "dynamic loop k 0.1: Cn max %.3f (static %.3f), vortex Cnv max %.3f, Cn at 15 deg "
            "up %.3f down %.3f\n",
            cn_dyn, cn_st, x5max, up15, dn15);
    LF_CHECK(cn_dyn > 1.2 * cn_st); /* dynamic lift overshoot */
    LF_CHECK(x5max > 0.05);         /* a leading-edge vortex was shed */
    LF_CHECK(up15 > dn15 + 0.2);    /* hysteresis: more lift on the upstroke */
}

/* Finite down to zero airspeed; frozen at rest; the wing's 5 N states; bad input */
static void test_wing_zero_speed(void)
{
    lf_wing_def w;
    lf_air_def a;
    lf_mst_def m;
    lf_wing_default(&w);
    lf_air_default(&a);
    lf_mst_default(&m);
    m.dynamic_stall = LF_DYNSTALL_BL;
    lf_wing *wg = NULL;
    lf_error e;
    LF_CHECK(lf_wing_create(&w, &a, &m, &wg, &e) == LF_OK);
    const int N = lf_wing_strips(wg), ns = lf_wing_nstates(wg);
    LF_CHECK(ns == NS * N);
    double x[NS * LF_BL_MAX_STRIPS], xd[NS * LF_BL_MAX_STRIPS];
    lf_wing_init_states(wg, x);
    for (int i = 0; i < N; i++) {
        x[i] = 0.4;                   /* partly separated */
        x[3 * N + i] = 0.3;           /* some vortex lift */
        x[4 * N + i] = 2.0 + 0.1 * i; /* vortex clock */
    }
    double scale = 0, worst = 0;
    for (int j = 0; j < 32; j++) {
        lf_aero_input in = {0};
        in.t_s = j / (32 * w.frequency_hz);
        lf_wing_flap(wg, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
        lf_aero_loads l0, l1;
        LF_CHECK(lf_wing_eval(wg, &in, x, xd, &l0, NULL, &e) == LF_OK);
        int ok =
            isfinite(l0.fx_N) && isfinite(l0.fz_N) && isfinite(l0.my_Nm) && isfinite(l0.power_W);
        for (int i = 0; i < ns; i++) {
            ok = ok && isfinite(xd[i]);
        }
        LF_CHECK(ok);
        in.u_air_m_s = 1e-7;
        LF_CHECK(lf_wing_eval(wg, &in, x, xd, &l1, NULL, &e) == LF_OK);
        scale = fmax(scale, fabs(l0.fz_N));
        worst = fmax(worst, fabs(l1.fz_N - l0.fz_N) + fabs(l1.fx_N - l0.fx_N));
    }
    LF_CHECK(scale > 0.01);
    LF_CHECK_NEAR(worst, 0, 1e-4 * scale); /* continuous at U = 0 */
    /* at rest: no load, every state frozen */
    lf_aero_input rest = {0};
    lf_aero_loads lr;
    LF_CHECK(lf_wing_eval(wg, &rest, x, xd, &lr, NULL, &e) == LF_OK);
    int frozen = 1;
    for (int i = 0; i < ns; i++) {
        frozen = frozen && xd[i] == 0;
    }
    LF_CHECK(frozen && lr.fx_N == 0 && lr.fz_N == 0 && lr.power_W == 0);
    /* whole cycles at 0 and at 10 m/s through lf_aero_run (the states integrated) */
    lf_aero_case_def c;
    lf_aero_case_default(&c);
    c.cycles = 3;
    lf_aero_summary sm;
    const double us[2] = {0, 10};
    for (int i = 0; i < 2; i++) {
        c.speed_m_s = us[i];
        LF_CHECK(lf_aero_run(wg, &c, &sm, NULL, &e) == LF_OK);
        LF_CHECK(isfinite(sm.mean_lift_N) && isfinite(sm.mean_power_W) && sm.mean_power_W > 0);
        fprintf(stderr, "BL wing U = %g m/s: mean lift %.4f N, thrust %.4f N, power %.4f W\n",
                us[i], sm.mean_lift_N, sm.mean_thrust_N, sm.mean_power_W);
    }
    LF_CHECK(sm.mean_lift_N > 0.1 && sm.mean_thrust_N > 0);
    lf_wing_free(wg);
    /* bad input: too many strips for the state vector, a zero time constant */
    w.strips = LF_BL_MAX_STRIPS + 1;
    LF_CHECK(lf_wing_create(&w, &a, &m, &wg, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "wing.strips") != NULL);
    w.strips = 12;
    m.bl_tf = 0;
    LF_CHECK(lf_wing_create(&w, &a, &m, &wg, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "[mst] bl_tf") != NULL);
    m.bl_tf = 3;
    m.dynamic_stall = 3;
    LF_CHECK(lf_wing_create(&w, &a, &m, &wg, &e) == LF_EINVAL);
    LF_CHECK(strstr(e.msg, "[mst] dynamic_stall") != NULL);
}

/* Scherer's 14 markers, every wing model scored alike (C_T - C_d0) */
static void test_scherer_models(void)
{
    int n = 0;
    const lf_wing_model_row *rows = lf_validate_wing_models(&n);
    LF_CHECK(n >= 3);
    double bl57 = NAN;
    for (int i = 0; i < n; i++) {
        double m57, m27;
        lf_error e;
        LF_CHECK(lf_scherer_mae(&rows[i], 0.057, &m57, NULL, &e) == LF_OK);
        LF_CHECK(lf_scherer_mae(&rows[i], 0.027, &m27, NULL, &e) == LF_OK);
        fprintf(stderr, "Scherer MAE %-14s C_d0 0.057: %.4f  C_d0 0.027: %.4f\n", rows[i].name, m57,
                m27);
        if (strcmp(rows[i].name, "mst_bl") == 0) {
            bl57 = m57;
            LF_CHECK(m27 < 0.050); /* achieved 0.0470 */
        }
    }
    /* what MST + BL achieves at the project defaults (0.0248), rounded up; the target
     * is 0.08 */
    LF_CHECK(bl57 < 0.030);
}

int main(void)
{
    LF_RUN(test_indicial);
    LF_RUN(test_harmonic);
    LF_RUN(test_quasi_static);
    LF_RUN(test_dynamic_loop);
    LF_RUN(test_wing_zero_speed);
    LF_RUN(test_scherer_models);
    LF_TEST_MAIN_END();
}

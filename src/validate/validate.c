/* SPDX-License-Identifier: MIT */
/* `leapflap validate`: the benchmarks computed by the library (the CLI renders them).
 * Each case has a published or analytic reference, what leapflap computes, the
 * error, and a bound that is what the model achieves (rounded up), stated as such:
 * a regression bound, not a claim of accuracy. The verdict is error <= bound. The
 * computations are those of the unit tests (tests/test_linkage.c, test_linkage_synth.c,
 * test_leap_dynamics.c, test_aero.c, test_aero_scherer.c, test_bl.c). */
#define _XOPEN_SOURCE 700 /* j0, j1, y0, y1 (POSIX) */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "leapflap/leap.h"
#include "leapflap/linkage.h"
#include "leapflap/validate.h"

#define VPI 3.14159265358979323846
#define VDEG (VPI / 180.0)

/* The wing models scored on Scherer's case: one row each. A new wing model (e.g. the
 * vortex-lattice wing) is one more row with its own scherer_ct and its achieved bounds. */
static const lf_wing_model_row k_wing_models[] = {
    {"mst_delaurier", "MST, DeLaurier (dynamic_stall = off)", lf_scherer_ct_mst, LF_DYNSTALL_OFF,
     0.165, 0.145},
    {"mst_ext", "MST, extension (dynamic_stall = on)", lf_scherer_ct_mst, LF_DYNSTALL_EXT, 0.170,
     0.150},
    {"mst_bl", "MST + Beddoes-Leishman (dynamic_stall = beddoes_leishman)", lf_scherer_ct_mst,
     LF_DYNSTALL_BL, 0.030, 0.050},
};

const lf_wing_model_row *lf_validate_wing_models(int *n)
{
    if (n) {
        *n = (int)(sizeof k_wing_models / sizeof k_wing_models[0]);
    }
    return k_wing_models;
}

void lf_theodorsen(double k, double *F, double *G)
{
    /* C = H1 / (H1 + i H0), H_n = J_n - i Y_n (Hankel functions of the second kind) */
    const double J0 = j0(k), J1 = j1(k), Y0 = y0(k), Y1 = y1(k);
    /* numerator a + ib = J1 - i Y1; denominator (J1 + Y0) + i (J0 - Y1) */
    const double a = J1, b = -Y1, c = J1 + Y0, d = J0 - Y1, den = c * c + d * d;
    if (F) {
        *F = (a * c + b * d) / den;
    }
    if (G) {
        *G = (b * c - a * d) / den;
    }
}

/* Append a case; verdict from error <= bound (NaN fails). */
static lf_validate_case *add(lf_validate_report *r, const char *id, const char *group,
                             const char *unit, double ref, double ours, int relative, double bound,
                             const char *what, const char *note)
{
    if (r->n >= LF_VALIDATE_MAX_CASES) {
        return NULL;
    }
    lf_validate_case *c = &r->c[r->n++];
    memset(c, 0, sizeof *c);
    snprintf(c->id, sizeof c->id, "%s", id);
    snprintf(c->group, sizeof c->group, "%s", group);
    snprintf(c->unit, sizeof c->unit, "%s", unit);
    snprintf(c->what, sizeof c->what, "%s", what);
    snprintf(c->note, sizeof c->note, "%s", note ? note : "");
    c->reference = ref;
    c->ours = ours;
    c->relative = relative;
    c->bound = bound;
    c->error = relative ? fabs(ours - ref) / fabs(ref) : fabs(ours - ref);
    c->verdict = c->error <= bound ? LF_VALIDATE_PASS : LF_VALIDATE_FAIL;
    return c;
}

static void add_failed(lf_validate_report *r, const char *id, const char *group, const char *what,
                       const lf_error *e)
{
    lf_validate_case *c = add(r, id, group, "1", NAN, NAN, 0, 0, what, e->msg);
    if (c) {
        c->verdict = LF_VALIDATE_FAIL;
    }
}

static void linkage_cases(lf_validate_report *r)
{
    /* Norton, Design of Machinery, Example 4-1 (spec linkage.md E1): a = 2, b = 7, c = 9,
     * d = 6, theta2 = 30 deg, open branch; printed to 0.01 deg */
    const lf_fourbar E1 = {6.0, 2.0, 7.0, 9.0};
    lf_fourbar_kin k;
    lf_error e;
    if (lf_fourbar_position(&E1, LF_BRANCH_OPEN, 30 * VDEG, &k, &e) != LF_OK) {
        add_failed(r, "linkage.norton41", "linkage", "Norton Example 4-1", &e);
    } else {
        const char *w = "Norton Ex. 4-1 (a 2, b 7, c 9, d 6, theta2 30 deg, open): ";
        char what[200];
        snprintf(what, sizeof what, "%scoupler angle theta3", w);
        add(r, "linkage.norton41.theta3", "linkage", "deg", 88.84, k.theta_rad[LF_COUPLER] / VDEG,
            0, 0.005, what, "printed to 0.01 deg");
        snprintf(what, sizeof what, "%srocker angle theta4", w);
        add(r, "linkage.norton41.theta4", "linkage", "deg", 117.29, k.theta_rad[LF_ROCKER] / VDEG,
            0, 0.005, what, "printed to 0.01 deg");
        snprintf(what, sizeof what, "%stransmission angle mu", w);
        add(r, "linkage.norton41.mu", "linkage", "deg", 28.45, k.mu_rad / VDEG, 0, 0.005, what,
            "printed to 0.01 deg");
    }
    /* Freudenstein round trip (spec E2): the E1 outputs at 20, 45, 70 deg synthesised back */
    double t2[3] = {20 * VDEG, 45 * VDEG, 70 * VDEG}, t4[3];
    int ok = 1;
    for (int j = 0; j < 3 && ok; j++) {
        ok = lf_fourbar_position(&E1, LF_BRANCH_OPEN, t2[j], &k, &e) == LF_OK;
        t4[j] = k.theta_rad[LF_ROCKER];
    }
    lf_fgen g;
    if (!ok || lf_fgen_synth(t2, t4, 3, 6.0, LF_FGEN_NORTON, &g, &e) != LF_OK) {
        add_failed(r, "linkage.freudenstein", "linkage", "Freudenstein round trip", &e);
    } else {
        add(r, "linkage.freudenstein.K1", "linkage", "1", 3.0, g.K1, 0, 1e-9,
            "Freudenstein round trip on Norton E1 (3 precision points): K1 = d/a", "exact data");
        add(r, "linkage.freudenstein.coupler", "linkage", "m", 7.0, g.fb.coupler_m, 0, 1e-9,
            "Freudenstein round trip on Norton E1: coupler length recovered", "exact data");
        add(r, "linkage.freudenstein.rocker", "linkage", "m", 9.0, g.fb.rocker_m, 0, 1e-9,
            "Freudenstein round trip on Norton E1: rocker length recovered", "exact data");
    }
}

static void leap_cases(lf_validate_report *r)
{
    /* spec linkage.md 4.7 D1: Norton E1 in metres, uniform slender links (masses 0.2, 0.7,
     * 0.9 kg, G at mid-link, I_G = m L^2 / 12), spring 5 N m/rad at O4 with rest 100 deg, no
     * gravity, theta2 30 deg, omega2 10 rad/s: required input torque for theta2'' = 0 */
    lf_leap_chain c;
    memset(&c, 0, sizeof c);
    c.fb = (lf_fourbar){.ground_m = 6.0, .crank_m = 2.0, .coupler_m = 7.0, .rocker_m = 9.0};
    c.branch = LF_BRANCH_OPEN;
    const double m[5] = {0, 0, 0.2, 0.7, 0.9};
    for (int l = LF_CRANK; l <= LF_ROCKER; l++) {
        const double L = lf_fourbar_length(&c.fb, l);
        c.m[l].mass_kg = m[l];
        c.m[l].com_x_m = c.m[l].com_p_m = 0.5 * L;
        c.m[l].inertia_kg_m2 = m[l] * L * L / 12.0;
    }
    c.spring_joint = LF_JOINT_O4;
    c.spring_k_Nm_per_radian = 5.0;
    c.spring_rest_rad = 100.0 * VDEG;
    c.spring_dir = 1;
    c.spring_phi0_rad = 117.0 * VDEG;
    c.g_m_s2 = 0.0;
    lf_leap_eom eo;
    lf_error e;
    if (lf_leap_chain_eom(&c, 30.0 * VDEG, 10.0, NULL, &eo, &e) != LF_OK) {
        add_failed(r, "leap.d1.torque", "leap", "D1 torque", &e);
        return;
    }
    const double T12 = 0.5 * eo.dJ_kg_m2 * 100.0 - eo.Q_spring_Nm - eo.Q_grav_Nm;
    add(r, "leap.d1.torque", "leap", "N m", -1032.1040, T12, 1, 5e-7,
        "D1 (spec linkage.md 4.7): input torque T12 from the Lagrange equation vs the spec's 9x9 "
        "Newton-Euler solution",
        "relative error; the spec's own Lagrange value -1032.1057 carries 1.7 ppm of "
        "finite-difference error");
}

static void aero_cases(lf_validate_report *r)
{
    lf_error e;
    char id[48], what[200];
    /* Theodorsen's C(k) against the 2-D limit of MST's C'(k) (Scherer's fit of Jones) */
    const double ks[3] = {0.1, 0.5, 1.0};
    for (int i = 0; i < 3; i++) {
        double F, G, Fx, Gx;
        lf_jones_ck(NULL, INFINITY, ks[i], &F, &G, NULL);
        lf_theodorsen(ks[i], &Fx, &Gx);
        snprintf(id, sizeof id, "aero.theodorsen.F.k%.1f", ks[i]);
        snprintf(what, sizeof what,
                 "Theodorsen C(k) real part F at k = %.1f (Bessel functions) vs MST's 2-D C'(k)",
                 ks[i]);
        add(r, id, "aero", "1", Fx, F, 0, 0.052, what,
            "C'(k) = 1 - 0.5 ik/(ik + 0.181): what the fit achieves, worst at k = 0.1");
        snprintf(id, sizeof id, "aero.theodorsen.G.k%.1f", ks[i]);
        snprintf(what, sizeof what,
                 "Theodorsen C(k) imaginary part G at k = %.1f vs MST's 2-D C'(k)", ks[i]);
        add(r, id, "aero", "1", Gx, G, 0, 0.052, what, "the same fit");
    }
    /* Garrick's plunging plate, k = 0.5, h0/c = 0.1 (spec 8.1 T-B4, exact C(k)) */
    for (int ds = 0; ds < 2; ds++) {
        double CT, CP, F, G;
        if (lf_validate_garrick_mst(ds, 0.5, 0.1, &CT, &CP, &e) != LF_OK) {
            add_failed(r, "aero.garrick", "aero", "Garrick plunge", &e);
            continue;
        }
        lf_theodorsen(0.5, &F, &G);
        const double kk = 4 * VPI * 0.25 * 0.01;
        snprintf(id, sizeof id, "aero.garrick.ct.%s", ds ? "ext" : "delaurier");
        snprintf(what, sizeof what,
                 "Garrick plunge k 0.5, h0/c 0.1: mean thrust coefficient, exact C(k), vs MST "
                 "(dynamic_stall = %s, 2-D, attached)",
                 ds ? "on" : "off");
        add(r, id, "aero", "1", kk * (F * F + G * G), CT, 1, 0.115, what,
            "relative; achieved 0.113: the C'(k) fit (F 0.558 vs 0.598) and finite amplitude");
        snprintf(id, sizeof id, "aero.garrick.cp.%s", ds ? "ext" : "delaurier");
        snprintf(what, sizeof what,
                 "Garrick plunge k 0.5, h0/c 0.1: mean input power coefficient vs MST "
                 "(dynamic_stall = %s)",
                 ds ? "on" : "off");
        add(r, id, "aero", "1", kk * F, CP, 1, 0.07, what,
            "relative; achieved 0.066 (off), 0.063 (on)");
    }
    /* Steady glide, AR 4.8 elliptical, 4 deg: lifting-line CL and elliptic induced drag */
    for (int ds = 0; ds < 2; ds++) {
        lf_wing_def w;
        lf_air_def a;
        lf_mst_def m;
        lf_wing_default(&w);
        lf_air_default(&a);
        lf_mst_default(&m);
        w.span_m = 0.3;
        w.area_m2 = 0;
        w.aspect_ratio = 4.8;
        w.amplitude_rad = 0;
        w.theta_a_rad = 4 * VDEG;
        a.density_kg_m3 = 1.225;
        m.dynamic_stall = ds;
        m.alpha0_rad = 0;
        m.eta_s = 1;
        m.cdf_coef = 0;
        lf_wing *wg = NULL;
        lf_aero_input in = {0};
        lf_aero_loads ld;
        in.t_s = 0.0123;
        in.u_air_m_s = 10;
        if (lf_wing_create(&w, &a, &m, &wg, &e) != LF_OK) {
            add_failed(r, "aero.glide", "aero", "glide", &e);
            continue;
        }
        lf_wing_flap(wg, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
        lf_wing_info info;
        lf_wing_get_info(wg, &info);
        lf_status st = lf_wing_eval(wg, &in, NULL, NULL, &ld, NULL, &e);
        lf_wing_free(wg);
        if (st != LF_OK) {
            add_failed(r, "aero.glide", "aero", "glide", &e);
            continue;
        }
        const double qS = 0.5 * 1.225 * 100 * info.area_m2, CL = ld.lift_N / qS,
                     CD = -ld.thrust_N / qS;
        const double CLl = 2 * VPI * 4.8 / 6.8 * 4 * VDEG;
        snprintf(id, sizeof id, "aero.glide.cl.%s", ds ? "ext" : "delaurier");
        snprintf(what, sizeof what,
                 "glide AR 4.8 at 4 deg: CL vs lifting line 2 pi AR/(AR+2) alpha (dynamic_stall "
                 "= %s)",
                 ds ? "on" : "off");
        add(r, id, "aero", "1", CLl, CL, 1, ds ? 2e-3 : 3e-4, what, "relative");
        snprintf(id, sizeof id, "aero.glide.cd.%s", ds ? "ext" : "delaurier");
        snprintf(what, sizeof what,
                 "glide AR 4.8 at 4 deg: induced drag vs elliptic CL^2/(pi AR) (dynamic_stall = "
                 "%s)",
                 ds ? "on" : "off");
        add(r, id, "aero", "1", CL * CL / (VPI * 4.8), CD, 1, 1e-2, what, "relative");
    }
    /* Scherer (1968), every wing model scored alike */
    int n = 0;
    const lf_wing_model_row *rows = lf_validate_wing_models(&n);
    for (int i = 0; i < n; i++) {
        const double cd0[2] = {0.057, 0.027};
        for (int j = 0; j < 2; j++) {
            double mae;
            snprintf(id, sizeof id, "aero.scherer.%s.cd0_%03d", rows[i].name,
                     (int)lround(cd0[j] * 1000));
            if (lf_scherer_mae(&rows[i], cd0[j], &mae, NULL, &e) != LF_OK) {
                add_failed(r, id, "aero", "Scherer", &e);
                continue;
            }
            snprintf(what, sizeof what,
                     "Scherer (1968) 14 markers, MAE of C_T - %.3f vs measured C_T: %s", cd0[j],
                     rows[i].label);
            add(r, id, "aero", "1", 0, mae, 0, j ? rows[i].bound_027 : rows[i].bound_057, what,
                "published (C_d0 0.057): QS + added mass 0.098, ULLT 0.050/0.046, UVLM + "
                "separation 0.018; issue 15 target for MST + dynamic stall 0.08");
        }
    }
}

lf_status lf_validate_run(lf_validate_report *rep, lf_error *err)
{
    if (!rep) {
        return lf_error_set(err, LF_EINVAL, "lf_validate_run: rep is NULL");
    }
    memset(rep, 0, sizeof *rep);
    linkage_cases(rep);
    leap_cases(rep);
    aero_cases(rep);
    lf_validate_case *c =
        add(rep, "leap.mujoco", "leap", "m/s", NAN, NAN, 0, 0,
            "the leap in MuJoCo on the exported MJCF (lift-off speed) vs leapflap's stance",
            "not in the library (MuJoCo is linked only into tests/test_mjcf): run ctest -R "
            "test_mjcf where libmujoco-dev is installed");
    if (c) {
        c->verdict = LF_VALIDATE_SKIP;
    }
    for (int i = 0; i < rep->n; i++) {
        rep->npass += rep->c[i].verdict == LF_VALIDATE_PASS;
        rep->nfail += rep->c[i].verdict == LF_VALIDATE_FAIL;
        rep->nskip += rep->c[i].verdict == LF_VALIDATE_SKIP;
    }
    return LF_OK;
}

/* SPDX-License-Identifier: MIT */
/* Scherer's (1968) finite-wing thrust benchmark (spec aero-mst.md section 3.2,
 * aero-uvlm-dynstall.md section 6): a rigid rectangular NACA 63A015 wing, AR 3,
 * c = 0.1016 m, heaving h/c = 0.6 and pitching about x/c = 0.75 at k = 0.52 in
 * water, 14 measured mean thrust coefficients. One strip of the prepared wing
 * (all strips of the rectangular wing are alike; C'(k) at AR 3) flown through
 * 8 cycles of 400 samples, its states (the extension's X, the Beddoes-Leishman
 * five) integrated by RK4 between samples; C_T = mean thrust over the last cycle
 * / (1/2 rho U^2 c dy). Inviscid (friction off): the caller subtracts C_d0 as the
 * published MAEs were scored (Izraelevitz et al. 2017: 0.057; Scherer's static
 * table: 0.027).
 *
 * Mapping (spec 3.2): uniform plunge of the leading edge h_LE = -z - x_p sin(theta)
 * (z = h cos wt up +, theta = theta_max cos(wt + psi) nose-up +, x_p = 0.75 c),
 * theta_a = theta_bar = 0, alpha0 = 0 and cmac = 0 (symmetric section), every other
 * constant at the project default. No constant is fitted to these data. */
#include <math.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "leapflap/validate.h"
#include "ode/ode.h"

/* Izraelevitz et al. (2017) Fig. 14, digitised (tests/data/scherer1968_ct.csv) */
static const double k_scherer[LF_SCHERER_NPOINTS][3] = {
    {15, 15, 0.1231}, {15, 15, 0.1449}, {15, 30, 0.1797}, {15, 45, 0.2344},  {15, 60, 0.2306},
    {15, 75, 0.2126}, {15, 75, 0.2052}, {15, 90, 0.1915}, {15, 105, 0.1635}, {25, 45, 0.0960},
    {25, 60, 0.1062}, {25, 75, 0.0844}, {25, 90, 0.0433}, {25, 105, 0.0121}};

void lf_scherer_point(int i, double *theta_max_deg, double *psi_deg, double *ct)
{
    const int ok = i >= 0 && i < LF_SCHERER_NPOINTS;
    if (theta_max_deg) {
        *theta_max_deg = ok ? k_scherer[i][0] : NAN;
    }
    if (psi_deg) {
        *psi_deg = ok ? k_scherer[i][1] : NAN;
    }
    if (ct) {
        *ct = ok ? k_scherer[i][2] : NAN;
    }
}

typedef struct sch {
    const lfi_aero_consts *k;
    double c, dy, U, om, h, tm, ps;
} sch;

static void kin_at(const sch *x, double t, lfi_aero_kin *s)
{
    const double om = x->om, xp = 0.75 * x->c;
    const double zd = -x->h * om * sin(om * t), zdd = -x->h * om * om * cos(om * t);
    const double th = x->tm * cos(om * t + x->ps), thd = -x->tm * om * sin(om * t + x->ps);
    const double thdd = -x->tm * om * om * cos(om * t + x->ps);
    memset(s, 0, sizeof *s);
    s->U = x->U;
    s->omega = om;
    s->theta = th;
    s->thetadot = thd;
    s->thetaddot = thdd;
    s->phidot = thd;
    s->hdot = -zd - xp * thd * cos(th);
    s->hddot = -zdd - xp * (thdd * cos(th) - thd * thd * sin(th));
}

/* The strip with its states y (NULL: none) and their rates yd (may be NULL). */
static void strip_at(const sch *x, double t, const double *y, lfi_aero_strip *o, double *yd)
{
    lfi_aero_kin s;
    kin_at(x, t, &s);
    if (x->k->bl) {
        lfi_aero_bl_strip_eval(x->k, x->c, x->dy, &s, y, o, yd);
    } else {
        lfi_aero_strip_eval(x->k, x->c, x->dy, &s, x->k->nstate ? y : NULL, o);
        if (yd && x->k->nstate) {
            yd[0] = (o->X0 - y[0]) * o->rate;
        }
    }
}

static int rhs(double t, const double *y, double *yd, void *u)
{
    lfi_aero_strip o;
    strip_at(u, t, y, &o, yd);
    return 0;
}

lf_status lf_scherer_ct_mst(const lf_wing_model_row *row, double theta_max_rad, double psi_rad,
                            double *ct, lf_error *err)
{
    lf_wing_def w;
    const lf_air_def a = {1000, 1.0e-6};
    lf_mst_def m;
    lf_wing_default(&w);
    lf_mst_default(&m);
    w.planform = LF_PLANFORM_RECTANGULAR;
    w.span_m = 0.3048;
    w.area_m2 = 0.03096768;
    w.aspect_ratio = 0;
    m.dynamic_stall = row->dynamic_stall;
    m.alpha0_rad = 0;
    m.cmac = 0;
    m.cdf_coef = 0; /* inviscid: C_d0 is subtracted by the scoring */
    lf_wing *wg = NULL;
    lf_status st = lf_wing_create(&w, &a, &m, &wg, err);
    if (st != LF_OK) {
        return st;
    }
    sch x = {&wg->k, wg->c[0], wg->dy, 3.048, 2 * LFI_AERO_PI * 5, 0.06096, theta_max_rad, psi_rad};
    const int spc = 400, cyc = 8, ns = wg->k.bl ? LF_BL_STATES_PER_STRIP : wg->k.nstate;
    const double dt = 0.2 / spc;
    double y[LF_BL_STATES_PER_STRIP] = {0}, T = 0;
    if (wg->k.bl) {
        lfi_aero_bl_init(1, y);
    } else {
        y[0] = 1;
    }
    for (int j = 0; j < cyc * spc && st == LF_OK; j++) {
        const double t = j * dt;
        if (j >= (cyc - 1) * spc) {
            lfi_aero_strip o;
            lfi_aero_kin s;
            kin_at(&x, t, &s);
            strip_at(&x, t, ns ? y : NULL, &o, NULL);
            T += (o.dfx * cos(s.theta) - o.comp[LF_STRIP_DN] * sin(s.theta)) / spc;
        }
        if (ns) {
            st = lfi_ode_rk4(ns, rhs, &x, t, t + dt, 4, y, err);
        }
    }
    const double q = 0.5 * 1000 * x.U * x.U * x.c * x.dy;
    lf_wing_free(wg);
    if (st != LF_OK) {
        return st;
    }
    *ct = T / q;
    if (!isfinite(*ct)) {
        return lf_error_set(err, LF_EINVAL,
                            "Scherer case theta_max %g deg, psi %g deg, model %s: C_T = %g is "
                            "not finite",
                            theta_max_rad * 180 / LFI_AERO_PI, psi_rad * 180 / LFI_AERO_PI,
                            row->name, *ct);
    }
    return LF_OK;
}

lf_status lf_scherer_mae(const lf_wing_model_row *row, double cd0, double *mae, double *ct,
                         lf_error *err)
{
    double sum = 0;
    for (int i = 0; i < LF_SCHERER_NPOINTS; i++) {
        double v = NAN;
        lf_status st = row->scherer_ct(row, k_scherer[i][0] * LFI_AERO_PI / 180,
                                       k_scherer[i][1] * LFI_AERO_PI / 180, &v, err);
        if (st != LF_OK) {
            return st;
        }
        if (ct) {
            ct[i] = v;
        }
        sum += fabs(v - cd0 - k_scherer[i][2]);
    }
    *mae = sum / LF_SCHERER_NPOINTS;
    return LF_OK;
}

lf_status lf_validate_garrick_mst(int dynamic_stall, double kred, double h0c, double *ct,
                                  double *cp, lf_error *err)
{
    if (!(kred > 0 && kred <= 10) || !(h0c > 0 && h0c <= 1) ||
        (dynamic_stall != LF_DYNSTALL_OFF && dynamic_stall != LF_DYNSTALL_EXT)) {
        return lf_error_set(err, LF_EINVAL,
                            "Garrick plunge: k = %g must be in (0, 10], h0/c = %g in (0, 1], "
                            "dynamic_stall = %d 0 (off) or 1 (on)",
                            kred, h0c, dynamic_stall);
    }
    /* a plate of chord c plunging h = h0 cos(wt) (down +), attached (stall limits opened), no
     * friction, eta_s = 1, AR -> infinity (tests/test_aero.c test_garrick) */
    const lf_air_def a = {1.225, 1.5e-5};
    lf_mst_def m;
    lf_mst_default(&m);
    m.dynamic_stall = dynamic_stall;
    m.alpha0_rad = 0;
    m.eta_s = 1;
    m.cdf_coef = 0;
    m.cmac = 0;
    m.stall_max_rad = 1.5;
    m.stall_min_rad = -1.5;
    lfi_aero_consts k;
    lfi_aero_consts_init(&k, &a, &m, 1e9);
    const double U = 10, c = 0.1, dy = 1, om = 2 * kred * U / c, h0 = h0c * c;
    const int M = 256;
    double T = 0, P = 0;
    for (int j = 0; j < M; j++) {
        const double t = 2 * LFI_AERO_PI / om * j / M;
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
    const double q = 0.5 * 1.225 * U * U * c * dy;
    *ct = T / q;
    *cp = P / (q * U);
    return LF_OK;
}

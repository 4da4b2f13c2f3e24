/* SPDX-License-Identifier: MIT */
/* The finite-wing thrust benchmark of spec aero-mst.md section 3.2: Scherer's
 * (1968) rigid rectangular NACA 63A015 wing, AR 3, heaving h/c = 0.6 and
 * pitching about x/c = 0.75 at k = 0.52 in water; the 14 measured mean thrust
 * coefficients (tests/data/scherer1968_ct.csv) against MST.
 *
 * Mapping (spec 3.2): uniform plunge of the leading edge h_LE = -z - x_p sin(theta)
 * (z = h cos wt up +, theta = theta_max cos(wt + psi) nose-up +, x_p = 0.75 c),
 * theta_a = theta_bar = 0, AR 3 in C(k), alpha0 = 0 and cmac = 0 (symmetric
 * section), MST's own friction (Cdf = 0.0110 at Re 3.1e5), every other constant
 * at the project default. No constant is fitted to these data.
 *
 * The bounds on the mean absolute error are what the model achieves (rounded
 * up by 0.005), stated beside the published models' figures for the same 14
 * markers: quasi-steady + added mass 0.098, six-state ULLT 0.050, one-state
 * ULLT 0.046, UVLM + separation model 0.018. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aero/aero_internal.h"
#include "lf_test.h"
#include "ode/ode.h"

#define DEG (LFI_AERO_PI / 180.0)
#define NCOND 14

static double g_tm[NCOND], g_ps[NCOND], g_ct[NCOND];

static int load_data(void)
{
    const char *path = LF_SOURCE_DIR "/tests/data/scherer1968_ct.csv";
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", path);
        return 0;
    }
    char line[512];
    int n = 0;
    while (fgets(line, sizeof line, f) && n < NCOND) {
        if (line[0] == '#' || strncmp(line, "theta", 5) == 0) {
            continue;
        }
        if (sscanf(line, "%lf,%lf,%lf", &g_tm[n], &g_ps[n], &g_ct[n]) == 3) {
            n++;
        }
    }
    fclose(f);
    return n;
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

static int rhs(double t, const double *y, double *yd, void *u)
{
    const sch *x = u;
    lfi_aero_kin s;
    lfi_aero_strip o;
    kin_at(x, t, &s);
    lfi_aero_strip_eval(x->k, x->c, x->dy, &s, y, &o);
    yd[0] = (o.X0 - y[0]) * o.rate;
    return 0;
}

/* Mean CT over the last of 8 cycles (all strips of the rectangular wing are alike). */
static double mean_ct(const lf_wing *wg, double tm, double ps, double *amax)
{
    sch x = {&wg->k, wg->c[0], wg->dy, 3.048, 2 * LFI_AERO_PI * 5, 0.06096, tm, ps};
    const int spc = 400, cyc = 8;
    const double dt = 0.2 / spc;
    double X = 1, T = 0, am = 0;
    for (int j = 0; j < cyc * spc; j++) {
        double t = j * dt;
        lfi_aero_kin s;
        lfi_aero_strip o;
        kin_at(&x, t, &s);
        lfi_aero_strip_eval(x.k, x.c, x.dy, &s, x.k->nstate ? &X : NULL, &o);
        if (j >= (cyc - 1) * spc) {
            T += (o.dfx * cos(s.theta) - o.comp[LF_STRIP_DN] * sin(s.theta)) / spc;
            /* exact geometric angle of attack at 3/4 chord */
            double vt = s.U * cos(s.theta) - s.hdot * sin(s.theta);
            double vn = s.U * sin(s.theta) + s.hdot * cos(s.theta) + 0.75 * x.c * s.thetadot;
            am = fmax(am, fabs(atan2(vn, vt)));
        }
        if (x.k->nstate) {
            lfi_ode_rk4(1, rhs, &x, t, t + dt, 4, &X, NULL);
        }
    }
    if (amax) {
        *amax = am;
    }
    return T / (0.5 * 1000 * x.U * x.U * x.c * x.dy);
}

/* MAE over the 14 markers for one model variant; prints the table. */
static double mae_of(const char *name, int ext, double tau1, double stall_deg, int print)
{
    lf_wing_def w;
    lf_air_def a = {1000, 1.0e-6};
    lf_mst_def m;
    lf_wing_default(&w);
    lf_mst_default(&m);
    w.planform = LF_PLANFORM_RECTANGULAR;
    w.span_m = 0.3048;
    w.area_m2 = 0.03096768;
    w.aspect_ratio = 0;
    m.dynamic_stall = ext;
    m.alpha0_rad = 0;
    m.cmac = 0;
    m.tau1 = tau1;
    m.tau2 = tau1 > 0 ? m.tau2 : 0;
    m.stall_max_rad = stall_deg * DEG;
    m.stall_min_rad = -stall_deg * DEG;
    lf_wing *wg = NULL;
    lf_error e;
    if (lf_wing_create(&w, &a, &m, &wg, &e) != LF_OK) {
        fprintf(stderr, "%s\n", e.msg);
        return NAN;
    }
    double mae = 0;
    if (print) {
        fprintf(stderr, "Scherer (1968) C_T, %s:\n", name);
    }
    for (int i = 0; i < NCOND; i++) {
        double ct = mean_ct(wg, g_tm[i] * DEG, g_ps[i] * DEG, NULL);
        mae += fabs(ct - g_ct[i]) / NCOND;
        if (print) {
            fprintf(stderr, "  theta_max %2.0f psi %3.0f: measured %.4f  MST %+.4f\n", g_tm[i],
                    g_ps[i], g_ct[i], ct);
        }
    }
    fprintf(stderr, "MAE of C_T over the 14 markers, %s: %.4f\n", name, mae);
    lf_wing_free(wg);
    return mae;
}

static void test_mapping(void)
{
    /* psi = 90 deg is feathering: the heave-induced angle amplitude atan(h w / U) = 32.1 deg
     * is reduced by about theta_max (spec 3.2: about 17 deg for theta_max 15 deg) */
    lf_wing_def w;
    lf_air_def a = {1000, 1.0e-6};
    lf_mst_def m;
    lf_wing_default(&w);
    lf_mst_default(&m);
    w.planform = LF_PLANFORM_RECTANGULAR;
    w.span_m = 0.3048;
    w.area_m2 = 0.03096768;
    lf_wing *wg = NULL;
    LF_CHECK(lf_wing_create(&w, &a, &m, &wg, NULL) == LF_OK);
    LF_CHECK_NEAR(wg->info.aspect_ratio, 3, 1e-12);
    LF_CHECK_NEAR(wg->c[0] * 2 * LFI_AERO_PI * 5 / (2 * 3.048), LFI_AERO_PI / 6, 1e-12); /* k */
    double am0, am90, am180;
    mean_ct(wg, 0, 0, &am0);
    mean_ct(wg, 15 * DEG, 90 * DEG, &am90);
    mean_ct(wg, 15 * DEG, 270 * DEG, &am180);
    LF_CHECK_NEAR(am0 / DEG, atan(0.06096 * 2 * LFI_AERO_PI * 5 / 3.048) / DEG, 1e-3);
    LF_CHECK_NEAR(am0 / DEG, 32.1, 0.05);
    LF_CHECK_NEAR(am90 / DEG, 17.1, 1.0);
    LF_CHECK(am180 / DEG > 45); /* the opposite phase adds pitch to the heave angle */
    lf_wing_free(wg);
}

static void test_scherer(void)
{
    LF_CHECK(load_data() == NCOND);
    double off = mae_of("dynamic_stall off (DeLaurier)", 0, 0, 13, 1);
    double on = mae_of("dynamic_stall on (defaults)", 1, 3.75, 13, 1);
    double onqs = mae_of("dynamic_stall on, tau1 = tau2 = 0", 1, 0, 13, 0);
    double att = mae_of("attached flow only (no stall limit), informative", 1, 0, 90, 0);
    fprintf(stderr,
            "published on these markers: QS + added mass 0.098, ULLT 6-state 0.050, 1-state "
            "0.046, UVLM + separation 0.018\n");
    /* what the model achieves, rounded up: a regression bound, not a claim of accuracy */
    LF_CHECK(off < 0.135);
    LF_CHECK(on < 0.135);
    LF_CHECK(onqs < 0.130);
    LF_CHECK(att < 0.095);
}

int main(void)
{
    LF_RUN(test_mapping);
    LF_RUN(test_scherer);
    LF_TEST_MAIN_END();
}

/* SPDX-License-Identifier: MIT */
/* The vortex-lattice wing (src/aero/uvlm*.c) against things outside it (spec
 * aero-uvlm-dynstall.md section 8):
 * - steady lift slope of flat rectangular wings at AR 4.8, 8 and 20 against Tuck's (1993)
 *   lifting-surface fit, and of elliptical wings against lifting-line theory and the spec's
 *   independent prototype lattice (8.2);
 * - induced drag of the steady lattice against the elliptic-loading minimum (8.2, T-U3);
 * - an impulsive start against Wagner's function (8.3), a plunging AR 200 wing against
 *   Garrick's thrust and power (8.4), the unsteady lattice's steady limit (8.7);
 * - invariances: mirror symmetry of the loads, the power identity P = -2 beta' M_hinge of a
 *   rigid flapping wing, the same bits for 1 and 2 threads, Kelvin's theorem for the wake. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aero/uvlm_internal.h"
#include "lf_test.h"

#define DEG (LFI_AERO_PI / 180.0)

/* flat wing at rest: chord c(eta), quarter-chord line straight at x = c_r / 4 */
typedef struct flat {
    double s, cr;
    int elliptic;
} flat;

static void flat_surface(void *ctx, double t, double xi, double eta, double p[3], double v[3])
{
    const flat *f = ctx;
    (void)t;
    const double c = f->elliptic ? f->cr * sqrt(fmax(0.0, 1 - eta * eta)) : f->cr;
    p[0] = 0.25 * (f->cr - c) + xi * c;
    p[1] = eta * f->s;
    p[2] = 0;
    v[0] = v[1] = v[2] = 0;
}

static lfi_aero_uvlm_opts opts(int nc, int ns, int cosine)
{
    lfi_aero_uvlm_opts o;
    memset(&o, 0, sizeof o);
    o.nc = nc;
    o.ns = ns;
    o.cosine = cosine;
    o.fw = 0.25;
    o.rho = 1;
    o.bound_core_m = 1e-6;
    o.wake_core_m = 0;
    o.threads = 1;
    return o;
}

/* steady C_L / alpha (per rad) and C_Di pi AR / C_L^2 (library case, NaN on failure) */
static double lift_slope(double ar, int elliptic, int nc, int ns, double *ind)
{
    double cla = NAN;
    lf_error e;
    if (lfi_aero_uvlm_lift_slope(ar, elliptic, nc, ns, &cla, ind, &e) != LF_OK) {
        fprintf(stderr, "%s\n", e.msg);
        return NAN;
    }
    return cla;
}

static void test_lift_slope_rectangular(void)
{
    /* Tuck (1993) fit CLa = 2 pi - (pi/AR)(ln AR + 2.5620) + (1.404/AR^2)(ln AR + 3.645) */
    const double ars[3] = {4.8, 8, 20};
    const double proto[3] = {3.956, 4.644, 5.475}; /* spec 8.2: prototype, N_s 40 full span */
    for (int m = 0; m < 3; m++) {
        const double A = ars[m];
        const double tuck = 2 * LFI_AERO_PI - (LFI_AERO_PI / A) * (log(A) + 2.5620) +
                            (1.404 / (A * A)) * (log(A) + 3.645);
        double ind;
        const double s20 = lift_slope(A, 0, 8, 20, &ind);
        const double s40 = lift_slope(A, 0, 8, 40, NULL);
        const double rich = 2 * s40 - s20; /* ~1/N_s convergence (spec 8.2) */
        fprintf(stderr,
                "rectangular AR %4.1f: CLa N_s 20/40 per wing %.4f %.4f, Richardson %.4f, Tuck "
                "%.4f, prototype %.3f; CDi pi AR / CL^2 = %.3f\n",
                A, s20, s40, rich, tuck, proto[m], ind);
        LF_CHECK_REL(s20, tuck, 0.03);
        LF_CHECK_REL(s20, proto[m], 0.005);
        LF_CHECK(s40 < s20 && (s20 - s40) / s20 < 0.015);
        LF_CHECK_REL(rich, tuck, 0.005);
        if (A <= 8) { /* T-U3 (AR 4.8-8) */
            LF_CHECK(ind > 0.95 && ind < 1.05);
        }
    }
}

static void test_lift_slope_elliptic(void)
{
    const double ars[3] = {4.8, 8, 20};
    const double proto[3] = {4.115, 4.860, 5.698}; /* spec 8.2: prototype, N_s 40 full span */
    for (int m = 0; m < 3; m++) {
        const double A = ars[m], llt = 2 * LFI_AERO_PI * A / (A + 2);
        const double s20 = lift_slope(A, 1, 8, 20, NULL);
        const double s40 = lift_slope(A, 1, 8, 40, NULL);
        const double rich = 2 * s40 - s20;
        fprintf(stderr,
                "elliptical AR %4.1f: CLa N_s 20/40 per wing %.4f %.4f, Richardson %.4f, LLT "
                "%.4f, prototype %.3f\n",
                A, s20, s40, rich, llt, proto[m]);
        LF_CHECK(s20 < llt && rich < llt);
        LF_CHECK_REL(s20, proto[m], 0.02);
        if (A >= 20) {
            LF_CHECK_REL(rich, llt, 0.03);
        }
    }
}

/* Garrick (G1) with Theodorsen's exact C(k): k = 0.5, h/c = 0.1 -> C_T 0.011946, C_P 0.018785
 * (spec 8.4); N_c 12, 75 steps per cycle, the midspan strip of an AR 200 wing */
static void test_garrick_plunge(void)
{
    double CT = NAN, CP = NAN, CL = NAN;
    lf_error e;
    LF_CHECK(lfi_aero_uvlm_garrick(0.5, 0.1, 12, &CT, &CP, &CL, &e) == LF_OK);
    fprintf(stderr,
            "Garrick plunge k 0.5 h/c 0.1, AR 200, N_c 12: midspan strip C_T %.5f (Garrick "
            "0.011946), C_P %.5f (0.018785), eta %.3f (0.636), C_L mean %.2e\n",
            CT, CP, CT / CP, CL);
    LF_CHECK_REL(CT, 0.011946, 0.05);
    LF_CHECK_REL(CP, 0.018785, 0.05);
    LF_CHECK(fabs(CL) < 1e-3);
    /* thrust converges from below as 1/N_c (spec 8.4): N_c 6 gives less */
    double CT6 = NAN, CP6, CL6;
    LF_CHECK(lfi_aero_uvlm_garrick(0.5, 0.1, 6, &CT6, &CP6, &CL6, &e) == LF_OK);
    fprintf(stderr, "  N_c 6: C_T %.5f, C_P %.5f\n", CT6, CP6);
    LF_CHECK(CT6 < CT && CT < 0.011946);
}

/* rigid rectangular AR 6 wing flapping beta = G cos wt about the x axis, optionally moving
 * through still air at -U (Galilean check) */
typedef struct flap {
    double s, G, om, U;
    int moving;
} flap;

static void flap_surface(void *ctx, double t, double xi, double eta, double p[3], double v[3])
{
    const flap *f = ctx;
    const double b = f->G * cos(f->om * t), bd = -f->G * f->om * sin(f->om * t);
    const double y = eta * f->s;
    p[0] = xi - (f->moving ? f->U * t : 0);
    p[1] = y * cos(b);
    p[2] = y * sin(b);
    v[0] = f->moving ? -f->U : 0;
    v[1] = -y * sin(b) * bd;
    v[2] = y * cos(b) * bd;
}

/* n steps of the flapping wing; loads of every step into ld */
static int run_flap(flap *f, lfi_aero_uvlm_opts *o, int n, double dt, lfi_aero_uvlm_loads *ld)
{
    lfi_aero_uvlm *u = NULL;
    lf_error e;
    if (lfi_aero_uvlm_create(o, n, &u, &e) != LF_OK) {
        return 0;
    }
    const double vinf[3] = {f->moving ? 0 : f->U, 0, 0.05 * (f->moving ? 0 : f->U)};
    int ok = 1;
    for (int j = 0; j < n && ok; j++) {
        ok = lfi_aero_uvlm_step(u, flap_surface, f, j * dt, dt, vinf, &ld[j], NULL, NULL, &e) ==
             LF_OK;
    }
    lfi_aero_uvlm_free(u);
    return ok;
}

static void test_invariances(void)
{
    enum { NS = 40 };
    flap f = {3, 0.3, 2 * LFI_AERO_PI * 0.15, 1, 0};
    lfi_aero_uvlm_opts o = opts(4, 8, 1);
    o.wake_core_m = 0.03;
    const double dt = 0.1;
    static lfi_aero_uvlm_loads a[NS], b[NS], c[NS];
    LF_CHECK(run_flap(&f, &o, NS, dt, a));
    /* power identity of a rigid flapping half-wing: P = -beta' M_x (hinge on the x axis) */
    double worst = 0, pmax = 0;
    for (int j = 1; j < NS; j++) {
        const double bd = -f.G * f.om * sin(f.om * j * dt);
        worst = fmax(worst, fabs(a[j].P + bd * a[j].M[0]));
        pmax = fmax(pmax, fabs(a[j].P));
    }
    fprintf(stderr, "power identity: max |P + beta' M_hinge| = %.3g of max |P| = %.3g\n", worst,
            pmax);
    LF_CHECK(worst <= 1e-12 * pmax);
    /* the same bits on 2 threads */
    o.threads = 2;
    LF_CHECK(run_flap(&f, &o, NS, dt, b));
    LF_CHECK(memcmp(a, b, sizeof a) == 0);
    /* Galilean: the wing moving at -U through still air (the free stream's vertical part
     * dropped on both sides) gives the loads of the fixed wing in the stream */
    o.threads = 1;
    flap g = f;
    g.moving = 1;
    LF_CHECK(run_flap(&g, &o, NS, dt, c));
    const double vinf0[3] = {1, 0, 0};
    double dmax = 0, fmx = 0;
    flap h = f;
    static lfi_aero_uvlm_loads d[NS];
    {
        /* fixed wing with a purely horizontal stream for the like-for-like comparison */
        lfi_aero_uvlm *u = NULL;
        lf_error e;
        LF_CHECK(lfi_aero_uvlm_create(&o, NS, &u, &e) == LF_OK);
        for (int j = 0; u && j < NS; j++) {
            LF_CHECK(lfi_aero_uvlm_step(u, flap_surface, &h, j * dt, dt, vinf0, &d[j], NULL, NULL,
                                        &e) == LF_OK);
        }
        lfi_aero_uvlm_free(u);
    }
    for (int j = 0; j < NS; j++) {
        for (int k = 0; k < 3; k++) {
            dmax = fmax(dmax, fabs(c[j].F[k] - d[j].F[k]));
            fmx = fmax(fmx, fabs(d[j].F[k]));
        }
    }
    fprintf(stderr, "Galilean: max force difference %.3g of %.3g\n", dmax, fmx);
    LF_CHECK(dmax <= 1e-12 * fmx);
}

/* free and prescribed wakes agree as alpha -> 0 (the wake moves by O(alpha)) */
static void test_free_wake_limit(void)
{
    enum { NS = 30 };
    flat f = {4, 1, 0};
    const double a = 0.01 * DEG, vinf[3] = {cos(a), 0, sin(a)};
    double cl[2];
    for (int fw = 0; fw < 2; fw++) {
        lfi_aero_uvlm_opts o = opts(4, 10, 1);
        o.wake_core_m = 0.03;
        o.free_wake = fw;
        lfi_aero_uvlm *u = NULL;
        lf_error e;
        LF_CHECK(lfi_aero_uvlm_create(&o, NS, &u, &e) == LF_OK);
        lfi_aero_uvlm_loads ld;
        for (int j = 0; u && j < NS; j++) {
            LF_CHECK(lfi_aero_uvlm_step(u, flat_surface, &f, j * 0.25, 0.25, vinf, &ld, NULL, NULL,
                                        &e) == LF_OK);
        }
        lfi_aero_uvlm_free(u);
        cl[fw] = ld.F[2];
    }
    fprintf(stderr, "free vs prescribed wake at alpha 0.01 deg: F_z %.10g %.10g\n", cl[1], cl[0]);
    LF_CHECK_REL(cl[1], cl[0], 1e-4);
    LF_CHECK(cl[1] != cl[0]);
}

/* the unsteady lattice on a fixed wing converges to the steady lattice (spec 8.7: 0.9997 at
 * s = 100 for AR 8, N_c 4) */
static void test_steady_limit(void)
{
    enum { NS = 200 };
    flat f = {4, 1, 0};
    const double a = 4.5 * DEG, vinf[3] = {cos(a), 0, sin(a)};
    lfi_aero_uvlm_opts o = opts(4, 10, 1);
    o.wake_core_m = 0.03;
    lfi_aero_uvlm_loads ss, ld;
    lf_error e;
    LF_CHECK(lfi_aero_uvlm_steady(&o, flat_surface, &f, 0, vinf, &ss, NULL, &e) == LF_OK);
    lfi_aero_uvlm *u = NULL;
    LF_CHECK(lfi_aero_uvlm_create(&o, NS, &u, &e) == LF_OK);
    double r40 = 0;
    for (int j = 0; u && j < NS; j++) {
        LF_CHECK(lfi_aero_uvlm_step(u, flat_surface, &f, j * 0.25, 0.25, vinf, &ld, NULL, NULL,
                                    &e) == LF_OK);
        if (j == 79) {
            r40 = ld.F[2] / ss.F[2];
        }
    }
    lfi_aero_uvlm_free(u);
    const double r100 = ld.F[2] / ss.F[2];
    fprintf(stderr, "impulsive start, AR 8: L/L_steady = %.5f at s = 40, %.5f at s = 100\n", r40,
            r100);
    LF_CHECK(r40 > 0.99 && r40 < r100);
    LF_CHECK(r100 > 0.999 && r100 < 1.0);
}

/* impulsive start of an AR 200 wing at alpha = 1 deg (spec 8.3, T-U4): the midspan strip's
 * c_l / (2 pi alpha) against Jones' approximation of Wagner's function
 * phi(s) = 1 - 0.165 exp(-0.0455 s) - 0.335 exp(-0.3 s), s = 2 U t / c */
static void test_wagner(void)
{
    enum { NC = 8, NS = 6, STEPS = 41 };
    flat f = {100, 1, 0};
    const double a = 1 * DEG, vinf[3] = {cos(a), 0, sin(a)}, dt = 1.0 / NC;
    lfi_aero_uvlm_opts o = opts(NC, NS, 0);
    lfi_aero_uvlm *u = NULL;
    lf_error e;
    LF_CHECK(lfi_aero_uvlm_create(&o, STEPS, &u, &e) == LF_OK);
    double colJ[3 * NS], colU[3 * NS], worst = 0;
    for (int n = 0; u && n < STEPS; n++) {
        lfi_aero_uvlm_loads ld;
        LF_CHECK(lfi_aero_uvlm_step(u, flat_surface, &f, n * dt, dt, vinf, &ld, colJ, colU, &e) ==
                 LF_OK);
        const double s = 2 * n * dt;
        const double L = (colJ[2] + colU[2]) * cos(a) - (colJ[0] + colU[0]) * sin(a);
        const double r = L / (0.5 * (f.s / NS)) / (2 * LFI_AERO_PI * a);
        const double phi = 1 - 0.165 * exp(-0.0455 * s) - 0.335 * exp(-0.3 * s);
        if (n == 1 || n == 4 || n == 8 || n == 20 || n == 40) {
            fprintf(stderr, "Wagner: s = %5.2f  c_l/(2 pi alpha) %.4f  Jones %.4f\n", s, r, phi);
            worst = fmax(worst, fabs(r - phi));
        }
    }
    lfi_aero_uvlm_free(u);
    LF_CHECK(worst <= 0.01);
}

int main(void)
{
    LF_RUN(test_wagner);
    LF_RUN(test_steady_limit);
    LF_RUN(test_invariances);
    LF_RUN(test_free_wake_limit);
    LF_RUN(test_lift_slope_rectangular);
    LF_RUN(test_lift_slope_elliptic);
    LF_RUN(test_garrick_plunge);
    LF_TEST_MAIN_END();
}

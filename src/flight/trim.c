/* SPDX-License-Identifier: MIT */
/* Periodic trim by single shooting over one flap period (spec aero-mst 5.3,
 * trim-control-optim 1): the reduced state x = (u, w, q, pitch, wing
 * separation states) and one or two parameters (frequency, theta_a, tail
 * incidence) solve
 *   phi_T(x0; p) - x0 = 0  plus the requested cycle means (climb rate, airspeed).
 * First the cycle-averaged model (trim_avg.c) gives the margins that say when
 * no orbit can exist, and the initial guess. Then a globalised Newton in scaled
 * variables and residuals: a finite-difference Jacobian (forward or central,
 * step fd_step * max(|z|, z_typ)), an Armijo line search on 1/2 |r|^2 inside
 * the step bound, Levenberg-Marquardt steps when the Newton direction fails or
 * J is singular, and a stop reason (converged, local minimum of the merit,
 * integration failure, budget). The separation states are made periodic by
 * fixed-point iteration beside Newton. A natural-parameter continuation of the
 * targets (step halving) starts from the guess's own cycle means. The
 * monodromy matrix dphi_T/dx0 by central differences gives the Floquet
 * multipliers; the orbit is stable when all |mu| < 1. x and z are excluded: x
 * is cyclic and z neutral at constant density (each would add a multiplier 1). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flight/fl_case.h"
#include "flight/trim_internal.h"
#include "numeric/linalg.h"
#include "ode/ode.h"

_Static_assert(LF_TRIM_MAX_STATES >= 4 + LF_WING_MAX_STRIPS, "trim state capacity");

enum {
    P_FREQ = LFI_FLIGHT_TP_FREQ,
    P_THETA_A = LFI_FLIGHT_TP_THETA_A,
    P_TAIL = LFI_FLIGHT_TP_TAIL
};

#define ARMIJO_C1 1e-4  /* sufficient decrease */
#define LAMBDA_MIN 1e-4 /* smallest line-search step */
#define LM_ITERS 5      /* Levenberg-Marquardt iterations before Newton is tried again */
#define LM_TRIES 10     /* damping increases per LM iteration */
#define GRAD_REL 1e-6   /* |J^T r| <= GRAD_REL |r|: a local minimum of the merit */
#define STEP_TOL 1e-6   /* residual of the homotopy's intermediate points */
#define STEP_ITERS 10   /* Newton iterations per homotopy step after the direct attempt */
#define MAX_HALVINGS 8  /* continuation step halvings before the trim gives up */
#define SLOW_STEP 0.1   /* a step below this fraction of the Newton step is slow ... */
#define SLOW_ITERS 3    /* ... and this many slow steps in a row end a continuation step */
#define STOP_SLOW 5     /* newton()'s internal stop code: slow progress */

typedef struct shoot {
    lfi_flight_case c;
    lfi_flight_sim sim;
    const lf_trim_def *td;
    int nr;      /* reduced states */
    int nsep;    /* separation states among the Newton unknowns (0: fixed point beside) */
    int ip;      /* index of the first parameter in z: 4 + nsep */
    int np;      /* unknown parameters */
    int pid[2];  /* which */
    double p[3]; /* all three parameter values (frequency, theta_a offset, tail incidence) */
    int flapping;
    double period_fixed_s;             /* period when the wings do not flap */
    double target_U, target_V;         /* the conditions being solved (continuation) */
    double xw[LF_TRIM_MAX_STATES];     /* wing separation states at the period start */
    double xw_end[LF_TRIM_MAX_STATES]; /* ... at its end, from the last residual */
    double f_typ;                      /* frequency scale of the unknowns */
    double F0[LF_TRIM_MAX_STATES];     /* periodicity residual of the guess (the homotopy) */
    double hom;                        /* 1 - lambda: the share of F0 still subtracted */
    lf_error err;
    long nint; /* integrations done */
    double mass, inertia;
    /* the workspace: one allocation (ws), carved into the arrays below */
    double *ws;
    int n; /* Newton unknowns */
    double *z, *F, *zs, *zt, *Ft, *Fm, *dz, *rhs, *sol, *grad, *zsc, *rsc, *zp;
    double *J, *A;   /* n x n row-major: scaled Jacobian, LM matrix */
    double *y;       /* full state scratch, sim.n + 1 (the power integral) */
    double *mono;    /* nr x nr monodromy matrix */
    double *avgwork; /* the averaged model's */
    lfi_flight_avg_problem ap;
} shoot;

static void apply_params(shoot *sh, const double *pv)
{
    for (int i = 0; i < 3; i++) {
        sh->p[i] = pv[i];
    }
    sh->sim.s.drive.f_hz = pv[P_FREQ];
    sh->sim.s.theta_a_offset_rad = pv[P_THETA_A];
    sh->sim.s.tail_incidence_rad = pv[P_TAIL];
}

static double period_of(const shoot *sh)
{
    return sh->flapping ? 1.0 / sh->p[P_FREQ] : sh->period_fixed_s;
}

/* The simulator's right-hand side plus the wing power integral in state n. */
static int rhs_power(double t, const double *y, double *ydot, void *user)
{
    lfi_flight_sim *sim = user;
    if (lfi_flight_sim_rhs(t, y, ydot, user)) {
        return -1;
    }
    lfi_flight_loads L;
    if (lfi_flight_sim_loads(sim, t, y, &L, NULL)) {
        return -1;
    }
    ydot[sim->n] = L.wing.power_W;
    return 0;
}

/* Integrate nper periods from the reduced state xr at the current parameters.
 * xout (nr) receives the state after nper periods; means over the last period
 * (each may be NULL; mP integrates the wing power too); drift (may be NULL)
 * the largest |x_k - xr| at the period ends. */
static lf_status period_map_p(shoot *sh, const double *xr, int nper, double *xout, double *mU,
                              double *mV, double *mA, double *mP, double *drift)
{
    lfi_flight_sim *sim = &sh->sim;
    int n = sim->n, nw = sh->nr - 4;
    double *y = sh->y;
    memset(y, 0, sizeof(double) * (size_t)(n + 1));
    y[LFI_FLIGHT_Z] = 1000.0; /* no ground in the trim */
    y[LFI_FLIGHT_U] = xr[0];
    y[LFI_FLIGHT_W] = xr[1];
    y[LFI_FLIGHT_Q] = xr[2];
    y[LFI_FLIGHT_TH] = xr[3];
    for (int i = 0; i < nw; i++) {
        y[LFI_FLIGHT_NBASE + i] = xr[4 + i];
    }
    sim->mode = LFI_FLIGHT_MODE_AIR;
    sim->rhs_failed = 0;
    lfi_ode_opts oo;
    lfi_ode_opts_default(&oo);
    oo.rtol = sh->td->rtol;
    oo.atol = sh->td->rtol * 1e-2;
    double T = period_of(sh);
    oo.max_step = T / 20.0;
    oo.max_steps = 500000;
    lfi_ode *ode = mP ? lfi_ode_create(n + 1, rhs_power, sim, &oo, 0.0, y, &sh->err)
                      : lfi_ode_create(n, lfi_flight_sim_rhs, sim, &oo, 0.0, y, &sh->err);
    if (!ode) {
        return sh->err.code ? sh->err.code : LF_ESOLVER;
    }
    sh->nint++;
    lf_status s = LF_OK;
    double prev[LFI_FLIGHT_NBASE], prevP = 0.0;
    double dmax = 0.0;
    for (int k = 1; k <= nper && s == LF_OK; k++) {
        memcpy(prev, y, sizeof prev);
        prevP = y[n];
        double tk = k * T, t;
        lfi_ode_set_stop_time(ode, tk, NULL);
        s = lfi_ode_advance(ode, tk, &t, y, NULL, NULL, &sh->err);
        if (s != LF_OK) {
            if (sim->rhs_failed) {
                lf_error_set(&sh->err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                             "trim integration at t = %.6g s: %s", t, sim->rhs_err.msg);
            }
            break;
        }
        if (drift) {
            double d = fmax(fabs(y[LFI_FLIGHT_U] - xr[0]), fabs(y[LFI_FLIGHT_W] - xr[1]));
            d = fmax(d, fmax(fabs(y[LFI_FLIGHT_Q] - xr[2]), fabs(y[LFI_FLIGHT_TH] - xr[3])));
            for (int i = 0; i < nw; i++) {
                d = fmax(d, fabs(y[LFI_FLIGHT_NBASE + i] - xr[4 + i]));
            }
            dmax = fmax(dmax, d);
        }
        if (k == nper) {
            if (mU) {
                *mU = (y[LFI_FLIGHT_IU] - prev[LFI_FLIGHT_IU]) / T;
            }
            if (mV) {
                *mV = (y[LFI_FLIGHT_Z] - prev[LFI_FLIGHT_Z]) / T;
            }
            if (mA) {
                *mA = (y[LFI_FLIGHT_IAL] - prev[LFI_FLIGHT_IAL]) / T;
            }
            if (mP) {
                *mP = (y[n] - prevP) / T;
            }
        }
    }
    lfi_ode_free(ode);
    if (s != LF_OK) {
        return s;
    }
    xout[0] = y[LFI_FLIGHT_U];
    xout[1] = y[LFI_FLIGHT_W];
    xout[2] = y[LFI_FLIGHT_Q];
    xout[3] = y[LFI_FLIGHT_TH];
    for (int i = 0; i < nw; i++) {
        xout[4 + i] = y[LFI_FLIGHT_NBASE + i];
    }
    if (drift) {
        *drift = dmax;
    }
    for (int i = 0; i < 4; i++) {
        if (!isfinite(xout[i])) {
            return lf_error_set(&sh->err, LF_ESOLVER, "trim integration diverged (state %d = %g)",
                                i, xout[i]);
        }
    }
    return LF_OK;
}

static lf_status period_map(shoot *sh, const double *xr, int nper, double *xout, double *mU,
                            double *mV, double *mA, double *drift)
{
    return period_map_p(sh, xr, nper, xout, mU, mV, mA, NULL, drift);
}

/* Residual F(z) of the Newton unknowns z = (u, w, q, pitch, p_unknown): the
 * periodicity of the body states and the conditions, SI (scaled by rsc for
 * the merit). The wing's separation states start from sh->xw and their end
 * values go to sh->xw_end: they are made periodic by fixed-point iteration
 * beside Newton: the iteration contracts by their own Floquet multipliers
 * (about e^(-T/tau1), small while the flow stays attached, ~0.3 per period in
 * deep separation). */
static lf_status residual(shoot *sh, const double *z, double *F)
{
    double pv[3] = {sh->p[0], sh->p[1], sh->p[2]};
    for (int i = 0; i < sh->np; i++) {
        pv[sh->pid[i]] = z[sh->ip + i];
    }
    if (sh->flapping && !(pv[P_FREQ] > 0.05)) {
        return lf_error_set(&sh->err, LF_EMODEL, "the frequency left the physical range (%.4g Hz)",
                            pv[P_FREQ]);
    }
    apply_params(sh, pv);
    double xr[LF_TRIM_MAX_STATES], xout[LF_TRIM_MAX_STATES], mU, mV;
    if (sh->nsep) { /* the separation states are unknowns */
        memcpy(sh->xw, z + 4, sizeof(double) * (size_t)sh->nsep);
    }
    memcpy(xr, z, 4 * sizeof(double));
    memcpy(xr + 4, sh->xw, sizeof(double) * (size_t)(sh->nr - 4));
    lf_status s = period_map(sh, xr, 1, xout, &mU, &mV, NULL, NULL);
    if (s != LF_OK) {
        return s;
    }
    for (int i = 0; i < sh->ip; i++) {
        F[i] = xout[i] - z[i] - sh->hom * sh->F0[i];
    }
    memcpy(sh->xw_end, xout + 4, sizeof(double) * (size_t)(sh->nr - 4));
    int k = sh->ip;
    switch (sh->td->condition) {
    case LF_TRIM_LEVEL:
    case LF_TRIM_SPEED_CLIMB:
        F[k++] = mV - sh->target_V;
        F[k++] = mU - sh->target_U;
        break;
    case LF_TRIM_CLIMB: F[k++] = mV - sh->target_V; break;
    case LF_TRIM_SPEED: F[k++] = mU - sh->target_U; break;
    }
    return LF_OK;
}

/* Largest change of the wing states over the last residual's period. */
static double wing_drift(const shoot *sh)
{
    double d = 0.0;
    for (int i = 0; i < sh->nr - 4; i++) {
        d = fmax(d, fabs(sh->xw_end[i] - sh->xw[i]));
    }
    return d;
}

static double dot(const double *a, const double *b, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) {
        s += a[i] * b[i];
    }
    return s;
}

/* Scales: unknowns z_typ = (V, V, 1 rad/s, 0.1 rad, f_guess or 0.05 rad) (spec 1.5) for the
 * finite-difference steps, the step bound and the damping; the residuals stay in SI units
 * (m/s, rad/s, rad; the cycle means in m/s), in which the tolerance is given: the spec's
 * residual scales (V, 0.1 rad) made the merit's valleys harder to cross on the regression
 * cases (tests/test_trim.c), so rsc = 1. */
static void set_scales(shoot *sh)
{
    double V = fmax(sh->td->speed_m_s, 1.0);
    for (int j = 0; j < sh->n; j++) {
        double zt;
        if (j < 2) {
            zt = V;
        } else if (j == 2) {
            zt = 1.0;
        } else if (j == 3) {
            zt = 0.1;
        } else if (j < sh->ip) {
            zt = 1.0; /* separation states */
        } else {
            zt = sh->pid[j - sh->ip] == P_FREQ ? sh->f_typ : 0.05;
        }
        sh->zsc[j] = zt;
        sh->rsc[j] = 1.0;
    }
}

/* Scaled merit 1/2 |F / rsc|^2 and the scaled max-norm. */
static double merit(const shoot *sh, const double *F, double *ninf)
{
    double s = 0.0, m = 0.0;
    for (int i = 0; i < sh->n; i++) {
        double r = F[i] / sh->rsc[i];
        s += r * r;
        m = fmax(m, fabs(r));
    }
    if (ninf) {
        *ninf = m;
    }
    return 0.5 * s;
}

/* Scaled Jacobian Jhat_ij = dF_i/dz_j * zsc_j / rsc_i at z (F given) by forward
 * or central differences of step fd_step * max(|z_j|, zsc_j). */
static lf_status jacobian(shoot *sh, const double *z, const double *F, int central)
{
    int n = sh->n;
    for (int j = 0; j < n; j++) {
        double h = sh->td->fd_step * fmax(fabs(z[j]), sh->zsc[j]);
        memcpy(sh->zt, z, sizeof(double) * (size_t)n);
        sh->zt[j] = z[j] + h;
        lf_status s = residual(sh, sh->zt, sh->Ft);
        if (s != LF_OK) {
            return s;
        }
        const double *Fb = F;
        double den = h;
        if (central) {
            sh->zt[j] = z[j] - h;
            s = residual(sh, sh->zt, sh->Fm);
            if (s != LF_OK) {
                return s;
            }
            Fb = sh->Fm;
            den = 2 * h;
        }
        for (int i = 0; i < n; i++) {
            sh->J[(size_t)i * (size_t)n + (size_t)j] =
                (sh->Ft[i] - Fb[i]) / den * sh->zsc[j] / sh->rsc[i];
        }
    }
    return LF_OK;
}

static void floquet(shoot *sh, const double *x0, lf_trim_result *r)
{
    int n = sh->nr;
    double *M = sh->mono;
    double xp[LF_TRIM_MAX_STATES], fp[LF_TRIM_MAX_STATES], fm[LF_TRIM_MAX_STATES];
    int ok = 1;
    for (int j = 0; ok && j < n; j++) {
        double typ = j < 2 ? fmax(1.0, sh->td->speed_m_s) : 1.0;
        double h = 1e-5 * fmax(fabs(x0[j]), typ);
        memcpy(xp, x0, sizeof(double) * (size_t)n);
        xp[j] = x0[j] + h;
        ok = period_map(sh, xp, 1, fp, NULL, NULL, NULL, NULL) == LF_OK;
        xp[j] = x0[j] - h;
        ok = ok && period_map(sh, xp, 1, fm, NULL, NULL, NULL, NULL) == LF_OK;
        for (int i = 0; ok && i < n; i++) {
            M[(size_t)i * (size_t)n + (size_t)j] = (fp[i] - fm[i]) / (2 * h);
        }
    }
    /* eigenvalues of the balanced monodromy matrix, into mult_re/mult_im */
    ok = ok && lfi_num_eig_nonsym(n, M, r->mult_re, r->mult_im, NULL) == LF_OK;
    if (ok) {
        r->nmult = n;
        r->max_abs_multiplier = 0.0;
        /* order: largest modulus first, then real part, then imaginary part */
        for (int i = 1; i < n; i++) {
            double re = r->mult_re[i], im = r->mult_im[i], a = hypot(re, im);
            int j = i - 1;
            while (j >= 0) {
                double aj = hypot(r->mult_re[j], r->mult_im[j]);
                int after = aj > a || (aj == a && (r->mult_re[j] > re ||
                                                   (r->mult_re[j] == re && r->mult_im[j] >= im)));
                if (after) {
                    break;
                }
                r->mult_re[j + 1] = r->mult_re[j];
                r->mult_im[j + 1] = r->mult_im[j];
                j--;
            }
            r->mult_re[j + 1] = re;
            r->mult_im[j + 1] = im;
        }
        r->max_abs_multiplier = n > 0 ? hypot(r->mult_re[0], r->mult_im[0]) : 0.0;
        r->stable = r->max_abs_multiplier < 1.0;
    }
}

static lf_status trim_fail(lf_trim_result *r, lf_error *err, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static lf_status trim_fail(lf_trim_result *r, lf_error *err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->reason, sizeof r->reason, fmt, ap);
    va_end(ap);
    r->found = 0;
    return lf_error_set(err, LF_EMODEL, "trim not found: %s", r->reason);
}

/* Largest allowed change of unknown j in one Newton step (SI; a trust region). */
static double step_limit(const shoot *sh, const double *z, int j)
{
    double V = fmax(sh->td->speed_m_s, 1.0);
    if (j < 2) {
        return 0.2 * V;
    }
    if (j == 2) {
        return 2.0; /* q, rad/s */
    }
    if (j == 3) {
        return 0.2; /* pitch, rad */
    }
    if (j < sh->ip) {
        return 0.5; /* separation states */
    }
    switch (sh->pid[j - sh->ip]) {
    case P_FREQ: return 0.25 * fabs(z[j]);
    default: return 3.0 / LFI_FLIGHT_RAD2DEG; /* angles */
    }
}

/* Scale the scaled step d (in place) so that no unknown moves beyond its limit; the factor. */
static double bound_step(shoot *sh, const double *z, double *d)
{
    double scale = 1.0;
    for (int j = 0; j < sh->n; j++) {
        double dj = fabs(d[j]) * sh->zsc[j], lim = step_limit(sh, z, j);
        if (dj > lim) {
            scale = fmin(scale, lim / dj);
        }
    }
    for (int j = 0; j < sh->n; j++) {
        d[j] *= scale;
    }
    return scale;
}

/* Trial point z + lam * d (d scaled) into zt, its residual into Ft, merit and max-norm. */
static int trial(shoot *sh, const double *z, const double *d, double lam, double *phi, double *ninf)
{
    for (int j = 0; j < sh->n; j++) {
        sh->zt[j] = z[j] + lam * d[j] * sh->zsc[j];
    }
    if (residual(sh, sh->zt, sh->Ft) != LF_OK) {
        return 0;
    }
    *phi = merit(sh, sh->Ft, ninf);
    return isfinite(*phi);
}

/* Largest diagonal element of J^T J (the scaled Jacobian in sh->J). */
static double jtj_diag_max(const shoot *sh)
{
    int n = sh->n;
    double dmax = 0.0;
    for (int j = 0; j < n; j++) {
        double djj = 0.0;
        for (int i = 0; i < n; i++) {
            double a = sh->J[(size_t)i * (size_t)n + (size_t)j];
            djj += a * a;
        }
        dmax = fmax(dmax, djj);
    }
    return dmax;
}

/* The Levenberg-Marquardt step (J^T J + mu diag(J^T J)) d = -J^T r into d (scaled units;
 * sh->grad holds J^T r; diagonal elements below 1e-12 dmax are raised to it). */
static lf_status lm_solve(shoot *sh, double mu, double dmax, double *d)
{
    int n = sh->n;
    for (int a = 0; a < n; a++) {
        for (int b = 0; b < n; b++) {
            double s = 0.0;
            for (int i = 0; i < n; i++) {
                s += sh->J[(size_t)i * (size_t)n + (size_t)a] *
                     sh->J[(size_t)i * (size_t)n + (size_t)b];
            }
            if (a == b) {
                s += mu * fmax(s, 1e-12 * dmax);
            }
            sh->A[(size_t)a * (size_t)n + (size_t)b] = s;
        }
        sh->rhs[a] = -sh->grad[a];
    }
    return lfi_num_linsolve(n, sh->A, sh->rhs, d, 1e-15, NULL, NULL);
}

/* The globalised Newton on z for the current targets, the wing states by fixed
 * point beside it. Returns an lf_trim_stop; @p why says it in words. */
static int newton(shoot *sh, double *z, double *F, int max_iter, double tol, int *iters, char *why,
                  size_t whylen)
{
    int n = sh->n;
    int lm_left = 0, slow = 0;
    double mu = 1e-3;
    double fn = INFINITY, fw = INFINITY;
    int it;
    for (it = 0; it < max_iter; it++) {
        if (residual(sh, z, F) != LF_OK) {
            snprintf(why, whylen, "a shooting integration failed in iteration %d: %.200s", it + 1,
                     sh->err.msg);
            *iters = it;
            return LF_TRIM_STOP_INTEGRATION;
        }
        double phi = merit(sh, F, &fn);
        fw = sh->nsep ? 0.0 : wing_drift(sh); /* in F when they are unknowns */
        if (fn <= tol && fw <= tol) {
            *iters = it;
            return LF_TRIM_STOP_CONVERGED;
        }
        if (fn <= tol) {
            memcpy(sh->xw, sh->xw_end, sizeof(double) * (size_t)(sh->nr - 4));
            continue; /* only the wing states still move */
        }
        if (jacobian(sh, z, F, sh->td->jacobian == LF_TRIM_JAC_CENTRAL) != LF_OK) {
            snprintf(why, whylen, "a shooting integration failed in iteration %d: %.200s", it + 1,
                     sh->err.msg);
            *iters = it;
            return LF_TRIM_STOP_INTEGRATION;
        }
        /* r = F / rsc (in rhs), gradient J^T r of the merit */
        for (int i = 0; i < n; i++) {
            sh->rhs[i] = -F[i] / sh->rsc[i];
        }
        for (int j = 0; j < n; j++) {
            double g = 0.0;
            for (int i = 0; i < n; i++) {
                g -= sh->J[(size_t)i * (size_t)n + (size_t)j] * sh->rhs[i];
            }
            sh->grad[j] = g;
        }
        double rn2 = sqrt(2.0 * phi), gn = sqrt(dot(sh->grad, sh->grad, n));
        if (gn <= GRAD_REL * rn2 && fn > 1e3 * tol) {
            snprintf(why, whylen, "a local minimum of the merit: residual %.3g with |J^T r| = %.3g",
                     fn, gn);
            *iters = it;
            return LF_TRIM_STOP_LOCAL_MIN;
        }
        int accepted = 0;
        double taken = 1.0; /* fraction of the Newton step taken (line search x bound) */
        double dmax = jtj_diag_max(sh);
        if (lm_left == 0 &&
            lfi_num_linsolve(n, sh->J, sh->rhs, sh->sol, 1e-13, NULL, NULL) == LF_OK) {
            memcpy(sh->dz, sh->sol, sizeof(double) * (size_t)n);
            double sc = bound_step(sh, z, sh->dz), pl = INFINITY, nl = INFINITY;
            /* Armijo on the merit along dz: phi(lam) <= phi + c1 lam (J^T r . dz) */
            double g0 = dot(sh->grad, sh->dz, n), lam = 1.0;
            if (!(g0 < 0)) {
                g0 = -2.0 * sc * phi; /* the bounded Newton direction's own derivative */
            }
            while (lam >= LAMBDA_MIN) {
                int ok = trial(sh, z, sh->dz, lam, &pl, &nl);
                /* sufficient decrease of the merit (Armijo), or of the scaled max-norm: the
                 * second lets Newton cross the curved valleys of the periodicity residual,
                 * where a full step raises one small residual while it cuts the largest */
                if (ok &&
                    (pl <= phi + ARMIJO_C1 * lam * g0 || nl <= (1.0 - ARMIJO_C1 * lam * sc) * fn)) {
                    accepted = 1;
                    taken = lam * sc;
                    break;
                }
                double next = 0.5 * lam;
                if (ok) { /* safeguarded quadratic fit of phi(lam) */
                    double den = 2.0 * (pl - phi - g0 * lam);
                    if (den > 0) {
                        next = fmin(0.5 * lam, fmax(0.1 * lam, -g0 * lam * lam / den));
                    }
                } else {
                    next = 0.1 * lam; /* the integration failed: step well back */
                }
                lam = next;
            }
            if (!accepted) {
                lm_left = LM_ITERS; /* the Newton direction failed: Levenberg-Marquardt */
            }
        } else if (lm_left == 0) {
            lm_left = LM_ITERS; /* singular: Levenberg-Marquardt */
        }
        if (!accepted) {
            /* (J^T J + mu diag(J^T J)) d = -J^T r, mu raised until the merit falls */
            for (int tries = 0; tries < LM_TRIES && !accepted; tries++) {
                double pl, nl;
                if (lm_solve(sh, mu, dmax, sh->dz) == LF_OK) {
                    taken = bound_step(sh, z, sh->dz);
                    if (trial(sh, z, sh->dz, 1.0, &pl, &nl) && pl < phi) {
                        accepted = 1;
                        mu = fmax(mu / 10.0, 1e-10);
                        break;
                    }
                }
                mu *= 10.0;
            }
            lm_left = lm_left > 0 ? lm_left - 1 : 0;
            if (!accepted) {
                snprintf(why, whylen,
                         "a local minimum of the merit: neither Newton nor Levenberg-Marquardt "
                         "steps reduce the residual %.3g (|J^T r| = %.3g)",
                         fn, gn);
                *iters = it;
                return LF_TRIM_STOP_LOCAL_MIN;
            }
        }
        memcpy(z, sh->zt, sizeof(double) * (size_t)n);
        memcpy(sh->xw, sh->xw_end, sizeof(double) * (size_t)(sh->nr - 4));
        /* a corrector that keeps taking small fractions of the Newton step is far from
         * the orbit: give the step back to the continuation (a shorter step) */
        slow = taken < SLOW_STEP ? slow + 1 : 0;
        if (slow >= SLOW_ITERS) {
            snprintf(why, whylen,
                     "slow progress (%d steps below %.0f %% of Newton's, residual %.3g)",
                     SLOW_ITERS, 100 * SLOW_STEP, fn);
            *iters = it + 1;
            return STOP_SLOW;
        }
    }
    *iters = it;
    snprintf(why, whylen, "no convergence in %d iterations (residual %.3g, separation drift %.3g)",
             it, fn, fw);
    return LF_TRIM_STOP_BUDGET;
}

/* Separation states among the Newton unknowns (on) or by fixed point beside (off). */
static void set_mode(shoot *sh, int on)
{
    sh->nsep = on ? sh->nr - 4 : 0;
    sh->ip = 4 + sh->nsep;
    sh->n = sh->ip + sh->np;
}

/* Release the shoot's resources. */
static void shoot_free(shoot *sh)
{
    free(sh->ws);
    lfi_flight_sim_free(&sh->sim);
    lfi_flight_case_free(&sh->c);
}

/* Validate, prepare the simulator and the one workspace. */
static lf_status shoot_setup(const lf_model *m, shoot *sh, lf_error *err)
{
    memset(sh, 0, sizeof *sh);
    lf_status s =
        lfi_flight_validate(m, 0, err); /* a trim has no start: [flight] start is not used */
    if (s != LF_OK) {
        return s;
    }
    const lf_trim_def *td = &m->trim;
    if (!m->flight.aero) {
        return lf_error_set(err, LF_EINVAL,
                            "trim needs the aerodynamics on ([flight] aero = on): a ballistic "
                            "vehicle has no periodic orbit");
    }
    int flapping = m->drive.schedule != LF_DRIVE_OFF;
    int wants_f = td->unknowns == LF_TRIM_FREQ || td->unknowns == LF_TRIM_FREQ_THETA_A ||
                  td->unknowns == LF_TRIM_FREQ_TAIL;
    if (!flapping && wants_f) {
        return lf_error_set(err, LF_EINVAL,
                            "[trim] unknowns include the frequency but [drive] schedule = off "
                            "(wings held still): solve for theta_a or tail_incidence");
    }
    int wants_tail = td->unknowns == LF_TRIM_TAIL || td->unknowns == LF_TRIM_FREQ_TAIL ||
                     td->unknowns == LF_TRIM_THETA_A_TAIL;
    if (wants_tail && !(m->tail.enabled && m->tail.area_m2 > 0)) {
        return lf_error_set(err, LF_EINVAL,
                            "[trim] unknowns include the tail incidence but there is no tail "
                            "([tail] enabled = %s, area_m2 = %g m^2): solve for frequency or "
                            "theta_a",
                            m->tail.enabled ? "on" : "off", m->tail.area_m2);
    }
    s = lfi_flight_vehicle_mass(m, &sh->mass, &sh->inertia, err);
    if (s != LF_OK) {
        return s;
    }
    sh->td = td;
    s = lfi_flight_case_init(&sh->c, m, sh->mass, sh->inertia, 0.0, err);
    if (s != LF_OK) {
        lfi_flight_case_free(&sh->c);
        return s;
    }
    /* periodic orbit of the constant-frequency drive, phase 0 at t = 0, in the air */
    sh->flapping = flapping;
    if (flapping) {
        sh->c.s.drive.schedule = LF_DRIVE_CONSTANT;
    }
    sh->c.s.drive.t0_s = 0.0;
    sh->c.s.airborne_at_start = 1;
    sh->c.s.legs_out_in_air = 0;
    sh->period_fixed_s = m->flight.steady_window_s;
    s = lfi_flight_sim_init(&sh->sim, &sh->c.s, err);
    if (s != LF_OK) {
        lfi_flight_case_free(&sh->c);
        return s;
    }
    sh->nr = 4 + (sh->c.s.wing ? sh->c.s.wing->nstates : 0);
    switch (td->unknowns) {
    case LF_TRIM_FREQ: sh->np = 1, sh->pid[0] = P_FREQ; break;
    case LF_TRIM_THETA_A: sh->np = 1, sh->pid[0] = P_THETA_A; break;
    case LF_TRIM_TAIL: sh->np = 1, sh->pid[0] = P_TAIL; break;
    case LF_TRIM_FREQ_THETA_A: sh->np = 2, sh->pid[0] = P_FREQ, sh->pid[1] = P_THETA_A; break;
    case LF_TRIM_FREQ_TAIL: sh->np = 2, sh->pid[0] = P_FREQ, sh->pid[1] = P_TAIL; break;
    default: sh->np = 2, sh->pid[0] = P_THETA_A, sh->pid[1] = P_TAIL; break;
    }
    int nr = sh->nr, nw = nr - 4;
    set_mode(sh, td->separation == LF_TRIM_SEP_NEWTON);
    int n = 4 + nw + sh->np; /* the workspace holds the larger of the two modes */
    size_t nv = 13 * (size_t)n, nm = 2 * (size_t)n * (size_t)n;
    size_t ny = (size_t)sh->sim.n + 1, nmono = (size_t)nr * (size_t)nr;
    size_t navg = lfi_flight_avg_work_size(nw, sh->sim.n);
    sh->ws = calloc(nv + nm + ny + nmono + navg, sizeof(double));
    if (!sh->ws) {
        shoot_free(sh);
        return lf_error_set(err, LF_ENOMEM, "trim: out of memory");
    }
    double *w = sh->ws;
    double **vec[] = {&sh->z,   &sh->F,   &sh->zs,   &sh->zt,  &sh->Ft,  &sh->Fm, &sh->dz,
                      &sh->rhs, &sh->sol, &sh->grad, &sh->zsc, &sh->rsc, &sh->zp};
    for (size_t k = 0; k < sizeof vec / sizeof vec[0]; k++) {
        *vec[k] = w;
        w += n;
    }
    sh->J = w;
    w += (size_t)n * (size_t)n;
    sh->A = w;
    w += (size_t)n * (size_t)n;
    sh->y = w;
    w += ny;
    sh->mono = w;
    w += nmono;
    sh->avgwork = w;
    double pv[3] = {m->wing.frequency_hz, 0.0, m->tail.incidence_rad};
    apply_params(sh, pv);
    sh->f_typ = fmax(m->wing.frequency_hz, 0.5);
    /* the averaged problem on the same simulator */
    lfi_flight_avg_problem *ap = &sh->ap;
    ap->sim = &sh->sim;
    ap->td = td;
    ap->flapping = flapping;
    ap->period_fixed_s = sh->period_fixed_s;
    memcpy(ap->p0, pv, sizeof pv);
    ap->np = sh->np;
    ap->pid[0] = sh->pid[0];
    ap->pid[1] = sh->pid[1];
    ap->mass_kg = sh->mass;
    ap->g_m_s2 = sh->c.s.g_m_s2;
    ap->rho_kg_m3 = sh->c.s.rho_kg_m3;
    ap->area_m2 = sh->c.s.wing ? sh->c.s.wing->area_m2 : 0.0;
    ap->theta_a_base_rad = m->wing.theta_a_rad;
    ap->nw = nw;
    ap->work = sh->avgwork;
    return LF_OK;
}

/* The initial guesses, in the order they are tried. */
enum { G_FROM = 0, G_AVERAGED = 1, G_SETTLE = 2 };
static const char *const k_guess_name[] = {"the given trim", "the averaged model's trim",
                                           "a settled simulation"};

/* Fill x0 (nr) and the parameters pv[3] for guess kind g. 1 when usable. */
static int make_guess(shoot *sh, int g, const lf_trim_result *from, const double *avg_x0,
                      const double *avg_xw, const double *avg_p, int avg_ok, double *x0, double *pv)
{
    const lf_trim_def *td = sh->td;
    int nw = sh->nr - 4;
    double base[3] = {sh->ap.p0[0], sh->ap.p0[1], sh->ap.p0[2]};
    memcpy(pv, base, sizeof base);
    if (g == G_FROM) {
        if (!from || !from->found || from->nstates != sh->nr) {
            return 0;
        }
        memcpy(x0, from->x0, sizeof(double) * (size_t)sh->nr);
        if (sh->flapping) {
            pv[P_FREQ] = from->frequency_hz;
        }
        pv[P_THETA_A] = from->theta_a_rad - sh->ap.theta_a_base_rad;
        pv[P_TAIL] = from->tail_incidence_rad;
        return 1;
    }
    if (g == G_AVERAGED) {
        if (!avg_ok) {
            return 0;
        }
        memcpy(x0, avg_x0, 4 * sizeof(double));
        memcpy(x0 + 4, avg_xw, sizeof(double) * (size_t)nw);
        memcpy(pv, avg_p, 3 * sizeof(double));
        return 1;
    }
    /* level flight at the requested speed and a small angle of attack, settled over
     * settle_periods periods at the configured parameters */
    apply_params(sh, pv);
    double a0 = 0.05, V = td->speed_m_s, xs[LF_TRIM_MAX_STATES];
    memset(x0, 0, sizeof(double) * (size_t)sh->nr);
    x0[0] = V * cos(a0);
    x0[1] = V * sin(a0);
    x0[3] = a0 + atan2(td->climb_rate_m_s, V);
    if (sh->c.s.wing && sh->c.s.wing->nstates) {
        sh->c.s.wing->init_states(sh->c.s.wing->ctx, x0 + 4);
    }
    if (td->settle_periods > 0 &&
        period_map(sh, x0, td->settle_periods, xs, NULL, NULL, NULL, NULL) == LF_OK &&
        fabs(xs[3]) < 1.2 && hypot(xs[0], xs[1]) > 0.2 * V) {
        memcpy(x0, xs, sizeof(double) * (size_t)sh->nr); /* else start from the guess itself */
    }
    return 1;
}

/* Continuation of the targets from the guess's own cycle means to the requested
 * ones (step doubled on success, halved on failure), Newton at each step. 1 when
 * converged; else why (words) and *stop. */
static int continuation(shoot *sh, const double *x0, const double *pv, int budget, int *used,
                        int *stop, char *why, size_t whylen)
{
    const lf_trim_def *td = sh->td;
    int n = sh->n, nw = sh->nr - 4;
    double *z = sh->z, *F = sh->F, *zs = sh->zs;
    double xws[LF_TRIM_MAX_STATES], xo[LF_TRIM_MAX_STATES], U0, V0;
    apply_params(sh, pv);
    memcpy(z, x0, (size_t)sh->ip * sizeof(double));
    memcpy(sh->xw, x0 + 4, sizeof(double) * (size_t)nw);
    for (int i = 0; i < sh->np; i++) {
        z[sh->ip + i] = sh->p[sh->pid[i]];
    }
    *used = 0;
    if (period_map(sh, x0, 1, xo, &U0, &V0, NULL, NULL) != LF_OK) {
        snprintf(why, whylen, "the first shooting integration failed: %.200s", sh->err.msg);
        *stop = LF_TRIM_STOP_INTEGRATION;
        return 0;
    }
    /* Newton homotopy: r(z) - (1 - lambda) r(z0) = 0 from lambda = 0 (the guess solves
     * it) to 1; for the cycle means this moves the targets from the guess's own means */
    for (int i = 0; i < sh->ip; i++) {
        sh->F0[i] = xo[i] - x0[i];
    }
    double want_U = td->speed_m_s;
    double want_V = td->condition == LF_TRIM_LEVEL ? 0.0 : td->climb_rate_m_s;
    double lam = 0.0, dlam = 1.0, lam_prev = -1.0;
    int halvings = 0;
    /* the corrector of one continuation step converges fast from a good predictor */
    int step_cap = budget; /* the first, direct attempt may use the whole budget */
    double *zp = sh->zp;   /* the previous converged point, for the secant predictor */
    char last[512] = "";
    while (lam < 1.0) {
        double next = fmin(1.0, lam + dlam);
        sh->target_U = U0 + next * (want_U - U0);
        sh->target_V = V0 + next * (want_V - V0);
        sh->hom = 1.0 - next;
        memcpy(zs, z, sizeof(double) * (size_t)n);
        memcpy(xws, sh->xw, sizeof(double) * (size_t)nw);
        if (lam_prev >= 0.0) { /* secant predictor along the curve of converged points */
            double r = (next - lam) / (lam - lam_prev);
            for (int j = 0; j < n; j++) {
                z[j] += r * (z[j] - zp[j]);
            }
        }
        int iters = 0, left = budget - *used;
        /* the points on the way are solved loosely, the requested one to tol */
        double tol = next < 1.0 ? fmax(td->tol, STEP_TOL) : td->tol;
        int st =
            newton(sh, z, F, left < step_cap ? left : step_cap, tol, &iters, last, sizeof last);
        *used += iters;
        step_cap = STEP_ITERS;
        if (st == LF_TRIM_STOP_CONVERGED) {
            memcpy(zp, zs, sizeof(double) * (size_t)n);
            lam_prev = lam;
            lam = next;
            dlam = fmin(2.0 * dlam, 1.0 - lam);
            continue;
        }
        *stop = st == STOP_SLOW ? LF_TRIM_STOP_LOCAL_MIN : st;
        memcpy(z, zs, sizeof(double) * (size_t)n); /* back to the last converged orbit */
        memcpy(sh->xw, xws, sizeof(double) * (size_t)nw);
        dlam *= 0.5;
        if (++halvings > MAX_HALVINGS || *used >= budget) {
            if (*used >= budget && st != LF_TRIM_STOP_BUDGET) {
                *stop = LF_TRIM_STOP_BUDGET;
            }
            char wanted[96]; /* only what the condition asks for */
            if (td->condition == LF_TRIM_CLIMB) {
                snprintf(wanted, sizeof wanted, "climb %.3f m/s", want_V);
            } else if (td->condition == LF_TRIM_SPEED) {
                snprintf(wanted, sizeof wanted, "mean airspeed %.3f m/s", want_U);
            } else {
                snprintf(wanted, sizeof wanted, "mean airspeed %.3f m/s and climb %.3f m/s", want_U,
                         want_V);
            }
            snprintf(why, whylen,
                     "%.160s; the homotopy from the guess (airspeed %.2f m/s, climb %.2f m/s) "
                     "stopped at %.0f %% of the way to the requested %s",
                     last, U0, V0, 100.0 * lam, wanted);
            sh->hom = 0.0;
            return 0;
        }
    }
    *stop = LF_TRIM_STOP_CONVERGED;
    return 1;
}

lf_status lf_trim_run_from(const lf_model *m, const lf_trim_result *from, lf_trim_result *r,
                           lf_error *err)
{
    memset(r, 0, sizeof *r);
    r->avg.margin_lift = r->avg.margin_thrust = r->avg.margin_pitch = r->avg.margin_stall = NAN;
    shoot *sh =
        malloc(sizeof *sh); /* on the heap: it holds two state vectors of the maximum size */
    if (!sh) {
        return lf_error_set(err, LF_ENOMEM, "trim: out of memory");
    }
    lf_status s = shoot_setup(m, sh, err);
    if (s != LF_OK) {
        free(sh);
        return s;
    }
    const lf_trim_def *td = sh->td;
    int nw = sh->nr - 4;
    double *z = sh->z, *F = sh->F;
    /* the averaged model: margins, verdict and a guess */
    double ax0[4] = {0}, axw[LF_TRIM_MAX_STATES], ap3[3];
    memset(axw, 0, sizeof axw);
    s = lfi_flight_avg_trim(&sh->ap, &r->avg, ax0, axw, ap3);
    if (s != LF_OK) {
        snprintf(r->avg.verdict, sizeof r->avg.verdict, "averaged model: not evaluated (%.250s)",
                 sh->ap.err.msg);
        r->avg.evaluated = 0;
        r->avg.feasible = 1;
    }
    if (r->avg.evaluated && !r->avg.feasible) {
        r->stop = LF_TRIM_STOP_NO_ORBIT;
        trim_fail(r, err, "%s", r->avg.verdict);
        shoot_free(sh);
        free(sh);
        return LF_EMODEL;
    }
    int avg_ok = r->avg.evaluated && r->avg.found;
    if (avg_ok && sh->flapping) {
        sh->f_typ = fmax(ap3[P_FREQ], 0.5);
    }
    /* the guesses in order; each attempt has max_iter iterations, all together 2 max_iter */
    int order[3] = {G_FROM, td->guess == LF_TRIM_GUESS_SETTLE ? G_SETTLE : G_AVERAGED,
                    td->guess == LF_TRIM_GUESS_SETTLE ? G_AVERAGED : G_SETTLE};
    char why[512] = "";
    int total_it = 0, stop = LF_TRIM_STOP_BUDGET, ok = 0, tried = 0, used_guess = -1;
    set_scales(sh);
    /* each attempt has max_iter iterations, half of them (at least 10) while another
     * guess remains: a poor first guess must not starve a good second one */
    for (int k = 0; k < 3 && !ok && total_it < 2 * td->max_iter; k++) {
        double x0[LF_TRIM_MAX_STATES], pv[3];
        if (!make_guess(sh, order[k], from, ax0, axw, ap3, avg_ok, x0, pv)) {
            continue;
        }
        tried++;
        int later = 0;
        for (int q = k + 1; q < 3; q++) {
            later += order[q] == G_FROM       ? (from && from->found)
                     : order[q] == G_AVERAGED ? avg_ok
                                              : 1;
        }
        int cap = later ? (td->max_iter / 2 > 10 ? td->max_iter / 2 : 10) : td->max_iter;
        int used = 0, left = 2 * td->max_iter - total_it;
        if (cap > left) {
            cap = left;
        }
        if (cap > td->max_iter) {
            cap = td->max_iter;
        }
        ok = continuation(sh, x0, pv, cap, &used, &stop, why, sizeof why);
        total_it += used;
        used_guess = order[k];
    }
    r->iterations = total_it;
    r->stop = stop;
    if (!ok) {
        trim_fail(r, err, "%.240s (%d iterations, %d guesses; margins: lift %.2f, thrust %.2f)",
                  why, total_it, tried, r->avg.margin_lift, r->avg.margin_thrust);
        shoot_free(sh);
        free(sh);
        return LF_EMODEL;
    }
    {
        double base[3] = {sh->p[0], sh->p[1], sh->p[2]};
        for (int i = 0; i < sh->np; i++) {
            base[sh->pid[i]] = z[sh->ip + i];
        }
        apply_params(sh, base);
    }
    /* the full reduced state at the period start */
    double xf[LF_TRIM_MAX_STATES];
    memcpy(xf, z, 4 * sizeof(double));
    memcpy(xf + 4, sh->xw, sizeof(double) * (size_t)nw);
    {
        double fn;
        merit(sh, F, &fn);
        r->residual = fmax(fn, wing_drift(sh));
    }
    r->frequency_hz = sh->flapping ? sh->p[P_FREQ] : 0.0;
    r->theta_a_rad = m->wing.theta_a_rad + sh->p[P_THETA_A];
    r->tail_incidence_rad = sh->p[P_TAIL];
    r->period_s = period_of(sh);
    r->nstates = sh->nr;
    memcpy(r->x0, xf, sizeof(double) * (size_t)sh->nr);
    {
        double xo[LF_TRIM_MAX_STATES], mU, mV, mA, mP;
        if (period_map_p(sh, xf, 1, xo, &mU, &mV, &mA, &mP, NULL) != LF_OK) {
            trim_fail(r, err, "the trimmed orbit could not be integrated again: %.200s",
                      sh->err.msg);
            r->stop = LF_TRIM_STOP_INTEGRATION;
            shoot_free(sh);
            free(sh);
            return LF_EMODEL;
        }
        r->mean_speed_m_s = mU;
        r->mean_climb_m_s = mV;
        r->mean_alpha_rad = mA;
        r->mean_power_W = mP;
        r->mean_pitch_rad = z[3];
    }
    floquet(sh, xf, r);
    if (td->verify_periods > 0) {
        double xo[LF_TRIM_MAX_STATES];
        if (period_map(sh, xf, td->verify_periods, xo, NULL, NULL, NULL, &r->verify_drift) !=
            LF_OK) {
            r->verify_drift = INFINITY;
        }
    }
    r->found = 1;
    snprintf(r->reason, sizeof r->reason,
             "periodic orbit found in %d Newton iterations from %s (scaled residual %.2g): "
             "%.3f Hz, theta_a %.3f deg, tail incidence %.3f deg, mean power %.3g W; %s "
             "(largest |Floquet multiplier| %.4f)",
             total_it, used_guess >= 0 ? k_guess_name[used_guess] : "?", r->residual,
             r->frequency_hz, r->theta_a_rad * LFI_FLIGHT_RAD2DEG,
             r->tail_incidence_rad * LFI_FLIGHT_RAD2DEG, r->mean_power_W,
             r->stable ? "stable" : "unstable", r->max_abs_multiplier);
    shoot_free(sh);
    free(sh);
    return LF_OK;
}

lf_status lf_trim_run(const lf_model *m, lf_trim_result *r, lf_error *err)
{
    return lf_trim_run_from(m, NULL, r, err);
}

lf_status lfi_flight_trim_probe_jacobian(const lf_model *m, int central, double *J, size_t cap,
                                         int *n, lf_error *err)
{
    shoot *sh = malloc(sizeof *sh);
    if (!sh) {
        return lf_error_set(err, LF_ENOMEM, "trim: out of memory");
    }
    lf_status s = shoot_setup(m, sh, err);
    if (s != LF_OK) {
        free(sh);
        return s;
    }
    lf_trim_avg a;
    double ax0[4] = {0}, axw[LF_TRIM_MAX_STATES], ap3[3], x0[LF_TRIM_MAX_STATES], pv[3];
    memset(axw, 0, sizeof axw);
    s = lfi_flight_avg_trim(&sh->ap, &a, ax0, axw, ap3);
    if (s == LF_OK && !a.found) {
        s = lf_error_set(err, LF_EMODEL, "trim Jacobian probe: %s", a.verdict);
    }
    *n = sh->n;
    if (s == LF_OK && cap < (size_t)sh->n * (size_t)sh->n) {
        s = lf_error_set(err, LF_EINVAL, "trim Jacobian probe: capacity %zu below n^2 = %d", cap,
                         sh->n * sh->n);
    }
    if (s == LF_OK) {
        if (sh->flapping) {
            sh->f_typ = fmax(ap3[P_FREQ], 0.5);
        }
        set_scales(sh);
        make_guess(sh, G_AVERAGED, NULL, ax0, axw, ap3, 1, x0, pv);
        apply_params(sh, pv);
        memcpy(sh->z, x0, (size_t)sh->ip * sizeof(double));
        memcpy(sh->xw, x0 + 4, sizeof(double) * (size_t)(sh->nr - 4));
        for (int i = 0; i < sh->np; i++) {
            sh->z[sh->ip + i] = sh->p[sh->pid[i]];
        }
        sh->target_U = sh->td->speed_m_s;
        sh->target_V = sh->td->condition == LF_TRIM_LEVEL ? 0.0 : sh->td->climb_rate_m_s;
        s = residual(sh, sh->z, sh->F);
        if (s == LF_OK) {
            s = jacobian(sh, sh->z, sh->F, central);
        }
        if (s != LF_OK) {
            lf_error_set(err, s, "trim Jacobian probe: %s", sh->err.msg);
        } else {
            memcpy(J, sh->J, sizeof(double) * (size_t)sh->n * (size_t)sh->n);
        }
    }
    shoot_free(sh);
    free(sh);
    return s;
}

lf_status lf_trim_orbit(const lf_model *m, const lf_trim_result *t, int periods,
                        lf_flight_sample *smp, size_t cap, size_t *n, lf_error *err)
{
    *n = 0;
    if (!t->found || periods < 1 || periods > LF_FLIGHT_MAX_SAMPLES / 100) {
        return lf_error_set(err, LF_EINVAL,
                            "trim orbit: %s (periods = %d, allowed: a found trim and [1, %d] "
                            "periods of 100 samples)",
                            t->found ? "found" : "no trim was found", periods,
                            LF_FLIGHT_MAX_SAMPLES / 100);
    }
    lf_status s = lfi_flight_validate(m, 0, err);
    if (s != LF_OK) {
        return s;
    }
    if (!(t->period_s > 0) || !isfinite(t->period_s) || t->nstates < 4 ||
        t->nstates > LF_TRIM_MAX_STATES) {
        return lf_error_set(err, LF_EINVAL,
                            "trim orbit: the trim result has period_s = %g s and %d states "
                            "(allowed: a finite period > 0 and 4 to %d states, as lf_trim_run "
                            "gives)",
                            t->period_s, t->nstates, LF_TRIM_MAX_STATES);
    }
    double mass, inertia;
    s = lfi_flight_vehicle_mass(m, &mass, &inertia, err);
    if (s != LF_OK) {
        return s;
    }
    lfi_flight_case c;
    s = lfi_flight_case_init(&c, m, mass, inertia, 0.0, err);
    if (s != LF_OK) {
        lfi_flight_case_free(&c);
        return s;
    }
    int flapping = m->drive.schedule != LF_DRIVE_OFF;
    if (flapping) {
        c.s.drive.schedule = LF_DRIVE_CONSTANT;
        c.s.drive.f_hz = t->frequency_hz;
    }
    c.s.drive.t0_s = 0.0;
    c.s.theta_a_offset_rad = t->theta_a_rad - m->wing.theta_a_rad;
    c.s.tail_incidence_rad = t->tail_incidence_rad;
    c.s.airborne_at_start = 1;
    c.s.legs_out_in_air = 0;
    c.s.ground_z_m = -1e9; /* the orbit in free air */
    lfi_flight_sim sim;
    s = lfi_flight_sim_init(&sim, &c.s, err);
    double *y = s == LF_OK ? calloc((size_t)sim.n, sizeof(double)) : NULL;
    if (s == LF_OK && !y) {
        s = lf_error_set(err, LF_ENOMEM, "trim orbit: out of memory");
    }
    if (s == LF_OK) {
        y[LFI_FLIGHT_Z] = 0.0;
        y[LFI_FLIGHT_U] = t->x0[0];
        y[LFI_FLIGHT_W] = t->x0[1];
        y[LFI_FLIGHT_Q] = t->x0[2];
        y[LFI_FLIGHT_TH] = t->x0[3];
        for (int i = 4; i < t->nstates && LFI_FLIGHT_NBASE + i - 4 < sim.n; i++) {
            y[LFI_FLIGHT_NBASE + i - 4] = t->x0[i];
        }
        lfi_flight_run_opts ro = {0};
        ro.t0_s = 0.0;
        ro.t_end_s = periods * t->period_s;
        ro.sample_dt_s = t->period_s / 100.0;
        ro.samples = smp;
        ro.samples_cap = cap;
        ro.start_mode = LFI_FLIGHT_MODE_AIR;
        lf_flight_result fr;
        s = lfi_flight_sim_run(&sim, y, &ro, &fr, err);
        *n = fr.nsamples;
    }
    free(y);
    lfi_flight_sim_free(&sim);
    lfi_flight_case_free(&c);
    return s;
}

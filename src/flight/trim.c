/* SPDX-License-Identifier: MIT */
/* Periodic trim by single shooting over one flap period (spec aero-mst 5.3):
 * the reduced state x = (u, w, q, pitch, wing separation states) and one or
 * two parameters (frequency, theta_a, tail incidence) solve
 *   phi_T(x0; p) - x0 = 0  plus the requested cycle means (climb rate, airspeed)
 * by Newton's method with a finite-difference Jacobian and a backtracking
 * line search (LU, src/numeric/linalg.h). The monodromy matrix dphi_T/dx0 by
 * central differences gives the Floquet multipliers (nonsymmetric eigensolver);
 * the orbit is stable when all |mu| < 1. x and z are excluded: x is cyclic
 * and z neutral at constant density (each would add a multiplier 1). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "flight/fl_case.h"
#include "numeric/linalg.h"
#include "ode/ode.h"

_Static_assert(LF_TRIM_MAX_STATES >= 4 + LF_WING_MAX_STRIPS, "trim state capacity");

enum { P_FREQ = 0, P_THETA_A = 1, P_TAIL = 2 };

typedef struct shoot {
    lfi_flight_case c;
    lfi_flight_sim sim;
    const lf_trim_def *td;
    int nr;      /* reduced states */
    int np;      /* unknown parameters */
    int pid[2];  /* which */
    double p[3]; /* all three parameter values (frequency, theta_a offset, tail incidence) */
    int flapping;
    double period_fixed_s;             /* period when the wings do not flap */
    double *y;                         /* full state scratch */
    double target_U, target_V;         /* the conditions being solved (continuation) */
    double xw[LF_TRIM_MAX_STATES];     /* wing separation states at the period start */
    double xw_end[LF_TRIM_MAX_STATES]; /* ... at its end, from the last residual */
    lf_error err;
    long nint; /* integrations done */
    /* Newton workspace */
    int n;
    double *zt, *Ft, *dz;
    double *J, *rhs, *sol; /* n x n row-major, n, n */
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

/* Integrate nper periods from the reduced state xr at the current parameters.
 * xout (nr) receives the state after nper periods; means over the last period;
 * drift (may be NULL) the largest |x_k - xr| at the period ends. */
static lf_status period_map(shoot *sh, const double *xr, int nper, double *xout, double *mU,
                            double *mV, double *mA, double *drift)
{
    lfi_flight_sim *sim = &sh->sim;
    int n = sim->n, nw = sh->nr - 4;
    double *y = sh->y;
    memset(y, 0, sizeof(double) * (size_t)n);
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
    lfi_ode *ode = lfi_ode_create(n, lfi_flight_sim_rhs, sim, &oo, 0.0, y, &sh->err);
    if (!ode) {
        return sh->err.code ? sh->err.code : LF_ESOLVER;
    }
    sh->nint++;
    lf_status s = LF_OK;
    double prev[LFI_FLIGHT_NBASE];
    double dmax = 0.0;
    for (int k = 1; k <= nper && s == LF_OK; k++) {
        memcpy(prev, y, sizeof prev);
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

/* Residual F(z) of the Newton unknowns z = (u, w, q, pitch, p_unknown): the
 * periodicity of the body states and the conditions. The wing's separation
 * states start from sh->xw and their end values go to sh->xw_end: they are
 * made periodic by fixed-point iteration beside Newton: the iteration
 * contracts by their own Floquet multipliers (about e^(-T/tau1), small while
 * the flow stays attached, ~0.3 per period in deep separation). */
static lf_status residual(shoot *sh, const double *z, double *F)
{
    double pv[3] = {sh->p[0], sh->p[1], sh->p[2]};
    for (int i = 0; i < sh->np; i++) {
        pv[sh->pid[i]] = z[4 + i];
    }
    if (sh->flapping && !(pv[P_FREQ] > 0.05)) {
        return lf_error_set(&sh->err, LF_EMODEL, "the frequency left the physical range (%.4g Hz)",
                            pv[P_FREQ]);
    }
    apply_params(sh, pv);
    double xr[LF_TRIM_MAX_STATES], xout[LF_TRIM_MAX_STATES], mU, mV;
    memcpy(xr, z, 4 * sizeof(double));
    memcpy(xr + 4, sh->xw, sizeof(double) * (size_t)(sh->nr - 4));
    lf_status s = period_map(sh, xr, 1, xout, &mU, &mV, NULL, NULL);
    if (s != LF_OK) {
        return s;
    }
    for (int i = 0; i < 4; i++) {
        F[i] = xout[i] - z[i];
    }
    memcpy(sh->xw_end, xout + 4, sizeof(double) * (size_t)(sh->nr - 4));
    int k = 4;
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

static double norm_inf(const double *v, int n)
{
    double m = 0.0;
    for (int i = 0; i < n; i++) {
        m = fmax(m, fabs(v[i]));
    }
    return m;
}

static double typ_scale(const shoot *sh, int j)
{
    return j < 2 ? fmax(1.0, sh->td->speed_m_s) : 1.0;
}

static void floquet(shoot *sh, const double *x0, lf_trim_result *r)
{
    int n = sh->nr;
    double *M = malloc(sizeof(double) * (size_t)n * (size_t)n);
    double xp[LF_TRIM_MAX_STATES], fp[LF_TRIM_MAX_STATES], fm[LF_TRIM_MAX_STATES];
    int ok = M != NULL;
    for (int j = 0; ok && j < n; j++) {
        double h = 1e-5 * fmax(fabs(x0[j]), typ_scale(sh, j));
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
    free(M);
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

/* Largest allowed change of unknown j in one Newton step (a trust region). */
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
    switch (sh->pid[j - 4]) {
    case P_FREQ: return 0.25 * fabs(z[j]);
    default: return 3.0 / LFI_FLIGHT_RAD2DEG; /* angles */
    }
}

/* Newton on z for the current targets, the wing states by fixed point beside
 * it. Returns LF_OK converged, LF_EMODEL with @p why on failure. */
static lf_status newton(shoot *sh, double *z, double *F, int max_iter, int *iters, char *why,
                        size_t whylen)
{
    const lf_trim_def *td = sh->td;
    int n = sh->n;
    double fn = INFINITY, fw = INFINITY;
    int it;
    for (it = 0; it < max_iter; it++) {
        if (residual(sh, z, F) != LF_OK) {
            snprintf(why, whylen, "a shooting integration failed in iteration %d: %.200s", it + 1,
                     sh->err.msg);
            *iters = it;
            return LF_EMODEL;
        }
        fn = norm_inf(F, n);
        fw = wing_drift(sh);
        if (fn <= td->tol && fw <= td->tol) {
            break;
        }
        if (fn <= td->tol) {
            memcpy(sh->xw, sh->xw_end, sizeof(double) * (size_t)(sh->nr - 4));
            continue; /* only the wing states still move */
        }
        for (int j = 0; j < n; j++) {
            memcpy(sh->zt, z, sizeof(double) * (size_t)n);
            double h = td->fd_step * fmax(fabs(z[j]), typ_scale(sh, j));
            sh->zt[j] += h;
            if (residual(sh, sh->zt, sh->Ft) != LF_OK) {
                snprintf(why, whylen, "a shooting integration failed in iteration %d: %.200s",
                         it + 1, sh->err.msg);
                *iters = it;
                return LF_EMODEL;
            }
            for (int i = 0; i < n; i++) {
                sh->J[(size_t)i * (size_t)n + (size_t)j] = (sh->Ft[i] - F[i]) / h;
            }
        }
        for (int i = 0; i < n; i++) {
            sh->rhs[i] = -F[i];
        }
        /* singular when a pivot of U is below 1e-13 of the largest (checked
         * before the solve, linalg.h) */
        if (lfi_num_linsolve(n, sh->J, sh->rhs, sh->sol, 1e-13, NULL, NULL) != LF_OK) {
            snprintf(why, whylen,
                     "the shooting Jacobian is singular in iteration %d: the unknowns do not "
                     "control the conditions (residual %.3g)",
                     it + 1, fn);
            *iters = it;
            return LF_EMODEL;
        }
        /* trust region: scale the step so that no unknown moves too far */
        double scale = 1.0;
        for (int j = 0; j < n; j++) {
            double dj = fabs(sh->sol[j]), lim = step_limit(sh, z, j);
            if (dj > lim) {
                scale = fmin(scale, lim / dj);
            }
        }
        for (int j = 0; j < n; j++) {
            sh->dz[j] = scale * sh->sol[j];
        }
        /* backtracking line search on the max-norm (wing states held) */
        double lam = 1.0, fnew = INFINITY;
        for (int ls = 0; ls < 10; ls++) {
            for (int i = 0; i < n; i++) {
                sh->zt[i] = z[i] + lam * sh->dz[i];
            }
            if (residual(sh, sh->zt, sh->Ft) == LF_OK) {
                fnew = norm_inf(sh->Ft, n);
                if (fnew < fn) {
                    break;
                }
            }
            lam *= 0.5;
        }
        if (!(fnew < fn)) {
            snprintf(why, whylen,
                     "Newton stalled in iteration %d: no step along the Newton direction "
                     "reduces the residual %.3g (no periodic orbit near the guess, the orbit is "
                     "not smooth in the unknowns, or the tolerance is below the integration "
                     "noise)",
                     it + 1, fn);
            *iters = it;
            return LF_EMODEL;
        }
        memcpy(z, sh->zt, sizeof(double) * (size_t)n);
        memcpy(sh->xw, sh->xw_end, sizeof(double) * (size_t)(sh->nr - 4));
    }
    *iters = it;
    if (fn > td->tol || fw > td->tol) {
        snprintf(why, whylen,
                 "Newton did not converge in %d iterations: residual %.3g, separation-state "
                 "drift %.3g (tolerance %.3g)",
                 it, fn, fw, td->tol);
        return LF_EMODEL;
    }
    return LF_OK;
}

lf_status lf_trim_run(const lf_model *m, lf_trim_result *r, lf_error *err)
{
    memset(r, 0, sizeof *r);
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
    double mass, inertia;
    s = lfi_flight_vehicle_mass(m, &mass, &inertia, err);
    if (s != LF_OK) {
        return s;
    }
    shoot sh;
    memset(&sh, 0, sizeof sh);
    sh.td = td;
    s = lfi_flight_case_init(&sh.c, m, mass, inertia, 0.0, err);
    if (s != LF_OK) {
        lfi_flight_case_free(&sh.c);
        return s;
    }
    /* periodic orbit of the constant-frequency drive, phase 0 at t = 0, in the air */
    sh.flapping = flapping;
    if (flapping) {
        sh.c.s.drive.schedule = LF_DRIVE_CONSTANT;
    }
    sh.c.s.drive.t0_s = 0.0;
    sh.c.s.airborne_at_start = 1;
    sh.c.s.legs_out_in_air = 0;
    sh.period_fixed_s = m->flight.steady_window_s;
    s = lfi_flight_sim_init(&sh.sim, &sh.c.s, err);
    if (s != LF_OK) {
        lfi_flight_case_free(&sh.c);
        return s;
    }
    sh.nr = 4 + (sh.c.s.wing ? sh.c.s.wing->nstates : 0);
    switch (td->unknowns) {
    case LF_TRIM_FREQ: sh.np = 1, sh.pid[0] = P_FREQ; break;
    case LF_TRIM_THETA_A: sh.np = 1, sh.pid[0] = P_THETA_A; break;
    case LF_TRIM_TAIL: sh.np = 1, sh.pid[0] = P_TAIL; break;
    case LF_TRIM_FREQ_THETA_A: sh.np = 2, sh.pid[0] = P_FREQ, sh.pid[1] = P_THETA_A; break;
    case LF_TRIM_FREQ_TAIL: sh.np = 2, sh.pid[0] = P_FREQ, sh.pid[1] = P_TAIL; break;
    default: sh.np = 2, sh.pid[0] = P_THETA_A, sh.pid[1] = P_TAIL; break;
    }
    int n = sh.n = 4 + sh.np;
    int nw = sh.nr - 4;
    double *z = calloc((size_t)n, sizeof(double)), *F = calloc((size_t)n, sizeof(double));
    double *zs = calloc((size_t)n, sizeof(double));
    sh.y = calloc((size_t)sh.sim.n, sizeof(double));
    sh.zt = calloc((size_t)n, sizeof(double));
    sh.Ft = calloc((size_t)n, sizeof(double));
    sh.dz = calloc((size_t)n, sizeof(double));
    sh.J = calloc((size_t)n * (size_t)n, sizeof(double));
    sh.rhs = calloc((size_t)n, sizeof(double));
    sh.sol = calloc((size_t)n, sizeof(double));
    char why[LF_FLIGHT_REASON_SIZE] = "";
    if (!sh.y || !z || !F || !zs || !sh.zt || !sh.Ft || !sh.dz || !sh.J || !sh.rhs || !sh.sol) {
        s = lf_error_set(err, LF_ENOMEM, "trim: out of memory");
        goto done;
    }
    double pv[3] = {m->wing.frequency_hz, 0.0, m->tail.incidence_rad};
    apply_params(&sh, pv);
    /* initial guess: level flight at the requested speed and a small angle of
     * attack, settled over settle_periods periods at the configured parameters */
    double a0 = 0.05, V = td->speed_m_s;
    double x0[LF_TRIM_MAX_STATES], xs[LF_TRIM_MAX_STATES];
    memset(x0, 0, sizeof x0);
    x0[0] = V * cos(a0);
    x0[1] = V * sin(a0);
    x0[3] = a0 + atan2(td->climb_rate_m_s, V);
    if (sh.c.s.wing && sh.c.s.wing->nstates) {
        sh.c.s.wing->init_states(sh.c.s.wing->ctx, x0 + 4);
    }
    if (td->settle_periods > 0 &&
        period_map(&sh, x0, td->settle_periods, xs, NULL, NULL, NULL, NULL) == LF_OK &&
        fabs(xs[3]) < 1.2 && hypot(xs[0], xs[1]) > 0.2 * V) {
        memcpy(x0, xs, sizeof(double) * (size_t)sh.nr); /* else start from the guess itself */
    }
    memcpy(z, x0, 4 * sizeof(double));
    memcpy(sh.xw, x0 + 4, sizeof(double) * (size_t)nw);
    for (int i = 0; i < sh.np; i++) {
        z[4 + i] = sh.p[sh.pid[i]];
    }
    /* the guess's own cycle means start a continuation towards the requested ones */
    double U0, V0;
    double xws[LF_TRIM_MAX_STATES];
    {
        double xo[LF_TRIM_MAX_STATES];
        if (period_map(&sh, x0, 1, xo, &U0, &V0, NULL, NULL) != LF_OK) {
            trim_fail(r, err, "the first shooting integration failed: %.200s", sh.err.msg);
            s = LF_EMODEL;
            goto done;
        }
    }
    double want_U = td->speed_m_s;
    double want_V = td->condition == LF_TRIM_LEVEL ? 0.0 : td->climb_rate_m_s;
    double lam = 0.0, dlam = 1.0;
    int total_it = 0, halvings = 0;
    while (lam < 1.0) {
        double next = fmin(1.0, lam + dlam);
        sh.target_U = U0 + next * (want_U - U0);
        sh.target_V = V0 + next * (want_V - V0);
        memcpy(zs, z, sizeof(double) * (size_t)n);
        memcpy(xws, sh.xw, sizeof(double) * (size_t)nw);
        int iters = 0;
        s = newton(&sh, z, F, td->max_iter - total_it, &iters, why, sizeof why);
        total_it += iters;
        if (s == LF_OK) {
            lam = next;
            dlam = fmin(2.0 * dlam, 1.0 - lam);
            continue;
        }
        memcpy(z, zs, sizeof(double) * (size_t)n); /* back to the last converged orbit */
        memcpy(sh.xw, xws, sizeof(double) * (size_t)nw);
        dlam *= 0.5;
        if (++halvings > 5 || total_it >= td->max_iter) {
            char wanted[96]; /* only what the condition asks for */
            if (td->condition == LF_TRIM_CLIMB) {
                snprintf(wanted, sizeof wanted, "climb %.3f m/s", want_V);
            } else if (td->condition == LF_TRIM_SPEED) {
                snprintf(wanted, sizeof wanted, "mean airspeed %.3f m/s", want_U);
            } else {
                snprintf(wanted, sizeof wanted, "mean airspeed %.3f m/s and climb %.3f m/s", want_U,
                         want_V);
            }
            trim_fail(r, err,
                      "%s; continuation from the guess (mean airspeed %.3f m/s, climb %.3f m/s) "
                      "stopped at %.0f %% of the way to the requested %s",
                      why, U0, V0, 100.0 * lam, wanted);
            r->iterations = total_it;
            s = LF_EMODEL;
            goto done;
        }
    }
    r->iterations = total_it;
    {
        double base[3] = {sh.p[0], sh.p[1], sh.p[2]};
        for (int i = 0; i < sh.np; i++) {
            base[sh.pid[i]] = z[4 + i];
        }
        apply_params(&sh, base);
    }
    /* the full reduced state at the period start */
    double xf[LF_TRIM_MAX_STATES];
    memcpy(xf, z, 4 * sizeof(double));
    memcpy(xf + 4, sh.xw, sizeof(double) * (size_t)nw);
    r->residual = fmax(norm_inf(F, 4), wing_drift(&sh));
    r->frequency_hz = sh.flapping ? sh.p[P_FREQ] : 0.0;
    r->theta_a_rad = m->wing.theta_a_rad + sh.p[P_THETA_A];
    r->tail_incidence_rad = sh.p[P_TAIL];
    r->period_s = period_of(&sh);
    r->nstates = sh.nr;
    memcpy(r->x0, xf, sizeof(double) * (size_t)sh.nr);
    {
        double xo[LF_TRIM_MAX_STATES], mU, mV, mA;
        if (period_map(&sh, xf, 1, xo, &mU, &mV, &mA, NULL) != LF_OK) {
            trim_fail(r, err, "the trimmed orbit could not be integrated again: %.200s",
                      sh.err.msg);
            s = LF_EMODEL;
            goto done;
        }
        r->mean_speed_m_s = mU;
        r->mean_climb_m_s = mV;
        r->mean_alpha_rad = mA;
        r->mean_pitch_rad = z[3];
    }
    floquet(&sh, xf, r);
    if (td->verify_periods > 0) {
        double xo[LF_TRIM_MAX_STATES];
        if (period_map(&sh, xf, td->verify_periods, xo, NULL, NULL, NULL, &r->verify_drift) !=
            LF_OK) {
            r->verify_drift = INFINITY;
        }
    }
    r->found = 1;
    snprintf(r->reason, sizeof r->reason,
             "periodic orbit found in %d Newton iterations (periodicity residual %.2g): %.3f Hz, "
             "theta_a %.3f deg, tail incidence %.3f deg; %s (largest |Floquet multiplier| %.4f)",
             total_it, r->residual, r->frequency_hz, r->theta_a_rad * LFI_FLIGHT_RAD2DEG,
             r->tail_incidence_rad * LFI_FLIGHT_RAD2DEG, r->stable ? "stable" : "unstable",
             r->max_abs_multiplier);
    s = LF_OK;
done:
    free(sh.sol);
    free(sh.rhs);
    free(sh.J);
    free(sh.dz);
    free(sh.Ft);
    free(sh.zt);
    free(sh.y);
    free(z);
    free(F);
    free(zs);
    lfi_flight_sim_free(&sh.sim);
    lfi_flight_case_free(&sh.c);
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

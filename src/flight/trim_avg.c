/* SPDX-License-Identifier: MIT */
/* The cycle-averaged quasi-steady model of the trim (spec trim-control-optim
 * 1.3, 1.4): the body state is frozen at (u, w, q = 0, pitch), the wing's
 * separation states are integrated over flap cycles until periodic, and the
 * simulator's own accelerations (loads, gravity, the pitch acceleration with
 * the added-mass inertia solved consistently) are averaged over the last cycle.
 * A trim of the averaged equations (mean u', w', q' = 0) by Newton with central
 * differences gives the shooting's initial guess; a scan of the angle of attack
 * gives the largest mean lift coefficient and the margins (lift, thrust, pitch
 * trim, stall) that say when no periodic orbit can exist. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "flight/trim_internal.h"
#include "numeric/linalg.h"
#include "ode/ode.h"

#define AVG_TOL 1e-7      /* scaled residual of the averaged trim */
#define AVG_MAX_ITER 20   /* its Newton iterations */
#define AVG_FD 1e-4       /* relative central-difference step */
#define AVG_RTOL 1e-8     /* integrator tolerance of the averaged model (a guess, margins) */
#define AVG_PERIODIC 1e-6 /* separation states periodic to this (above the integration noise) */
#define AVG_QDOT_SCALE 98.0665 /* rad/s^2: g over a 0.1 m lever, the pitch residual's scale */
#define AVG_NSCAN 16           /* angles of attack of the scan: -4 deg in steps of 3 deg */
#define AVG_NTAIL 9            /* tail incidences of the pitch-trim scan over +-travel */
#define AVG_CYCLES 8           /* cycles at most per evaluation */

size_t lfi_flight_avg_work_size(int nw, int n)
{
    return (size_t)(n + 3 * nw + 4);
}

/* Work layout: yfull (n), y (nw + 4), then two separation-state scratch vectors (nw each). */
typedef struct avg_ctx {
    lfi_flight_avg_problem *ap;
    double *yfull;
} avg_ctx;

static int avg_rhs(double t, const double *y, double *ydot, void *user)
{
    avg_ctx *c = user;
    lfi_flight_sim *sim = c->ap->sim;
    int nw = c->ap->nw;
    memcpy(c->yfull + LFI_FLIGHT_NBASE, y, sizeof(double) * (size_t)nw);
    lfi_flight_loads L;
    if (lfi_flight_sim_loads(sim, t, c->yfull, &L, nw ? ydot : NULL)) {
        return -1;
    }
    ydot[nw + 0] = L.fx_N;
    ydot[nw + 1] = L.fz_N;
    ydot[nw + 2] = L.qdot_rad_s2;
    ydot[nw + 3] = L.wing.power_W;
    return 0;
}

static void set_params(lfi_flight_avg_problem *ap, const double *p)
{
    ap->sim->s.drive.f_hz = p[LFI_FLIGHT_TP_FREQ];
    ap->sim->s.theta_a_offset_rad = p[LFI_FLIGHT_TP_THETA_A];
    ap->sim->s.tail_incidence_rad = p[LFI_FLIGHT_TP_TAIL];
}

lf_status lfi_flight_avg_eval(lfi_flight_avg_problem *ap, double V, double alpha, double gamma,
                              const double *p, double *xw, int min_cycles, int max_cycles,
                              lfi_flight_avg_out *o)
{
    lfi_flight_sim *sim = ap->sim;
    int nw = ap->nw, n = sim->n;
    memset(o, 0, sizeof *o);
    if (ap->flapping && !(p[LFI_FLIGHT_TP_FREQ] > 0.05)) {
        return lf_error_set(&ap->err, LF_EMODEL,
                            "the averaged model's frequency left the physical range (%.4g Hz)",
                            p[LFI_FLIGHT_TP_FREQ]);
    }
    set_params(ap, p);
    double *yfull = ap->work, *y = yfull + n;
    memset(yfull, 0, sizeof(double) * (size_t)n);
    double u = V * cos(alpha), w = V * sin(alpha), th = gamma + alpha;
    yfull[LFI_FLIGHT_Z] = 1000.0;
    yfull[LFI_FLIGHT_U] = u;
    yfull[LFI_FLIGHT_W] = w;
    yfull[LFI_FLIGHT_TH] = th;
    memcpy(y, xw, sizeof(double) * (size_t)nw);
    memset(y + nw, 0, 4 * sizeof(double));
    sim->mode = LFI_FLIGHT_MODE_AIR;
    sim->rhs_failed = 0;
    double T = ap->flapping ? 1.0 / p[LFI_FLIGHT_TP_FREQ] : ap->period_fixed_s;
    lfi_ode_opts oo;
    lfi_ode_opts_default(&oo);
    oo.rtol = fmax(ap->td->rtol, AVG_RTOL);
    oo.atol = oo.rtol * 1e-2;
    oo.max_step = T / 20.0;
    oo.max_steps = 500000;
    avg_ctx c = {ap, yfull};
    lfi_ode *ode = lfi_ode_create(nw + 4, avg_rhs, &c, &oo, 0.0, y, &ap->err);
    if (!ode) {
        return ap->err.code ? ap->err.code : LF_ESOLVER;
    }
    double prev[4], xprev[LF_TRIM_MAX_STATES];
    lf_status s = LF_OK;
    int k;
    for (k = 1; k <= max_cycles; k++) {
        memcpy(prev, y + nw, sizeof prev);
        memcpy(xprev, y, sizeof(double) * (size_t)nw);
        double tk = k * T, t;
        lfi_ode_set_stop_time(ode, tk, NULL);
        ap->nperiods++;
        s = lfi_ode_advance(ode, tk, &t, y, NULL, NULL, &ap->err);
        if (s != LF_OK) {
            if (sim->rhs_failed) {
                lf_error_set(&ap->err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                             "averaged model at V = %.4g m/s, alpha = %.4g deg: %s", V,
                             alpha * LFI_FLIGHT_RAD2DEG, sim->rhs_err.msg);
            }
            break;
        }
        double d = 0.0;
        for (int i = 0; i < nw; i++) {
            d = fmax(d, fabs(y[i] - xprev[i]));
        }
        o->xw_change = d;
        if (k >= min_cycles && d <= AVG_PERIODIC) {
            break;
        }
    }
    lfi_ode_free(ode);
    if (s != LF_OK) {
        return s;
    }
    o->cycles = k > max_cycles ? max_cycles : k;
    double m = ap->mass_kg, g = ap->g_m_s2;
    o->fx_N = (y[nw + 0] - prev[0]) / T;
    o->fz_N = (y[nw + 1] - prev[1]) / T;
    o->qdot = (y[nw + 2] - prev[2]) / T;
    o->power_W = (y[nw + 3] - prev[3]) / T;
    o->udot = o->fx_N / m - g * sin(th);
    o->wdot = o->fz_N / m + g * cos(th);
    o->lift_N = o->fx_N * sin(alpha) - o->fz_N * cos(alpha);
    o->thrust_N = o->fx_N * cos(alpha) + o->fz_N * sin(alpha);
    memcpy(xw, y, sizeof(double) * (size_t)nw);
    if (!isfinite(o->udot) || !isfinite(o->wdot) || !isfinite(o->qdot)) {
        return lf_error_set(&ap->err, LF_ESOLVER,
                            "the averaged model's loads are not finite at V = %.4g m/s, alpha = "
                            "%.4g deg",
                            V, alpha * LFI_FLIGHT_RAD2DEG);
    }
    return LF_OK;
}

/* ---- the averaged trim -------------------------------------------------------- */

/* Unknowns v[3] of the averaged trim into (V, alpha, gamma, p): level and
 * speed_climb (alpha, p1, p2); climb (alpha, V, p1); speed (alpha, gamma, p1). */
static void unpack(const lfi_flight_avg_problem *ap, const double *v, double *V, double *alpha,
                   double *gamma, double *p)
{
    const lf_trim_def *td = ap->td;
    double climb = td->condition == LF_TRIM_LEVEL ? 0.0 : td->climb_rate_m_s;
    memcpy(p, ap->p0, 3 * sizeof(double));
    *alpha = v[0];
    *V = td->speed_m_s;
    switch (td->condition) {
    case LF_TRIM_CLIMB:
        *V = v[1];
        p[ap->pid[0]] = v[2];
        break;
    case LF_TRIM_SPEED:
        *gamma = v[1];
        p[ap->pid[0]] = v[2];
        return;
    default:
        p[ap->pid[0]] = v[1];
        p[ap->pid[1]] = v[2];
        break;
    }
    double sg = climb / fmax(*V, 1e-6);
    *gamma = asin(fmax(-1.0, fmin(1.0, sg)));
}

static void pack(const lfi_flight_avg_problem *ap, double V, double alpha, double gamma,
                 const double *p, double *v)
{
    v[0] = alpha;
    switch (ap->td->condition) {
    case LF_TRIM_CLIMB:
        v[1] = V;
        v[2] = p[ap->pid[0]];
        break;
    case LF_TRIM_SPEED:
        v[1] = gamma;
        v[2] = p[ap->pid[0]];
        break;
    default:
        v[1] = p[ap->pid[0]];
        v[2] = p[ap->pid[1]];
        break;
    }
}

/* Typical size of unknown j (scaling). */
static double vtyp(const lfi_flight_avg_problem *ap, int j)
{
    if (j == 0) {
        return 0.05;
    }
    int cond = ap->td->condition;
    if (j == 1 && cond == LF_TRIM_CLIMB) {
        return fmax(ap->td->speed_m_s, 1.0);
    }
    if (j == 1 && cond == LF_TRIM_SPEED) {
        return 0.05;
    }
    int pid = (cond == LF_TRIM_CLIMB || cond == LF_TRIM_SPEED) ? ap->pid[0] : ap->pid[j - 1];
    return pid == LFI_FLIGHT_TP_FREQ ? fmax(ap->p0[LFI_FLIGHT_TP_FREQ], 0.5) : 0.05;
}

/* Largest change of unknown j in one step. */
static double vlim(const lfi_flight_avg_problem *ap, const double *v, int j)
{
    if (j == 0) {
        return 0.1;
    }
    int cond = ap->td->condition;
    if (j == 1 && cond == LF_TRIM_CLIMB) {
        return 0.2 * fabs(v[1]);
    }
    if (j == 1 && cond == LF_TRIM_SPEED) {
        return 0.1;
    }
    int pid = (cond == LF_TRIM_CLIMB || cond == LF_TRIM_SPEED) ? ap->pid[0] : ap->pid[j - 1];
    return pid == LFI_FLIGHT_TP_FREQ ? 0.25 * fabs(v[j]) : 0.1;
}

/* Scaled residual of the averaged equations at v; xw in/out (periodic states). */
static lf_status avg_residual(lfi_flight_avg_problem *ap, const double *v, double *xw, int min_c,
                              int max_c, double *r, lfi_flight_avg_out *o)
{
    double V, al, ga, p[3];
    unpack(ap, v, &V, &al, &ga, p);
    if (!(V > 0.1)) {
        return lf_error_set(&ap->err, LF_EMODEL, "the averaged model's speed left the range (%.4g)",
                            V);
    }
    lf_status s = lfi_flight_avg_eval(ap, V, al, ga, p, xw, min_c, max_c, o);
    if (s != LF_OK) {
        return s;
    }
    r[0] = o->udot / ap->g_m_s2;
    r[1] = o->wdot / ap->g_m_s2;
    r[2] = o->qdot / AVG_QDOT_SCALE;
    return LF_OK;
}

static double nrm2sq(const double *r, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) {
        s += r[i] * r[i];
    }
    return s;
}

/* Newton with central differences and an Armijo line search on 1/2 |r|^2.
 * v in/out; xw in/out. 1 when converged. */
static int avg_newton(lfi_flight_avg_problem *ap, double *v, double *xw, lfi_flight_avg_out *o,
                      int *iters)
{
    int nw = ap->nw;
    double *xb = ap->work + ap->sim->n + nw + 4, *xt = xb + nw;
    double r[3], rt[3], J[9], rhs[3], dv[3], vt[3];
    *iters = 0;
    if (avg_residual(ap, v, xw, 2, AVG_CYCLES, r, o) != LF_OK) {
        return 0;
    }
    for (int it = 0; it < AVG_MAX_ITER; it++) {
        *iters = it;
        double rn = fmax(fabs(r[0]), fmax(fabs(r[1]), fabs(r[2])));
        if (rn <= AVG_TOL) {
            return 1;
        }
        memcpy(xb, xw, sizeof(double) * (size_t)nw);
        for (int j = 0; j < 3; j++) {
            double h = AVG_FD * fmax(fabs(v[j]), vtyp(ap, j)), rp[3], rm[3];
            lfi_flight_avg_out ot;
            memcpy(vt, v, sizeof vt);
            vt[j] = v[j] + h;
            memcpy(xt, xb, sizeof(double) * (size_t)nw);
            if (avg_residual(ap, vt, xt, 2, 2, rp, &ot) != LF_OK) {
                return 0;
            }
            vt[j] = v[j] - h;
            memcpy(xt, xb, sizeof(double) * (size_t)nw);
            if (avg_residual(ap, vt, xt, 2, 2, rm, &ot) != LF_OK) {
                return 0;
            }
            for (int i = 0; i < 3; i++) {
                J[i * 3 + j] = (rp[i] - rm[i]) / (2 * h);
            }
        }
        for (int i = 0; i < 3; i++) {
            rhs[i] = -r[i];
        }
        if (lfi_num_linsolve(3, J, rhs, dv, 1e-13, NULL, NULL) != LF_OK) {
            return 0;
        }
        double sc = 1.0;
        for (int j = 0; j < 3; j++) {
            double lim = vlim(ap, v, j);
            if (fabs(dv[j]) > lim) {
                sc = fmin(sc, lim / fabs(dv[j]));
            }
        }
        double phi = 0.5 * nrm2sq(r, 3), lam = 1.0;
        int ok = 0;
        while (lam >= 1e-3) {
            for (int j = 0; j < 3; j++) {
                vt[j] = v[j] + lam * sc * dv[j];
            }
            memcpy(xt, xb, sizeof(double) * (size_t)nw);
            lfi_flight_avg_out ot;
            if (avg_residual(ap, vt, xt, 2, AVG_CYCLES, rt, &ot) == LF_OK) {
                double pn = 0.5 * nrm2sq(rt, 3);
                if (pn <= (1.0 - 2e-4 * lam * sc) * phi) {
                    memcpy(v, vt, sizeof vt);
                    memcpy(r, rt, sizeof rt);
                    memcpy(xw, xt, sizeof(double) * (size_t)nw);
                    *o = ot;
                    ok = 1;
                    break;
                }
            }
            lam *= 0.4;
        }
        if (!ok) {
            return 0;
        }
    }
    *iters = AVG_MAX_ITER;
    return fmax(fabs(r[0]), fmax(fabs(r[1]), fabs(r[2]))) <= AVG_TOL;
}

static int has_unknown(const lfi_flight_avg_problem *ap, int pid)
{
    for (int i = 0; i < ap->np; i++) {
        if (ap->pid[i] == pid) {
            return 1;
        }
    }
    return 0;
}

typedef struct scan_res {
    double cl_max, alpha_max; /* largest mean C_L and its angle */
    double alpha_bal;         /* first angle where the lift balances (NAN: none) */
    int ok;
} scan_res;

/* Mean lift over angles of attack at speed V, path angle gamma, parameters p. */
static lf_status scan_alpha(lfi_flight_avg_problem *ap, double V, double gamma, const double *p,
                            double W, double *xw, scan_res *sr)
{
    double q = 0.5 * ap->rho_kg_m3 * V * V * ap->area_m2;
    double al[AVG_NSCAN], cl[AVG_NSCAN];
    sr->ok = 0;
    sr->alpha_bal = NAN;
    for (int k = 0; k < AVG_NSCAN; k++) {
        al[k] = (-4.0 + 3.0 * k) / LFI_FLIGHT_RAD2DEG;
        lfi_flight_avg_out o;
        lf_status s = lfi_flight_avg_eval(ap, V, al[k], gamma, p, xw, 2, AVG_CYCLES, &o);
        if (s != LF_OK) {
            return s;
        }
        cl[k] = o.lift_N / q;
    }
    int kmax = 0;
    for (int k = 1; k < AVG_NSCAN; k++) {
        if (cl[k] > cl[kmax]) {
            kmax = k;
        }
    }
    sr->cl_max = cl[kmax];
    sr->alpha_max = al[kmax];
    if (kmax > 0 && kmax < AVG_NSCAN - 1) { /* parabola through the three points */
        double a = cl[kmax - 1], b = cl[kmax], c = cl[kmax + 1], d = a - 2 * b + c;
        if (d < 0) {
            double x = 0.5 * (a - c) / d, h = al[kmax + 1] - al[kmax];
            sr->alpha_max = al[kmax] + x * h;
            sr->cl_max = b - 0.25 * (a - c) * x;
        }
    }
    double clr = W / q;
    for (int k = 1; k <= kmax; k++) {
        if (cl[k - 1] < clr && cl[k] >= clr) {
            sr->alpha_bal =
                al[k - 1] + (clr - cl[k - 1]) / (cl[k] - cl[k - 1]) * (al[k] - al[k - 1]);
            break;
        }
    }
    if (isnan(sr->alpha_bal) && cl[0] >= clr) {
        sr->alpha_bal = al[0];
    }
    sr->ok = 1;
    return LF_OK;
}

/* The angle of attack where the mean lift balances W at (V, gamma, p), by the
 * secant method from *alpha (4 steps at most, inside [-10, 45] deg); the means there. */
static lf_status balance_alpha(lfi_flight_avg_problem *ap, double V, double gamma, const double *p,
                               double W, double *xw, double *alpha, lfi_flight_avg_out *o)
{
    double a0 = *alpha, a1 = a0 + 0.02, L0, L1;
    lf_status s = lfi_flight_avg_eval(ap, V, a0, gamma, p, xw, 2, AVG_CYCLES, o);
    if (s != LF_OK) {
        return s;
    }
    L0 = o->lift_N - W;
    for (int it = 0; it < 4 && fabs(L0) > 1e-4 * W; it++) {
        s = lfi_flight_avg_eval(ap, V, a1, gamma, p, xw, 2, AVG_CYCLES, o);
        if (s != LF_OK) {
            return s;
        }
        L1 = o->lift_N - W;
        if (L1 == L0) {
            break;
        }
        double a2 = a1 - L1 * (a1 - a0) / (L1 - L0);
        a2 = fmax(-10.0 / LFI_FLIGHT_RAD2DEG, fmin(45.0 / LFI_FLIGHT_RAD2DEG, a2));
        a0 = a1, L0 = L1, a1 = a2;
    }
    *alpha = a0;
    return LF_OK;
}

lf_status lfi_flight_avg_trim(lfi_flight_avg_problem *ap, lf_trim_avg *a, double *x0, double *xw,
                              double *p)
{
    const lf_trim_def *td = ap->td;
    memset(a, 0, sizeof *a);
    a->margin_lift = a->margin_thrust = a->margin_pitch = a->margin_stall = NAN;
    a->cl_max = a->cl_max_alpha_rad = a->cl_max_frequency_hz = NAN;
    a->evaluated = 1;
    a->feasible = 1;
    int nw = ap->nw;
    double m = ap->mass_kg, g = ap->g_m_s2, V = td->speed_m_s;
    double climb = td->condition == LF_TRIM_LEVEL ? 0.0 : td->climb_rate_m_s;
    double gamma = asin(fmax(-1.0, fmin(1.0, climb / V)));
    int fixed_v = td->condition == LF_TRIM_LEVEL || td->condition == LF_TRIM_SPEED_CLIMB;
    double W = m * g * cos(gamma), qa = 0.5 * ap->rho_kg_m3 * V * V * ap->area_m2;
    a->cl_required = W / qa;
    /* separation states from attached flow */
    if (ap->sim->s.wing && nw) {
        ap->sim->s.wing->init_states(ap->sim->s.wing->ctx, xw);
    }
    /* 1. lift: scan the angle of attack at the configured parameters */
    scan_res sr;
    lf_status s = scan_alpha(ap, V, gamma, ap->p0, W, xw, &sr);
    if (s != LF_OK) {
        return s;
    }
    a->cl_max = sr.cl_max;
    a->cl_max_alpha_rad = sr.alpha_max;
    a->cl_max_frequency_hz = ap->flapping ? ap->p0[LFI_FLIGHT_TP_FREQ] : 0.0;
    double eps = td->margin_tolerance;
    int f_free = ap->flapping && has_unknown(ap, LFI_FLIGHT_TP_FREQ);
    if (f_free && a->cl_max / a->cl_required - 1.0 < 0.0) {
        /* the frequency is free: look for more lift at other frequencies */
        double f0 = ap->p0[LFI_FLIGHT_TP_FREQ],
               fs[3] = {0.5 * f0, 0.5 * (f0 + td->max_frequency_hz), td->max_frequency_hz};
        for (int k = 0; k < 3; k++) {
            double pk[3] = {fs[k], ap->p0[1], ap->p0[2]};
            scan_res sk;
            s = scan_alpha(ap, V, gamma, pk, W, xw, &sk);
            if (s != LF_OK) {
                return s;
            }
            if (sk.cl_max > a->cl_max) {
                a->cl_max = sk.cl_max;
                a->cl_max_alpha_rad = sk.alpha_max;
                a->cl_max_frequency_hz = fs[k];
            }
        }
    }
    a->margin_lift = a->cl_max / a->cl_required - 1.0;
    double alpha_g = isnan(sr.alpha_bal) ? sr.alpha_max : sr.alpha_bal;
    /* 2. thrust: the largest net thrust on the lift-balance curve over the frequencies */
    int nf = f_free ? 3 : 1;
    double fgrid[3] = {ap->p0[LFI_FLIGHT_TP_FREQ],
                       0.5 * (ap->p0[LFI_FLIGHT_TP_FREQ] + td->max_frequency_hz),
                       td->max_frequency_hz};
    double thrust_f = fgrid[0], thrust_alpha = alpha_g;
    a->margin_thrust = -INFINITY;
    for (int k = 0; k < nf; k++) {
        double ph[3] = {fgrid[k], ap->p0[1], ap->p0[2]}, al_k = alpha_g;
        lfi_flight_avg_out o;
        double xt[LF_TRIM_MAX_STATES];
        memcpy(xt, xw, sizeof(double) * (size_t)nw);
        s = balance_alpha(ap, V, gamma, ph, W, xt, &al_k, &o);
        if (s != LF_OK) {
            return s;
        }
        double mt = o.thrust_N / (m * g) - sin(gamma);
        if (mt > a->margin_thrust) {
            a->margin_thrust = mt;
            thrust_f = fgrid[k];
            thrust_alpha = al_k;
        }
    }
    /* 3. pitch trim: a sign change of the mean pitch acceleration over the tail's travel */
    int tail_free = has_unknown(ap, LFI_FLIGHT_TP_TAIL);
    int pitch_root = 1;
    if (tail_free) {
        pitch_root = 0;
        for (int k = 0; k < nf && !pitch_root; k += 2) {
            double prev = NAN;
            for (int i = 0; i < AVG_NTAIL && !pitch_root; i++) {
                double it = td->tail_travel_rad * (-1.0 + 2.0 * i / (AVG_NTAIL - 1));
                double pk[3] = {fgrid[k], ap->p0[1], it};
                lfi_flight_avg_out o;
                double xt[LF_TRIM_MAX_STATES];
                memcpy(xt, xw, sizeof(double) * (size_t)nw);
                s = lfi_flight_avg_eval(ap, V, alpha_g, gamma, pk, xt, 2, AVG_CYCLES, &o);
                if (s != LF_OK) {
                    return s;
                }
                if (i > 0 && (prev <= 0) != (o.qdot <= 0)) {
                    pitch_root = 1;
                }
                prev = o.qdot;
            }
        }
        if (!pitch_root) {
            a->margin_pitch = -1.0;
        }
    }
    /* the verdict from the margins that decide alone */
    char *vb = a->verdict;
    size_t vn = sizeof a->verdict;
    if (fixed_v && a->margin_lift < -eps) {
        a->feasible = 0;
        snprintf(vb, vn,
                 "no periodic trim can exist: lift-limited, lift margin %.3f (required C_L "
                 "%.3f at %.3g m/s, the largest cycle-mean C_L %.3f at alpha %.1f deg, %.3g Hz)",
                 a->margin_lift, a->cl_required, V, a->cl_max,
                 a->cl_max_alpha_rad * LFI_FLIGHT_RAD2DEG, a->cl_max_frequency_hz);
        return LF_OK;
    }
    if (fixed_v && f_free && a->margin_thrust < -eps) {
        a->feasible = 0;
        snprintf(vb, vn,
                 "no periodic trim can exist: thrust-limited, thrust margin %.3f (net thrust "
                 "minus the weight's component along the path, over the weight, at %.3g Hz and "
                 "alpha %.1f deg, where the lift balances)",
                 a->margin_thrust, thrust_f, thrust_alpha * LFI_FLIGHT_RAD2DEG);
        return LF_OK;
    }
    if (tail_free && !pitch_root) {
        a->feasible = 0;
        snprintf(vb, vn,
                 "no periodic trim can exist: no pitch trim, the cycle-mean pitching moment has "
                 "one sign over the tail incidence range +-%.1f deg at alpha %.1f deg, where the "
                 "lift balances (pitch margin -1)",
                 td->tail_travel_rad * LFI_FLIGHT_RAD2DEG, alpha_g * LFI_FLIGHT_RAD2DEG);
        return LF_OK;
    }
    /* 4. the averaged trim from the balancing angle of attack */
    double v[3];
    pack(ap, V, alpha_g, gamma, ap->p0, v);
    if (ap->sim->s.wing && nw) {
        ap->sim->s.wing->init_states(ap->sim->s.wing->ctx, xw);
    }
    lfi_flight_avg_out o;
    int iters = 0;
    lf_error_clear(&ap->err);
    a->found = avg_newton(ap, v, xw, &o, &iters);
    double Vt, al, ga;
    unpack(ap, v, &Vt, &al, &ga, p);
    if (a->found) {
        a->speed_m_s = Vt;
        a->alpha_rad = al;
        a->pitch_rad = al + ga;
        a->climb_m_s = Vt * sin(ga);
        a->frequency_hz = ap->flapping ? p[LFI_FLIGHT_TP_FREQ] : 0.0;
        a->theta_a_rad = ap->theta_a_base_rad + p[LFI_FLIGHT_TP_THETA_A];
        a->tail_incidence_rad = p[LFI_FLIGHT_TP_TAIL];
        a->mean_power_W = o.power_W;
        if (sr.alpha_max > 0) {
            a->margin_stall = (sr.alpha_max - al) / sr.alpha_max;
        }
        if (tail_free) {
            double tr = td->tail_travel_rad, it = p[LFI_FLIGHT_TP_TAIL];
            a->margin_pitch = fmin(tr - it, it + tr) / (2 * tr);
        }
        x0[0] = Vt * cos(al);
        x0[1] = Vt * sin(al);
        x0[2] = 0.0;
        x0[3] = al + ga;
        /* the separation states at phase 0 of the periodic frozen run: xw */
        snprintf(vb, vn,
                 "averaged model: trim in %d iterations at alpha %.2f deg, %.3f Hz, theta_a "
                 "%.3f deg, tail %.3f deg, mean power %.3g W; margins: lift %.3f, thrust %.3f, "
                 "stall %.3f",
                 iters, al * LFI_FLIGHT_RAD2DEG, a->frequency_hz,
                 a->theta_a_rad * LFI_FLIGHT_RAD2DEG, a->tail_incidence_rad * LFI_FLIGHT_RAD2DEG,
                 a->mean_power_W, a->margin_lift, a->margin_thrust, a->margin_stall);
    } else {
        snprintf(vb, vn,
                 "averaged model: its trim did not converge (%d iterations%s%.150s); margins: "
                 "lift %.3f, thrust %.3f",
                 iters, ap->err.msg[0] ? ": " : "", ap->err.msg, a->margin_lift, a->margin_thrust);
    }
    return LF_OK;
}

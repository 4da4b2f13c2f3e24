/* SPDX-License-Identifier: MIT */
/* The flight simulator: longitudinal rigid body (spec aero-mst 5.1) with
 * wings, tail (5.2), body drag, gravity and a ground it can sit, slide and
 * bounce on; events (touchdown, lift-off from the ground, end of sliding,
 * start of sliding, tumbling) located by CVODE's root finder; cycle-averaged
 * steady-state, stall and divergence detection. Equations: docs/flight.md. */
#include "flight/fl_sim.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/control.h"
#include "ode/ode.h"

_Static_assert(sizeof(lfi_flight_loads) % sizeof(double) == 0,
               "lfi_flight_loads must hold doubles only");

/* ---- drive -------------------------------------------------------------------- */

static int drive_active(const lfi_flight_drive *d)
{
    return d->schedule != LF_DRIVE_OFF && d->f_hz > 0.0;
}

void lfi_flight_drive_at(const lfi_flight_drive *d, double t, double *f_hz, double *tau,
                         double *taud, double *taudd)
{
    *f_hz = 0.0;
    *tau = *taud = *taudd = 0.0;
    if (!drive_active(d) || t <= d->t0_s) {
        if (d->schedule == LF_DRIVE_RAMP && drive_active(d)) {
            *f_hz = d->f_a_hz;
        }
        return;
    }
    double s = t - d->t0_s, ft = d->f_hz;
    if (d->schedule == LF_DRIVE_CONSTANT) {
        *f_hz = ft;
        *tau = s;
        *taud = 1.0;
        return;
    }
    double fa = d->f_a_hz, T = d->ramp_s;
    if (s < T) {
        *f_hz = fa + (ft - fa) * s / T;
        *tau = (fa * s + 0.5 * (ft - fa) * s * s / T) / ft;
        *taud = *f_hz / ft;
        *taudd = (ft - fa) / (T * ft);
    } else {
        *f_hz = ft;
        *tau = 0.5 * (fa + ft) * T / ft + (s - T);
        *taud = 1.0;
    }
}

double lfi_flight_drive_cycle_time(const lfi_flight_drive *d, long k)
{
    if (k <= 0 || !drive_active(d)) {
        return d->t0_s;
    }
    double ft = d->f_hz, tau_k = (double)k / ft;
    if (d->schedule == LF_DRIVE_CONSTANT) {
        return d->t0_s + tau_k;
    }
    double fa = d->f_a_hz, T = d->ramp_s;
    double tau_T = 0.5 * (fa + ft) * T / ft;
    if (tau_k >= tau_T) {
        return d->t0_s + T + (tau_k - tau_T);
    }
    /* (ft - fa)/(2T) s^2 + fa s - tau_k ft = 0, stable root */
    double a = 0.5 * (ft - fa) / T, b = fa, c = -tau_k * ft;
    double disc = sqrt(fmax(b * b - 4.0 * a * c, 0.0));
    return d->t0_s + (-2.0 * c) / (b + disc);
}

void lfi_flight_drive_beta(const lfi_flight_drive *d, const lfi_flight_wingmodel *w, double t,
                           double *b, double *bd, double *bdd, double *f_hz, double *t_ph)
{
    double f, tau, taud, taudd;
    lfi_flight_drive_at(d, t, &f, &tau, &taud, &taudd);
    *f_hz = 1e-6;
    *t_ph = 0.0;
    if (!drive_active(d)) {
        *b = *bd = *bdd = 0.0; /* wings held spread */
        return;
    }
    double B, B1, B2;
    w->flap(w->ctx, tau, d->f_hz, &B, &B1, &B2);
    *b = B;
    if (t <= d->t0_s || f <= 0.0) {
        *bd = *bdd = 0.0; /* held at the start of the stroke until the drive starts */
        return;
    }
    *bd = B1 * taud;
    *bdd = B2 * taud * taud + B1 * taudd;
    *f_hz = f;
    *t_ph = tau * d->f_hz / f;
}

/* ---- loads --------------------------------------------------------------------- */

lf_status lfi_flight_sim_init(lfi_flight_sim *sim, const lfi_flight_setup *s, lf_error *err)
{
    memset(sim, 0, sizeof *sim);
    sim->s = *s;
    int nw = s->wing ? s->wing->nstates : 0;
    sim->n = LFI_FLIGHT_NBASE + nw;
    if (nw > 0) {
        sim->xd0 = calloc((size_t)nw, sizeof(double));
        sim->xd1 = calloc((size_t)nw, sizeof(double));
        if (!sim->xd0 || !sim->xd1) {
            lfi_flight_sim_free(sim);
            return lf_error_set(err, LF_ENOMEM, "flight: out of memory for %d wing states", nw);
        }
    }
    if (s->wing && s->wing->prepare && s->wing->finish && s->wing->cache_bytes > 0) {
        sim->wcache = malloc(s->wing->cache_bytes);
        if (!sim->wcache) {
            lfi_flight_sim_free(sim);
            return lf_error_set(err, LF_ENOMEM, "flight: out of memory for the wing's cache");
        }
    }
    sim->mode = LFI_FLIGHT_MODE_AIR;
    sim->slide_dir = 1;
    sim->ic = sim->n;
    sim->pend_t = sim->ctl_timer_t = INFINITY;
    if (s->ctl) {
        sim->n += LFI_FLIGHT_C_N;
    }
    return LF_OK;
}

void lfi_flight_sim_actuator_rates(const lfi_flight_sim *sim, const double *y, double *elev_rate,
                                   double *freq_rate, int *lim_e, int *lim_f)
{
    const lf_control_def *cd = sim->s.ctl;
    double re = (sim->hold_elev_rad - y[sim->ic + LFI_FLIGHT_C_DE]) / cd->servo_tau_s;
    double rf = (sim->hold_freq_hz - y[sim->ic + LFI_FLIGHT_C_F]) / cd->motor_tau_s;
    int le = fabs(re) > cd->elevator_rate_rad_s, lf = fabs(rf) > cd->frequency_rate_hz_s;
    *elev_rate = le ? copysign(cd->elevator_rate_rad_s, re) : re;
    *freq_rate = lf ? copysign(cd->frequency_rate_hz_s, rf) : rf;
    if (lim_e) {
        *lim_e = le;
    }
    if (lim_f) {
        *lim_f = lf;
    }
}

void lfi_flight_sim_command(lfi_flight_sim *sim, double t, double elev_rad, double freq_hz,
                            int at_travel, int at_fmax, int at_power)
{
    lf_flight_control *st = sim->cstats;
    if (st && t > sim->hold_since_t) {
        double dt = t - sim->hold_since_t;
        st->time_elevator_travel_s += sim->hold_at_travel ? dt : 0.0;
        st->time_frequency_max_s += sim->hold_at_fmax ? dt : 0.0;
        st->time_power_limit_s += sim->hold_at_power ? dt : 0.0;
    }
    sim->hold_since_t = t;
    sim->hold_elev_rad = elev_rad;
    sim->hold_freq_hz = freq_hz;
    sim->hold_at_travel = at_travel;
    sim->hold_at_fmax = at_fmax;
    sim->hold_at_power = at_power;
}

void lfi_flight_sim_free(lfi_flight_sim *sim)
{
    free(sim->xd0);
    free(sim->xd1);
    free(sim->wcache);
    sim->xd0 = sim->xd1 = NULL;
    sim->wcache = NULL;
}

static double body_cda(const lfi_flight_sim *sim)
{
    const lf_flight_def *fd = sim->s.fd;
    int legs = sim->mode != LFI_FLIGHT_MODE_AIR || sim->s.legs_out_in_air;
    return legs ? fd->body_cda_legs_m2 : fd->body_cda_m2;
}

/* The vertical gust's upward air speed at t ([flight] gust_*; 0 when off). */
static double gust_w(const lf_flight_def *fd, double t)
{
    double tau = t - fd->gust_start_s;
    if (fd->gust_shape == 0 || tau < 0.0 || tau > fd->gust_duration_s) {
        return 0.0;
    }
    if (fd->gust_shape == 2) {
        return fd->gust_speed_m_s;
    }
    return 0.5 * fd->gust_speed_m_s * (1.0 - cos(2.0 * LFI_FLIGHT_PI * tau / fd->gust_duration_s));
}

/* The body's velocity relative to the air in body axes: (u, w) less the gust's upward air
 * speed wg, i.e. u - wg sin(pitch), w + wg cos(pitch) (only when a gust is configured). */
static void air_relative(const lf_flight_def *fd, double t, const double *y, double *u, double *w)
{
    if (fd->gust_shape != 0) {
        double wg = gust_w(fd, t), th = y[LFI_FLIGHT_TH];
        *u -= wg * sin(th);
        *w += wg * cos(th);
    }
}

/* The wings' input at (t, y): the drive, the hinge velocity rotated into the
 * flapping-axis frame (everything but the pitch acceleration). */
static void wing_frame(const lfi_flight_sim *sim, double t, const double *y,
                       lfi_flight_wing_frame *f)
{
    const lfi_flight_setup *s = &sim->s;
    const lf_flight_def *fd = s->fd;
    double u = y[LFI_FLIGHT_U], w = y[LFI_FLIGHT_W], q = y[LFI_FLIGHT_Q];
    air_relative(fd, t, y, &u, &w);
    double b, bd, bdd, fr, tph;
    if (s->ctl) {
        /* the motor's frequency and the continuous flap phase: beta = B(phase) */
        double fm = y[sim->ic + LFI_FLIGHT_C_F], ph = y[sim->ic + LFI_FLIGHT_C_PH], re, fdot;
        lfi_flight_sim_actuator_rates(sim, y, &re, &fdot, NULL, NULL);
        double B, B1, B2;
        s->wing->flap(s->wing->ctx, ph, 1.0, &B, &B1, &B2);
        b = B;
        bd = B1 * fm;
        bdd = B2 * fm * fm + B1 * fdot;
        fr = fm > 1e-6 ? fm : 1e-6;
        tph = ph / fr;
    } else {
        lfi_flight_drive_beta(&s->drive, s->wing, t, &b, &bd, &bdd, &fr, &tph);
    }
    f->uh = u + q * fd->hinge_z_m;
    f->wh = w - q * fd->hinge_x_m;
    double del = s->theta_a_offset_rad;
    if (s->theta_a_hold && hypot(f->uh, f->wh) > 1e-9) {
        del -= atan2(f->wh, f->uh);
    }
    f->c = cos(del);
    f->sn = sin(del);
    lfi_flight_aero_in in = {0};
    in.t_s = tph;
    in.frequency_hz = fr;
    in.u_air_m_s = f->uh * f->c - f->wh * f->sn;
    in.w_air_m_s = f->uh * f->sn + f->wh * f->c;
    in.q_rad_s = q;
    in.beta_rad = b;
    in.betadot_rad_s = bd;
    in.betaddot_rad_s2 = bdd;
    f->in = in;
}

/* Loads at a given pitch acceleration qd. reuse = 1: the previous call was at this (t, y),
 * so sim->wframe, the wing's split-evaluation cache and the trigonometry of the state
 * (sim->cth, sim->tail_*) already hold it (the wing is only finished at qd). */
static int loads_at(lfi_flight_sim *sim, double t, const double *y, double qd, lfi_flight_loads *L,
                    double *wdot, int reuse)
{
    const lfi_flight_setup *s = &sim->s;
    const lf_flight_def *fd = s->fd;
    memset(L, 0, sizeof *L);
    L->qdot_rad_s2 = qd;
    if (!s->aero) {
        return 0;
    }
    double u = y[LFI_FLIGHT_U], w = y[LFI_FLIGHT_W], q = y[LFI_FLIGHT_Q], th = y[LFI_FLIGHT_TH];
    air_relative(fd, t, y, &u, &w);
    double U = hypot(u, w);
    double fx = 0.0, fz = 0.0, my = 0.0, P = 0.0;
    /* wings: hinge at (xh, zh) from the CG in body axes */
    if (s->wing) {
        const lfi_flight_wingmodel *wm = s->wing;
        lfi_flight_wing_frame *wf = &sim->wframe;
        if (!reuse || !sim->wcache) {
            wing_frame(sim, t, y, wf);
        }
        wf->in.qdot_rad_s2 = qd;
        const lfi_flight_aero_in in = wf->in;
        L->beta_rad = in.beta_rad;
        L->f_hz = in.frequency_hz > 1e-6 ? in.frequency_hz : 0.0;
        const double xh = fd->hinge_x_m, zh = fd->hinge_z_m;
        const double uh = wf->uh, wh = wf->wh, c = wf->c, sn = wf->sn;
        lfi_flight_aero_out o;
        const double *xw = wm->nstates > 0 ? y + LFI_FLIGHT_NBASE : NULL;
        lf_status st = LF_OK;
        if (sim->wcache) {
            if (!reuse) {
                st = wm->prepare(wm->ctx, &in, xw, sim->wcache, &sim->rhs_err);
            }
            if (st == LF_OK) {
                wm->finish(wm->ctx, sim->wcache, qd, wdot, &o);
            }
        } else {
            st = wm->eval(wm->ctx, &in, xw, wdot, &o, &sim->rhs_err);
        }
        if (st != LF_OK) {
            sim->rhs_failed = 1;
            return -1;
        }
        double wfx = c * o.fx_N + sn * o.fz_N, wfz = -sn * o.fx_N + c * o.fz_N;
        L->wing = o;
        L->wing.fx_N = wfx;
        L->wing.fz_N = wfz;
        fx += wfx;
        fz += wfz;
        my += o.my_Nm + zh * wfx - xh * wfz;
        P += wfx * uh + wfz * wh + o.my_Nm * q;
    } else if (wdot && s->wing) {
        memset(wdot, 0, sizeof(double) * (size_t)s->wing->nstates);
    }
    /* tail at (-arm, -height) from the CG in body axes */
    const lf_tail_def *td = s->td;
    if (td && td->enabled) {
        double rx = -td->arm_m, rz = -td->height_m;
        double ut = u + q * rz, wt = w - q * rx;
        if (!reuse) {
            sim->tail_v = hypot(ut, wt);
            if (sim->tail_v > 0.0) {
                sim->tail_a = atan2(wt, ut);
                sim->tail_sa = sin(sim->tail_a);
                sim->tail_ca = cos(sim->tail_a);
            }
        }
        double Vt = sim->tail_v;
        if (Vt > 0.0) {
            double at = sim->tail_a;
            double eps = 0.0;
            if (s->wing && td->downwash_factor > 0.0) {
                double Uf = fmax(U, 1.0);
                double cl = L->wing.lift_N / (0.5 * s->rho_kg_m3 * Uf * Uf * s->wing->area_m2);
                eps = td->downwash_factor * 2.0 * cl / (LFI_FLIGHT_PI * s->wing->aspect_ratio);
                eps = fmax(-td->max_downwash_rad, fmin(td->max_downwash_rad, eps));
            }
            double inc = s->ctl ? s->elevator_zero_rad + y[sim->ic + LFI_FLIGHT_C_DE]
                                : s->tail_incidence_rad;
            double ae = at + inc - eps;
            double cla = td->cla_per_rad > 0.0
                             ? td->cla_per_rad
                             : 2.0 * LFI_FLIGHT_PI * td->aspect_ratio / (td->aspect_ratio + 2.0);
            double qS = 0.5 * s->rho_kg_m3 * Vt * Vt * td->area_m2;
            double sa = sin(ae), ca = cos(ae);
            double lt = qS * cla * sa * ca;
            double dt = qS * (td->cd0 + td->cd90 * sa * sa);
            double sat = sim->tail_sa, cat = sim->tail_ca;
            double tfx = lt * sat - dt * cat, tfz = -lt * cat - dt * sat;
            L->tail_lift_N = lt;
            fx += tfx;
            fz += tfz;
            my += rz * tfx - rx * tfz;
            P += tfx * ut + tfz * wt;
        }
    }
    /* body drag at the CG */
    double k = 0.5 * s->rho_kg_m3 * body_cda(sim) * U;
    fx -= k * u;
    fz -= k * w;
    P -= k * U * U;
    L->fx_N = fx;
    L->fz_N = fz;
    L->my_Nm = my;
    L->aero_power_W = P;
    if (!reuse) {
        sim->cth = cos(th);
        sim->sth = sin(th);
    }
    L->fwx_N = fx * sim->cth + fz * sim->sth;
    L->fwz_N = fx * sim->sth - fz * sim->cth;
    return 0;
}

static void loads_lerp(lfi_flight_loads *L, const lfi_flight_loads *a, const lfi_flight_loads *b,
                       double r)
{
    const double *pa = (const double *)a, *pb = (const double *)b;
    double *pl = (double *)L;
    for (size_t i = 0; i < sizeof(lfi_flight_loads) / sizeof(double); i++) {
        pl[i] = pa[i] + r * (pb[i] - pa[i]);
    }
}

int lfi_flight_sim_loads(lfi_flight_sim *sim, double t, const double *y, lfi_flight_loads *L,
                         double *wdot)
{
    const lfi_flight_setup *s = &sim->s;
    int nw = s->wing ? s->wing->nstates : 0;
    int coupled =
        sim->mode == LFI_FLIGHT_MODE_AIR && s->fd->added_mass_coupling && s->wing && s->aero;
    if (!coupled) {
        if (loads_at(sim, t, y, 0.0, L, wdot, 0)) {
            return -1;
        }
        if (sim->mode == LFI_FLIGHT_MODE_AIR) {
            L->qdot_rad_s2 = L->my_Nm / s->inertia_kg_m2;
        }
    } else {
        /* The loads depend (weakly: apparent mass) on qdot; I qdot = M(qdot).
         * Two evaluations, secant solve, loads interpolated at the solution
         * so that I qdot = M holds exactly for the loads used. */
        lfi_flight_loads L0, L1;
        if (loads_at(sim, t, y, 0.0, &L0, nw ? sim->xd0 : NULL, 0)) {
            return -1;
        }
        double I = s->inertia_kg_m2;
        double qd1 = L0.my_Nm / I;
        if (fabs(qd1) < 1e-12) {
            *L = L0;
            if (wdot && nw) {
                memcpy(wdot, sim->xd0, sizeof(double) * (size_t)nw);
            }
        } else {
            if (loads_at(sim, t, y, qd1, &L1, nw ? sim->xd1 : NULL, 1)) {
                return -1;
            }
            double slope = (L1.my_Nm - L0.my_Nm) / qd1;
            double den = I - slope;
            if (den < 0.1 * I) {
                den = 0.1 * I; /* guard: apparent inertia cannot exceed the body's here */
            }
            double qd = L0.my_Nm / den, r = qd / qd1;
            loads_lerp(L, &L0, &L1, r);
            if (wdot && nw) {
                for (int i = 0; i < nw; i++) {
                    wdot[i] = sim->xd0[i] + r * (sim->xd1[i] - sim->xd0[i]);
                }
            }
        }
        L->qdot_rad_s2 = L->my_Nm / I;
    }
    /* ground */
    if (sim->mode != LFI_FLIGHT_MODE_AIR) {
        double m = s->mass_kg, g = s->g_m_s2;
        double N = m * g - L->fwz_N;
        L->normal_N = N;
        if (sim->mode == LFI_FLIGHT_MODE_SLIDE) {
            L->friction_N = -s->fd->friction * fmax(N, 0.0) * sim->slide_dir;
        } else {
            L->friction_N = -L->fwx_N;
        }
        L->qdot_rad_s2 = 0.0;
    }
    return 0;
}

int lfi_flight_sim_rhs(double t, const double *y, double *ydot, void *user)
{
    lfi_flight_sim *sim = user;
    const lfi_flight_setup *s = &sim->s;
    lfi_flight_loads L;
    int nw = s->wing ? s->wing->nstates : 0;
    if (lfi_flight_sim_loads(sim, t, y, &L, nw ? ydot + LFI_FLIGHT_NBASE : NULL)) {
        return -1;
    }
    double m = s->mass_kg, g = s->g_m_s2;
    double u = y[LFI_FLIGHT_U], w = y[LFI_FLIGHT_W], th = y[LFI_FLIGHT_TH], q = y[LFI_FLIGHT_Q];
    double c = cos(th), sn = sin(th);
    double U = hypot(u, w);
    if (sim->mode == LFI_FLIGHT_MODE_AIR) {
        ydot[LFI_FLIGHT_X] = u * c + w * sn;
        ydot[LFI_FLIGHT_Z] = u * sn - w * c;
        ydot[LFI_FLIGHT_U] = L.fx_N / m - g * sn - q * w;
        ydot[LFI_FLIGHT_W] = L.fz_N / m + g * c + q * u;
        ydot[LFI_FLIGHT_TH] = q;
        ydot[LFI_FLIGHT_Q] = L.qdot_rad_s2;
        ydot[LFI_FLIGHT_WGROUND] = 0.0;
    } else {
        double vx = u * c + w * sn;
        double ax = sim->mode == LFI_FLIGHT_MODE_SLIDE ? (L.fwx_N + L.friction_N) / m : 0.0;
        ydot[LFI_FLIGHT_X] = vx;
        ydot[LFI_FLIGHT_Z] = 0.0;
        ydot[LFI_FLIGHT_U] = ax * c;
        ydot[LFI_FLIGHT_W] = ax * sn;
        ydot[LFI_FLIGHT_TH] = 0.0;
        ydot[LFI_FLIGHT_Q] = 0.0;
        ydot[LFI_FLIGHT_WGROUND] = L.friction_N * vx;
    }
    ydot[LFI_FLIGHT_WAERO] = L.aero_power_W;
    ydot[LFI_FLIGHT_IU] = U;
    ydot[LFI_FLIGHT_IFZ] = L.fwz_N;
    ydot[LFI_FLIGHT_IAL] = U > 1e-9 ? atan2(w, u) : 0.0;
    if (nw && !s->aero) {
        memset(ydot + LFI_FLIGHT_NBASE, 0, sizeof(double) * (size_t)nw);
    }
    if (s->ctl) {
        double *yc = ydot + sim->ic;
        int le, lf;
        lfi_flight_sim_actuator_rates(sim, y, &yc[LFI_FLIGHT_C_DE], &yc[LFI_FLIGHT_C_F], &le, &lf);
        yc[LFI_FLIGHT_C_PH] = y[sim->ic + LFI_FLIGHT_C_F];
        yc[LFI_FLIGHT_C_EEL] = fmax(L.wing.power_W, 0.0) / s->ctl->drive_efficiency;
        yc[LFI_FLIGHT_C_TRE] = le;
        yc[LFI_FLIGHT_C_TRF] = lf;
    }
    return 0;
}

/* Base states from the world velocity and the attitude. */
static void base_state(double x, double z, double vx, double vz, double pitch, double q, double *y)
{
    double c = cos(pitch), s = sin(pitch);
    memset(y, 0, sizeof(double) * LFI_FLIGHT_NBASE);
    y[LFI_FLIGHT_X] = x;
    y[LFI_FLIGHT_Z] = z;
    y[LFI_FLIGHT_U] = vx * c + vz * s;
    y[LFI_FLIGHT_W] = vx * s - vz * c;
    y[LFI_FLIGHT_TH] = pitch;
    y[LFI_FLIGHT_Q] = q;
}

void lfi_flight_sim_state(const lfi_flight_sim *sim, double x, double z, double vx, double vz,
                          double pitch, double q, double *y)
{
    base_state(x, z, vx, vz, pitch, q, y);
    if (sim->s.wing && sim->s.wing->nstates > 0) {
        sim->s.wing->init_states(sim->s.wing->ctx, y + LFI_FLIGHT_NBASE);
    }
}

double lfi_flight_sim_energy(const lfi_flight_sim *sim, const double *y)
{
    const lfi_flight_setup *s = &sim->s;
    return 0.5 * s->mass_kg *
               (y[LFI_FLIGHT_U] * y[LFI_FLIGHT_U] + y[LFI_FLIGHT_W] * y[LFI_FLIGHT_W]) +
           0.5 * s->inertia_kg_m2 * y[LFI_FLIGHT_Q] * y[LFI_FLIGHT_Q] +
           s->mass_kg * s->g_m_s2 * y[LFI_FLIGHT_Z];
}

int lfi_flight_sim_stance_loads(lfi_flight_sim *sim, double t, double x, double z, double vx,
                                double vz, double pitch, double q, lfi_flight_loads *L)
{
    double y[LFI_FLIGHT_NBASE];
    base_state(x, z, vx, vz, pitch, q, y);
    int mode = sim->mode;
    sim->mode = LFI_FLIGHT_MODE_SIT; /* legs out; the loads do not depend on the mode otherwise */
    const lfi_flight_wingmodel *wm = sim->s.wing;
    lfi_flight_wingmodel tmp;
    if (wm && wm->nstates) {
        tmp = *wm;
        tmp.nstates = 0; /* quasi-static separation: X = X0 */
        sim->s.wing = &tmp;
    }
    const lf_control_def *ctl = sim->s.ctl;
    sim->s.ctl = NULL; /* the stance: the drive of [drive] at the launch frequency */
    int rc = loads_at(sim, t, y, 0.0, L, NULL, 0);
    sim->s.ctl = ctl;
    sim->s.wing = wm;
    sim->mode = mode;
    return rc;
}

static void fill_sample(lfi_flight_sim *sim, double t, const double *y, const lfi_flight_loads *L,
                        lf_flight_sample *smp)
{
    double u = y[LFI_FLIGHT_U], w = y[LFI_FLIGHT_W], th = y[LFI_FLIGHT_TH];
    double c = cos(th), s = sin(th);
    memset(smp, 0, sizeof *smp);
    smp->t_s = t;
    smp->x_m = y[LFI_FLIGHT_X];
    smp->z_m = y[LFI_FLIGHT_Z];
    smp->u_m_s = u;
    smp->w_m_s = w;
    smp->pitch_rad = th;
    smp->q_rad_s = y[LFI_FLIGHT_Q];
    smp->vx_m_s = u * c + w * s;
    smp->vz_m_s = u * s - w * c;
    smp->airspeed_m_s = hypot(u, w);
    smp->alpha_rad = smp->airspeed_m_s > 1e-9 ? atan2(w, u) : 0.0;
    smp->lift_N = L->wing.lift_N;
    smp->thrust_N = L->wing.thrust_N;
    smp->aero_fx_N = L->fwx_N;
    smp->aero_fz_N = L->fwz_N;
    smp->tail_lift_N = L->tail_lift_N;
    smp->beta_rad = L->beta_rad;
    smp->frequency_hz = L->f_hz;
    smp->theta_a_rad = L->wing.theta_a_rad;
    smp->power_W = L->wing.power_W;
}

void lfi_flight_sim_stance_sample(lfi_flight_sim *sim, double t, double x, double z, double vx,
                                  double vz, double pitch, double q, double leg_fx_N,
                                  double leg_fz_N, lf_flight_sample *smp)
{
    lfi_flight_loads L;
    double y[LFI_FLIGHT_NBASE];
    base_state(x, z, vx, vz, pitch, q, y);
    if (lfi_flight_sim_stance_loads(sim, t, x, z, vx, vz, pitch, q, &L)) {
        memset(&L, 0, sizeof L);
    }
    fill_sample(sim, t, y, &L, smp);
    smp->leg_fx_N = leg_fx_N;
    smp->leg_fz_N = leg_fz_N;
    smp->phase = LF_PHASE_STANCE;
    if (sim->s.ctl) {
        /* the launch sequence holds the elevator in the stance */
        smp->elevator_rad = smp->elevator_cmd_rad =
            sim->s.tail_incidence_rad - sim->s.elevator_zero_rad;
        smp->frequency_cmd_hz = L.f_hz;
        smp->elec_power_W = fmax(L.wing.power_W, 0.0) / sim->s.ctl->drive_efficiency;
    }
}

void lfi_flight_sim_sample(lfi_flight_sim *sim, double t, const double *y, lf_flight_sample *smp)
{
    lfi_flight_loads L;
    if (lfi_flight_sim_loads(sim, t, y, &L, NULL)) {
        memset(&L, 0, sizeof L);
    }
    fill_sample(sim, t, y, &L, smp);
    if (sim->s.ctl) {
        const double *yc = y + sim->ic;
        smp->elevator_rad = yc[LFI_FLIGHT_C_DE];
        smp->elevator_cmd_rad = sim->hold_elev_rad;
        smp->frequency_cmd_hz = sim->hold_freq_hz;
        lfi_flight_sim_actuator_rates(sim, y, &smp->elevator_rate_rad_s, &smp->frequency_rate_hz_s,
                                      NULL, NULL);
        smp->elec_power_W = fmax(L.wing.power_W, 0.0) / sim->s.ctl->drive_efficiency;
        smp->control_mode = sim->ctl_mode;
    }
    if (sim->mode != LFI_FLIGHT_MODE_AIR) {
        smp->vz_m_s = 0.0;
        smp->leg_fx_N = L.friction_N;
        smp->leg_fz_N = L.normal_N;
    }
    smp->phase = sim->mode == LFI_FLIGHT_MODE_AIR     ? LF_PHASE_AIR
                 : sim->mode == LFI_FLIGHT_MODE_SLIDE ? LF_PHASE_SLIDE
                                                      : LF_PHASE_SIT;
}

/* ---- events ---------------------------------------------------------------------- */

#define LFI_FLIGHT_NROOTS 3
/* with [control]: a fourth event, the flap phase reaching the next whole cycle */
#define LFI_FLIGHT_NROOTS_MAX 4

static int lfi_flight_roots(double t, const double *y, double *g, void *user)
{
    lfi_flight_sim *sim = user;
    const lf_flight_def *fd = sim->s.fd;
    if (sim->mode == LFI_FLIGHT_MODE_AIR) {
        g[0] = y[LFI_FLIGHT_Z] - sim->s.ground_z_m;
        /* tumbling matters only with aerodynamics: a ballistic body may spin */
        g[1] = sim->s.aero ? fd->pitch_limit_rad - y[LFI_FLIGHT_TH] : 1.0;
        g[2] = sim->s.aero ? fd->pitch_limit_rad + y[LFI_FLIGHT_TH] : 1.0;
        if (sim->s.ctl) {
            g[3] = y[sim->ic + LFI_FLIGHT_C_PH] - sim->ph_next;
        }
        return 0;
    }
    lfi_flight_loads L;
    if (lfi_flight_sim_loads(sim, t, y, &L, NULL)) {
        return -1;
    }
    g[0] = L.normal_N;
    if (sim->mode == LFI_FLIGHT_MODE_SLIDE) {
        g[1] = y[LFI_FLIGHT_U] * cos(y[LFI_FLIGHT_TH]) + y[LFI_FLIGHT_W] * sin(y[LFI_FLIGHT_TH]);
        g[2] = 1.0;
    } else {
        double muN = fd->friction * L.normal_N;
        g[1] = muN - L.fwx_N;
        g[2] = muN + L.fwx_N;
    }
    if (sim->s.ctl) {
        g[3] = y[sim->ic + LFI_FLIGHT_C_PH] - sim->ph_next;
    }
    return 0;
}

/* Decide the contact mode at a state with the CG on the ground and vz = 0. */
static int resolve_contact(lfi_flight_sim *sim, double t, double *y)
{
    const lf_flight_def *fd = sim->s.fd;
    double th = y[LFI_FLIGHT_TH];
    double vx = y[LFI_FLIGHT_U] * cos(th) + y[LFI_FLIGHT_W] * sin(th);
    sim->mode = LFI_FLIGHT_MODE_SIT;
    lfi_flight_loads L;
    if (lfi_flight_sim_loads(sim, t, y, &L, NULL)) {
        return -1;
    }
    if (L.normal_N <= 0.0) {
        sim->mode = LFI_FLIGHT_MODE_AIR;
        return 0;
    }
    if (fabs(vx) > 1e-12) {
        sim->mode = LFI_FLIGHT_MODE_SLIDE;
        sim->slide_dir = vx > 0 ? 1 : -1;
    } else if (fabs(L.fwx_N) > fd->friction * L.normal_N) {
        sim->mode = LFI_FLIGHT_MODE_SLIDE;
        sim->slide_dir = L.fwx_N > 0 ? 1 : -1;
    }
    if (sim->mode != LFI_FLIGHT_MODE_AIR) {
        y[LFI_FLIGHT_Z] = sim->s.ground_z_m;
        y[LFI_FLIGHT_Q] = 0.0;
        sim->pitch_hold_rad = th;
        /* vz = 0 exactly: keep the world vx */
        double v = sim->mode == LFI_FLIGHT_MODE_SIT ? 0.0 : vx;
        y[LFI_FLIGHT_U] = v * cos(th);
        y[LFI_FLIGHT_W] = v * sin(th);
    }
    return 0;
}

/* ---- the run ------------------------------------------------------------------- */

#define LFI_FLIGHT_RING_MAX 64

typedef struct cyc_ring {
    int n, cap, head;
    double U[LFI_FLIGHT_RING_MAX], V[LFI_FLIGHT_RING_MAX], X[LFI_FLIGHT_RING_MAX];
} cyc_ring;

static void ring_push(cyc_ring *r, double U, double V, double X)
{
    r->U[r->head] = U;
    r->V[r->head] = V;
    r->X[r->head] = X;
    r->head = (r->head + 1) % r->cap;
    if (r->n < r->cap) {
        r->n++;
    }
}

static double spread(const double *v, int n)
{
    double lo = v[0], hi = v[0];
    for (int i = 1; i < n; i++) {
        lo = fmin(lo, v[i]);
        hi = fmax(hi, v[i]);
    }
    return hi - lo;
}

static double mean_of(const double *v, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) {
        s += v[i];
    }
    return s / n;
}

static void finish(lf_flight_result *r, int outcome, double t, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static void finish(lf_flight_result *r, int outcome, double t, const char *fmt, ...)
{
    r->outcome = outcome;
    r->event_time_s = t;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->reason, sizeof r->reason, fmt, ap);
    va_end(ap);
}

/* Actuator extremes of a controlled run at a state of the run. */
static void track_actuators(const lfi_flight_sim *sim, const double *y, int airborne,
                            lf_flight_control *c)
{
    double re, rf;
    lfi_flight_sim_actuator_rates(sim, y, &re, &rf, NULL, NULL);
    double de = y[sim->ic + LFI_FLIGHT_C_DE], f = y[sim->ic + LFI_FLIGHT_C_F];
    c->elevator_min_rad = fmin(c->elevator_min_rad, de);
    c->elevator_max_rad = fmax(c->elevator_max_rad, de);
    c->max_abs_elevator_rate_rad_s = fmax(c->max_abs_elevator_rate_rad_s, fabs(re));
    c->max_abs_frequency_rate_hz_s = fmax(c->max_abs_frequency_rate_hz_s, fabs(rf));
    c->frequency_max_hz = fmax(c->frequency_max_hz, f);
    if (airborne) {
        c->frequency_min_hz = fmin(c->frequency_min_hz, f);
    }
}

/* State of one run, beside the integrator. */
typedef struct run_state {
    lfi_flight_sim *sim;
    const lfi_flight_run_opts *o;
    lf_flight_result *r;
    size_t used;
    double last_sample_t;
    int airborne;      /* in real flight now */
    int ever_airborne; /* has been in real flight */
    int recorded;      /* r->outcome holds a recorded (first) touchdown */
    int done;          /* stop the loop */
    double work_impact;
} run_state;

static void push_sample(run_state *rs, double t, const double *y)
{
    if (rs->o->samples && rs->used < rs->o->samples_cap) {
        lfi_flight_sim_sample(rs->sim, t, y, &rs->o->samples[rs->used]);
        rs->used++;
        rs->r->nsamples++;
    }
    rs->r->nsamples_total++;
    rs->last_sample_t = t;
}

/* A touchdown in the air at state y (CG at ground height): record it, then
 * bounce or stay on the ground. Returns 0, or -1 on a load failure. */
static int touchdown(run_state *rs, double t, double *y)
{
    lfi_flight_sim *sim = rs->sim;
    const lfi_flight_setup *s = &sim->s;
    const lf_flight_def *fd = s->fd;
    lf_flight_result *r = rs->r;
    double th = y[LFI_FLIGHT_TH], c = cos(th), sn = sin(th);
    double vx = y[LFI_FLIGHT_U] * c + y[LFI_FLIGHT_W] * sn;
    double vz = y[LFI_FLIGHT_U] * sn - y[LFI_FLIGHT_W] * c;
    double vn = fmax(-vz, 0.0);
    double e0 = lfi_flight_sim_energy(sim, y);
    y[LFI_FLIGHT_Z] = s->ground_z_m;
    r->touchdowns++;
    if (rs->airborne) {
        rs->airborne = 0;
        if (!rs->recorded) {
            rs->recorded = 1;
            if (vn >= fd->crash_speed_m_s) {
                finish(r, LF_OUT_CRASH, t,
                       "crashed into the ground at t = %.3f s (impact %.2f m/s normal to the "
                       "ground, %.2f m/s along it)",
                       t, vn, vx);
            } else {
                finish(r, LF_OUT_GROUNDED, t,
                       "came down onto the ground at t = %.3f s (touchdown %.2f m/s normal, "
                       "%.2f m/s along the ground)",
                       t, vn, vx);
            }
        }
        if (fd->touchdown == LF_TOUCHDOWN_STOP) {
            rs->done = 1;
            return 0;
        }
    }
    double e = fd->restitution, mu = fd->friction;
    double vzp, dvx;
    if (e * vn >= fd->bounce_min_m_s) {
        vzp = e * vn; /* bounce; Coulomb friction impulse along the ground */
        dvx = mu * (1.0 + e) * vn;
    } else {
        vzp = 0.0; /* plastic: stays on the ground, the ground arrests the pitch rotation */
        dvx = mu * vn;
        y[LFI_FLIGHT_Q] = 0.0;
    }
    double vxp = vx > 0 ? fmax(vx - dvx, 0.0) : fmin(vx + dvx, 0.0);
    y[LFI_FLIGHT_U] = vxp * c + vzp * sn;
    y[LFI_FLIGHT_W] = vxp * sn - vzp * c;
    if (vzp == 0.0 && resolve_contact(sim, t, y)) {
        return -1;
    }
    rs->work_impact += lfi_flight_sim_energy(sim, y) - e0;
    return 0;
}

/* The cycle tracker of one run: where the current averaging cycle began (its time and
 * base states), where it ends (the next flap-cycle completion while the drive runs,
 * windows of steady_window_s before it starts), whether it was spent wholly in the air or
 * wholly on the ground, and the history of cycle means the steady-state and stall
 * criteria look at. */
typedef struct cyc_track {
    const lfi_flight_drive *d;
    const lf_flight_def *fd;
    int active;                  /* the drive flaps at all */
    long kcyc;                   /* drive cycles completed up to tb_next */
    double tb_prev;              /* start of the current cycle, s */
    double tb_next;              /* its end, s */
    double yb[LFI_FLIGHT_NBASE]; /* base states at tb_prev */
    int cycle_air;               /* the cycle has been spent in the air so far */
    int cycle_ground;            /* ... on the ground */
    cyc_ring ring;               /* the last cycle means */
    int alpha_count;             /* consecutive cycles beyond the stall angle of attack */
    int phase_events;            /* [control]: flap cycles end at phase events, not at times */
    int flapping;                /* [control]: the motor turns at the cycle's start */
    long ncycles;                /* cycles closed */
} cyc_track;

static void cyc_track_init(cyc_track *ct, const lfi_flight_sim *sim, const lfi_flight_drive *d,
                           int active, double t, const double *y)
{
    const lf_flight_def *fd = sim->s.fd;
    memset(ct, 0, sizeof *ct);
    ct->d = d;
    ct->fd = fd;
    ct->active = active;
    ct->kcyc = 0;
    ct->tb_prev = ct->tb_next = t;
    memcpy(ct->yb, y, sizeof ct->yb);
    ct->cycle_air = sim->mode == LFI_FLIGHT_MODE_AIR;
    ct->cycle_ground = !ct->cycle_air;
    ct->ring.cap =
        fd->steady_cycles < LFI_FLIGHT_RING_MAX ? fd->steady_cycles : LFI_FLIGHT_RING_MAX;
    ct->alpha_count = 0;
    ct->ncycles = 0;
}

static void cyc_next_boundary(cyc_track *ct);

/* Close the cycle at t (state y, contact mode) and begin the next one. */
static void cyc_begin(cyc_track *ct, double t, const double *y, int mode)
{
    ct->tb_prev = t;
    memcpy(ct->yb, y, sizeof ct->yb);
    ct->cycle_air = mode == LFI_FLIGHT_MODE_AIR;
    ct->cycle_ground = !ct->cycle_air;
    cyc_next_boundary(ct);
}

/* The end of the cycle that starts at ct->tb_prev. */
static void cyc_next_boundary(cyc_track *ct)
{
    const lfi_flight_drive *d = ct->d;
    if (ct->phase_events) {
        /* the flap phase's event ends a cycle; a window while the motor stands still */
        ct->tb_next = ct->flapping ? INFINITY : ct->tb_prev + ct->fd->steady_window_s;
        return;
    }
    if (ct->active && ct->tb_prev >= d->t0_s - 1e-12) {
        do {
            ct->kcyc++;
            ct->tb_next = lfi_flight_drive_cycle_time(d, ct->kcyc);
        } while (ct->tb_next <= ct->tb_prev + 1e-9);
    } else {
        ct->tb_next = ct->tb_prev + ct->fd->steady_window_s;
        if (ct->active && ct->tb_next > d->t0_s) {
            ct->tb_next = d->t0_s;
        }
    }
}

lf_status lfi_flight_sim_run(lfi_flight_sim *sim, double *y, const lfi_flight_run_opts *o,
                             lf_flight_result *r, lf_error *err)
{
    const lfi_flight_setup *s = &sim->s;
    const lf_flight_def *fd = s->fd;
    const lfi_flight_drive *d = &s->drive;
    double W = s->mass_kg * s->g_m_s2;
    const lf_control_def *cd = s->ctl;
    /* with [control] the motor drives the flapping: cycles end at whole flap phases */
    int active = cd ? 0 : drive_active(d);
    double f_max = cd ? cd->frequency_max_hz : active ? fmax(d->f_hz, d->f_a_hz) : 0.0;

    memset(r, 0, sizeof *r);
    /* cycle means exist only once a flap cycle has been completed */
    r->last_speed_m_s = r->last_climb_m_s = r->max_carry_fraction = NAN;
    r->t0_s = o->t0_s;
    r->mass_kg = s->mass_kg;
    r->inertia_kg_m2 = s->inertia_kg_m2;
    r->carry_time_s = -1.0;
    r->max_z_m = y[LFI_FLIGHT_Z];
    double x_start = y[LFI_FLIGHT_X];

    run_state rs = {
        sim, o, r,  o->samples_used, -INFINITY, s->airborne_at_start, s->airborne_at_start,
        0,   0, 0.0};
    sim->mode = o->start_mode;
    sim->rhs_failed = 0;
    if (sim->mode != LFI_FLIGHT_MODE_AIR && resolve_contact(sim, o->t0_s, y)) {
        return lf_error_set(err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                            "flight at t = %.6g s: %s", o->t0_s, sim->rhs_err.msg);
    }
    r->energy_initial_J = lfi_flight_sim_energy(sim, y);

    lfi_ode_opts oo;
    lfi_ode_opts_default(&oo);
    oo.rtol = fd->rtol;
    oo.atol = fd->atol;
    oo.max_step = fd->max_step_s > 0 ? fd->max_step_s : (f_max > 0 ? 0.05 / f_max : 0.05);
    oo.max_steps = 500000;
    oo.nroots = cd ? LFI_FLIGHT_NROOTS_MAX : LFI_FLIGHT_NROOTS;
    oo.roots = lfi_flight_roots;
    oo.method = LFI_ODE_ADAMS;
    oo.iteration = LFI_ODE_FIXEDPOINT;
    oo.nonlin_conv_coef = fd->nonlin_conv_coef;
    lfi_ode *ode = lfi_ode_create(sim->n, lfi_flight_sim_rhs, sim, &oo, o->t0_s, y, err);
    if (!ode) {
        return err ? err->code : LF_ESOLVER;
    }
    if (sim->n > LFI_FLIGHT_NBASE && fd->separation_atol != fd->atol) {
        /* the separation states are fractions in [0, 1]: their own absolute tolerance */
        double *av = malloc(sizeof(double) * (size_t)sim->n);
        if (!av) {
            lfi_ode_free(ode);
            return lf_error_set(err, LF_ENOMEM, "flight: out of memory for %d tolerances", sim->n);
        }
        for (int i = 0; i < sim->n; i++) {
            av[i] = i < LFI_FLIGHT_NBASE ? fd->atol : fd->separation_atol;
        }
        lf_status ts = lfi_ode_set_tolerances(ode, fd->rtol, av, err);
        free(av);
        if (ts != LF_OK) {
            lfi_ode_free(ode);
            return ts;
        }
    }

    double t = o->t0_s, t_end = o->t_end_s;
    double dt = o->sample_dt_s > 0 ? o->sample_dt_s : fd->output_dt_s;
    long jsample = 0;
    double next_sample = t;
    double breaks[2] = {active ? d->t0_s : INFINITY,
                        active && d->schedule == LF_DRIVE_RAMP ? d->t0_s + d->ramp_s : INFINITY};
    double brk_set = NAN;
    double eel_b = 0.0; /* electrical energy at the cycle's start ([control]) */
    if (cd) {
        lf_flight_control *c = &r->control;
        c->enabled = 1;
        c->engage_time_s = -1.0;
        c->elevator_min_rad = c->elevator_max_rad = y[sim->ic + LFI_FLIGHT_C_DE];
        c->frequency_min_hz = INFINITY;
        c->frequency_max_hz = 0.0;
        sim->cstats = c;
        sim->hold_since_t = t;
        sim->ph_next = floor(y[sim->ic + LFI_FLIGHT_C_PH]) + 1.0;
        eel_b = y[sim->ic + LFI_FLIGHT_C_EEL];
        if (s->hook.update && s->hook.update(s->hook.ctx, sim, t, y, LFI_FLIGHT_CTRL_START, 0.0)) {
            lfi_ode_free(ode);
            sim->cstats = NULL;
            return lf_error_set(err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                                "flight control at t = %.6g s: %s", t, sim->rhs_err.msg);
        }
    }
    cyc_track ct;
    cyc_track_init(&ct, sim, d, active, t, y);
    ct.phase_events = cd != NULL;
    ct.flapping = cd && y[sim->ic + LFI_FLIGHT_C_F] > 1e-3;
    int same_t_events = 0;
    double last_event_t = -INFINITY;
    lf_status st = LF_OK;

    cyc_next_boundary(&ct);

    while (!rs.done) {
        if (next_sample <= t + 1e-12) {
            push_sample(&rs, t, y);
            jsample++;
            next_sample = o->t0_s + (double)jsample * dt;
        }
        if (t >= t_end) {
            break;
        }
        double target = fmin(fmin(next_sample, ct.tb_next), t_end);
        double brk = INFINITY;
        for (int i = 0; i < 2; i++) {
            if (breaks[i] > t + 1e-12 && breaks[i] < brk) {
                brk = breaks[i];
            }
        }
        if (cd) {
            /* a scheduled command and the controller's timer are discontinuities too */
            if (sim->pend_t > t + 1e-12 && sim->pend_t < brk) {
                brk = sim->pend_t;
            }
            if (sim->ctl_timer_t > t + 1e-12 && sim->ctl_timer_t < brk) {
                brk = sim->ctl_timer_t;
            }
        }
        if (brk < INFINITY && !(brk_set == brk)) {
            lfi_ode_set_stop_time(ode, brk, NULL); /* do not step across a drive discontinuity */
            brk_set = brk;
        }
        if (brk <= target) {
            target = brk;
        }
        double tr = t;
        int ev = -1, evs[LFI_FLIGHT_NROOTS_MAX] = {0, 0, 0, 0};
        st = lfi_ode_advance(ode, target, &tr, y, &ev, evs, err);
        if (st != LF_OK) {
            if (sim->rhs_failed) {
                st = lf_error_set(err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                                  "flight at t = %.6g s: %s", tr, sim->rhs_err.msg);
            } else if (err && strstr(err->msg, "CV_TOO_MUCH_WORK")) {
                static const char *const where[] = {"in the air", "sliding on the ground",
                                                    "resting on the ground"};
                st = lf_error_set(
                    err, LF_ESOLVER,
                    "flight: more than %ld integrator steps between t = %.6g s "
                    "and %.6g s %s, flapping at %g Hz: the motion is too fast to follow there",
                    oo.max_steps, t, target, where[sim->mode], f_max);
            }
            break;
        }
        t = tr;
        if (cd) {
            track_actuators(sim, y, rs.airborne, &r->control);
        }
        int phase_cycle = 0; /* [control]: the flap phase reached a whole cycle */
        if (sim->mode == LFI_FLIGHT_MODE_AIR) {
            ct.cycle_ground = 0;
        } else {
            ct.cycle_air = 0;
        }
        r->max_z_m = fmax(r->max_z_m, y[LFI_FLIGHT_Z]);
        if (sim->mode == LFI_FLIGHT_MODE_AIR &&
            y[LFI_FLIGHT_Z] - s->ground_z_m > fd->liftoff_height_m) {
            rs.airborne = rs.ever_airborne = 1;
        }
        if (ev >= 0) {
            if (fabs(t - last_event_t) < 1e-10) {
                if (++same_t_events > 50) {
                    st = lf_error_set(err, LF_ESOLVER,
                                      "flight at t = %.9g s: ground-contact events repeat at the "
                                      "same instant (chattering contact)",
                                      t);
                    break;
                }
            } else {
                same_t_events = 0;
            }
            last_event_t = t;
            int handled = 0, fail = 0;
            phase_cycle = cd && evs[3] != 0;
            if (sim->mode == LFI_FLIGHT_MODE_AIR) {
                if (evs[0] < 0) {
                    fail = touchdown(&rs, t, y);
                    handled = 1;
                } else if (evs[1] < 0 || evs[2] < 0) {
                    finish(r, LF_OUT_DIVERGED, t,
                           "diverged: the vehicle tumbled (pitch %.1f deg, beyond the +-%.0f deg "
                           "limit) at t = %.3f s",
                           y[LFI_FLIGHT_TH] * 180 / LFI_FLIGHT_PI,
                           fd->pitch_limit_rad * 180 / LFI_FLIGHT_PI, t);
                    rs.done = 1;
                }
            } else if (sim->mode == LFI_FLIGHT_MODE_SLIDE) {
                if (evs[0] < 0) {
                    sim->mode =
                        LFI_FLIGHT_MODE_AIR; /* the aerodynamic force lifts it off the ground */
                    handled = 1;
                } else if (evs[1] != 0) {
                    y[LFI_FLIGHT_U] = y[LFI_FLIGHT_W] = 0.0; /* sliding stopped */
                    fail = resolve_contact(sim, t, y);
                    handled = 1;
                }
            } else {
                if (evs[0] < 0) {
                    sim->mode = LFI_FLIGHT_MODE_AIR;
                    handled = 1;
                } else if (evs[1] < 0 || evs[2] < 0) {
                    sim->mode = LFI_FLIGHT_MODE_SLIDE; /* friction cannot hold it any more */
                    sim->slide_dir = evs[1] < 0 ? 1 : -1;
                    handled = 1;
                }
            }
            if (fail) {
                st = lf_error_set(err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                                  "flight at t = %.6g s: %s", t, sim->rhs_err.msg);
                break;
            }
            if (rs.done) {
                push_sample(&rs, t, y);
                break;
            }
            if (handled) {
                if (sim->mode == LFI_FLIGHT_MODE_AIR) {
                    ct.cycle_ground = 0;
                } else {
                    ct.cycle_air = 0;
                }
            }
            if (phase_cycle) {
                ct.tb_next = t; /* close the cycle below, then the controller, then restart */
            }
            /* restart also after a crossing that changes nothing (e.g. the height rising
             * back through the ground after a lift-off at a force's zero): CVODE refuses to
             * go on from a root whose function stays at zero, and a restart masks it */
            st = phase_cycle ? LF_OK : lfi_ode_reinit(ode, t, y, err);
            if (st != LF_OK) {
                break;
            }
            if (!phase_cycle) {
                if (brk_set == brk) {
                    lfi_ode_set_stop_time(ode, brk, NULL);
                }
                continue;
            }
        }
        if (cd && !phase_cycle && brk < INFINITY && t >= brk - 1e-12) {
            if (t >= sim->pend_t - 1e-12) {
                sim->pend_t = INFINITY;
                lfi_flight_sim_command(sim, t, sim->pend_elev_rad, sim->pend_freq_hz,
                                       sim->pend_flags & 1, (sim->pend_flags >> 1) & 1,
                                       (sim->pend_flags >> 2) & 1);
            }
            if (t >= sim->ctl_timer_t - 1e-12) {
                sim->ctl_timer_t = INFINITY;
                if (s->hook.update &&
                    s->hook.update(s->hook.ctx, sim, t, y, LFI_FLIGHT_CTRL_TIMER, 0.0)) {
                    st = lf_error_set(err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                                      "flight control at t = %.6g s: %s", t, sim->rhs_err.msg);
                    break;
                }
            }
        }
        if (!phase_cycle && brk < INFINITY && t >= brk - 1e-12) {
            st = lfi_ode_reinit(ode, t, y, err); /* restart across the drive discontinuity */
            if (st != LF_OK) {
                break;
            }
            brk_set = NAN;
        }
        double cycle_T = 0.0;
        if (t >= ct.tb_next - 1e-12) {
            double T = t - ct.tb_prev;
            cycle_T = T;
            if (cd && T > 0) {
                double pel = (y[sim->ic + LFI_FLIGHT_C_EEL] - eel_b) / T;
                r->control.max_cycle_elec_power_W = fmax(r->control.max_cycle_elec_power_W, pel);
                eel_b = y[sim->ic + LFI_FLIGHT_C_EEL];
            }
            double Um = (y[LFI_FLIGHT_IU] - ct.yb[LFI_FLIGHT_IU]) / T;
            double Vm = (y[LFI_FLIGHT_Z] - ct.yb[LFI_FLIGHT_Z]) / T;
            double Xm = (y[LFI_FLIGHT_X] - ct.yb[LFI_FLIGHT_X]) / T;
            double Am = (y[LFI_FLIGHT_IAL] - ct.yb[LFI_FLIGHT_IAL]) / T;
            double carry = W > 0 ? (y[LFI_FLIGHT_IFZ] - ct.yb[LFI_FLIGHT_IFZ]) / T / W : 0.0;
            r->max_carry_fraction = ct.ncycles++ ? fmax(r->max_carry_fraction, carry) : carry;
            if (carry >= 1.0 && r->carry_time_s < 0) {
                r->carry_time_s = t;
            }
            r->last_speed_m_s = Um;
            r->last_climb_m_s = Vm;
            int whole_air = ct.cycle_air && sim->mode == LFI_FLIGHT_MODE_AIR;
            int whole_ground = ct.cycle_ground && sim->mode != LFI_FLIGHT_MODE_AIR;
            if (whole_air || whole_ground) {
                ring_push(&ct.ring, Um, Vm, Xm);
            } else {
                ct.ring.n = ct.ring.head = 0;
            }
            if (whole_air && rs.airborne) {
                if (Um < fd->stall_speed_m_s) {
                    finish(r, LF_OUT_STALL, t,
                           "stalled: the cycle-mean airspeed fell to %.2f m/s (below %.2f m/s) "
                           "at t = %.3f s",
                           Um, fd->stall_speed_m_s, t);
                    rs.done = 1;
                } else if (Um > fd->speed_limit_m_s) {
                    finish(r, LF_OUT_DIVERGED, t,
                           "diverged: the cycle-mean airspeed reached %.1f m/s (limit %.1f m/s) "
                           "at t = %.3f s",
                           Um, fd->speed_limit_m_s, t);
                    rs.done = 1;
                }
                ct.alpha_count = fabs(Am) > fd->stall_alpha_rad ? ct.alpha_count + 1 : 0;
                if (!rs.done && ct.alpha_count >= fd->steady_cycles) {
                    finish(r, LF_OUT_STALL, t,
                           "stalled: the cycle-mean body angle of attack stayed beyond %.0f deg "
                           "(%.1f deg) for %d cycles, until t = %.3f s",
                           fd->stall_alpha_rad * 180 / LFI_FLIGHT_PI, Am * 180 / LFI_FLIGHT_PI,
                           ct.alpha_count, t);
                    rs.done = 1;
                }
            }
            if (!rs.done && ct.ring.n >= ct.ring.cap) {
                int settled = spread(ct.ring.U, ct.ring.n) <= fd->steady_tol_m_s &&
                              spread(ct.ring.V, ct.ring.n) <= fd->steady_tol_m_s;
                if (settled && whole_air && rs.airborne && !rs.recorded) {
                    if (!r->steady.reached) {
                        r->steady.reached = 1;
                        r->steady.time_s = t;
                    }
                    r->steady.speed_m_s = mean_of(ct.ring.U, ct.ring.n);
                    r->steady.climb_rate_m_s = mean_of(ct.ring.V, ct.ring.n);
                    r->steady.vx_m_s = mean_of(ct.ring.X, ct.ring.n);
                    r->steady.path_angle_rad = atan2(r->steady.climb_rate_m_s, r->steady.vx_m_s);
                    if (o->stop_at_steady) {
                        rs.done = 1;
                    }
                } else if (settled && whole_ground && !rs.ever_airborne) {
                    finish(r, LF_OUT_NO_LIFTOFF, t,
                           "no lift-off: on the ground, steady over %d cycles until t = %.3f s; "
                           "the wings carry at most %.1f %% of the weight (cycle mean)",
                           ct.ring.n, t, 100.0 * r->max_carry_fraction);
                    rs.done = 1;
                } else if (settled && whole_ground && rs.recorded &&
                           sim->mode == LFI_FLIGHT_MODE_SIT) {
                    rs.done = 1; /* at rest after the touchdown */
                }
            }
            ct.flapping = cd && y[sim->ic + LFI_FLIGHT_C_F] > 1e-3;
            cyc_begin(&ct, t, y, sim->mode);
            if (rs.done && rs.last_sample_t < t) {
                push_sample(&rs, t, y);
            }
        }
        if (phase_cycle) {
            sim->ph_next = floor(y[sim->ic + LFI_FLIGHT_C_PH] + 1e-9) + 1.0;
            if (!rs.done) {
                r->control.updates++;
                if (s->hook.update &&
                    s->hook.update(s->hook.ctx, sim, t, y, LFI_FLIGHT_CTRL_CYCLE, cycle_T)) {
                    st = lf_error_set(err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                                      "flight control at t = %.6g s: %s", t, sim->rhs_err.msg);
                    break;
                }
            }
            st = lfi_ode_reinit(ode, t, y, err);
            if (st != LF_OK) {
                break;
            }
            if (brk_set == brk) {
                lfi_ode_set_stop_time(ode, brk, NULL);
            }
        }
    }
    lfi_ode_stats(ode, &r->nsteps, &r->nrhs);
    lfi_ode_free(ode);
    if (cd) {
        lfi_flight_sim_command(sim, t, sim->hold_elev_rad, sim->hold_freq_hz, sim->hold_at_travel,
                               sim->hold_at_fmax, sim->hold_at_power); /* close the last hold */
        r->control.time_elevator_rate_s = y[sim->ic + LFI_FLIGHT_C_TRE];
        r->control.time_frequency_rate_s = y[sim->ic + LFI_FLIGHT_C_TRF];
        r->control.elec_energy_J = y[sim->ic + LFI_FLIGHT_C_EEL];
        if (!isfinite(r->control.frequency_min_hz)) {
            r->control.frequency_min_hz = 0.0;
        }
        sim->cstats = NULL;
    }
    if (st != LF_OK) {
        return st;
    }
    if (rs.last_sample_t < t - 1e-12) {
        push_sample(&rs, t, y);
    }
    r->t_end_s = t;
    for (int i = 0; i < 6; i++) {
        r->final[i] = y[i];
    }
    r->range_m = y[LFI_FLIGHT_X] - x_start;
    r->energy_final_J = lfi_flight_sim_energy(sim, y);
    r->work_aero_J = y[LFI_FLIGHT_WAERO];
    r->work_ground_J = y[LFI_FLIGHT_WGROUND] + rs.work_impact;

    int failed = r->reason[0] != '\0'; /* crash, landing, stall, divergence, no lift-off */
    if (failed) {
        if (r->steady.reached && r->outcome != LF_OUT_NO_LIFTOFF) {
            size_t len = strlen(r->reason);
            snprintf(r->reason + len, sizeof r->reason - len,
                     " (the cycle means had looked steady from t = %.3f s)", r->steady.time_s);
        }
        r->steady.reached = 0;
        r->steady.time_s = 0.0;
    } else if (r->steady.reached) {
        finish(r, LF_OUT_STEADY, r->steady.time_s,
               "steady flight from t = %.3f s: %.2f m/s airspeed, climbing at %.2f m/s "
               "(flight-path angle %.1f deg)",
               r->steady.time_s, r->steady.speed_m_s, r->steady.climb_rate_m_s,
               r->steady.path_angle_rad * 180 / LFI_FLIGHT_PI);
    } else if (isnan(r->last_speed_m_s) &&
               (!rs.ever_airborne || sim->mode == LFI_FLIGHT_MODE_AIR)) {
        /* no cycle boundary reached: no cycle means to quote */
        char cyc[64] = "";
        if (active && d->f_hz > 0) {
            snprintf(cyc, sizeof cyc, "; one flap cycle takes %.3g s", 1.0 / d->f_hz);
        }
        finish(r, rs.ever_airborne ? LF_OUT_TIME_LIMIT : LF_OUT_NO_LIFTOFF, t,
               "%s by t = %.3f s: %s, but no complete flap cycle in %.3g s ([flight] t_end_s%s), "
               "so no cycle-mean airspeed, climb rate or share of the weight carried was "
               "obtained",
               rs.ever_airborne ? "no steady state" : "no lift-off", t,
               rs.ever_airborne ? "still airborne" : "still on the ground", t_end - o->t0_s, cyc);
    } else if (!rs.ever_airborne) {
        finish(r, LF_OUT_NO_LIFTOFF, t,
               "no lift-off by t = %.3f s: the wings carry at most %.1f %% of the weight (cycle "
               "mean)",
               t, 100.0 * r->max_carry_fraction);
    } else if (sim->mode == LFI_FLIGHT_MODE_AIR) {
        finish(r, LF_OUT_TIME_LIMIT, t,
               "no steady state by t = %.3f s: still airborne, the last cycle-mean airspeed is "
               "%.2f m/s and climb rate %.2f m/s (criterion: spread <= %.3g m/s over %d cycles)",
               t, r->last_speed_m_s, r->last_climb_m_s, fd->steady_tol_m_s, fd->steady_cycles);
    } else {
        finish(r, LF_OUT_GROUNDED, t, "on the ground at t = %.3f s", t);
    }
    return LF_OK;
}

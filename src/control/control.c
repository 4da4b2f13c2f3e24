/* SPDX-License-Identifier: MIT */
/* Flight control (docs/control.md): the discrete LQR by Riccati iteration, the period map
 * of the trimmed orbit by central differences of the nonlinear simulation, the closed-loop
 * Floquet multipliers, and the controller a flight runs once per flap cycle (orbit-relative
 * deviations, integral action with conditional integration, actuator limits, sensor noise
 * and delay, the launch sequence). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config/config_internal.h"
#include "control/control_internal.h"
#include "numeric/linalg.h"
#include "ode/ode.h"

#define NX LF_CTRL_NX
#define NU LF_CTRL_NU
#define NP 7 /* plant states of the design model: u, w, q, pitch, height, elevator, frequency */

/* ---- the discrete algebraic Riccati equation ------------------------------------- */

#define DARE_NMAX 16
#define DARE_MMAX 4

lf_status lf_dare(int n, int m, const double *A, const double *B, const double *Q, const double *R,
                  double tol, int max_iter, double *P, double *K, int *iterations, lf_error *err)
{
    if (n < 1 || n > DARE_NMAX || m < 1 || m > DARE_MMAX) {
        return lf_error_set(err, LF_EINVAL,
                            "DARE: %d states and %d inputs (allowed: 1 to %d states, 1 to %d "
                            "inputs)",
                            n, m, DARE_NMAX, DARE_MMAX);
    }
    if (!(tol > 0) || max_iter < 1) {
        return lf_error_set(err, LF_EINVAL,
                            "DARE: tol = %g, max_iter = %d (allowed: tol > 0, max_iter >= 1)", tol,
                            max_iter);
    }
    double BtP[DARE_MMAX * DARE_NMAX], S[DARE_MMAX * DARE_MMAX], BtPA[DARE_MMAX * DARE_NMAX];
    double PA[DARE_NMAX * DARE_NMAX], Pn[DARE_NMAX * DARE_NMAX];
    double col[DARE_MMAX], sol[DARE_MMAX];
    memcpy(P, Q, sizeof(double) * (size_t)(n * n));
    double diff = INFINITY;
    for (int it = 1; it <= max_iter; it++) {
        /* B'P (m x n), S = R + B'PB, B'PA, PA */
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < n; j++) {
                double acc = 0.0;
                for (int k = 0; k < n; k++) {
                    acc += B[k * m + i] * P[k * n + j];
                }
                BtP[i * n + j] = acc;
            }
        }
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < m; j++) {
                double acc = R[i * m + j];
                for (int k = 0; k < n; k++) {
                    acc += BtP[i * n + k] * B[k * m + j];
                }
                S[i * m + j] = acc;
            }
            for (int j = 0; j < n; j++) {
                double acc = 0.0;
                for (int k = 0; k < n; k++) {
                    acc += BtP[i * n + k] * A[k * n + j];
                }
                BtPA[i * n + j] = acc;
            }
        }
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double acc = 0.0;
                for (int k = 0; k < n; k++) {
                    acc += P[i * n + k] * A[k * n + j];
                }
                PA[i * n + j] = acc;
            }
        }
        /* K = S^-1 B'PA, column by column */
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < m; i++) {
                col[i] = BtPA[i * n + j];
            }
            lf_status s = lfi_num_linsolve(m, S, col, sol, 1e-14, NULL, err);
            if (s != LF_OK) {
                return lf_error_set(err, LF_EMODEL,
                                    "DARE: R + B'PB is singular at iteration %d (R must be "
                                    "positive definite)",
                                    it);
            }
            for (int i = 0; i < m; i++) {
                K[i * n + j] = sol[i];
            }
        }
        /* P+ = Q + A'PA - (B'PA)' K */
        double pmax = 0.0;
        diff = 0.0;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double acc = Q[i * n + j];
                for (int k = 0; k < n; k++) {
                    acc += A[k * n + i] * PA[k * n + j];
                }
                for (int k = 0; k < m; k++) {
                    acc -= BtPA[k * n + i] * K[k * n + j];
                }
                Pn[i * n + j] = acc;
            }
        }
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double v = 0.5 * (Pn[i * n + j] + Pn[j * n + i]);
                if (!isfinite(v)) {
                    return lf_error_set(err, LF_EMODEL,
                                        "DARE: the Riccati iteration diverged at iteration %d "
                                        "(the pair (A, B) is not stabilisable?)",
                                        it);
                }
                diff = fmax(diff, fabs(v - P[i * n + j]));
                pmax = fmax(pmax, fabs(v));
                Pn[i * n + j] = v;
            }
        }
        memcpy(P, Pn, sizeof(double) * (size_t)(n * n));
        if (diff <= tol * fmax(1.0, pmax)) {
            if (iterations) {
                *iterations = it;
            }
            /* the gain of the converged P */
            for (int i = 0; i < m; i++) {
                for (int j = 0; j < n; j++) {
                    double acc = 0.0;
                    for (int k = 0; k < n; k++) {
                        acc += B[k * m + i] * P[k * n + j];
                    }
                    BtP[i * n + j] = acc;
                }
            }
            for (int i = 0; i < m; i++) {
                for (int j = 0; j < m; j++) {
                    double acc = R[i * m + j];
                    for (int k = 0; k < n; k++) {
                        acc += BtP[i * n + k] * B[k * m + j];
                    }
                    S[i * m + j] = acc;
                }
            }
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < m; i++) {
                    double acc = 0.0;
                    for (int k = 0; k < n; k++) {
                        acc += BtP[i * n + k] * A[k * n + j];
                    }
                    col[i] = acc;
                }
                lf_status s = lfi_num_linsolve(m, S, col, sol, 1e-14, NULL, err);
                if (s != LF_OK) {
                    return lf_error_set(err, LF_EMODEL, "DARE: R + B'PB is singular at the end");
                }
                for (int i = 0; i < m; i++) {
                    K[i * n + j] = sol[i];
                }
            }
            return LF_OK;
        }
    }
    return lf_error_set(err, LF_EMODEL,
                        "DARE: the Riccati iteration did not converge in %d iterations (last "
                        "change of P %.3g; a closed-loop multiplier near the unit circle, or "
                        "(A, B) not stabilisable)",
                        max_iter, diff);
}

/* ---- validation -------------------------------------------------------------------- */

lf_status lfi_ctrl_validate(const lf_model *m, int with_start, lf_error *err)
{
    const lf_control_def *cd = &m->control;
    if (!cd->enabled) {
        return LF_OK;
    }
    if (!m->flight.aero) {
        return lf_error_set(err, LF_EINVAL,
                            "[control] enabled = on needs [flight] aero = on (a ballistic "
                            "flight has nothing to control)");
    }
    if (!m->tail.enabled) {
        return lf_error_set(err, LF_EINVAL,
                            "[control] enabled = on needs [tail] enabled = on (the elevator is "
                            "the all-moving tail)");
    }
    if (m->drive.schedule == LF_DRIVE_OFF) {
        return lf_error_set(err, LF_EINVAL,
                            "[control] enabled = on needs [drive] schedule = constant or ramp "
                            "(the motor flaps the wings; off holds them still)");
    }
    if (cd->launch_frequency_hz > cd->frequency_max_hz) {
        return lf_error_set(err, LF_EINVAL,
                            "[control] launch_frequency_hz = %g Hz exceeds frequency_max_hz = %g "
                            "Hz (allowed: 0 to frequency_max_hz)",
                            cd->launch_frequency_hz, cd->frequency_max_hz);
    }
    if (with_start && cd->start_on_trim && m->flight.start != LF_START_GIVEN) {
        return lf_error_set(err, LF_EINVAL,
                            "[control] start_on_trim = on needs [flight] start = given (a leap "
                            "or ground start has its own initial state)");
    }
    return LF_OK;
}

/* ---- the simulator with actuators, in free air -------------------------------------- */

/* A flight case of @p m with the actuators on, on the trim @p d (free air, no hook). */
static lf_status free_case(const lf_model *m, const lf_control_design *d, lfi_flight_case *c,
                           lfi_flight_sim *sim, double **y, lf_error *err)
{
    double mass, inertia;
    lf_status s = lfi_flight_vehicle_mass(m, &mass, &inertia, err);
    if (s != LF_OK) {
        return s;
    }
    s = lfi_flight_case_init(c, m, mass, inertia, 0.0, err);
    if (s != LF_OK) {
        lfi_flight_case_free(c);
        return s;
    }
    c->s.ctl = &m->control;
    c->s.elevator_zero_rad = m->tail.incidence_rad;
    c->s.theta_a_offset_rad = d->theta_a_rad - m->wing.theta_a_rad;
    c->s.tail_incidence_rad = d->tail_incidence_rad;
    c->s.airborne_at_start = 1;
    c->s.legs_out_in_air = 0;
    c->s.ground_z_m = -1e9;
    s = lfi_flight_sim_init(sim, &c->s, err);
    if (s != LF_OK) {
        lfi_flight_case_free(c);
        return s;
    }
    *y = calloc((size_t)sim->n, sizeof(double));
    if (!*y) {
        lfi_flight_sim_free(sim);
        lfi_flight_case_free(c);
        return lf_error_set(err, LF_ENOMEM, "control: out of memory for %d states", sim->n);
    }
    return LF_OK;
}

/* The trimmed orbit's state at phase 0 (height 0), actuators at the trim. */
static void orbit_state(const lfi_flight_sim *sim, const lf_control_design *d, double *y)
{
    memset(y, 0, sizeof(double) * (size_t)sim->n);
    y[LFI_FLIGHT_U] = d->trim_x[0];
    y[LFI_FLIGHT_W] = d->trim_x[1];
    y[LFI_FLIGHT_Q] = d->trim_x[2];
    y[LFI_FLIGHT_TH] = d->trim_x[3];
    for (int i = 4; i < d->trim_n && LFI_FLIGHT_NBASE + i - 4 < sim->ic; i++) {
        y[LFI_FLIGHT_NBASE + i - 4] = d->trim_x[i];
    }
    y[sim->ic + LFI_FLIGHT_C_DE] = d->elevator_trim_rad;
    y[sim->ic + LFI_FLIGHT_C_F] = d->frequency_hz;
    y[sim->ic + LFI_FLIGHT_C_PH] = 0.0;
}

static int root_phase(double t, const double *y, double *g, void *user)
{
    (void)t;
    const lfi_flight_sim *sim = user;
    g[0] = y[sim->ic + LFI_FLIGHT_C_PH] - 1.0;
    return 0;
}

/* One flap cycle from phase 0 to 1 under the held commands; *T_s its duration. */
static lf_status one_cycle(lfi_flight_sim *sim, double *y, double rtol, double T_guess, double *T_s,
                           lf_error *err)
{
    y[sim->ic + LFI_FLIGHT_C_PH] = 0.0;
    sim->mode = LFI_FLIGHT_MODE_AIR;
    sim->rhs_failed = 0;
    lfi_ode_opts oo;
    lfi_ode_opts_default(&oo);
    oo.rtol = rtol;
    oo.atol = rtol * 1e-2;
    oo.max_step = T_guess / 20.0;
    oo.max_steps = 500000;
    oo.nroots = 1;
    oo.roots = root_phase;
    lfi_ode *ode = lfi_ode_create(sim->n, lfi_flight_sim_rhs, sim, &oo, 0.0, y, err);
    if (!ode) {
        return err && err->code ? err->code : LF_ESOLVER;
    }
    double t = 0.0;
    int ev = -1, evs[1] = {0};
    lf_status s = lfi_ode_advance(ode, 4.0 * T_guess, &t, y, &ev, evs, err);
    lfi_ode_free(ode);
    if (s != LF_OK) {
        if (sim->rhs_failed) {
            return lf_error_set(err, sim->rhs_err.code ? sim->rhs_err.code : LF_ESOLVER,
                                "control: a flap cycle of the design model at t = %.6g s: %s", t,
                                sim->rhs_err.msg);
        }
        return s;
    }
    if (ev < 0) {
        return lf_error_set(err, LF_EMODEL,
                            "control: the flap phase did not complete a cycle within %.3g s "
                            "(4 periods of the trim)",
                            4.0 * T_guess);
    }
    *T_s = t;
    return LF_OK;
}

/* The plant state (u, w, q, pitch, height, elevator, frequency) of y. */
static void plant_of(const lfi_flight_sim *sim, const double *y, double *x)
{
    x[0] = y[LFI_FLIGHT_U];
    x[1] = y[LFI_FLIGHT_W];
    x[2] = y[LFI_FLIGHT_Q];
    x[3] = y[LFI_FLIGHT_TH];
    x[4] = y[LFI_FLIGHT_Z];
    x[5] = y[sim->ic + LFI_FLIGHT_C_DE];
    x[6] = y[sim->ic + LFI_FLIGHT_C_F];
}

static double *plant_ptr(lfi_flight_sim *sim, double *y, int j)
{
    static const int base[5] = {LFI_FLIGHT_U, LFI_FLIGHT_W, LFI_FLIGHT_Q, LFI_FLIGHT_TH,
                                LFI_FLIGHT_Z};
    return j < 5 ? &y[base[j]] : &y[sim->ic + (j == 5 ? LFI_FLIGHT_C_DE : LFI_FLIGHT_C_F)];
}

static void sort_desc(double *v, int n)
{
    for (int i = 1; i < n; i++) {
        double x = v[i];
        int j = i - 1;
        while (j >= 0 && v[j] < x) {
            v[j + 1] = v[j];
            j--;
        }
        v[j + 1] = x;
    }
}

static lf_status eig_abs(int n, const double *A, double *out, lf_error *err)
{
    double re[LF_CTRL_MAX_CL], im[LF_CTRL_MAX_CL];
    lf_status s = lfi_num_eig_nonsym(n, A, re, im, err);
    if (s != LF_OK) {
        return s;
    }
    for (int i = 0; i < n; i++) {
        out[i] = hypot(re[i], im[i]);
    }
    sort_desc(out, n);
    return LF_OK;
}

/* ---- the control law ---------------------------------------------------------------- */

/* Commands from the measured state ym (u, w, q, pitch, height), the actuator states, the
 * integrators xi and the power cap: out = trim - K [deviation; xi], saturated; the
 * integrators advanced by one trim period of the error, frozen where that would push a
 * saturated input further (conditional integration). flags: 1 travel, 2 f_max, 4 power. */
static void ctrl_law(const lf_control_def *cd, const lf_control_design *d, const double xi[2],
                     double z_ref, const double ym[5], double de, double f, double fcap_hz,
                     double out[2], int *flags, double xi_next[2])
{
    double dx[NX] = {ym[0] - d->x0[0],
                     ym[1] - d->x0[1],
                     ym[2] - d->x0[2],
                     ym[3] - d->x0[3],
                     ym[4] - z_ref,
                     de - d->elevator_trim_rad,
                     f - d->frequency_hz,
                     xi[0],
                     xi[1]};
    double v[NU] = {d->elevator_trim_rad, d->frequency_hz};
    for (int j = 0; j < NU; j++) {
        for (int i = 0; i < NX; i++) {
            v[j] -= d->K[j * NX + i] * dx[i];
        }
    }
    double e = fmin(fmax(v[0], cd->elevator_min_rad), cd->elevator_max_rad);
    double cap = fmin(cd->frequency_max_hz, fcap_hz);
    double fc = fmin(fmax(v[1], 0.0), cap);
    *flags = 0;
    if (e != v[0]) {
        *flags |= 1;
    }
    if (v[1] > cap) {
        *flags |= cd->frequency_max_hz <= fcap_hz ? 2 : 4;
    }
    out[0] = e;
    out[1] = fc;
    double excess[NU] = {v[0] - e, v[1] - fc};
    double inc[2] = {d->period_s * (hypot(ym[0], ym[1]) - d->speed_ref_m_s),
                     d->period_s * (ym[4] - z_ref)};
    for (int i = 0; i < 2; i++) {
        int freeze = 0;
        for (int j = 0; j < NU; j++) {
            if (excess[j] != 0.0 && -d->K[j * NX + NP + i] * inc[i] * excess[j] > 0.0) {
                freeze = 1;
            }
        }
        xi_next[i] = xi[i] + (freeze ? 0.0 : inc[i]);
    }
}

/* ---- design --------------------------------------------------------------------------- */

static void manual_gains(const lf_control_def *cd, const lf_control_design *d, double *K)
{
    memset(K, 0, sizeof(double) * NU * NX);
    double cu = d->x0[0] / d->speed_ref_m_s, cw = d->x0[1] / d->speed_ref_m_s;
    K[0 * NX + 0] = cd->k_elevator_speed * cu;
    K[0 * NX + 1] = cd->k_elevator_speed * cw;
    K[0 * NX + 2] = cd->k_elevator_rate;
    K[0 * NX + 3] = cd->k_elevator_pitch;
    K[1 * NX + 0] = cd->k_frequency_speed * cu;
    K[1 * NX + 1] = cd->k_frequency_speed * cw;
    K[1 * NX + 4] = cd->k_frequency_height;
    K[1 * NX + 7] = cd->k_frequency_int_speed;
    K[1 * NX + 8] = cd->k_frequency_int_height;
}

lf_status lf_control_design_run(const lf_model *m, lf_control_design *d, lf_error *err)
{
    memset(d, 0, sizeof *d);
    lf_status s = lfi_flight_validate(m, 0, err);
    if (s != LF_OK) {
        return s;
    }
    const lf_control_def *cd = &m->control;
    lf_trim_result *tr = malloc(sizeof *tr);
    if (!tr) {
        return lf_error_set(err, LF_ENOMEM, "control: out of memory for the trim");
    }
    s = lf_trim_run(m, tr, err);
    if (s != LF_OK) {
        lf_status code = s;
        if (tr->reason[0]) {
            lf_error_set(err, LF_EMODEL,
                         "control: the [trim] orbit the controller is designed about was not "
                         "found: %s",
                         tr->reason);
            code = LF_EMODEL;
        }
        free(tr);
        return code;
    }
    d->frequency_hz = tr->frequency_hz;
    d->tail_incidence_rad = tr->tail_incidence_rad;
    d->theta_a_rad = tr->theta_a_rad;
    d->elevator_trim_rad = tr->tail_incidence_rad - m->tail.incidence_rad;
    d->period_s = tr->period_s;
    d->trim_n = tr->nstates;
    memcpy(d->trim_x, tr->x0, sizeof(double) * (size_t)tr->nstates);
    d->trim_max_abs_multiplier = tr->max_abs_multiplier;
    for (int i = 0; i < 4; i++) {
        d->x0[i] = tr->x0[i];
    }
    d->speed_ref_m_s = hypot(tr->x0[0], tr->x0[1]);
    free(tr);
    if (!(d->frequency_hz > 0) || d->frequency_hz > cd->frequency_max_hz) {
        return lf_error_set(err, LF_EMODEL,
                            "control: the trim flaps at %.4g Hz, beyond [control] "
                            "frequency_max_hz = %g Hz (the motor cannot hold the orbit)",
                            d->frequency_hz, cd->frequency_max_hz);
    }
    if (d->elevator_trim_rad < cd->elevator_min_rad ||
        d->elevator_trim_rad > cd->elevator_max_rad) {
        return lf_error_set(
            err, LF_EMODEL,
            "control: the trim needs an elevator deflection of %.2f deg (tail "
            "incidence %.2f deg), outside the travel [%.1f, %.1f] deg",
            d->elevator_trim_rad * LFI_FLIGHT_RAD2DEG, d->tail_incidence_rad * LFI_FLIGHT_RAD2DEG,
            cd->elevator_min_rad * LFI_FLIGHT_RAD2DEG, cd->elevator_max_rad * LFI_FLIGHT_RAD2DEG);
    }

    /* the period map by central differences of one cycle of the nonlinear simulation */
    lfi_flight_case c;
    lfi_flight_sim sim;
    double *y;
    s = free_case(m, d, &c, &sim, &y, err);
    if (s != LF_OK) {
        return s;
    }
    double *y0 = malloc(sizeof(double) * (size_t)sim.n);
    if (!y0) {
        free(y);
        lfi_flight_sim_free(&sim);
        lfi_flight_case_free(&c);
        return lf_error_set(err, LF_ENOMEM, "control: out of memory");
    }
    orbit_state(&sim, d, y0);
    const double rtol = fmax(m->trim.rtol, 1e-12);
    const double eta = 1e-4;
    const double scale[NP + NU] = {
        d->speed_ref_m_s, d->speed_ref_m_s, 1.0, 0.1, 1.0, 0.05, d->frequency_hz, 0.05,
        d->frequency_hz};
    double T;
    for (int j = 0; j < NP + NU && s == LF_OK; j++) {
        double h = eta * scale[j], xp[NP], xm[NP];
        for (int side = 0; side < 2 && s == LF_OK; side++) {
            double sg = side == 0 ? 1.0 : -1.0;
            memcpy(y, y0, sizeof(double) * (size_t)sim.n);
            sim.hold_elev_rad = d->elevator_trim_rad;
            sim.hold_freq_hz = d->frequency_hz;
            if (j < NP) {
                *plant_ptr(&sim, y, j) += sg * h;
            } else if (j == NP) {
                sim.hold_elev_rad += sg * h;
            } else {
                sim.hold_freq_hz += sg * h;
            }
            s = one_cycle(&sim, y, rtol, d->period_s, &T, err);
            plant_of(&sim, y, side == 0 ? xp : xm);
        }
        for (int i = 0; i < NP && s == LF_OK; i++) {
            double g = (xp[i] - xm[i]) / (2.0 * h);
            if (j < NP) {
                d->phi[i * NX + j] = g;
            } else {
                d->gamma[i * NU + (j - NP)] = g;
            }
        }
    }
    free(y0);
    free(y);
    lfi_flight_sim_free(&sim);
    lfi_flight_case_free(&c);
    if (s != LF_OK) {
        return s;
    }
    double phi7[NP * NP];
    for (int i = 0; i < NP; i++) {
        for (int j = 0; j < NP; j++) {
            phi7[i * NP + j] = d->phi[i * NX + j];
        }
    }
    s = eig_abs(NP, phi7, d->open_mult_abs, err);
    if (s != LF_OK) {
        return s;
    }
    /* integrators: xi_V += T (u0 du + w0 dw) / V0, xi_z += T dz */
    double Tp = d->period_s;
    d->phi[7 * NX + 0] = Tp * d->x0[0] / d->speed_ref_m_s;
    d->phi[7 * NX + 1] = Tp * d->x0[1] / d->speed_ref_m_s;
    d->phi[7 * NX + 7] = 1.0;
    d->phi[8 * NX + 4] = Tp;
    d->phi[8 * NX + 8] = 1.0;

    if (cd->gains == LF_GAINS_MANUAL) {
        manual_gains(cd, d, d->K);
        d->riccati_iterations = 0;
    } else {
        /* Bryson weights, sampled over one period: Q_d = Q T, R_d = R T */
        double q[NX] = {cd->lqr_speed_m_s,
                        cd->lqr_speed_m_s,
                        cd->lqr_rate_rad_s,
                        cd->lqr_pitch_rad,
                        cd->lqr_height_m,
                        0.0,
                        0.0,
                        cd->lqr_int_speed_m,
                        cd->lqr_int_height_m_s};
        double Q[NX * NX] = {0}, R[NU * NU] = {0}, P[NX * NX];
        for (int i = 0; i < NX; i++) {
            Q[i * NX + i] = q[i] > 0 ? Tp / (q[i] * q[i]) : 0.0;
        }
        R[0] = Tp / (cd->lqr_elevator_rad * cd->lqr_elevator_rad);
        R[3] = Tp / (cd->lqr_frequency_hz * cd->lqr_frequency_hz);
        s = lf_dare(NX, NU, d->phi, d->gamma, Q, R, 1e-12, 200000, P, d->K, &d->riccati_iterations,
                    err);
        if (s != LF_OK) {
            return s;
        }
    }
    double acl[NX * NX];
    for (int i = 0; i < NX; i++) {
        for (int j = 0; j < NX; j++) {
            double g = 0.0;
            for (int k = 0; k < NU; k++) {
                g += d->gamma[i * NU + k] * d->K[k * NX + j];
            }
            acl[i * NX + j] = d->phi[i * NX + j] - g;
        }
    }
    return eig_abs(NX, acl, d->design_mult_abs, err);
}

/* ---- closed-loop Floquet ------------------------------------------------------------- */

lf_status lf_control_floquet(const lf_model *m, const lf_control_design *d, double *mult_abs,
                             int *n_out, lf_error *err)
{
    *n_out = 0;
    lfi_flight_case c;
    lfi_flight_sim sim;
    double *y;
    lf_status s = free_case(m, d, &c, &sim, &y, err);
    if (s != LF_OK) {
        return s;
    }
    int nw = sim.ic - LFI_FLIGHT_NBASE;
    int n = NP + nw + 2;
    if (n > LF_CTRL_MAX_CL) {
        free(y);
        lfi_flight_sim_free(&sim);
        lfi_flight_case_free(&c);
        return lf_error_set(err, LF_EINVAL,
                            "control: %d closed-loop states (%d wing states) exceed the %d the "
                            "closed-loop Floquet analysis holds",
                            n, nw, LF_CTRL_MAX_CL);
    }
    double *y0 = malloc(sizeof(double) * (size_t)sim.n);
    double *J = malloc(sizeof(double) * (size_t)(n * n));
    if (!y0 || !J) {
        free(y0);
        free(J);
        free(y);
        lfi_flight_sim_free(&sim);
        lfi_flight_case_free(&c);
        return lf_error_set(err, LF_ENOMEM, "control: out of memory");
    }
    orbit_state(&sim, d, y0);
    const double rtol = fmax(m->trim.rtol, 1e-12), eta = 1e-4;
    for (int j = 0; j < n && s == LF_OK; j++) {
        double outp[LF_CTRL_MAX_CL], outm[LF_CTRL_MAX_CL];
        double h;
        if (j < NP) {
            const double sc[NP] = {d->speed_ref_m_s, d->speed_ref_m_s, 1.0, 0.1, 1.0, 0.05,
                                   d->frequency_hz};
            h = eta * sc[j];
        } else if (j < NP + nw) {
            h = eta;
        } else {
            h = eta * d->period_s;
        }
        for (int side = 0; side < 2 && s == LF_OK; side++) {
            double sg = side == 0 ? 1.0 : -1.0, xi[2] = {0.0, 0.0};
            memcpy(y, y0, sizeof(double) * (size_t)sim.n);
            if (j < NP) {
                *plant_ptr(&sim, y, j) += sg * h;
            } else if (j < NP + nw) {
                y[LFI_FLIGHT_NBASE + j - NP] += sg * h;
            } else {
                xi[j - NP - nw] += sg * h;
            }
            double ym[5] = {y[LFI_FLIGHT_U], y[LFI_FLIGHT_W], y[LFI_FLIGHT_Q], y[LFI_FLIGHT_TH],
                            y[LFI_FLIGHT_Z]},
                   cmd[2], xin[2];
            int flags;
            ctrl_law(&m->control, d, xi, 0.0, ym, y[sim.ic + LFI_FLIGHT_C_DE],
                     y[sim.ic + LFI_FLIGHT_C_F], INFINITY, cmd, &flags, xin);
            sim.hold_elev_rad = cmd[0];
            sim.hold_freq_hz = cmd[1];
            double T;
            s = one_cycle(&sim, y, rtol, d->period_s, &T, err);
            double *o = side == 0 ? outp : outm;
            double x7[NP];
            plant_of(&sim, y, x7);
            for (int i = 0; i < NP; i++) {
                o[i] = x7[i];
            }
            for (int i = 0; i < nw; i++) {
                o[NP + i] = y[LFI_FLIGHT_NBASE + i];
            }
            o[NP + nw] = xin[0];
            o[NP + nw + 1] = xin[1];
        }
        for (int i = 0; i < n && s == LF_OK; i++) {
            J[i * n + j] = (outp[i] - outm[i]) / (2.0 * h);
        }
    }
    if (s == LF_OK) {
        s = eig_abs(n, J, mult_abs, err);
        if (s == LF_OK) {
            *n_out = n;
        }
    }
    free(J);
    free(y0);
    free(y);
    lfi_flight_sim_free(&sim);
    lfi_flight_case_free(&c);
    return s;
}

/* ---- the controller of a flight ------------------------------------------------------- */

static double gauss(lfi_sweep_rng *r)
{
    double u1 = 1.0 - lfi_sweep_rng_uniform(r), u2 = lfi_sweep_rng_uniform(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * LFI_FLIGHT_PI * u2);
}

/* The readings of u, w, q, pitch, height at y. */
static void measure(lfi_ctrl *k, const double *y, double ym[5])
{
    const lf_control_def *cd = k->cd;
    double V = hypot(y[LFI_FLIGHT_U], y[LFI_FLIGHT_W]);
    double sV = 1.0;
    if (cd->airspeed_noise_m_s > 0 && V > 1e-6) {
        sV = fmax(V + cd->airspeed_noise_m_s * gauss(&k->rng), 0.0) / V;
    }
    ym[0] = y[LFI_FLIGHT_U] * sV;
    ym[1] = y[LFI_FLIGHT_W] * sV;
    ym[2] = y[LFI_FLIGHT_Q] + cd->gyro_bias_rad_s +
            (cd->gyro_noise_rad_s > 0 ? cd->gyro_noise_rad_s * gauss(&k->rng) : 0.0);
    ym[3] = y[LFI_FLIGHT_TH] +
            (cd->attitude_noise_rad > 0 ? cd->attitude_noise_rad * gauss(&k->rng) : 0.0);
    ym[4] = y[LFI_FLIGHT_Z] + (cd->height_noise_m > 0 ? cd->height_noise_m * gauss(&k->rng) : 0.0);
}

static void issue(lfi_ctrl *k, lfi_flight_sim *sim, double t, const double cmd[2], int flags)
{
    double ta = t + k->cd->delay_s;
    if (k->cd->command_rate_hz > 0) {
        /* the servo and the motor controller take commands at their sample instants */
        double n = ceil(ta * k->cd->command_rate_hz - 1e-9);
        ta = n / k->cd->command_rate_hz;
    }
    if (ta > t) {
        if (sim->pend_t < INFINITY) {
            /* the previous command has not acted yet: it acts now */
            lfi_flight_sim_command(sim, t, sim->pend_elev_rad, sim->pend_freq_hz,
                                   sim->pend_flags & 1, (sim->pend_flags >> 1) & 1,
                                   (sim->pend_flags >> 2) & 1);
        }
        sim->pend_t = ta;
        sim->pend_elev_rad = cmd[0];
        sim->pend_freq_hz = cmd[1];
        sim->pend_flags = flags;
    } else {
        lfi_flight_sim_command(sim, t, cmd[0], cmd[1], flags & 1, (flags >> 1) & 1,
                               (flags >> 2) & 1);
    }
}

/* Integrators that make the law's output equal the actuators' positions u_act now. */
static void bumpless(lfi_ctrl *k, const double ym[5], const double u_act[2])
{
    const lf_control_design *d = &k->d;
    /* the law's unsaturated output without integrators */
    double v[2] = {d->elevator_trim_rad, d->frequency_hz};
    double dx[NP] = {ym[0] - d->x0[0],          ym[1] - d->x0[1],   ym[2] - d->x0[2],
                     ym[3] - d->x0[3],          ym[4] - k->z_ref_m, u_act[0] - d->elevator_trim_rad,
                     u_act[1] - d->frequency_hz};
    for (int j = 0; j < NU; j++) {
        for (int i = 0; i < NP; i++) {
            v[j] -= d->K[j * NX + i] * dx[i];
        }
    }
    /* K_xi xi = v - u_act */
    double Kx[4] = {d->K[0 * NX + 7], d->K[0 * NX + 8], d->K[1 * NX + 7], d->K[1 * NX + 8]};
    double b[2] = {v[0] - u_act[0], v[1] - u_act[1]}, xi[2];
    if (lfi_num_linsolve(2, Kx, b, xi, 1e-10, NULL, NULL) == LF_OK) {
        k->xi[0] = xi[0];
        k->xi[1] = xi[1];
        return;
    }
    /* a singular integral block (e.g. manual gains with integrators on one input only):
     * each input's largest integral gain takes that input's excess */
    k->xi[0] = k->xi[1] = 0.0;
    for (int j = 0; j < NU; j++) {
        int i = fabs(Kx[j * 2]) >= fabs(Kx[j * 2 + 1]) ? 0 : 1;
        if (Kx[j * 2 + i] != 0.0 && k->xi[i] == 0.0) {
            k->xi[i] = b[j] / Kx[j * 2 + i];
        }
    }
}

/* One step of the capture mode (capture = on): returns 1 when the airspeed is within
 * capture_speed_tol_m_s of the orbit's and the climb rate within capture_climb_tol_m_s of 0
 * (the loops engage now); otherwise the commands: the elevator holds the pitch
 * theta* + capture_pitch_rad with the law's own pitch and rate gains,
 *     de = de* - K_e,theta (theta - theta* - capture_pitch) - K_e,q (q - q*),
 * and the motor runs at capture_frequency_hz (0: frequency_max_hz) under the power cap. */
static int capture_step(lfi_ctrl *k, const double *y, const double ym[5], double fcap_hz,
                        double cmd[2], int *flags)
{
    const lf_control_def *cd = k->cd;
    const lf_control_design *d = &k->d;
    double V = hypot(ym[0], ym[1]);
    double th = y[LFI_FLIGHT_TH];
    double climb = y[LFI_FLIGHT_U] * sin(th) - y[LFI_FLIGHT_W] * cos(th);
    if (fabs(V - d->speed_ref_m_s) <= cd->capture_speed_tol_m_s &&
        fabs(climb) <= cd->capture_climb_tol_m_s) {
        return 1;
    }
    double v = d->elevator_trim_rad -
               d->K[0 * NX + 3] * (ym[3] - d->x0[3] - cd->capture_pitch_rad) -
               d->K[0 * NX + 2] * (ym[2] - d->x0[2]);
    double e = fmin(fmax(v, cd->elevator_min_rad), cd->elevator_max_rad);
    double fwant = cd->capture_frequency_hz > 0 ? cd->capture_frequency_hz : cd->frequency_max_hz;
    double cap = fmin(cd->frequency_max_hz, fcap_hz);
    double f = fmin(fwant, cap);
    *flags = (e != v ? 1 : 0) | (fwant >= cap ? (cd->frequency_max_hz <= fcap_hz ? 2 : 4) : 0);
    cmd[0] = e;
    cmd[1] = f;
    return 0;
}

static int hook_update(void *ctx, lfi_flight_sim *sim, double t, const double *y, int event,
                       double cycle_s)
{
    lfi_ctrl *k = ctx;
    const lf_control_def *cd = k->cd;
    const lf_control_design *d = &k->d;
    if (event == LFI_FLIGHT_CTRL_START) {
        k->stats = sim->cstats;
        k->eel_prev_J = y[sim->ic + LFI_FLIGHT_C_EEL];
    }
    double fcap = INFINITY;
    if (event == LFI_FLIGHT_CTRL_CYCLE && cycle_s > 0) {
        /* the power limit: P_elec ~ f^3 at the flight state, from the last cycle's mean
         * power and mean frequency (one flap cycle in cycle_s: f_mean = 1 / cycle_s) */
        double pel = (y[sim->ic + LFI_FLIGHT_C_EEL] - k->eel_prev_J) / cycle_s;
        if (pel > 0) {
            fcap = cbrt(cd->power_max_W / pel) / cycle_s;
        }
        k->eel_prev_J = y[sim->ic + LFI_FLIGHT_C_EEL];
    }
    if (!k->motor_on && t >= k->drive_t0_s - 1e-12) {
        k->motor_on = 1;
    }
    /* once per flap cycle; when the motor stands (no cycle ends) a watchdog of two trim
     * periods keeps the loop running */
    int law_now = k->engaged && (event == LFI_FLIGHT_CTRL_CYCLE ||
                                 (event == LFI_FLIGHT_CTRL_TIMER && t >= k->watchdog_t_s - 1e-12));
    double ym[5];
    int engage_now = !k->engaged && t >= k->engage_t_s - 1e-12;
    if (engage_now && cd->capture) {
        /* capture: the loops engage only once airspeed and climb are near the orbit's */
        int first = !k->capturing;
        k->capturing = 1;
        engage_now = 0;
        if (first || event == LFI_FLIGHT_CTRL_CYCLE ||
            (event == LFI_FLIGHT_CTRL_TIMER && t >= k->watchdog_t_s - 1e-12)) {
            measure(k, y, ym);
            double cmd[2];
            int flags;
            if (capture_step(k, y, ym, fcap, cmd, &flags)) {
                engage_now = 1;
            } else {
                issue(k, sim, t, cmd, flags);
                k->watchdog_t_s = t + 2.0 * d->period_s;
            }
        }
    }
    if (engage_now) {
        k->engaged = 1;
        k->capturing = 0;
        measure(k, y, ym);
        k->z_ref_m = ym[4];
        k->xi[0] = k->xi[1] = 0.0;
        if (k->bumpless) {
            double u_act[2] = {y[sim->ic + LFI_FLIGHT_C_DE], y[sim->ic + LFI_FLIGHT_C_F]};
            bumpless(k, ym, u_act);
        }
        if (k->stats) {
            k->stats->engage_time_s = t;
        }
        law_now = 1;
    } else if (law_now) {
        measure(k, y, ym);
    }
    if (law_now) {
        double cmd[2], xin[2];
        int flags;
        ctrl_law(cd, d, k->xi, k->z_ref_m, ym, y[sim->ic + LFI_FLIGHT_C_DE],
                 y[sim->ic + LFI_FLIGHT_C_F], fcap, cmd, &flags, xin);
        k->xi[0] = xin[0];
        k->xi[1] = xin[1];
        issue(k, sim, t, cmd, flags);
    } else if (!k->engaged && !k->capturing) {
        double f = k->motor_on ? k->f_launch_hz : 0.0;
        lfi_flight_sim_command(sim, t, k->elev_launch_rad, f, 0, f >= cd->frequency_max_hz, 0);
    }
    double next = INFINITY;
    if (!k->motor_on && k->drive_t0_s > t) {
        next = k->drive_t0_s;
    }
    if (!k->engaged && k->engage_t_s > t && k->engage_t_s < next) {
        next = k->engage_t_s;
    }
    if (k->engaged && law_now) {
        k->watchdog_t_s = t + 2.0 * d->period_s;
    }
    if ((k->engaged || k->capturing) && k->watchdog_t_s < next) {
        next = k->watchdog_t_s;
    }
    sim->ctl_timer_t = next;
    sim->ctl_mode = k->engaged ? 1 : (k->capturing ? 2 : 0);
    return 0;
}

lf_status lfi_ctrl_attach(const lf_model *m, lfi_flight_case *c, lfi_ctrl *k, lf_error *err)
{
    memset(k, 0, sizeof *k);
    const lf_control_def *cd = &m->control;
    k->cd = cd;
    lf_status s = lf_control_design_run(m, &k->d, err);
    if (s != LF_OK) {
        return s;
    }
    k->rng.state = lfi_sweep_fnv1a(LFI_SWEEP_FNV_OFFSET, &cd->seed, sizeof cd->seed);
    k->f_launch_hz = cd->launch_frequency_hz > 0 ? cd->launch_frequency_hz : k->d.frequency_hz;
    k->elev_launch_rad =
        fmin(fmax(k->d.elevator_trim_rad + cd->launch_elevator_rad, cd->elevator_min_rad),
             cd->elevator_max_rad);
    c->s.ctl = cd;
    c->s.elevator_zero_rad = m->tail.incidence_rad;
    c->s.theta_a_offset_rad = k->d.theta_a_rad - m->wing.theta_a_rad;
    /* the stance: [drive] at the launch frequency, the elevator held */
    c->s.tail_incidence_rad = m->tail.incidence_rad + k->elev_launch_rad;
    c->s.drive.f_hz = k->f_launch_hz;
    c->s.hook.ctx = k;
    c->s.hook.update = hook_update;
    return LF_OK;
}

void lfi_ctrl_init_state(lfi_ctrl *k, const lf_model *m, lfi_flight_sim *sim, double t0, double *y)
{
    const lf_control_def *cd = k->cd;
    const lf_control_design *d = &k->d;
    const lfi_flight_drive *dr = &sim->s.drive;
    double *yc = y + sim->ic;
    memset(yc, 0, sizeof(double) * LFI_FLIGHT_C_N);
    yc[LFI_FLIGHT_C_DE] = k->elev_launch_rad;
    k->drive_t0_s = dr->t0_s;
    k->engage_t_s = t0 + cd->engage_delay_s;
    k->bumpless = m->flight.start == LF_START_LEAP || cd->engage_delay_s > 0;
    if (m->flight.start == LF_START_GIVEN && cd->start_on_trim) {
        /* on the trimmed orbit at phase 0, perturbed */
        double x = y[LFI_FLIGHT_X], z = y[LFI_FLIGHT_Z];
        memset(y, 0, sizeof(double) * (size_t)sim->n);
        orbit_state(sim, d, y);
        y[LFI_FLIGHT_X] = x;
        y[LFI_FLIGHT_Z] = z;
        double V = hypot(y[LFI_FLIGHT_U], y[LFI_FLIGHT_W]);
        if (V > 0) {
            double sc = (V + cd->perturb_speed_m_s) / V;
            y[LFI_FLIGHT_U] *= sc;
            y[LFI_FLIGHT_W] *= sc;
        }
        y[LFI_FLIGHT_TH] += cd->perturb_pitch_rad;
        y[LFI_FLIGHT_Q] += cd->perturb_q_rad_s;
        k->drive_t0_s = t0; /* the motor runs at the trim from the start */
        k->f_launch_hz = d->frequency_hz;
        k->elev_launch_rad = d->elevator_trim_rad;
    } else if (isfinite(dr->t0_s) && dr->t0_s < t0) {
        /* the motor was started in the stance at the launch frequency: its phase now */
        yc[LFI_FLIGHT_C_F] = k->f_launch_hz;
        yc[LFI_FLIGHT_C_PH] = (t0 - dr->t0_s) * k->f_launch_hz;
        k->drive_t0_s = dr->t0_s;
    }
    sim->hold_elev_rad = yc[LFI_FLIGHT_C_DE];
    sim->hold_freq_hz = yc[LFI_FLIGHT_C_F];
}

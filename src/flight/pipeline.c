/* SPDX-License-Identifier: MIT */
/* The pipeline design -> leap -> flight (lf_pipeline_run), the hand-over from
 * the leg to the wings, the flight-case preparation and the cross-field
 * validation of the flight sections. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config/config_internal.h"
#include "control/control_internal.h"
#include "flight/fl_case.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"

#define RAD2DEG LFI_FLIGHT_RAD2DEG

/* ---- validation ---------------------------------------------------------------- */

lf_status lf_flight_validate(const lf_model *m, lf_error *err)
{
    return lfi_flight_validate(m, 1, err);
}

/* Samples a flight of @p t_end_s at spacing @p dt_s produces: at most LF_FLIGHT_MAX_SAMPLES. */
static lf_status check_sample_count(const char *what, double dt_s, double t_end_s, lf_error *err)
{
    double n = t_end_s / dt_s;
    if (!(n <= LF_FLIGHT_MAX_SAMPLES)) {
        return lf_error_set(err, LF_EINVAL,
                            "%s = %g s over [flight] t_end_s = %g s gives %.3g samples (allowed: "
                            "at most %g samples, t_end_s / spacing <= %g): raise the spacing",
                            what, dt_s, t_end_s, n, (double)LF_FLIGHT_MAX_SAMPLES,
                            (double)LF_FLIGHT_MAX_SAMPLES);
    }
    return LF_OK;
}

lf_status lfi_flight_validate(const lf_model *m, int with_start, lf_error *err)
{
    if (!m) {
        return lf_error_set(err, LF_EINVAL, "flight: the model is NULL");
    }
    const lf_flight_def *fd = &m->flight;
    const lf_tail_def *td = &m->tail;
    const lf_drive_def *dd = &m->drive;
    const lf_trim_def *tr = &m->trim;
    const lf_run_def *rn = &m->run;
    /* every field against its table row first: the enums are used as indices below */
    const lf_param_table *const tabs[] = {&lf_flight_table, &lf_tail_table, &lf_drive_table,
                                          &lf_trim_table,   &lf_run_table,  &lf_control_table};
    const void *const defs[] = {fd, td, dd, tr, rn, &m->control};
    for (size_t i = 0; i < sizeof tabs / sizeof tabs[0]; i++) {
        lf_status s = lfi_cfg_check_struct(tabs[i], defs[i], err);
        if (s != LF_OK) {
            return s;
        }
    }
    if (with_start) {
        lf_status s = check_sample_count("[flight] output_dt_s", fd->output_dt_s, fd->t_end_s, err);
        if (s != LF_OK) {
            return s;
        }
    }
    if (!fd->aero && dd->schedule != LF_DRIVE_OFF) {
        /* ballistic, but the drive still sets the flap cycles the flight is measured over */
        lf_status s = lfi_cfg_check_value(&lf_wing_table, "frequency_hz", m->wing.frequency_hz,
                                          "[wing] frequency_hz", err);
        if (s != LF_OK) {
            return s;
        }
    }
    if (fd->aero) {
        lf_status s = lf_wing_validate(&m->wing, &m->air, &m->mst, err);
        if (s != LF_OK) {
            return s;
        }
        if (with_start && !m->mst.dynamic_stall && fd->start != LF_START_GIVEN) {
            return lf_error_set(err, LF_EINVAL,
                                "[flight] start = %s needs [mst] dynamic_stall = on: the vehicle "
                                "starts at rest (airspeed 0) and DeLaurier's small-angle MST "
                                "divides by the airspeed (spec pitfall P15); use start = given "
                                "with speed0_m_s > 0 for dynamic_stall = off",
                                fd->start == LF_START_LEAP ? "leap" : "ground");
        }
        if (with_start && fd->start == LF_START_GIVEN && !m->mst.dynamic_stall &&
            fd->speed0_m_s <= 0) {
            return lf_error_set(err, LF_EINVAL,
                                "[flight] speed0_m_s = %g with [mst] dynamic_stall = off: "
                                "DeLaurier's MST needs an airspeed > 0 (allowed: > 0)",
                                fd->speed0_m_s);
        }
    }
    if (with_start && fd->start == LF_START_GIVEN && fd->aero &&
        !(fabs(fd->pitch0_rad) < fd->pitch_limit_rad)) {
        return lf_error_set(err, LF_EINVAL,
                            "[flight] pitch0_rad = %g rad (%.1f deg) starts beyond the tumbling "
                            "limit pitch_limit_rad = %g rad (allowed: |pitch0_rad| < "
                            "pitch_limit_rad)",
                            fd->pitch0_rad, fd->pitch0_rad * RAD2DEG, fd->pitch_limit_rad);
    }
    if (with_start && fd->start == LF_START_GIVEN && fd->z0_m < fd->ground_z_m) {
        return lf_error_set(err, LF_EINVAL,
                            "[flight] z0_m = %g m is below the resting height ground_z_m = %g m "
                            "(allowed: z0_m >= ground_z_m)",
                            fd->z0_m, fd->ground_z_m);
    }
    if (with_start && fd->start == LF_START_GROUND && dd->start == LF_DRIVE_AT_STANCE) {
        return lf_error_set(err, LF_EINVAL,
                            "[drive] start = stance needs [flight] start = leap (there is no "
                            "stance when the flight starts on the ground); use start = liftoff");
    }
    if ((fd->mass_kg > 0) != (fd->pitch_inertia_kg_m2 > 0)) {
        return lf_error_set(err, LF_EINVAL,
                            "[flight] mass_kg = %g and pitch_inertia_kg_m2 = %g: give both (> 0) "
                            "or neither (0: the leap stage's vehicle)",
                            fd->mass_kg, fd->pitch_inertia_kg_m2);
    }
    if (td->enabled && td->arm_m <= 0 && td->area_m2 > 0) {
        return lf_error_set(err, LF_EINVAL,
                            "[tail] arm_m = %g m: a tail needs an arm behind the CG (allowed: > "
                            "0, or enabled = off)",
                            td->arm_m);
    }
    int nc = (tr->condition == LF_TRIM_LEVEL || tr->condition == LF_TRIM_SPEED_CLIMB) ? 2 : 1;
    int nu = tr->unknowns <= LF_TRIM_TAIL ? 1 : 2;
    if (nc != nu) {
        static const char *const cn[] = {"level", "climb", "speed", "speed_climb"};
        return lf_error_set(err, LF_EINVAL,
                            "[trim] condition = %s has %d equation%s but unknowns has %d "
                            "parameter%s: choose %s",
                            cn[tr->condition], nc, nc > 1 ? "s" : "", nu, nu > 1 ? "s" : "",
                            nc == 2 ? "two (frequency_theta_a, frequency_tail_incidence or "
                                      "theta_a_tail_incidence)"
                                    : "one (frequency, theta_a or tail_incidence)");
    }
    if (rn->no_leap_min_hz > rn->no_leap_max_hz) {
        return lf_error_set(err, LF_EINVAL,
                            "[run] no_leap_min_hz = %g Hz exceeds no_leap_max_hz = %g Hz",
                            rn->no_leap_min_hz, rn->no_leap_max_hz);
    }
    return lfi_ctrl_validate(m, with_start, err);
}

/* ---- cases ------------------------------------------------------------------------ */

lf_status lfi_flight_case_init(lfi_flight_case *c, const lf_model *m, double mass_kg,
                               double inertia_kg_m2, double t_drive_s, lf_error *err)
{
    memset(c, 0, sizeof *c);
    const lf_flight_def *fd = &m->flight;
    lfi_flight_setup *s = &c->s;
    s->fd = fd;
    s->td = &m->tail;
    s->aero = fd->aero;
    s->rho_kg_m3 = m->air.density_kg_m3;
    s->g_m_s2 = LF_G0;
    s->mass_kg = mass_kg;
    s->inertia_kg_m2 = inertia_kg_m2;
    s->theta_a_hold = m->drive.theta_a_mode == LF_THETA_A_HOLD;
    s->tail_incidence_rad = m->tail.incidence_rad;
    s->legs_out_in_air = fd->start == LF_START_GROUND;
    s->ground_z_m = fd->ground_z_m;
    s->airborne_at_start = fd->start != LF_START_GROUND;
    s->drive.schedule = m->drive.schedule;
    s->drive.t0_s = t_drive_s + m->drive.delay_s;
    s->drive.f_hz = m->wing.frequency_hz;
    s->drive.f_a_hz = m->drive.ramp_start_hz;
    s->drive.ramp_s = m->drive.ramp_time_s;
    if (fd->aero) {
        /* wing.model = uvlm (issue 15): a time-stepping model, not a right-hand side */
        if (m->wing.model == LF_WING_MODEL_UVLM) {
            return lf_error_set(err, LF_EINVAL,
                                "wing.model = uvlm: the vortex-lattice wing has a wake history "
                                "and runs in `leapflap aero` only (prescribed body motion); fly, "
                                "leap, trim, sweep and optimize flights need wing.model = mst");
        }
        lf_status st = lf_wing_create(&m->wing, &m->air, &m->mst, &c->wing, err);
        if (st != LF_OK) {
            return st;
        }
        lfi_flight_wingmodel_from_wing(&c->wm, c->wing);
        s->wing = &c->wm;
    }
    return LF_OK;
}

void lfi_flight_case_free(lfi_flight_case *c)
{
    if (c->wing) {
        lf_wing_free(c->wing);
        c->wing = NULL;
    }
}

lf_status lfi_flight_vehicle_mass(const lf_model *m, double *mass_kg, double *inertia_kg_m2,
                                  lf_error *err)
{
    if (m->flight.mass_kg > 0) {
        *mass_kg = m->flight.mass_kg;
        *inertia_kg_m2 = m->flight.pitch_inertia_kg_m2;
        return LF_OK;
    }
    /* the leap stage's vehicle: its stance gives the locked leg's mass properties */
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.stance_only = 1;
    lf_leap_result lr;
    lf_status s = lf_leap_run(&m->leg, &m->body, &m->spring, &m->leap, &lo, &lr, err);
    if (s != LF_OK) {
        return s;
    }
    if (!(lr.mass_kg > 0) || !(lr.inertia_kg_m2 > 0)) {
        return lf_error_set(err, LF_EINVAL,
                            "the vehicle's mass properties come from the leap, which did not "
                            "lift off (%s): give [flight] mass_kg and pitch_inertia_kg_m2",
                            lr.reason);
    }
    *mass_kg = lr.mass_kg;
    *inertia_kg_m2 = lr.inertia_kg_m2;
    return LF_OK;
}

const char *lf_liftoff_rotation_name(int rotation)
{
    switch (rotation) {
    case LF_ROTATION_LEAP: return "leap";
    case LF_ROTATION_NONE: return "none";
    case LF_ROTATION_CONSERVE: return "conserve";
    }
    return "?";
}

/* ---- the hand-over: momenta of the bodies ------------------------------------------ */

lf_status lf_momenta_of(const lf_leap_link_state *bodies, size_t n, lf_momenta *out, lf_error *err)
{
    if (!bodies || !out || n == 0) {
        return lf_error_set(err, LF_EINVAL, "lf_momenta_of: no bodies (n = %zu, or NULL)", n);
    }
    double M = 0.0, mx = 0.0, mz = 0.0;
    for (size_t i = 0; i < n; i++) {
        const lf_leap_link_state *b = &bodies[i];
        const double v[] = {b->x_m, b->z_m, b->vx_m_s, b->vz_m_s, b->omega_rad_s};
        for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
            if (!isfinite(v[k])) {
                return lf_error_set(err, LF_EINVAL,
                                    "lf_momenta_of: body %zu has a non-finite state (position, "
                                    "velocity or rate %g)",
                                    i, v[k]);
            }
        }
        if (!(b->mass_kg >= 0.0) || !isfinite(b->mass_kg) || !(b->inertia_kg_m2 >= 0.0) ||
            !isfinite(b->inertia_kg_m2)) {
            return lf_error_set(err, LF_EINVAL,
                                "lf_momenta_of: body %zu has mass %g kg and inertia %g kg*m^2 "
                                "(allowed: finite, >= 0)",
                                i, b->mass_kg, b->inertia_kg_m2);
        }
        M += b->mass_kg;
        mx += b->mass_kg * b->x_m;
        mz += b->mass_kg * b->z_m;
    }
    if (!(M > 0.0)) {
        return lf_error_set(err, LF_EINVAL, "lf_momenta_of: total mass %g kg (allowed: > 0)", M);
    }
    memset(out, 0, sizeof *out);
    out->mass_kg = M;
    out->x_m = mx / M;
    out->z_m = mz / M;
    for (size_t i = 0; i < n; i++) {
        const lf_leap_link_state *b = &bodies[i];
        double dx = b->x_m - out->x_m, dz = b->z_m - out->z_m;
        out->px_N_s += b->mass_kg * b->vx_m_s;
        out->pz_N_s += b->mass_kg * b->vz_m_s;
        /* (r - r_G) x v, y component of the x-z plane with z up: nose-up (counter-clockwise) + */
        out->h_kg_m2_s +=
            b->inertia_kg_m2 * b->omega_rad_s + b->mass_kg * (dx * b->vz_m_s - dz * b->vx_m_s);
        out->inertia_kg_m2 += b->inertia_kg_m2 + b->mass_kg * (dx * dx + dz * dz);
        out->kinetic_J += 0.5 * b->mass_kg * (b->vx_m_s * b->vx_m_s + b->vz_m_s * b->vz_m_s) +
                          0.5 * b->inertia_kg_m2 * b->omega_rad_s * b->omega_rad_s;
    }
    return LF_OK;
}

/* The bookkeeping of the hand-over: the chain before the lock against the flight's initial
 * state (mass, inertia, v0, q0). */
static lf_status handover_book(const lf_leap_result *lr, int rotation, double mass_kg,
                               double inertia_kg_m2, double vx0, double vz0, double q0,
                               lf_handover *h, lf_error *err)
{
    lf_momenta b;
    lf_status s = lf_momenta_of(lr->links, LF_CHAIN_NBODIES, &b, err);
    if (s != LF_OK) {
        return s;
    }
    memset(h, 0, sizeof *h);
    h->valid = 1;
    h->rotation = rotation;
    h->px_before_N_s = b.px_N_s;
    h->pz_before_N_s = b.pz_N_s;
    h->h_before_kg_m2_s = b.h_kg_m2_s;
    h->kinetic_before_J = b.kinetic_J;
    h->body_q_before_rad_s = lr->body_q_rad_s;
    h->px_after_N_s = mass_kg * vx0;
    h->pz_after_N_s = mass_kg * vz0;
    h->h_after_kg_m2_s = inertia_kg_m2 * q0;
    h->q_after_rad_s = q0;
    h->kinetic_after_J = 0.5 * mass_kg * (vx0 * vx0 + vz0 * vz0) + 0.5 * inertia_kg_m2 * q0 * q0;
    /* the rigid vehicle with the chain's momenta (what the lock gives) */
    double rigid =
        0.5 * (b.px_N_s * b.px_N_s + b.pz_N_s * b.pz_N_s) / b.mass_kg +
        (b.inertia_kg_m2 > 0.0 ? 0.5 * b.h_kg_m2_s * b.h_kg_m2_s / b.inertia_kg_m2 : 0.0);
    h->lock_loss_J = b.kinetic_J - rigid;
    h->rotation_removed_J = rigid - h->kinetic_after_J;
    return LF_OK;
}

void lf_pipeline_opts_default(lf_pipeline_opts *o)
{
    memset(o, 0, sizeof *o);
}

const char *lf_flight_outcome_name(int outcome)
{
    switch (outcome) {
    case LF_OUT_STEADY: return "steady";
    case LF_OUT_TIME_LIMIT: return "time_limit";
    case LF_OUT_CRASH: return "crash";
    case LF_OUT_STALL: return "stall";
    case LF_OUT_DIVERGED: return "diverged";
    case LF_OUT_NO_LIFTOFF: return "no_liftoff";
    case LF_OUT_GROUNDED: return "grounded";
    }
    return "unknown";
}

/* ---- the stance hook: wings, tail and body drag on the body during the leap ---- */

typedef struct hook_ctx {
    lfi_flight_sim *sim;
    double peak_fz_N;
} hook_ctx;

static int stance_hook(double t, const lf_leap_body_state *b, double *fx_N, double *fz_N,
                       double *my_Nm, void *user)
{
    hook_ctx *h = user;
    lfi_flight_loads L;
    if (lfi_flight_sim_stance_loads(h->sim, t, b->x_m, b->z_m, b->vx_m_s, b->vz_m_s, b->pitch_rad,
                                    b->q_rad_s, &L)) {
        return -1;
    }
    *fx_N = L.fwx_N;
    *fz_N = L.fwz_N;
    *my_Nm = L.my_Nm;
    if (b->on_ground && L.fwz_N > h->peak_fz_N) {
        h->peak_fz_N = L.fwz_N;
    }
    return 0;
}

/* The loads of a stance row as the hook applied them: at the body CoM's state (position,
 * velocity, pitch, rate), the state stance_hook was called with at this sample, not at the
 * vehicle CoM's (the row's kinematic columns, continuous with the flight). The stance loads
 * keep no state (quasi-static separation), so the same state gives the same loads. */
static void applied_loads(lfi_flight_sim *sim, const lf_leap_sample *q, lf_flight_sample *fs)
{
    lfi_flight_loads L;
    if (lfi_flight_sim_stance_loads(sim, q->t_s, q->x_m, q->z_m, q->vx_m_s, q->vz_m_s, q->pitch_rad,
                                    q->q_rad_s, &L)) {
        /* unreachable: the hook succeeded at this state when the leap took the sample */
        memset(&L, 0, sizeof L);
    }
    fs->lift_N = L.wing.lift_N;
    fs->thrust_N = L.wing.thrust_N;
    fs->aero_fx_N = L.fwx_N;
    fs->aero_fz_N = L.fwz_N;
    fs->tail_lift_N = L.tail_lift_N;
    fs->beta_rad = L.beta_rad;
    fs->frequency_hz = L.f_hz;
    fs->theta_a_rad = L.wing.theta_a_rad;
    fs->power_W = L.wing.power_W;
}

/* The leap with the wings on the body through the hook; stance samples into
 * the caller's buffer. Fills the leap part of @p r and the lift-off state. */
static lf_status run_leap(const lf_model *m, const lf_pipeline_opts *o, lfi_flight_case *c,
                          lf_pipeline_result *r, lf_leap_result *lr, size_t *used, lf_error *err)
{
    lfi_flight_sim hs;
    lf_status s = lfi_flight_sim_init(&hs, &c->s, err);
    if (s != LF_OK) {
        return s;
    }
    hook_ctx h = {&hs, 0.0};
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.stance_only = 1;
    lo.ext_in_flight = 0;
    if (m->flight.aero) {
        lo.ext = stance_hook;
        lo.ext_user = &h;
    }
    lf_leap_sample *ls = NULL;
    if (o->samples && o->samples_cap > 0) {
        size_t cap = lf_leap_samples_bound(&m->leap);
        ls = calloc(cap ? cap : 1, sizeof *ls);
        if (!ls) {
            lfi_flight_sim_free(&hs);
            return lf_error_set(err, LF_ENOMEM, "pipeline: out of memory for %zu stance samples",
                                cap);
        }
        lo.samples = ls;
        lo.samples_cap = cap;
    }
    s = lf_leap_run(&m->leg, &m->body, &m->spring, &m->leap, &lo, lr, err);
    if (s == LF_OK) {
        r->leap_run = 1;
        r->lifted_off = lr->lifted_off;
        r->liftoff_time_s = lr->t_s;
        r->liftoff_speed_m_s = lr->liftoff_speed_m_s;
        r->liftoff_angle_rad = lr->liftoff_angle_rad;
        r->liftoff_z_m = lr->z_m;
        r->stance_time_s = lr->stance_time_s;
        r->peak_leg_force_N = lr->peak_grf_N;
        r->peak_aero_fz_N = h.peak_fz_N;
        r->mass_kg = lr->mass_kg;
        r->inertia_kg_m2 = lr->inertia_kg_m2;
        r->liftoff_pitch_rad = lr->pitch_rad;
        r->liftoff_q_rad_s = lr->q_rad_s;
        for (size_t i = 0; ls && i < lr->nsamples; i++) {
            const lf_leap_sample *q = &ls[i];
            if (q->phase != LF_LEAP_STANCE) {
                continue;
            }
            if (*used < o->samples_cap) {
                /* the vehicle CoM (continuous with the flight), the body's pitch */
                lf_flight_sample *fs = &o->samples[*used];
                lfi_flight_sim_stance_sample(&hs, q->t_s, q->com_x_m, q->com_z_m, q->com_vx_m_s,
                                             q->com_vz_m_s, q->pitch_rad, q->q_rad_s, q->grf_t_N,
                                             q->grf_n_N, fs);
                if (m->flight.aero) {
                    applied_loads(&hs, q, fs);
                }
                (*used)++;
            }
            r->nsamples_total++;
        }
    }
    free(ls);
    lfi_flight_sim_free(&hs);
    return s;
}

lf_status lf_pipeline_run(const lf_model *m, const lf_pipeline_opts *opts, lf_pipeline_result *r,
                          lf_error *err)
{
    lf_pipeline_opts od;
    if (!opts) {
        lf_pipeline_opts_default(&od);
        opts = &od;
    }
    if (!r) {
        return lf_error_set(err, LF_EINVAL, "lf_pipeline_run: the result is NULL");
    }
    memset(r, 0, sizeof *r);
    r->flight.carry_time_s = -1.0;
    lf_status s = lf_flight_validate(m, err);
    if (s != LF_OK) {
        return s;
    }
    const lf_flight_def *fd = &m->flight;
    if (opts->sample_dt_s != 0) {
        if (!(opts->sample_dt_s > 0) || !isfinite(opts->sample_dt_s)) {
            return lf_error_set(err, LF_EINVAL,
                                "pipeline: sample_dt_s = %g s: out of range (allowed: 0 for "
                                "[flight] output_dt_s, or a finite spacing > 0 s)",
                                opts->sample_dt_s);
        }
        s = check_sample_count("pipeline: sample_dt_s", opts->sample_dt_s, fd->t_end_s, err);
        if (s != LF_OK) {
            return s;
        }
    }
    size_t used = 0;
    lfi_flight_case c;
    lfi_ctrl *ctrl = NULL; /* [control] enabled: the controller (hook in the flight case) */
    if (m->control.enabled) {
        ctrl = malloc(sizeof *ctrl);
        if (!ctrl) {
            return lf_error_set(err, LF_ENOMEM, "pipeline: out of memory for the controller");
        }
    }
    double mass = 0.0, inertia = 0.0;
    double t0 = 0.0;
    double x0 = fd->x0_m, z0 = fd->z0_m, vx0 = 0.0, vz0 = 0.0, pitch0 = fd->pitch0_rad;
    double q0 = fd->q0_rad_s;
    int mode = LFI_FLIGHT_MODE_AIR;
    if (fd->start == LF_START_LEAP) {
        /* the drive's start time is known now only if it starts with the stance */
        s = lfi_flight_case_init(&c, m, 0.0, 0.0, 0.0, err);
        if (s == LF_OK && ctrl) {
            s = lfi_ctrl_attach(m, &c, ctrl, err);
        }
        if (s != LF_OK) {
            lfi_flight_case_free(&c);
            free(ctrl);
            return s;
        }
        if (m->drive.start == LF_DRIVE_AT_LIFTOFF) {
            c.s.drive.t0_s = INFINITY; /* wings held during the stance */
        }
        lf_leap_result lr;
        s = run_leap(m, opts, &c, r, &lr, &used, err);
        if (s != LF_OK) {
            lfi_flight_case_free(&c);
            free(ctrl);
            return s;
        }
        if (!lr.lifted_off) {
            r->flight.outcome = LF_OUT_NO_LIFTOFF;
            const char *why = lr.reason;
            if (strncmp(why, "no lift-off: ", 13) == 0) {
                why += 13; /* said once */
            }
            snprintf(r->flight.reason, sizeof r->flight.reason, "no lift-off from the leap: %.280s",
                     why);
            r->flight.event_time_s = lr.end_time_s;
            r->nsamples = used;
            lfi_flight_case_free(&c);
            free(ctrl);
            return LF_OK;
        }
        if (opts->skip_flight) {
            r->nsamples = used;
            lfi_flight_case_free(&c);
            free(ctrl);
            return LF_OK;
        }
        mass = lr.mass_kg;
        inertia = lr.inertia_kg_m2;
        t0 = lr.t_s;
        x0 = lr.x_m;
        z0 = lr.z_m;
        vx0 = lr.vx_m_s;
        vz0 = lr.vz_m_s;
        pitch0 = lr.pitch_rad;
        q0 = fd->liftoff_rotation == LF_ROTATION_NONE ? 0.0 : lr.q_rad_s;
        if (fd->liftoff_rotation == LF_ROTATION_CONSERVE) {
            /* the flight's rigid vehicle from the momenta of the moving chain: the leg stays
             * with the vehicle, P and H_G pass through the hand-over unchanged */
            lf_momenta mo;
            s = lf_momenta_of(lr.links, LF_CHAIN_NBODIES, &mo, err);
            if (s != LF_OK) {
                lfi_flight_case_free(&c);
                free(ctrl);
                return s;
            }
            mass = mo.mass_kg;
            inertia = mo.inertia_kg_m2;
            x0 = mo.x_m;
            z0 = mo.z_m;
            vx0 = mo.px_N_s / mo.mass_kg;
            vz0 = mo.pz_N_s / mo.mass_kg;
            q0 = mo.inertia_kg_m2 > 0.0 ? mo.h_kg_m2_s / mo.inertia_kg_m2 : 0.0;
            r->mass_kg = mass;
            r->inertia_kg_m2 = inertia;
        }
        s = handover_book(&lr, fd->liftoff_rotation, mass, inertia, vx0, vz0, q0, &r->handover,
                          err);
        if (s != LF_OK) {
            lfi_flight_case_free(&c);
            free(ctrl);
            return s;
        }
        c.s.mass_kg = mass;
        c.s.inertia_kg_m2 = inertia;
        if (m->drive.start == LF_DRIVE_AT_LIFTOFF) {
            c.s.drive.t0_s = lr.t_s + m->drive.delay_s;
        }
        if (c.s.ground_z_m > z0) {
            c.s.ground_z_m = z0; /* the leg folds: it touches down no lower than it left */
        }
    } else {
        s = lfi_flight_vehicle_mass(m, &mass, &inertia, err);
        if (s != LF_OK) {
            free(ctrl);
            return s;
        }
        s = lfi_flight_case_init(&c, m, mass, inertia, 0.0, err);
        if (s == LF_OK && ctrl) {
            s = lfi_ctrl_attach(m, &c, ctrl, err);
        }
        if (s != LF_OK) {
            lfi_flight_case_free(&c);
            free(ctrl);
            return s;
        }
        r->mass_kg = mass;
        r->inertia_kg_m2 = inertia;
        if (fd->start == LF_START_GIVEN) {
            vx0 = fd->speed0_m_s * cos(fd->path0_rad);
            vz0 = fd->speed0_m_s * sin(fd->path0_rad);
        } else {
            z0 = fd->ground_z_m;
            q0 = 0.0;
            mode = LFI_FLIGHT_MODE_SIT;
        }
    }
    lfi_flight_sim sim;
    s = lfi_flight_sim_init(&sim, &c.s, err);
    if (s != LF_OK) {
        lfi_flight_case_free(&c);
        free(ctrl);
        return s;
    }
    double *y = calloc((size_t)sim.n, sizeof(double));
    if (!y) {
        lfi_flight_sim_free(&sim);
        lfi_flight_case_free(&c);
        free(ctrl);
        return lf_error_set(err, LF_ENOMEM, "pipeline: out of memory");
    }
    lfi_flight_sim_state(&sim, x0, z0, vx0, vz0, pitch0, q0, y);
    if (ctrl) {
        lfi_ctrl_init_state(ctrl, m, &sim, t0, y);
    }
    lfi_flight_run_opts ro = {0};
    ro.t0_s = t0;
    ro.t_end_s = t0 + fd->t_end_s;
    ro.sample_dt_s = opts->sample_dt_s;
    ro.samples = opts->samples;
    ro.samples_cap = opts->samples_cap;
    ro.samples_used = used;
    ro.stop_at_steady = opts->stop_at_steady;
    ro.start_mode = mode;
    size_t stance_total = r->nsamples_total;
    s = lfi_flight_sim_run(&sim, y, &ro, &r->flight, err);
    r->nsamples = used + r->flight.nsamples;
    r->nsamples_total = stance_total + r->flight.nsamples_total;
    free(y);
    lfi_flight_sim_free(&sim);
    lfi_flight_case_free(&c);
    free(ctrl);
    return s;
}

/* SPDX-License-Identifier: MIT */
/* The built-in per-case evaluators: one per stage a sweep can run. Each
 * turns a model into a fixed list of outcome metrics (SI units, the unit in
 * the name; docs/sweep.md lists them). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/aero.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "sweep/sweep_internal.h"

static const char *const k_stage_names[] = {"aero", "leap", "flight", "full"};

lf_status lf_sweep_stage_parse(const char *name, lf_sweep_stage *out, lf_error *err)
{
    for (int i = 0; i < 4; i++) {
        if (strcmp(name, k_stage_names[i]) == 0) {
            *out = (lf_sweep_stage)i;
            return LF_OK;
        }
    }
    return lf_error_set(err, LF_EINVAL,
                        "--stage %s: unknown stage (allowed: aero, leap, flight, full)", name);
}

/* ---- aero: the wings alone at [flight] speed_m_s (lf_aero_run) ------------------ */

static const char *const k_aero_metrics[] = {
    "mean_lift_N",
    "mean_thrust_N",
    "mean_power_W",
    "CL_mean",
    "CT_mean",
    "efficiency",
    "lift_max_N",
    "lift_min_N",
    "lift_down_amp_N",
    "lift_up_amp_N",
    "min_attached_fraction",
    "reduced_frequency_root",
};
enum { AERO_NM = sizeof k_aero_metrics / sizeof k_aero_metrics[0] };

static lf_status eval_aero(const lf_model *m, void *user, double *out, int n, lf_error *err)
{
    (void)user;
    if (n != AERO_NM) {
        return lf_error_set(err, LF_EINVAL, "aero evaluator: %d metrics, expected %d", n, AERO_NM);
    }
    lf_wing *w = NULL;
    lf_status st = lf_wing_create(&m->wing, &m->air, &m->mst, &w, err);
    if (st != LF_OK) {
        return st;
    }
    lf_aero_summary s;
    memset(&s, 0, sizeof s);
    st = lf_aero_run(w, &m->aerocase, &s, NULL, err);
    lf_wing_free(w);
    if (st != LF_OK) {
        return st;
    }
    const double v[AERO_NM] = {
        s.mean_lift_N,
        s.mean_thrust_N,
        s.mean_power_W,
        s.CL_mean,
        s.CT_mean,
        s.efficiency_valid ? s.efficiency : NAN,
        s.lift_max_N,
        s.lift_min_N,
        s.lift_down_amp_N,
        s.lift_up_amp_N,
        s.min_attached_fraction,
        s.reduced_frequency_root,
    };
    memcpy(out, v, sizeof v);
    return LF_OK;
}

/* ---- leap: stance, lift-off and the ballistic flight after it (lf_leap_run) ---- */

static const char *const k_leap_metrics[] = {
    "lifted_off",
    "liftoff_time_s",
    "liftoff_speed_m_s",
    "liftoff_angle_rad",
    "stance_time_s",
    "peak_grf_bw",
    "peak_speed_m_s",
    "spring_energy_J",
    "kinetic_liftoff_J",
    "energy_efficiency",
    "apex_height_m",
    "range_m",
    "slipped",
    "liftoff_pitch_rate_rad_s",
    "liftoff_angular_momentum_kg_m2_s",
};
enum { LEAP_NM = sizeof k_leap_metrics / sizeof k_leap_metrics[0] };

static lf_status eval_leap(const lf_model *m, void *user, double *out, int n, lf_error *err)
{
    (void)user;
    if (n != LEAP_NM) {
        return lf_error_set(err, LF_EINVAL, "leap evaluator: %d metrics, expected %d", n, LEAP_NM);
    }
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    lf_leap_result r;
    lf_status st = lf_leap_run(&m->leg, &m->body, &m->spring, &m->leap, &o, &r, err);
    if (st != LF_OK) {
        return st;
    }
    const int up = r.lifted_off;
    const double v[LEAP_NM] = {
        up,
        up ? r.t_s : NAN,
        up ? r.liftoff_speed_m_s : NAN,
        up ? r.liftoff_angle_rad : NAN,
        up ? r.stance_time_s : NAN,
        r.peak_grf_bw,
        r.peak_speed_m_s,
        r.spring_energy_J,
        up ? r.kinetic_liftoff_J : NAN,
        up ? r.energy_efficiency : NAN,
        up && r.apex_reached ? r.apex_height_m : NAN,
        up ? r.range_m : NAN,
        r.slipped,
        up ? r.q_rad_s : NAN,
        up ? r.angular_momentum_kg_m2_s : NAN,
    };
    memcpy(out, v, sizeof v);
    snprintf(err->msg, sizeof err->msg, "%s", r.reason);
    return LF_OK;
}

/* ---- flight and full: lf_pipeline_run ----------------------------------------- */

#define FLIGHT_METRICS                                                                             \
    "outcome_code", "steady_reached", "steady_speed_m_s", "steady_climb_rate_m_s",                 \
        "steady_path_angle_rad", "steady_time_s", "event_time_s", "last_speed_m_s",                \
        "last_climb_rate_m_s", "max_height_m", "range_m", "max_carry_fraction", "carry_time_s",    \
        "touchdowns"
enum { FLIGHT_NM = 14, LIFTOFF_NM = 5 };

static const char *const k_flight_metrics[FLIGHT_NM] = {FLIGHT_METRICS};
static const char *const k_full_metrics[LIFTOFF_NM + FLIGHT_NM] = {
    "lifted_off",    "liftoff_speed_m_s", "liftoff_angle_rad",
    "stance_time_s", "peak_leg_force_N",  FLIGHT_METRICS};

/* The flight's metrics (k_flight_metrics order) and its outcome in words. */
static void flight_metrics(const lf_flight_result *f, double *out, lf_error *err)
{
    const int flew = f->outcome != LF_OUT_NO_LIFTOFF, st = f->steady.reached;
    const double v[FLIGHT_NM] = {
        f->outcome,
        st,
        st ? f->steady.speed_m_s : NAN,
        st ? f->steady.climb_rate_m_s : NAN,
        st ? f->steady.path_angle_rad : NAN,
        st ? f->steady.time_s : NAN,
        f->event_time_s,
        flew ? f->last_speed_m_s : NAN,
        flew ? f->last_climb_m_s : NAN,
        flew ? f->max_z_m : NAN,
        flew ? f->range_m : NAN,
        flew ? f->max_carry_fraction : NAN,
        f->carry_time_s >= 0 ? f->carry_time_s : NAN,
        f->touchdowns,
    };
    memcpy(out, v, sizeof v);
    /* the outcome's name first, unless the sentence starts with it ("diverged: ...") */
    const char *name = lf_flight_outcome_name(f->outcome);
    if (strncmp(f->reason, name, strlen(name)) == 0) {
        snprintf(err->msg, sizeof err->msg, "%s", f->reason);
    } else {
        snprintf(err->msg, sizeof err->msg, "%s: %s", name, f->reason);
    }
}

static lf_status eval_full(const lf_model *m, void *user, double *out, int n, lf_error *err)
{
    (void)user;
    if (n != LIFTOFF_NM + FLIGHT_NM) {
        return lf_error_set(err, LF_EINVAL, "full evaluator: %d metrics, expected %d", n,
                            LIFTOFF_NM + FLIGHT_NM);
    }
    lf_pipeline_result r;
    lf_status st = lf_pipeline_run(m, NULL, &r, err);
    if (st != LF_OK) {
        return st;
    }
    const int leap = r.leap_run, up = r.lifted_off;
    out[0] = leap ? up : NAN;
    out[1] = leap && up ? r.liftoff_speed_m_s : NAN;
    out[2] = leap && up ? r.liftoff_angle_rad : NAN;
    out[3] = leap && up ? r.stance_time_s : NAN;
    out[4] = leap ? r.peak_leg_force_N : NAN;
    flight_metrics(&r.flight, out + LIFTOFF_NM, err);
    return LF_OK;
}

/* The flight alone: from [flight]'s given initial state (a start = leap is
 * read as start = given) or from the ground (start = ground). */
static lf_status eval_flight(const lf_model *m, void *user, double *out, int n, lf_error *err)
{
    (void)user;
    if (n != FLIGHT_NM) {
        return lf_error_set(err, LF_EINVAL, "flight evaluator: %d metrics, expected %d", n,
                            FLIGHT_NM);
    }
    lf_model *mc = malloc(sizeof *mc);
    if (!mc) {
        return lf_error_set(err, LF_ENOMEM, "flight evaluator: out of memory");
    }
    *mc = *m;
    if (mc->flight.start == LF_START_LEAP) {
        mc->flight.start = LF_START_GIVEN;
    }
    lf_pipeline_result r;
    lf_status st = lf_pipeline_run(mc, NULL, &r, err);
    free(mc);
    if (st != LF_OK) {
        return st;
    }
    flight_metrics(&r.flight, out, err);
    return LF_OK;
}

lf_status lf_sweep_stage_eval(lf_sweep_stage stage, lf_case_eval *ev, lf_error *err)
{
    memset(ev, 0, sizeof *ev);
    switch (stage) {
    case LF_SWEEP_STAGE_AERO:
        *ev = (lf_case_eval){"aero", AERO_NM, k_aero_metrics, 0, eval_aero, NULL};
        return LF_OK;
    case LF_SWEEP_STAGE_LEAP:
        *ev = (lf_case_eval){"leap", LEAP_NM, k_leap_metrics, 2, eval_leap, NULL};
        return LF_OK;
    case LF_SWEEP_STAGE_FLIGHT:
        *ev = (lf_case_eval){"flight", FLIGHT_NM, k_flight_metrics, 3, eval_flight, NULL};
        return LF_OK;
    case LF_SWEEP_STAGE_FULL:
        *ev = (lf_case_eval){
            "full", LIFTOFF_NM + FLIGHT_NM, k_full_metrics, LIFTOFF_NM + 3, eval_full, NULL};
        return LF_OK;
    }
    return lf_error_set(err, LF_EINVAL, "sweep: stage %d unknown", (int)stage);
}

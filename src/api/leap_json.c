/* SPDX-License-Identifier: MIT */
/* The JSON of a leap's result (`leapflap leap --json`), built in the library so that
 * the CLI and the embedding front ends (python/, octave/) give the same keys and the
 * same numbers. Non-finite numbers are written as null, as the CLI's writer does. */
#include "leapflap/embed.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api_internal.h"

#define PI_ 3.14159265358979323846
#define DEG (PI_ / 180.0) /* the CLI's constant (cli/cmd_leap.c) */

static void num(cJSON *j, const char *key, double v)
{
    cJSON_AddItemToObject(j, key, isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull());
}

static void num_or_null(cJSON *j, const char *key, int ok, double v)
{
    if (ok) {
        num(j, key, v);
    } else {
        cJSON_AddItemToObject(j, key, cJSON_CreateNull());
    }
}

static void boolean(cJSON *j, const char *key, int v)
{
    cJSON_AddItemToObject(j, key, cJSON_CreateBool(v ? 1 : 0));
}

static void str(cJSON *j, const char *key, const char *s)
{
    cJSON_AddItemToObject(j, key, s ? cJSON_CreateString(s) : cJSON_CreateNull());
}

static void build(cJSON *j, const lf_leap_result *r, const lf_spring_def *sp)
{
    int ok = r->lifted_off;
    boolean(j, "lifted_off", r->lifted_off);
    str(j, "reason", r->reason);
    str(j, "liftoff_cause",
        r->cause == LF_LIFTOFF_NORMAL ? "normal_force_zero"
        : r->cause == LF_LIFTOFF_STOP ? "stop"
                                      : "none");
    num_or_null(j, "liftoff_time_s", ok, r->t_s);
    num_or_null(j, "liftoff_speed_m_s", ok, r->liftoff_speed_m_s);
    num_or_null(j, "liftoff_angle_deg", ok, r->liftoff_angle_rad / DEG);
    num(j, "stance_time_s", r->stance_time_s);
    num(j, "peak_grf_N", r->peak_grf_N);
    num(j, "peak_grf_bw", r->peak_grf_bw);
    double bw = r->mass_kg * LF_G0; /* one vehicle weight, N */
    num(j, "peak_grf_tangential_bw", bw > 0.0 ? r->peak_tangential_N / bw : 0.0);
    num(j, "peak_grf_resultant_bw", bw > 0.0 ? r->peak_resultant_N / bw : 0.0);
    num(j, "spring_energy_J", ok ? r->spring_energy_J : 0.0);
    num(j, "spring_energy_stored_J", r->spring_initial_J);
    num_or_null(j, "kinetic_energy_liftoff_J", ok, r->kinetic_liftoff_J);
    num_or_null(j, "energy_efficiency", ok, r->energy_efficiency);
    num_or_null(j, "lock_loss_J", ok, r->lock_loss_J);
    num(j, "damping_loss_J", r->damping_loss_J);
    num(j, "peak_speed_m_s", r->peak_speed_m_s);
    num(j, "peak_kinetic_energy_J", r->peak_kinetic_J);
    num_or_null(j, "body_speed_liftoff_m_s", ok, r->body_speed_m_s);
    num_or_null(j, "apex_height_m", ok && r->apex_reached, r->apex_height_m);
    num_or_null(j, "apex_time_s", ok && r->apex_reached, r->apex_time_s);
    num_or_null(j, "range_m", ok, r->range_m);
    boolean(j, "touched_down", r->touched_down);
    num_or_null(j, "touchdown_time_s", r->touched_down, r->touchdown_time_s);
    num(j, "stop_deg", r->stop_rad / DEG);
    boolean(j, "stop_moved", r->stop_moved);
    str(j, "note", r->note);
    boolean(j, "slipped", r->slipped);
    num_or_null(j, "slip_time_s", r->slipped, r->slip_time_s);
    num(j, "max_friction_ratio", r->max_friction_ratio);
    str(j, "slip_model", r->slip_model == LF_SLIP_COULOMB ? "coulomb" : "off");
    num(j, "slip_distance_m", r->slip_distance_m);
    num(j, "slip_duration_s", r->slip_duration_s);
    num(j, "slip_phases", r->slip_phases);
    num_or_null(j, "slip_speed_liftoff_m_s", ok, r->slip_speed_liftoff_m_s);
    num(j, "friction_loss_J", r->friction_loss_J);
    boolean(j, "heel_lifted", r->heel_lifted);
    num(j, "stiffness_Nm_per_radian", sp->stiffness_Nm_per_radian);
    cJSON *l = cJSON_CreateObject();
    cJSON_AddItemToObject(j, "liftoff_state", l);
    num_or_null(l, "t_s", ok, r->t_s);
    num_or_null(l, "x_m", ok, r->x_m);
    num_or_null(l, "z_m", ok, r->z_m);
    num_or_null(l, "vx_m_s", ok, r->vx_m_s);
    num_or_null(l, "vz_m_s", ok, r->vz_m_s);
    num_or_null(l, "pitch_deg", ok, r->pitch_rad / DEG);
    num_or_null(l, "pitch_rate_rad_s", ok, r->q_rad_s);
    num(l, "mass_kg", r->mass_kg);
    num(l, "inertia_kg_m2", r->inertia_kg_m2);
    num_or_null(l, "crank_deg", ok, r->crank_rad / DEG);
    /* the moving chain just before the lock; the lock keeps these momenta */
    num_or_null(l, "body_pitch_rate_before_lock_rad_s", ok, r->body_q_rad_s);
    num_or_null(l, "momentum_x_N_s", ok, r->momentum_x_N_s);
    num_or_null(l, "momentum_z_N_s", ok, r->momentum_z_N_s);
    num_or_null(l, "angular_momentum_kg_m2_s", ok, r->angular_momentum_kg_m2_s);
    num_or_null(l, "kinetic_before_lock_J", ok, r->kinetic_prelock_J);
    num_or_null(j, "liftoff_pitch_rate_rad_s", ok, r->q_rad_s);
    num_or_null(j, "liftoff_angular_momentum_kg_m2_s", ok, r->angular_momentum_kg_m2_s);
}

lf_status lf_leap_result_json(const lf_leap_result *r, const lf_spring_def *sp, char **json,
                              lf_error *err)
{
    *json = NULL;
    cJSON *j = cJSON_CreateObject();
    if (!j) {
        return lf_error_set(err, LF_ENOMEM, "leap JSON: out of memory");
    }
    build(j, r, sp);
    *json = cJSON_PrintUnformatted(j);
    cJSON_Delete(j);
    return *json ? LF_OK : lf_error_set(err, LF_ENOMEM, "leap JSON: out of memory");
}

/* ---- the session's leap ------------------------------------------------------------------ */

static const char *const k_cols[] = {"t_s",
                                     "phase",
                                     "x_m",
                                     "z_m",
                                     "pitch_rad",
                                     "vx_m_s",
                                     "vz_m_s",
                                     "q_rad_s",
                                     "com_x_m",
                                     "com_z_m",
                                     "com_vx_m_s",
                                     "com_vz_m_s",
                                     "speed_m_s",
                                     "crank_rad",
                                     "crank_rate_rad_s",
                                     "foot_rad",
                                     "spring_angle_rad",
                                     "twist_rad",
                                     "spring_torque_Nm",
                                     "grf_n_N",
                                     "grf_t_N",
                                     "grf_n_bw",
                                     "grf_t_bw",
                                     "kinetic_J",
                                     "spring_J",
                                     "gravity_J",
                                     "total_J",
                                     "mu_rad",
                                     "h_kg_m2_s"};
#define NCOLS ((int)(sizeof k_cols / sizeof k_cols[0]))
_Static_assert(NCOLS == LF_LEAP_SERIES_NCOLS, "embed.h's LF_LEAP_SERIES_NCOLS counts k_cols");

int lf_leap_series_ncols(void)
{
    return NCOLS;
}

const char *lf_leap_series_name(int c)
{
    return c >= 0 && c < NCOLS ? k_cols[c] : NULL;
}

void lf_leap_series_row(const lf_leap_sample *p, double *v)
{
    double row[NCOLS] = {p->t_s,
                         p->phase,
                         p->x_m,
                         p->z_m,
                         p->pitch_rad,
                         p->vx_m_s,
                         p->vz_m_s,
                         p->q_rad_s,
                         p->com_x_m,
                         p->com_z_m,
                         p->com_vx_m_s,
                         p->com_vz_m_s,
                         p->speed_m_s,
                         p->crank_rad,
                         p->crank_rate_rad_s,
                         p->foot_rad,
                         p->spring_angle_rad,
                         p->twist_rad,
                         p->spring_torque_Nm,
                         p->grf_n_N,
                         p->grf_t_N,
                         p->grf_n_bw,
                         p->grf_t_bw,
                         p->kinetic_J,
                         p->spring_J,
                         p->gravity_J,
                         p->total_J,
                         p->mu_rad,
                         p->h_kg_m2_s};
    memcpy(v, row, sizeof row);
}

lf_status lf_session_leap(const lf_session *sess, char **json, double **series, size_t *nrows,
                          lf_error *err)
{
    *json = NULL;
    if (series) {
        *series = NULL;
    }
    if (nrows) {
        *nrows = 0;
    }
    const lf_model *m = lfi_api_session_model(sess);
    lf_spring_def spring = m->spring;
    lf_status st = lf_leap_validate(&m->leg, &m->body, &spring, &m->leap, err);
    if (st != LF_OK) {
        return st;
    }
    cJSON *j = cJSON_CreateObject();
    if (!j) {
        return lf_error_set(err, LF_ENOMEM, "leap JSON: out of memory");
    }
    if (m->leap.target_speed_m_s > 0.0) { /* as `leapflap leap` does (cli/cmd_leap.c) */
        lf_leap_sizing sz;
        memset(&sz, 0, sizeof sz);
        lf_spring_def sized;
        st = lf_leap_size_spring(&m->leg, &m->body, &spring, &m->leap, m->leap.target_speed_m_s,
                                 &sized, &sz, err);
        if (st != LF_OK) {
            cJSON_Delete(j);
            return st;
        }
        cJSON *js = cJSON_CreateObject();
        cJSON_AddItemToObject(j, "sizing", js);
        num(js, "target_speed_m_s", m->leap.target_speed_m_s);
        str(js, "param", sz.param == LF_SIZE_WINDUP ? "windup" : "stiffness");
        boolean(js, "found", sz.found);
        str(js, "reason", sz.reason);
        cJSON_AddItemToObject(js, "runs", cJSON_CreateNumber((double)sz.iterations));
        num(js, "stiffness_Nm_per_radian", sized.stiffness_Nm_per_radian);
        num(js, "windup_rad", sized.windup_rad);
        num(js, "speed_m_s", sz.speed_m_s);
        spring = sized;
    }
    size_t cap = lf_leap_samples_bound(&m->leap);
    lf_leap_sample *samples = malloc(cap * sizeof *samples);
    if (!samples) {
        cJSON_Delete(j);
        return lf_error_set(err, LF_ENOMEM, "leap: out of memory for %zu samples", cap);
    }
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.samples = samples;
    lo.samples_cap = cap;
    lf_leap_result res;
    st = lf_leap_run(&m->leg, &m->body, &spring, &m->leap, &lo, &res, err);
    if (st != LF_OK) {
        free(samples);
        cJSON_Delete(j);
        return st;
    }
    build(j, &res, &spring);
    *json = cJSON_Print(j);
    cJSON_Delete(j);
    double *tab = NULL;
    if (series && *json && res.nsamples > 0) {
        tab = malloc(res.nsamples * NCOLS * sizeof *tab);
        if (tab) {
            for (size_t i = 0; i < res.nsamples; i++) {
                lf_leap_series_row(&samples[i], tab + i * NCOLS);
            }
        }
    }
    free(samples);
    if (!*json || (series && res.nsamples > 0 && !tab)) {
        free(*json);
        *json = NULL;
        free(tab);
        return lf_error_set(err, LF_ENOMEM, "leap: out of memory for the result (%zu samples)",
                            res.nsamples);
    }
    if (series) {
        *series = tab;
        *nrows = res.nsamples;
    }
    return LF_OK;
}

/* SPDX-License-Identifier: MIT */
/* Output shared by the flight commands: CSV, figures, JSON (flight_out.h). */
#include "flight_out.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "outfile.h"
#include "plot.h"

#define RAD2DEG (180.0 / 3.14159265358979323846)

static const char *const k_phase[] = {"stance", "air", "slide", "sit"};

int cli_fo_parse_common(int argc, char **argv, cli_opts *o, void (*usage)(FILE *))
{
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        }
        int r = cli_common_opt(argc, argv, &i, o);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r == 0) {
            cli_error(o->cmd, "unknown option '%s' (see leapflap %s --help)", argv[i], o->cmd);
            return CLI_EXIT_USAGE;
        }
    }
    return -1;
}

int cli_fo_load_model(const cli_opts *o, struct lf_model *m, lf_config *cfg)
{
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(m, cfg, &err) != LF_OK) {
        return cli_fail(o->cmd, &err);
    }
    return cli_load_config(cfg, o);
}

int cli_fo_write_csv(const cli_opts *o, const char *name, const lf_flight_sample *s, size_t n)
{
    return cli_fo_write_csv_control(o, name, s, n, 0);
}

int cli_fo_write_csv_control(const cli_opts *o, const char *name, const lf_flight_sample *s,
                             size_t n, int control)
{
    cli_outfile *f = cli_out_open(o->outdir, name);
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp,
            "t_s,phase,x_m,z_m,u_m_s,w_m_s,pitch_rad,q_rad_s,vx_m_s,vz_m_s,airspeed_m_s,"
            "alpha_rad,lift_N,thrust_N,aero_fx_N,aero_fz_N,tail_lift_N,leg_fx_N,leg_fz_N,"
            "frequency_hz,beta_rad,theta_a_rad,power_W%s\n",
            control ? ",elevator_rad,elevator_cmd_rad,elevator_rate_rad_s,frequency_cmd_hz,"
                      "frequency_rate_hz_s,elec_power_W,control_mode"
                    : "");
    for (size_t i = 0; i < n; i++) {
        const lf_flight_sample *q = &s[i];
        fprintf(fp,
                "%.9g,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g",
                q->t_s, k_phase[q->phase & 3], q->x_m, q->z_m, q->u_m_s, q->w_m_s, q->pitch_rad,
                q->q_rad_s, q->vx_m_s, q->vz_m_s, q->airspeed_m_s, q->alpha_rad, q->lift_N,
                q->thrust_N, q->aero_fx_N, q->aero_fz_N, q->tail_lift_N, q->leg_fx_N, q->leg_fz_N,
                q->frequency_hz, q->beta_rad, q->theta_a_rad, q->power_W);
        if (control) {
            fprintf(fp, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d", q->elevator_rad, q->elevator_cmd_rad,
                    q->elevator_rate_rad_s, q->frequency_cmd_hz, q->frequency_rate_hz_s,
                    q->elec_power_W, q->control_mode);
        }
        fputc('\n', fp);
    }
    return cli_out_commit(f);
}

/* Columns of the samples as arrays. */
typedef struct cols {
    double *t, *x, *z, *lift, *V, *vz, *leg, *aero, *w;
} cols;

static int cols_fill(cols *c, const lf_flight_sample *s, size_t n, double weight_N)
{
    double *mem = malloc(9 * (n ? n : 1) * sizeof(double));
    if (!mem) {
        return -1;
    }
    double **p[9] = {&c->t, &c->x, &c->z, &c->lift, &c->V, &c->vz, &c->leg, &c->aero, &c->w};
    for (int k = 0; k < 9; k++) {
        *p[k] = mem + (size_t)k * n;
    }
    for (size_t i = 0; i < n; i++) {
        c->t[i] = s[i].t_s;
        c->x[i] = s[i].x_m;
        c->z[i] = s[i].z_m;
        c->lift[i] = s[i].lift_N;
        c->V[i] = s[i].airspeed_m_s;
        c->vz[i] = s[i].vz_m_s;
        c->leg[i] = s[i].leg_fz_N;
        c->aero[i] = s[i].aero_fz_N;
        c->w[i] = weight_N;
    }
    return 0;
}

int cli_fo_figures(const cli_opts *o, const char *prefix, const char *what,
                   const lf_flight_sample *s, size_t n, double weight_N, char *err, size_t errlen)
{
    if (n < 2) {
        snprintf(err, errlen, "%s: fewer than two samples, no figure", what);
        return -1;
    }
    cols c;
    if (cols_fill(&c, s, n, weight_N) != 0) {
        snprintf(err, errlen, "out of memory for the figures");
        return -1;
    }
    int ni = (int)n, rc = 0;
    char path[4096], name[256], title[256];
    /* Figs. 13/14 (a) and (b): vertical and horizontal displacement, lift */
    {
        cli_series sr[3] = {
            {c.t, c.z, ni, NULL, 0}, {c.t, c.x, ni, NULL, 0}, {c.t, c.lift, ni, NULL, 0}};
        const char *yl[3] = {"height z [m]", "horizontal distance x [m]", "wing lift L [N]"};
        const int first[3] = {0, 1, 2}, count[3] = {1, 1, 1};
        snprintf(name, sizeof name, "%s_displacement.svg", prefix);
        snprintf(title, sizeof title, "%s: displacements and lift", what);
        cli_path(o, name, path, sizeof path);
        rc = cli_plot_panels(path, title, "time t [s]", 3, yl, sr, first, count, err, errlen);
    }
    if (rc == 0) {
        cli_series sr[2] = {{c.t, c.V, ni, NULL, 0}, {c.t, c.vz, ni, NULL, 0}};
        const char *yl[2] = {"airspeed V [m/s]", "climb rate dz/dt [m/s]"};
        const int first[2] = {0, 1}, count[2] = {1, 1};
        snprintf(name, sizeof name, "%s_speed.svg", prefix);
        snprintf(title, sizeof title, "%s: airspeed and climb rate", what);
        cli_path(o, name, path, sizeof path);
        rc = cli_plot_panels(path, title, "time t [s]", 2, yl, sr, first, count, err, errlen);
    }
    /* the hand-over: stance plus the first part of the flight */
    size_t k = 0;
    while (k < n && s[k].phase == LF_PHASE_STANCE) {
        k++;
    }
    if (rc == 0 && cli_fo_has_handover(s, n)) {
        double t_lo = s[k].t_s, t_hi = t_lo + fmax(0.1, 3.0 * t_lo);
        for (size_t i = k; i < n; i++) {
            if (s[i].frequency_hz > 0) {
                t_hi = fmax(t_hi, s[i].t_s + 2.0 / s[i].frequency_hz);
                break;
            }
        }
        size_t m = k;
        while (m < n && s[m].t_s <= t_hi) {
            m++;
        }
        int nm = (int)m;
        cli_series sr[3] = {{c.t, c.leg, nm, "leg (ground) force", 0},
                            {c.t, c.aero, nm, "aerodynamic force (wings, tail, body)", 0},
                            {c.t, c.w, nm, "weight m g", 1}};
        const char *yl[2] = {"leg force, vertical [N]", "aero force, vertical [N]"};
        const int first[2] = {0, 1}, count[2] = {1, 2};
        snprintf(title, sizeof title, "%s: hand-over leg -> wings", what);
        snprintf(name, sizeof name, "%s_handover.svg", prefix);
        cli_path(o, name, path, sizeof path);
        rc = cli_plot_panels(path, title, "time t [s]", 2, yl, sr, first, count, err, errlen);
    }
    free(c.t);
    return rc;
}

int cli_fo_has_handover(const lf_flight_sample *s, size_t n)
{
    size_t k = 0;
    while (k < n && s[k].phase == LF_PHASE_STANCE) {
        k++;
    }
    return k > 0 && k < n;
}

static void num_or_null(cli_json *j, const char *key, int valid, double v)
{
    if (valid && isfinite(v)) {
        cli_json_num(j, key, v);
    } else {
        cli_json_null(j, key);
    }
}

void cli_fo_json_flight(cli_json *j, const lf_pipeline_result *r)
{
    const lf_flight_result *f = &r->flight;
    cli_json_str(j, "outcome", lf_flight_outcome_name(f->outcome));
    cli_json_str(j, "reason", f->reason);
    cli_json_num(j, "event_time_s", f->event_time_s);
    cli_json *st = cli_json_child(j, "steady");
    cli_json_bool(st, "reached", f->steady.reached);
    num_or_null(st, "speed_m_s", f->steady.reached, f->steady.speed_m_s);
    num_or_null(st, "climb_rate_m_s", f->steady.reached, f->steady.climb_rate_m_s);
    num_or_null(st, "horizontal_speed_m_s", f->steady.reached, f->steady.vx_m_s);
    num_or_null(st, "path_angle_deg", f->steady.reached, f->steady.path_angle_rad * RAD2DEG);
    num_or_null(st, "time_s", f->steady.reached, f->steady.time_s);
    if (r->leap_run) {
        cli_json *l = cli_json_child(j, "leap");
        cli_json_bool(l, "lifted_off", r->lifted_off);
        num_or_null(l, "liftoff_time_s", r->lifted_off, r->liftoff_time_s);
        num_or_null(l, "liftoff_speed_m_s", r->lifted_off, r->liftoff_speed_m_s);
        num_or_null(l, "liftoff_angle_deg", r->lifted_off, r->liftoff_angle_rad * RAD2DEG);
        num_or_null(l, "liftoff_height_m", r->lifted_off, r->liftoff_z_m);
        num_or_null(l, "stance_time_s", r->lifted_off, r->stance_time_s);
        cli_json_num(l, "peak_leg_force_N", r->peak_leg_force_N);
        cli_json_num(l, "peak_aero_fz_stance_N", r->peak_aero_fz_N);
    }
    cli_json *h = cli_json_child(j, "handover");
    cli_json_bool(h, "wings_carry_weight", f->carry_time_s >= 0);
    num_or_null(h, "carry_time_s", f->carry_time_s >= 0, f->carry_time_s);
    cli_json_num(h, "max_carry_fraction", f->max_carry_fraction);
    if (r->handover.valid) {
        /* momentum and energy from the moving chain at lift-off to the flight's start */
        const lf_handover *b = &r->handover;
        cli_json_str(h, "liftoff_rotation", lf_liftoff_rotation_name(b->rotation));
        cli_json *mb = cli_json_child(h, "before");
        cli_json_num(mb, "momentum_x_N_s", b->px_before_N_s);
        cli_json_num(mb, "momentum_z_N_s", b->pz_before_N_s);
        cli_json_num(mb, "angular_momentum_kg_m2_s", b->h_before_kg_m2_s);
        cli_json_num(mb, "kinetic_J", b->kinetic_before_J);
        cli_json_num(mb, "body_pitch_rate_rad_s", b->body_q_before_rad_s);
        cli_json *ma = cli_json_child(h, "after");
        cli_json_num(ma, "momentum_x_N_s", b->px_after_N_s);
        cli_json_num(ma, "momentum_z_N_s", b->pz_after_N_s);
        cli_json_num(ma, "angular_momentum_kg_m2_s", b->h_after_kg_m2_s);
        cli_json_num(ma, "kinetic_J", b->kinetic_after_J);
        cli_json_num(ma, "pitch_rate_rad_s", b->q_after_rad_s);
        cli_json_num(h, "lock_loss_J", b->lock_loss_J);
        cli_json_num(h, "rotation_removed_J", b->rotation_removed_J);
        cli_json_num(h, "kinetic_change_J", b->kinetic_after_J - b->kinetic_before_J);
    }
    cli_json_num(j, "max_height_m", f->max_z_m);
    cli_json_num(j, "range_m", f->range_m);
    cli_json_num(j, "flight_time_s", f->t_end_s - f->t0_s);
    cli_json_num(j, "last_cycle_speed_m_s", f->last_speed_m_s);
    cli_json_num(j, "last_cycle_climb_m_s", f->last_climb_m_s);
    cli_json_num(j, "mass_kg", f->mass_kg);
    cli_json_num(j, "inertia_kg_m2", f->inertia_kg_m2);
    cli_json *e = cli_json_child(j, "energy");
    cli_json_num(e, "initial_J", f->energy_initial_J);
    cli_json_num(e, "final_J", f->energy_final_J);
    cli_json_num(e, "work_aero_J", f->work_aero_J);
    cli_json_num(e, "work_ground_J", f->work_ground_J);
    cli_json_int(j, "touchdowns", f->touchdowns);
    if (f->control.enabled) {
        const lf_flight_control *c = &f->control;
        cli_json *k = cli_json_child(j, "control");
        if (c->engage_time_s >= 0) {
            cli_json_num(k, "engage_time_s", c->engage_time_s);
        } else {
            cli_json_null(k, "engage_time_s");
        }
        cli_json_int(k, "updates", c->updates);
        cli_json_num(k, "elevator_min_deg", c->elevator_min_rad * 57.29577951308232);
        cli_json_num(k, "elevator_max_deg", c->elevator_max_rad * 57.29577951308232);
        cli_json_num(k, "max_elevator_rate_deg_s",
                     c->max_abs_elevator_rate_rad_s * 57.29577951308232);
        cli_json_num(k, "frequency_min_hz", c->frequency_min_hz);
        cli_json_num(k, "frequency_max_hz", c->frequency_max_hz);
        cli_json_num(k, "max_frequency_rate_hz_s", c->max_abs_frequency_rate_hz_s);
        cli_json_num(k, "max_cycle_elec_power_W", c->max_cycle_elec_power_W);
        cli_json_num(k, "elec_energy_J", c->elec_energy_J);
        cli_json *l = cli_json_child(k, "time_at_limit_s");
        cli_json_num(l, "elevator_travel", c->time_elevator_travel_s);
        cli_json_num(l, "elevator_rate", c->time_elevator_rate_s);
        cli_json_num(l, "frequency_max", c->time_frequency_max_s);
        cli_json_num(l, "power", c->time_power_limit_s);
        cli_json_num(l, "frequency_rate", c->time_frequency_rate_s);
    }
}

size_t cli_fo_samples_capacity(const struct lf_model *m, double dt_s)
{
    double dt = dt_s > 0 ? dt_s : m->flight.output_dt_s;
    size_t stance = m->flight.start == LF_START_LEAP ? lf_leap_samples_bound(&m->leap) : 0;
    return stance + (size_t)(m->flight.t_end_s / dt) + 64;
}

/* SPDX-License-Identifier: MIT */
/* Report section "What it takes to fly" (docs/flies.md), written when [control] is on (the
 * design of examples/flies.ini): the keys changed from the paper's vehicle, the flight from
 * rest (leap, hand-over, capture, the loops), the controller's commands and the actuator
 * histories against their limits, the design orbit's trim and a small Monte Carlo over mass,
 * spring, body drag and a vertical gust (the sweep engine's Latin hypercube).
 *
 * The paper's vehicle is read from paper.ini beside the (last) --config file; without it the
 * section says so and lists no changes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/config.h"
#include "leapflap/control.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "leapflap/sweep.h"
#include "report.h"

#define DEG (180.0 / M_PI)
#define MC_CASES 8     /* the report's Monte Carlo (bench/flies_mc.sh runs more) */
#define MC_SEED 1      /* its Latin-hypercube seed */
#define MAX_LINES 2000 /* lines of a config dump compared */

/* The config dump of @p m as text (malloc'd), or NULL. */
static char *dump_model(const lf_model *m)
{
    lf_model copy = *m;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_bind(&copy, &cfg, &err) != LF_OK) {
        return NULL;
    }
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) {
        return NULL;
    }
    lf_config_dump(&cfg, f);
    fclose(f);
    return text;
}

/* Split a dump into "section.key" names (NAMELEN each, in @p names) and values (pointers into
 * @p text, changed in place). */
#define NAMELEN 128
static int parse_dump(char *text, char *names, char **val, int cap)
{
    int n = 0;
    char section[64] = "";
    char *save = NULL;
    for (char *line = strtok_r(text, "\n", &save); line && n < cap;
         line = strtok_r(NULL, "\n", &save)) {
        if (line[0] == '[') {
            char *e = strchr(line, ']');
            if (e) {
                size_t l = (size_t)(e - line - 1);
                l = l < sizeof section - 1 ? l : sizeof section - 1;
                memcpy(section, line + 1, l);
                section[l] = 0;
            }
            continue;
        }
        char *eq = strstr(line, " = ");
        if (line[0] == ';' || !eq) {
            continue;
        }
        *eq = 0;
        char *v = eq + 3;
        char *c = strstr(v, " ;");
        if (c) {
            *c = 0;
        }
        snprintf(names + (size_t)n * NAMELEN, NAMELEN, "%s.%s", section, line);
        val[n] = v;
        n++;
    }
    return n;
}

static void changed_keys(cli_report *r)
{
    const char *cfgp = r->o->config_path;
    char path[4200];
    if (!cfgp) {
        cli_rep_notice(r, "info",
                       "No --config file: the changes from the paper's vehicle are "
                       "not listed.");
        return;
    }
    const char *slash = strrchr(cfgp, '/');
    int dl = slash ? (int)(slash - cfgp) : 1;
    snprintf(path, sizeof path, "%.*s/paper.ini", dl, slash ? cfgp : ".");
    lf_model ref;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&ref, &cfg, &err) != LF_OK ||
        lf_config_load_file(&cfg, path, &err) != LF_OK) {
        cli_rep_notice(r, "info",
                       "The paper's vehicle (%s) could not be read (%s): the changes are not "
                       "listed.",
                       path, err.msg);
        return;
    }
    char *ta = dump_model(&ref), *tb = dump_model(r->m);
    char *na_ = malloc(2 * (size_t)MAX_LINES * NAMELEN);
    char **vals = malloc(2 * (size_t)MAX_LINES * sizeof *vals);
    if (!ta || !tb || !na_ || !vals) {
        cli_rep_notice(r, "fail", "No memory to compare the configurations.");
        free(ta);
        free(tb);
        free(na_);
        free(vals);
        return;
    }
    char *ka = na_, *kb = na_ + (size_t)MAX_LINES * NAMELEN;
    char **va = vals, **vb = vals + MAX_LINES;
    int na = parse_dump(ta, ka, va, MAX_LINES);
    int nb = parse_dump(tb, kb, vb, MAX_LINES);
    cli_rep_printf(&r->body,
                   "<p>The keys whose values differ from the paper's vehicle (<code>%s</code>); "
                   "the reasons are in the configuration file's comments and "
                   "docs/flies.md.</p>\n<table><tr><th>key</th><th>paper</th><th>this "
                   "design</th></tr>\n",
                   path);
    int nchg = 0;
    if (na == nb) {
        for (int i = 0; i < na; i++) {
            const char *ki = ka + (size_t)i * NAMELEN;
            if (strcmp(ki, kb + (size_t)i * NAMELEN) == 0 && strcmp(va[i], vb[i]) != 0) {
                cli_rep_puts(&r->body, "<tr><td><code>");
                cli_rep_esc(&r->body, ki);
                cli_rep_puts(&r->body, "</code></td><td>");
                cli_rep_esc(&r->body, va[i]);
                cli_rep_puts(&r->body, "</td><td>");
                cli_rep_esc(&r->body, vb[i]);
                cli_rep_puts(&r->body, "</td></tr>\n");
                nchg++;
            }
        }
    }
    cli_rep_puts(&r->body, "</table>\n");
    cli_rep_printf(&r->body,
                   "<p>%d keys changed (SI values, as <code>config dump</code> "
                   "writes them).</p>\n",
                   nchg);
    free(ta);
    free(tb);
    free(na_);
    free(vals);
}

/* One flight of @p m from rest; samples malloc'd into *s (NULL when not wanted). */
static lf_status fly(const lf_model *m, lf_pipeline_result *res, lf_flight_sample **s,
                     lf_error *err)
{
    lf_pipeline_opts po;
    lf_pipeline_opts_default(&po);
    if (s) {
        size_t cap = lf_leap_samples_bound(&m->leap) +
                     (size_t)(m->flight.t_end_s / m->flight.output_dt_s) + 64;
        *s = malloc(cap * sizeof **s);
        if (!*s) {
            lf_error_set(err, LF_ENOMEM, "report: no memory for %zu flight samples", cap);
            return LF_ENOMEM;
        }
        po.samples = *s;
        po.samples_cap = cap;
    }
    return lf_pipeline_run(m, &po, res, err);
}

static void actuator_figures(cli_report *r, const lf_model *m, const lf_flight_sample *s, size_t n)
{
    const lf_control_def *cd = &m->control;
    double *buf = malloc(n * 12 * sizeof *buf);
    if (!buf) {
        cli_rep_notice(r, "fail", "No memory for the actuator figures.");
        return;
    }
    double *t = buf, *de = buf + n, *dc = buf + 2 * n, *f = buf + 3 * n, *fc = buf + 4 * n;
    double *pe = buf + 5 * n, *z = buf + 6 * n, *V = buf + 7 * n, *th = buf + 8 * n;
    double *mode = buf + 9 * n, *lo = buf + 10 * n, *hi = buf + 11 * n;
    for (size_t i = 0; i < n; i++) {
        t[i] = s[i].t_s;
        de[i] = s[i].elevator_rad * DEG;
        dc[i] = s[i].elevator_cmd_rad * DEG;
        f[i] = s[i].frequency_hz;
        fc[i] = s[i].frequency_cmd_hz;
        pe[i] = s[i].elec_power_W;
        z[i] = s[i].z_m;
        V[i] = s[i].airspeed_m_s;
        th[i] = s[i].pitch_rad * DEG;
        mode[i] = s[i].control_mode;
    }
    char cap[800];
    int ni = (int)n;
    cli_rep_figs_begin(r);
    {
        for (size_t i = 0; i < n; i++) {
            lo[i] = cd->elevator_min_rad * DEG;
            hi[i] = cd->elevator_max_rad * DEG;
        }
        cli_series ss[4] = {{t, de, ni, "elevator delta", 0},
                            {t, dc, ni, "command", 1},
                            {t, lo, ni, "travel limits", 2},
                            {t, hi, ni, NULL, 2}};
        cli_axes ax = {0};
        ax.title = "Elevator: deflection and command against its travel";
        ax.xlabel = "time t [s]";
        ax.ylabel = "elevator delta [deg]";
        snprintf(cap, sizeof cap,
                 "The elevator deflection (a simulator state: servo lag %.3f s, rate limit "
                 "%.0f deg/s) and the command held over each flap cycle, with the travel "
                 "[%.0f, %.0f] deg.",
                 cd->servo_tau_s, cd->elevator_rate_rad_s * DEG, cd->elevator_min_rad * DEG,
                 cd->elevator_max_rad * DEG);
        cli_rep_fig_lines(r, "fly-elevator", cap, &ax, ss, 4);
    }
    {
        for (size_t i = 0; i < n; i++) {
            hi[i] = cd->frequency_max_hz;
        }
        cli_series ss[3] = {
            {t, f, ni, "frequency f", 0}, {t, fc, ni, "command", 1}, {t, hi, ni, "f_max", 2}};
        cli_axes ax = {0};
        ax.title = "Flapping frequency (the throttle) against its maximum";
        ax.xlabel = "time t [s]";
        ax.ylabel = "frequency [Hz]";
        snprintf(cap, sizeof cap,
                 "The motor's flapping frequency (lag %.2f s, spin-up limit %.0f Hz/s) and its "
                 "command, with f_max = %.1f Hz.",
                 cd->motor_tau_s, cd->frequency_rate_hz_s, cd->frequency_max_hz);
        cli_rep_fig_lines(r, "fly-frequency", cap, &ax, ss, 3);
    }
    {
        for (size_t i = 0; i < n; i++) {
            hi[i] = cd->power_max_W;
        }
        cli_series ss[2] = {{t, pe, ni, "electrical power", 0}, {t, hi, ni, "power limit", 2}};
        cli_axes ax = {0};
        ax.title = "Electrical power against the motor's limit";
        ax.xlabel = "time t [s]";
        ax.ylabel = "power [W]";
        snprintf(cap, sizeof cap,
                 "Instantaneous electrical power max(P_wing, 0)/eta (eta = %.2f); the limit "
                 "%.1f W applies to the cycle mean (docs/control.md).",
                 cd->drive_efficiency, cd->power_max_W);
        cli_rep_fig_lines(r, "fly-power", cap, &ax, ss, 2);
    }
    {
        const char *yl[3] = {"height z [m]", "airspeed V [m/s]", "pitch [deg], mode x 10"};
        for (size_t i = 0; i < n; i++) {
            lo[i] = 10.0 * mode[i];
        }
        cli_series ss[4] = {{t, z, ni, "height", 0},
                            {t, V, ni, "airspeed", 0},
                            {t, th, ni, "pitch", 0},
                            {t, lo, ni, "mode: 0 launch, 20 capture, 10 loops", 1}};
        int first[3] = {0, 1, 2}, count[3] = {1, 1, 2};
        snprintf(cap, sizeof cap,
                 "The flight from rest: height, airspeed and pitch, with the controller's mode "
                 "(launch, capture, the LQR loops).");
        cli_rep_fig_panels(r, "fly-flight", cap, "The leap, the capture and the flight",
                           "time t [s]", 3, yl, ss, first, count);
    }
    cli_rep_figs_end(r);
    free(buf);
}

static double trim_table(cli_report *r)
{
    lf_control_design d;
    lf_error err;
    lf_error_clear(&err);
    if (lf_control_design_run(r->m, &d, &err) != LF_OK) {
        cli_rep_notice(r, "fail", "The design orbit could not be trimmed: %s", err.msg);
        r->stage_failed++;
        return NAN;
    }
    cli_rep_printf(&r->body,
                   "<p>The design orbit ([trim], the controller's reference): level flight at "
                   "%.2f m/s, %.3f Hz, elevator trim %.2f deg, theta_a %.2f deg, period "
                   "%.4f s; the closed loop's multipliers are those of docs/control.md's "
                   "method. (One point of the trim curve; <code>leapflap trim --map</code> "
                   "traces the curve where it exists.)</p>\n",
                   d.speed_ref_m_s, d.frequency_hz, d.elevator_trim_rad * DEG, d.theta_a_rad * DEG,
                   d.period_s);
    /* the trim curve about the design speed: continuation from the design orbit's trim */
    cli_rep_puts(&r->body,
                 "<p>The trim curve of this vehicle ([trim] at each speed, continued "
                 "from the neighbouring speed; as <code>leapflap trim --map</code>):</p>\n"
                 "<table><tr><th>speed [m/s]</th><th>frequency [Hz]</th><th>tail "
                 "incidence [deg]</th><th>mean wing power [W]</th><th>largest "
                 "|&mu;|</th><th></th></tr>\n");
    lf_model tm = *r->m;
    lf_trim_result prev, cur;
    memset(&prev, 0, sizeof prev);
    lf_error_clear(&err);
    tm.trim.speed_m_s = r->m->trim.speed_m_s;
    int have = lf_trim_run(&tm, &prev, &err) == LF_OK && prev.found;
    const lf_trim_result center = prev;
    for (int dir = -1; dir <= 1; dir += 2) {
        lf_trim_result g = center;
        int ok = have;
        for (int k = dir < 0 ? 0 : 1; k <= 2; k++) {
            tm.trim.speed_m_s = r->m->trim.speed_m_s + dir * (double)k;
            lf_error_clear(&err);
            int found = ok && lf_trim_run_from(&tm, &g, &cur, &err) == LF_OK && cur.found;
            cli_rep_printf(&r->body, "<tr><td>%.1f</td>", tm.trim.speed_m_s);
            if (found) {
                cli_rep_printf(
                    &r->body,
                    "<td>%.3f</td><td>%.2f</td><td>%.3f</td><td>%.4f</td><td>%s</td></tr>\n",
                    cur.frequency_hz, cur.tail_incidence_rad * DEG, cur.mean_power_W,
                    cur.max_abs_multiplier, cur.stable ? "stable" : "unstable");
                g = cur;
            } else {
                cli_rep_puts(&r->body, "<td colspan=5>no trim: ");
                cli_rep_esc(&r->body, err.msg[0] ? err.msg : cur.reason);
                cli_rep_puts(&r->body, "</td></tr>\n");
                ok = 0;
            }
        }
    }
    cli_rep_puts(&r->body, "</table>\n");
    return d.speed_ref_m_s;
}

static void monte_carlo(cli_report *r, double vehicle_kg, double vref_m_s)
{
    const lf_model *m = r->m;
    lf_error err;
    lf_error_clear(&err);
    lf_sweep *sw = NULL;
    char spec[5][160];
    snprintf(spec[0], sizeof spec[0], "body.mass_kg=%.17g:%.17g",
             m->body.mass_kg - 0.1 * vehicle_kg, m->body.mass_kg + 0.1 * vehicle_kg);
    snprintf(spec[1], sizeof spec[1], "spring.stiffness_Nm_per_radian=%.17g:%.17g",
             0.9 * m->spring.stiffness_Nm_per_radian, 1.1 * m->spring.stiffness_Nm_per_radian);
    snprintf(spec[2], sizeof spec[2], "flight.body_cda_m2=%.17g:%.17g", 0.8 * m->flight.body_cda_m2,
             1.2 * m->flight.body_cda_m2);
    snprintf(spec[3], sizeof spec[3], "flight.body_cda_legs_m2=%.17g:%.17g",
             0.8 * m->flight.body_cda_legs_m2, 1.2 * m->flight.body_cda_legs_m2);
    snprintf(spec[4], sizeof spec[4], "flight.gust_start_s=0:%.17g", m->flight.t_end_s);
    lf_model base = *m;
    base.flight.gust_shape = 1;
    base.flight.gust_speed_m_s = 1.0;
    lf_status st = lf_sweep_create(&base, &sw, &err);
    for (int a = 0; a < 5 && st == LF_OK; a++) {
        st = lf_sweep_add_vary(sw, spec[a], &err);
    }
    if (st == LF_OK) {
        st = lf_sweep_set_lhs(sw, MC_CASES, MC_SEED, &err);
    }
    if (st == LF_OK) {
        st = lf_sweep_prepare(sw, &err);
    }
    if (st != LF_OK) {
        cli_rep_notice(r, "fail", "The Monte Carlo could not be set up: %s", err.msg);
        r->stage_failed++;
        lf_sweep_free(sw);
        return;
    }
    int ok = 0, strict = 0;
    cli_rep_printf(&r->body,
                   "<p>Monte Carlo: %d Latin-hypercube cases (seed %d) over the body mass "
                   "&plusmn;10 %% of the vehicle's, the spring stiffness &plusmn;10 %%, both body "
                   "drag areas &plusmn;20 %% and a 1 m/s upward 1-cosine gust of %.2f s at a "
                   "random instant in [0, %.0f] s; each flown from rest for %.0f s. Success: "
                   "steady at the end on the design orbit (the loops engaged, the airspeed within "
                   "capture_speed_tol_m_s of the orbit's) with the mean climb within the steady "
                   "tolerance %.2f m/s of level or above.</p>\n<table><tr><th>case</th><th>mass "
                   "[g]</th><th>k [N m/rad]</th><th>CdA [cm&sup2;]</th><th>gust at "
                   "[s]</th><th>outcome</th><th>steady V [m/s]</th><th>climb "
                   "[m/s]</th></tr>\n",
                   MC_CASES, MC_SEED, base.flight.gust_duration_s, m->flight.t_end_s,
                   m->flight.t_end_s, m->flight.steady_tol_m_s);
    for (long i = 0; i < MC_CASES; i++) {
        lf_model c;
        lf_pipeline_result res;
        if (lf_sweep_case_model(sw, i, &c, &err) != LF_OK) {
            cli_rep_printf(&r->body, "<tr><td>%ld</td><td colspan=7>", i);
            cli_rep_esc(&r->body, err.msg);
            cli_rep_puts(&r->body, "</td></tr>\n");
            continue;
        }
        lf_status fs = fly(&c, &res, NULL, &err);
        /* steady on the design orbit: the loops engaged, the airspeed within the capture's
         * tolerance of the orbit's, level or climbing within the steady tolerance */
        int good =
            fs == LF_OK && res.flight.steady.reached && res.flight.control.engage_time_s >= 0 &&
            fabs(res.flight.steady.speed_m_s - vref_m_s) <= m->control.capture_speed_tol_m_s &&
            res.flight.steady.climb_rate_m_s >= -m->flight.steady_tol_m_s;
        ok += good;
        strict += good && res.flight.steady.climb_rate_m_s >= 0;
        cli_rep_printf(&r->body,
                       "<tr><td>%ld</td><td>%.1f</td><td>%.3f</td><td>%.2f</td><td>%.1f</td>"
                       "<td>%s</td>",
                       i, 1e3 * c.body.mass_kg, c.spring.stiffness_Nm_per_radian,
                       1e4 * c.flight.body_cda_m2, c.flight.gust_start_s,
                       fs == LF_OK ? lf_flight_outcome_name(res.flight.outcome) : "failed");
        if (fs == LF_OK && res.flight.steady.reached) {
            cli_rep_printf(&r->body, "<td>%.2f</td><td>%+.4f</td></tr>\n",
                           res.flight.steady.speed_m_s, res.flight.steady.climb_rate_m_s);
        } else {
            cli_rep_puts(&r->body, "<td>-</td><td>-</td></tr>\n");
        }
    }
    cli_rep_puts(&r->body, "</table>\n");
    cli_rep_kv_begin(r);
    cli_rep_kv(r, "Monte Carlo success", "%d / %d", ok, MC_CASES);
    cli_rep_kv(r, "of them with climb >= 0", "%d", strict);
    cli_rep_kv_end(r);
    lf_sweep_free(sw);
}

void cli_rep_section_fly(cli_report *r)
{
    const lf_model *m = r->m;
    if (!m->control.enabled) {
        return;
    }
    cli_rep_section_begin(
        r, "fly", "What it takes to fly",
        "The paper's vehicle cannot fly as printed (the reproduction above). This section is "
        "the design of this configuration flown from rest with its controller (docs/flies.md, "
        "docs/control.md): the leap, the hand-over, the capture and the loops.");
    changed_keys(r);
    lf_pipeline_result res;
    lf_flight_sample *s = NULL;
    lf_error err;
    lf_error_clear(&err);
    if (fly(m, &res, &s, &err) != LF_OK) {
        cli_rep_notice(r, "fail", "The flight from rest could not be simulated: %s", err.msg);
        r->stage_failed++;
        free(s);
        cli_rep_section_end(r);
        return;
    }
    const lf_flight_result *f = &res.flight;
    const lf_flight_control *c = &f->control;
    cli_rep_kv_begin(r);
    cli_rep_kv(r, "lift-off", "%.2f m/s at %.1f deg", res.liftoff_speed_m_s,
               res.liftoff_angle_rad * DEG);
    cli_rep_kv(r, "pitch rate after the hand-over", "%+.2f rad/s", res.handover.q_after_rad_s);
    cli_rep_kv(r, "loops engaged (capture ends)", "%.2f s", c->engage_time_s);
    if (f->steady.reached) {
        cli_rep_kv(r, "steady from", "%.2f s", f->steady.time_s);
        cli_rep_kv(r, "steady airspeed / climb", "%.2f m/s / %+.4f m/s", f->steady.speed_m_s,
                   f->steady.climb_rate_m_s);
    }
    cli_rep_kv(r, "outcome", "%s at %.1f s", lf_flight_outcome_name(f->outcome), f->event_time_s);
    cli_rep_kv(r, "energy gap", "%.2g J",
               f->energy_final_J - f->energy_initial_J - f->work_aero_J - f->work_ground_J);
    cli_rep_kv_end(r);
    cli_rep_puts(&r->body, "<p>");
    cli_rep_esc(&r->body, f->reason);
    cli_rep_puts(&r->body, "</p>\n");
    const lf_control_def *cd = &m->control;
    cli_rep_printf(
        &r->body,
        "<table><tr><th>actuator</th><th>flown</th><th>limit</th><th>time at the "
        "limit</th></tr>\n"
        "<tr><td>elevator</td><td>%.2f .. %.2f deg</td><td>%.1f .. %.1f deg</td><td>%.3f "
        "s</td></tr>\n"
        "<tr><td>elevator rate</td><td>%.0f deg/s</td><td>%.0f deg/s</td><td>%.3f s</td></tr>\n"
        "<tr><td>frequency</td><td>%.2f .. %.2f Hz</td><td>0 .. %.1f Hz</td><td>%.3f "
        "s</td></tr>\n"
        "<tr><td>spin-up</td><td>%.2f Hz/s</td><td>%.1f Hz/s</td><td>%.3f s</td></tr>\n"
        "<tr><td>cycle-mean electrical power</td><td>%.2f W</td><td>%.1f W</td><td>%.3f s "
        "(command capped)</td></tr>\n</table>\n",
        c->elevator_min_rad * DEG, c->elevator_max_rad * DEG, cd->elevator_min_rad * DEG,
        cd->elevator_max_rad * DEG, c->time_elevator_travel_s, c->max_abs_elevator_rate_rad_s * DEG,
        cd->elevator_rate_rad_s * DEG, c->time_elevator_rate_s, c->frequency_min_hz,
        c->frequency_max_hz, cd->frequency_max_hz, c->time_frequency_max_s,
        c->max_abs_frequency_rate_hz_s, cd->frequency_rate_hz_s, c->time_frequency_rate_s,
        c->max_cycle_elec_power_W, cd->power_max_W, c->time_power_limit_s);
    actuator_figures(r, m, s, res.nsamples);
    free(s);
    double vref = trim_table(r);
    monte_carlo(r, res.mass_kg, vref);
    cli_rep_section_end(r);
}

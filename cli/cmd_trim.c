/* SPDX-License-Identifier: MIT */
/* leapflap trim: the periodic orbit over one flap period (shooting) for the
 * requested condition ([trim]), its Floquet multipliers and a stable /
 * unstable verdict. Writes the orbit (trim_orbit.csv, two periods), the
 * multipliers (trim_floquet.csv) and figures. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "flight_out.h"
#include "json.h"
#include "leapflap/model.h"
#include "outfile.h"
#include "plot.h"

#define RAD2DEG 57.29577951308232

static void usage(FILE *out)
{
    fprintf(
        out,
        "usage: leapflap trim [--config FILE] [--set SECTION.KEY=VAL ...] [--json] [--out DIR]\n"
        "                     [--no-figures] [--quiet]\n\n"
        "Find the periodic flight over one flap period (single shooting, Newton with a\n"
        "finite-difference Jacobian, continuation from the vehicle's own orbit) for\n"
        "  [trim] condition = level        mean climb 0 at speed_m_s (two unknowns)\n"
        "                     climb        mean climb rate = climb_rate_m_s (one unknown)\n"
        "                     speed        mean airspeed = speed_m_s (one unknown)\n"
        "                     speed_climb  both (two unknowns)\n"
        "  [trim] unknowns  = frequency | theta_a | tail_incidence | frequency_theta_a |\n"
        "                     frequency_tail_incidence | theta_a_tail_incidence\n"
        "  speed_m_s (m/s), climb_rate_m_s (m/s), tol (1), fd_step (1), rtol (1),\n"
        "  max_iter, settle_periods, verify_periods\n"
        "then the Floquet multipliers of the monodromy matrix of (u, w, q, pitch and the\n"
        "wings' separation states): stable when all |mu| < 1. The starting values are\n"
        "[wing] frequency_hz (Hz), theta_a_rad (rad) and [tail] incidence_rad (rad).\n\n"
        "Files in DIR: trim_orbit.csv (two periods, columns as fly.csv),\n"
        "trim_floquet.csv (re, im, abs), trim_orbit_displacement.svg, trim_orbit_speed.svg,\n"
        "trim_floquet.svg.\n"
        "JSON key trim {found, reason, frequency_hz, theta_a_deg, tail_incidence_deg,\n"
        "period_s, iterations, residual, mean_speed_m_s, mean_climb_m_s, mean_alpha_deg,\n"
        "floquet_multipliers [{re, im, abs}], max_abs_multiplier, stable, verify_periods,\n"
        "verify_drift, x0 {u_m_s, w_m_s, q_rad_s, pitch_deg}}.\n"
        "Exit status 1 when no trim is found (the reason in words).\n\n%s",
        cli_common_help);
}

static int write_floquet(const cli_opts *o, const lf_trim_result *t)
{
    cli_outfile *f = cli_out_open(o->outdir, "trim_floquet.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "index,re,im,abs\n");
    for (int i = 0; i < t->nmult; i++) {
        fprintf(fp, "%d,%.12g,%.12g,%.12g\n", i, t->mult_re[i], t->mult_im[i],
                hypot(t->mult_re[i], t->mult_im[i]));
    }
    return cli_out_commit(f);
}

static int floquet_figure(const cli_opts *o, const lf_trim_result *t, char *err, size_t n)
{
    double cx[181], cy[181];
    for (int i = 0; i <= 180; i++) {
        cx[i] = cos(i * 2 * 3.14159265358979323846 / 180);
        cy[i] = sin(i * 2 * 3.14159265358979323846 / 180);
    }
    cli_series s[2] = {{cx, cy, 181, "unit circle", 1},
                       {t->mult_re, t->mult_im, t->nmult, "Floquet multipliers", 3}};
    cli_axes ax;
    memset(&ax, 0, sizeof ax);
    ax.title = t->stable ? "Floquet multipliers of the trim (stable)"
                         : "Floquet multipliers of the trim (unstable)";
    ax.xlabel = "Re mu [1]";
    ax.ylabel = "Im mu [1]";
    ax.equal_aspect = 1;
    char path[4096];
    cli_path(o, "trim_floquet.svg", path, sizeof path);
    return cli_plot_lines(path, &ax, s, 2, err, n);
}

static const char *trim_stop_name(int stop)
{
    static const char *const k[] = {"converged", "no_orbit", "local_minimum", "integration_failure",
                                    "budget"};
    return stop >= 0 && stop < 5 ? k[stop] : "unknown";
}

/* A number or null (margins not evaluated are NAN). */
static void num_or_null(cli_json *j, const char *key, double v)
{
    if (isfinite(v)) {
        cli_json_num(j, key, v);
    } else {
        cli_json_null(j, key);
    }
}

static void avg_json(cli_json *tj, const lf_trim_avg *a)
{
    cli_json *aj = cli_json_child(tj, "averaged");
    cli_json_bool(aj, "evaluated", a->evaluated);
    cli_json_bool(aj, "found", a->found);
    cli_json_bool(aj, "feasible", a->feasible);
    cli_json_str(aj, "verdict", a->verdict);
    if (a->found) {
        cli_json_num(aj, "speed_m_s", a->speed_m_s);
        cli_json_num(aj, "climb_m_s", a->climb_m_s);
        cli_json_num(aj, "alpha_deg", a->alpha_rad * RAD2DEG);
        cli_json_num(aj, "pitch_deg", a->pitch_rad * RAD2DEG);
        cli_json_num(aj, "frequency_hz", a->frequency_hz);
        cli_json_num(aj, "theta_a_deg", a->theta_a_rad * RAD2DEG);
        cli_json_num(aj, "tail_incidence_deg", a->tail_incidence_rad * RAD2DEG);
        cli_json_num(aj, "mean_power_W", a->mean_power_W);
    }
    num_or_null(aj, "cl_required", a->cl_required);
    num_or_null(aj, "cl_max", a->cl_max);
    num_or_null(aj, "cl_max_alpha_deg", a->cl_max_alpha_rad * RAD2DEG);
    num_or_null(aj, "cl_max_frequency_hz", a->cl_max_frequency_hz);
    cli_json *mj = cli_json_child(aj, "margins");
    num_or_null(mj, "lift", a->margin_lift);
    num_or_null(mj, "thrust", a->margin_thrust);
    num_or_null(mj, "pitch", a->margin_pitch);
    num_or_null(mj, "stall", a->margin_stall);
    cli_json_null(mj, "power"); /* no motor power limit in the model yet */
}

int cli_cmd_trim(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "trim");
    int rc = cli_fo_parse_common(argc, argv, &o, usage);
    if (rc >= 0) {
        return rc;
    }
    static lf_model m;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    rc = cli_fo_load_model(&o, &m, &cfg);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    static lf_trim_result t;
    static const char *const cn[] = {"level", "climb", "speed", "speed_climb"};
    cli_info(&o,
             "trim (%s): %d flap periods from the guess, Newton (at most %d iterations), then "
             "%d periods to verify",
             cn[m.trim.condition], m.trim.settle_periods, m.trim.max_iter, m.trim.verify_periods);
    lf_status st = lf_trim_run(&m, &t, &err);
    if (st != LF_OK && st != LF_EMODEL) {
        return cli_fail("trim", &err);
    }
    cli_info(&o, "%s", t.reason);
    int figs = 0;
    if (cli_make_outdir(&o) != 0) {
        return CLI_EXIT_USAGE;
    }
    if (t.found) {
        size_t cap = 2 * 100 + 16, n = 0;
        lf_flight_sample *smp = calloc(cap, sizeof *smp);
        if (!smp) {
            cli_error("trim", "out of memory");
            return CLI_EXIT_FAIL;
        }
        lf_status so = lf_trim_orbit(&m, &t, 2, smp, cap, &n, &err);
        if (so != LF_OK) {
            free(smp);
            return cli_fail("trim", &err);
        }
        if (cli_fo_write_csv(&o, "trim_orbit.csv", smp, n) != 0 || write_floquet(&o, &t) != 0) {
            free(smp);
            return CLI_EXIT_FAIL;
        }
        if (!o.no_figures) {
            char perr[512] = "";
            if (cli_fo_figures(&o, "trim_orbit", "trimmed orbit (two periods)", smp, n, 0.0, perr,
                               sizeof perr) != 0 ||
                floquet_figure(&o, &t, perr, sizeof perr) != 0) {
                cli_error("trim", "figure: %s", perr);
                free(smp);
                return CLI_EXIT_FAIL;
            }
            figs = 1;
        }
        free(smp);
    } else {
        cli_error("trim", "%s", err.msg);
    }
    if (o.json) {
        cli_json *j = cli_json_object();
        cli_json_str(j, "command", "trim");
        cli_json *tj = cli_json_child(j, "trim");
        cli_json_bool(tj, "found", t.found);
        cli_json_str(tj, "reason", t.reason);
        cli_json_int(tj, "iterations", t.iterations);
        cli_json_str(tj, "stop", trim_stop_name(t.stop));
        avg_json(tj, &t.avg);
        if (t.found) {
            cli_json_num(tj, "frequency_hz", t.frequency_hz);
            cli_json_num(tj, "theta_a_deg", t.theta_a_rad * RAD2DEG);
            cli_json_num(tj, "tail_incidence_deg", t.tail_incidence_rad * RAD2DEG);
            cli_json_num(tj, "period_s", t.period_s);
            cli_json_num(tj, "residual", t.residual);
            cli_json_num(tj, "mean_speed_m_s", t.mean_speed_m_s);
            cli_json_num(tj, "mean_climb_m_s", t.mean_climb_m_s);
            cli_json_num(tj, "mean_alpha_deg", t.mean_alpha_rad * RAD2DEG);
            cli_json *fm = cli_json_array(tj, "floquet_multipliers");
            for (int i = 0; i < t.nmult; i++) {
                cli_json *e = cli_json_push_object(fm);
                cli_json_num(e, "re", t.mult_re[i]);
                cli_json_num(e, "im", t.mult_im[i]);
                cli_json_num(e, "abs", hypot(t.mult_re[i], t.mult_im[i]));
            }
            cli_json_num(tj, "max_abs_multiplier", t.max_abs_multiplier);
            cli_json_bool(tj, "stable", t.stable);
            cli_json_int(tj, "verify_periods", m.trim.verify_periods);
            cli_json_num(tj, "verify_drift", t.verify_drift);
            cli_json *x = cli_json_child(tj, "x0");
            cli_json_num(x, "u_m_s", t.x0[0]);
            cli_json_num(x, "w_m_s", t.x0[1]);
            cli_json_num(x, "q_rad_s", t.x0[2]);
            cli_json_num(x, "pitch_deg", t.x0[3] * RAD2DEG);
        } else {
            cli_json_null(tj, "frequency_hz");
            cli_json_null(tj, "theta_a_deg");
            cli_json_null(tj, "floquet_multipliers");
            cli_json_null(tj, "stable");
        }
        cli_json *fl = cli_json_array(j, "files");
        if (t.found) {
            cli_json_push_str(fl, "trim_orbit.csv");
            cli_json_push_str(fl, "trim_floquet.csv");
            if (figs) {
                cli_json_push_str(fl, "trim_orbit_displacement.svg");
                cli_json_push_str(fl, "trim_orbit_speed.svg");
                cli_json_push_str(fl, "trim_floquet.svg");
            }
        }
        cli_json_print(j, stdout);
        cli_json_free(j);
    }
    return t.found ? CLI_EXIT_OK : CLI_EXIT_FAIL;
}

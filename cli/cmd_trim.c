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
        "                     [--no-figures] [--quiet] [--map SECTION.KEY=LO:HI:N]\n\n"
        "Find the periodic flight over one flap period for\n"
        "  [trim] condition = level        mean climb 0 at speed_m_s (two unknowns)\n"
        "                     climb        mean climb rate = climb_rate_m_s (one unknown)\n"
        "                     speed        mean airspeed = speed_m_s (one unknown)\n"
        "                     speed_climb  both (two unknowns)\n"
        "  [trim] unknowns  = frequency | theta_a | tail_incidence | frequency_theta_a |\n"
        "                     frequency_tail_incidence | theta_a_tail_incidence\n"
        "First the cycle-averaged model (body state frozen, loads averaged over a cycle):\n"
        "the required and the largest mean C_L, thrust and pitch-trim margins; when one\n"
        "says no orbit can exist (below -margin_tolerance) the trim says so and stops.\n"
        "Then single shooting: Newton with a finite-difference Jacobian (jacobian =\n"
        "forward|central, fd_step), an Armijo line search, Levenberg-Marquardt steps, a\n"
        "homotopy from the guess (guess = averaged|settle; the averaged model's trim, a\n"
        "settled simulation), separation = fixed_point|newton; the stop reason in words.\n"
        "  speed_m_s (m/s), climb_rate_m_s (m/s), tol (1), fd_step (1), rtol (1),\n"
        "  max_iter, settle_periods, verify_periods, max_frequency_hz (Hz),\n"
        "  tail_travel_rad (rad), margin_tolerance (1)\n"
        "then the Floquet multipliers of the monodromy matrix of (u, w, q, pitch and the\n"
        "wings' separation states): stable when all |mu| < 1. The starting values are\n"
        "[wing] frequency_hz (Hz), theta_a_rad (rad) and [tail] incidence_rad (rad).\n\n"
        "Files in DIR: trim_orbit.csv (two periods, columns as fly.csv),\n"
        "trim_floquet.csv (re, im, abs), trim_orbit_displacement.svg, trim_orbit_speed.svg,\n"
        "trim_floquet.svg.\n"
        "JSON key trim {found, reason, iterations, stop (converged | no_orbit |\n"
        "local_minimum | integration_failure | budget), averaged {evaluated, found,\n"
        "feasible, verdict, its trim, cl_required, cl_max, margins {lift, thrust, pitch,\n"
        "stall, power}}, frequency_hz, theta_a_deg, tail_incidence_deg,\n"
        "period_s, residual, mean_speed_m_s, mean_climb_m_s, mean_alpha_deg, mean_power_W,\n"
        "floquet_multipliers [{re, im, abs}], max_abs_multiplier, stable, verify_periods,\n"
        "verify_drift, x0 {u_m_s, w_m_s, q_rad_s, pitch_deg}}.\n"
        "Exit status 1 when no trim is found (the reason in words).\n\n"
        "--map SECTION.KEY=LO:HI:N traces a trim curve over N >= 2 evenly spaced values of\n"
        "a numeric key (e.g. trim.speed_m_s=6:14:9): each point starts from the previous\n"
        "point's orbit (continuation; the averaged model's margins at every point), then\n"
        "the points that failed are tried again from their found neighbour above. Files:\n"
        "trim_map.csv (one row a point: value, found, stop, frequency_hz, theta_a_deg,\n"
        "tail_incidence_deg, pitch_deg, mean_alpha_deg, mean_speed_m_s, mean_climb_m_s,\n"
        "mean_power_W, max_abs_multiplier, stable, mu1_re, mu1_im, mu2_re, mu2_im,\n"
        "iterations, verify_drift, margin_lift, margin_thrust, margin_pitch,\n"
        "avg_frequency_hz, avg_tail_incidence_deg, reason; empty fields where not found),\n"
        "trim_map.json (the same as {map: {key, points: [...]}}, also printed with --json)\n"
        "and trim_map.svg (frequency, tail incidence, theta_a, mean power and max |mu|\n"
        "against the value). Exit 0 when at least one point was found, else 1.\n\n%s",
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

/* ---- the trim curve (--map) ------------------------------------------------------ */

typedef struct map_def {
    char key[128]; /* section.key */
    double lo, hi;
    int n;
} map_def;

/* Parse "SECTION.KEY=LO:HI:N"; 0 or -1 with a message. */
static int map_parse(const char *arg, map_def *d)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg || (size_t)(eq - arg) >= sizeof d->key ||
        !memchr(arg, '.', (size_t)(eq - arg))) {
        cli_error("trim", "--map '%s': expected SECTION.KEY=LO:HI:N (e.g. trim.speed_m_s=6:14:9)",
                  arg);
        return -1;
    }
    memcpy(d->key, arg, (size_t)(eq - arg));
    d->key[eq - arg] = '\0';
    char buf[256];
    snprintf(buf, sizeof buf, "%s", eq + 1);
    char *c1 = strchr(buf, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c1 || !c2) {
        cli_error("trim", "--map '%s': expected LO:HI:N after '=' (e.g. 6:14:9)", arg);
        return -1;
    }
    *c1 = *c2 = '\0';
    const char *why = NULL;
    double nn;
    if (lf_parse_decimal(buf, &d->lo, &why) != LF_OK ||
        lf_parse_decimal(c1 + 1, &d->hi, &why) != LF_OK ||
        lf_parse_decimal(c2 + 1, &nn, &why) != LF_OK) {
        cli_error("trim", "--map '%s': LO, HI and N must be numbers (%s)", arg, why);
        return -1;
    }
    if (!(nn >= 2 && nn <= 1000 && nn == floor(nn)) || !(d->hi > d->lo)) {
        cli_error("trim",
                  "--map '%s': N = %g and LO = %g, HI = %g (allowed: an integer N in [2, 1000] "
                  "and HI > LO)",
                  arg, nn, d->lo, d->hi);
        return -1;
    }
    d->n = (int)nn;
    return 0;
}

static int map_set(lf_config *cfg, const map_def *d, double v, lf_error *err)
{
    char a[192];
    snprintf(a, sizeof a, "%s=%.17g", d->key, v);
    return lf_config_set(cfg, a, err) == LF_OK ? 0 : -1;
}

static void csv_num(FILE *fp, int have, double v)
{
    if (have && isfinite(v)) {
        fprintf(fp, ",%.10g", v);
    } else {
        fputs(",", fp);
    }
}

static int map_write_csv(const cli_opts *o, const map_def *d, const double *val,
                         const lf_trim_result *t)
{
    cli_outfile *f = cli_out_open(o->outdir, "trim_map.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp,
            "%s,found,stop,frequency_hz,theta_a_deg,tail_incidence_deg,pitch_deg,"
            "mean_alpha_deg,mean_speed_m_s,mean_climb_m_s,mean_power_W,max_abs_multiplier,"
            "stable,mu1_re,mu1_im,mu2_re,mu2_im,iterations,verify_drift,margin_lift,"
            "margin_thrust,margin_pitch,avg_frequency_hz,avg_tail_incidence_deg,reason\n",
            d->key);
    for (int i = 0; i < d->n; i++) {
        const lf_trim_result *r = &t[i];
        int h = r->found, h2 = h && r->nmult > 1;
        fprintf(fp, "%.10g,%d,%s", val[i], r->found, trim_stop_name(r->stop));
        csv_num(fp, h, r->frequency_hz);
        csv_num(fp, h, r->theta_a_rad * RAD2DEG);
        csv_num(fp, h, r->tail_incidence_rad * RAD2DEG);
        csv_num(fp, h, r->mean_pitch_rad * RAD2DEG);
        csv_num(fp, h, r->mean_alpha_rad * RAD2DEG);
        csv_num(fp, h, r->mean_speed_m_s);
        csv_num(fp, h, r->mean_climb_m_s);
        csv_num(fp, h, r->mean_power_W);
        csv_num(fp, h, r->max_abs_multiplier);
        csv_num(fp, h, r->stable);
        csv_num(fp, h, r->mult_re[0]);
        csv_num(fp, h, r->mult_im[0]);
        csv_num(fp, h2, r->mult_re[1]);
        csv_num(fp, h2, r->mult_im[1]);
        fprintf(fp, ",%d", r->iterations);
        csv_num(fp, h, r->verify_drift);
        csv_num(fp, 1, r->avg.margin_lift);
        csv_num(fp, 1, r->avg.margin_thrust);
        csv_num(fp, 1, r->avg.margin_pitch);
        csv_num(fp, r->avg.found, r->avg.frequency_hz);
        csv_num(fp, r->avg.found, r->avg.tail_incidence_rad * RAD2DEG);
        fputs(",\"", fp);
        for (const char *c = r->reason; *c; c++) { /* CSV quoting: double the quotes */
            if (*c == '"') {
                fputc('"', fp);
            }
            fputc(*c, fp);
        }
        fputs("\"\n", fp);
    }
    return cli_out_commit(f);
}

static void map_json_points(cli_json *mj, const map_def *d, const double *val,
                            const lf_trim_result *t)
{
    cli_json_str(mj, "key", d->key);
    cli_json *pa = cli_json_array(mj, "points");
    for (int i = 0; i < d->n; i++) {
        const lf_trim_result *r = &t[i];
        cli_json *p = cli_json_push_object(pa);
        cli_json_num(p, "value", val[i]);
        cli_json_bool(p, "found", r->found);
        cli_json_str(p, "stop", trim_stop_name(r->stop));
        cli_json_str(p, "reason", r->reason);
        cli_json_int(p, "iterations", r->iterations);
        if (r->found) {
            cli_json_num(p, "frequency_hz", r->frequency_hz);
            cli_json_num(p, "theta_a_deg", r->theta_a_rad * RAD2DEG);
            cli_json_num(p, "tail_incidence_deg", r->tail_incidence_rad * RAD2DEG);
            cli_json_num(p, "pitch_deg", r->mean_pitch_rad * RAD2DEG);
            cli_json_num(p, "mean_alpha_deg", r->mean_alpha_rad * RAD2DEG);
            cli_json_num(p, "mean_speed_m_s", r->mean_speed_m_s);
            cli_json_num(p, "mean_climb_m_s", r->mean_climb_m_s);
            cli_json_num(p, "mean_power_W", r->mean_power_W);
            cli_json_num(p, "max_abs_multiplier", r->max_abs_multiplier);
            cli_json_bool(p, "stable", r->stable);
            cli_json *fm = cli_json_array(p, "floquet_multipliers");
            for (int k = 0; k < r->nmult && k < 4; k++) { /* the dominant four */
                cli_json *e = cli_json_push_object(fm);
                cli_json_num(e, "re", r->mult_re[k]);
                cli_json_num(e, "im", r->mult_im[k]);
                cli_json_num(e, "abs", hypot(r->mult_re[k], r->mult_im[k]));
            }
            cli_json_num(p, "verify_drift", r->verify_drift);
        }
        avg_json(p, &r->avg);
    }
}

static int map_figure(const cli_opts *o, const map_def *d, const double *val,
                      const lf_trim_result *t, char *err, size_t errlen)
{
    int n = d->n, m = 0;
    double *buf = calloc((size_t)6 * (size_t)n, sizeof(double));
    if (!buf) {
        snprintf(err, errlen, "figure trim_map.svg: out of memory");
        return -1;
    }
    double *x = buf, *f = x + n, *it = f + n, *ta = it + n, *pw = ta + n, *mu = pw + n;
    for (int i = 0; i < n; i++) {
        if (t[i].found) {
            x[m] = val[i];
            f[m] = t[i].frequency_hz;
            it[m] = t[i].tail_incidence_rad * RAD2DEG;
            ta[m] = t[i].theta_a_rad * RAD2DEG;
            pw[m] = t[i].mean_power_W;
            mu[m] = t[i].max_abs_multiplier;
            m++;
        }
    }
    cli_series sr[5] = {{x, f, m, NULL, 4},
                        {x, it, m, NULL, 4},
                        {x, ta, m, NULL, 4},
                        {x, pw, m, NULL, 4},
                        {x, mu, m, NULL, 4}};
    const char *yl[5] = {"frequency [Hz]", "tail incidence [deg]", "theta_a [deg]",
                         "mean power [W]", "max |mu| [1]"};
    const int first[5] = {0, 1, 2, 3, 4}, count[5] = {1, 1, 1, 1, 1};
    char path[4096], title[256], xl[192];
    cli_path(o, "trim_map.svg", path, sizeof path);
    snprintf(title, sizeof title, "trim curve: %d of %d points found", m, n);
    snprintf(xl, sizeof xl, "%s", d->key);
    int rc = cli_plot_panels(path, title, xl, 5, yl, sr, first, count, err, errlen);
    free(buf);
    return rc;
}

static int run_map(const cli_opts *o, lf_model *m, lf_config *cfg, const map_def *d)
{
    lf_error err;
    lf_error_clear(&err);
    if (map_set(cfg, d, d->lo, &err) != 0 || map_set(cfg, d, d->hi, &err) != 0) {
        cli_error("trim", "--map %s: %s", d->key, err.msg);
        return CLI_EXIT_USAGE;
    }
    double *val = calloc((size_t)d->n, sizeof *val);
    lf_trim_result *t = calloc((size_t)d->n, sizeof *t);
    if (!val || !t) {
        free(val);
        free(t);
        cli_error("trim", "out of memory");
        return CLI_EXIT_FAIL;
    }
    int rc = CLI_EXIT_OK, nfound = 0;
    /* ascending, each point from the last found one; then the failed points again,
     * descending, from their found neighbour above (the other side of a fold) */
    for (int pass = 0; pass < 2 && rc == CLI_EXIT_OK; pass++) {
        const lf_trim_result *prev = NULL;
        for (int k = 0; k < d->n && rc == CLI_EXIT_OK; k++) {
            int i = pass == 0 ? k : d->n - 1 - k;
            val[i] = d->lo + (d->hi - d->lo) * i / (d->n - 1);
            if (pass == 1 && (t[i].found || !prev)) {
                prev = t[i].found ? &t[i] : NULL;
                continue;
            }
            map_set(cfg, d, val[i], &err);
            cli_info(o, "trim map: %s = %.6g (%d of %d%s)", d->key, val[i], k + 1, d->n,
                     pass ? ", again from the point above" : "");
            static lf_trim_result tr;
            lf_status st = lf_trim_run_from(m, prev, &tr, &err);
            if (st != LF_OK && st != LF_EMODEL) {
                rc = cli_fail("trim", &err);
                break;
            }
            if (pass == 0 || tr.found) {
                t[i] = tr;
            }
            cli_info(o, "  %s", tr.reason);
            prev = t[i].found ? &t[i] : (pass == 0 ? prev : NULL);
        }
    }
    for (int i = 0; i < d->n; i++) {
        nfound += t[i].found;
    }
    if (rc == CLI_EXIT_OK && cli_make_outdir(o) != 0) {
        rc = CLI_EXIT_USAGE;
    }
    if (rc == CLI_EXIT_OK && map_write_csv(o, d, val, t) != 0) {
        rc = CLI_EXIT_FAIL;
    }
    cli_json *j = NULL;
    if (rc == CLI_EXIT_OK) {
        j = cli_json_object();
        cli_json_str(j, "command", "trim");
        map_json_points(cli_json_child(j, "map"), d, val, t);
        cli_json *fl = cli_json_array(j, "files");
        cli_json_push_str(fl, "trim_map.csv");
        cli_json_push_str(fl, "trim_map.json");
        if (!o->no_figures) {
            cli_json_push_str(fl, "trim_map.svg");
        }
        cli_outfile *f = cli_out_open(o->outdir, "trim_map.json");
        if (!f || cli_json_print(j, cli_out_fp(f)) != 0 || cli_out_commit(f) != 0) {
            if (f) {
                cli_out_abort(f);
            }
            rc = CLI_EXIT_FAIL;
        }
    }
    if (rc == CLI_EXIT_OK && !o->no_figures) {
        char perr[512] = "";
        if (map_figure(o, d, val, t, perr, sizeof perr) != 0) {
            cli_error("trim", "figure: %s", perr);
            rc = CLI_EXIT_FAIL;
        }
    }
    if (rc == CLI_EXIT_OK) {
        cli_info(o, "trim map: %d of %d points found", nfound, d->n);
        if (o->json) {
            cli_json_print(j, stdout);
        }
        if (nfound == 0) {
            rc = CLI_EXIT_FAIL;
        }
    }
    cli_json_free(j);
    free(val);
    free(t);
    return rc;
}

int cli_cmd_trim(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "trim");
    /* --map is this command's own option: take it out before the common ones */
    map_def md;
    int have_map = 0, nargc = 0;
    char **nargv = calloc((size_t)argc + 1, sizeof *nargv);
    if (!nargv) {
        cli_error("trim", "out of memory");
        return CLI_EXIT_FAIL;
    }
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--map") == 0) {
            if (i + 1 >= argc || map_parse(argv[i + 1], &md) != 0) {
                if (i + 1 >= argc) {
                    cli_error("trim", "--map needs SECTION.KEY=LO:HI:N");
                }
                free(nargv);
                return CLI_EXIT_USAGE;
            }
            have_map = 1;
            i++;
            continue;
        }
        nargv[nargc++] = argv[i];
    }
    int rc = cli_fo_parse_common(nargc, nargv, &o, usage);
    free(nargv);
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
    if (have_map) {
        return run_map(&o, &m, &cfg, &md);
    }
    static lf_trim_result t;
    static const char *const cn[] = {"level", "climb", "speed", "speed_climb"};
    cli_info(&o,
             "trim (%s): %d flap periods from the guess, Newton (at most %d iterations), then "
             "%d periods to verify",
             cn[m.trim.condition], m.trim.settle_periods, m.trim.max_iter, m.trim.verify_periods);
    lf_status st = lf_trim_run(&m, &t, &err);
    if (st != LF_OK && st != LF_EMODEL) {
        return cli_fail_json(&o, &err);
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
            return cli_fail_json(&o, &err);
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
            cli_json_num(tj, "mean_power_W", t.mean_power_W);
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

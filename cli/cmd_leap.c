/* SPDX-License-Identifier: MIT */
/* leapflap leap: the spring-driven stance, lift-off and ballistic leap of the
 * configured vehicle ([leg], [body], [spring], [leap]); optional spring
 * sizing for a target lift-off speed. Writes leap.csv (time series), figures
 * (trajectory, speed and kinetic energy over time as the paper's Fig. 10
 * a-c, ground reaction, the leg at several instants of the stance) and, with
 * --json, one JSON object on stdout (docs/leap.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/embed.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "outfile.h"
#include "plot.h"

#define PI_ 3.14159265358979323846
#define DEG (PI_ / 180.0)

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap leap [--config FILE] [--set SECTION.KEY=VAL ...] [--target-speed V]\n"
            "                     [--size stiffness|windup] [--json] [--out DIR] [--no-figures]\n"
            "\n"
            "Simulate the leap: the torsion spring ([spring]) drives the leg four-bar ([leg])\n"
            "from the crouch ([leap] crouch_rad); the foot stands on the ground, the body\n"
            "([body]) rides on the coupler; lift-off when the normal ground force reaches zero\n"
            "or the leg reaches its stop; then the locked vehicle flies ballistically to the\n"
            "apex and the touchdown.\n"
            "\n"
            "Options:\n"
            "  --target-speed V       size the spring for a lift-off speed of V [m/s] first\n"
            "                         (paper: 10 m/s); same as --set leap.target_speed_m_s=V\n"
            "  --size WHAT            what the sizing solves for: stiffness [N*m/rad] (windup\n"
            "                         kept) or windup [rad] (stiffness kept); default from\n"
            "                         [leap] size_param\n"
            "\n"
            "Files in --out: leap.csv (SI units, one row per sample: t_s, body x_m, z_m,\n"
            "pitch_rad and rates, crank and spring angles [rad], spring torque [N*m], ground\n"
            "reaction [N] and [body weights], energies [J], transmission angle [rad]; with\n"
            "[leap] slip = coulomb also slip_m, slip_speed_m_s, sliding);\n"
            "leap_fig10.svg, leap_trajectory.svg, leap_speed.svg, leap_energy.svg,\n"
            "leap_grf.svg, leap_stance.svg.\n"
            "JSON keys: liftoff_time_s, liftoff_speed_m_s, liftoff_angle_deg, stance_time_s,\n"
            "peak_grf_bw, spring_energy_J, kinetic_energy_liftoff_J, energy_efficiency,\n"
            "apex_height_m, range_m, lifted_off (bool), and more (docs/leap.md).\n"
            "Exit code 1 when the vehicle does not leave the ground (the reason is printed).\n\n");
    fputs(cli_common_help, out);
}

/* with [leap] slip = coulomb only (so that slip = off keeps its bytes) */
static const char *const k_slip_cols[] = {"slip_m", "slip_speed_m_s", "sliding"};

static int write_csv(const cli_opts *o, const lf_leap_sample *s, size_t n, int slip)
{
    cli_outfile *f = cli_out_open(o->outdir, "leap.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    /* the columns of the library's leap series (embed.h), named once for the CLI and the
     * front ends */
    size_t nc = (size_t)lf_leap_series_ncols(), ns = slip ? 3 : 0;
    for (size_t c = 0; c < nc; c++) {
        fprintf(fp, "%s%s", lf_leap_series_name((int)c), c + 1 < nc ? "," : "");
    }
    for (size_t c = 0; c < ns; c++) {
        fprintf(fp, ",%s", k_slip_cols[c]);
    }
    fputc('\n', fp);
    for (size_t i = 0; i < n; i++) {
        const lf_leap_sample *p = &s[i];
        double v[LF_LEAP_SERIES_NCOLS]; /* the library's row of the series (embed.h) */
        lf_leap_series_row(p, v);
        for (size_t c = 0; c < nc; c++) {
            if (c == 1) {
                fprintf(fp, "%d,", p->phase);
            } else {
                fprintf(fp, "%.10g%s", v[c] + 0.0, c + 1 < nc ? "," : ""); /* no -0 */
            }
        }
        if (slip) {
            fprintf(fp, ",%.10g,%.10g,%d", p->slip_m + 0.0, p->slip_speed_m_s + 0.0, p->sliding);
        }
        fputc('\n', fp);
    }
    return cli_out_commit(f);
}

/* ---- figures ------------------------------------------------------------------------------- */

typedef struct figdata {
    size_t n, ns;    /* samples, of which in the stance */
    double *t, *tms; /* time [s], stance time [ms] */
    double *x, *z;   /* vehicle CoM */
    double *v, *ke, *spe, *ge;
    double *gn, *gt; /* ground reaction [BW] */
} figdata;

static void fig_free(figdata *f)
{
    free(f->t);
}

static int fig_alloc(figdata *f, const lf_leap_sample *s, size_t n)
{
    memset(f, 0, sizeof *f);
    f->t = calloc(10 * (n + 1), sizeof(double));
    if (!f->t) {
        return -1;
    }
    double *p = f->t;
    f->tms = p + (n + 1), f->x = p + 2 * (n + 1), f->z = p + 3 * (n + 1);
    f->v = p + 4 * (n + 1), f->ke = p + 5 * (n + 1), f->spe = p + 6 * (n + 1);
    f->ge = p + 7 * (n + 1), f->gn = p + 8 * (n + 1), f->gt = p + 9 * (n + 1);
    f->n = n;
    for (size_t i = 0; i < n; i++) {
        f->t[i] = s[i].t_s;
        f->x[i] = s[i].com_x_m;
        f->z[i] = s[i].com_z_m;
        f->v[i] = s[i].speed_m_s;
        f->ke[i] = s[i].kinetic_J;
        f->spe[i] = s[i].spring_J;
        f->ge[i] = s[i].gravity_J;
        if (s[i].phase == LF_LEAP_STANCE) {
            f->tms[f->ns] = 1e3 * s[i].t_s;
            f->gn[f->ns] = s[i].grf_n_bw;
            f->gt[f->ns] = s[i].grf_t_bw;
            f->ns++;
        }
    }
    return 0;
}

static int plot_lines(const cli_opts *o, const char *name, const cli_axes *ax, const cli_series *s,
                      int ns)
{
    char path[4096], e[256];
    cli_path(o, name, path, sizeof path);
    if (cli_plot_lines(path, ax, s, ns, e, sizeof e) != 0) {
        cli_error(o->cmd, "%s", e); /* e names the file */
        return -1;
    }
    return 0;
}

/* The leg drawn at up to 6 instants of the stance and at lift-off. */
static int plot_stance(const cli_opts *o, const lf_leap_chain *c, const lf_leap_sample *s,
                       size_t ns)
{
    enum { NI = 7, NP = 9 };
    static double lx[NI][NP], lz[NI][NP], bx[NI], bz[NI];
    static char labels[NI][48];
    cli_series ser[NI + 3];
    int k = 0;
    double gx[2] = {1e9, -1e9}, gz[2] = {0.0, 0.0};
    for (int i = 0; i < NI && ns > 0; i++) {
        size_t idx = (size_t)((double)i / (NI - 1) * (double)(ns - 1) + 0.5);
        lf_leap_pose p;
        if (lf_leap_chain_pose(c, s[idx].crank_rad, s[idx].foot_rad, &p, NULL) != LF_OK) {
            continue;
        }
        /* heel - O2 - toe (the foot), O2 - A - B - O4 - O2 (the four-bar) */
        const double *pts[NP] = {p.heel, p.o2, p.toe, p.o2, p.a, p.b, p.o4, p.o2, p.o4};
        for (int q = 0; q < NP; q++) {
            lx[k][q] = 1e3 * pts[q][0];
            lz[k][q] = 1e3 * pts[q][1];
            gx[0] = fmin(gx[0], lx[k][q] - 10.0);
            gx[1] = fmax(gx[1], lx[k][q] + 10.0);
        }
        bx[k] = 1e3 * p.body[0];
        bz[k] = 1e3 * p.body[1];
        snprintf(labels[k], sizeof labels[k], "t = %.2f ms", 1e3 * s[idx].t_s);
        ser[k] = (cli_series){lx[k], lz[k], NP, labels[k], i == NI - 1 ? 4 : 0};
        k++;
    }
    int nl = k;
    ser[nl] = (cli_series){bx, bz, k, "body CoM", 3};
    ser[nl + 1] = (cli_series){gx, gz, 2, "ground", 1};
    cli_axes ax = {0};
    ax.title = "The leg during the stance (foot on the ground, body on the coupler)";
    ax.xlabel = "x [mm]";
    ax.ylabel = "z [mm]";
    ax.equal_aspect = 1;
    return plot_lines(o, "leap_stance.svg", &ax, ser, nl + 2);
}

static int figures(const cli_opts *o, const lf_leap_chain *c, const lf_leap_sample *s, size_t n)
{
    figdata f;
    if (fig_alloc(&f, s, n) != 0) {
        cli_error(o->cmd, "out of memory for the figures");
        return -1;
    }
    int rc = 0;
    char path[4096], e[256];
    /* the paper's Fig. 10 a-c: height, speed, kinetic energy over time */
    {
        const char *yl[3] = {"height of CoM z [m]", "speed [m/s]", "kinetic energy [J]"};
        cli_series ser[3] = {
            {f.t, f.z, (int)n, NULL, 0}, {f.t, f.v, (int)n, NULL, 0}, {f.t, f.ke, (int)n, NULL, 0}};
        int first[3] = {0, 1, 2}, count[3] = {1, 1, 1};
        cli_path(o, "leap_fig10.svg", path, sizeof path);
        if (cli_plot_panels(path, "Leap without aerodynamics (cf. paper Fig. 10 a-c)", "time t [s]",
                            3, yl, ser, first, count, e, sizeof e) != 0) {
            cli_error(o->cmd, "%s", e); /* e names the file */
            rc = -1;
        }
    }
    cli_axes ax = {0};
    ax.title = "Leap trajectory of the vehicle's centre of mass";
    ax.xlabel = "x [m]";
    ax.ylabel = "z [m]";
    ax.equal_aspect = 1;
    cli_series tr = {f.x, f.z, (int)n, "vehicle CoM", 0};
    rc |= plot_lines(o, "leap_trajectory.svg", &ax, &tr, 1);
    cli_axes av = {0};
    av.title = "Speed of the vehicle's centre of mass";
    av.xlabel = "time t [s]";
    av.ylabel = "speed [m/s]";
    cli_series sv = {f.t, f.v, (int)n, "speed", 0};
    rc |= plot_lines(o, "leap_speed.svg", &av, &sv, 1);
    cli_axes ae = {0};
    ae.title = "Energies";
    ae.xlabel = "time t [s]";
    ae.ylabel = "energy [J]";
    cli_series se[3] = {{f.t, f.ke, (int)n, "kinetic", 0},
                        {f.t, f.spe, (int)n, "spring", 1},
                        {f.t, f.ge, (int)n, "gravitational", 2}};
    rc |= plot_lines(o, "leap_energy.svg", &ae, se, 3);
    cli_axes ag = {0};
    ag.title = "Ground reaction in the stance";
    ag.xlabel = "time t [ms]";
    ag.ylabel = "ground reaction [body weights]";
    cli_series sg[2] = {{f.tms, f.gn, (int)f.ns, "normal", 0},
                        {f.tms, f.gt, (int)f.ns, "tangential", 1}};
    rc |= plot_lines(o, "leap_grf.svg", &ag, sg, 2);
    rc |= plot_stance(o, c, s, f.ns);
    fig_free(&f);
    return rc;
}

/* ---- JSON and text -------------------------------------------------------------------------- */

/* The result's members come from the library (lf_leap_result_json), so that the Python and
 * Octave front ends print the same keys and numbers. 0 on success. */
static int json_result(cli_json *j, const lf_leap_result *r, const lf_spring_def *sp)
{
    char *text = NULL;
    lf_error err;
    lf_error_clear(&err);
    int rc = lf_leap_result_json(r, sp, &text, &err) == LF_OK ? cli_json_merge_text(j, text) : -1;
    lf_free(text);
    return rc;
}

static void print_result(const lf_leap_result *r, int slip)
{
    printf("%s\n", r->reason);
    if (r->note[0]) {
        printf("note: %s\n", r->note);
    }
    printf("stance time %.6g s, peak ground reaction %.4g N = %.4g body weights normal (%.4g N "
           "tangential, %.4g N resultant)\n",
           r->stance_time_s, r->peak_grf_N, r->peak_grf_bw, r->peak_tangential_N,
           r->peak_resultant_N);
    if (!r->lifted_off) {
        return;
    }
    printf("lift-off speed %.6g m/s at %.4g deg above the horizontal; pitch rate %.4g rad/s\n",
           r->liftoff_speed_m_s, r->liftoff_angle_rad / DEG, r->q_rad_s);
    printf("spring energy released %.6g J of %.6g J stored; kinetic energy at lift-off %.6g J "
           "(efficiency %.4g; %.4g J lost in the lock)\n",
           r->spring_energy_J, r->spring_initial_J, r->kinetic_liftoff_J, r->energy_efficiency,
           r->lock_loss_J);
    if (r->apex_reached) {
        printf("apex %.6g m at t = %.6g s", r->apex_height_m, r->apex_time_s);
    }
    if (r->touched_down) {
        printf("; touchdown at t = %.6g s, range %.6g m\n", r->touchdown_time_s, r->range_m);
    } else {
        printf("; no touchdown by t = %.6g s (range so far %.6g m)\n", r->end_time_s, r->range_m);
    }
    if (slip) {
        printf("sliding foot (Coulomb): slid %.6g mm along the ground in %d slide(s) lasting "
               "%.6g ms; slip speed at lift-off %.6g m/s; %.6g J dissipated by friction\n",
               1e3 * r->slip_distance_m, r->slip_phases, 1e3 * r->slip_duration_s,
               r->slip_speed_liftoff_m_s, r->friction_loss_J);
    } else if (r->slipped) {
        printf("slip: |F_t| > mu N from t = %.6g s (max |F_t|/N = %.4g)\n", r->slip_time_s,
               r->max_friction_ratio);
    }
}

int cli_cmd_leap(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "leap");
    const char *v = NULL, *size_what = NULL;
    double target = 0.0;
    int have_target = 0;
    for (int i = 1; i < argc; i++) {
        int r;
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        } else if ((r = cli_opt_value(argc, argv, &i, "--target-speed", &v)) != 0) {
            if (r < 0 || cli_parse_double(o.cmd, "--target-speed", v, &target) != 0) {
                return CLI_EXIT_USAGE;
            }
            if (!(target > 0.0) || target > 1000.0) {
                cli_error(o.cmd, "--target-speed %g m/s is out of range (0, 1000]", target);
                return CLI_EXIT_USAGE;
            }
            have_target = 1;
        } else if ((r = cli_opt_value(argc, argv, &i, "--size", &size_what)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (strcmp(size_what, "stiffness") != 0 && strcmp(size_what, "windup") != 0) {
                cli_error(o.cmd, "--size '%s': expected stiffness or windup", size_what);
                return CLI_EXIT_USAGE;
            }
        } else {
            r = cli_common_opt(argc, argv, &i, &o);
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (r == 0) {
                cli_error(o.cmd, "unknown option '%s' (see leapflap help leap)", argv[i]);
                return CLI_EXIT_USAGE;
            }
        }
    }
    static lf_model m;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&m, &cfg, &err) != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    int rc = cli_load_config(&cfg, &o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (have_target) {
        m.leap.target_speed_m_s = target;
    }
    if (size_what) {
        m.leap.size_param = strcmp(size_what, "windup") == 0 ? LF_SIZE_WINDUP : LF_SIZE_STIFFNESS;
    }
    if (lf_leap_validate(&m.leg, &m.body, &m.spring, &m.leap, &err) != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    cli_json *j = cli_json_object();
    lf_leap_sizing sz;
    memset(&sz, 0, sizeof sz);
    if (m.leap.target_speed_m_s > 0.0) {
        cli_info(&o, "sizing the spring for a lift-off speed of %g m/s ...",
                 m.leap.target_speed_m_s);
        lf_spring_def sized;
        lf_status s = lf_leap_size_spring(&m.leg, &m.body, &m.spring, &m.leap,
                                          m.leap.target_speed_m_s, &sized, &sz, &err);
        cli_json *js = cli_json_child(j, "sizing");
        cli_json_num(js, "target_speed_m_s", m.leap.target_speed_m_s);
        cli_json_str(js, "param", sz.param == LF_SIZE_WINDUP ? "windup" : "stiffness");
        cli_json_bool(js, "found", sz.found);
        cli_json_str(js, "reason", sz.reason);
        cli_json_int(js, "runs", sz.iterations);
        if (s != LF_OK) {
            if (o.json) {
                cli_json_bool(j, "lifted_off", 0);
                cli_json_print(j, stdout);
            }
            cli_json_free(j);
            return cli_fail(o.cmd, &err); /* its JSON is printed above */
        }
        cli_json_num(js, "stiffness_Nm_per_radian", sized.stiffness_Nm_per_radian);
        cli_json_num(js, "windup_rad", sized.windup_rad);
        cli_json_num(js, "speed_m_s", sz.speed_m_s);
        cli_info(&o, "%s", sz.reason);
        m.spring = sized;
    }
    size_t cap = lf_leap_samples_bound(&m.leap);
    lf_leap_sample *samples = malloc(cap * sizeof *samples);
    if (!samples) {
        cli_json_free(j);
        cli_error(o.cmd, "out of memory for %zu samples", cap);
        return CLI_EXIT_FAIL;
    }
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.samples = samples;
    lo.samples_cap = cap;
    lf_leap_result res;
    lf_status s = lf_leap_run(&m.leg, &m.body, &m.spring, &m.leap, &lo, &res, &err);
    if (s != LF_OK) {
        free(samples);
        cli_json_free(j);
        return cli_fail_json(&o, &err);
    }
    rc = CLI_EXIT_OK;
    if (cli_make_outdir(&o) != 0) {
        rc = CLI_EXIT_USAGE;
    } else if (write_csv(&o, samples, res.nsamples, m.leap.slip == LF_SLIP_COULOMB) != 0) {
        rc = CLI_EXIT_FAIL;
    }
    if (rc == CLI_EXIT_OK && !o.no_figures) {
        lf_leap_chain chain;
        if (lf_leap_chain_build(&m.leg, &m.body, &m.spring, &m.leap, &chain, &err) != LF_OK ||
            figures(&o, &chain, samples, res.nsamples) != 0) {
            rc = CLI_EXIT_FAIL;
        }
    }
    if (json_result(j, &res, &m.spring) != 0) {
        cli_error(o.cmd, "out of memory for the JSON result");
        rc = CLI_EXIT_FAIL;
    }
    if (o.json) {
        cli_json_print(j, stdout);
    } else {
        print_result(&res, m.leap.slip == LF_SLIP_COULOMB);
    }
    cli_json_free(j);
    free(samples);
    if (rc == CLI_EXIT_OK && !res.lifted_off) {
        cli_error(o.cmd, "%s", res.reason);
        rc = CLI_EXIT_FAIL;
    }
    return rc;
}

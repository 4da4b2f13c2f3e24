/* SPDX-License-Identifier: MIT */
/* leapflap aero: one flapping condition of the wing alone (DeLaurier's MST,
 * with or without the high-AoA / dynamic-stall extension) over a few cycles.
 * Writes aero.csv (t_s, lift_N, thrust_N, power_W, CL, CT), aero_strips.csv
 * (the 8 force components of every strip of both wings at every sample),
 * figures of C_L(t), C_T(t) (the paper's Fig. 12) and of the span loads, and
 * the cycle means as JSON. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/model.h"
#include "outfile.h"
#include "plot.h"

#define DEG (180.0 / 3.14159265358979323846)

static void usage(FILE *out)
{
    fprintf(
        out,
        "usage: leapflap aero [--config FILE] [--set SECTION.KEY=VAL ...] [--json] [--out DIR]\n"
        "                     [--no-figures] [--quiet]\n\n"
        "Flap the wing alone at constant flight speed over [sim] cycles and report the cycle\n"
        "means of the last cycle. The parameters (SI units; _deg/_mm spellings accepted):\n"
        "  [air]    density_kg_m3 (kg/m^3), kinematic_viscosity_m2_s (m^2/s)\n"
        "  [wing]   planform (elliptical|rectangular|tapered|table|strips), span_m (m),\n"
        "           area_m2 (m^2, both wings), aspect_ratio (1), taper_ratio (1),\n"
        "           chord_table_m (m), strips (1), flap (sine|table), amplitude_rad (rad),\n"
        "           frequency_hz (Hz), mean_dihedral_rad (rad), flap_table_rad (rad),\n"
        "           theta_a_rad (rad), mean_pitch_rad (rad), twist_rad_per_m (rad/m)\n"
        "  [mst]    dynamic_stall (on|off|beddoes_leishman), eta_s, alpha0_rad (rad), "
        "stall_max_rad (rad),\n"
        "           stall_min_rad (rad), cd_cf, cmac, tau1 and tau2 (chords c/V), ...\n"
        "  [wing]   model (mst|uvlm): uvlm is the unsteady vortex lattice, [uvlm]\n"
        "  [uvlm]   chordwise_panels, spanwise_panels, spacing (cosine|uniform),\n"
        "           wake (prescribed|free), wake_length_chords, max_wake_rows, te_offset,\n"
        "           wake_core_chords, threads; one vortex-lattice step per [sim] sample\n"
        "  [flight] speed_m_s (m/s)     [sim] cycles, steps_per_cycle\n"
        "(`leapflap config keys` lists every key with unit, default and range.)\n\n"
        "Files in DIR: aero.csv (t_s, lift_N, thrust_N, power_W, CL, CT), aero_strips.csv\n"
        "(per strip and sample: dNc_N, dNa_N, dTs_N, dDc_N, dDf_N, dN_N, dL_N, dT_N and\n"
        "the attached fraction), aero_coefficients.svg (C_L(t), C_T(t)), aero_span_loads.svg.\n"
        "JSON keys: mean_lift_N, mean_thrust_N, mean_power_W (W), CL_mean, CT_mean,\n"
        "efficiency (null when the mean thrust is not positive), planform {...}, ...\n\n%s",
        cli_common_help);
}

typedef struct series_buf {
    int n, N;
    double *mem, *t, *L, *T, *P, *cl, *ct, *beta, *strips, *att;
} series_buf;

static int series_alloc(series_buf *b, int n, int N)
{
    size_t per = (size_t)n;
    size_t total = 7 * per + per * 2 * (size_t)N * LF_STRIP_NCOMP + per * (size_t)N;
    b->mem = malloc(total * sizeof(double));
    if (!b->mem) {
        return -1;
    }
    b->n = n;
    b->N = N;
    b->t = b->mem;
    b->L = b->t + per;
    b->T = b->L + per;
    b->P = b->T + per;
    b->cl = b->P + per;
    b->ct = b->cl + per;
    b->beta = b->ct + per;
    b->strips = b->beta + per;
    b->att = b->strips + per * 2 * (size_t)N * LF_STRIP_NCOMP;
    return 0;
}

static int write_main_csv(const cli_opts *o, const series_buf *b)
{
    cli_outfile *f = cli_out_open(o->outdir, "aero.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "t_s,lift_N,thrust_N,power_W,CL,CT\n");
    for (int j = 0; j < b->n; j++) {
        fprintf(fp, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", b->t[j], b->L[j], b->T[j], b->P[j], b->cl[j],
                b->ct[j]);
    }
    return cli_out_commit(f);
}

static int write_strip_csv(const cli_opts *o, const series_buf *b, const double *y, const double *c)
{
    cli_outfile *f = cli_out_open(o->outdir, "aero_strips.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "t_s,wing,strip,y_m,chord_m");
    for (int k = 0; k < LF_STRIP_NCOMP; k++) {
        fprintf(fp, ",%s", lf_strip_comp_name(k));
    }
    fprintf(fp, ",attached\n");
    const int N = b->N;
    for (int j = 0; j < b->n; j++) {
        const double *row = b->strips + (size_t)j * 2 * N * LF_STRIP_NCOMP;
        for (int wi = 0; wi < 2; wi++) {
            for (int i = 0; i < N; i++) {
                const double *s = row + (size_t)(wi * N + i) * LF_STRIP_NCOMP;
                fprintf(fp, "%.9g,%s,%d,%.9g,%.9g", b->t[j], wi ? "left" : "right", i + 1, y[i],
                        c[i]);
                for (int k = 0; k < LF_STRIP_NCOMP; k++) {
                    fprintf(fp, ",%.9g", s[k]);
                }
                fprintf(fp, ",%.6g\n", b->att[(size_t)j * N + i]);
            }
        }
    }
    return cli_out_commit(f);
}

/* C_L(t) and C_T(t) (paper Fig. 12) and the span loads of the last cycle. */
static int write_figures(const cli_opts *o, const series_buf *b, const lf_aero_case_def *c,
                         const double *y, const lf_wing_info *info, int coeffs, char *err,
                         size_t errlen)
{
    char path[4096];
    const char *ylab[2];
    cli_series s[2];
    const int first[2] = {0, 1}, count[2] = {1, 1};
    memset(s, 0, sizeof s);
    s[0].x = b->t;
    s[0].y = coeffs ? b->cl : b->L;
    s[0].n = b->n;
    s[0].label = NULL;
    s[1] = s[0];
    s[1].y = coeffs ? b->ct : b->T;
    ylab[0] = coeffs ? "lift coefficient C_L [1]" : "lift L [N]";
    ylab[1] = coeffs ? "thrust coefficient C_T [1]" : "thrust T [N]";
    cli_path(o, "aero_coefficients.svg", path, sizeof path);
    if (cli_plot_panels(path,
                        coeffs ? "Lift and thrust coefficients vs time (MST)"
                               : "Lift and thrust vs time (MST, U = 0)",
                        "time t [s]", 2, ylab, s, first, count, err, errlen) != 0) {
        return -1;
    }
    /* span loads: lift and thrust per unit span of one wing, cycle mean and four phases */
    const int N = b->N, spc = c->steps_per_cycle, j0 = (c->cycles - 1) * spc;
    const double dy = info->strip_width_m;
    double *buf = calloc((size_t)N * 6, sizeof(double));
    if (!buf) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    double *mL = buf, *mT = buf + N, *ph[4] = {buf + 2 * N, buf + 3 * N, buf + 4 * N, buf + 5 * N};
    for (int j = j0; j < j0 + spc; j++) {
        const double *row = b->strips + (size_t)j * 2 * N * LF_STRIP_NCOMP;
        for (int i = 0; i < N; i++) {
            mL[i] += row[i * LF_STRIP_NCOMP + LF_STRIP_DL] / dy / spc;
            mT[i] += row[i * LF_STRIP_NCOMP + LF_STRIP_DT] / dy / spc;
        }
    }
    static const char *const phl[4] = {"dL/dy at t/T = 0 (top)", "dL/dy at t/T = 1/4 (mid-down)",
                                       "dL/dy at t/T = 1/2 (bottom)",
                                       "dL/dy at t/T = 3/4 (mid-up)"};
    cli_series ss[6];
    memset(ss, 0, sizeof ss);
    for (int p = 0; p < 4; p++) {
        const double *row = b->strips + (size_t)(j0 + p * spc / 4) * 2 * N * LF_STRIP_NCOMP;
        for (int i = 0; i < N; i++) {
            ph[p][i] = row[i * LF_STRIP_NCOMP + LF_STRIP_DL] / dy;
        }
        ss[p].x = y;
        ss[p].y = ph[p];
        ss[p].n = N;
        ss[p].label = phl[p];
        ss[p].style = p == 0 || p == 2 ? 2 : 1;
    }
    ss[4].x = y;
    ss[4].y = mL;
    ss[4].n = N;
    ss[4].label = "cycle-mean lift dL/dy";
    ss[4].style = 4;
    ss[5].x = y;
    ss[5].y = mT;
    ss[5].n = N;
    ss[5].label = "cycle-mean thrust dT/dy";
    ss[5].style = 4;
    cli_axes ax;
    memset(&ax, 0, sizeof ax);
    ax.title = "Span loads of one wing (last cycle)";
    ax.xlabel = "spanwise position y from the hinge [m]";
    ax.ylabel = "load per unit span [N/m]";
    cli_path(o, "aero_span_loads.svg", path, sizeof path);
    int r = cli_plot_lines(path, &ax, ss, 6, err, errlen);
    free(buf);
    return r;
}

/* ---- the command, in its parts ------------------------------------------------------ */

static const char *const k_planform_names[] = {"elliptical", "rectangular", "tapered", "table",
                                               "strips"};

/* What one run of the wing gave. */
typedef struct aero_run {
    lf_wing_info info;
    series_buf b; /* the series (b.mem owned) */
    lf_aero_summary sum;
    double y[LF_WING_MAX_STRIPS], ch[LF_WING_MAX_STRIPS]; /* strip positions and chords */
    int coeffs;                                           /* U > 0: C_L, C_T defined */
} aero_run;

/* Options. -1 to go on, else the exit code. */
static int aero_parse(int argc, char **argv, cli_opts *o)
{
    cli_opts_init(o, "aero");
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
            cli_error("aero", "unknown option '%s' (see leapflap aero --help)", argv[i]);
            return CLI_EXIT_USAGE;
        }
    }
    return -1;
}

/* The wing of @p m flapped over [sim] cycles into @p a (progress on stderr). Returns
 * CLI_EXIT_OK or the exit code (message printed; a->b.mem freed). */
static int aero_compute(const cli_opts *o, const lf_model *m, aero_run *a)
{
    lf_error err;
    lf_error_clear(&err);
    lf_wing *w = NULL;
    if (lf_wing_create(&m->wing, &m->air, &m->mst, &w, &err) != LF_OK) {
        return cli_fail_json(o, &err);
    }
    lf_wing_info *info = &a->info;
    lf_wing_get_info(w, info);
    cli_info(o,
             "planform %s: span %.4g m, area %.5g m^2 (both wings), aspect ratio %.4f, root "
             "chord %.4g m, tip chord %.4g m, mean chord %.4g m, MAC %.4g m, %d strips of %.4g "
             "m per wing",
             k_planform_names[m->wing.planform], info->span_m, info->area_m2, info->aspect_ratio,
             info->root_chord_m, info->tip_chord_m, info->mean_chord_m, info->mac_m, info->strips,
             info->strip_width_m);
    const lf_aero_case_def *c = &m->aerocase;
    if (m->wing.model == LF_WING_MODEL_UVLM) {
        cli_info(o, "wing model uvlm: %d x %d panels per wing (%s), %s wake, the [mst] keys unused",
                 m->wing.uvlm.chordwise_panels, m->wing.uvlm.spanwise_panels,
                 m->wing.uvlm.spacing ? "uniform" : "cosine",
                 m->wing.uvlm.wake ? "free" : "prescribed");
    }
    cli_info(o,
             "U = %g m/s, f = %g Hz, amplitude %.4g deg, theta_a %.4g deg, dynamic_stall %s, "
             "%d cycles x %d steps",
             c->speed_m_s, m->wing.frequency_hz, m->wing.amplitude_rad * DEG,
             m->wing.theta_a_rad * DEG,
             m->mst.dynamic_stall == LF_DYNSTALL_BL ? "beddoes_leishman"
             : m->mst.dynamic_stall                 ? "on"
                                                    : "off",
             c->cycles, c->steps_per_cycle);
    const int n = lf_aero_run_samples(c), N = info->strips;
    /* the series is held in memory: refuse one that would not fit in 1 GiB */
    const double bytes = (double)n * (7.0 + 2.0 * N * LF_STRIP_NCOMP + N) * sizeof(double);
    if (!(bytes <= 1073741824.0)) {
        lf_wing_free(w);
        cli_error("aero",
                  "[sim] cycles = %d times steps_per_cycle = %d gives %d samples of %d strips "
                  "(%.3g GB; the limit is 1 GiB of samples): fewer cycles or steps",
                  c->cycles, c->steps_per_cycle, n, N, bytes / 1e9);
        return CLI_EXIT_USAGE;
    }
    series_buf *b = &a->b;
    if (series_alloc(b, n, N) != 0) {
        lf_wing_free(w);
        cli_error("aero", "out of memory for %d samples of %d strips", n, N);
        return CLI_EXIT_FAIL;
    }
    lf_aero_series ser = {b->t, b->L, b->T, b->P, b->cl, b->ct, b->beta, b->strips, b->att};
    if (lf_aero_run(w, c, &a->sum, &ser, &err) != LF_OK) {
        free(b->mem);
        b->mem = NULL;
        lf_wing_free(w);
        return cli_fail_json(o, &err);
    }
    lf_wing_strip_geometry(w, a->y, a->ch);
    lf_wing_free(w);
    a->coeffs = a->sum.dynamic_pressure_area_N > 0;
    if (!a->coeffs) {
        cli_info(o, "U = 0: the coefficients C_L, C_T are undefined and written as 0; see "
                    "the forces in newtons");
    }
    return CLI_EXIT_OK;
}

/* aero.csv, aero_strips.csv and (unless --no-figures) the figures; *figs: drawn. Returns
 * CLI_EXIT_OK or the exit code (message printed). */
static int aero_files(const cli_opts *o, const lf_model *m, const aero_run *a, int *figs)
{
    *figs = 0;
    if (cli_make_outdir(o) != 0) {
        return CLI_EXIT_USAGE;
    }
    if (write_main_csv(o, &a->b) != 0 || write_strip_csv(o, &a->b, a->y, a->ch) != 0) {
        return CLI_EXIT_FAIL;
    }
    if (!o->no_figures) {
        char perr[512] = "";
        if (write_figures(o, &a->b, &m->aerocase, a->y, &a->info, a->coeffs, perr, sizeof perr) !=
            0) {
            cli_error("aero", "figure: %s", perr);
            return CLI_EXIT_FAIL;
        }
        *figs = 1;
    }
    return CLI_EXIT_OK;
}

static const char *const k_eta_note = "propulsive efficiency T U / P is undefined: the mean thrust "
                                      "(or power, or U) is not positive";

static void aero_json(const cli_opts *o, const lf_model *m, const aero_run *a, int figs)
{
    const lf_wing_info *info = &a->info;
    const lf_aero_summary *sum = &a->sum;
    const int N = info->strips;
    cli_json *j = cli_json_object();
    cli_json_str(j, "command", "aero");
    cli_json *pl = cli_json_child(j, "planform");
    cli_json_str(pl, "shape", k_planform_names[m->wing.planform]);
    cli_json_num(pl, "span_m", info->span_m);
    cli_json_num(pl, "area_m2", info->area_m2);
    cli_json_num(pl, "aspect_ratio", info->aspect_ratio);
    cli_json_num(pl, "root_chord_m", info->root_chord_m);
    cli_json_num(pl, "tip_chord_m", info->tip_chord_m);
    cli_json_num(pl, "mean_chord_m", info->mean_chord_m);
    cli_json_num(pl, "mac_m", info->mac_m);
    cli_json_int(pl, "strips", info->strips);
    cli_json_num(j, "speed_m_s", sum->speed_m_s);
    cli_json_num(j, "frequency_hz", sum->frequency_hz);
    cli_json_num(j, "reduced_frequency_root", sum->reduced_frequency_root);
    cli_json_bool(j, "dynamic_stall", m->mst.dynamic_stall);
    cli_json_num(j, "mean_lift_N", sum->mean_lift_N);
    cli_json_num(j, "mean_thrust_N", sum->mean_thrust_N);
    cli_json_num(j, "mean_power_W", sum->mean_power_W);
    if (a->coeffs) {
        cli_json_num(j, "CL_mean", sum->CL_mean);
        cli_json_num(j, "CT_mean", sum->CT_mean);
    } else {
        cli_json_null(j, "CL_mean");
        cli_json_null(j, "CT_mean");
        cli_json_str(j, "coefficients_note", "U = 0: coefficients undefined");
    }
    if (sum->efficiency_valid) {
        cli_json_num(j, "efficiency", sum->efficiency);
    } else {
        cli_json_null(j, "efficiency");
        cli_json_str(j, "efficiency_note", k_eta_note);
    }
    cli_json_num(j, "lift_max_N", sum->lift_max_N);
    cli_json_num(j, "lift_min_N", sum->lift_min_N);
    cli_json_num(j, "lift_downstroke_max_abs_N", sum->lift_down_amp_N);
    cli_json_num(j, "lift_upstroke_max_abs_N", sum->lift_up_amp_N);
    cli_json_num(j, "thrust_max_N", sum->thrust_max_N);
    cli_json_num(j, "thrust_min_N", sum->thrust_min_N);
    cli_json_num(j, "min_attached_fraction", sum->min_attached_fraction);
    cli_json_num(j, "cycle_change", sum->cycle_change);
    cli_json_int(j, "samples", a->b.n);
    cli_json_int(j, "strip_forces", 2 * N * LF_STRIP_NCOMP);
    cli_json *files = cli_json_child(j, "files");
    char path[4096];
    cli_json_str(files, "series", cli_path(o, "aero.csv", path, sizeof path));
    cli_json_str(files, "strips", cli_path(o, "aero_strips.csv", path, sizeof path));
    if (figs) {
        cli_json_str(files, "coefficients_figure",
                     cli_path(o, "aero_coefficients.svg", path, sizeof path));
        cli_json_str(files, "span_loads_figure",
                     cli_path(o, "aero_span_loads.svg", path, sizeof path));
    }
    cli_json_print(j, stdout);
    cli_json_free(j);
}

static void aero_text(const cli_opts *o, const aero_run *a)
{
    const lf_aero_summary *sum = &a->sum;
    const int N = a->info.strips;
    printf("mean lift      %.6g N\n", sum->mean_lift_N);
    printf("mean thrust    %.6g N\n", sum->mean_thrust_N);
    printf("mean power     %.6g W\n", sum->mean_power_W);
    if (a->coeffs) {
        printf("CL_mean        %.6g\nCT_mean        %.6g\n", sum->CL_mean, sum->CT_mean);
    } else {
        printf("CL_mean, CT_mean: undefined at U = 0\n");
    }
    if (sum->efficiency_valid) {
        printf("efficiency     %.4g\n", sum->efficiency);
    } else {
        printf("efficiency     undefined (%s)\n", k_eta_note);
    }
    printf("lift |max| on the downstroke %.6g N, on the upstroke %.6g N\n", sum->lift_down_amp_N,
           sum->lift_up_amp_N);
    printf("%d strip forces per sample (2 wings x %d strips x %d) in %s/aero_strips.csv\n",
           2 * N * LF_STRIP_NCOMP, N, LF_STRIP_NCOMP, o->outdir);
}

int cli_cmd_aero(int argc, char **argv)
{
    cli_opts o;
    int rc = aero_parse(argc, argv, &o);
    if (rc >= 0) {
        return rc;
    }
    static lf_model m; /* large; one per process */
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&m, &cfg, &err) != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    rc = cli_load_config(&cfg, &o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    static aero_run a; /* the strip geometry arrays; one per process */
    memset(&a, 0, sizeof a);
    rc = aero_compute(&o, &m, &a);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    int figs = 0;
    rc = aero_files(&o, &m, &a, &figs);
    free(a.b.mem);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (o.json) {
        aero_json(&o, &m, &a, figs);
    } else {
        aero_text(&o, &a);
    }
    return CLI_EXIT_OK;
}

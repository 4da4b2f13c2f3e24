/* SPDX-License-Identifier: MIT */
/* leapflap run: the main job. Leg design -> leap -> flight for the paper's
 * cases (ERRATA, end; [run]): the leap with the wings off (ballistic), the
 * wings flapping with no leap, the 8.8 m/s leap with 1 Hz flapping at
 * theta_a = 4.5 deg (and the 10 m/s of the Fig. 13 caption, ERRATA #13), the
 * 9.2 m/s leap with 5 Hz. Beside each the paper's reported outcome and, where
 * we differ, why, in numbers from the model itself. The cases are run and
 * compared by the library (include/leapflap/repro.h); this file renders them:
 * run_summary.json, run_summary.csv, one time series per case and the figures
 * into --out, the report, the table on stderr. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "flight_out.h"
#include "json.h"
#include "leapflap/aero.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"
#include "outfile.h"
#include "plot.h"
#include "report.h"

#define RAD2DEG 57.29577951308232

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap run [--config FILE] [--set SECTION.KEY=VAL ...] [--json] [--out DIR]\n"
            "                    [--no-figures] [--quiet]\n\n"
            "The main job: leg design -> leap -> flight for the paper's cases, each beside the\n"
            "paper's reported outcome and, where they differ, why. Start with\n"
            "  leapflap run --config examples/paper.ini --out out\n"
            "The cases ([run], `leapflap config keys`):\n"
            "  ballistic     the leap with the wings off (paper 6.1: 12.2 m/s, apex 0.86 m,\n"
            "                peak kinetic energy 0.81862 J, 45 deg)\n"
            "  no_leap       wings flapping at rest on the ground, no_leap_count frequencies\n"
            "                from no_leap_min_hz to no_leap_max_hz (Hz), no_leap_time_s (s) each\n"
            "                (paper: no lift-off at any frequency)\n"
            "  case1         case1_liftoff_m_s = 8.8 m/s leap, case1_hz = 1 Hz, case1_theta_a\n"
            "                = 4.5 deg (paper 6.2: flying speed 7.8 m/s, climb 4.8 m/s)\n"
            "  case1b        the same at case1b_liftoff_m_s = 10 m/s (Fig. 13 caption)\n"
            "  case2         case2_liftoff_m_s = 9.2 m/s leap, case2_hz = 5 Hz (paper: steady\n"
            "                8.2 m/s, climb 4.5 m/s)\n"
            "For each leap case the spring is sized for the lift-off speed (leap stage), the\n"
            "flight lasts [run] t_end_s (s); each is also flown with the other [flight]\n"
            "liftoff_rotation (the leap's pitch rate, or none) to show what the spin does.\n"
            "With [control] enabled (examples/flies.ini) the cases are flown open loop and the\n"
            "report adds \"What it takes to fly\": the design flown from rest (docs/flies.md).\n\n"
            "Files in DIR: run_summary.json (the --json object), run_summary.csv (case,\n"
            "quantity, unit, paper, ours, verdict, note), run_<case>.csv (time series as\n"
            "fly.csv), run_<case>_displacement.svg / _speed.svg / _handover.svg (paper\n"
            "Figs. 13, 14), run_no_leap.csv and run_no_leap.svg.\n"
            "JSON keys: vehicle {...}, cases [{id, title, ran, outcome, reason, paper_inputs,\n"
            "inputs_are_papers, ...}], comparison [{case, quantity, unit, paper, ours, ours_text,\n"
            "verdict, note}], files. paper is always the paper's published value; verdict is\n"
            "reproduced, differs, inputs differ (the case was not flown with the paper's lift-off\n"
            "speed, frequency and theta_a, so no agreement is claimed) or not computed; a\n"
            "result not obtained (no lift-off, a flight shorter than a flap cycle) is null in\n"
            "the JSON, \"n/a: <why>\" in the CSV's ours column and said in the note.\n"
            "Exit status 0 when every case ran (whatever its outcome), 1 if one could not.\n\n%s",
            cli_common_help);
}

/* ---- files --------------------------------------------------------------------- */

static void csv_field(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (; *s; s++) {
        if (*s == '"') {
            fputc('"', fp);
        }
        fputc(*s, fp);
    }
    fputc('"', fp);
}

static int noleap_outputs(const cli_opts *o, const lf_repro_noleap *nl, char *err, size_t errlen)
{
    cli_outfile *f = cli_out_open(o->outdir, "run_no_leap.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "frequency_hz,lifted_off,max_carry_fraction,max_height_m,outcome\n");
    for (int i = 0; i < nl->n; i++) {
        char carry[32] = ""; /* empty: no complete flap cycle in no_leap_time_s */
        if (isfinite(nl->carry[i])) {
            snprintf(carry, sizeof carry, "%.6g", nl->carry[i]);
        }
        fprintf(fp, "%.6g,%d,%s,%.6g,%s\n", nl->f[i], lf_repro_noleap_lifted(nl, i), carry,
                nl->height[i], lf_flight_outcome_name(nl->outcome[i]));
    }
    if (cli_out_commit(f) != 0) {
        return -1;
    }
    if (o->no_figures || nl->n < 2) {
        return 0;
    }
    double one[LF_REPRO_MAX_NOLEAP];
    for (int i = 0; i < nl->n; i++) {
        one[i] = 1.0;
    }
    cli_series s[2] = {
        {nl->f, nl->carry, nl->n, "largest cycle-mean vertical aero force / weight", 4},
        {nl->f, one, nl->n, "the weight (lift-off needs 1)", 1}};
    cli_axes ax;
    memset(&ax, 0, sizeof ax);
    ax.title = "Wings flapping with no leap: share of the weight carried";
    ax.xlabel = "flapping frequency f [Hz]";
    ax.ylabel = "fraction of the weight [1]";
    ax.have_yrange = 1;
    ax.ymin = -0.1;
    ax.ymax = 1.4;
    for (int i = 0; i < nl->n; i++) {
        ax.ymin = fmin(ax.ymin, nl->carry[i] - 0.05);
        ax.ymax = fmax(ax.ymax, nl->carry[i] + 0.4);
    }
    char path[4096];
    cli_path(o, "run_no_leap.svg", path, sizeof path);
    return cli_plot_lines(path, &ax, s, 2, err, errlen);
}

/* ---- rendering the comparison rows (lf_repro_table_build) ------------------------- */

static int write_table_csv(const cli_opts *o, const lf_repro_table *t)
{
    cli_outfile *f = cli_out_open(o->outdir, "run_summary.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "case,quantity,unit,paper,ours,verdict,note\n");
    for (int i = 0; i < t->n; i++) {
        const lf_repro_row *r = &t->r[i];
        fprintf(fp, "%s,", r->case_id);
        csv_field(fp, r->quantity);
        fprintf(fp, ",%s,", r->unit);
        if (isfinite(r->paper)) {
            fprintf(fp, "%.6g", r->paper);
        } else {
            fprintf(fp, "\"none reported\"");
        }
        fputc(',', fp);
        if (isfinite(r->ours)) {
            fprintf(fp, "%.6g", r->ours);
        } else {
            csv_field(fp, r->ours_text[0] ? r->ours_text : "not computed");
        }
        fprintf(fp, ",%s,", lf_verdict_name(r->verdict));
        csv_field(fp, r->note);
        fputc('\n', fp);
    }
    return cli_out_commit(f);
}

static void json_num_or_null(cli_json *j, const char *k, double v)
{
    if (isfinite(v)) {
        cli_json_num(j, k, v);
    } else {
        cli_json_null(j, k);
    }
}

static void json_table(cli_json *root, const lf_repro_table *t)
{
    cli_json *a = cli_json_array(root, "comparison");
    for (int i = 0; i < t->n; i++) {
        const lf_repro_row *r = &t->r[i];
        cli_json *e = cli_json_push_object(a);
        cli_json_str(e, "case", r->case_id);
        cli_json_str(e, "quantity", r->quantity);
        cli_json_str(e, "unit", r->unit);
        json_num_or_null(e, "paper", r->paper);
        json_num_or_null(e, "ours", r->ours);
        if (r->ours_text[0]) {
            cli_json_str(e, "ours_text", r->ours_text);
        }
        cli_json_str(e, "verdict", lf_verdict_name(r->verdict));
        cli_json_str(e, "note", r->note);
    }
}

/* The table for people, on stderr. */
static void print_table(const cli_opts *o, const lf_repro_table *tab)
{
    fprintf(stderr, "\n%-10s %-62s %10s %12s  %s\n", "case", "quantity", "paper", "ours",
            "verdict");
    for (int i = 0; i < tab->n; i++) {
        const lf_repro_row *r = &tab->r[i];
        char p[32], u[64];
        snprintf(p, sizeof p, isfinite(r->paper) ? "%.4g %s" : "-", r->paper, r->unit);
        if (isfinite(r->ours)) {
            snprintf(u, sizeof u, "%.4g %s", r->ours, r->unit);
        } else {
            snprintf(u, sizeof u, "%.60s", r->ours_text[0] ? r->ours_text : "-");
        }
        fprintf(stderr, "%-10s %-62.62s %10s %12s  %s\n", r->case_id, r->quantity, p, u,
                lf_verdict_name(r->verdict));
    }
    fprintf(stderr, "\nthe reasons: %s/run_summary.csv (note column)\n", o->outdir);
}

/* ---- the command's state --------------------------------------------------------- */

typedef struct run_ctx {
    cli_opts o;
    lf_model base;        /* the paper's cases are flown open loop: [control] off */
    lf_model full;        /* the model as configured (the report's "What it takes to fly") */
    lf_repro_results res; /* the paper's cases, run once (repro.h) */
    lf_repro_table tab;   /* their comparison rows */
    cli_json *root, *files, *cases;
    int failures;
} run_ctx;

/* Write a case's time series and figures, naming them in "files". */
static void case_files(run_ctx *x, const char *prefix, const char *what, const lf_flight_sample *s,
                       size_t n, double weight_N)
{
    char name[64], perr[512] = "";
    snprintf(name, sizeof name, "%s.csv", prefix);
    if (cli_fo_write_csv(&x->o, name, s, n) == 0) {
        cli_json_push_str(x->files, name);
    } else {
        x->failures++;
    }
    if (x->o.no_figures || n < 2) {
        return;
    }
    if (cli_fo_figures(&x->o, prefix, what, s, n, weight_N, perr, sizeof perr) != 0) {
        cli_error("run", "figure: %s", perr);
        x->failures++;
        return;
    }
    static const char *const suf[] = {"_displacement.svg", "_speed.svg", "_handover.svg"};
    for (int k = 0; k < 3; k++) {
        if (k == 2 && !cli_fo_has_handover(s, n)) {
            continue;
        }
        snprintf(name, sizeof name, "%s%s", prefix, suf[k]);
        cli_json_push_str(x->files, name);
    }
}

/* ---- the design: the leg four-bar and the vehicle ------------------------------------ */

static void json_vehicle(run_ctx *x)
{
    const lf_model *b = &x->base;
    lf_error err;
    lf_error_clear(&err);
    cli_json *v = cli_json_child(x->root, "vehicle");
    lf_fourbar fb;
    lf_leg_fourbar(&b->leg, &fb);
    lf_fourbar_class cls;
    lf_leg_mass lm;
    cli_json *leg = cli_json_child(v, "leg");
    cli_json_num(leg, "ground_m", b->leg.ground_m);
    cli_json_num(leg, "crank_m", b->leg.crank_m);
    cli_json_num(leg, "coupler_m", b->leg.coupler_m);
    cli_json_num(leg, "rocker_m", b->leg.rocker_m);
    if (lf_fourbar_classify(&fb, LF_GRASHOF_RTOL_DEFAULT, &cls, &err) == LF_OK) {
        cli_json_num(leg, "grashof_margin_m", cls.grashof_margin_m);
        cli_json_str(leg, "barker_code", cls.barker_code);
        cli_info(&x->o, "leg: %.2f / %.2f / %.2f / %.2f mm, %s (%s, margin %+.3f mm)",
                 b->leg.ground_m * 1e3, b->leg.crank_m * 1e3, b->leg.coupler_m * 1e3,
                 b->leg.rocker_m * 1e3, cls.name, cls.barker_code, cls.grashof_margin_m * 1e3);
    }
    if (lf_leg_masses(&b->leg, &lm, &err) == LF_OK) {
        cli_json_num(leg, "mass_kg", lm.total_kg);
    }
    cli_json_num(v, "body_mass_kg", b->body.mass_kg);
    cli_json_num(v, "wing_span_m", b->wing.span_m);
    lf_wing *w = NULL;
    if (lf_wing_create(&b->wing, &b->air, &b->mst, &w, &err) == LF_OK) {
        lf_wing_info info;
        lf_wing_get_info(w, &info);
        cli_json_num(v, "wing_area_m2", info.area_m2);
        cli_json_num(v, "wing_aspect_ratio", info.aspect_ratio);
        lf_wing_free(w);
    }
    cli_json_num(v, "wing_amplitude_deg", b->wing.amplitude_rad * RAD2DEG);
    cli_json_str(v, "liftoff_rotation", lf_liftoff_rotation_name(b->flight.liftoff_rotation));
}

/* ---- 1. the leap with the wings off --------------------------------------------------- */

static void json_ballistic(cli_json *c, const lf_repro_ballistic *bal)
{
    const lf_leap_result *l = &bal->leap;
    /* without a lift-off there is no launch, leap angle, apex or stance time to
     * report: null and words, never the zeros of an unfilled result */
    int up = l->lifted_off;
    int apex = up && l->apex_reached;
    cli_json_str(c, "reason", l->reason);
    cli_json_bool(c, "lifted_off", up);
    json_num_or_null(c, "liftoff_speed_m_s", up ? l->liftoff_speed_m_s : NAN);
    json_num_or_null(c, "liftoff_angle_deg", up ? l->liftoff_angle_rad * RAD2DEG : NAN);
    json_num_or_null(c, "peak_speed_m_s", up ? l->peak_speed_m_s : NAN);
    json_num_or_null(c, "stance_time_s", up ? l->stance_time_s : NAN);
    json_num_or_null(c, "apex_height_m", apex ? l->apex_height_m : NAN);
    json_num_or_null(c, "peak_kinetic_J", up ? l->peak_kinetic_J : NAN);
    json_num_or_null(c, "range_m", up ? l->range_m : NAN);
    cli_json_str(c, "flight_reason", bal->res.flight.reason);
}

static void case_ballistic(run_ctx *x)
{
    lf_repro_ballistic *bal = &x->res.bal;
    cli_info(&x->o, "case ballistic: the leap with the wings off");
    x->res.have_ballistic = 1;
    lf_repro_ballistic_run(&x->base, bal, NULL);
    cli_json *c = cli_json_push_object(x->cases);
    cli_json_str(c, "id", "ballistic");
    cli_json_str(c, "title", "leap with the wings off (paper 6.1, Fig. 10)");
    cli_json_bool(c, "ran", bal->ran);
    if (!bal->ran) {
        x->failures++;
        cli_json_str(c, "reason", bal->why);
        cli_error("run", "ballistic case: %s", bal->why);
        return;
    }
    if (!bal->leap.lifted_off) { /* as `leap` for the same setting: a failure, in words */
        x->failures++;
        cli_error("run", "ballistic case: %s", bal->leap.reason);
    }
    json_ballistic(c, bal);
    case_files(x, "run_ballistic", "wings off", bal->s, bal->n, bal->res.mass_kg * LF_G0);
}

/* ---- 2. wings flapping with no leap --------------------------------------------------- */

static void json_noleap(cli_json *c, const lf_repro_noleap *nl)
{
    int imax = 0;
    for (int i = 1; i < nl->n; i++) {
        imax = nl->carry[i] > nl->carry[imax] ? i : imax;
    }
    cli_json_int(c, "frequencies", nl->n);
    cli_json_int(c, "lifted_off_count", nl->lifted);
    cli_json_bool(c, "lift_off_at_any_frequency", nl->lifted > 0);
    cli_json_num(c, "max_carry_fraction", nl->carry[imax]);
    cli_json_num(c, "max_carry_frequency_hz", nl->f[imax]);
    cli_json *arr = cli_json_array(c, "runs");
    for (int i = 0; i < nl->n; i++) {
        cli_json *e = cli_json_push_object(arr);
        cli_json_num(e, "frequency_hz", nl->f[i]);
        cli_json_str(e, "outcome", lf_flight_outcome_name(nl->outcome[i]));
        cli_json_num(e, "max_carry_fraction", nl->carry[i]);
        cli_json_num(e, "max_height_m", nl->height[i]);
    }
}

static void case_noleap(run_ctx *x)
{
    const lf_run_def *rd = &x->base.run;
    lf_repro_noleap *nl = &x->res.nl;
    cli_info(&x->o, "case no_leap: wings flapping at rest, %d frequencies %.3g..%.3g Hz",
             rd->no_leap_count, rd->no_leap_min_hz, rd->no_leap_max_hz);
    x->res.have_noleap = 1;
    lf_repro_noleap_run(&x->base, nl, NULL);
    cli_json *c = cli_json_push_object(x->cases);
    cli_json_str(c, "id", "no_leap");
    cli_json_str(c, "title", "wings flapping, no leap (paper 6.1)");
    cli_json_bool(c, "ran", nl->ran);
    if (!nl->ran) {
        x->failures++;
        cli_json_str(c, "reason", nl->why);
        cli_error("run", "no-leap case: %s", nl->why);
        return;
    }
    json_noleap(c, nl);
    char perr[512] = "";
    if (noleap_outputs(&x->o, nl, perr, sizeof perr) == 0) {
        cli_json_push_str(x->files, "run_no_leap.csv");
        if (!x->o.no_figures && nl->n >= 2) {
            cli_json_push_str(x->files, "run_no_leap.svg");
        }
    } else {
        cli_error("run", "no-leap outputs: %s", perr);
        x->failures++;
    }
}

/* ---- 3. the leap cases ------------------------------------------------------------------ */

/* The paper's leap cases, their models, runs and outcomes are the library's
 * (repro.h: lf_paper_cases, lf_repro_case_fly); they are flown once here and
 * the report is given the same runs. */
static const char *const k_case_fig[LF_PAPER_NCASES] = {
    "case 1 (Fig. 13)", "case 1b (Fig. 13 caption)", "case 2 (Fig. 14)"};

static void json_case(cli_json *cj, const lf_model *base, int k, const lf_repro_case *c,
                      const char *label)
{
    const lf_paper_case *pc = &c->pc;
    const lf_paper_case_result *cr = &c->r;
    lf_paper_inputs pin;
    lf_paper_case_inputs(k, &pin);
    cli_json_str(cj, "id", pc->id);
    cli_json_str(cj, "title", label);
    cli_json_bool(cj, "ran", cr->ran);
    cli_json_num(cj, "requested_liftoff_m_s", pc->liftoff_m_s);
    cli_json_num(cj, "frequency_hz", pc->frequency_hz);
    cli_json_num(cj, "theta_a_deg", pc->theta_a_rad * RAD2DEG);
    cli_json_bool(cj, "inputs_are_papers", lf_paper_case_differs(k, pc, NULL, 0) == 0);
    cli_json *pj = cli_json_child(cj, "paper_inputs");
    cli_json_num(pj, "liftoff_m_s", pin.liftoff_m_s);
    cli_json_num(pj, "frequency_hz", pin.frequency_hz);
    cli_json_num(pj, "theta_a_deg", pin.theta_a_rad * RAD2DEG);
    cli_json_str(pj, "source", pin.source);
    if (!cr->ran) {
        cli_json_str(cj, "reason", cr->why);
        return;
    }
    cli_json_num(cj, "spring_stiffness_Nm_per_radian", cr->sizing.value);
    cli_fo_json_flight(cj, &cr->res);
    if (cr->alt_ran) {
        cli_json *a = cli_json_child(cj, "other_liftoff_rotation");
        cli_json_str(a, "liftoff_rotation",
                     lf_liftoff_rotation_name(base->flight.liftoff_rotation == LF_ROTATION_NONE
                                                  ? LF_ROTATION_LEAP
                                                  : LF_ROTATION_NONE));
        cli_json_str(a, "outcome", lf_flight_outcome_name(cr->alt.flight.outcome));
        cli_json_str(a, "reason", cr->alt.flight.reason);
    }
    if (cr->wing_ok) {
        cli_json *wj = cli_json_child(cj, "wing_alone_at_paper_speed");
        cli_json_num(wj, "speed_m_s", pc->paper_speed_m_s);
        cli_json_num(wj, "mean_lift_N", cr->wing.mean_lift_N);
        cli_json_num(wj, "mean_thrust_N", cr->wing.mean_thrust_N);
        cli_json_num(wj, "mean_power_W", cr->wing.mean_power_W);
        cli_json_num(wj, "weight_N", cr->weight_N);
    }
}

static void case_leap(run_ctx *x, int k, const lf_paper_case *pcs)
{
    lf_repro_case *c = &x->res.c[k];
    c->pc = pcs[k];
    c->wanted = c->pc.liftoff_m_s > 0;
    if (!c->wanted) {
        return;
    }
    /* the values flown, and whether they are still the paper's case */
    char label[256];
    lf_paper_case_label(k, &c->pc, label, sizeof label);
    cli_info(&x->o, "case %s: %s", c->pc.id, label);
    lf_repro_case_fly(&x->base, 1, c);
    json_case(cli_json_push_object(x->cases), &x->base, k, c, label);
    if (!c->r.ran) {
        x->failures++;
        cli_error("run", "%s: %s", c->pc.id, c->r.why);
        return;
    }
    char prefix[32];
    snprintf(prefix, sizeof prefix, "run_%s", c->pc.id);
    case_files(x, prefix, k_case_fig[k], c->s, c->n, c->r.weight_N);
}

/* ---- the command -------------------------------------------------------------------- */

/* Options, model, validation and the output directory. -1 to go on, else the exit code. */
static int run_setup(run_ctx *x, int argc, char **argv)
{
    cli_opts_init(&x->o, "run");
    int rc = cli_fo_parse_common(argc, argv, &x->o, usage);
    if (rc >= 0) {
        return rc;
    }
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    rc = cli_fo_load_model(&x->o, &x->base, &cfg);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (lf_flight_validate(&x->base, &err) != LF_OK ||
        lf_leap_validate(&x->base.leg, &x->base.body, &x->base.spring, &x->base.leap, &err) !=
            LF_OK) {
        return cli_fail_json(&x->o, &err);
    }
    if (cli_make_outdir(&x->o) != 0) {
        return CLI_EXIT_USAGE;
    }
    /* the paper's cases are the paper's open-loop flights; a controlled design is flown by
     * the report's section "What it takes to fly" (cli/report_fly.c) */
    x->full = x->base;
    x->base.control.enabled = 0;
    return -1;
}

/* The report, the comparison table, run_summary.{csv,json}, stdout and stderr. */
static void run_outputs(run_ctx *x)
{
    /* the report: every figure and the reproduction table on one page (cli/report.h) */
    if (cli_report_write_cases(&x->o, &x->full, NULL, NULL, &x->res) == CLI_EXIT_OK) {
        cli_json_push_str(x->files, "index.html");
    } else {
        x->failures++;
    }
    lf_error err;
    lf_error_clear(&err);
    if (lf_repro_table_build(&x->base, &x->res, &x->tab, &err) != LF_OK) {
        cli_error("run", "%s", err.msg);
        x->failures++;
    }
    json_table(x->root, &x->tab);
    cli_json_int(x->root, "failures", x->failures);
    if (write_table_csv(&x->o, &x->tab) == 0) {
        cli_json_push_str(x->files, "run_summary.csv");
    } else {
        x->failures++;
    }
    cli_json_push_str(x->files, "run_summary.json");
    cli_outfile *sf = cli_out_open(x->o.outdir, "run_summary.json");
    if (!sf || cli_out_finish(sf, cli_json_print(x->root, cli_out_fp(sf))) != 0) {
        x->failures++;
    }
    if (!x->o.quiet) {
        print_table(&x->o, &x->tab);
    }
    if (x->o.json) {
        cli_json_print(x->root, stdout);
    }
}

int cli_cmd_run(int argc, char **argv)
{
    run_ctx *x = calloc(1, sizeof *x);
    if (!x) {
        cli_error("run", "out of memory");
        return CLI_EXIT_FAIL;
    }
    int rc = run_setup(x, argc, argv);
    if (rc >= 0) {
        free(x);
        return rc;
    }
    const lf_run_def *rd = &x->base.run;
    x->root = cli_json_object();
    cli_json_str(x->root, "command", "run");
    cli_json_str(x->root, "config", x->o.config_path ? x->o.config_path : "(defaults)");
    x->files = cli_json_array(x->root, "files");
    x->cases = cli_json_array(x->root, "cases");
    json_vehicle(x);
    if (rd->ballistic) {
        case_ballistic(x);
    }
    if (rd->no_leap) {
        case_noleap(x);
    }
    lf_paper_case pcs[LF_PAPER_NCASES];
    lf_paper_cases(rd, pcs);
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        case_leap(x, k, pcs);
    }
    run_outputs(x);
    lf_repro_ballistic_free(&x->res.bal);
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        lf_repro_case_free(&x->res.c[k]);
    }
    lf_repro_table_free(&x->tab);
    cli_json_free(x->root);
    rc = x->failures ? CLI_EXIT_FAIL : CLI_EXIT_OK;
    free(x);
    return rc;
}

/* SPDX-License-Identifier: MIT */
/* leapflap run: the main job. Leg design -> leap -> flight for the paper's
 * cases (ERRATA, end; [run]): the leap with the wings off (ballistic), the
 * wings flapping with no leap, the 8.8 m/s leap with 1 Hz flapping at
 * theta_a = 4.5 deg (and the 10 m/s of the Fig. 13 caption, ERRATA #13), the
 * 9.2 m/s leap with 5 Hz. Beside each the paper's reported outcome and, where
 * we differ, why, in numbers from the model itself. Writes run_summary.json,
 * run_summary.csv, one time series per case and the figures into --out. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "flight/fl_case.h"
#include "flight_out.h"
#include "json.h"
#include "leapflap/aero.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "outfile.h"
#include "plot.h"
#include "report.h"

#define RAD2DEG 57.29577951308232
#define DEG2RAD (1.0 / RAD2DEG)

/* The paper's reported outcomes (/work/shared/paper/leaping-ornithopter.txt). */
#define P_PEAK_SPEED 12.2 /* §6.1, Fig. 10(b): peak launch velocity, m/s */
#define P_APEX 0.86       /* §6.1, Fig. 10(a): ballistic apex, m */
#define P_PEAK_KE 0.81862 /* §6.1, Fig. 10(c): peak kinetic energy, J */
#define P_ANGLE 45.0      /* §6.1: leap angle, deg */
#define P_STANCE 0.005    /* §6.1: "leaping time ... five milliseconds", s */
/* the flights' reported outcomes are in the flight stage's lf_paper_cases */
#define AGREE_RTOL 0.10 /* a number agrees with the paper within 10 % */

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
            "liftoff_rotation (the leap's pitch rate, or none) to show what the spin does.\n\n"
            "Files in DIR: run_summary.json (the --json object), run_summary.csv (case,\n"
            "quantity, unit, paper, ours, verdict, note), run_<case>.csv (time series as\n"
            "fly.csv), run_<case>_displacement.svg / _speed.svg / _handover.svg (paper\n"
            "Figs. 13, 14), run_no_leap.csv and run_no_leap.svg.\n"
            "JSON keys: vehicle {...}, cases [{id, title, ran, outcome, reason, paper_inputs,\n"
            "inputs_are_papers, ...}], comparison [{case, quantity, unit, paper, ours, ours_text,\n"
            "verdict, note}], files. paper is always the paper's published value; verdict is\n"
            "agrees, differs, inputs differ (the case was not flown with the paper's lift-off\n"
            "speed, frequency and theta_a, so no agreement is claimed) or not computed; a\n"
            "result not obtained (no lift-off, a flight shorter than a flap cycle) is null in\n"
            "the JSON, \"n/a: <why>\" in the CSV's ours column and said in the note.\n"
            "Exit status 0 when every case ran (whatever its outcome), 1 if one could not.\n\n%s",
            cli_common_help);
}

/* ---- the comparison table ------------------------------------------------------- */

typedef struct cmp_row {
    char case_id[16], quantity[128], unit[16];
    double paper, ours; /* NAN: none */
    char ours_text[200];
    char verdict[16]; /* agrees | differs | inputs differ | not computed */
    char note[1400];
} cmp_row;

#define MAX_ROWS 48
typedef struct table {
    cmp_row r[MAX_ROWS];
    int n;
} table;

static cmp_row *row_add(table *t, const char *id, const char *q, const char *unit, double paper,
                        double ours)
{
    if (t->n >= MAX_ROWS) {
        return NULL;
    }
    cmp_row *r = &t->r[t->n++];
    memset(r, 0, sizeof *r);
    snprintf(r->case_id, sizeof r->case_id, "%s", id);
    snprintf(r->quantity, sizeof r->quantity, "%s", q);
    snprintf(r->unit, sizeof r->unit, "%s", unit);
    r->paper = paper;
    r->ours = ours;
    if (isfinite(paper) && isfinite(ours)) {
        int ok = fabs(ours - paper) <= AGREE_RTOL * fabs(paper);
        snprintf(r->verdict, sizeof r->verdict, "%s", ok ? "agrees" : "differs");
    } else {
        snprintf(r->verdict, sizeof r->verdict, "differs");
    }
    return r;
}

static void row_note(cmp_row *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void row_note(cmp_row *r, const char *fmt, ...)
{
    if (!r) {
        return;
    }
    size_t len = strlen(r->note);
    if (len && len + 2 < sizeof r->note) {
        r->note[len++] = ' ';
        r->note[len] = '\0';
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->note + len, sizeof r->note - len, fmt, ap);
    va_end(ap);
}

/* A row whose result was not obtained because the leap did not lift off. */
static void no_liftoff_row(cmp_row *r, const char *reason)
{
    if (!r) {
        return;
    }
    snprintf(r->ours_text, sizeof r->ours_text, "n/a: no lift-off");
    if (strncmp(reason, "no lift-off", 11) == 0) {
        row_note(r, "Not obtained, %s.", reason);
    } else {
        row_note(r, "Not obtained, no lift-off: %s.", reason);
    }
}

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

static int write_table_csv(const cli_opts *o, const table *t)
{
    cli_outfile *f = cli_out_open(o->outdir, "run_summary.csv");
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "case,quantity,unit,paper,ours,verdict,note\n");
    for (int i = 0; i < t->n; i++) {
        const cmp_row *r = &t->r[i];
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
        fprintf(fp, ",%s,", r->verdict);
        csv_field(fp, r->note);
        fputc('\n', fp);
    }
    return cli_out_commit(f);
}

/* ---- the leap cases ------------------------------------------------------------------ */

/* The paper's leap cases, their models, runs and outcomes are the flight
 * stage's (lf_paper_cases, lf_paper_case_run, lf_paper_case_outcome); they
 * are flown once through cli_report_case_fly (cli/report.h) and the report is
 * given the same runs. */
static const char *const k_case_fig[LF_PAPER_NCASES] = {
    "case 1 (Fig. 13)", "case 1b (Fig. 13 caption)", "case 2 (Fig. 14)"};

static const char *rotation_name(int r)
{
    return r == LF_ROTATION_NONE ? "none (zero pitch rate at lift-off)" : "the leap's";
}

/* A leap case's row: words where its value was not obtained (@p ours not
 * finite: @p miss), "not computed" when the flight was shorter than a flap
 * cycle, and "inputs differ" when the case was not flown with the paper's
 * inputs (@p ndiff of them, @p differ in words): the paper's value stays the
 * paper's, and no agreement is claimed for another case. */
static void case_row_status(cmp_row *w, double ours, const char *miss, int no_cycle, int ndiff,
                            const char *differ, const char *source)
{
    if (!w) {
        return;
    }
    if (!isfinite(ours)) {
        snprintf(w->ours_text, sizeof w->ours_text, "%s", miss);
        if (no_cycle) {
            snprintf(w->verdict, sizeof w->verdict, "not computed");
            row_note(w, "Not obtained: the flight ended before one complete flap cycle, so it "
                        "has no cycle-mean airspeed or climb rate; lengthen [run] t_end_s.");
        }
    }
    if (ndiff) {
        snprintf(w->verdict, sizeof w->verdict, "inputs differ");
        row_note(w,
                 "Inputs differ from the paper's: %s. The paper column is the paper's value "
                 "for its own case (%s), so no agreement is claimed.",
                 differ, source);
    }
}

/* Why a flying case differs, in the model's own numbers. */
static void why_flight(cmp_row *w, const cli_report_case *rc, const lf_model *base)
{
    const lf_paper_case_result *c = &rc->r;
    const lf_paper_case *pc = &rc->pc;
    if (!w || !c->ran) {
        return;
    }
    const lf_flight_result *f = &c->res.flight;
    if (c->res.lifted_off) {
        row_note(w,
                 "Lift-off %.2f m/s at %.1f deg (spring sized to k = %.4g N*m/rad); outcome: %s.",
                 c->res.liftoff_speed_m_s, c->res.liftoff_angle_rad * RAD2DEG, c->sizing.value,
                 f->reason);
    } else {
        row_note(w, "No lift-off (spring sized to k = %.4g N*m/rad): %s.", c->sizing.value,
                 f->reason);
    }
    /* max_carry_fraction is NAN when no cycle mean was taken (lf_paper_case_run) */
    if (c->res.lifted_off && f->carry_time_s < 0 && isfinite(f->max_carry_fraction)) {
        row_note(w,
                 "The wings never carry the weight: the cycle-mean vertical aerodynamic force "
                 "reaches at most %.0f %% of it.",
                 100 * f->max_carry_fraction);
    }
    if (c->wing_ok && isfinite(pc->paper_speed_m_s)) {
        double rho = base->air.density_kg_m3, V = pc->paper_speed_m_s;
        double S = c->wing.dynamic_pressure_area_N / (0.5 * rho * V * V);
        double cl_need = c->weight_N / (0.5 * rho * V * V * S);
        double p_climb = c->weight_N * (isfinite(pc->paper_climb_m_s) ? pc->paper_climb_m_s : 0.0);
        row_note(w,
                 "Why: the wing alone at the paper's U = %.1f m/s, f = %.3g Hz, theta_a = %.1f "
                 "deg gives a cycle-mean lift of %.3f N (%.0f %% of the %.3f N weight, C_L = "
                 "%.2f where level flight needs %.2f) and a mean thrust of %+.4f N; climbing at "
                 "%.1f m/s takes m g v = %.2f W, the wings' mean aerodynamic power is %.4f W.",
                 V, pc->frequency_hz, pc->theta_a_rad * RAD2DEG, c->wing.mean_lift_N,
                 100 * c->wing.mean_lift_N / c->weight_N, c->weight_N, c->wing.CL_mean, cl_need,
                 c->wing.mean_thrust_N, isfinite(pc->paper_climb_m_s) ? pc->paper_climb_m_s : 0.0,
                 p_climb, c->wing.mean_power_W);
        row_note(w,
                 "With this wing (%.4g m^2, AR %.3g, amplitude %.0f deg) the paper's climbing "
                 "flight is out of reach of MST; the paper gives no tail, hinge position or "
                 "amplitude (ERRATA #10-11; docs/flight.md).",
                 S, base->wing.span_m * base->wing.span_m / S, base->wing.amplitude_rad * RAD2DEG);
    }
    if (c->alt_ran && c->res.lifted_off) {
        int other =
            base->flight.liftoff_rotation == LF_ROTATION_NONE ? LF_ROTATION_LEAP : LF_ROTATION_NONE;
        row_note(w,
                 "The leap leaves the vehicle turning at %.1f rad/s; flown with liftoff_rotation "
                 "= %s instead of %s: %s.",
                 c->res.liftoff_q_rad_s, rotation_name(other),
                 rotation_name(base->flight.liftoff_rotation), c->alt.flight.reason);
    }
}

/* ---- the ballistic leap and the no-leap case ----------------------------------------- */

typedef struct ballistic {
    int ran;
    char why[LF_ERROR_MSG_SIZE];
    lf_leap_result leap;    /* the leap stage's own ballistic flight */
    lf_pipeline_result res; /* the pipeline with the aerodynamics off */
    lf_flight_sample *s;
    size_t n;
} ballistic;

static void run_ballistic(const lf_model *base, ballistic *b)
{
    static lf_model m;
    m = *base;
    m.flight.aero = 0;
    m.flight.start = LF_START_LEAP;
    m.flight.t_end_s = base->run.t_end_s;
    lf_error err;
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    if (lf_leap_run(&m.leg, &m.body, &m.spring, &m.leap, &lo, &b->leap, &err) != LF_OK) {
        snprintf(b->why, sizeof b->why, "%s", err.msg);
        return;
    }
    size_t cap = cli_fo_samples_capacity(&m, 0.0);
    b->s = calloc(cap, sizeof *b->s);
    if (!b->s) {
        snprintf(b->why, sizeof b->why, "out of memory");
        return;
    }
    lf_pipeline_opts po;
    lf_pipeline_opts_default(&po);
    po.samples = b->s;
    po.samples_cap = cap;
    if (lf_pipeline_run(&m, &po, &b->res, &err) != LF_OK) {
        snprintf(b->why, sizeof b->why, "%s", err.msg);
        return;
    }
    b->n = b->res.nsamples;
    b->ran = 1;
}

#define MAX_NOLEAP 200
typedef struct noleap {
    int n, ran, lifted;
    char why[LF_ERROR_MSG_SIZE];
    double f[MAX_NOLEAP], carry[MAX_NOLEAP], height[MAX_NOLEAP];
    int outcome[MAX_NOLEAP];
    char reason[MAX_NOLEAP][LF_FLIGHT_REASON_SIZE];
} noleap;

static void run_noleap(const lf_model *base, noleap *nl)
{
    static lf_model m;
    const lf_run_def *rd = &base->run;
    nl->n = rd->no_leap_count < MAX_NOLEAP ? rd->no_leap_count : MAX_NOLEAP;
    for (int i = 0; i < nl->n; i++) {
        m = *base;
        double f = nl->n > 1 ? rd->no_leap_min_hz +
                                   (rd->no_leap_max_hz - rd->no_leap_min_hz) * i / (nl->n - 1)
                             : rd->no_leap_min_hz;
        m.flight.start = LF_START_GROUND;
        m.flight.t_end_s = rd->no_leap_time_s;
        m.wing.frequency_hz = f;
        if (m.drive.schedule == LF_DRIVE_OFF) {
            m.drive.schedule = LF_DRIVE_CONSTANT;
        }
        m.drive.start = LF_DRIVE_AT_LIFTOFF;
        lf_pipeline_result r;
        lf_error err;
        if (lf_pipeline_run(&m, NULL, &r, &err) != LF_OK) {
            snprintf(nl->why, sizeof nl->why, "at %.3g Hz: %.480s", f, err.msg);
            return;
        }
        nl->f[i] = f;
        nl->carry[i] = r.flight.max_carry_fraction;
        nl->height[i] = r.flight.max_z_m - m.flight.ground_z_m;
        nl->outcome[i] = r.flight.outcome;
        snprintf(nl->reason[i], sizeof nl->reason[i], "%s", r.flight.reason);
        nl->lifted += r.flight.outcome != LF_OUT_NO_LIFTOFF;
    }
    nl->ran = 1;
}

static int noleap_outputs(const cli_opts *o, const noleap *nl, char *err, size_t errlen)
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
        fprintf(fp, "%.6g,%d,%s,%.6g,%s\n", nl->f[i], nl->outcome[i] != LF_OUT_NO_LIFTOFF, carry,
                nl->height[i], lf_flight_outcome_name(nl->outcome[i]));
    }
    if (cli_out_commit(f) != 0) {
        return -1;
    }
    if (o->no_figures || nl->n < 2) {
        return 0;
    }
    double one[MAX_NOLEAP];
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

/* ---- JSON -------------------------------------------------------------------------- */

static void json_num_or_null(cli_json *j, const char *k, double v)
{
    if (isfinite(v)) {
        cli_json_num(j, k, v);
    } else {
        cli_json_null(j, k);
    }
}

static void json_table(cli_json *root, const table *t)
{
    cli_json *a = cli_json_array(root, "comparison");
    for (int i = 0; i < t->n; i++) {
        const cmp_row *r = &t->r[i];
        cli_json *e = cli_json_push_object(a);
        cli_json_str(e, "case", r->case_id);
        cli_json_str(e, "quantity", r->quantity);
        cli_json_str(e, "unit", r->unit);
        json_num_or_null(e, "paper", r->paper);
        json_num_or_null(e, "ours", r->ours);
        if (r->ours_text[0]) {
            cli_json_str(e, "ours_text", r->ours_text);
        }
        cli_json_str(e, "verdict", r->verdict);
        cli_json_str(e, "note", r->note);
    }
}

/* ---- the command -------------------------------------------------------------------- */

int cli_cmd_run(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "run");
    int rc = cli_fo_parse_common(argc, argv, &o, usage);
    if (rc >= 0) {
        return rc;
    }
    static lf_model base;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    rc = cli_fo_load_model(&o, &base, &cfg);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (lf_flight_validate(&base, &err) != LF_OK ||
        lf_leap_validate(&base.leg, &base.body, &base.spring, &base.leap, &err) != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    if (cli_make_outdir(&o) != 0) {
        return CLI_EXIT_USAGE;
    }
    const lf_run_def *rd = &base.run;
    static table tab;
    memset(&tab, 0, sizeof tab);
    int failures = 0;
    cli_json *j = cli_json_object();
    cli_json_str(j, "command", "run");
    cli_json_str(j, "config", o.config_path ? o.config_path : "(defaults)");
    cli_json *files = cli_json_array(j, "files");
    cli_json *cases = cli_json_array(j, "cases");
    char perr[512] = "";

    /* the design: the leg four-bar and the vehicle */
    {
        cli_json *v = cli_json_child(j, "vehicle");
        lf_fourbar fb;
        lf_leg_fourbar(&base.leg, &fb);
        lf_fourbar_class cls;
        lf_leg_mass lm;
        cli_json *leg = cli_json_child(v, "leg");
        cli_json_num(leg, "ground_m", base.leg.ground_m);
        cli_json_num(leg, "crank_m", base.leg.crank_m);
        cli_json_num(leg, "coupler_m", base.leg.coupler_m);
        cli_json_num(leg, "rocker_m", base.leg.rocker_m);
        if (lf_fourbar_classify(&fb, LF_GRASHOF_RTOL_DEFAULT, &cls, &err) == LF_OK) {
            cli_json_num(leg, "grashof_margin_m", cls.grashof_margin_m);
            cli_json_str(leg, "barker_code", cls.barker_code);
            cli_info(&o, "leg: %.2f / %.2f / %.2f / %.2f mm, %s (%s, margin %+.3f mm)",
                     base.leg.ground_m * 1e3, base.leg.crank_m * 1e3, base.leg.coupler_m * 1e3,
                     base.leg.rocker_m * 1e3, cls.name, cls.barker_code,
                     cls.grashof_margin_m * 1e3);
        }
        if (lf_leg_masses(&base.leg, &lm, &err) == LF_OK) {
            cli_json_num(leg, "mass_kg", lm.total_kg);
        }
        cli_json_num(v, "body_mass_kg", base.body.mass_kg);
        cli_json_num(v, "wing_span_m", base.wing.span_m);
        lf_wing *w = NULL;
        if (lf_wing_create(&base.wing, &base.air, &base.mst, &w, &err) == LF_OK) {
            lf_wing_info info;
            lf_wing_get_info(w, &info);
            cli_json_num(v, "wing_area_m2", info.area_m2);
            cli_json_num(v, "wing_aspect_ratio", info.aspect_ratio);
            lf_wing_free(w);
        }
        cli_json_num(v, "wing_amplitude_deg", base.wing.amplitude_rad * RAD2DEG);
        cli_json_str(v, "liftoff_rotation",
                     base.flight.liftoff_rotation == LF_ROTATION_NONE ? "none" : "leap");
    }

    /* 1. the leap with the wings off */
    static ballistic bal;
    memset(&bal, 0, sizeof bal);
    if (rd->ballistic) {
        cli_info(&o, "case ballistic: the leap with the wings off");
        run_ballistic(&base, &bal);
        cli_json *c = cli_json_push_object(cases);
        cli_json_str(c, "id", "ballistic");
        cli_json_str(c, "title", "leap with the wings off (paper 6.1, Fig. 10)");
        cli_json_bool(c, "ran", bal.ran);
        if (!bal.ran) {
            failures++;
            cli_json_str(c, "reason", bal.why);
            cli_error("run", "ballistic case: %s", bal.why);
        } else {
            const lf_leap_result *l = &bal.leap;
            /* without a lift-off there is no launch, leap angle, apex or stance time to
             * report: null and words, never the zeros of an unfilled result */
            int up = l->lifted_off;
            int apex = up && l->apex_reached;
            if (!up) { /* as `leap` for the same setting: a failure, in words */
                failures++;
                cli_error("run", "ballistic case: %s", l->reason);
            }
            cli_json_str(c, "reason", l->reason);
            cli_json_bool(c, "lifted_off", up);
            json_num_or_null(c, "liftoff_speed_m_s", up ? l->liftoff_speed_m_s : NAN);
            json_num_or_null(c, "liftoff_angle_deg", up ? l->liftoff_angle_rad * RAD2DEG : NAN);
            json_num_or_null(c, "peak_speed_m_s", up ? l->peak_speed_m_s : NAN);
            json_num_or_null(c, "stance_time_s", up ? l->stance_time_s : NAN);
            json_num_or_null(c, "apex_height_m", apex ? l->apex_height_m : NAN);
            json_num_or_null(c, "peak_kinetic_J", up ? l->peak_kinetic_J : NAN);
            json_num_or_null(c, "range_m", up ? l->range_m : NAN);
            cli_json_str(c, "flight_reason", bal.res.flight.reason);
            cmp_row *w = row_add(&tab, "ballistic", "peak launch velocity", "m/s", P_PEAK_SPEED,
                                 up ? l->peak_speed_m_s : NAN);
            if (up) {
                row_note(w,
                         "Lift-off at %.2f m/s (%s). ERRATA #6: 5.832 J into 66 g give at most "
                         "13.3 m/s; the leg releases %.2f J of the spring's %.2f J (the foot "
                         "unloads before the spring is spent, docs/leap.md).",
                         l->liftoff_speed_m_s, l->reason, l->spring_energy_J, l->spring_initial_J);
            } else {
                no_liftoff_row(w, l->reason);
            }
            w = row_add(&tab, "ballistic", "leap angle", "deg", P_ANGLE,
                        up ? l->liftoff_angle_rad * RAD2DEG : NAN);
            if (!up) {
                no_liftoff_row(w, l->reason);
            }
            w = row_add(&tab, "ballistic", "apex height", "m", P_APEX,
                        apex ? l->apex_height_m : NAN);
            if (apex) {
                row_note(w,
                         "ERRATA #8: 12.2 m/s at 45 deg rise (12.2 sin 45)^2/(2g) = 3.79 m; 0.86 m "
                         "needs 5.8 m/s. Ours follows from its own lift-off speed: %.2f m/s at "
                         "%.1f deg from %.3f m give %.2f m.",
                         l->liftoff_speed_m_s, l->liftoff_angle_rad * RAD2DEG, l->z_m,
                         l->z_m + pow(l->vz_m_s, 2) / (2 * LF_G0));
            } else if (up) {
                if (w) {
                    snprintf(w->ours_text, sizeof w->ours_text, "n/a: no apex");
                }
                row_note(w, "No apex: the leap's flight did not reach its highest point (%s).",
                         l->reason);
            } else {
                no_liftoff_row(w, l->reason);
            }
            w = row_add(&tab, "ballistic", "peak kinetic energy", "J", P_PEAK_KE,
                        up ? l->peak_kinetic_J : NAN);
            if (up) {
                row_note(w, "ERRATA #7: 1/2 0.066 12.2^2 = 4.91 J; 0.8186 J is 4.98 m/s for 66 g: "
                            "the paper's kinetic energy and speed cannot both hold.");
            } else {
                no_liftoff_row(w, l->reason);
            }
            w = row_add(&tab, "ballistic", "leaping (stance) time", "s", P_STANCE,
                        up ? l->stance_time_s : NAN);
            if (up) {
                row_note(w, "ERRATA #9: the paper also says 12.2 m/s in 0.25 s; 5 ms is the "
                            "consistent reading.");
            } else {
                no_liftoff_row(w, l->reason);
            }
            if (cli_fo_write_csv(&o, "run_ballistic.csv", bal.s, bal.n) == 0) {
                cli_json_push_str(files, "run_ballistic.csv");
            } else {
                failures++;
            }
            if (!o.no_figures && bal.n >= 2) {
                if (cli_fo_figures(&o, "run_ballistic", "wings off", bal.s, bal.n,
                                   bal.res.mass_kg * LF_G0, perr, sizeof perr) == 0) {
                    cli_json_push_str(files, "run_ballistic_displacement.svg");
                    cli_json_push_str(files, "run_ballistic_speed.svg");
                    if (cli_fo_has_handover(bal.s, bal.n)) {
                        cli_json_push_str(files, "run_ballistic_handover.svg");
                    }
                } else {
                    cli_error("run", "figure: %s", perr);
                    failures++;
                }
            }
        }
        free(bal.s);
    }

    /* 2. wings flapping with no leap */
    static noleap nl;
    memset(&nl, 0, sizeof nl);
    if (rd->no_leap) {
        cli_info(&o, "case no_leap: wings flapping at rest, %d frequencies %.3g..%.3g Hz",
                 rd->no_leap_count, rd->no_leap_min_hz, rd->no_leap_max_hz);
        run_noleap(&base, &nl);
        cli_json *c = cli_json_push_object(cases);
        cli_json_str(c, "id", "no_leap");
        cli_json_str(c, "title", "wings flapping, no leap (paper 6.1)");
        cli_json_bool(c, "ran", nl.ran);
        if (!nl.ran) {
            failures++;
            cli_json_str(c, "reason", nl.why);
            cli_error("run", "no-leap case: %s", nl.why);
        } else {
            int imax = 0;
            for (int i = 1; i < nl.n; i++) {
                imax = nl.carry[i] > nl.carry[imax] ? i : imax;
            }
            cli_json_int(c, "frequencies", nl.n);
            cli_json_int(c, "lifted_off_count", nl.lifted);
            cli_json_bool(c, "lift_off_at_any_frequency", nl.lifted > 0);
            cli_json_num(c, "max_carry_fraction", nl.carry[imax]);
            cli_json_num(c, "max_carry_frequency_hz", nl.f[imax]);
            cli_json *arr = cli_json_array(c, "runs");
            for (int i = 0; i < nl.n; i++) {
                cli_json *e = cli_json_push_object(arr);
                cli_json_num(e, "frequency_hz", nl.f[i]);
                cli_json_str(e, "outcome", lf_flight_outcome_name(nl.outcome[i]));
                cli_json_num(e, "max_carry_fraction", nl.carry[i]);
                cli_json_num(e, "max_height_m", nl.height[i]);
            }
            cmp_row *w = row_add(&tab, "no_leap", "lift-off with the wings alone", "", NAN, NAN);
            if (w) {
                snprintf(w->ours_text, sizeof w->ours_text, "%s at %d of %d frequencies",
                         nl.lifted ? "lift-off" : "no lift-off", nl.lifted ? nl.lifted : nl.n,
                         nl.n);
                snprintf(w->verdict, sizeof w->verdict, "%s", nl.lifted ? "differs" : "agrees");
                row_note(w,
                         "Paper: \"even at high frequencies, the model was found to be unable to "
                         "produce adequate lift for lift-off\". Ours from %.3g to %.3g Hz at rest "
                         "on the ground: the cycle-mean vertical aerodynamic force reaches at most "
                         "%.1f %% of the weight (at %.3g Hz).",
                         nl.f[0], nl.f[nl.n - 1], 100 * nl.carry[imax], nl.f[imax]);
            }
            if (noleap_outputs(&o, &nl, perr, sizeof perr) == 0) {
                cli_json_push_str(files, "run_no_leap.csv");
                if (!o.no_figures && nl.n >= 2) {
                    cli_json_push_str(files, "run_no_leap.svg");
                }
            } else {
                cli_error("run", "no-leap outputs: %s", perr);
                failures++;
            }
        }
    }

    /* 3. the leap cases */
    static cli_report_cases lcs; /* one run at a time (the CLI's main thread) */
    memset(&lcs, 0, sizeof lcs);
    lf_paper_case pcs[LF_PAPER_NCASES];
    lf_paper_cases(rd, pcs);
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        cli_report_case *c = &lcs.c[k];
        const lf_paper_case *pc = &c->pc;
        lcs.c[k].pc = pcs[k];
        c->wanted = pc->liftoff_m_s > 0;
        if (!c->wanted) {
            continue;
        }
        /* the values flown, and whether they are still the paper's case */
        lfi_flight_paper_inputs pin;
        lfi_flight_paper_case_inputs(k, &pin);
        char label[256], differ[256];
        lfi_flight_paper_case_label(k, pc, label, sizeof label);
        int ndiff = lfi_flight_paper_case_differs(k, pc, differ, sizeof differ);
        cli_info(&o, "case %s: %s", pc->id, label);
        cli_report_case_fly(&base, 1, c);
        const lf_paper_case_result *cr = &c->r;
        cli_json *cj = cli_json_push_object(cases);
        cli_json_str(cj, "id", pc->id);
        cli_json_str(cj, "title", label);
        cli_json_bool(cj, "ran", cr->ran);
        cli_json_num(cj, "requested_liftoff_m_s", pc->liftoff_m_s);
        cli_json_num(cj, "frequency_hz", pc->frequency_hz);
        cli_json_num(cj, "theta_a_deg", pc->theta_a_rad * RAD2DEG);
        cli_json_bool(cj, "inputs_are_papers", ndiff == 0);
        {
            cli_json *pj = cli_json_child(cj, "paper_inputs");
            cli_json_num(pj, "liftoff_m_s", pin.liftoff_m_s);
            cli_json_num(pj, "frequency_hz", pin.frequency_hz);
            cli_json_num(pj, "theta_a_deg", pin.theta_a_rad * RAD2DEG);
            cli_json_str(pj, "source", pin.source);
        }
        if (!cr->ran) {
            failures++;
            cli_json_str(cj, "reason", cr->why);
            cli_error("run", "%s: %s", pc->id, cr->why);
            continue;
        }
        cli_json_num(cj, "spring_stiffness_Nm_per_radian", cr->sizing.value);
        cli_fo_json_flight(cj, &cr->res);
        if (cr->alt_ran) {
            cli_json *a = cli_json_child(cj, "other_liftoff_rotation");
            cli_json_str(a, "liftoff_rotation",
                         base.flight.liftoff_rotation == LF_ROTATION_NONE ? "leap" : "none");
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
        double sp, cl;
        lf_paper_case_outcome(cr, &sp, &cl);
        const lf_flight_result *f = &cr->res.flight;
        /* still airborne at the end but no cycle means: the flight was shorter than a
         * flap cycle (lf_paper_case_run leaves them NAN) */
        int no_cycle =
            cr->res.lifted_off && f->outcome == LF_OUT_TIME_LIMIT && isnan(f->last_speed_m_s);
        char miss[200] = "";
        if (!cr->res.lifted_off) {
            snprintf(miss, sizeof miss, "n/a: no lift-off");
        } else if (no_cycle) {
            snprintf(miss, sizeof miss, "n/a: no complete flap cycle in %.3g s", rd->t_end_s);
        } else {
            snprintf(miss, sizeof miss, "no sustained flight: %s at t = %.2f s",
                     lf_flight_outcome_name(f->outcome), f->event_time_s);
        }
        char q[128];
        snprintf(q, sizeof q, "flight speed after a %.3g m/s leap, %.3g Hz", pc->liftoff_m_s,
                 pc->frequency_hz);
        cmp_row *w = row_add(&tab, pc->id, q, "m/s", pc->paper_speed_m_s, sp);
        case_row_status(w, sp, miss, no_cycle, ndiff, differ, pin.source);
        why_flight(w, c, &base);
        snprintf(q, sizeof q, "climb rate after a %.3g m/s leap, %.3g Hz", pc->liftoff_m_s,
                 pc->frequency_hz);
        w = row_add(&tab, pc->id, q, "m/s", pc->paper_climb_m_s, cl);
        case_row_status(w, cl, miss, no_cycle, ndiff, differ, pin.source);
        row_note(w, "Outcome: %s.", f->reason);
        snprintf(q, sizeof q, "lift-off speed, %.3g Hz case", pc->frequency_hz);
        /* the paper column: the paper's lift-off speed, not the configured one */
        w = row_add(&tab, pc->id, q, "m/s", pin.liftoff_m_s,
                    cr->res.lifted_off ? cr->res.liftoff_speed_m_s : NAN);
        case_row_status(w, cr->res.lifted_off ? 0.0 : NAN, "n/a: no lift-off", 0, ndiff, differ,
                        pin.source);
        if (ndiff && cr->res.lifted_off) {
            row_note(w, "Requested %.4g m/s ([run] %s_liftoff_m_s), got %.4g m/s.", pc->liftoff_m_s,
                     pc->id, cr->res.liftoff_speed_m_s);
        }
        if (cr->res.lifted_off) {
            row_note(w,
                     "The spring is sized for the requested lift-off (stiffness %.4g N*m/rad); "
                     "the wings act on the stance through the leap's force hook.",
                     cr->sizing.value);
        } else {
            row_note(w, "Not obtained: %s.", f->reason);
        }
        char name[64];
        snprintf(name, sizeof name, "run_%s.csv", pc->id);
        if (cli_fo_write_csv(&o, name, c->s, c->n) == 0) {
            cli_json_push_str(files, name);
        } else {
            failures++;
        }
        if (!o.no_figures && c->n >= 2) {
            char prefix[32];
            snprintf(prefix, sizeof prefix, "run_%s", pc->id);
            if (cli_fo_figures(&o, prefix, k_case_fig[k], c->s, c->n, cr->weight_N, perr,
                               sizeof perr) == 0) {
                static const char *const suf[] = {"_displacement.svg", "_speed.svg",
                                                  "_handover.svg"};
                for (int s = 0; s < 3; s++) {
                    if (s == 2 && !cli_fo_has_handover(c->s, c->n)) {
                        continue;
                    }
                    snprintf(name, sizeof name, "%s%s", prefix, suf[s]);
                    cli_json_push_str(files, name);
                }
            } else {
                cli_error("run", "figure: %s", perr);
                failures++;
            }
        }
    }

    /* the report: every figure and the reproduction table on one page (cli/report.h) */
    if (cli_report_write_cases(&o, &base, NULL, NULL, &lcs) == CLI_EXIT_OK) {
        cli_json_push_str(files, "index.html");
    } else {
        failures++;
    }
    for (int k = 0; k < LF_PAPER_NCASES; k++) {
        cli_report_case_free(&lcs.c[k]);
    }
    json_table(j, &tab);
    cli_json_int(j, "failures", failures);
    if (write_table_csv(&o, &tab) == 0) {
        cli_json_push_str(files, "run_summary.csv");
    } else {
        failures++;
    }
    cli_json_push_str(files, "run_summary.json");
    cli_outfile *sf = cli_out_open(o.outdir, "run_summary.json");
    if (!sf || lf_out_finish(sf, cli_json_print(j, cli_out_fp(sf))) != 0) {
        failures++;
    }
    /* the table for people, on stderr */
    if (!o.quiet) {
        fprintf(stderr, "\n%-10s %-62s %10s %12s  %s\n", "case", "quantity", "paper", "ours",
                "verdict");
        for (int i = 0; i < tab.n; i++) {
            const cmp_row *r = &tab.r[i];
            char p[32], u[64];
            snprintf(p, sizeof p, isfinite(r->paper) ? "%.4g %s" : "-", r->paper, r->unit);
            if (isfinite(r->ours)) {
                snprintf(u, sizeof u, "%.4g %s", r->ours, r->unit);
            } else {
                snprintf(u, sizeof u, "%.60s", r->ours_text[0] ? r->ours_text : "-");
            }
            fprintf(stderr, "%-10s %-62.62s %10s %12s  %s\n", r->case_id, r->quantity, p, u,
                    r->verdict);
        }
        fprintf(stderr, "\nthe reasons: %s/run_summary.csv (note column)\n", o.outdir);
    }
    if (o.json) {
        cli_json_print(j, stdout);
    }
    cli_json_free(j);
    return failures ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}

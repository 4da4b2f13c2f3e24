/* SPDX-License-Identifier: MIT */
/* leapflap optimize: design optimisation on NLopt (library: src/optim). Free
 * configuration keys within bounds (sweep's --vary syntax and checks), the
 * objective and constraints read from the JSON of `leapflap fly` for each
 * design, local or global algorithms, a multistart from the sweep engine's
 * Latin hypercube on OpenMP threads, a journal of every evaluation that
 * survives kill -9 and is replayed on a re-run, a convergence figure and the
 * best design as an INI file. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <omp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "flight_out.h"
#include "json.h"
#include "leapflap/model.h"
#include "leapflap/optim.h"
#include "leapflap/sweep.h"
#include "outfile.h"
#include "plot.h"

#define MAX_FREE LF_SWEEP_MAX_AXES
#define MAX_REQ 32
#define MAX_TRACES 12
#define JOURNAL "journal.jsonl"
#define JOURNAL_MAGIC "leapflap optimize journal"

static const char k_usage[] =
    "usage: leapflap optimize --free SECTION.KEY=LO:HI [--free ...]\n"
    "                         (--minimize METRIC | --maximize METRIC) [--require EXPR ...]\n"
    "                         [--algorithm NAME] [--max-evals N] [--max-failures N]\n"
    "                         [--starts N] [--seed S]\n"
    "                         [--threads N] [--xtol X] [--ftol X] [--ctol X] [--command fly]\n"
    "                         [common options]\n"
    "\n"
    "Optimises a design with NLopt: each evaluation is one run of `leapflap fly` (the\n"
    "configured model with the free keys set; the evaluated command, the only one so far)\n"
    "and the objective and constraints are numbers of that run's JSON (`leapflap fly --json`).\n"
    "\n"
    "Problem:\n"
    "  --free KEY=LO:HI       a free variable: any real-valued configuration key, in the unit\n"
    "                         as spelled (wing.theta_a_deg [deg], spring.stiffness_Nm_per_radian\n"
    "                         [N*m/rad], leg.crank_mm [mm], ...), LO < HI, both allowed for\n"
    "                         the key (the checks of sweep's --vary); up to 8 keys\n"
    "  --minimize METRIC      the objective: a number of the run's JSON by its dotted path,\n"
    "  --maximize METRIC      e.g. max_height_m, flight_time_s, steady.climb_rate_m_s,\n"
    "                         leap.liftoff_speed_m_s, leap.peak_leg_force_N, energy.final_J\n"
    "  --require EXPR         a constraint (repeatable, up to 32): METRIC OP VALUE with OP one\n"
    "                         of <= >= < > ==, e.g. 'leap.peak_leg_force_N<=150'; a boolean\n"
    "                         METRIC alone ('steady.reached') or METRIC==true|false. The\n"
    "                         optimiser sees (METRIC - VALUE) / SCALE, SCALE = |VALUE| (1 for\n"
    "                         0) or given as EXPR@SCALE ('steady.climb_rate_m_s>=0@0.1')\n"
    "  --command fly          the command whose JSON is evaluated (fly, the default and only)\n"
    "\n"
    "Algorithm:\n"
    "  --algorithm NAME       cobyla (local, constraints; the default), bobyqa (local, bounds;\n"
    "                         constraints by augmented Lagrangian), isres (global, constraints),\n"
    "                         crs2, mlsl (global; constraints by augmented Lagrangian)\n"
    "  --max-evals N          evaluations per start (default 100; NLopt may do a few more)\n"
    "  --max-failures N       stop a start after N failed evaluations (default 0: never)\n"
    "  --starts N             multistart: start 1 from the configured values (the middle of\n"
    "                         a range that does not hold them), starts 2..N from a Latin\n"
    "                         hypercube of the ranges (the sweep engine's, from --seed);\n"
    "                         the starts run in parallel, the best feasible one wins\n"
    "  --seed S               seed of the hypercube and of the stochastic algorithms (start k\n"
    "                         runs with a hash of S and k; default 1)\n"
    "  --threads N            OpenMP threads for the starts (default: all cores); the result is\n"
    "                         the same whatever the number\n"
    "  --xtol X               stop when a step is below X of each range (default 1e-4; 0 off)\n"
    "  --ftol X               stop when f changes by less than X relative (default 0: off)\n"
    "  --ctol X               a constraint counts as met within X (in its scaled units,\n"
    "                         default 1e-6)\n"
    "\n"
    "Files in --out DIR: journal.jsonl (one JSON line per evaluation, appended and flushed:\n"
    "start, eval, x, status, f, objective, c, feasible, violation, note or reason), best.ini\n"
    "(the configured model with the best free values: `leapflap fly --config DIR/best.ini`),\n"
    "convergence.svg (best objective so far against evaluations, per start).\n"
    "Resume: a run killed at any moment and started again with the same problem and --out\n"
    "replays the recorded evaluations (matched by x bit for bit) instead of recomputing them\n"
    "and reaches the same result; a journal of another problem is refused.\n"
    "A failed evaluation (the run fails, a metric is null or not finite) is infeasible, with\n"
    "its reason in the journal. Exit 0 with a feasible design; 1 when no evaluation met every\n"
    "constraint (the constraints never met are named) or every evaluation failed; 2 for bad\n"
    "input (unknown key or metric: the valid names are listed).\n"
    "--json prints {command, evaluated_command, algorithm, objective, free, constraints,\n"
    "feasible, evaluations, replayed, failed, starts, files} on stdout. Progress on stderr.\n"
    "\n";

enum { OP_TRUE, OP_FALSE, OP_LE, OP_GE, OP_LT, OP_GT, OP_EQ };

typedef struct freevar {
    char name[160], section[64], key[96];
    double lo, hi, base;
} freevar;

typedef struct requirement {
    const char *text;
    char path[200];
    int op;
    double rhs, scale;
} requirement;

typedef struct replay {
    double x[MAX_FREE];
    lf_status status;
    double f;
    double c[MAX_REQ];
    char *msg;
} replay;

typedef struct trace {
    double *x, *y;
    long n, cap;
} trace;

typedef struct opt_ctx {
    cli_opts o;
    /* options */
    const char *free_spec[MAX_FREE + 1];
    int nfree;
    const char *metric;
    int maximize;
    const char *req_text[MAX_REQ + 1];
    int nreq;
    lf_opt_settings s;
    int starts;
    double ctol;
    /* problem */
    lf_model *base;
    lf_config cfg;
    freevar fv[MAX_FREE];
    requirement rq[MAX_REQ];
    lf_sweep *sweep;
    char hash[17];
    /* journal */
    replay *rp;
    long nrp;
    FILE *journal;
    int journal_failed;
    /* progress and traces (the observer runs one at a time) */
    long done, cached, failed;
    double t0, last_print, best_obj;
    int have_best;
    trace tr[LF_OPT_MAX_STARTS];
    int have_baseline, baseline_feasible;
    double baseline_obj;
} opt_ctx;

/* ---- small helpers --------------------------------------------------------- */

static int parse_long(const char *opt, const char *v, long lo, long hi, long *out)
{
    char *e = NULL;
    errno = 0;
    long n = strtol(v, &e, 10);
    if (e == v || *e != '\0' || errno == ERANGE || n < lo || n > hi) {
        cli_error("optimize", "%s %s: expected a whole number from %ld to %ld", opt, v, lo, hi);
        return -1;
    }
    *out = n;
    return 0;
}

static int parse_nonneg(const char *opt, const char *v, double *out)
{
    if (cli_parse_double("optimize", opt, v, out) != 0) {
        return -1;
    }
    if (!(*out >= 0.0) || !isfinite(*out)) {
        cli_error("optimize", "%s %s: expected a finite number >= 0", opt, v);
        return -1;
    }
    return 0;
}

static uint64_t fnv1a(uint64_t h, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h ^= (unsigned char)s[i];
        h *= UINT64_C(0x100000001b3);
    }
    return h;
}

/* A JSON string literal of s into the stream. */
static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\') {
            fputc('\\', f);
            fputc(*p, f);
        } else if (*p < 0x20) {
            fprintf(f, "\\u%04x", *p);
        } else {
            fputc(*p, f);
        }
    }
    fputc('"', f);
}

/* A number that reads back to the same double (journal: replay by bits). */
static void json_number(FILE *f, double v)
{
    if (isfinite(v)) {
        char b[40];
        lf_format_double(v, b, sizeof b);
        fputs(b, f);
    } else {
        fputs("null", f);
    }
}

/* ---- arguments ----------------------------------------------------------------- */

static int parse_args(opt_ctx *q, int argc, char **argv)
{
    const char *cmd = "optimize";
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        int r = cli_common_opt(argc, argv, &i, &q->o);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r > 0) {
            continue;
        }
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(k_usage, stdout);
            fputs(cli_common_help, stdout);
            return -1;
        }
        long n = 0;
        if ((r = cli_opt_value(argc, argv, &i, "--free", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (q->nfree >= MAX_FREE) {
                cli_error(cmd, "at most %d --free keys", MAX_FREE);
                return CLI_EXIT_USAGE;
            }
            q->free_spec[q->nfree++] = v;
        } else if ((r = cli_opt_value(argc, argv, &i, "--minimize", &v)) != 0 ||
                   (r = cli_opt_value(argc, argv, &i, "--maximize", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (q->metric) {
                cli_error(cmd, "give one objective (--minimize or --maximize), not two");
                return CLI_EXIT_USAGE;
            }
            q->metric = v;
            q->maximize = strncmp(a, "--maximize", 10) == 0;
        } else if ((r = cli_opt_value(argc, argv, &i, "--require", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (q->nreq >= MAX_REQ) {
                cli_error(cmd, "at most %d --require constraints", MAX_REQ);
                return CLI_EXIT_USAGE;
            }
            q->req_text[q->nreq++] = v;
        } else if ((r = cli_opt_value(argc, argv, &i, "--algorithm", &v)) != 0) {
            lf_error err;
            if (r < 0 || lf_opt_algorithm_parse(v, &q->s.algorithm, &err) != LF_OK) {
                if (r > 0) {
                    cli_error(cmd, "--algorithm: %s", err.msg);
                }
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--max-evals", &v)) != 0) {
            if (r < 0 || parse_long("--max-evals", v, 1, 100000000L, &q->s.max_evals)) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--starts", &v)) != 0) {
            if (r < 0 || parse_long("--starts", v, 1, LF_OPT_MAX_STARTS, &n)) {
                return CLI_EXIT_USAGE;
            }
            q->starts = (int)n;
        } else if ((r = cli_opt_value(argc, argv, &i, "--threads", &v)) != 0) {
            if (r < 0 || parse_long("--threads", v, 1, 1024, &n)) {
                return CLI_EXIT_USAGE;
            }
            q->s.threads = (int)n;
        } else if ((r = cli_opt_value(argc, argv, &i, "--seed", &v)) != 0) {
            char *e = NULL;
            errno = 0;
            unsigned long long sd = r > 0 ? strtoull(v, &e, 10) : 0;
            if (r < 0 || e == v || *e != '\0' || errno == ERANGE || v[0] == '-') {
                if (r > 0) {
                    cli_error(cmd, "--seed %s: expected an unsigned whole number", v);
                }
                return CLI_EXIT_USAGE;
            }
            q->s.seed = (uint64_t)sd;
        } else if ((r = cli_opt_value(argc, argv, &i, "--max-failures", &v)) != 0) {
            if (r < 0 || parse_long("--max-failures", v, 0, 100000000L, &q->s.max_failures)) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--xtol", &v)) != 0) {
            if (r < 0 || parse_nonneg("--xtol", v, &q->s.xtol)) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--ftol", &v)) != 0) {
            if (r < 0 || parse_nonneg("--ftol", v, &q->s.ftol_rel)) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--ctol", &v)) != 0) {
            if (r < 0 || parse_nonneg("--ctol", v, &q->ctol)) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--command", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (strcmp(v, "fly") != 0) {
                cli_error(cmd,
                          "--command %s: the evaluated command is fly (its JSON: leapflap "
                          "fly --json); no other is available",
                          v);
                return CLI_EXIT_USAGE;
            }
        } else {
            cli_error(cmd, "unknown option '%s' (see leapflap optimize --help)", a);
            return CLI_EXIT_USAGE;
        }
    }
    if (q->nfree == 0) {
        cli_error(cmd, "nothing to optimise: give at least one --free SECTION.KEY=LO:HI (see "
                       "leapflap optimize --help)");
        return CLI_EXIT_USAGE;
    }
    if (!q->metric) {
        cli_error(cmd, "no objective: give --minimize METRIC or --maximize METRIC");
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* ---- free keys ------------------------------------------------------------------ */

/* Names in lines of at most 90 columns after a heading. */
static void print_names(const char *heading, const char *const *names, int n)
{
    fprintf(stderr, "  %s\n   ", heading);
    int col = 3;
    for (int k = 0; k < n; k++) {
        int w = (int)strlen(names[k]) + 1;
        if (col + w > 90 && col > 3) {
            fputs("\n   ", stderr);
            col = 3;
        }
        fprintf(stderr, " %s", names[k]);
        col += w;
    }
    fputc('\n', stderr);
}

/* "unknown key": the real-valued keys of its section, or the sections. */
static void list_keys(const opt_ctx *q, const char *section)
{
    const char *names[512];
    int n = 0, nsec = 0;
    const char *secs[64];
    for (int t = 0; t < q->cfg.nbind; t++) {
        const lf_param_table *tab = q->cfg.table[t];
        for (size_t r = 0; r < tab->nrows; r++) {
            const lf_param *p = &tab->rows[r];
            if (strcmp(p->section, section) == 0 && p->type == LF_PT_DOUBLE && n < 512) {
                names[n++] = p->key;
            }
            int dup = 0;
            for (int k = 0; k < nsec; k++) {
                dup |= strcmp(secs[k], p->section) == 0;
            }
            if (!dup && nsec < 64) {
                secs[nsec++] = p->section;
            }
        }
    }
    char h[160];
    if (n > 0) {
        snprintf(h, sizeof h, "the real-valued keys of [%s] (SI spellings):", section);
        print_names(h, names, n);
    } else {
        snprintf(h, sizeof h, "there is no section [%s]; the sections:", section);
        print_names(h, secs, nsec);
    }
}

/* The sweep's messages name its option and its spellings: say what --free takes. */
static void say_free(char *msg, size_t cap)
{
    static const char *const from[] = {"--vary", "(expected start:stop:count or a,b,c)",
                                       ": start '", ": stop '"};
    static const char *const to[] = {"--free", "(expected LO:HI)", ": LO '", ": HI '"};
    for (size_t r = 0; r < sizeof from / sizeof from[0]; r++) {
        char *p;
        while ((p = strstr(msg, from[r])) != NULL) {
            size_t lf = strlen(from[r]), lt = strlen(to[r]), rest = strlen(p + lf);
            if ((size_t)(p - msg) + lt + rest + 1 > cap) {
                break;
            }
            memmove(p + lt, p + lf, rest + 1);
            memcpy(p, to[r], lt);
        }
    }
}

static int setup_free(opt_ctx *q)
{
    const char *cmd = "optimize";
    lf_error err;
    lf_error_clear(&err);
    if (lf_sweep_create(q->base, &q->sweep, &err) != LF_OK) {
        return cli_fail(cmd, &err);
    }
    for (int k = 0; k < q->nfree; k++) {
        const char *spec = q->free_spec[k];
        freevar *v = &q->fv[k];
        const char *eq = strchr(spec, '=');
        const char *colon = eq ? strchr(eq, ':') : NULL;
        if (!eq || !colon || strchr(colon + 1, ':')) {
            cli_error(cmd,
                      "--free '%s': expected SECTION.KEY=LO:HI, e.g. "
                      "spring.stiffness_Nm_per_radian=1.6:3.5",
                      spec);
            return CLI_EXIT_USAGE;
        }
        if (lf_sweep_add_vary(q->sweep, spec, &err) != LF_OK) {
            say_free(err.msg, sizeof err.msg);
            cli_error(cmd, "%s", err.msg);
            if (err.code == LF_ENOTFOUND) {
                char sec[64] = "";
                const char *dot = strchr(spec, '.');
                size_t n = dot && dot < eq ? (size_t)(dot - spec) : 0;
                if (n > 0 && n < sizeof sec) {
                    memcpy(sec, spec, n);
                    sec[n] = '\0';
                }
                list_keys(q, sec);
            }
            return CLI_EXIT_USAGE;
        }
        snprintf(v->name, sizeof v->name, "%s", lf_sweep_axis_name(q->sweep, k));
        const char *dot = strchr(v->name, '.');
        /* "section.key" as the sweep checked it: both parts fit their buffers */
        size_t ls = (size_t)(dot - v->name), lk = strlen(dot + 1);
        if (ls >= sizeof v->section || lk >= sizeof v->key) {
            cli_error(cmd, "--free %s: the key name is too long", v->name);
            return CLI_EXIT_USAGE;
        }
        memcpy(v->section, v->name, ls);
        v->section[ls] = '\0';
        memcpy(v->key, dot + 1, lk + 1);
        const lf_param *p = lf_config_find(&q->cfg, v->section, v->key, NULL, NULL);
        if (!p || p->type != LF_PT_DOUBLE) {
            cli_error(cmd,
                      "--free %s: a %s key cannot be optimised by a continuous method (use "
                      "leapflap sweep --vary for it)",
                      v->name,
                      p && p->type == LF_PT_INT    ? "whole-number"
                      : p && p->type == LF_PT_BOOL ? "on/off"
                                                   : "choice");
            return CLI_EXIT_USAGE;
        }
        const char *why = "";
        char lo[128], hi[128];
        snprintf(lo, sizeof lo, "%.*s", (int)(colon - eq - 1), eq + 1);
        snprintf(hi, sizeof hi, "%s", colon + 1);
        if (lf_parse_decimal(lo, &v->lo, &why) != LF_OK ||
            lf_parse_decimal(hi, &v->hi, &why) != LF_OK) {
            cli_error(cmd, "--free %s: a bound is %s", spec, why); /* (the sweep parsed both) */
            return CLI_EXIT_USAGE;
        }
        if (!(v->lo < v->hi)) {
            cli_error(cmd, "--free %s: empty range: LO %s must be less than HI %s", v->name, lo,
                      hi);
            return CLI_EXIT_USAGE;
        }
        if (lf_config_get(&q->cfg, v->section, v->key, &v->base, &err) != LF_OK) {
            return cli_fail(cmd, &err);
        }
    }
    /* the hypercube of starts 2..N (also checks every range against its key) */
    long samples = q->starts > 1 ? q->starts - 1 : 1;
    if (lf_sweep_set_lhs(q->sweep, samples, q->s.seed, &err) != LF_OK ||
        lf_sweep_prepare(q->sweep, &err) != LF_OK) {
        say_free(err.msg, sizeof err.msg);
        cli_error(cmd, "%s", err.msg);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* ---- metrics -------------------------------------------------------------------- */

typedef struct schema {
    char (*path)[200];
    cli_json_kind *kind;
    int n, cap;
} schema;

static void collect(const char *path, cli_json_kind kind, void *user)
{
    schema *s = user;
    if (s->n < s->cap) {
        snprintf(s->path[s->n], sizeof s->path[0], "%s", path);
        s->kind[s->n++] = kind;
    }
}

/* The names fly's JSON holds for this model: its builder fed a result in which every
 * quantity exists (lift-off, steady state, carried weight), so none is null. */
static int build_schema(const opt_ctx *q, schema *s)
{
    lf_pipeline_result *r = calloc(1, sizeof *r);
    cli_json *j = r ? cli_json_object() : NULL;
    if (!j) {
        free(r);
        cli_error("optimize", "out of memory listing the metrics");
        return CLI_EXIT_FAIL;
    }
    r->leap_run = q->base->flight.start == LF_START_LEAP;
    r->lifted_off = 1;
    r->flight.steady.reached = 1;
    /* with [control] on, fly's JSON also has the actuators' histories (control.*), so a
     * constraint can keep an actuator off its limits */
    r->flight.control.enabled = q->base->control.enabled;
    r->flight.control.engage_time_s = 0.0;
    cli_fo_json_flight(j, r);
    cli_json_leaves(j, collect, s);
    cli_json_free(j);
    free(r);
    return CLI_EXIT_OK;
}

static cli_json_kind schema_kind(const schema *s, const char *path)
{
    for (int k = 0; k < s->n; k++) {
        if (strcmp(s->path[k], path) == 0) {
            return s->kind[k];
        }
    }
    return LF_JSON_ABSENT;
}

static void list_metrics(const schema *s, int with_bools)
{
    const char *names[256];
    int n = 0;
    for (int k = 0; k < s->n; k++) {
        if (s->kind[k] != LF_JSON_BOOL || with_bools) {
            names[n++] = s->path[k];
        }
    }
    print_names(with_bools ? "the numbers and booleans of `leapflap fly --json` for this "
                             "configuration:"
                           : "the numbers of `leapflap fly --json` for this configuration:",
                names, n);
}

static int parse_requirement(const char *text, const schema *sc, requirement *rq)
{
    const char *cmd = "optimize";
    char buf[256];
    if (strlen(text) >= sizeof buf) {
        cli_error(cmd, "--require: the expression is longer than %zu characters", sizeof buf - 1);
        return CLI_EXIT_USAGE;
    }
    /* without spaces */
    size_t n = 0;
    for (const char *p = text; *p; p++) {
        if (*p != ' ' && *p != '\t') {
            buf[n++] = *p;
        }
    }
    buf[n] = '\0';
    rq->text = text;
    rq->scale = 0.0;
    char *at = strchr(buf, '@');
    if (at) {
        *at = '\0';
        const char *why = "";
        if (lf_parse_decimal(at + 1, &rq->scale, &why) != LF_OK || !(rq->scale > 0)) {
            cli_error(cmd, "--require '%s': the scale after @ must be a number > 0 (%s)", text,
                      at[1] ? (rq->scale > 0 ? why : "not > 0") : "missing");
            return CLI_EXIT_USAGE;
        }
    }
    static const struct {
        const char *s;
        int op;
    } ops[] = {{"<=", OP_LE}, {">=", OP_GE}, {"==", OP_EQ}, {"<", OP_LT}, {">", OP_GT}};
    char *opat = NULL;
    int op = OP_TRUE;
    size_t oplen = 0;
    for (char *p = buf; *p && !opat; p++) {
        for (size_t k = 0; k < sizeof ops / sizeof ops[0]; k++) {
            size_t l = strlen(ops[k].s);
            if (strncmp(p, ops[k].s, l) == 0) {
                opat = p;
                op = ops[k].op;
                oplen = l;
                break;
            }
        }
    }
    char *rhs = opat ? opat + oplen : NULL;
    if (opat) {
        *opat = '\0';
    }
    if (strlen(buf) >= sizeof rq->path || buf[0] == '\0') {
        cli_error(cmd,
                  "--require '%s': expected METRIC OP VALUE (OP one of <= >= < > ==) or a "
                  "boolean METRIC, e.g. 'leap.peak_leg_force_N<=150' or 'steady.reached'",
                  text);
        return CLI_EXIT_USAGE;
    }
    memcpy(rq->path, buf, strlen(buf) + 1); /* fits: checked above */
    cli_json_kind kind = schema_kind(sc, rq->path);
    if (kind == LF_JSON_ABSENT) {
        cli_error(cmd, "--require '%s': unknown metric '%s'", text, rq->path);
        list_metrics(sc, 1);
        return CLI_EXIT_USAGE;
    }
    if (kind == LF_JSON_BOOL) {
        if (!opat) {
            rq->op = OP_TRUE;
        } else if (op == OP_EQ && (strcmp(rhs, "true") == 0 || strcmp(rhs, "false") == 0)) {
            rq->op = strcmp(rhs, "true") == 0 ? OP_TRUE : OP_FALSE;
        } else {
            cli_error(cmd,
                      "--require '%s': %s is a boolean: write '%s', '%s==true' or "
                      "'%s==false'",
                      text, rq->path, rq->path, rq->path, rq->path);
            return CLI_EXIT_USAGE;
        }
        if (at) {
            cli_error(cmd, "--require '%s': a boolean constraint takes no @scale", text);
            return CLI_EXIT_USAGE;
        }
        return CLI_EXIT_OK;
    }
    if (!opat) {
        cli_error(cmd,
                  "--require '%s': %s is a number: compare it, e.g. '%s<=VALUE' (OP one of "
                  "<= >= < > ==)",
                  text, rq->path, rq->path);
        return CLI_EXIT_USAGE;
    }
    const char *why = "";
    if (lf_parse_decimal(rhs, &rq->rhs, &why) != LF_OK) {
        cli_error(cmd, "--require '%s': the value '%s' is %s", text, rhs, rhs[0] ? why : "missing");
        return CLI_EXIT_USAGE;
    }
    rq->op = op;
    if (!(rq->scale > 0)) {
        rq->scale = rq->rhs != 0.0 ? fabs(rq->rhs) : 1.0;
    }
    return CLI_EXIT_OK;
}

static int setup_metrics(opt_ctx *q)
{
    schema sc;
    char paths[256][200];
    cli_json_kind kinds[256];
    sc.path = paths;
    sc.kind = kinds;
    sc.n = 0;
    sc.cap = 256;
    if (build_schema(q, &sc) != CLI_EXIT_OK) {
        return CLI_EXIT_FAIL;
    }
    cli_json_kind k = schema_kind(&sc, q->metric);
    if (k != LF_JSON_NUMBER) {
        cli_error("optimize", "--%s %s: %s", q->maximize ? "maximize" : "minimize", q->metric,
                  k == LF_JSON_BOOL ? "a boolean is not an objective (use it in --require)"
                                    : "unknown metric");
        list_metrics(&sc, 0);
        return CLI_EXIT_USAGE;
    }
    for (int r = 0; r < q->nreq; r++) {
        int rc = parse_requirement(q->req_text[r], &sc, &q->rq[r]);
        if (rc != CLI_EXIT_OK) {
            return rc;
        }
    }
    return CLI_EXIT_OK;
}

/* ---- the evaluator ----------------------------------------------------------------- */

static const char *const k_opname[] = {"", "", "<=", ">=", "<", ">", "=="};

/* Constraint value (<= 0, < 0 or == 0 when met) of requirement rq with the metric @p v. */
static double constraint_value(const requirement *rq, double v)
{
    switch (rq->op) {
    case OP_TRUE: return v != 0.0 ? -1.0 : 1.0;
    case OP_FALSE: return v == 0.0 ? -1.0 : 1.0;
    case OP_LE:
    case OP_LT:
    case OP_EQ: return (v - rq->rhs) / rq->scale;
    case OP_GE:
    case OP_GT:
    default: return (rq->rhs - v) / rq->scale;
    }
}

static int replay_cmp(const void *a, const void *b)
{
    return memcmp(((const replay *)a)->x, ((const replay *)b)->x, MAX_FREE * sizeof(double));
}

static const replay *replay_find(const opt_ctx *q, const double *x)
{
    if (q->nrp == 0) {
        return NULL;
    }
    replay key;
    memset(&key, 0, sizeof key);
    memcpy(key.x, x, (size_t)q->nfree * sizeof *x);
    return bsearch(&key, q->rp, (size_t)q->nrp, sizeof *q->rp, replay_cmp);
}

static lf_status evaluate(const double *x, int n, lf_opt_eval_ctx *ctx, void *user, double *f,
                          double *c, int nc, lf_error *err)
{
    opt_ctx *q = user;
    const replay *rp = replay_find(q, x);
    if (rp) {
        ctx->cached = 1;
        if (rp->status != LF_OK) {
            return lf_error_set(err, rp->status, "%s", rp->msg ? rp->msg : "");
        }
        *f = rp->f;
        memcpy(c, rp->c, (size_t)nc * sizeof *c);
        snprintf(err->msg, sizeof err->msg, "%s", rp->msg ? rp->msg : "");
        return LF_OK;
    }
    lf_model *m = malloc(sizeof *m);
    if (!m) {
        return lf_error_set(err, LF_ENOMEM, "out of memory for the model");
    }
    memcpy(m, q->base, sizeof *m);
    lf_config cfg;
    lf_status st = lf_model_bind(m, &cfg, err);
    for (int i = 0; i < n && st == LF_OK; i++) {
        char text[40], where[200];
        lf_format_double(x[i], text, sizeof text);
        snprintf(where, sizeof where, "--free %s", q->fv[i].name);
        st = lf_config_apply(&cfg, q->fv[i].section, q->fv[i].key, text, where, err);
    }
    lf_pipeline_result r;
    if (st == LF_OK) {
        lf_pipeline_opts po;
        lf_pipeline_opts_default(&po);
        st = lf_pipeline_run(m, &po, &r, err);
    }
    free(m);
    if (st != LF_OK) {
        return st;
    }
    cli_json *j = cli_json_object();
    cli_fo_json_flight(j, &r);
    double v = NAN;
    cli_json_kind k = cli_json_lookup(j, q->metric, &v);
    if (k != LF_JSON_NUMBER) {
        st = lf_error_set(err, LF_EMODEL, "the objective %s is %s in this run (%s)", q->metric,
                          k == LF_JSON_NULL ? "null" : "missing", r.flight.reason);
    } else {
        *f = q->maximize ? -v : v;
    }
    for (int i = 0; i < nc && st == LF_OK; i++) {
        const requirement *rq = &q->rq[i];
        k = cli_json_lookup(j, rq->path, &v);
        if (k != LF_JSON_NUMBER && k != LF_JSON_BOOL) {
            st =
                lf_error_set(err, LF_EMODEL, "constraint '%s': %s is %s in this run (%s)", rq->text,
                             rq->path, k == LF_JSON_NULL ? "null" : "missing", r.flight.reason);
        } else {
            c[i] = constraint_value(rq, v);
        }
    }
    cli_json_free(j);
    if (st == LF_OK) {
        snprintf(err->msg, sizeof err->msg, "%s", r.flight.reason);
    }
    return st;
}

/* ---- the journal -------------------------------------------------------------------- */

/* The identity of the problem: what decides the value of an evaluation (the version,
 * the evaluated command, the free keys, the objective, the constraints and every value
 * of the configured model). Bounds, algorithm and budget may change between runs. */
static int problem_hash(opt_ctx *q)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        return -1;
    }
    fprintf(f, "%s 1\nversion %s\ncommand fly\n", JOURNAL_MAGIC, lf_version());
    for (int k = 0; k < q->nfree; k++) {
        fprintf(f, "free %s.%s\n", q->fv[k].section, q->fv[k].key);
    }
    fprintf(f, "%s %s\n", q->maximize ? "maximize" : "minimize", q->metric);
    for (int k = 0; k < q->nreq; k++) {
        char sc[40], rhs[40];
        lf_format_double(q->rq[k].scale, sc, sizeof sc);
        lf_format_double(q->rq[k].rhs, rhs, sizeof rhs);
        fprintf(f, "require %s %d %s %s\n", q->rq[k].path, q->rq[k].op, rhs, sc);
    }
    lf_status st = lf_config_dump(&q->cfg, f);
    fclose(f);
    if (st != LF_OK || !buf) {
        free(buf);
        return -1;
    }
    snprintf(q->hash, sizeof q->hash, "%016llx",
             (unsigned long long)fnv1a(UINT64_C(0xcbf29ce484222325), buf, len));
    free(buf);
    return 0;
}

static lf_status status_of_token(const char *t)
{
    for (int s = 0; s <= LF_ENOTFOUND; s++) {
        if (strcmp(t, lf_sweep_status_token((lf_status)s)) == 0) {
            return (lf_status)s;
        }
    }
    return LF_EMODEL;
}

/* One record line into the replay table: 0, or -1 when it is not a record of this problem. */
static int read_record(opt_ctx *q, const char *line, replay *e)
{
    cli_json *j = cli_json_parse(line);
    if (!j) {
        return -1;
    }
    memset(e, 0, sizeof *e);
    int rc = -1;
    const char *st = cli_json_get_str(j, "status");
    if (st && cli_json_get_nums(j, "x", e->x, MAX_FREE) == q->nfree) {
        e->status = status_of_token(st);
        const char *msg = cli_json_get_str(j, e->status == LF_OK ? "note" : "reason");
        e->msg = strdup(msg ? msg : "");
        if (e->status != LF_OK) {
            rc = 0;
        } else if (cli_json_lookup(j, "f", &e->f) == LF_JSON_NUMBER &&
                   (q->nreq == 0 || cli_json_get_nums(j, "c", e->c, MAX_REQ) == q->nreq)) {
            rc = 0;
        }
        if (rc != 0 || !e->msg) {
            free(e->msg);
            e->msg = NULL;
            rc = -1;
        }
    }
    cli_json_free(j);
    return rc;
}

/* Read DIR/journal.jsonl if it exists (replay table), cut an incomplete last line
 * (a kill in the middle of a write), then open it for appending. */
static int open_journal(opt_ctx *q)
{
    const char *cmd = "optimize";
    char path[4096];
    cli_path(&q->o, JOURNAL, path, sizeof path);
    FILE *f = fopen(path, "r");
    long good_end = 0, lineno = 0;
    int have_header = 0;
    if (f) {
        char *line = NULL;
        size_t cap = 0;
        ssize_t len;
        long pos = 0;
        while ((len = getline(&line, &cap, f)) > 0) {
            lineno++;
            int complete = line[len - 1] == '\n';
            if (!complete) {
                break; /* cut by a kill: dropped below */
            }
            line[len - 1] = '\0';
            if (!have_header) {
                cli_json *h = cli_json_parse(line);
                const char *magic = h ? cli_json_get_str(h, "journal") : NULL;
                const char *hash = h ? cli_json_get_str(h, "problem") : NULL;
                int ok = magic && strcmp(magic, JOURNAL_MAGIC) == 0 && hash;
                int same = ok && strcmp(hash, q->hash) == 0;
                cli_json_free(h);
                if (!ok || !same) {
                    cli_error(cmd, "%s:1: %s; use another --out or delete the file to start over",
                              path,
                              ok ? "the journal belongs to another problem (other free "
                                   "keys, objective, constraints or configuration)"
                                 : "not a journal of leapflap optimize");
                    free(line);
                    fclose(f);
                    return CLI_EXIT_USAGE;
                }
                have_header = 1;
            } else {
                if (q->nrp % 1024 == 0) {
                    replay *g = realloc(q->rp, (size_t)(q->nrp + 1024) * sizeof *g);
                    if (!g) {
                        cli_error(cmd, "out of memory reading %s", path);
                        free(line);
                        fclose(f);
                        return CLI_EXIT_FAIL;
                    }
                    q->rp = g;
                }
                if (read_record(q, line, &q->rp[q->nrp]) != 0) {
                    cli_error(cmd, "%s:%ld: not an evaluation record of this problem", path,
                              lineno);
                    free(line);
                    fclose(f);
                    return CLI_EXIT_USAGE;
                }
                q->nrp++;
            }
            pos += (long)len;
            good_end = pos;
        }
        free(line);
        fclose(f);
        if (truncate(path, (off_t)good_end) != 0) {
            cli_error(cmd, "%s: cannot cut the incomplete last line: %s", path, strerror(errno));
            return CLI_EXIT_FAIL;
        }
        qsort(q->rp, (size_t)q->nrp, sizeof *q->rp, replay_cmp);
    }
    q->journal = fopen(path, "a");
    if (!q->journal) {
        cli_error(cmd, "%s: cannot open for appending: %s", path, strerror(errno));
        return CLI_EXIT_FAIL;
    }
    if (!have_header) {
        fprintf(q->journal, "{\"journal\":\"%s\",\"problem\":\"%s\",\"version\":\"%s\"}\n",
                JOURNAL_MAGIC, q->hash, lf_version());
        if (fflush(q->journal) != 0) {
            cli_error(cmd, "%s: write failed: %s", path, strerror(errno));
            return CLI_EXIT_FAIL;
        }
    }
    return CLI_EXIT_OK;
}

static void journal_append(opt_ctx *q, const lf_opt_record *r)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        q->journal_failed = 1;
        return;
    }
    fprintf(f, "{\"start\":%d,\"eval\":%ld,\"x\":[", r->start, r->eval);
    for (int i = 0; i < q->nfree; i++) {
        if (i) {
            fputc(',', f);
        }
        json_number(f, r->x[i]);
    }
    fprintf(f, "],\"status\":\"%s\"", lf_sweep_status_token(r->status));
    if (r->status == LF_OK) {
        fputs(",\"f\":", f);
        json_number(f, r->f);
        fputs(",\"objective\":", f);
        json_number(f, q->maximize ? -r->f : r->f);
        fputs(",\"c\":[", f);
        for (int k = 0; k < q->nreq; k++) {
            if (k) {
                fputc(',', f);
            }
            json_number(f, r->c[k]);
        }
        fprintf(f, "],\"feasible\":%s,\"violation\":", r->feasible ? "true" : "false");
        json_number(f, r->max_violation);
        fputs(",\"note\":", f);
    } else {
        fputs(",\"feasible\":false,\"reason\":", f);
    }
    json_string(f, r->msg ? r->msg : "");
    fputs("}\n", f);
    fclose(f);
    if (!buf || fwrite(buf, 1, len, q->journal) != len || fflush(q->journal) != 0) {
        q->journal_failed = 1;
    }
    free(buf);
}

/* ---- observer: journal, traces, progress ----------------------------------------------- */

static void trace_push(trace *t, double x, double y)
{
    if (t->n == t->cap) {
        long cap = t->cap ? 2 * t->cap : 64;
        double *nx = realloc(t->x, (size_t)cap * sizeof *nx);
        if (!nx) {
            return;
        }
        t->x = nx;
        double *ny = realloc(t->y, (size_t)cap * sizeof *ny);
        if (!ny) {
            return;
        }
        t->y = ny;
        t->cap = cap;
    }
    t->x[t->n] = x;
    t->y[t->n] = y;
    t->n++;
}

static void observe(const lf_opt_record *r, void *user)
{
    opt_ctx *q = user;
    if (!r->cached) {
        journal_append(q, r);
    }
    q->done++;
    q->cached += r->cached;
    q->failed += r->status != LF_OK;
    double obj = q->maximize ? -r->f : r->f;
    if (r->start == 0 && r->eval == 0) {
        q->have_baseline = r->status == LF_OK;
        q->baseline_feasible = r->feasible;
        q->baseline_obj = obj;
    }
    if (r->feasible && (!q->have_best || (q->maximize ? obj > q->best_obj : obj < q->best_obj))) {
        q->best_obj = obj;
        q->have_best = 1;
    }
    if (!isnan(r->best_f)) {
        trace_push(&q->tr[r->start], (double)(r->eval + 1), q->maximize ? -r->best_f : r->best_f);
    }
    double now = omp_get_wtime();
    if (!q->o.quiet && now - q->last_print >= 1.0) {
        q->last_print = now;
        char b[40] = "none feasible yet";
        if (q->have_best) {
            lf_format_double(q->best_obj, b, sizeof b);
        }
        fprintf(stderr,
                "leapflap optimize: %ld evaluations (%ld replayed, %ld failed), best %s = %s, "
                "%.0f s\n",
                q->done, q->cached, q->failed, q->metric, b, now - q->t0);
    }
}

/* ---- outputs ------------------------------------------------------------------------ */

static int write_best_ini(opt_ctx *q, const double *x, double obj)
{
    lf_model *m = malloc(sizeof *m);
    if (!m) {
        cli_error("optimize", "out of memory");
        return -1;
    }
    memcpy(m, q->base, sizeof *m);
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    lf_status st = lf_model_bind(m, &cfg, &err);
    for (int i = 0; i < q->nfree && st == LF_OK; i++) {
        char text[40];
        lf_format_double(x[i], text, sizeof text);
        st = lf_config_apply(&cfg, q->fv[i].section, q->fv[i].key, text, "best", &err);
    }
    if (st != LF_OK) {
        free(m);
        cli_error("optimize", "best.ini: %s", err.msg);
        return -1;
    }
    cli_outfile *f = cli_out_open(q->o.outdir, "best.ini");
    if (!f) {
        free(m);
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    char b[40];
    lf_format_double(obj, b, sizeof b);
    fprintf(fp, "; leapflap optimize: the best design found, %s %s = %s (leapflap fly)\n",
            q->maximize ? "maximize" : "minimize", q->metric, b);
    for (int i = 0; i < q->nfree; i++) {
        lf_format_double(x[i], b, sizeof b);
        fprintf(fp, "; free %s = %s (range %g to %g)\n", q->fv[i].name, b, q->fv[i].lo,
                q->fv[i].hi);
    }
    for (int k = 0; k < q->nreq; k++) {
        fprintf(fp, "; require %s\n", q->rq[k].text);
    }
    st = lf_config_dump(&cfg, fp);
    free(m);
    if (st != LF_OK) {
        cli_out_abort(f);
        cli_error("optimize", "best.ini: the configuration could not be written");
        return -1;
    }
    return cli_out_commit(f);
}

static int write_figure(opt_ctx *q)
{
    cli_series s[MAX_TRACES];
    char labels[MAX_TRACES][32];
    int ns = 0;
    for (int j = 0; j < q->starts && ns < MAX_TRACES; j++) {
        if (q->tr[j].n == 0) {
            continue;
        }
        snprintf(labels[ns], sizeof labels[ns], "start %d", j + 1);
        s[ns] = (cli_series){q->tr[j].x, q->tr[j].y, (int)q->tr[j].n, labels[ns],
                             q->tr[j].n == 1 ? 3 : 0};
        ns++;
    }
    if (ns == 0) {
        return 0; /* nothing feasible: no curve to draw */
    }
    char path[4096], ylabel[256], title[300], perr[512] = "";
    cli_path(&q->o, "convergence.svg", path, sizeof path);
    snprintf(ylabel, sizeof ylabel, "best feasible %s so far", q->metric);
    snprintf(title, sizeof title, "leapflap optimize: %s %s, %s",
             q->maximize ? "maximize" : "minimize", q->metric,
             lf_opt_algorithm_name(q->s.algorithm));
    cli_axes ax;
    memset(&ax, 0, sizeof ax);
    ax.title = title;
    ax.xlabel = "evaluation of the start";
    ax.ylabel = ylabel;
    if (cli_plot_lines(path, &ax, s, ns, perr, sizeof perr) != 0) {
        cli_error("optimize", "%s", perr);
        return -1;
    }
    return 1;
}

static const char *req_op_text(const requirement *rq, char *buf, size_t n)
{
    if (rq->op == OP_TRUE || rq->op == OP_FALSE) {
        snprintf(buf, n, "%s == %s", rq->path, rq->op == OP_TRUE ? "true" : "false");
    } else {
        char v[40];
        lf_format_double(rq->rhs, v, sizeof v);
        snprintf(buf, n, "%s %s %s", rq->path, k_opname[rq->op], v);
    }
    return buf;
}

static void print_json(opt_ctx *q, const lf_opt_result *r, const lf_opt_start_result *ps,
                       int wrote_ini, int wrote_fig)
{
    cli_json *j = cli_json_object();
    cli_json_str(j, "command", "optimize");
    cli_json_str(j, "evaluated_command", "fly");
    cli_json_str(j, "algorithm", lf_opt_algorithm_name(q->s.algorithm));
    cli_json *ob = cli_json_child(j, "objective");
    cli_json_str(ob, "metric", q->metric);
    cli_json_str(ob, "sense", q->maximize ? "maximize" : "minimize");
    cli_json_num(ob, "value", r->best_start >= 0 ? (q->maximize ? -r->f : r->f) : NAN);
    if (q->have_baseline) {
        cli_json_num(ob, "baseline", q->baseline_obj);
        cli_json_bool(ob, "baseline_feasible", q->baseline_feasible);
    }
    cli_json_bool(j, "feasible", r->feasible);
    cli_json *fr = cli_json_child(j, "free");
    for (int i = 0; i < q->nfree; i++) {
        cli_json *v = cli_json_child(fr, q->fv[i].name);
        cli_json_num(v, "value", r->x[i]);
        cli_json_num(v, "lo", q->fv[i].lo);
        cli_json_num(v, "hi", q->fv[i].hi);
        cli_json_num(v, "configured", q->fv[i].base);
    }
    cli_json *cs = cli_json_array(j, "constraints");
    for (int k = 0; k < q->nreq; k++) {
        cli_json *c = cli_json_push_object(cs);
        cli_json_str(c, "require", q->rq[k].text);
        cli_json_num(c, "scaled_value", r->best_start >= 0 ? r->c[k] : NAN);
        cli_json_bool(c, "never_met", r->never_met[k]);
    }
    cli_json_int(j, "evaluations", r->nevals);
    cli_json_int(j, "replayed", r->ncached);
    cli_json_int(j, "failed", r->nfailed);
    cli_json_int(j, "best_start", r->best_start + 1);
    cli_json *st = cli_json_array(j, "starts");
    for (int s = 0; s < q->starts; s++) {
        cli_json *e = cli_json_push_object(st);
        cli_json_num_array(e, "x", ps[s].x, q->nfree);
        cli_json_num(e, "objective", ps[s].found ? (q->maximize ? -ps[s].f : ps[s].f) : NAN);
        cli_json_bool(e, "feasible", ps[s].feasible);
        cli_json_int(e, "evaluations", ps[s].nevals);
        cli_json_int(e, "failed", ps[s].nfailed);
        cli_json_str(e, "stop", ps[s].stop);
    }
    cli_json *fl = cli_json_array(j, "files");
    cli_json_push_str(fl, JOURNAL);
    if (wrote_ini) {
        cli_json_push_str(fl, "best.ini");
    }
    if (wrote_fig) {
        cli_json_push_str(fl, "convergence.svg");
    }
    cli_json_print(j, stdout);
    cli_json_free(j);
}

/* ---- the command ------------------------------------------------------------------------ */

static int build_starts(opt_ctx *q, double *x0)
{
    for (int i = 0; i < q->nfree; i++) {
        const freevar *v = &q->fv[i];
        int inside = v->base >= v->lo && v->base <= v->hi;
        x0[i] = inside ? v->base : 0.5 * (v->lo + v->hi);
        if (!inside) {
            cli_info(&q->o, "start 1: %s = %g (the configured %g lies outside %g:%g)", v->name,
                     x0[i], v->base, v->lo, v->hi);
        }
    }
    for (int j = 1; j < q->starts; j++) {
        for (int i = 0; i < q->nfree; i++) {
            char t[64];
            double v = NAN;
            lf_error err;
            if (lf_sweep_case_value(q->sweep, j - 1, i, t, sizeof t, &v, &err) != LF_OK) {
                return cli_fail("optimize", &err);
            }
            x0[(size_t)j * (size_t)q->nfree + (size_t)i] = fmin(fmax(v, q->fv[i].lo), q->fv[i].hi);
        }
    }
    return CLI_EXIT_OK;
}

static int run(opt_ctx *q)
{
    const char *cmd = "optimize";
    lf_error err;
    lf_error_clear(&err);
    q->base = calloc(1, sizeof *q->base);
    if (!q->base) {
        cli_error(cmd, "out of memory");
        return CLI_EXIT_FAIL;
    }
    int rc = cli_fo_load_model(&q->o, q->base, &q->cfg);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if ((rc = setup_free(q)) != CLI_EXIT_OK || (rc = setup_metrics(q)) != CLI_EXIT_OK) {
        return rc;
    }
    if (q->s.algorithm == LF_OPT_MLSL && q->starts > 1) {
        cli_error(cmd, "--algorithm mlsl makes its own starts (a Sobol sequence): give no "
                       "--starts");
        return CLI_EXIT_USAGE;
    }
    if (problem_hash(q) != 0) {
        cli_error(cmd, "out of memory describing the problem");
        return CLI_EXIT_FAIL;
    }
    if (cli_make_outdir(&q->o) != 0) {
        return CLI_EXIT_USAGE;
    }
    if ((rc = open_journal(q)) != CLI_EXIT_OK) {
        return rc;
    }
    double *x0 = calloc((size_t)q->starts * (size_t)q->nfree, sizeof *x0);
    lf_opt_start_result *ps = calloc((size_t)q->starts, sizeof *ps);
    if (!x0 || !ps) {
        free(x0);
        free(ps);
        cli_error(cmd, "out of memory for %d starts", q->starts);
        return CLI_EXIT_FAIL;
    }
    if ((rc = build_starts(q, x0)) != CLI_EXIT_OK) {
        free(x0);
        free(ps);
        return rc;
    }
    double lo[MAX_FREE], hi[MAX_FREE];
    lf_opt_ctype ct[MAX_REQ];
    for (int i = 0; i < q->nfree; i++) {
        lo[i] = q->fv[i].lo;
        hi[i] = q->fv[i].hi;
    }
    for (int k = 0; k < q->nreq; k++) {
        int op = q->rq[k].op;
        ct[k] = op == OP_EQ ? LF_OPT_EQ : (op == OP_LT || op == OP_GT) ? LF_OPT_LT : LF_OPT_LE;
    }
    lf_opt_problem p = {q->nfree, lo, hi, q->nreq, ct, q->ctol, evaluate, q, observe, q};
    int threads = q->s.threads > 0 ? q->s.threads : omp_get_max_threads();
    cli_info(&q->o,
             "%s %s over %d free key%s with %d constraint%s: %s, %d start%s x %ld "
             "evaluations, %d thread%s; journal %s/%s (%ld evaluations to replay)",
             q->maximize ? "maximize" : "minimize", q->metric, q->nfree, q->nfree == 1 ? "" : "s",
             q->nreq, q->nreq == 1 ? "" : "s", lf_opt_algorithm_name(q->s.algorithm), q->starts,
             q->starts == 1 ? "" : "s", q->s.max_evals, threads < q->starts ? threads : q->starts,
             (threads < q->starts ? threads : q->starts) == 1 ? "" : "s", q->o.outdir, JOURNAL,
             q->nrp);
    q->t0 = q->last_print = omp_get_wtime();
    lf_opt_result r;
    lf_status st = lf_opt_run(&p, &q->s, x0, q->starts, &r, ps, &err);
    free(x0);
    fclose(q->journal);
    q->journal = NULL;
    if (st != LF_OK) {
        free(ps);
        return cli_fail(cmd, &err);
    }
    if (q->journal_failed) {
        cli_error(cmd, "%s/%s: writing the journal failed (disk full?)", q->o.outdir, JOURNAL);
        free(ps);
        return CLI_EXIT_FAIL;
    }
    int wrote_ini = 0, wrote_fig = 0;
    double obj = q->maximize ? -r.f : r.f;
    if (r.best_start >= 0 && r.feasible) {
        if (write_best_ini(q, r.x, obj) != 0) {
            free(ps);
            return CLI_EXIT_FAIL;
        }
        wrote_ini = 1;
    }
    if (!q->o.no_figures) {
        wrote_fig = write_figure(q);
        if (wrote_fig < 0) {
            free(ps);
            return CLI_EXIT_FAIL;
        }
    }
    rc = CLI_EXIT_OK;
    char b[40];
    lf_format_double(obj, b, sizeof b);
    if (r.best_start < 0) {
        cli_error(cmd, "every one of the %ld evaluations failed; the last: %s", r.nevals,
                  r.last_failure);
        rc = CLI_EXIT_FAIL;
    } else if (!r.feasible) {
        char t[300];
        int nn = 0;
        for (int k = 0; k < q->nreq; k++) {
            nn += r.never_met[k];
        }
        cli_error(cmd,
                  "no evaluation met every constraint (%ld evaluations, %ld failed):", r.nevals,
                  r.nfailed);
        for (int k = 0; k < q->nreq; k++) {
            if (r.never_met[k]) {
                fprintf(stderr, "  never met: %s\n", req_op_text(&q->rq[k], t, sizeof t));
            }
        }
        if (nn == 0 && r.worst_constraint >= 0) {
            fprintf(stderr,
                    "  each was met by some design, never all at once; the most violated at "
                    "the closest design: %s\n",
                    req_op_text(&q->rq[r.worst_constraint], t, sizeof t));
        }
        if (r.nfailed > 0) {
            fprintf(stderr, "  a failed evaluation: %s\n", r.last_failure);
        }
        rc = CLI_EXIT_FAIL;
    } else {
        cli_info(&q->o,
                 "best %s = %s (start %d of %d, %s), %ld evaluations (%ld replayed, "
                 "%ld failed):",
                 q->metric, b, r.best_start + 1, q->starts, ps[r.best_start].stop, r.nevals,
                 r.ncached, r.nfailed);
        for (int i = 0; i < q->nfree; i++) {
            lf_format_double(r.x[i], b, sizeof b);
            cli_info(&q->o, "  %s = %s", q->fv[i].name, b);
        }
        cli_info(&q->o, "best design: %s/best.ini", q->o.outdir);
    }
    if (q->o.json) {
        print_json(q, &r, ps, wrote_ini, wrote_fig > 0);
    }
    free(ps);
    return rc;
}

int cli_cmd_optimize(int argc, char **argv)
{
    static opt_ctx q;
    memset(&q, 0, sizeof q);
    cli_opts_init(&q.o, "optimize");
    lf_opt_settings_default(&q.s);
    q.s.max_evals = 100;
    q.starts = 1;
    q.ctol = 1e-6;
    int rc = parse_args(&q, argc, argv);
    if (rc < 0) {
        return CLI_EXIT_OK; /* --help */
    }
    if (rc == CLI_EXIT_OK) {
        rc = run(&q);
    }
    if (q.journal) {
        fclose(q.journal);
    }
    for (long k = 0; k < q.nrp; k++) {
        free(q.rp[k].msg);
    }
    free(q.rp);
    for (int j = 0; j < LF_OPT_MAX_STARTS; j++) {
        free(q.tr[j].x);
        free(q.tr[j].y);
    }
    lf_sweep_free(q.sweep);
    free(q.base);
    return rc;
}

/* SPDX-License-Identifier: MIT */
/* leapflap sweep: many cases of a stage or of the whole pipeline over a grid
 * or a Latin hypercube of parameters, on OpenMP threads and MPI ranks,
 * resumable after a kill, one CSV row per case, maps of any outcome. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <omp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/model.h"
#include "leapflap/sweep.h"
#include "outfile.h"
#include "plot.h"
#include "sweep_mpi.h"
#include "sweep_store.h"

#define MAX_MAPS 8
#define MAX_FIGURES 64
#define MAX_MAP_CELLS 250000L      /* values of the two map axes, per map */
#define NSTATUS (LF_ENOTFOUND + 1) /* lf_status values 0 .. LF_ENOTFOUND */
#define MAX_RANKS_REPORTED 1024    /* per-rank counts in the JSON up to this many processes */

static const char k_usage[] =
    "usage: leapflap sweep --vary SECTION.KEY=START:STOP:COUNT [--vary ...] [options]\n"
    "       leapflap sweep --samples N [--seed S] --vary SECTION.KEY=START:STOP [...]\n"
    "       mpirun -np N leapflap sweep ...\n"
    "\n"
    "Runs one case per point of a grid (the Cartesian product of the --vary axes, the last\n"
    "axis varying fastest) or of a Latin hypercube, each case a copy of the configured model\n"
    "with the swept keys overridden, and writes one CSV row per case in case order:\n"
    "  case, the swept values, status, the stage's outcome metrics, message.\n"
    "A failing case is recorded with its status and message and never stops the sweep.\n"
    "\n"
    "Sweep options:\n"
    "  --vary KEY=START:STOP:COUNT  COUNT evenly spaced values, both ends included, in the\n"
    "                         key's unit as spelled: wing.frequency_hz [Hz], wing.theta_a_deg\n"
    "                         [deg] (or theta_a_rad [rad]), leg.crank_mm [mm] (or _m [m]), ...\n"
    "  --vary KEY=A,B,C       the listed values (numbers, or choices such as on,off)\n"
    "                         (repeat --vary for up to 8 axes; keys: `leapflap config dump`)\n"
    "  --samples N            Latin-hypercube sampling of N cases instead of a grid; then\n"
    "                         each axis is an interval KEY=START:STOP or a list\n"
    "  --seed S               seed of the Latin hypercube (unsigned 64-bit, default 1)\n"
    "  --stage NAME           what each case runs: aero (wings in a steady stream), leap,\n"
    "                         flight (from [flight]'s start state), full (leap -> flight,\n"
    "                         the default)\n"
    "  --threads N            OpenMP threads per process (default: the cores available to\n"
    "                         the process divided by the processes of the job on this machine)\n"
    "  --chunk N              cases per chunk file, 1..1000000 (default: about 1/64 of the\n"
    "                         cases, at least 1 and at most 256);\n"
    "                         a resumed sweep keeps the chunk size of its manifest\n"
    "  --map METRIC           heat map (SVG) of METRIC over the first two axes with more than\n"
    "                         one value (one map per value of further axes; grid only);\n"
    "                         repeatable; default: the stage's headline metric\n"
    "\n"
    "Output in --out DIR: sweep.csv (all rows), sweep.manifest (identity of the sweep),\n"
    "chunks/ (the rows as computed), map_METRIC.svg. A sweep killed at any moment and run\n"
    "again with the same --out continues where it stopped and ends with the same sweep.csv;\n"
    "a --out holding a different sweep is refused, and so is a --out another sweep is\n"
    "working in (sweep.lock). Each chunk ends with the CRC-32 of its rows: a damaged chunk\n"
    "is computed again, with a note. The file is byte-identical whatever the\n"
    "number of threads or MPI processes. Progress (cases done, rate, time left) on stderr.\n"
    "--json prints {cases, ok, failed, computed, resumed, csv, ...} on stdout.\n"
    "Under mpirun the processes share the chunks through claim files in --out (a directory\n"
    "every process sees); with --threads > 1 per process use mpirun --bind-to none.\n"
    "\n";

typedef struct map_plan {
    const char *metric;
    int mi;    /* metric index */
    double *z; /* value per case (NaN: failed or undefined) */
} map_plan;

typedef struct sweep_ctx {
    cli_opts o;
    cli_par par;
    lf_sweep_stage stage;
    const char *vary[LF_SWEEP_MAX_AXES + 1];
    int nvary;
    long samples;
    uint64_t seed;
    int threads;
    long chunk;
    map_plan maps[MAX_MAPS];
    int nmaps;
    /* derived */
    lf_model model;
    lf_config cfg;
    lf_case_eval ev;
    lf_sweep *s;
    char *header;
    int xa, ya; /* map axes */
    long stride[LF_SWEEP_MAX_AXES];
    double per_rank[2 * MAX_RANKS_REPORTED]; /* cases and busy seconds of each process */
    /* merge statistics */
    long n_ok, n_failed;
    long by_status[NSTATUS];
} sweep_ctx;

static int parse_long(const char *cmd, const char *opt, const char *v, long lo, long hi, long *out)
{
    char *e = NULL;
    errno = 0;
    long n = strtol(v, &e, 10);
    if (e == v || *e != '\0' || errno == ERANGE || n < lo || n > hi) {
        cli_error(cmd, "%s %s: expected a whole number from %ld to %ld", opt, v, lo, hi);
        return -1;
    }
    *out = n;
    return 0;
}

static int parse_args(sweep_ctx *c, int argc, char **argv)
{
    const char *cmd = c->o.cmd;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        int r = cli_common_opt(argc, argv, &i, &c->o);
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
        if ((r = cli_opt_value(argc, argv, &i, "--vary", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (c->nvary >= LF_SWEEP_MAX_AXES) {
                cli_error(cmd, "at most %d --vary axes", LF_SWEEP_MAX_AXES);
                return CLI_EXIT_USAGE;
            }
            c->vary[c->nvary++] = v;
        } else if ((r = cli_opt_value(argc, argv, &i, "--samples", &v)) != 0) {
            if (r < 0 || parse_long(cmd, "--samples", v, 1, LF_SWEEP_MAX_CASES, &c->samples)) {
                return CLI_EXIT_USAGE;
            }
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
            c->seed = (uint64_t)sd;
        } else if ((r = cli_opt_value(argc, argv, &i, "--threads", &v)) != 0) {
            if (r < 0 || parse_long(cmd, "--threads", v, 1, 1024, &n)) {
                return CLI_EXIT_USAGE;
            }
            c->threads = (int)n;
        } else if ((r = cli_opt_value(argc, argv, &i, "--chunk", &v)) != 0) {
            if (r < 0 || parse_long(cmd, "--chunk", v, 1, CLI_STORE_MAX_CHUNK, &c->chunk)) {
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--stage", &v)) != 0) {
            lf_error err;
            if (r < 0 || lf_sweep_stage_parse(v, &c->stage, &err) != LF_OK) {
                if (r > 0) {
                    cli_error(cmd, "%s", err.msg);
                }
                return CLI_EXIT_USAGE;
            }
        } else if ((r = cli_opt_value(argc, argv, &i, "--map", &v)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (c->nmaps >= MAX_MAPS) {
                cli_error(cmd, "at most %d --map options", MAX_MAPS);
                return CLI_EXIT_USAGE;
            }
            c->maps[c->nmaps++].metric = v;
        } else {
            cli_error(cmd, "unknown option '%s' (see leapflap sweep --help)", a);
            return CLI_EXIT_USAGE;
        }
    }
    if (c->nvary == 0) {
        cli_error(cmd, "nothing to vary: give at least one --vary SECTION.KEY=START:STOP:COUNT "
                       "(see leapflap sweep --help)");
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* ---- setup: model, evaluator, definition, maps -------------------------- */

static char *header_text(const lf_sweep *s, const lf_case_eval *ev)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        return NULL;
    }
    lf_sweep_write_header(s, ev, f);
    fclose(f);
    if (buf && len > 0 && buf[len - 1] == '\n') {
        buf[len - 1] = '\0';
    }
    return buf;
}

/* The map axes (first two with more than one value) and their checks. */
static int plan_maps(sweep_ctx *c)
{
    const char *cmd = c->o.cmd;
    int explicit_maps = c->nmaps > 0;
    if (c->o.no_figures) {
        c->nmaps = 0;
        return CLI_EXIT_OK;
    }
    c->xa = c->ya = -1;
    int na = lf_sweep_naxes(c->s);
    long slices = 1;
    for (int a = 0; a < na; a++) {
        long n = lf_sweep_axis_count(c->s, a);
        if (n > 1 && c->xa < 0) {
            c->xa = a;
        } else if (n > 1 && c->ya < 0) {
            c->ya = a;
        } else if (n > 1) {
            slices *= n;
        }
    }
    const char *why = NULL;
    if (lf_sweep_is_lhs(c->s)) {
        why = "a map needs a grid sweep (not --samples)";
    } else if (c->ya < 0) {
        why = "a map needs two axes with more than one value";
    } else if (!lf_sweep_axis_numeric(c->s, c->xa) || !lf_sweep_axis_numeric(c->s, c->ya)) {
        why = "a map needs numeric axes";
    } else if (slices * (explicit_maps ? c->nmaps : 1) > MAX_FIGURES) {
        why = "the further axes would give more than 64 maps";
    } else if (lf_sweep_axis_count(c->s, c->xa) * lf_sweep_axis_count(c->s, c->ya) >
               MAX_MAP_CELLS) {
        /* the values are held in memory for every case: an honest maximum, not gigabytes */
        why = "a map has at most 250000 cells (e.g. 500 x 500 values of its two axes)";
    }
    if (why) {
        if (explicit_maps) {
            cli_error(cmd, "--map %s: %s", c->maps[0].metric, why);
            return CLI_EXIT_USAGE;
        }
        c->nmaps = 0; /* no default map for this sweep */
        return CLI_EXIT_OK;
    }
    if (!explicit_maps) {
        c->maps[0].metric = c->ev.metrics[c->ev.headline];
        c->nmaps = 1;
    }
    for (int m = 0; m < c->nmaps; m++) {
        c->maps[m].mi = -1;
        for (int k = 0; k < c->ev.nmetrics; k++) {
            if (strcmp(c->ev.metrics[k], c->maps[m].metric) == 0) {
                c->maps[m].mi = k;
            }
        }
        if (c->maps[m].mi < 0) {
            cli_error(cmd,
                      "--map %s: not a metric of --stage %s (its metrics: see "
                      "docs/sweep.md or the header of sweep.csv)",
                      c->maps[m].metric, c->ev.stage);
            return CLI_EXIT_USAGE;
        }
    }
    /* axes must be monotonic for a map */
    for (int k = 0; k < 2; k++) {
        int a = k ? c->ya : c->xa;
        long n = lf_sweep_axis_count(c->s, a), stride = c->stride[a];
        double prev = 0, dir = 0;
        for (long j = 0; j < n; j++) {
            double v = 0;
            char t[64];
            lf_sweep_case_value(c->s, j * stride, a, t, sizeof t, &v, NULL);
            if (j > 0) {
                double d = v > prev ? 1 : -1;
                if (v == prev || (dir != 0 && d != dir)) {
                    cli_error(cmd,
                              "--map: the values of %s are not in increasing or "
                              "decreasing order",
                              lf_sweep_axis_name(c->s, a));
                    return CLI_EXIT_USAGE;
                }
                dir = d;
            }
            prev = v;
        }
    }
    long n = lf_sweep_ncases(c->s);
    for (int m = 0; m < c->nmaps; m++) {
        c->maps[m].z = malloc((size_t)n * sizeof(double));
        if (!c->maps[m].z) {
            cli_error(cmd, "out of memory for the maps of %ld cases", n);
            return CLI_EXIT_FAIL;
        }
        for (long i = 0; i < n; i++) {
            c->maps[m].z[i] = NAN;
        }
    }
    return CLI_EXIT_OK;
}

static int setup(sweep_ctx *c)
{
    const char *cmd = c->o.cmd;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&c->model, &c->cfg, &err) != LF_OK) {
        return cli_fail(cmd, &err);
    }
    int rc = cli_load_config(&c->cfg, &c->o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (lf_sweep_stage_eval(c->stage, &c->ev, &err) != LF_OK) {
        cli_error(cmd, "%s", err.msg);
        return CLI_EXIT_USAGE;
    }
    if (lf_sweep_create(&c->model, &c->s, &err) != LF_OK) {
        return cli_fail(cmd, &err);
    }
    for (int k = 0; k < c->nvary; k++) {
        if (lf_sweep_add_vary(c->s, c->vary[k], &err) != LF_OK) {
            cli_error(cmd, "%s", err.msg);
            return CLI_EXIT_USAGE;
        }
    }
    if (c->samples > 0 && lf_sweep_set_lhs(c->s, c->samples, c->seed, &err) != LF_OK) {
        cli_error(cmd, "%s", err.msg);
        return CLI_EXIT_USAGE;
    }
    if (lf_sweep_prepare(c->s, &err) != LF_OK) {
        cli_error(cmd, "%s", err.msg);
        return cli_exit_for(err.code);
    }
    long stride = 1;
    for (int a = lf_sweep_naxes(c->s) - 1; a >= 0; a--) {
        c->stride[a] = stride;
        stride *= lf_sweep_is_lhs(c->s) ? 1 : lf_sweep_axis_count(c->s, a);
    }
    c->header = header_text(c->s, &c->ev);
    if (!c->header) {
        cli_error(cmd, "out of memory");
        return CLI_EXIT_FAIL;
    }
    return plan_maps(c);
}

/* ---- running ------------------------------------------------------------------- */

static double now_s(void)
{
    return omp_get_wtime();
}

static void fmt_duration(double s, char *buf, size_t n)
{
    if (!isfinite(s) || s < 0) {
        snprintf(buf, n, "?");
    } else if (s < 60) {
        snprintf(buf, n, "%.0fs", s);
    } else if (s < 3600) {
        snprintf(buf, n, "%dm %02ds", (int)(s / 60), (int)fmod(s, 60));
    } else {
        snprintf(buf, n, "%dh %02dm", (int)(s / 3600), (int)fmod(s / 60, 60));
    }
}

/* Reports kept for the recent rate: at one report every 2 s or more, the last minute
 * or longer. */
#define PROGRESS_RING 32

typedef struct progress {
    double t0, last;
    long total, before, computed; /* cases: all, done by earlier runs, done in this run */
    double ring_t[PROGRESS_RING]; /* time and cases done at the last reports */
    long ring_done[PROGRESS_RING];
    int ring_n, ring_next;
} progress;

/* Cases in complete chunk files now (all processes), for rank 0's progress. */
static long cases_on_disk(const cli_store *st)
{
    long n = 0;
    for (long k = 0; k < st->nchunks; k++) {
        if (cli_store_chunk_exists(st, k)) {
            long first, count;
            cli_store_chunk_cases(st, k, &first, &count);
            n += count;
        }
    }
    return n;
}

static void report_progress(const sweep_ctx *c, const cli_store *st, progress *p, int final)
{
    double t = now_s();
    if (c->o.quiet || c->par.rank != 0 || (!final && t - p->last < 2.0)) {
        return;
    }
    p->last = t;
    long done = c->par.size > 1 ? cases_on_disk(st) : p->before + p->computed;
    long this_run = done - p->before;
    double rate = t > p->t0 ? (double)this_run / (t - p->t0) : 0;
    /* The time left at the rate of the last reports (a minute or more), not the run's mean:
     * cases often cost more along an axis (higher frequencies fly more steps), and the
     * recent rate follows that. The run's mean until there is a window to measure. */
    double eta_rate = rate;
    if (p->ring_n > 0) {
        int oldest = p->ring_n < PROGRESS_RING ? 0 : p->ring_next;
        double dt = t - p->ring_t[oldest];
        long dn = done - p->ring_done[oldest];
        if (dt >= 10.0 && dn > 0) {
            eta_rate = (double)dn / dt;
        }
    }
    p->ring_t[p->ring_next] = t;
    p->ring_done[p->ring_next] = done;
    p->ring_next = (p->ring_next + 1) % PROGRESS_RING;
    if (p->ring_n < PROGRESS_RING) {
        p->ring_n++;
    }
    char left[32];
    fmt_duration(eta_rate > 0 ? (double)(p->total - done) / eta_rate : NAN, left, sizeof left);
    fprintf(stderr, "leapflap sweep: %ld/%ld cases (%.1f%%), %.1f cases/s, %s left\n", done,
            p->total, 100.0 * (double)done / (double)p->total, rate, left);
}

/* A chunk being computed: its cases are handed out one by one to whichever
 * thread is free, and the thread that finishes its last case writes it. */
typedef struct inflight {
    long k, first, count;
    long next;    /* next case (offset) to hand out */
    long pending; /* cases handed out or not, not yet finished */
    lf_case_result *res;
    double *met;
} inflight;

typedef struct sched {
    inflight *slot;
    int nslots;
    int cur;     /* slot whose cases are being handed out, or -1 */
    long cursor; /* next chunk to try to claim */
    int rc;
    long computed;
} sched;

/* Under the scheduler's lock: the next case to compute (its slot and offset),
 * claiming the next free chunk when the current one is handed out. */
static inflight *next_case(sched *q, const cli_store *st, long *off)
{
    if (q->rc != CLI_EXIT_OK) {
        return NULL;
    }
    if (cli_out_interrupted()) {
        q->rc = CLI_EXIT_FAIL; /* SIGINT/SIGTERM: no new case; main() gives the exit code */
        return NULL;
    }
    if (q->cur < 0 || q->slot[q->cur].next == q->slot[q->cur].count) {
        q->cur = -1;
        int f = 0;
        while (f < q->nslots && q->slot[f].k >= 0) {
            f++; /* a free slot always exists: each thread holds at most one */
        }
        while (f < q->nslots && q->cursor < st->nchunks) {
            long j = q->cursor++;
            if (cli_store_chunk_exists(st, j) || !cli_store_claim(st, j)) {
                continue; /* done before, or another process has it */
            }
            inflight *sl = &q->slot[f];
            sl->k = j;
            cli_store_chunk_cases(st, j, &sl->first, &sl->count);
            sl->next = 0;
            sl->pending = sl->count;
            q->cur = f;
            break;
        }
        if (q->cur < 0) {
            return NULL;
        }
    }
    inflight *sl = &q->slot[q->cur];
    *off = sl->next++;
    return sl;
}

/* Compute every chunk not yet on disk that this process manages to claim,
 * balancing single cases over the threads. */
static int run_chunks(sweep_ctx *c, const cli_store *st, progress *p, long *computed)
{
    size_t nm = (size_t)c->ev.nmetrics, cap = (size_t)st->chunk;
    sched q = {NULL, c->threads + 1, -1, 0, CLI_EXIT_OK, 0};
    q.slot = calloc((size_t)q.nslots, sizeof *q.slot);
    for (int f = 0; q.slot && f < q.nslots; f++) {
        q.slot[f].k = -1;
        q.slot[f].res = malloc(cap * sizeof *q.slot[f].res);
        q.slot[f].met = malloc(cap * (nm ? nm : 1) * sizeof *q.slot[f].met);
        if (!q.slot[f].res || !q.slot[f].met) {
            q.rc = CLI_EXIT_FAIL;
        }
    }
    if (!q.slot || q.rc != CLI_EXIT_OK) {
        cli_error(c->o.cmd, "out of memory for chunks of %ld cases", st->chunk);
        q.rc = CLI_EXIT_FAIL;
    }
#pragma omp parallel num_threads(c->threads) if (q.rc == CLI_EXIT_OK)
    for (;;) {
        long off = 0;
        inflight *sl;
#pragma omp critical(cli_sweep_sched)
        sl = next_case(&q, st, &off);
        if (!sl) {
            break;
        }
        lf_error err;
        lf_status rs = lf_sweep_run(c->s, &c->ev, sl->first + off, 1, 1, &sl->res[off],
                                    sl->met + (size_t)off * nm, &err);
        int last;
#pragma omp critical(cli_sweep_sched)
        {
            last = --sl->pending == 0;
            if (rs != LF_OK && q.rc == CLI_EXIT_OK) {
                q.rc = cli_fail(c->o.cmd, &err);
            }
        }
        if (!last) {
            continue;
        }
        int wrc =
            rs == LF_OK ? cli_store_write_chunk(st, sl->k, c->s, &c->ev, sl->res, sl->met) : -1;
#pragma omp critical(cli_sweep_sched)
        {
            if (wrc != 0 && q.rc == CLI_EXIT_OK) {
                q.rc = CLI_EXIT_FAIL;
            }
            if (wrc == 0) {
                q.computed += sl->count;
                p->computed += sl->count;
                report_progress(c, st, p, 0);
            }
            sl->k = -1; /* the slot is free again */
        }
    }
    *computed = q.computed;
    for (int f = 0; q.slot && f < q.nslots; f++) {
        free(q.slot[f].res);
        free(q.slot[f].met);
    }
    free(q.slot);
    return q.rc;
}

/* Merge callback: statistics and the values of mapped metrics. */
static void on_row(long i, char **fields, int nfields, void *user)
{
    sweep_ctx *c = user;
    int na = lf_sweep_naxes(c->s);
    int si = 1 + na;
    if (nfields < si + 1 + c->ev.nmetrics) {
        return;
    }
    int ok = strcmp(fields[si], "ok") == 0;
    if (ok) {
        c->n_ok++;
    } else {
        c->n_failed++;
    }
    for (int st = 0; st < NSTATUS; st++) {
        if (strcmp(fields[si], lf_sweep_status_token((lf_status)st)) == 0) {
            c->by_status[st]++;
        }
    }
    for (int m = 0; m < c->nmaps; m++) {
        const char *f = fields[si + 1 + c->maps[m].mi];
        c->maps[m].z[i] = (ok && *f) ? strtod(f, NULL) : NAN;
    }
}

/* ---- maps ------------------------------------------------------------------------ */

/* The n values of grid axis a in increasing order; 1 if that reverses the case order. */
static int axis_values(const sweep_ctx *c, int a, double *v, long n)
{
    char text[256];
    for (long j = 0; j < n; j++) {
        lf_sweep_case_value(c->s, j * c->stride[a], a, text, sizeof text, &v[j], NULL);
    }
    if (n < 2 || v[1] > v[0]) {
        return 0;
    }
    for (long j = 0; j < n / 2; j++) {
        double t = v[j];
        v[j] = v[n - 1 - j];
        v[n - 1 - j] = t;
    }
    return 1;
}

static int write_maps(sweep_ctx *c, cli_json *files)
{
    int na = lf_sweep_naxes(c->s);
    long nx = lf_sweep_axis_count(c->s, c->xa), ny = lf_sweep_axis_count(c->s, c->ya);
    double *x = malloc((size_t)nx * sizeof *x), *y = malloc((size_t)ny * sizeof *y);
    double *z = malloc((size_t)(nx * ny) * sizeof *z);
    int rc = 0;
    if (!x || !y || !z) {
        rc = -1;
        goto done;
    }
    /* plot in increasing order of each axis */
    int xrev = axis_values(c, c->xa, x, nx), yrev = axis_values(c, c->ya, y, ny);
    /* the further axes with more than one value make slices */
    long nslices = 1;
    for (int a = 0; a < na; a++) {
        if (a != c->xa && a != c->ya && lf_sweep_axis_count(c->s, a) > 1) {
            nslices *= lf_sweep_axis_count(c->s, a);
        }
    }
    for (int m = 0; m < c->nmaps && rc == 0; m++) {
        for (long sl = 0; sl < nslices && rc == 0; sl++) {
            long base = 0, rest = sl;
            char slice_text[512] = "";
            size_t used = 0;
            for (int a = na - 1; a >= 0; a--) {
                long n = lf_sweep_axis_count(c->s, a);
                if (a == c->xa || a == c->ya || n <= 1) {
                    continue;
                }
                long j = rest % n;
                rest /= n;
                base += j * c->stride[a];
            }
            for (int a = 0; a < na; a++) {
                long n = lf_sweep_axis_count(c->s, a);
                if (a == c->xa || a == c->ya || n <= 1) {
                    continue;
                }
                char t[64];
                lf_sweep_case_value(c->s, base, a, t, sizeof t, NULL, NULL);
                int w = snprintf(slice_text + used, sizeof slice_text - used, "%s%s = %s",
                                 used ? ", " : "", lf_sweep_axis_name(c->s, a), t);
                if (w > 0 && (size_t)w < sizeof slice_text - used) {
                    used += (size_t)w;
                }
            }
            for (long iy = 0; iy < ny; iy++) {
                for (long ix = 0; ix < nx; ix++) {
                    long jx = xrev ? nx - 1 - ix : ix, jy = yrev ? ny - 1 - iy : iy;
                    z[iy * nx + ix] =
                        c->maps[m].z[base + jx * c->stride[c->xa] + jy * c->stride[c->ya]];
                }
            }
            char name[256], path[4400], title[700], perr[512];
            if (nslices > 1) {
                snprintf(name, sizeof name, "map_%s_%ld.svg", c->maps[m].metric, sl);
                snprintf(title, sizeof title, "%s (%s)", c->maps[m].metric, slice_text);
            } else {
                snprintf(name, sizeof name, "map_%s.svg", c->maps[m].metric);
                snprintf(title, sizeof title, "%s", c->maps[m].metric);
            }
            cli_path(&c->o, name, path, sizeof path);
            cli_axes ax;
            memset(&ax, 0, sizeof ax);
            ax.title = title;
            ax.xlabel = lf_sweep_axis_name(c->s, c->xa);
            ax.ylabel = lf_sweep_axis_name(c->s, c->ya);
            if (cli_plot_map(path, &ax, c->maps[m].metric, x, (int)nx, y, (int)ny, z, perr,
                             sizeof perr) != 0) {
                /* a figure that cannot be drawn (e.g. no case succeeded) is reported, the
                 * sweep's results stand */
                cli_info(&c->o, "note: map %s not drawn: %s", name, perr);
                continue;
            }
            cli_json_push_str(files, path);
        }
    }
done:
    if (rc != 0) {
        cli_error(c->o.cmd, "out of memory for the maps");
    }
    free(x);
    free(y);
    free(z);
    return rc;
}

/* ---- the command ------------------------------------------------------------------ */

static int default_threads(void)
{
    if (getenv("OMP_NUM_THREADS")) {
        return omp_get_max_threads();
    }
    int n = omp_get_num_procs() / cli_par_local_size();
    return n < 1 ? 1 : n;
}

/* The summary object (the map files are already in it). */
static void fill_json(const sweep_ctx *c, cli_json *j, const cli_store *st, const char *csv,
                      long computed, long before, double elapsed)
{
    cli_json_str(j, "command", "sweep");
    cli_json_str(j, "stage", c->ev.stage);
    char hash[32];
    snprintf(hash, sizeof hash, "%016llx", (unsigned long long)st->hash);
    cli_json_str(j, "hash", hash);
    cli_json_str(j, "sampling", lf_sweep_is_lhs(c->s) ? "lhs" : "grid");
    cli_json_int(j, "cases", st->ncases);
    cli_json_int(j, "ok", c->n_ok);
    cli_json_int(j, "failed", c->n_failed);
    cli_json *bys = cli_json_child(j, "status_counts");
    for (int s = 0; s < NSTATUS; s++) {
        if (c->by_status[s]) {
            cli_json_int(bys, lf_sweep_status_token((lf_status)s), c->by_status[s]);
        }
    }
    cli_json_int(j, "computed", computed);
    cli_json_int(j, "resumed", before);
    cli_json_int(j, "chunks", st->nchunks);
    cli_json_int(j, "chunk_cases", st->chunk);
    cli_json_int(j, "threads", c->threads);
    cli_json_int(j, "ranks", c->par.size);
    cli_json_num(j, "elapsed_s", elapsed);
    cli_json_num(j, "cases_per_s", elapsed > 0 ? (double)computed / elapsed : 0);
    cli_json_str(j, "csv", csv);
    cli_json *axes = cli_json_array(j, "axes");
    for (int a = 0; a < lf_sweep_naxes(c->s); a++) {
        cli_json_push_str(axes, lf_sweep_axis_name(c->s, a));
    }
    cli_json *mets = cli_json_array(j, "metrics");
    for (int k = 0; k < c->ev.nmetrics; k++) {
        cli_json_push_str(mets, c->ev.metrics[k]);
    }
}

static int run_sweep(sweep_ctx *c)
{
    const char *cmd = c->o.cmd;
    cli_store st;
    memset(&st, 0, sizeof st);
    st.lockfd = -1;
    /* rank 0 prepares the directory; the others wait for its verdict */
    long shared[3] = {CLI_EXIT_OK, 0, 0}; /* exit code, chunk, cases done before */
    int resumed = 0;
    if (c->par.rank == 0) {
        char *def = lf_sweep_definition(c->s, &c->ev);
        int rc =
            !def
                ? CLI_EXIT_FAIL
                : (cli_make_outdir(&c->o) != 0
                       ? CLI_EXIT_USAGE
                       : cli_store_open(&st, cmd, c->o.outdir, lf_sweep_hash(c->s, &c->ev),
                                        lf_sweep_ncases(c->s), c->chunk, def, c->header, &resumed));
        free(def);
        if (rc == CLI_EXIT_OK) {
            cli_store_clean(&st);
            long before = 0;
            /* a new sweep has no chunks yet; a resumed one checks those on disk (a stat for
             * each absent one: millions of chunks take seconds, and an interrupt stops it) */
            for (long k = 0; resumed && k < st.nchunks && !cli_out_interrupted(); k++) {
                if (cli_store_chunk_exists(&st, k) && cli_store_chunk_done(&st, k)) {
                    long first, count;
                    cli_store_chunk_cases(&st, k, &first, &count);
                    before += count;
                }
            }
            shared[1] = st.chunk;
            shared[2] = before;
            if (cli_out_interrupted()) {
                rc = CLI_EXIT_FAIL; /* main() gives the exit code */
            }
        }
        shared[0] = rc;
    }
    cli_par_bcast_long(&c->par, shared, 3);
    if (shared[0] != CLI_EXIT_OK) {
        cli_store_close(&st);
        return (int)shared[0];
    }
    if (c->par.rank != 0) {
        /* the same directory, as rank 0 opened it */
        cli_store_attach(&st, cmd, c->o.outdir, lf_sweep_hash(c->s, &c->ev), lf_sweep_ncases(c->s),
                         shared[1]);
    }
    long before = shared[2];
    if (c->par.rank == 0) {
        if (resumed && c->chunk > 0 && c->chunk != st.chunk) {
            cli_info(&c->o, "resuming with the manifest's chunk size %ld (not --chunk %ld)",
                     st.chunk, c->chunk);
        }
        cli_info(&c->o,
                 "%ld cases (%s, stage %s) in %ld chunks of %ld; %ld done before%s; %d "
                 "thread%s x %d process%s",
                 st.ncases, lf_sweep_is_lhs(c->s) ? "Latin hypercube" : "grid", c->ev.stage,
                 st.nchunks, st.chunk, before, resumed ? " (resumed)" : "", c->threads,
                 c->threads == 1 ? "" : "s", c->par.size, c->par.size == 1 ? "" : "es");
    }
    progress p = {now_s(), now_s(), st.ncases, before, 0, {0}, {0}, 0, 0};
    long computed = 0;
    int rc = run_chunks(c, &st, &p, &computed);
    double mine[2] = {(double)computed, now_s() - p.t0}; /* cases, seconds computing */
    /* a process done early waits here asleep: Open MPI's blocking collectives spin */
    cli_par_barrier(&c->par);
    rc = cli_par_max_int(&c->par, rc);
    int report = c->par.size <= MAX_RANKS_REPORTED;
    if (report) {
        cli_par_gather_double(&c->par, mine, 2, c->per_rank);
    }
    computed = cli_par_sum_long(&c->par, computed);
    if (rc != CLI_EXIT_OK) {
        cli_store_close(&st);
        return rc;
    }
    double elapsed = now_s() - p.t0;
    long result[1] = {CLI_EXIT_OK};
    if (c->par.rank == 0) {
        char csv[4400];
        cli_path(&c->o, "sweep.csv", csv, sizeof csv);
        long missing = 0;
        if (cli_store_merge(&st, c->header, on_row, c, &missing) != 0) {
            result[0] = CLI_EXIT_FAIL;
            if (c->o.json) { /* exit 1 with --json: one object (docs/cli.md) */
                cli_json *j = cli_json_object();
                cli_json_str(j, "command", "sweep");
                cli_json_int(j, "exit_code", CLI_EXIT_FAIL);
                cli_json_int(j, "cases", st.ncases);
                cli_json_int(j, "chunks", st.nchunks);
                cli_json_int(j, "chunks_missing", missing);
                cli_json_str(j, "error",
                             missing ? "chunks are missing, incomplete or damaged: "
                                       "run the same command again"
                                     : "sweep.csv could not be written");
                cli_json_print(j, stdout);
                cli_json_free(j);
            }
        } else {
            cli_store_release(&st);
            p.computed = computed;
            report_progress(c, &st, &p, 1);
            cli_json *j = cli_json_object();
            cli_json *files = cli_json_array(j, "maps");
            if (c->nmaps > 0 && write_maps(c, files) != 0) {
                result[0] = CLI_EXIT_FAIL;
            }
            cli_info(&c->o, "%ld cases: %ld ok, %ld failed; %ld computed now, %ld before -> %s",
                     st.ncases, c->n_ok, c->n_failed, computed, before, csv);
            if (c->o.json && result[0] == CLI_EXIT_OK) {
                fill_json(c, j, &st, csv, computed, before, elapsed);
                if (report) {
                    cli_json *pr = cli_json_array(j, "computed_per_rank");
                    cli_json *br = cli_json_array(j, "busy_s_per_rank");
                    for (int r = 0; r < c->par.size; r++) {
                        cli_json_push_num(pr, c->per_rank[2 * r]);
                        cli_json_push_num(br, c->per_rank[2 * r + 1]);
                    }
                }
                cli_json_print(j, stdout);
            }
            cli_json_free(j);
        }
    }
    cli_par_barrier(&c->par); /* the others wait asleep while rank 0 merges */
    cli_par_bcast_long(&c->par, result, 1);
    cli_store_close(&st);
    return (int)result[0];
}

int cli_cmd_sweep(int argc, char **argv)
{
    sweep_ctx *c = calloc(1, sizeof *c);
    if (!c) {
        fprintf(stderr, "leapflap sweep: error: out of memory\n");
        return CLI_EXIT_FAIL;
    }
    cli_opts_init(&c->o, "sweep");
    c->seed = 1;
    c->stage = LF_SWEEP_STAGE_FULL;
    int rc = parse_args(c, argc, argv);
    if (rc < 0) {
        free(c);
        return CLI_EXIT_OK; /* --help */
    }
    if (rc == CLI_EXIT_OK && cli_par_init(&c->par, c->o.cmd) != 0) {
        rc = CLI_EXIT_USAGE;
    }
    if (rc == CLI_EXIT_OK) {
        if (c->threads <= 0) {
            c->threads = default_threads();
        }
        rc = setup(c);
        /* every process checked the same input; agree before touching files */
        rc = cli_par_max_int(&c->par, rc);
        if (rc == CLI_EXIT_OK) {
            rc = run_sweep(c);
        }
    }
    cli_par_finalize(&c->par);
    for (int m = 0; m < c->nmaps; m++) {
        free(c->maps[m].z);
    }
    free(c->header);
    lf_sweep_free(c->s);
    free(c);
    return rc;
}

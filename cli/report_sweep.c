/* SPDX-License-Identifier: MIT */
/* Report section: maps of a sweep (`leapflap sweep` CSV: case, axes...,
 * status, metrics..., message). Two or more axes on a grid give heat maps
 * of every metric over the first two axes (the others held at their first
 * value); one axis gives line plots; scattered (Latin-hypercube) cases give
 * each metric against each axis. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "report.h"

#define MAX_COLS 64
#define MAX_ROWS 2000000L
#define MAX_MAPS 8

typedef struct sweep_csv {
    int ncol, naxes, nmetrics, status_col;
    char *name[MAX_COLS];
    long nrows, cap;
    double *v; /* nrows x ncol numbers (NaN for empty / non-numeric) */
    int *ok;   /* status "ok" per row */
    long nfail;
    char first_fail[LF_ERROR_MSG_SIZE];
} sweep_csv;

static void csv_free(sweep_csv *c)
{
    for (int i = 0; i < c->ncol; i++) {
        free(c->name[i]);
    }
    free(c->v);
    free(c->ok);
    memset(c, 0, sizeof *c);
}

/* Split one CSV line into fields (quotes honoured, "" is a quote); fields are
 * written into @p buf; returns the field count. */
static int split(const char *line, char *buf, size_t n, char **f, int maxf)
{
    int k = 0;
    size_t o = 0;
    const char *p = line;
    while (k < maxf) {
        f[k++] = buf + o;
        int q = 0;
        if (*p == '"') {
            q = 1;
            p++;
        }
        while (*p) {
            if (q && *p == '"') {
                if (p[1] == '"') {
                    p++;
                } else {
                    q = 0;
                    p++;
                    continue;
                }
            } else if (!q && (*p == ',' || *p == '\n' || *p == '\r')) {
                break;
            }
            if (o + 1 < n) {
                buf[o++] = *p;
            }
            p++;
        }
        if (o < n) {
            buf[o++] = '\0';
        }
        if (*p != ',') {
            break;
        }
        p++;
    }
    return k;
}

/* Read the sweep CSV at @p path: the header must be case, <axes>, status,
 * <metrics>, message; every row must have as many fields as the header, on
 * one line; at least one row. -1 with the reason (naming the path) in err. */
static int csv_read(const char *path, sweep_csv *c, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    FILE *fp = fopen(path, "r");
    if (!fp) {
        snprintf(err, errlen, "cannot read the sweep %.300s: %s", path, strerror(errno));
        return -1;
    }
    size_t lcap = 1 << 16;
    char *line = malloc(lcap), *buf = malloc(lcap);
    char *f[MAX_COLS + 1];
    int rc = -1;
    long lineno = 1;
    if (!line || !buf) {
        snprintf(err, errlen, "out of memory reading %.300s", path);
        goto done;
    }
    errno = 0;
    if (!fgets(line, (int)lcap, fp)) {
        if (ferror(fp)) {
            snprintf(err, errlen, "cannot read the sweep %.300s: %s", path,
                     strerror(errno ? errno : EIO));
        } else {
            snprintf(err, errlen, "the sweep %.300s is empty (no header line)", path);
        }
        goto done;
    }
    if (!strchr(line, '\n') && !feof(fp)) {
        snprintf(err, errlen,
                 "%.300s is not a leapflap sweep CSV (its first line is longer than %zu bytes)",
                 path, lcap - 2);
        goto done;
    }
    c->ncol = split(line, buf, lcap, f, MAX_COLS + 1);
    if (c->ncol > MAX_COLS) {
        snprintf(err, errlen, "the sweep %.300s has more than %d columns", path, MAX_COLS);
        c->ncol = 0;
        goto done;
    }
    c->status_col = -1;
    for (int i = 0; i < c->ncol; i++) {
        c->name[i] = strdup(f[i]);
        if (!c->name[i]) {
            snprintf(err, errlen, "out of memory reading %.300s", path);
            goto done;
        }
        if (strcmp(f[i], "status") == 0 && c->status_col < 0) {
            c->status_col = i;
        }
    }
    if (c->ncol < 4 || strcmp(c->name[0], "case") != 0 || c->status_col < 2 ||
        strcmp(c->name[c->ncol - 1], "message") != 0) {
        snprintf(err, errlen,
                 "%.300s is not a leapflap sweep CSV (expected the header case, <axes>, status, "
                 "<metrics>, message)",
                 path);
        goto done;
    }
    c->naxes = c->status_col - 1;
    c->nmetrics = c->ncol - c->status_col - 2;
    while (errno = 0, fgets(line, (int)lcap, fp)) {
        lineno++;
        if (!strchr(line, '\n') && !feof(fp)) {
            snprintf(err, errlen, "line %ld of the sweep %.300s is longer than %zu bytes", lineno,
                     path, lcap - 2);
            goto done;
        }
        if (line[0] == '\n' || line[0] == '\0' || strcmp(line, "\r\n") == 0) {
            continue;
        }
        if (c->nrows >= MAX_ROWS) {
            snprintf(err, errlen, "%.300s has more than %ld rows", path, MAX_ROWS);
            goto done;
        }
        if (c->nrows == c->cap) {
            long cap = c->cap ? 2 * c->cap : 1024;
            double *v = realloc(c->v, (size_t)cap * (size_t)c->ncol * sizeof *v);
            int *ok = v ? realloc(c->ok, (size_t)cap * sizeof *ok) : NULL;
            if (v) {
                c->v = v;
            }
            if (!v || !ok) {
                snprintf(err, errlen, "out of memory reading %.300s", path);
                goto done;
            }
            c->ok = ok;
            c->cap = cap;
        }
        int nf = split(line, buf, lcap, f, MAX_COLS + 1);
        if (nf != c->ncol) {
            snprintf(err, errlen,
                     "line %ld of the sweep %.300s has %d fields, its header %d (a cut-off or "
                     "edited file?)",
                     lineno, path, nf, c->ncol);
            goto done;
        }
        double *row = c->v + (size_t)c->nrows * (size_t)c->ncol;
        for (int i = 0; i < c->ncol; i++) {
            row[i] = NAN;
            if (f[i][0]) {
                char *e = NULL;
                double x = strtod(f[i], &e);
                if (e && *e == '\0' && isfinite(x)) {
                    row[i] = x;
                }
            }
        }
        int ok = strcmp(f[c->status_col], "ok") == 0;
        c->ok[c->nrows] = ok;
        if (!ok) {
            if (c->nfail == 0) {
                snprintf(c->first_fail, sizeof c->first_fail, "case %s: %.400s", f[0],
                         f[c->ncol - 1]);
            }
            c->nfail++;
        }
        c->nrows++;
    }
    if (ferror(fp)) {
        snprintf(err, errlen, "cannot read the sweep %.300s: %s", path,
                 strerror(errno ? errno : EIO));
        goto done;
    }
    if (c->nrows == 0) {
        snprintf(err, errlen, "the sweep %.300s has a header but no cases", path);
        goto done;
    }
    rc = 0;
done:
    free(line);
    free(buf);
    fclose(fp);
    if (rc != 0) {
        csv_free(c);
    }
    return rc;
}

/* The CSV of --sweep PATH: PATH itself, or PATH/sweep.csv for the --out
 * directory of `leapflap sweep` (which is there only once the sweep has
 * finished). -1 with the reason in err. */
static int sweep_csv_path(const char *sweep_path, char *path, size_t n, char *err, size_t errlen)
{
    struct stat st;
    if (stat(sweep_path, &st) != 0 || !S_ISDIR(st.st_mode)) {
        snprintf(path, n, "%s", sweep_path); /* csv_read says what is wrong with it */
        return 0;
    }
    snprintf(path, n, "%s/sweep.csv", sweep_path);
    if (stat(path, &st) == 0) {
        return 0;
    }
    char manifest[4200];
    snprintf(manifest, sizeof manifest, "%s/sweep.manifest", sweep_path);
    if (stat(manifest, &st) == 0) {
        snprintf(err, errlen,
                 "the sweep in %.300s has not finished: it has no sweep.csv yet (run the same "
                 "`leapflap sweep ... --out %.300s` again to finish it)",
                 sweep_path, sweep_path);
    } else {
        snprintf(err, errlen,
                 "the sweep directory %.300s has no sweep.csv (give a sweep CSV, or the --out "
                 "directory of a finished `leapflap sweep`)",
                 sweep_path);
    }
    return -1;
}

static int sweep_load(const char *sweep_path, char *path, size_t n, sweep_csv *c, char *err,
                      size_t errlen)
{
    if (sweep_csv_path(sweep_path, path, n, err, errlen) != 0) {
        memset(c, 0, sizeof *c);
        return -1;
    }
    return csv_read(path, c, err, errlen);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Distinct finite values of column @p col (sorted, malloc'd); count in *n. */
static double *distinct(const sweep_csv *c, int col, int *n)
{
    double *d = malloc((size_t)(c->nrows ? c->nrows : 1) * sizeof *d);
    if (!d) {
        *n = 0;
        return NULL;
    }
    long m = 0;
    for (long i = 0; i < c->nrows; i++) {
        double x = c->v[(size_t)i * c->ncol + col];
        if (isfinite(x)) {
            d[m++] = x;
        }
    }
    qsort(d, (size_t)m, sizeof *d, cmp_double);
    long k = 0;
    for (long i = 0; i < m; i++) {
        if (k == 0 || d[i] != d[k - 1]) {
            d[k++] = d[i];
        }
    }
    *n = (int)k;
    return d;
}

static int index_of(const double *d, int n, double x)
{
    int lo = 0, hi = n - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        if (d[mid] < x) {
            lo = mid + 1;
        } else if (d[mid] > x) {
            hi = mid - 1;
        } else {
            return mid;
        }
    }
    return -1;
}

static void maps(cli_report *r, const sweep_csv *c)
{
    int ax0 = 1, ax1 = 2, nx, ny;
    double *xs = distinct(c, ax0, &nx), *ys = distinct(c, ax1, &ny);
    if (!xs || !ys || nx < 2 || ny < 2 || (long)nx * ny > c->nrows) {
        cli_rep_notice(r, "info",
                       "The first two axes do not form a grid of at least 2 x 2 values.");
        free(xs);
        free(ys);
        return;
    }
    /* other axes held at their first (smallest) value */
    char held[512] = "";
    size_t hl = 0;
    double fixed[MAX_COLS];
    for (int a = 2; a < c->naxes; a++) {
        int nd;
        double *d = distinct(c, 1 + a, &nd);
        fixed[a] = nd ? d[0] : NAN;
        free(d);
        int w = snprintf(held + hl, sizeof held - hl, "%s%s = %g", hl ? ", " : "", c->name[1 + a],
                         fixed[a]);
        if (w > 0 && (size_t)w < sizeof held - hl) {
            hl += (size_t)w;
        }
    }
    double *z = malloc((size_t)nx * ny * sizeof *z);
    if (!z) {
        free(xs);
        free(ys);
        return;
    }
    cli_rep_figs_begin(r);
    int nmaps = 0;
    for (int k = 0; k < c->nmetrics && nmaps < MAX_MAPS; k++) {
        int col = c->status_col + 1 + k;
        int filled = 0;
        for (long i = 0; i < (long)nx * ny; i++) {
            z[i] = NAN;
        }
        for (long i = 0; i < c->nrows; i++) {
            const double *row = c->v + (size_t)i * c->ncol;
            int keep = c->ok[i];
            for (int a = 2; a < c->naxes && keep; a++) {
                keep = row[1 + a] == fixed[a];
            }
            int ix = index_of(xs, nx, row[ax0]), iy = index_of(ys, ny, row[ax1]);
            if (keep && ix >= 0 && iy >= 0 && isfinite(row[col])) {
                z[(size_t)iy * nx + ix] = row[col];
                filled++;
            }
        }
        if (filled == 0) {
            continue;
        }
        char id[40], cap[900], title[200];
        snprintf(id, sizeof id, "sweep-map-%d", nmaps + 1);
        snprintf(title, sizeof title, "%s", c->name[col]);
        cli_axes ax = {0};
        ax.title = title;
        ax.xlabel = c->name[ax0];
        ax.ylabel = c->name[ax1];
        snprintf(cap, sizeof cap,
                 "%s over %s (%d values) and %s (%d values); %d of %d cells computed (blank: the "
                 "case failed or the metric does not exist there, e.g. no steady state)%s%s.",
                 c->name[col], c->name[ax0], nx, c->name[ax1], ny, filled, nx * ny,
                 hl ? "; held: " : "", held);
        cli_rep_fig_map(r, id, cap, &ax, c->name[col], xs, nx, ys, ny, z);
        nmaps++;
    }
    cli_rep_figs_end(r);
    if (nmaps == 0) {
        cli_rep_notice(r, "info",
                       "No metric of the sweep has a value on the grid of its first two "
                       "axes.");
    }
    free(z);
    free(xs);
    free(ys);
}

/* One axis, or scattered cases: each metric against each axis (markers). */
static void scatter(cli_report *r, const sweep_csv *c, int lines)
{
    double *x = malloc((size_t)(c->nrows ? c->nrows : 1) * 2 * sizeof *x);
    if (!x) {
        return;
    }
    double *y = x + c->nrows;
    cli_rep_figs_begin(r);
    int nfig = 0;
    for (int a = 0; a < c->naxes && nfig < MAX_MAPS; a++) {
        for (int k = 0; k < c->nmetrics && nfig < MAX_MAPS; k++) {
            int col = c->status_col + 1 + k;
            int n = 0;
            for (long i = 0; i < c->nrows; i++) {
                const double *row = c->v + (size_t)i * c->ncol;
                if (c->ok[i] && isfinite(row[1 + a]) && isfinite(row[col])) {
                    x[n] = row[1 + a];
                    y[n] = row[col];
                    n++;
                }
            }
            if (n == 0) {
                continue;
            }
            char id[40], cap[600];
            snprintf(id, sizeof id, "sweep-plot-%d", nfig + 1);
            cli_series s = {x, y, n, NULL, lines ? 4 : 3};
            cli_axes ax = {0};
            ax.title = c->name[col];
            ax.xlabel = c->name[1 + a];
            ax.ylabel = c->name[col];
            snprintf(cap, sizeof cap, "%s against %s, %d cases%s.", c->name[col], c->name[1 + a], n,
                     lines ? "" : " (each marker one case)");
            cli_rep_fig_lines(r, id, cap, &ax, &s, 1);
            nfig++;
        }
    }
    cli_rep_figs_end(r);
    free(x);
}

/* With r == NULL: only read and check the sweep (the report calls this
 * before it computes or writes anything), printing what is wrong. */
int cli_rep_section_sweep(cli_report *r, const char *sweep_path)
{
    char path[4200], err[900];
    sweep_csv c;
    if (sweep_load(sweep_path, path, sizeof path, &c, err, sizeof err) != 0) {
        cli_error(r ? r->o->cmd : "report", "%s", err);
        return -1;
    }
    if (!r) {
        csv_free(&c);
        return 0;
    }
    cli_rep_section_begin(
        r, "sweep", "Sweep maps",
        "Outcomes of a design-space sweep (<code>leapflap sweep</code>), one cell "
        "or marker per case.");
    cli_rep_kv_begin(r);
    cli_rep_kv(r, "cases", "%ld", c.nrows);
    cli_rep_kv(r, "failed cases", "%ld", c.nfail);
    cli_rep_kv(r, "axes", "%d", c.naxes);
    cli_rep_kv(r, "metrics", "%d", c.nmetrics);
    cli_rep_kv_end(r);
    cli_rep_puts(&r->body, "<p>File: <code>");
    cli_rep_esc(&r->body, path);
    cli_rep_puts(&r->body, "</code>. Axes:");
    for (int a = 0; a < c.naxes; a++) {
        cli_rep_puts(&r->body, a ? ", <code>" : " <code>");
        cli_rep_esc(&r->body, c.name[1 + a]);
        cli_rep_puts(&r->body, "</code>");
    }
    cli_rep_puts(&r->body, ".</p>\n");
    if (c.nfail > 0 && c.first_fail[0]) {
        cli_rep_notice(r, "info", "%ld case(s) failed; the first: %s", c.nfail, c.first_fail);
    }
    int gridded = 0;
    if (c.naxes >= 2) {
        int nx, ny;
        double *xs = distinct(&c, 1, &nx), *ys = distinct(&c, 2, &ny);
        /* a grid has at most nrows cells; a Latin-hypercube sweep has (almost) as
         * many distinct values per axis as cases */
        gridded = xs && ys && nx >= 2 && ny >= 2 && (long)nx * ny <= c.nrows && nx <= c.nrows / 2 &&
                  ny <= c.nrows / 2;
        free(xs);
        free(ys);
    }
    if (gridded) {
        maps(r, &c);
    } else {
        scatter(r, &c, c.naxes == 1);
    }
    csv_free(&c);
    cli_rep_section_end(r);
    return 0;
}

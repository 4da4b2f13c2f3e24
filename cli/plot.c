/* SPDX-License-Identifier: MIT */
/* Figures with PLplot 5.15 (the only file that includes plplot.h).
 *
 * Conventions (docs/numerics.md): white background, dark grey axes and text,
 * light grey grid, the ten "tab10" colours for series in order, 2 px data
 * lines, legend in the corner of the plot that holds the fewest data points,
 * viridis for maps with a colour bar on the right. NaN/inf points split a line
 * (no segment is drawn through them); NaN cells of a map are left blank.
 *
 * PLplot keeps global state and may call exit() on a fatal error, so every
 * figure: checks its output first (creates a temporary file beside the
 * target), captures PLplot's recoverable errors with plsError, turns a fatal
 * one into a return through a jump from the exit handler, and always ends the
 * stream with plend().
 *
 * PLplot's drivers do not check their writes (a full disk leaves a file cut
 * off anywhere), so PLplot draws into memory (open_memstream, handed over
 * with plsfile; the drivers close it in plend). Only a complete figure is
 * then written to the temporary file, every write, the flush and the close
 * checked (cli_plot_save), and renamed over the target; on any failure the
 * temporary file is removed and the target is left as it was. */
#define _POSIX_C_SOURCE 200809L
#include "plot.h"

#include <plplot/plplot.h>

#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* PLplot's dependencies keep process-lifetime allocations that LeakSanitizer
 * reports at exit (fontconfig's font cache from the cairo driver, libltdl's
 * driver module handles). They are not ours and not per-figure growth of our
 * code; tell LSan so that sanitizer runs of the CLI and test_plot stay clean. */
#if defined(__SANITIZE_ADDRESS__)
#define LF_PLOT_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LF_PLOT_LSAN 1
#endif
#endif
#ifdef LF_PLOT_LSAN
const char *__lsan_default_suppressions(void);
__attribute__((used)) const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\nleak:libltdl.so\n";
}
#endif

enum { COL_BG = 0, COL_FG = 1, COL_GRID = 2, COL_SERIES = 3, NSERIES_COL = 10 };

/* cmap0: background, foreground, grid, then the series colours (tab10) */
static const PLINT cmap0_r[] = {255, 34, 222, 31, 255, 44, 214, 148, 140, 227, 127, 188, 23};
static const PLINT cmap0_g[] = {255, 34, 222, 119, 127, 160, 39, 103, 86, 119, 127, 189, 190};
static const PLINT cmap0_b[] = {255, 34, 222, 180, 14, 44, 40, 189, 75, 194, 127, 34, 207};

/* ---- errors ------------------------------------------------------------- */

static void set_err(char *err, size_t errlen, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* PLplot's exit handler: jump back into the figure being drawn (main thread
 * only, see plot.h). */
static jmp_buf fatal_jmp;
static int fatal_armed;
static char fatal_msg[256];

static int on_plexit(const char *msg)
{
    snprintf(fatal_msg, sizeof fatal_msg, "%s", msg ? msg : "");
    if (fatal_armed) {
        fatal_armed = 0;
        longjmp(fatal_jmp, 1);
    }
    return 1;
}

/* ---- the output file and the stream --------------------------------------- */

typedef struct figure {
    const char *path;
    char tmp[4096];
    const char *driver;
    int width, height;
    FILE *out;  /* the temporary file, open from fig_open to fig_end */
    FILE *mem;  /* PLplot's output stream (memory), closed by plend() */
    char *data; /* its bytes once closed */
    size_t len;
    PLINT plerr;
    char plmsg[1024];
} figure;

int cli_plot_save(FILE *fp, const void *data, size_t n)
{
    int e = 0;
    errno = 0;
    if (n > 0 && fwrite(data, 1, n, fp) != n)
        e = errno ? errno : EIO;
    if (fflush(fp) != 0 && !e)
        e = errno ? errno : EIO;
    if (ferror(fp) && !e)
        e = EIO;
    if (fclose(fp) != 0 && !e)
        e = errno ? errno : EIO;
    if (e) {
        errno = e;
        return -1;
    }
    return 0;
}

/* Decide the driver, create the temporary file beside the target. */
static int fig_open(figure *f, const char *path, int w, int h, char *err, size_t errlen)
{
    memset(f, 0, sizeof *f);
    if (!path || !*path) {
        set_err(err, errlen, "figure: no output path given");
        return -1;
    }
    const char *ext = strrchr(path, '.');
    if (ext && strcmp(ext, ".svg") == 0)
        f->driver = "svg";
    else if (ext && strcmp(ext, ".png") == 0)
        f->driver = "pngcairo";
    else {
        set_err(err, errlen, "figure %s: unknown format '%s' (use a .svg or .png file name)", path,
                ext ? ext : "");
        return -1;
    }
    if (w < 0 || h < 0 || w > 10000 || h > 10000) {
        set_err(err, errlen, "figure %s: size %d x %d px is out of range [1, 10000]", path, w, h);
        return -1;
    }
    f->path = path;
    f->width = w ? w : 800;
    f->height = h ? h : 560;
    /* DIR/.NAME.tmp.PID.EXT, in the target's directory so that the rename
     * stays on one file system */
    const char *slash = strrchr(path, '/');
    int dirlen = slash ? (int)(slash - path + 1) : 0;
    int n = snprintf(f->tmp, sizeof f->tmp, "%.*s.%s.tmp.%ld%s", dirlen, path,
                     slash ? slash + 1 : path, (long)getpid(), ext);
    if (n < 0 || (size_t)n >= sizeof f->tmp) {
        set_err(err, errlen, "figure %s: path too long", path);
        return -1;
    }
    f->out = fopen(f->tmp, "wb");
    if (!f->out) {
        set_err(err, errlen, "figure %s: cannot write (%s)", path, strerror(errno));
        return -1;
    }
    return 0;
}

/* Start the PLplot stream on the memory stream with our palette. */
static void fig_begin(figure *f)
{
    char geom[64];
    f->plerr = 0;
    f->plmsg[0] = '\0';
    plsError(&f->plerr, f->plmsg);
    plsexit(on_plexit);
    plsdev(f->driver);
    plsfile(f->mem);
    snprintf(geom, sizeof geom, "%dx%d", f->width, f->height);
    plsetopt("geometry", geom);
    plscmap0(cmap0_r, cmap0_g, cmap0_b, (PLINT)(sizeof cmap0_r / sizeof cmap0_r[0]));
    plinit();
    pladv(0);
    plfont(1);
    plschr(0.0, 0.95);
    plssym(0.0, 0.8);
    plwidth(1.0);
}

/* End the stream; write the figure to the temporary file and rename it into
 * place on success, delete the temporary file otherwise. */
static int fig_end(figure *f, int ok, char *err, size_t errlen)
{
    PLINT level = 0;
    plglevel(&level);
    plend();
    if (f->mem && level == 0) /* the stream never started: PLplot did not take the file */
        fclose(f->mem);
    f->mem = NULL; /* closed by the driver (plCloseFile) otherwise; f->data is now valid */
    if (ok && f->plerr) {
        char *nl;
        while ((nl = strchr(f->plmsg, '\n')))
            *nl = ' ';
        set_err(err, errlen, "figure %s: PLplot error: %s", f->path, f->plmsg);
        ok = 0;
    }
    if (ok && (!f->data || f->len == 0)) {
        set_err(err, errlen, "figure %s: PLplot wrote nothing", f->path);
        ok = 0;
    }
    if (ok) {
        if (cli_plot_save(f->out, f->data, f->len) != 0) {
            set_err(err, errlen, "figure %s: cannot write (%s)", f->path, strerror(errno));
            ok = 0;
        }
    } else {
        fclose(f->out);
    }
    f->out = NULL;
    if (ok && rename(f->tmp, f->path) != 0) {
        set_err(err, errlen, "figure %s: cannot rename the temporary file into place (%s)", f->path,
                strerror(errno));
        ok = 0;
    }
    if (!ok)
        remove(f->tmp);
    free(f->data);
    f->data = NULL;
    f->len = 0;
    return ok ? 0 : -1;
}

typedef void (*draw_fn)(void *ctx);

/* The title above the viewport, a little larger than the labels. */
static void draw_title(const char *title)
{
    if (!title)
        return;
    plschr(0.0, 1.15);
    plmtex("t", 1.3, 0.5, 0.5, title);
    plschr(0.0, 0.95);
}

/* Draw with a guard against PLplot's exit(): the whole life of one stream. */
static int fig_run(figure *f, draw_fn draw, void *ctx, char *err, size_t errlen)
{
    f->mem = open_memstream(&f->data, &f->len);
    if (!f->mem) {
        set_err(err, errlen, "figure %s: cannot draw (%s)", f->path, strerror(errno));
        fclose(f->out);
        remove(f->tmp);
        return -1;
    }
    if (setjmp(fatal_jmp)) {
        set_err(err, errlen, "figure %s: PLplot fatal error: %s", f->path, fatal_msg);
        fig_end(f, 0, NULL, 0);
        return -1;
    }
    fatal_armed = 1;
    fig_begin(f);
    draw(ctx);
    fatal_armed = 0;
    return fig_end(f, 1, err, errlen);
}

/* ---- data helpers ---------------------------------------------------------- */

typedef struct range {
    double lo, hi;
    long n; /* finite values seen */
} range;

static void range_init(range *r)
{
    r->lo = INFINITY;
    r->hi = -INFINITY;
    r->n = 0;
}

static void range_add(range *r, double v)
{
    if (!isfinite(v))
        return;
    r->lo = fmin(r->lo, v);
    r->hi = fmax(r->hi, v);
    r->n++;
}

/* Widen a degenerate range, then add a margin of @p frac on each side. */
static void range_finish(range *r, double frac)
{
    if (r->n == 0) {
        r->lo = 0.0;
        r->hi = 1.0;
        return;
    }
    if (r->hi - r->lo <= 1e-12 * fmax(fabs(r->lo), fabs(r->hi))) {
        double d = r->lo != 0.0 ? 0.05 * fabs(r->lo) : 0.5;
        r->lo -= d;
        r->hi += d;
        return;
    }
    double m = frac * (r->hi - r->lo);
    r->lo -= m;
    r->hi += m;
}

static int check_series(const char *path, const cli_series *s, int ns, long *finite_points,
                        char *err, size_t errlen)
{
    long nf = 0;
    if (ns < 0 || (ns > 0 && !s)) {
        set_err(err, errlen, "figure %s: %d series given without data", path, ns);
        return -1;
    }
    for (int i = 0; i < ns; i++) {
        if (s[i].n < 0 || (s[i].n > 0 && (!s[i].x || !s[i].y))) {
            set_err(err, errlen, "figure %s: series %d ('%s') has n = %d points but no data", path,
                    i, s[i].label ? s[i].label : "", s[i].n);
            return -1;
        }
        if (s[i].style < 0 || s[i].style > 4) {
            set_err(err, errlen, "figure %s: series %d style = %d is out of range [0, 4]", path, i,
                    s[i].style);
            return -1;
        }
        for (int k = 0; k < s[i].n; k++)
            nf += isfinite(s[i].x[k]) && isfinite(s[i].y[k]);
    }
    if (nf == 0) {
        set_err(err, errlen,
                "figure %s: nothing to plot: the %d series have no finite (x, y) point", path, ns);
        return -1;
    }
    *finite_points = nf;
    return 0;
}

static PLINT line_style(int style)
{
    switch (style) {
    case 1: return 3; /* long dashes */
    case 2: return 2; /* short dashes: reads as dotted */
    default: return 1;
    }
}

/* Draw a series: lines split at non-finite points, markers at finite points. */
static void draw_series(const cli_series *s, int colour)
{
    plcol0(colour);
    if (s->style != 3) {
        pllsty(line_style(s->style));
        plwidth(2.0);
        int k = 0;
        while (k < s->n) {
            while (k < s->n && !(isfinite(s->x[k]) && isfinite(s->y[k])))
                k++;
            int start = k;
            while (k < s->n && isfinite(s->x[k]) && isfinite(s->y[k]))
                k++;
            if (k - start >= 2)
                plline(k - start, s->x + start, s->y + start);
            else if (k - start == 1 && s->style != 4)
                plpoin(1, s->x + start, s->y + start, 1); /* an isolated point stays visible */
        }
        pllsty(1);
        plwidth(1.0);
    }
    if (s->style == 3 || s->style == 4) {
        for (int k = 0; k < s->n; k++)
            if (isfinite(s->x[k]) && isfinite(s->y[k]))
                plpoin(1, s->x + k, s->y + k, 4);
    }
}

/* Frame, grid and tick labels of the current viewport/window. */
static void draw_frame(const char *xopt, const char *yopt)
{
    plcol0(COL_GRID);
    plwidth(0.5);
    plbox("g", 0.0, 0, "g", 0.0, 0);
    plcol0(COL_FG);
    plwidth(1.0);
    plbox(xopt, 0.0, 0, yopt, 0.0, 0);
}

/* Legend in the place (four corners, top and bottom centre) whose legend-sized
 * box holds the fewest data points; ties go to the top right. */
static void draw_legend(const cli_series *s, int ns, int first_colour, double xlo, double xhi,
                        double ylo, double yhi)
{
    int nl = 0;
    size_t maxlen = 0;
    for (int i = 0; i < ns; i++) {
        if (s[i].label) {
            nl++;
            maxlen = strlen(s[i].label) > maxlen ? strlen(s[i].label) : maxlen;
        }
    }
    if (nl == 0)
        return;
    /* legend box size as a fraction of the viewport (from the rendered figures) */
    PLFLT p_xmin, p_xmax, p_ymin, p_ymax;
    plgspa(&p_xmin, &p_xmax, &p_ymin, &p_ymax); /* subpage in mm */
    PLFLT v_xmin, v_xmax, v_ymin, v_ymax;
    plgvpd(&v_xmin, &v_xmax, &v_ymin, &v_ymax);
    double vw_mm = (v_xmax - v_xmin) * (p_xmax - p_xmin);
    double vh_mm = (v_ymax - v_ymin) * (p_ymax - p_ymin);
    double bw = fmin(1.0, (22.0 + 2.3 * (double)maxlen) / fmax(vw_mm, 1.0));
    double bh = fmin(1.0, (4.0 + 6.0 * nl) / fmax(vh_mm, 1.0));
    /* candidates: x fraction of the box's left edge, y of its bottom edge */
    static const PLINT where[6] = {PL_POSITION_TOP | PL_POSITION_RIGHT,
                                   PL_POSITION_TOP | PL_POSITION_LEFT,
                                   PL_POSITION_BOTTOM | PL_POSITION_RIGHT,
                                   PL_POSITION_BOTTOM | PL_POSITION_LEFT,
                                   PL_POSITION_TOP,
                                   PL_POSITION_BOTTOM};
    const double bx[6] = {1.0 - bw, 0.0, 1.0 - bw, 0.0, 0.5 - 0.5 * bw, 0.5 - 0.5 * bw};
    const double by[6] = {1.0 - bh, 1.0 - bh, 0.0, 0.0, 1.0 - bh, 0.0};
    long count[6] = {0, 0, 0, 0, 0, 0};
    for (int i = 0; i < ns; i++) {
        for (int k = 0; k < s[i].n; k++) {
            double u = (s[i].x[k] - xlo) / (xhi - xlo), v = (s[i].y[k] - ylo) / (yhi - ylo);
            for (int c = 0; c < 6; c++)
                count[c] += u >= bx[c] && u <= bx[c] + bw && v >= by[c] && v <= by[c] + bh;
        }
    }
    int best = 0;
    for (int c = 1; c < 6; c++)
        if (count[c] < count[best])
            best = c;
    PLINT pos = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT | where[best];

    PLINT *opt = calloc((size_t)nl, sizeof *opt), *tcol = calloc((size_t)nl, sizeof *tcol);
    PLINT *lcol = calloc((size_t)nl, sizeof *lcol), *lsty = calloc((size_t)nl, sizeof *lsty);
    PLINT *snum = calloc((size_t)nl, sizeof *snum);
    PLFLT *lw = calloc((size_t)nl, sizeof *lw), *ssc = calloc((size_t)nl, sizeof *ssc);
    const char **text = calloc((size_t)nl, sizeof *text), **sym = calloc((size_t)nl, sizeof *sym);
    if (opt && tcol && lcol && lsty && snum && lw && ssc && text && sym) {
        int j = 0;
        for (int i = 0; i < ns; i++) {
            if (!s[i].label)
                continue;
            int st = s[i].style;
            opt[j] = (st != 3 ? PL_LEGEND_LINE : 0) | (st >= 3 ? PL_LEGEND_SYMBOL : 0);
            tcol[j] = COL_FG;
            text[j] = s[i].label;
            lcol[j] = first_colour + i % NSERIES_COL;
            lsty[j] = line_style(st);
            lw[j] = 2.0;
            ssc[j] = 0.8;
            snum[j] = 3;
            sym[j] = "#(840)"; /* Hershey filled circle, as plpoin code 4 looks */
            j++;
        }
        PLFLT w = 0, h = 0;
        pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, pos, 0.015, 0.02, 0.08,
                 COL_BG, COL_GRID, 1, 0, 0, nl, opt, 0.8, 0.85, 1.6, 0.0, tcol, text, NULL, NULL,
                 NULL, NULL, lcol, lsty, lw, lcol, ssc, snum, sym);
    }
    free(opt);
    free(tcol);
    free(lcol);
    free(lsty);
    free(snum);
    free(lw);
    free(ssc);
    free(text);
    free(sym);
}

/* ---- line plot --------------------------------------------------------------- */

typedef struct lines_ctx {
    const cli_axes *ax;
    const cli_series *s;
    int ns;
    range xr, yr;
} lines_ctx;

/* Make one unit as long on x as on y in the current viewport by widening the
 * range that is too short (if it may change; otherwise shrink the viewport). */
static void fill_equal_aspect(range *xr, range *yr, int x_free, int y_free)
{
    PLFLT sx0, sx1, sy0, sy1, vx0, vx1, vy0, vy1;
    plgspa(&sx0, &sx1, &sy0, &sy1); /* subpage, mm */
    plgvpd(&vx0, &vx1, &vy0, &vy1); /* viewport, normalised */
    double w_mm = (vx1 - vx0) * (sx1 - sx0), h_mm = (vy1 - vy0) * (sy1 - sy0);
    double dx = xr->hi - xr->lo, dy = yr->hi - yr->lo, box = h_mm / w_mm;
    if (dy / dx < box && y_free) {
        double m = 0.5 * (box * dx - dy);
        yr->lo -= m;
        yr->hi += m;
    } else if (dy / dx > box && x_free) {
        double m = 0.5 * (dy / box - dx);
        xr->lo -= m;
        xr->hi += m;
    } else {
        plvpas(vx0, vx1, vy0, vy1, dy / dx);
    }
}

static void draw_lines(void *p)
{
    lines_ctx *c = p;
    const cli_axes *ax = c->ax;
    const double vx0 = 0.11, vx1 = 0.96, vy0 = 0.12, vy1 = 0.91;
    plvpor(vx0, vx1, vy0, vy1);
    if (ax->equal_aspect) /* widen the shorter range so the whole viewport is used */
        fill_equal_aspect(&c->xr, &c->yr, !ax->have_xrange, !ax->have_yrange);
    plwind(c->xr.lo, c->xr.hi, c->yr.lo, c->yr.hi);
    draw_frame("bcnst", "bcnstv");
    plcol0(COL_FG);
    pllab(ax->xlabel ? ax->xlabel : "", ax->ylabel ? ax->ylabel : "", "");
    draw_title(ax->title);
    for (int i = 0; i < c->ns; i++)
        draw_series(&c->s[i], COL_SERIES + i % NSERIES_COL);
    draw_legend(c->s, c->ns, COL_SERIES, c->xr.lo, c->xr.hi, c->yr.lo, c->yr.hi);
}

static int axes_ranges(const char *path, const cli_axes *ax, range *xr, range *yr, char *err,
                       size_t errlen)
{
    if (ax->have_xrange) {
        if (!(isfinite(ax->xmin) && isfinite(ax->xmax) && ax->xmin < ax->xmax)) {
            set_err(err, errlen, "figure %s: x range [%g, %g] is empty or not finite", path,
                    ax->xmin, ax->xmax);
            return -1;
        }
        xr->lo = ax->xmin;
        xr->hi = ax->xmax;
    }
    if (ax->have_yrange) {
        if (!(isfinite(ax->ymin) && isfinite(ax->ymax) && ax->ymin < ax->ymax)) {
            set_err(err, errlen, "figure %s: y range [%g, %g] is empty or not finite", path,
                    ax->ymin, ax->ymax);
            return -1;
        }
        yr->lo = ax->ymin;
        yr->hi = ax->ymax;
    }
    return 0;
}

int cli_plot_lines(const char *path, const cli_axes *ax, const cli_series *s, int ns, char *err,
                   size_t errlen)
{
    static const cli_axes none;
    lines_ctx c = {ax ? ax : &none, s, ns, {0, 0, 0}, {0, 0, 0}};
    long nf = 0;
    if (check_series(path, s, ns, &nf, err, errlen) != 0)
        return -1;
    range_init(&c.xr);
    range_init(&c.yr);
    for (int i = 0; i < ns; i++) {
        for (int k = 0; k < s[i].n; k++) {
            if (isfinite(s[i].x[k]) && isfinite(s[i].y[k])) {
                range_add(&c.xr, s[i].x[k]);
                range_add(&c.yr, s[i].y[k]);
            }
        }
    }
    range_finish(&c.xr, c.ax->equal_aspect ? 0.04 : 0.0);
    range_finish(&c.yr, 0.04);
    if (axes_ranges(path, c.ax, &c.xr, &c.yr, err, errlen) != 0)
        return -1;
    figure f;
    if (fig_open(&f, path, c.ax->width_px, c.ax->height_px, err, errlen) != 0)
        return -1;
    return fig_run(&f, draw_lines, &c, err, errlen);
}

/* ---- stacked panels ------------------------------------------------------------ */

typedef struct panels_ctx {
    const char *title, *xlabel;
    int np;
    const char *const *ylabels;
    const cli_series *s;
    const int *first, *count;
    range xr;
    range *yr;
} panels_ctx;

static void draw_panels(void *p)
{
    panels_ctx *c = p;
    const double top = 0.93, bottom = 0.075 + 0.02 * (c->np < 4 ? 4 - c->np : 0), gap = 0.015;
    const double hp = (top - bottom - gap * (c->np - 1)) / c->np;
    for (int k = 0; k < c->np; k++) {
        double y1 = top - k * (hp + gap), y0 = y1 - hp;
        plvpor(0.12, 0.96, y0, y1);
        plwind(c->xr.lo, c->xr.hi, c->yr[k].lo, c->yr[k].hi);
        draw_frame(k == c->np - 1 ? "bcnst" : "bcst", "bcnstv");
        plcol0(COL_FG);
        if (c->ylabels && c->ylabels[k])
            plmtex("l", 5.0, 0.5, 0.5, c->ylabels[k]);
        if (k == 0)
            draw_title(c->title);
        if (k == c->np - 1 && c->xlabel)
            plmtex("b", 3.0, 0.5, 0.5, c->xlabel);
        const cli_series *s = c->s + c->first[k];
        for (int i = 0; i < c->count[k]; i++)
            draw_series(&s[i], COL_SERIES + i % NSERIES_COL);
        draw_legend(s, c->count[k], COL_SERIES, c->xr.lo, c->xr.hi, c->yr[k].lo, c->yr[k].hi);
    }
}

int cli_plot_panels(const char *path, const char *title, const char *xlabel, int npanels,
                    const char *const *ylabels, const cli_series *series, const int *first,
                    const int *count, char *err, size_t errlen)
{
    if (npanels < 1 || npanels > 12) {
        set_err(err, errlen, "figure %s: npanels = %d is out of range [1, 12]", path ? path : "",
                npanels);
        return -1;
    }
    if (!series || !first || !count) {
        set_err(err, errlen, "figure %s: panels need series, first and count", path ? path : "");
        return -1;
    }
    range yr[12];
    panels_ctx c = {title, xlabel, npanels, ylabels, series, first, count, {0, 0, 0}, yr};
    range_init(&c.xr);
    for (int k = 0; k < npanels; k++) {
        long nf = 0;
        if (first[k] < 0 || count[k] < 1) {
            set_err(err, errlen, "figure %s: panel %d has first = %d, count = %d (need >= 0, >= 1)",
                    path ? path : "", k, first[k], count[k]);
            return -1;
        }
        if (check_series(path, series + first[k], count[k], &nf, err, errlen) != 0) {
            size_t len = err ? strlen(err) : 0;
            if (err && len + 1 < errlen)
                snprintf(err + len, errlen - len, " (panel %d, '%s')", k,
                         ylabels && ylabels[k] ? ylabels[k] : "");
            return -1;
        }
        range_init(&yr[k]);
        for (int i = first[k]; i < first[k] + count[k]; i++) {
            for (int j = 0; j < series[i].n; j++) {
                if (isfinite(series[i].x[j]) && isfinite(series[i].y[j])) {
                    range_add(&c.xr, series[i].x[j]);
                    range_add(&yr[k], series[i].y[j]);
                }
            }
        }
        range_finish(&yr[k], 0.06);
    }
    range_finish(&c.xr, 0.0);
    figure f;
    if (fig_open(&f, path, 800, 140 + 190 * npanels, err, errlen) != 0)
        return -1;
    return fig_run(&f, draw_panels, &c, err, errlen);
}

/* ---- map ------------------------------------------------------------------------ */

typedef struct map_ctx {
    const cli_axes *ax;
    const char *zlabel;
    int nx, ny;
    PLFLT **a;
    PLcGrid grid;
    double xlo, xhi, ylo, yhi;
    PLFLT *levels;
    int nlev;
    double aspect;
} map_ctx;

static void draw_map(void *p)
{
    map_ctx *c = p;
    static const PLFLT pos[] = {0.0, 0.25, 0.5, 0.75, 1.0};
    static const PLFLT r[] = {0.267, 0.229, 0.128, 0.369, 0.993};
    static const PLFLT g[] = {0.005, 0.322, 0.567, 0.789, 0.906};
    static const PLFLT b[] = {0.329, 0.546, 0.551, 0.383, 0.144};
    plscmap1n(256);
    plscmap1l(1, 5, pos, r, g, b, NULL);

    const double vx0 = 0.11, vx1 = 0.80, vy0 = 0.12, vy1 = 0.91;
    if (c->ax->equal_aspect)
        plvpas(vx0, vx1, vy0, vy1, c->aspect);
    else
        plvpor(vx0, vx1, vy0, vy1);
    plwind(c->xlo, c->xhi, c->ylo, c->yhi);
    plshades((PLFLT_MATRIX)c->a, c->nx, c->ny, NULL, c->grid.xg[0], c->grid.xg[c->nx - 1],
             c->grid.yg[0], c->grid.yg[c->ny - 1], c->levels, c->nlev, 1.0, 0, 0.0, plfill, 1,
             pltr1, &c->grid);
    plcol0(COL_FG);
    plwidth(1.0);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab(c->ax->xlabel ? c->ax->xlabel : "", c->ax->ylabel ? c->ax->ylabel : "", "");
    draw_title(c->ax->title);

    const char *labels[] = {c->zlabel ? c->zlabel : ""};
    PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
    const char *axis_opts[] = {"bcvtm"};
    PLFLT ticks[] = {0.0};
    PLINT subticks[] = {0};
    PLINT nvalues[] = {c->nlev};
    const PLFLT *values[] = {c->levels};
    PLFLT w = 0, h = 0;
    plcolorbar(&w, &h, PL_COLORBAR_SHADE, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0.0, 0.035,
               0.79, COL_BG, COL_FG, 1, 0.0, 0.0, 0, 0.0, 1, label_opts, labels, 1, axis_opts,
               ticks, subticks, nvalues, (PLFLT_MATRIX)values);
}

/* strictly monotonic (either direction) and finite */
static int monotonic(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    int up = v[1] > v[0];
    for (int i = 1; i < n; i++)
        if (up ? !(v[i] > v[i - 1]) : !(v[i] < v[i - 1]))
            return 0;
    return 1;
}

int cli_plot_map(const char *path, const cli_axes *ax, const char *zlabel, const double *x, int nx,
                 const double *y, int ny, const double *z, char *err, size_t errlen)
{
    static const cli_axes none;
    if (!ax)
        ax = &none;
    if (!x || !y || !z || nx < 2 || ny < 2) {
        set_err(err, errlen, "figure %s: a map needs x[nx], y[ny], z with nx = %d, ny = %d >= 2",
                path ? path : "", nx, ny);
        return -1;
    }
    if (!monotonic(x, nx) || !monotonic(y, ny)) {
        set_err(err, errlen, "figure %s: map grid %s is not finite and strictly monotonic",
                path ? path : "", monotonic(x, nx) ? "y" : "x");
        return -1;
    }
    range zr;
    range_init(&zr);
    for (long i = 0; i < (long)nx * ny; i++)
        range_add(&zr, z[i]);
    if (zr.n == 0) {
        set_err(err, errlen, "figure %s: nothing to plot: all %d x %d map values are NaN",
                path ? path : "", nx, ny);
        return -1;
    }
    range_finish(&zr, 0.0);

    enum { NLEV = 21 };
    PLFLT levels[NLEV];
    for (int i = 0; i < NLEV; i++)
        levels[i] = zr.lo + (zr.hi - zr.lo) * i / (NLEV - 1);
    /* NaN cells take a value far below the first level: plshades leaves them
     * (and the part of each neighbouring cell up to its grid node) unfilled. */
    const double blank = zr.lo - 1e6 * (zr.hi - zr.lo);

    map_ctx c = {ax, zlabel, nx, ny, NULL, {0}, 0, 0, 0, 0, levels, NLEV, 1.0};
    PLFLT *cells = malloc((size_t)nx * (size_t)ny * sizeof *cells);
    c.a = malloc((size_t)nx * sizeof *c.a);
    c.grid.xg = malloc((size_t)nx * sizeof(PLFLT));
    c.grid.yg = malloc((size_t)ny * sizeof(PLFLT));
    if (!cells || !c.a || !c.grid.xg || !c.grid.yg) {
        set_err(err, errlen, "figure %s: out of memory for a %d x %d map", path ? path : "", nx,
                ny);
        free(cells);
        free(c.a);
        free(c.grid.xg);
        free(c.grid.yg);
        return -1;
    }
    /* PLplot wants a[ix][iy] over increasing coordinates */
    int xrev = x[1] < x[0], yrev = y[1] < y[0];
    for (int ix = 0; ix < nx; ix++) {
        int sx = xrev ? nx - 1 - ix : ix;
        c.a[ix] = cells + (size_t)ix * ny;
        c.grid.xg[ix] = x[sx];
        for (int iy = 0; iy < ny; iy++) {
            int sy = yrev ? ny - 1 - iy : iy;
            double v = z[(size_t)sy * nx + sx];
            c.a[ix][iy] = isfinite(v) ? v : blank;
        }
    }
    for (int iy = 0; iy < ny; iy++)
        c.grid.yg[iy] = y[yrev ? ny - 1 - iy : iy];
    c.grid.nx = nx;
    c.grid.ny = ny;
    c.xlo = c.grid.xg[0];
    c.xhi = c.grid.xg[nx - 1];
    c.ylo = c.grid.yg[0];
    c.yhi = c.grid.yg[ny - 1];
    range xr = {c.xlo, c.xhi, 2}, yr = {c.ylo, c.yhi, 2};
    int rc = axes_ranges(path, ax, &xr, &yr, err, errlen);
    if (rc == 0) {
        c.xlo = xr.lo;
        c.xhi = xr.hi;
        c.ylo = yr.lo;
        c.yhi = yr.hi;
        c.aspect = (c.yhi - c.ylo) / (c.xhi - c.xlo);
        figure f;
        rc = fig_open(&f, path, ax->width_px, ax->height_px, err, errlen);
        if (rc == 0)
            rc = fig_run(&f, draw_map, &c, err, errlen);
    }
    free(cells);
    free(c.a);
    free(c.grid.xg);
    free(c.grid.yg);
    return rc;
}

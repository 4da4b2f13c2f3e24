/* SPDX-License-Identifier: MIT */
/* The figure wrapper (cli/plot.c): every function writes a well-formed SVG
 * (with its title and axis labels as text) and a PNG (PNG signature, IHDR of
 * the requested size); NaN points and cells are handled; bad input and
 * unwritable paths give -1 and a message and leave no file behind; a write
 * that fails part-way (full disk: /dev/full; the file size limit) gives -1,
 * leaves neither a cut-off figure nor a temporary file, and keeps an earlier
 * file of that name as it was. */
#define _POSIX_C_SOURCE 200809L
#include "lf_test.h"
#include "plot.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef LF_TEST_OUT_DIR
#define LF_TEST_OUT_DIR "plot_out"
#endif

static const double PI = 3.14159265358979323846;

static char *slurp(const char *path, long *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (buf)
        buf[n] = '\0';
    *len = n;
    return buf;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static void out_path(char *buf, size_t len, const char *name)
{
    snprintf(buf, len, "%s/%s", LF_TEST_OUT_DIR, name);
    remove(buf);
}

/* No temporary file of ours (".NAME.tmp.PID.EXT") is left in the output folder. */
static int no_temporaries(void)
{
    DIR *d = opendir(LF_TEST_OUT_DIR);
    if (!d)
        return 0;
    int clean = 1;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strstr(e->d_name, ".tmp."))
            clean = 0;
    closedir(d);
    return clean;
}

/* The character data of an SVG: tags dropped, &#xHH; references decoded
 * (PLplot's svg driver writes every character of a text as one). */
static char *svg_text(const char *s)
{
    char *out = malloc(strlen(s) + 1), *o = out;
    if (!out)
        return NULL;
    while (*s) {
        if (*s == '<') {
            const char *e = strchr(s, '>');
            if (!e)
                break;
            s = e + 1;
        } else if (strncmp(s, "&#x", 3) == 0) {
            char *e = NULL;
            long c = strtol(s + 3, &e, 16);
            *o++ = (c > 0 && c < 128) ? (char)c : '?';
            s = (e && *e == ';') ? e + 1 : s + 3;
        } else {
            *o++ = *s++;
        }
    }
    *o = '\0';
    return out;
}

/* A well-formed SVG showing each of the NULL-terminated strings as text. */
static void check_svg(const char *path, const char *const *texts)
{
    long n = 0;
    char *s = slurp(path, &n);
    LF_CHECK(s != NULL);
    if (!s)
        return;
    LF_CHECK(n > 500);
    LF_CHECK(strncmp(s, "<?xml", 5) == 0 || strncmp(s, "<svg", 4) == 0);
    LF_CHECK(strstr(s, "<svg") != NULL);
    const char *end = strstr(s, "</svg>");
    LF_CHECK(end != NULL);
    char *text = svg_text(s);
    LF_CHECK(text != NULL);
    for (; text && *texts; texts++) {
        int found = strstr(text, *texts) != NULL;
        LF_CHECK(found);
        if (!found)
            fprintf(stderr, "  '%s' not found in %s\n", *texts, path);
    }
    free(text);
    free(s);
}

/* PNG signature and the IHDR width and height (big-endian at bytes 16..23). */
static void check_png(const char *path, int w, int h)
{
    long n = 0;
    char *s = slurp(path, &n);
    LF_CHECK(s != NULL);
    if (!s)
        return;
    LF_CHECK(n > 1000);
    LF_CHECK(n > 24 && memcmp(s, "\x89PNG\r\n\x1a\n", 8) == 0);
    if (n > 24) {
        const unsigned char *u = (const unsigned char *)s;
        long pw = ((long)u[16] << 24) | (u[17] << 16) | (u[18] << 8) | u[19];
        long ph = ((long)u[20] << 24) | (u[21] << 16) | (u[22] << 8) | u[23];
        LF_CHECK(memcmp(s + 12, "IHDR", 4) == 0);
        LF_CHECK(pw == w);
        LF_CHECK(ph == h);
    }
    free(s);
}

enum { N = 200 };
static double tt[N], ys[N], yc[N], yg[N];

static void make_data(void)
{
    for (int i = 0; i < N; i++) {
        tt[i] = 2.0 * PI * i / (N - 1);
        ys[i] = sin(tt[i]);
        yc[i] = cos(tt[i]);
        yg[i] = 0.5 * sin(3.0 * tt[i]);
    }
    for (int i = 60; i < 70; i++)
        ys[i] = NAN; /* a gap in the sine */
    yc[120] = INFINITY;
}

static void test_lines(void)
{
    cli_series s[4] = {
        {tt, ys, N, "sine with a gap", 0},
        {tt, yc, N, "cosine", 1},
        {tt, yg, N, "dotted", 2},
        {tt, yg, N / 4, NULL, 4},
    };
    cli_axes ax = {0};
    ax.title = "Line plot title";
    ax.xlabel = "time t [s]";
    ax.ylabel = "height z [m]";
    char path[512], err[256] = "";
    out_path(path, sizeof path, "lines.svg");
    int rc = cli_plot_lines(path, &ax, s, 4, err, sizeof err);
    LF_CHECK(rc == 0);
    if (rc)
        fprintf(stderr, "  %s\n", err);
    const char *want[] = {"Line plot title", "time t [s]", "height z [m]",
                          "sine with a gap", "cosine",     NULL};
    check_svg(path, want);

    out_path(path, sizeof path, "lines.png");
    ax.width_px = 640;
    ax.height_px = 480;
    LF_CHECK(cli_plot_lines(path, &ax, s, 4, err, sizeof err) == 0);
    check_png(path, 640, 480);

    /* markers only, and equal aspect: a unit circle */
    double cx[64], cy[64];
    for (int i = 0; i < 64; i++) {
        cx[i] = 2.0 * cos(2.0 * PI * i / 63);
        cy[i] = sin(2.0 * PI * i / 63);
    }
    cli_series e[2] = {{cx, cy, 64, "ellipse 2 x 1 m", 0}, {cx, cy, 64, NULL, 3}};
    cli_axes eq = {0};
    eq.title = "Equal aspect";
    eq.xlabel = "x [m]";
    eq.ylabel = "y [m]";
    eq.equal_aspect = 1;
    out_path(path, sizeof path, "equal.svg");
    LF_CHECK(cli_plot_lines(path, &eq, e, 2, err, sizeof err) == 0);
    const char *want_eq[] = {"Equal aspect", "x [m]", "y [m]", NULL};
    check_svg(path, want_eq);
    out_path(path, sizeof path, "equal.png");
    LF_CHECK(cli_plot_lines(path, &eq, e, 2, err, sizeof err) == 0);
    check_png(path, 800, 560);
    LF_CHECK(no_temporaries());
}

static void test_panels(void)
{
    cli_series s[4] = {
        {tt, ys, N, "x", 0},
        {tt, yc, N, "z", 1},
        {tt, yg, N, NULL, 0},
        {tt, yc, N, "lift", 4},
    };
    const char *yl[3] = {"position [m]", "force [N]", "lift L [N]"};
    int first[3] = {0, 2, 3}, count[3] = {2, 1, 1};
    char path[512], err[256] = "";
    out_path(path, sizeof path, "panels.svg");
    int rc =
        cli_plot_panels(path, "Panel title", "time t [s]", 3, yl, s, first, count, err, sizeof err);
    LF_CHECK(rc == 0);
    if (rc)
        fprintf(stderr, "  %s\n", err);
    const char *want[] = {"Panel title", "time t [s]", "position [m]",
                          "force [N]",   "lift L [N]", NULL};
    check_svg(path, want);
    out_path(path, sizeof path, "panels.png");
    LF_CHECK(cli_plot_panels(path, "Panel title", "time t [s]", 3, yl, s, first, count, err,
                             sizeof err) == 0);
    check_png(path, 800, 140 + 190 * 3);

    /* a panel whose only series is all NaN is an error naming the panel */
    double nan[3] = {NAN, NAN, NAN};
    cli_series bad[2] = {{tt, ys, N, NULL, 0}, {tt, nan, 3, NULL, 0}};
    int f2[2] = {0, 1}, c2[2] = {1, 1};
    out_path(path, sizeof path, "panels_bad.svg");
    LF_CHECK(cli_plot_panels(path, "t", "x", 2, yl, bad, f2, c2, err, sizeof err) == -1);
    LF_CHECK(strstr(err, "panel 1") != NULL);
    LF_CHECK(!exists(path));
}

static void test_map(void)
{
    enum { NX = 30, NY = 20 };
    double x[NX], y[NY], z[NX * NY];
    for (int i = 0; i < NX; i++)
        x[i] = 1.0 + 0.5 * i; /* e.g. frequency [Hz] */
    for (int j = 0; j < NY; j++)
        y[j] = -10.0 + j; /* e.g. pitch [deg] */
    for (int j = 0; j < NY; j++)
        for (int i = 0; i < NX; i++)
            z[j * NX + i] = sin(0.3 * x[i]) * cos(0.2 * y[j]) + 0.01 * x[i] * y[j];
    for (int j = 12; j < 16; j++)
        for (int i = 5; i < 10; i++)
            z[j * NX + i] = NAN; /* failed cases */
    cli_axes ax = {0};
    ax.title = "Map title";
    ax.xlabel = "frequency f [Hz]";
    ax.ylabel = "pitch [deg]";
    char path[512], err[256] = "";
    out_path(path, sizeof path, "map.svg");
    int rc = cli_plot_map(path, &ax, "thrust T [N]", x, NX, y, NY, z, err, sizeof err);
    LF_CHECK(rc == 0);
    if (rc)
        fprintf(stderr, "  %s\n", err);
    const char *want[] = {"Map title", "frequency f [Hz]", "pitch [deg]", "thrust T [N]", NULL};
    check_svg(path, want);
    out_path(path, sizeof path, "map.png");
    LF_CHECK(cli_plot_map(path, &ax, "thrust T [N]", x, NX, y, NY, z, err, sizeof err) == 0);
    check_png(path, 800, 560);

    /* decreasing axes are accepted */
    double xr[NX];
    for (int i = 0; i < NX; i++)
        xr[i] = x[NX - 1 - i];
    out_path(path, sizeof path, "map_rev.svg");
    LF_CHECK(cli_plot_map(path, &ax, "z", xr, NX, y, NY, z, err, sizeof err) == 0);

    /* all NaN, non-monotonic grid, too small a grid */
    double zn[NX * NY];
    for (int i = 0; i < NX * NY; i++)
        zn[i] = NAN;
    out_path(path, sizeof path, "map_nan.svg");
    LF_CHECK(cli_plot_map(path, &ax, "z", x, NX, y, NY, zn, err, sizeof err) == -1);
    LF_CHECK(strstr(err, "NaN") != NULL);
    LF_CHECK(!exists(path));
    double xb[NX];
    memcpy(xb, x, sizeof xb);
    xb[7] = xb[6];
    LF_CHECK(cli_plot_map(path, &ax, "z", xb, NX, y, NY, z, err, sizeof err) == -1);
    LF_CHECK(strstr(err, "monotonic") != NULL);
    LF_CHECK(cli_plot_map(path, &ax, "z", x, 1, y, NY, z, err, sizeof err) == -1);
    LF_CHECK(!exists(path));
    LF_CHECK(no_temporaries());
}

static void test_errors(void)
{
    double nan[4] = {NAN, NAN, NAN, NAN};
    cli_series s = {tt, nan, 4, "all NaN", 0};
    cli_axes ax = {0};
    ax.title = "x";
    char path[512], err[256] = "";
    out_path(path, sizeof path, "nan.svg");
    LF_CHECK(cli_plot_lines(path, &ax, &s, 1, err, sizeof err) == -1);
    LF_CHECK(strstr(err, "nothing to plot") != NULL);
    LF_CHECK(!exists(path));
    LF_CHECK(cli_plot_lines(path, &ax, &s, 0, err, sizeof err) == -1); /* no series */
    LF_CHECK(!exists(path));
    cli_series bad = {NULL, NULL, 5, "no data", 0};
    LF_CHECK(cli_plot_lines(path, &ax, &bad, 1, err, sizeof err) == -1);
    LF_CHECK(strstr(err, "no data") != NULL);

    /* an unwritable path: -1, the path in the message, nothing created */
    cli_series ok = {tt, yc, N, NULL, 0};
    const char *nodir = "/nonexistent-leapflap-dir/fig.svg";
    err[0] = '\0';
    LF_CHECK(cli_plot_lines(nodir, &ax, &ok, 1, err, sizeof err) == -1);
    fprintf(stderr, "unwritable path message: %s\n", err);
    LF_CHECK(strstr(err, nodir) != NULL);
    LF_CHECK(!exists(nodir));
    LF_CHECK(cli_plot_map("/nonexistent-leapflap-dir/m.png", &ax, "z", tt, 2, tt, 2, yc, err,
                          sizeof err) == -1);
    /* a directory in the way of the final name: the temporary file is removed */
    out_path(path, sizeof path, "isadir.svg");
    LF_CHECK(mkdir(path, 0755) == 0 || errno == EEXIST);
    LF_CHECK(cli_plot_lines(path, &ax, &ok, 1, err, sizeof err) == -1);
    LF_CHECK(strstr(err, "rename") != NULL);
    rmdir(path);
    /* unknown format */
    out_path(path, sizeof path, "fig.pdf");
    LF_CHECK(cli_plot_lines(path, &ax, &ok, 1, err, sizeof err) == -1);
    LF_CHECK(strstr(err, ".svg or .png") != NULL);
    LF_CHECK(!exists(path));
    LF_CHECK(no_temporaries());

    /* PLplot's state is clean after the failures: a figure still works */
    out_path(path, sizeof path, "after_errors.svg");
    LF_CHECK(cli_plot_lines(path, &ax, &ok, 1, err, sizeof err) == 0);
    LF_CHECK(exists(path));
}

/* cli_plot_save: every write, the flush and the close are checked. */
static void test_save(void)
{
    char path[512];
    long len = 0;
    out_path(path, sizeof path, "save.txt");
    FILE *fp = fopen(path, "wb");
    LF_CHECK(fp != NULL);
    if (fp)
        LF_CHECK(cli_plot_save(fp, "figure\n", 7) == 0);
    char *back = slurp(path, &len);
    LF_CHECK(back && len == 7 && memcmp(back, "figure\n", 7) == 0);
    free(back);
    remove(path);

    /* a full disk: the data sit in the stdio buffer and fail at the flush */
    fp = fopen("/dev/full", "wb");
    LF_CHECK(fp != NULL);
    if (fp) {
        errno = 0;
        LF_CHECK(cli_plot_save(fp, "x", 1) == -1);
        LF_CHECK(errno == ENOSPC);
    }
    /* more than a buffer's worth: the failure comes from fwrite itself */
    enum { BIG = 1 << 20 };
    char *big = calloc(BIG, 1);
    fp = fopen("/dev/full", "wb");
    LF_CHECK(big && fp);
    if (big && fp) {
        errno = 0;
        LF_CHECK(cli_plot_save(fp, big, BIG) == -1);
        LF_CHECK(errno == ENOSPC);
    } else if (fp) {
        fclose(fp);
    }
    free(big);
    /* a stream that already failed is reported even if the flush succeeds */
    fp = fopen("/dev/full", "wb");
    LF_CHECK(fp != NULL);
    if (fp) {
        setvbuf(fp, NULL, _IONBF, 0);
        LF_CHECK(fputc('x', fp) == EOF && ferror(fp));
        LF_CHECK(cli_plot_save(fp, NULL, 0) == -1);
    }
}

/* The message names the figure once ("figure PATH: ..."). */
static int names_once(const char *err, const char *path)
{
    const char *p = strstr(err, path);
    return p && !strstr(p + strlen(path), path);
}

/* A write that fails part-way through (here: over the file size limit, as a
 * full disk would) must not leave a cut-off figure under the final name, nor
 * a temporary file, nor touch an earlier complete file. */
static void test_write_failure(void)
{
    cli_series s[3] = {{tt, ys, N, "sine", 0}, {tt, yc, N, "cosine", 1}, {tt, yg, N, "gauss", 4}};
    cli_axes ax = {0};
    ax.title = "Too big for the file size limit";
    char path[512], png[512], err[512] = "";
    out_path(path, sizeof path, "limit.svg");
    out_path(png, sizeof png, "limit.png");
    FILE *old = fopen(path, "wb");
    LF_CHECK(old != NULL);
    if (old) {
        fputs("<svg>earlier</svg>\n", old);
        fclose(old);
    }

    struct rlimit saved, lim;
    LF_CHECK(getrlimit(RLIMIT_FSIZE, &saved) == 0);
    lim = saved;
    lim.rlim_cur = 16384; /* the figures are > 50 kB */
    void (*prev)(int) = signal(SIGXFSZ, SIG_IGN);
    LF_CHECK(setrlimit(RLIMIT_FSIZE, &lim) == 0);
    int rc_svg = cli_plot_lines(path, &ax, s, 3, err, sizeof err);
    char err_png[512] = "";
    int rc_png = cli_plot_lines(png, &ax, s, 3, err_png, sizeof err_png);
    LF_CHECK(setrlimit(RLIMIT_FSIZE, &saved) == 0);
    signal(SIGXFSZ, prev);

    fprintf(stderr, "write failure messages: %s | %s\n", err, err_png);
    LF_CHECK(rc_svg == -1);
    LF_CHECK(names_once(err, path));
    LF_CHECK(strstr(err, strerror(EFBIG)) != NULL);
    long len = 0;
    char *back = slurp(path, &len);
    LF_CHECK(back && strcmp(back, "<svg>earlier</svg>\n") == 0); /* the earlier file stands */
    free(back);
    LF_CHECK(rc_png == -1);
    LF_CHECK(names_once(err_png, png));
    LF_CHECK(!exists(png));
    LF_CHECK(no_temporaries());

    /* within the limit again, the same figure is written whole */
    LF_CHECK(cli_plot_lines(path, &ax, s, 3, err, sizeof err) == 0);
    const char *want[] = {"Too big for the file size limit", NULL};
    check_svg(path, want);
    LF_CHECK(no_temporaries());
}

int main(void)
{
    mkdir(LF_TEST_OUT_DIR, 0755);
    make_data();
    LF_RUN(test_lines);
    LF_RUN(test_panels);
    LF_RUN(test_map);
    LF_RUN(test_errors);
    LF_RUN(test_save);
    LF_RUN(test_write_failure);
    LF_TEST_MAIN_END();
}

/* SPDX-License-Identifier: MIT */
/* The HTML report: every figure of the pipeline on one self-contained page
 * (inline SVG from cli/plot.h, inline CSS and JS, nothing fetched), an
 * animation of the leap and the first wing beats, and the reproduction table
 * (each number and figure the paper reports, ours beside it, the difference
 * and a verdict), also written as reproduction.csv / reproduction.md and
 * given to --json. The report renders: the paper's cases, the runs behind
 * its figures and every row of the table are the library's reproduction
 * module (include/leapflap/repro.h). It is its own CMake target
 * (leapflap_report), kept out of the library because of PLplot's global
 * state.
 *
 * The first part of this header is what other commands call (`leapflap run`
 * hands its results to cli_report_write_cases); the rest is the report's own
 * machinery, shared by cli/report*.c only. */
#ifndef LF_REPORT_H
#define LF_REPORT_H

#include <stddef.h>
#include <stdio.h>

#include "cli.h"
#include "json.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "leapflap/repro.h"
#include "plot.h"

/* ---- called by other commands ---------------------------------------------- */

/* Write o->outdir/index.html, reproduction.csv and reproduction.md for model
 * @p m (already configured), with sweep maps from @p sweep_path (a sweep CSV
 * or a `leapflap sweep --out` directory; NULL for none). Messages go to
 * stderr (progress unless o->quiet); nothing is printed on stdout. Returns an
 * exit code: 0 when the report was written (even if some stage of the model
 * failed: a failure is a finding the report states in words), 1 when the
 * report could not be written, 2 for bad input (e.g. an unreadable sweep). */
int cli_report_write(const cli_opts *o, const lf_model *m, const char *sweep_path);

/* The same, adding a "report" object (files written, figure count, the
 * reproduction table and its verdict counts) to @p parent when non-NULL. */
int cli_report_write_json(const cli_opts *o, const lf_model *m, const char *sweep_path,
                          cli_json *parent);

/* cli_report_write_json with the paper's cases already run (@p res, from the
 * library's lf_repro_* functions on the same model, include/leapflap/repro.h:
 * `leapflap run` runs them for its summary and hands them over, and the report
 * draws them instead of running them again), or NULL: the report runs them. */
int cli_report_write_cases(const cli_opts *o, const lf_model *m, const char *sweep_path,
                           cli_json *parent, const lf_repro_results *res);

/* ---- internal to cli/report*.c ---------------------------------------------- */

/* A growable text buffer. On allocation failure it stops growing and sets
 * failed; the writer then reports "out of memory" once. */
typedef struct cli_rep_buf {
    char *s;
    size_t len, cap;
    int failed;
} cli_rep_buf;

void cli_rep_buf_free(cli_rep_buf *b);
void cli_rep_puts(cli_rep_buf *b, const char *s);
void cli_rep_putn(cli_rep_buf *b, const char *s, size_t n);
void cli_rep_printf(cli_rep_buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Text with & < > " escaped for HTML element content and attribute values. */
void cli_rep_esc(cli_rep_buf *b, const char *s);

/* Verdicts: the library's one vocabulary (lf_verdict, lf_verdict_name; repro.h). */

/* Rows of the reproduction table: the library's lf_repro_row (repro.h). */

/* A figure registered in the report. */
typedef struct cli_rep_fig {
    char id[40];
    int ok; /* 1 drawn and inlined, 0 failed (the page says why) */
} cli_rep_fig;

#define CLI_REP_MAX_FIGS 64

/* The ballistic leap of the configured vehicle (wings off), run once by the
 * library (lf_repro_ballistic_run) and used by the leg, leap and animation
 * sections. */
typedef struct cli_rep_leap {
    int ran;                     /* lf_leap_run returned LF_OK (whatever the outcome) */
    lf_leap_result res;          /* its result */
    const lf_leap_sample *s;     /* its samples (of bal) */
    size_t n;                    /* number of samples */
    int have_chain;              /* chain built (poses can be drawn) */
    lf_leap_chain chain;         /* the vehicle as a mechanical chain */
    char why[LF_ERROR_MSG_SIZE]; /* why it did not run */
    lf_repro_ballistic own;      /* the report's own run, when none was handed over */
} cli_rep_leap;

/* Everything the report carries while it is built. */
typedef struct cli_report {
    const cli_opts *o;
    const lf_model *m;
    cli_rep_buf body;   /* the sections, in order */
    cli_rep_buf toc;    /* table of contents entries */
    cli_rep_buf anim;   /* the animation block (SVG + data + JS), placed in its own section */
    lf_repro_table tab; /* the reproduction table (repro.h) */
    cli_rep_fig figs[CLI_REP_MAX_FIGS];
    int nfigs, nfig_ok;
    int nsection;     /* sections written so far (for numbering) */
    char anchor[40];  /* id of the section being written */
    int ngroups;      /* figure groups in it (ids figs-<anchor>-<n>) */
    int stage_failed; /* number of stages that failed (reported in the page) */
    char tmpdir[4096];
    char err[LF_ERROR_MSG_SIZE];
    cli_rep_leap leap;           /* the ballistic leap (cli_rep_leap_compute) */
    const lf_repro_results *res; /* the paper's cases already run, or NULL */
} cli_report;

/* Sections (each appends to r->body and r->tab; a stage failure is written
 * into the page and counted in r->stage_failed, never returned as an error). */
void cli_rep_section_begin(cli_report *r, const char *anchor, const char *title, const char *intro);
void cli_rep_section_end(cli_report *r);
/* A paragraph box stating that something failed or is not available. */
void cli_rep_notice(cli_report *r, const char *kind, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

void cli_rep_leap_compute(cli_report *r); /* fills r->leap; call before the sections */
void cli_rep_leap_free(cli_rep_leap *l);
void cli_rep_section_linkage(cli_report *r);
void cli_rep_section_leap(cli_report *r);
void cli_rep_section_wing(cli_report *r);
void cli_rep_section_flight(cli_report *r);
/* "What it takes to fly" ([control] on only; cli/report_fly.c) */
void cli_rep_section_fly(cli_report *r);
/* -1 on unreadable input; with r == NULL it only reads and checks the sweep (report.c does
 * this before anything is computed or written) */
int cli_rep_section_sweep(cli_report *r, const char *sweep_path);

/* Figures: drawn with cli/plot.h into a temporary SVG, inlined, deleted.
 * @p caption names what is shown with units. Return 0 on success, -1 when the
 * figure could not be drawn (the page then says why in its place). */
int cli_rep_fig_lines(cli_report *r, const char *id, const char *caption, const cli_axes *ax,
                      const cli_series *s, int ns);
int cli_rep_fig_panels(cli_report *r, const char *id, const char *caption, const char *title,
                       const char *xlabel, int npanels, const char *const *ylabels,
                       const cli_series *series, const int *first, const int *count);
int cli_rep_fig_map(cli_report *r, const char *id, const char *caption, const cli_axes *ax,
                    const char *zlabel, const double *x, int nx, const double *y, int ny,
                    const double *z);
/* Open / close a row of figures side by side (two per row on wide screens). */
void cli_rep_figs_begin(cli_report *r);
void cli_rep_figs_end(cli_report *r);
/* A strip of key numbers ("value" big, "label" small below). */
void cli_rep_kv_begin(cli_report *r);
void cli_rep_kv(cli_report *r, const char *label, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void cli_rep_kv_end(cli_report *r);

/* Read an SVG file and append it to @p b as inline SVG (XML prolog and
 * DOCTYPE dropped, fixed size replaced by a responsive width, ids made
 * unique with @p idprefix). 0 on success, -1 with a message in err. */
int cli_rep_inline_svg(cli_rep_buf *b, const char *path, const char *idprefix, char *err,
                       size_t errlen);

/* Reproduction rows: made by the library into r->tab (lf_repro_rows_*, repro.h). */
/* Render the table as HTML into r->body, and write CSV / Markdown files. */
void cli_rep_repro_html(cli_report *r, cli_rep_buf *b);
int cli_rep_repro_write_csv(const cli_report *r, const char *dir);
int cli_rep_repro_write_md(const cli_report *r, const char *dir);
void cli_rep_repro_json(const cli_report *r, cli_json *obj);

/* The animation of the leap and the first wing beats: one frame per instant,
 * all in world coordinates (x forward, z up, metres). */
#define CLI_REP_ANIM_NPTS 7 /* leg polyline: toe, heel, O2, A, B, O4, O2 */
typedef struct cli_rep_anim_frame {
    double t_s;
    double x_m, z_m, pitch_rad;        /* body CoM and pitch */
    double leg_x_m[CLI_REP_ANIM_NPTS]; /* the leg, world */
    double leg_z_m[CLI_REP_ANIM_NPTS];
    double beta_rad; /* flapping angle (0 while the wings are held) */
    int phase;       /* 0 stance, 1 air */
} cli_rep_anim_frame;

/* Append the animation section (inline SVG, frame data, a few lines of JS). */
void cli_rep_anim_write(cli_report *r, const cli_rep_anim_frame *f, int n, double span_m,
                        double root_chord_m, double hinge_x_m, double hinge_z_m,
                        const char *caption);

#endif

/* SPDX-License-Identifier: MIT */
/* Comparison rows (include/leapflap/repro.h): one struct and one set of rules
 * for the rows of `leapflap run` and of the report's reproduction table. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/repro.h"

const char *lf_repro_num(char *buf, size_t n, double v, int sig)
{
    if (!isfinite(v)) {
        snprintf(buf, n, "\u2014");
    } else {
        snprintf(buf, n, "%.*g", sig, v == 0.0 ? 0.0 : v); /* no "-0" */
    }
    return buf;
}

lf_repro_row *lf_repro_row_add(lf_repro_table *t, const char *source, const char *quantity,
                               const char *unit)
{
    if (t->n == t->cap) {
        int cap = t->cap ? 2 * t->cap : 32;
        lf_repro_row *rows = realloc(t->r, (size_t)cap * sizeof *rows);
        if (!rows) {
            return NULL;
        }
        t->r = rows;
        t->cap = cap;
    }
    lf_repro_row *row = &t->r[t->n++];
    memset(row, 0, sizeof *row);
    snprintf(row->id, sizeof row->id, "R%02d", t->n);
    snprintf(row->source, sizeof row->source, "%s", source ? source : "");
    snprintf(row->quantity, sizeof row->quantity, "%s", quantity);
    snprintf(row->unit, sizeof row->unit, "%s", unit ? unit : "");
    row->paper = row->ours = row->diff = row->rel = NAN;
    row->verdict = LF_VERDICT_NOT_COMPUTED;
    return row;
}

void lf_repro_table_free(lf_repro_table *t)
{
    if (!t) {
        return;
    }
    free(t->r);
    memset(t, 0, sizeof *t);
}

lf_repro_row *lf_repro_row_plotted(lf_repro_table *t, const char *source, const char *quantity,
                                   const char *fig, const char *ours)
{
    lf_repro_row *w = lf_repro_row_add(t, source, quantity, "");
    if (w) {
        snprintf(w->paper_text, sizeof w->paper_text, "plotted only (no values in the text)");
        snprintf(w->ours_text, sizeof w->ours_text, "%s", ours);
        snprintf(w->fig, sizeof w->fig, "%s", fig);
        w->verdict = LF_VERDICT_CANNOT;
        lf_repro_row_note(w, "The figure's values are not in the paper's text and its image is "
                             "not available, so only what the text says about it can be "
                             "compared; ours is in the figure.");
    }
    return w;
}

void lf_repro_row_note(lf_repro_row *row, const char *fmt, ...)
{
    if (!row) {
        return;
    }
    size_t used = strlen(row->note);
    if (used + 2 >= sizeof row->note) {
        return;
    }
    if (used) {
        row->note[used++] = ' ';
        row->note[used] = '\0';
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(row->note + used, sizeof row->note - used, fmt, ap);
    va_end(ap);
}

void lf_repro_row_compare(lf_repro_row *row, double paper, double ours, double rtol, int sig,
                          lf_verdict otherwise)
{
    char a[48], b[48];
    const char *u = row->unit[0] && strcmp(row->unit, "1") != 0 ? row->unit : "";
    row->paper = paper;
    if (!row->paper_text[0]) {
        snprintf(row->paper_text, sizeof row->paper_text, "%s%s%s",
                 lf_repro_num(a, sizeof a, paper, sig), *u ? " " : "", u);
    }
    snprintf(row->criterion, sizeof row->criterion, "reproduced if within %g %%", 100.0 * rtol);
    if (!isfinite(ours)) {
        row->ours = NAN;
        if (!row->ours_text[0]) {
            snprintf(row->ours_text, sizeof row->ours_text, "not computed");
        }
        row->verdict = LF_VERDICT_NOT_COMPUTED;
        return;
    }
    row->ours = ours;
    if (!row->ours_text[0]) {
        snprintf(row->ours_text, sizeof row->ours_text, "%s%s%s",
                 lf_repro_num(b, sizeof b, ours, sig), *u ? " " : "", u);
    }
    row->diff = ours - paper;
    row->rel = paper != 0.0 ? (ours - paper) / fabs(paper) : NAN;
    if (isfinite(row->rel)) {
        snprintf(row->diff_text, sizeof row->diff_text, "%s%s%s%s (%+.1f %%)",
                 row->diff >= 0 ? "+" : "", lf_repro_num(a, sizeof a, row->diff, 3), *u ? " " : "",
                 u, 100.0 * row->rel);
    } else {
        snprintf(row->diff_text, sizeof row->diff_text, "%s%s%s%s", row->diff >= 0 ? "+" : "",
                 lf_repro_num(a, sizeof a, row->diff, 3), *u ? " " : "", u);
    }
    double tol = rtol * fabs(paper);
    row->verdict = fabs(row->diff) <= tol ? LF_VERDICT_REPRODUCED : otherwise;
}

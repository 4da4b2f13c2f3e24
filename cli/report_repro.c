/* SPDX-License-Identifier: MIT */
/* The reproduction table (its rows are the library's, repro.h): its HTML,
 * CSV, Markdown and JSON forms. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "outfile.h"
#include "report.h"

/* the verdicts' names are the library's (lf_verdict_name); their CSS classes */
static const char *const k_verdict_class[LF_NVERDICTS] = {"ok", "diff", "cannot", "notrun",
                                                          "notrun"};

/* Whether the tallies list verdict @p v with count @p n: every verdict of the
 * report's own rows always, "inputs differ" (a case moved off the paper's
 * inputs) only when it occurs. */
static int tally_shows(int v, int n)
{
    return v != LF_VERDICT_INPUTS_DIFFER || n > 0;
}

/* ---- HTML ---------------------------------------------------------------------- */

void cli_rep_repro_html(cli_report *r, cli_rep_buf *b)
{
    int count[LF_NVERDICTS] = {0};
    for (int i = 0; i < r->tab.n; i++) {
        count[r->tab.r[i].verdict]++;
    }
    cli_rep_puts(b, "<p class=\"tally\">");
    for (int v = 0; v < LF_NVERDICTS; v++) {
        if (!tally_shows(v, count[v])) {
            continue;
        }
        cli_rep_printf(b, "<span class=\"badge %s\">%d %s</span> ", k_verdict_class[v], count[v],
                       lf_verdict_name(v));
    }
    cli_rep_printf(b, "of %d results the paper reports.</p>\n", r->tab.n);
    cli_rep_puts(b,
                 "<div class=\"tablewrap\"><table class=\"repro\" id=\"repro-table\">\n"
                 "<colgroup><col style=\"width:3.5%\"><col style=\"width:7.5%\">"
                 "<col style=\"width:16%\"><col style=\"width:12.5%\"><col style=\"width:15%\">"
                 "<col style=\"width:9%\"><col style=\"width:11.5%\"><col style=\"width:25%\">"
                 "</colgroup>\n<thead><tr><th>#</th><th>where</th><th>quantity</th><th>paper</th>"
                 "<th>ours</th><th>difference</th><th>verdict</th><th>why / note</th></tr>"
                 "</thead>\n<tbody>\n");
    for (int i = 0; i < r->tab.n; i++) {
        const lf_repro_row *w = &r->tab.r[i];
        cli_rep_printf(b, "<tr class=\"%s\"><td>%s</td><td>", k_verdict_class[w->verdict], w->id);
        cli_rep_esc(b, w->source);
        cli_rep_puts(b, "</td><td>");
        cli_rep_esc(b, w->quantity);
        if (w->fig[0]) {
            cli_rep_printf(b, " <a class=\"figlink\" href=\"#fig-%s\">[figure]</a>", w->fig);
        }
        cli_rep_puts(b, "</td><td class=\"num\">");
        cli_rep_esc(b, w->paper_text);
        cli_rep_puts(b, "</td><td class=\"num\">");
        cli_rep_esc(b, w->ours_text);
        cli_rep_puts(b, "</td><td class=\"num\">");
        cli_rep_esc(b, w->diff_text);
        cli_rep_printf(b, "</td><td><span class=\"badge %s\">%s</span>",
                       k_verdict_class[w->verdict], lf_verdict_name(w->verdict));
        if (w->criterion[0]) {
            cli_rep_puts(b, "<br><small>");
            cli_rep_esc(b, w->criterion);
            cli_rep_puts(b, "</small>");
        }
        cli_rep_puts(b, "</td><td class=\"note\">");
        cli_rep_esc(b, w->note);
        cli_rep_puts(b, "</td></tr>\n");
    }
    cli_rep_puts(b, "</tbody></table></div>\n");
}

/* ---- CSV ----------------------------------------------------------------------- */

static void csv_text(FILE *f, const char *s)
{
    fputc('"', f);
    for (const char *p = s; *p; p++) {
        if (*p == '"') {
            fputc('"', f);
        }
        fputc(*p == '\n' ? ' ' : *p, f);
    }
    fputc('"', f);
}

static void csv_num(FILE *f, double v)
{
    if (isfinite(v)) {
        fprintf(f, "%.10g", v);
    }
}

int cli_rep_repro_write_csv(const cli_report *r, const char *dir)
{
    cli_outfile *of = cli_out_open(dir, "reproduction.csv");
    if (!of) {
        return -1;
    }
    FILE *f = cli_out_fp(of);
    fprintf(f, "id,source,quantity,unit,paper,paper_value,ours,ours_value,difference,"
               "relative_difference,criterion,verdict,note,figure\n");
    for (int i = 0; i < r->tab.n; i++) {
        const lf_repro_row *w = &r->tab.r[i];
        fprintf(f, "%s,", w->id);
        csv_text(f, w->source);
        fputc(',', f);
        csv_text(f, w->quantity);
        fputc(',', f);
        csv_text(f, w->unit);
        fputc(',', f);
        csv_text(f, w->paper_text);
        fputc(',', f);
        csv_num(f, w->paper);
        fputc(',', f);
        csv_text(f, w->ours_text);
        fputc(',', f);
        csv_num(f, w->ours);
        fputc(',', f);
        csv_num(f, w->diff);
        fputc(',', f);
        csv_num(f, w->rel);
        fputc(',', f);
        csv_text(f, w->criterion);
        fputc(',', f);
        csv_text(f, lf_verdict_name(w->verdict));
        fputc(',', f);
        csv_text(f, w->note);
        fputc(',', f);
        csv_text(f, w->fig);
        fputc('\n', f);
    }
    return cli_out_commit(of);
}

/* ---- Markdown ------------------------------------------------------------------ */

static void md_text(FILE *f, const char *s)
{
    for (const char *p = s; *p; p++) {
        if (*p == '|') {
            fputs("\\|", f);
        } else if (*p == '\n') {
            fputc(' ', f);
        } else {
            fputc(*p, f);
        }
    }
}

int cli_rep_repro_write_md(const cli_report *r, const char *dir)
{
    cli_outfile *of = cli_out_open(dir, "reproduction.md");
    if (!of) {
        return -1;
    }
    FILE *f = cli_out_fp(of);
    int count[LF_NVERDICTS] = {0};
    for (int i = 0; i < r->tab.n; i++) {
        count[r->tab.r[i].verdict]++;
    }
    fprintf(f, "%d rows: %d reproduced, %d differ, %d cannot be reproduced, %d not computed",
            r->tab.n, count[LF_VERDICT_REPRODUCED], count[LF_VERDICT_DIFFERS],
            count[LF_VERDICT_CANNOT], count[LF_VERDICT_NOT_COMPUTED]);
    if (tally_shows(LF_VERDICT_INPUTS_DIFFER, count[LF_VERDICT_INPUTS_DIFFER])) {
        fprintf(f, ", %d inputs differ", count[LF_VERDICT_INPUTS_DIFFER]);
    }
    fputs(".\n\n", f);
    fprintf(f, "| # | where | quantity | paper | ours | difference | verdict | why / note |\n"
               "|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < r->tab.n; i++) {
        const lf_repro_row *w = &r->tab.r[i];
        fprintf(f, "| %s | ", w->id);
        md_text(f, w->source);
        fputs(" | ", f);
        md_text(f, w->quantity);
        fputs(" | ", f);
        md_text(f, w->paper_text);
        fputs(" | ", f);
        md_text(f, w->ours_text);
        fputs(" | ", f);
        md_text(f, w->diff_text);
        fprintf(f, " | **%s**", lf_verdict_name(w->verdict));
        if (w->criterion[0]) {
            fputs(" (", f);
            md_text(f, w->criterion);
            fputs(")", f);
        }
        fputs(" | ", f);
        md_text(f, w->note);
        fputs(" |\n", f);
    }
    return cli_out_commit(of);
}

/* ---- JSON ---------------------------------------------------------------------- */

void cli_rep_repro_json(const cli_report *r, cli_json *obj)
{
    int count[LF_NVERDICTS] = {0};
    cli_json *arr = cli_json_array(obj, "reproduction");
    for (int i = 0; i < r->tab.n; i++) {
        const lf_repro_row *w = &r->tab.r[i];
        count[w->verdict]++;
        cli_json *o = cli_json_push_object(arr);
        cli_json_str(o, "id", w->id);
        cli_json_str(o, "source", w->source);
        cli_json_str(o, "quantity", w->quantity);
        cli_json_str(o, "unit", w->unit);
        cli_json_str(o, "paper", w->paper_text);
        cli_json_num(o, "paper_value", w->paper);
        cli_json_str(o, "ours", w->ours_text);
        cli_json_num(o, "ours_value", w->ours);
        cli_json_num(o, "difference", w->diff);
        cli_json_num(o, "relative_difference", w->rel);
        cli_json_str(o, "criterion", w->criterion);
        cli_json_str(o, "verdict", lf_verdict_name(w->verdict));
        cli_json_str(o, "note", w->note);
        if (w->fig[0]) {
            cli_json_str(o, "figure", w->fig);
        } else {
            cli_json_null(o, "figure");
        }
    }
    cli_json *c = cli_json_child(obj, "verdicts");
    cli_json_int(c, "reproduced", count[LF_VERDICT_REPRODUCED]);
    cli_json_int(c, "differs", count[LF_VERDICT_DIFFERS]);
    cli_json_int(c, "cannot_be_reproduced", count[LF_VERDICT_CANNOT]);
    cli_json_int(c, "not_computed", count[LF_VERDICT_NOT_COMPUTED]);
    cli_json_int(c, "inputs_differ", count[LF_VERDICT_INPUTS_DIFFER]);
}

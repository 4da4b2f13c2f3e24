/* SPDX-License-Identifier: MIT */
/* cli_report_write: run every stage for the model, collect the sections and
 * the reproduction table, and write one self-contained index.html (inline
 * SVG, CSS and JS; nothing is fetched from the network) plus
 * reproduction.csv and reproduction.md. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "outfile.h"
#include "report.h"

/* ---- the page around the sections ---------------------------------------------- */

static const char k_css[] =
    ":root{--fg:#1d2433;--muted:#5b6475;--line:#d9dee7;--bg:#f4f5f7;--ok:#1a7f37;"
    "--diff:#9a6700;--cannot:#c2252d;--notrun:#6e7781;--accent:#0b5cad}\n"
    "*{box-sizing:border-box}\n"
    "body{margin:0;background:var(--bg);color:var(--fg);font:15px/1.5 system-ui,-apple-system,"
    "'Segoe UI','DejaVu Sans','Liberation Sans',Arial,sans-serif}\n"
    "main{max-width:1240px;margin:0 auto;padding:20px 36px 60px;background:#fff;"
    "box-shadow:0 0 12px rgba(0,0,0,.06)}\n"
    "header.top{border-bottom:3px solid var(--accent);margin-bottom:12px}\n"
    "h1{font-size:1.9em;margin:.2em 0 .1em}h1 small{font-weight:400;color:var(--muted);"
    "font-size:.55em}\n"
    "h2{font-size:1.4em;border-bottom:2px solid var(--line);padding-bottom:.15em;"
    "margin:1.8em 0 .6em}\n"
    "h3{font-size:1.1em;margin:1.2em 0 .4em}\n"
    "p.meta{color:var(--muted);margin:.2em 0 .8em}\n"
    "p.intro{max-width:75em}\n"
    "nav.toc ul{columns:3;margin:.4em 0;padding-left:0;list-style:none}nav.toc "
    "a{color:var(--accent);"
    "text-decoration:none}\n"
    ".figs{display:grid;grid-template-columns:repeat(auto-fit,minmax(520px,1fr));gap:16px;"
    "margin:10px 0 16px}\n"
    "figure.fig{margin:0;border:1px solid var(--line);border-radius:6px;padding:8px;"
    "background:#fff}\n"
    "figure.fig svg.plot{width:100%;height:auto;display:block}\n"
    "figcaption{font-size:.88em;color:var(--muted);margin-top:6px}\n"
    ".kv{display:grid;grid-template-columns:repeat(auto-fill,minmax(200px,1fr));gap:8px;"
    "margin:10px 0}\n"
    ".kv div{background:#f3f5f8;border-radius:6px;padding:7px 10px;font-size:.86em;"
    "color:var(--muted)}\n"
    ".kv b{display:block;font-size:1.3em;color:var(--fg);font-variant-numeric:tabular-nums}\n"
    ".tablewrap{overflow-x:auto}\n"
    "table{border-collapse:collapse;width:100%;font-size:.86em}\n"
    "table.repro{table-layout:fixed;min-width:1100px}\n"
    "th,td{border-bottom:1px solid var(--line);padding:5px 7px;vertical-align:top;"
    "text-align:left}\n"
    "th{background:#eef1f5;position:sticky;top:0}\n"
    "td.num{font-variant-numeric:tabular-nums}\n"
    "td.note{color:#374151}\n"
    "tr.ok td:first-child{border-left:4px solid var(--ok)}tr.diff td:first-child{border-left:"
    "4px solid var(--diff)}tr.cannot td:first-child{border-left:4px solid var(--cannot)}"
    "tr.notrun td:first-child{border-left:4px solid var(--notrun)}\n"
    ".badge{display:inline-block;padding:1px 8px;border-radius:10px;font-size:.86em;"
    "font-weight:600;color:#fff}\n"
    "table.repro .badge{font-size:.8em;padding:1px 6px}\n"
    "p.tally .badge{white-space:nowrap}\n"
    ".badge.ok{background:var(--ok)}.badge.diff{background:var(--diff)}.badge.cannot{"
    "background:var(--cannot)}.badge.notrun{background:var(--notrun)}\n"
    "p.tally{font-size:1.02em}\n"
    ".notice{border-left:4px solid var(--diff);background:#fff8e6;padding:7px 12px;"
    "margin:8px 0}\n"
    ".notice.fail{border-color:var(--cannot);background:#fff0f0}\n"
    ".notice.info{border-color:var(--accent);background:#eef5fc}\n"
    "a.figlink{font-size:.85em;color:var(--accent)}\n"
    "pre.config{max-height:28em;overflow:auto;background:#f6f8fa;padding:10px;"
    "font-size:.8em;border:1px solid var(--line)}\n"
    "#selfcheck{font-size:.8em;color:var(--muted)}\n"
    ".anim{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}\n"
    ".anim svg{border:1px solid var(--line);border-radius:6px;background:#fbfcfe}\n"
    ".anim .ctl{margin:6px 0}.anim button{font:inherit;padding:2px 12px}\n"
    "footer{margin-top:3em;color:var(--muted);font-size:.85em}\n";

/* The page checks itself: every figure must hold a drawn SVG (a data line:
 * unfilled, >= 3 points, the plot wrapper's data width >= 1.5; or filled map
 * cells); the result is
 * written into #selfcheck (read back by tests/cli/report_browser.sh through
 * --dump-dom) and logged once on the console. */
static const char k_selfcheck_js[] =
    "(function(){\n"
    "var errs=[];window.addEventListener('error',function(e){errs.push(String(e.message));});\n"
    "function npts(el){var p=el.getAttribute('points');if(p)return p.trim().split(/\\s+/)"
    ".length;var d=el.getAttribute('d');return d?d.split(/[MLCQAZ]/i).length-1:0;}\n"
    "function check(){var figs=document.querySelectorAll('figure.fig');var bad=[],ok=0;\n"
    "figs.forEach(function(f){var s=f.querySelector('svg');var data=0;if(s){"
    "s.querySelectorAll('polyline,polygon,path').forEach(function(el){var w=parseFloat("
    "el.getAttribute('stroke-width')||'1'),f=(el.getAttribute('fill')||'none').toLowerCase(),"
    "fi=f!=='none'&&f!=='#ffffff'&&f!=='white';if(npts(el)>=3&&(fi||w>=1.5))data++;});}"
    "if(data>0){ok++;f.setAttribute('data-drawn',String(data));}else{bad.push(f.id);}});\n"
    "var st=document.getElementById('selfcheck');\n"
    "var good=(bad.length===0&&errs.length===0&&figs.length>0);\n"
    "st.setAttribute('data-status',good?'ok':'fail');st.setAttribute('data-figures',"
    "String(figs.length));st.setAttribute('data-drawn',String(ok));\n"
    "st.textContent='page self-check: '+ok+' of '+figs.length+' figures drawn'+(bad.length?"
    "'; empty: '+bad.join(', '):'')+(errs.length?'; script errors: '+errs.join('; '):'');\n"
    "console.log('leapflap-selfcheck: '+(good?'ok':'FAIL')+' '+ok+'/'+figs.length);}\n"
    "if(document.readyState==='loading'){document.addEventListener('DOMContentLoaded',check);}"
    "else{check();}\n"
    "})();\n";

static void put_config(cli_report *r)
{
    lf_model copy = *r->m;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_bind(&copy, &cfg, &err) != LF_OK) {
        cli_rep_notice(r, "fail", "The configuration could not be listed: %s", err.msg);
        return;
    }
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) {
        cli_rep_notice(r, "fail", "The configuration could not be listed: out of memory");
        return;
    }
    lf_config_dump(&cfg, f);
    fclose(f);
    cli_rep_puts(&r->body,
                 "<details><summary>Show the effective configuration (INI, SI units, "
                 "with each key's unit, range and meaning)</summary>\n<pre class=\"config\">");
    cli_rep_esc(&r->body, text ? text : "");
    cli_rep_puts(&r->body, "</pre></details>\n");
    free(text);
}

static void page(cli_report *r, cli_rep_buf *p)
{
    const char *cfgname = r->o->config_path ? r->o->config_path : "(built-in defaults)";
    cli_rep_puts(p, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                    "<title>leapflap report: ");
    cli_rep_esc(p, cfgname);
    cli_rep_puts(p, "</title>\n<style>\n");
    cli_rep_puts(p, k_css);
    cli_rep_puts(p, "</style>\n</head>\n<body>\n<main>\n<header class=\"top\">\n"
                    "<h1>Leaping ornithopter <small>leapflap ");
    cli_rep_esc(p, lf_version());
    cli_rep_puts(p, " report</small></h1>\n<p class=\"meta\">Configuration: <code>");
    cli_rep_esc(p, cfgname);
    cli_rep_puts(p, "</code>");
    for (int k = 0; k < r->o->nsets; k++) {
        cli_rep_puts(p, " <code>--set ");
        cli_rep_esc(p, r->o->sets[k]);
        cli_rep_puts(p, "</code>");
    }
    cli_rep_puts(p, ". The paper: <i>Autonomous ornithopter using leaping mechanism for "
                    "launching</i> (a spring-driven four-bar leg, DeLaurier Modified Strip Theory "
                    "wings, longitudinal flight). SI units; angles in degrees where marked.</p>\n");
    cli_rep_puts(p, "</header>\n<nav class=\"toc\"><b>Contents</b><ul>\n"
                    "<li><a href=\"#reproduction\">1. Reproduction of the paper</a></li>\n");
    if (r->toc.s) {
        cli_rep_puts(p, r->toc.s);
    }
    cli_rep_puts(p, "</ul></nav>\n");
    if (r->stage_failed) {
        cli_rep_printf(p,
                       "<p class=\"notice fail\">%d stage(s) of the model failed for this "
                       "configuration; their sections say why.</p>\n",
                       r->stage_failed);
    }
    cli_rep_puts(p, "<section id=\"reproduction\">\n<h2>1. Reproduction of the paper</h2>\n"
                    "<p class=\"intro\">Each number and figure the paper reports, our simulated "
                    "value beside it, the difference and a verdict: <b>reproduced</b> (within the "
                    "stated criterion), <b>differs</b> (computed, outside it; the note says why), "
                    "<b>cannot be reproduced</b> (the paper's value contradicts its own other "
                    "numbers or lacks the data needed; see <code>ERRATA.md</code>), or <b>not "
                    "computed</b> (our stage failed; the note says why). The same table is in "
                    "<code>reproduction.csv</code> and <code>reproduction.md</code>.</p>\n");
    cli_rep_repro_html(r, p);
    cli_rep_puts(p, "</section>\n");
    if (r->body.s) {
        cli_rep_puts(p, r->body.s);
    }
    cli_rep_puts(p, "<footer><p>Made by <code>leapflap report</code>");
    cli_rep_puts(p, ". Figures drawn with PLplot (SVG), inlined; the page needs no network. "
                    "<span id=\"selfcheck\" data-status=\"pending\">page self-check: not run "
                    "(JavaScript off)</span></p></footer>\n</main>\n<script>\n");
    cli_rep_puts(p, k_selfcheck_js);
    cli_rep_puts(p, "</script>\n</body>\n</html>\n");
}

/* ---- the temporary figure directory -------------------------------------------- */

static int make_tmpdir(cli_report *r)
{
    snprintf(r->tmpdir, sizeof r->tmpdir, "%s/.report-figures.%ld", r->o->outdir, (long)getpid());
    if (mkdir(r->tmpdir, 0777) != 0 && errno != EEXIST) {
        cli_error(r->o->cmd, "cannot create %s: %s", r->tmpdir, strerror(errno));
        return -1;
    }
    return 0;
}

static void remove_tmpdir(cli_report *r)
{
    rmdir(r->tmpdir); /* every figure file was unlinked after inlining */
}

/* ---- entry points -------------------------------------------------------------- */

int cli_report_write_cases(const cli_opts *o, const lf_model *m, const char *sweep_path,
                           cli_json *parent, const lf_repro_results *res)
{
    cli_report r;
    memset(&r, 0, sizeof r);
    r.o = o;
    r.m = m;
    r.res = res;
    r.nsection = 1; /* section 1 is the reproduction table, placed first */
    /* bad input is found before anything is computed or written */
    if (sweep_path && cli_rep_section_sweep(NULL, sweep_path) != 0) {
        return CLI_EXIT_USAGE;
    }
    if (cli_make_outdir(o) != 0) {
        return CLI_EXIT_USAGE;
    }
    if (make_tmpdir(&r) != 0) {
        return CLI_EXIT_FAIL;
    }
    int rc = CLI_EXIT_OK;

    cli_info(o, "report section: leap (computing)");
    cli_rep_leap_compute(&r);
    cli_info(o, "report section: leg synthesis");
    cli_rep_section_linkage(&r);
    cli_rep_section_leap(&r);
    cli_info(o, "report section: wing");
    cli_rep_section_wing(&r);
    cli_info(o, "report section: flights");
    cli_rep_section_flight(&r);
    if (m->control.enabled) {
        cli_info(o, "report section: what it takes to fly (the flight from rest, a Monte Carlo)");
        cli_rep_section_fly(&r);
    }
    if (sweep_path) {
        cli_info(o, "report section: sweep maps from %s", sweep_path);
        if (cli_rep_section_sweep(&r, sweep_path) != 0) {
            rc = CLI_EXIT_USAGE; /* it changed since it was checked: write nothing */
        }
    }
    cli_rep_section_begin(&r, "configuration", "Configuration",
                          "Every parameter in effect for this report, as <code>leapflap config "
                          "dump</code> prints it; the file can be read back with "
                          "<code>--config</code>.");
    put_config(&r);
    cli_rep_section_end(&r);

    cli_rep_buf html = {0};
    page(&r, &html);
    if (rc != CLI_EXIT_OK) {
        /* nothing written */
    } else if (html.failed || r.body.failed || r.toc.failed) {
        cli_error(o->cmd, "out of memory while composing the report");
        rc = CLI_EXIT_FAIL;
    } else {
        cli_outfile *of = cli_out_open(o->outdir, "index.html");
        if (!of) {
            rc = CLI_EXIT_FAIL;
        } else {
            errno = 0;
            if (fwrite(html.s, 1, html.len, cli_out_fp(of)) != html.len) {
                cli_error(o->cmd, "writing %s failed: %s", cli_out_path(of),
                          strerror(errno ? errno : EIO));
                cli_out_abort(of);
                rc = CLI_EXIT_FAIL;
            } else if (cli_out_commit(of) != 0) {
                rc = CLI_EXIT_FAIL;
            }
        }
    }
    if (rc != CLI_EXIT_USAGE && (cli_rep_repro_write_csv(&r, o->outdir) != 0 ||
                                 cli_rep_repro_write_md(&r, o->outdir) != 0)) {
        rc = CLI_EXIT_FAIL;
    }
    remove_tmpdir(&r);
    if (rc == CLI_EXIT_OK) {
        cli_info(o, "wrote %s/index.html (%d figures, %d rows in the reproduction table)",
                 o->outdir, r.nfig_ok, r.tab.n);
    }
    if (parent && rc != CLI_EXIT_USAGE) {
        cli_json *j = cli_json_child(parent, "report");
        char path[4200];
        cli_json_str(j, "index_html", cli_path(o, "index.html", path, sizeof path));
        cli_json_str(j, "reproduction_csv", cli_path(o, "reproduction.csv", path, sizeof path));
        cli_json_str(j, "reproduction_md", cli_path(o, "reproduction.md", path, sizeof path));
        cli_json_int(j, "figures", r.nfig_ok);
        cli_json_int(j, "figures_failed", r.nfigs - r.nfig_ok);
        cli_json_int(j, "stages_failed", r.stage_failed);
        cli_json *figs = cli_json_array(j, "figure_ids");
        for (int i = 0; i < r.nfigs; i++) {
            if (r.figs[i].ok) {
                cli_json_push_str(figs, r.figs[i].id);
            }
        }
        cli_rep_repro_json(&r, j);
    }
    cli_rep_buf_free(&html);
    cli_rep_buf_free(&r.body);
    cli_rep_buf_free(&r.toc);
    cli_rep_buf_free(&r.anim);
    cli_rep_leap_free(&r.leap);
    lf_repro_table_free(&r.tab);
    return rc;
}

int cli_report_write_json(const cli_opts *o, const lf_model *m, const char *sweep_path,
                          cli_json *parent)
{
    return cli_report_write_cases(o, m, sweep_path, parent, NULL);
}

int cli_report_write(const cli_opts *o, const lf_model *m, const char *sweep_path)
{
    return cli_report_write_cases(o, m, sweep_path, NULL, NULL);
}

/* SPDX-License-Identifier: MIT */
/* leapflap report: the self-contained HTML report with the reproduction table. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/model.h"
#include "report.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap report [--config FILE] [--set SECTION.KEY=VAL ...] [--out DIR]\n"
            "                       [--sweep SWEEP_CSV_OR_DIR] [--json] [--quiet]\n\n"
            "Runs every stage for the configured vehicle (leg synthesis, leap, wing, the\n"
            "paper's flights) and writes into DIR (default: leapflap-out):\n"
            "  index.html         one self-contained page (inline SVG figures, CSS and JS; no\n"
            "                     network needed): leg at its poses, coupler curve and\n"
            "                     transmission angle [deg]; leap height [m], speed [m/s],\n"
            "                     kinetic energy [J] and ground reaction [N, body weights]\n"
            "                     over time [s]; wing C_L(t), C_T(t) [1] and span loads [N/m];\n"
            "                     flights x(t), z(t) [m], lift [N], the hand-over of leg and\n"
            "                     wing forces [N]; sweep maps; an animation of the leap and\n"
            "                     the first wing beats; and the reproduction table\n"
            "  reproduction.csv   the table: paper value, ours, difference, verdict, note\n"
            "  reproduction.md    the same as a Markdown table\n\n"
            "Options:\n"
            "  --sweep PATH       add maps of a sweep: its CSV file, or the --out directory of\n"
            "                     a finished `leapflap sweep` (axes and metrics in the units of\n"
            "                     their column names); read and checked before anything is\n"
            "                     computed: a bad one exits 2 and writes nothing\n\n"
            "--json prints {\"command\": \"report\", \"report\": {index_html, figures, "
            "reproduction: [...],\nverdicts: {...}}} on stdout. --no-figures is accepted and "
            "ignored (the page is its figures).\n\n%s",
            cli_common_help);
}

int cli_cmd_report(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "report");
    const char *sweep = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        }
        int r = cli_common_opt(argc, argv, &i, &o);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r > 0) {
            continue;
        }
        r = cli_opt_value(argc, argv, &i, "--sweep", &sweep);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r > 0) {
            continue;
        }
        cli_error(o.cmd, "unknown option '%s' (see leapflap help report)", a);
        return CLI_EXIT_USAGE;
    }

    lf_model m;
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&m, &cfg, &err) != LF_OK) {
        return cli_fail_json(&o, &err);
    }
    int rc = cli_load_config(&cfg, &o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    cli_json *root = o.json ? cli_json_object() : NULL;
    if (root) {
        cli_json_str(root, "command", "report");
    }
    rc = cli_report_write_json(&o, &m, sweep, root);
    if (root) {
        cli_json_int(root, "exit_code", rc);
        cli_json_print(root, stdout);
        cli_json_free(root);
    }
    return rc;
}

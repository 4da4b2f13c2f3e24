/* SPDX-License-Identifier: MIT */
/* leapflap export mjcf: the configured vehicle (leg four-bar, body, spring,
 * stop, foot contacts) as a MuJoCo MJCF model (docs/leap.md). */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "outfile.h"

static void usage(FILE *out)
{
    fprintf(out, "usage: leapflap export mjcf [--config FILE] [--set SECTION.KEY=VAL ...]\n"
                 "                            [--file NAME] [--stdout] [--json] [--out DIR]\n"
                 "\n"
                 "Write the leap stage's vehicle as a MuJoCo MJCF model (XML, SI units: m, kg, s,\n"
                 "rad): the foot on a planar root joint (slide x [m], slide z [m], hinge pitch\n"
                 "[rad]), crank and rocker hinged on it, the coupler on the crank with the body\n"
                 "welded to it, the loop closed by an equality constraint at joint B, the torsion\n"
                 "spring as joint stiffness [N*m/rad] with springref [rad], damping [N*m*s/rad],\n"
                 "the mechanical stop as a joint range, toe and heel spheres on a ground plane.\n"
                 "The model starts in the crouch with every joint at 0.\n"
                 "\n"
                 "Options:\n"
                 "  --file NAME            file name in --out (default leapflap_leap.xml)\n"
                 "  --stdout               print the XML on stdout instead (not with --json)\n"
                 "JSON keys: format, path, bytes.\n\n");
    fputs(cli_common_help, out);
}

int cli_cmd_export(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "export");
    const char *file = "leapflap_leap.xml", *what = NULL;
    int to_stdout = 0;
    for (int i = 1; i < argc; i++) {
        int r;
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        } else if (strcmp(argv[i], "--stdout") == 0) {
            to_stdout = 1;
        } else if ((r = cli_opt_value(argc, argv, &i, "--file", &file)) != 0) {
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            size_t len = strlen(file);
            if (!file[0] || strchr(file, '/') || strcmp(file, ".") == 0 ||
                strcmp(file, "..") == 0 || isspace((unsigned char)file[0]) ||
                isspace((unsigned char)file[len ? len - 1 : 0])) {
                cli_error(o.cmd,
                          "--file '%s': give a plain file name, without a directory (that is "
                          "--out) and without leading or trailing blanks",
                          file);
                return CLI_EXIT_USAGE;
            }
        } else if (argv[i][0] != '-' && !what) {
            what = argv[i];
        } else {
            r = cli_common_opt(argc, argv, &i, &o);
            if (r < 0) {
                return CLI_EXIT_USAGE;
            }
            if (r == 0) {
                cli_error(o.cmd, "unknown option '%s' (see leapflap help export)", argv[i]);
                return CLI_EXIT_USAGE;
            }
        }
    }
    if (!what) {
        cli_error(o.cmd, "what to export is missing: leapflap export mjcf");
        return CLI_EXIT_USAGE;
    }
    if (strcmp(what, "mjcf") != 0) {
        cli_error(o.cmd, "unknown export format '%s' (known: mjcf)", what);
        return CLI_EXIT_USAGE;
    }
    if (to_stdout && o.json) {
        cli_error(o.cmd, "--stdout and --json both want stdout: choose one");
        return CLI_EXIT_USAGE;
    }
    static lf_model m;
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
    long n = lf_leap_export_mjcf(&m.leg, &m.body, &m.spring, &m.leap, NULL, 0, &err);
    if (n < 0) {
        return cli_fail_json(&o, &err);
    }
    char *xml = malloc((size_t)n + 1);
    if (!xml) {
        cli_error(o.cmd, "out of memory for %ld bytes of XML", n);
        return CLI_EXIT_FAIL;
    }
    lf_leap_export_mjcf(&m.leg, &m.body, &m.spring, &m.leap, xml, (size_t)n + 1, &err);
    if (to_stdout) {
        fputs(xml, stdout);
        free(xml);
        return CLI_EXIT_OK;
    }
    cli_outfile *f = NULL;
    if (cli_make_outdir(&o) != 0) {
        free(xml);
        return CLI_EXIT_USAGE;
    }
    if (!(f = cli_out_open(o.outdir, file))) {
        free(xml);
        return CLI_EXIT_FAIL;
    }
    fputs(xml, cli_out_fp(f));
    free(xml);
    char path[4096];
    snprintf(path, sizeof path, "%s", cli_out_path(f));
    if (cli_out_commit(f) != 0) {
        return CLI_EXIT_FAIL;
    }
    if (o.json) {
        cli_json *j = cli_json_object();
        cli_json_str(j, "format", "mjcf");
        cli_json_str(j, "path", path);
        cli_json_int(j, "bytes", n);
        cli_json_print(j, stdout);
        cli_json_free(j);
    } else {
        cli_info(&o, "wrote %s (%ld bytes)", path, n);
    }
    return CLI_EXIT_OK;
}

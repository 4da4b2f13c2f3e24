/* SPDX-License-Identifier: MIT */
/* leapflap config dump | keys */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "leapflap/model.h"
#include "leapflap/sweep.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap config dump [--config FILE] [--set SECTION.KEY=VAL ...]\n"
            "       leapflap config keys [--markdown]\n\n"
            "dump  prints the effective configuration (defaults, then FILE, then --set) as INI\n"
            "      in SI units, with each key's unit, allowed range and meaning; the output can\n"
            "      be read back with --config.\n"
            "keys  lists every parameter: section, key, type, unit, default, range, meaning\n"
            "      (--markdown: as a Markdown table, as in docs/config.md).\n\n%s",
            cli_common_help);
}

static void print_keys(const lf_config *cfg, int markdown)
{
    if (markdown) {
        printf("| section | key | type | unit | default | range | meaning |\n");
        printf("|---|---|---|---|---|---|---|\n");
    }
    for (int t = 0; t < cfg->nbind; t++) {
        const lf_param_table *tab = cfg->table[t];
        for (size_t i = 0; i < tab->nrows; i++) {
            const lf_param *p = &tab->rows[i];
            static const char *const tn[] = {"real", "integer", "bool", "choice", "list"};
            char val[512], range[128] = "";
            lf_param_format(p, cfg->base[t], val, sizeof val);
            if (p->type == LF_PT_ENUM) {
                size_t used = 0;
                for (int k = 0; p->choices && p->choices[k]; k++) {
                    int w = snprintf(range + used, sizeof range - used, "%s%s", k ? "/" : "",
                                     p->choices[k]);
                    if (w < 0 || (size_t)w >= sizeof range - used) {
                        break;
                    }
                    used += (size_t)w;
                }
            } else if (p->type != LF_PT_BOOL) {
                /* the bounds as the parser compares them: shortest round-trip text */
                char lo[40], hi[40];
                lf_format_double(p->min, lo, sizeof lo);
                lf_format_double(p->max, hi, sizeof hi);
                snprintf(range, sizeof range, "%s%s, %s%s", (p->flags & LF_PF_MIN_EXCL) ? "(" : "[",
                         lo, hi, (p->flags & LF_PF_MAX_EXCL) ? ")" : "]");
            }
            if (markdown) {
                printf("| %s | `%s` | %s | %s | %s | %s | %s |\n", p->section, p->key, tn[p->type],
                       p->unit, val, range, p->doc);
            } else {
                printf("%s.%s\t%s\t%s\t%s\t%s\t%s\n", p->section, p->key, tn[p->type], p->unit, val,
                       range, p->doc);
            }
        }
    }
}

int cli_cmd_config(int argc, char **argv)
{
    cli_opts o;
    cli_opts_init(&o, "config");
    if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? CLI_EXIT_USAGE : CLI_EXIT_OK;
    }
    const char *sub = argv[1];
    int markdown = 0;
    for (int i = 2; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        }
        if (strcmp(argv[i], "--markdown") == 0) {
            markdown = 1;
            continue;
        }
        int r = cli_common_opt(argc, argv, &i, &o);
        if (r < 0) {
            return CLI_EXIT_USAGE;
        }
        if (r == 0) {
            cli_error("config", "unknown option '%s' (see leapflap help config)", argv[i]);
            return CLI_EXIT_USAGE;
        }
    }
    static lf_model model; /* large; not on the stack */
    lf_config cfg;
    lf_error err;
    lf_error_clear(&err);
    if (lf_model_init(&model, &cfg, &err) != LF_OK) {
        return cli_fail("config", &err);
    }
    int rc = cli_load_config(&cfg, &o);
    if (rc != CLI_EXIT_OK) {
        return rc;
    }
    if (strcmp(sub, "dump") == 0) {
        return lf_config_dump(&cfg, stdout) == LF_OK ? CLI_EXIT_OK : CLI_EXIT_FAIL;
    }
    if (strcmp(sub, "keys") == 0) {
        print_keys(&cfg, markdown);
        return CLI_EXIT_OK;
    }
    cli_error("config", "unknown subcommand '%s' (expected dump or keys)", sub);
    return CLI_EXIT_USAGE;
}

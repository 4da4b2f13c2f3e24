/* SPDX-License-Identifier: MIT */
/* leapflap: git-style command dispatcher. */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "leapflap/common.h"
#include "outfile.h"

typedef struct command {
    const char *name;
    int (*fn)(int argc, char **argv);
    const char *summary;
} command;

static const command k_commands[] = {
    {"run", cli_cmd_run,
     "the main job: leg design -> leap -> flight for the paper's cases, with report"},
    {"synth", cli_cmd_synth,
     "four-bar synthesis: function generation or three-position motion generation"},
    {"linkage", cli_cmd_linkage,
     "four-bar analysis: Grashof/Barker class, range, pose on both branches"},
    {"leap", cli_cmd_leap, "spring-driven stance, lift-off and leap trajectory"},
    {"export", cli_cmd_export, "export the leg and body (export mjcf: MuJoCo model)"},
    {"aero", cli_cmd_aero, "flapping wing by DeLaurier's Modified Strip Theory over a few cycles"},
    {"size", cli_cmd_size, "weight carried by a wing at a speed, or speed needed for a weight"},
    {"fly", cli_cmd_fly, "longitudinal flight from an initial state or from the leap"},
    {"trim", cli_cmd_trim, "periodic trim (shooting) and its Floquet stability"},
    {"sweep", cli_cmd_sweep, "design-space sweep over parameters (threads, MPI, resumable)"},
    {"optimize", cli_cmd_optimize,
     "design optimisation on NLopt: free keys, objective, constraints"},
    {"report", cli_cmd_report,
     "self-contained HTML report with every figure and the paper beside ours"},
    {"config", cli_cmd_config,
     "print the effective configuration (config dump) or all keys (config keys)"},
};
static const int k_ncommands = (int)(sizeof k_commands / sizeof k_commands[0]);

static void usage(FILE *out)
{
    fprintf(out, "usage: leapflap <command> [options]\n"
                 "       leapflap help <command> | leapflap --help | leapflap --version\n\n"
                 "leapflap simulates a bird-inspired ornithopter that launches itself by leaping:\n"
                 "a spring-driven four-bar leg throws it into the air, then flapping wings take "
                 "over.\nSI units throughout (config keys may use _deg, _mm, _g spellings).\n\n"
                 "Commands:\n");
    for (int i = 0; i < k_ncommands; i++) {
        fprintf(out, "  %-9s %s\n", k_commands[i].name, k_commands[i].summary);
    }
    fprintf(out, "\nRun `leapflap help <command>` for the options of one command.\n"
                 "Exit codes: 0 success, 1 the model or a run failed, 2 usage or input error,\n"
                 "130 interrupted by SIGINT (Ctrl-C), 143 by SIGTERM.\n");
}

static const command *find(const char *name)
{
    for (int i = 0; i < k_ncommands; i++) {
        if (strcmp(k_commands[i].name, name) == 0) {
            return &k_commands[i];
        }
    }
    return NULL;
}

int main(int argc, char **argv)
{
    /* the one process-wide setting the CLI makes: a GSL error that cannot be
     * checked beforehand returns its code instead of aborting (common.h) */
    lf_linalg_cli_init();
    /* SIGINT/SIGTERM set the CLI's one flag; the writers stop and remove their
     * temporary files (outfile.h), and the exit code is 128 + the signal */
    cli_out_catch_signals();
    if (argc < 2) {
        usage(stderr);
        return CLI_EXIT_USAGE;
    }
    const char *a = argv[1];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
        usage(stdout);
        return CLI_EXIT_OK;
    }
    if (strcmp(a, "--version") == 0 || strcmp(a, "version") == 0) {
        if (argc > 2) {
            fprintf(stderr, "leapflap: error: %s takes no arguments (got '%s')\n", a, argv[2]);
            return CLI_EXIT_USAGE;
        }
        printf("leapflap %s\n", lf_version());
        return CLI_EXIT_OK;
    }
    if (strcmp(a, "help") == 0) {
        if (argc < 3) {
            usage(stdout);
            return CLI_EXIT_OK;
        }
        const command *c = find(argv[2]);
        if (!c) {
            fprintf(stderr, "leapflap: error: unknown command '%s' (see leapflap --help)\n",
                    argv[2]);
            return CLI_EXIT_USAGE;
        }
        char help[] = "--help";
        char *hargv[] = {argv[2], help, NULL};
        return c->fn(2, hargv);
    }
    const command *c = find(a);
    if (!c) {
        fprintf(stderr, "leapflap: error: unknown command '%s' (see leapflap --help)\n", a);
        return CLI_EXIT_USAGE;
    }
    int rc = c->fn(argc - 1, argv + 1);
    int sig = cli_out_interrupted();
    if (sig) {
        fprintf(stderr, "leapflap %s: interrupted by %s: stopped without leaving temporary files\n",
                a, sig == SIGINT ? "SIGINT" : "SIGTERM");
        return 128 + sig;
    }
    return rc;
}

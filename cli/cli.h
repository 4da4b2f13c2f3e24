/* SPDX-License-Identifier: MIT */
/* Shared machinery of the leapflap subcommands: common options, config
 * loading, messages, exit codes. Every subcommand is `int cli_cmd_X(int argc,
 * char **argv)` with argv[0] the subcommand's name. */
#ifndef LF_CLI_H
#define LF_CLI_H

#include <stdio.h>

#include "leapflap/common.h"
#include "leapflap/config.h"

/* Documented exit codes. */
enum { CLI_EXIT_OK = 0, CLI_EXIT_FAIL = 1, CLI_EXIT_USAGE = 2 };

#define CLI_MAX_SETS 128
#define CLI_MAX_CONFIGS 16

/* Options every simulation command takes. */
typedef struct cli_opts {
    const char *cmd;                      /* subcommand name, for messages */
    const char *config_path;              /* the last --config FILE, or NULL for defaults */
    const char *configs[CLI_MAX_CONFIGS]; /* every --config FILE, in order */
    int nconfigs;
    const char *sets[CLI_MAX_SETS]; /* --set section.key=value, in order */
    int nsets;
    int json;           /* --json: one JSON object on stdout */
    const char *outdir; /* --out DIR (default "leapflap-out") */
    int quiet;          /* --quiet: no progress messages */
    int no_figures;     /* --no-figures: skip figure files */
} cli_opts;

/* Initialise @p o for subcommand @p cmd. */
void cli_opts_init(cli_opts *o, const char *cmd);

/* Try to consume a common option at argv[*i] (advancing *i past its value).
 * Returns 1 if consumed, 0 if the option is not a common one, -1 on a usage
 * error (message already printed). Accepts "--opt value" and "--opt=value". */
int cli_common_opt(int argc, char **argv, int *i, cli_opts *o);

/* If argv[*i] is "--name" or "--name=value", store the value in *value,
 * advance *i and return 1; return 0 if not this option; -1 if the value is
 * missing (message printed). */
int cli_opt_value(int argc, char **argv, int *i, const char *name, const char **value);

/* Parse a double / int from an option value; message and -1 on failure. */
int cli_parse_double(const char *cmd, const char *opt, const char *s, double *out);
int cli_parse_int(const char *cmd, const char *opt, const char *s, int *out);
/* Parse "a,b,c" into at most @p cap doubles; returns the count or -1. */
int cli_parse_list(const char *cmd, const char *opt, const char *s, double *out, int cap);

/* Apply each --config FILE in order (later files override earlier ones),
 * then each --set, to @p cfg. Prints the error and returns CLI_EXIT_USAGE on
 * failure, CLI_EXIT_OK on success. */
int cli_load_config(lf_config *cfg, const cli_opts *o);

/* Create the output directory (and parents). Returns 0 or prints and returns -1. */
int cli_make_outdir(const cli_opts *o);

/* Join outdir and a file name into @p buf. */
const char *cli_path(const cli_opts *o, const char *name, char *buf, size_t n);

/* "leapflap CMD: error: ..." on stderr. */
void cli_error(const char *cmd, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Progress / info to stderr unless --quiet. */
void cli_info(const cli_opts *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Exit code for a library status: input/usage problems -> 2, model/run failures -> 1. */
int cli_exit_for(lf_status s);

/* Print the error of a failed library call and return its exit code. */
int cli_fail(const char *cmd, const lf_error *err);
/* The same, and with --json on exit 1 a JSON object {command, exit_code, status, error}
 * on stdout (the rule of docs/cli.md: exit 0 or 1 with --json prints one object). */
int cli_fail_json(const cli_opts *o, const lf_error *err);

/* The help text of the common options, for inclusion in usage messages. */
extern const char cli_common_help[];

#endif

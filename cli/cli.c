/* SPDX-License-Identifier: MIT */
#include "cli.h"

#include "json.h"
#include "outfile.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

const char cli_common_help[] =
    "Common options:\n"
    "  --config FILE          read parameters from an INI file (see `leapflap config dump`);\n"
    "                         repeatable: files are applied in order, later ones override\n"
    "  --set SECTION.KEY=VAL  override one parameter (repeatable; applied after --config);\n"
    "                         keys in SI units, or with _deg/_mm/_g spellings\n"
    "  --json                 print one JSON object with the results on stdout\n"
    "  --out DIR              directory for the files written (default: leapflap-out)\n"
    "  --no-figures           do not write figures\n"
    "  --quiet, -q            no progress messages on stderr\n"
    "  -h, --help             this help\n"
    "An option with a value other than --set, --config (and sweep's --vary, --map) is\n"
    "refused when given twice.\n"
    "Exit codes: 0 success, 1 the model or a run failed, 2 usage or input error,\n"
    "130 interrupted by SIGINT (Ctrl-C), 143 by SIGTERM (no temporary file is left).\n";

void cli_opts_init(cli_opts *o, const char *cmd)
{
    memset(o, 0, sizeof *o);
    o->cmd = cmd;
    o->outdir = "leapflap-out";
}

/* @p text on stderr with control characters (from a config file, an option,
 * a file name) written as \xNN, so that a message never moves the cursor,
 * clears the screen or hides part of itself. */
static void put_escaped(const char *text)
{
    for (const unsigned char *p = (const unsigned char *)text; *p; p++) {
        if (*p < 0x20 || *p == 0x7f) {
            fprintf(stderr, "\\x%02x", *p);
        } else {
            fputc(*p, stderr);
        }
    }
}

void cli_error(const char *cmd, const char *fmt, ...)
{
    char buf[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    fprintf(stderr, "leapflap %s: error: ", cmd ? cmd : "");
    put_escaped(buf);
    fputc('\n', stderr);
}

void cli_info(const cli_opts *o, const char *fmt, ...)
{
    if (o && o->quiet) {
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "leapflap %s: ", o ? o->cmd : "");
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* The options that may be given more than once; every other option with a
 * value is refused the second time (a silent last-wins hides typos). */
static int repeatable(const char *name)
{
    static const char *const k[] = {"--set", "--config", "--vary", "--map", "--free", "--require"};
    for (size_t j = 0; j < sizeof k / sizeof k[0]; j++) {
        if (strcmp(name, k[j]) == 0) {
            return 1;
        }
    }
    return 0;
}

/* 1 if argv[1 .. at-1] already holds option @p name (message printed). */
static int given_before(char **argv, int at, const char *name)
{
    size_t n = strlen(name);
    if (repeatable(name)) {
        return 0;
    }
    for (int j = 1; j < at; j++) {
        if (strncmp(argv[j], name, n) == 0 && (argv[j][n] == '\0' || argv[j][n] == '=')) {
            fprintf(stderr,
                    "leapflap: error: option %s is given twice (each option once; only --set, "
                    "--config, --vary, --map, --free and --require repeat)\n",
                    name);
            return 1;
        }
    }
    return 0;
}

int cli_opt_value(int argc, char **argv, int *i, const char *name, const char **value)
{
    const char *a = argv[*i];
    size_t n = strlen(name);
    if (strncmp(a, name, n) != 0) {
        return 0;
    }
    if ((a[n] == '=' || a[n] == '\0') && given_before(argv, *i, name)) {
        return -1;
    }
    if (a[n] == '=') {
        *value = a + n + 1;
        return 1;
    }
    if (a[n] != '\0') {
        return 0;
    }
    if (*i + 1 >= argc) {
        fprintf(stderr, "leapflap: error: option %s needs a value\n", name);
        return -1;
    }
    *value = argv[++*i];
    return 1;
}

int cli_common_opt(int argc, char **argv, int *i, cli_opts *o)
{
    const char *a = argv[*i];
    const char *v = NULL;
    int r;
    if (strcmp(a, "--json") == 0) {
        o->json = 1;
        return 1;
    }
    if (strcmp(a, "--quiet") == 0 || strcmp(a, "-q") == 0) {
        o->quiet = 1;
        return 1;
    }
    if (strcmp(a, "--no-figures") == 0) {
        o->no_figures = 1;
        return 1;
    }
    if ((r = cli_opt_value(argc, argv, i, "--config", &v)) != 0) {
        if (r > 0) {
            if (o->nconfigs >= CLI_MAX_CONFIGS) {
                cli_error(o->cmd, "too many --config options (at most %d)", CLI_MAX_CONFIGS);
                return -1;
            }
            o->configs[o->nconfigs++] = v;
            o->config_path = v;
        }
        return r;
    }
    if ((r = cli_opt_value(argc, argv, i, "--out", &v)) != 0) {
        if (r > 0) {
            if (*v == '\0') {
                cli_error(o->cmd, "--out needs a directory name");
                return -1;
            }
            o->outdir = v;
        }
        return r;
    }
    if ((r = cli_opt_value(argc, argv, i, "--set", &v)) != 0) {
        if (r > 0) {
            if (o->nsets >= CLI_MAX_SETS) {
                cli_error(o->cmd, "too many --set options (at most %d)", CLI_MAX_SETS);
                return -1;
            }
            o->sets[o->nsets++] = v;
        }
        return r;
    }
    return 0;
}

int cli_parse_double(const char *cmd, const char *opt, const char *s, double *out)
{
    const char *why = "";
    if (lf_parse_decimal(s, out, &why) != LF_OK) { /* the rules of a key's value */
        cli_error(cmd, "%s: '%s' is %s", opt, s, why);
        return -1;
    }
    return 0;
}

int cli_parse_int(const char *cmd, const char *opt, const char *s, int *out)
{
    char *e = NULL;
    errno = 0;
    long v = strtol(s, &e, 10);
    if (e == s || *e != '\0' || errno == ERANGE || v < -2147483647L || v > 2147483647L) {
        cli_error(cmd, "%s: '%s' is not an integer", opt, s);
        return -1;
    }
    *out = (int)v;
    return 0;
}

int cli_parse_list(const char *cmd, const char *opt, const char *s, double *out, int cap)
{
    int n = 0;
    const char *p = s;
    while (1) {
        const char *c = strchr(p, ',');
        size_t len = c ? (size_t)(c - p) : strlen(p);
        char buf[64];
        if (len == 0 || len >= sizeof buf) {
            cli_error(cmd, "%s: '%s' is not a comma-separated list of numbers", opt, s);
            return -1;
        }
        if (n >= cap) {
            cli_error(cmd, "%s: more than %d values", opt, cap);
            return -1;
        }
        memcpy(buf, p, len);
        buf[len] = '\0';
        if (cli_parse_double(cmd, opt, buf, &out[n]) != 0) {
            return -1;
        }
        n++;
        if (!c) {
            break;
        }
        p = c + 1;
    }
    return n;
}

int cli_load_config(lf_config *cfg, const cli_opts *o)
{
    lf_error err;
    lf_error_clear(&err);
    for (int k = 0; k < o->nconfigs; k++) {
        if (lf_config_load_file(cfg, o->configs[k], &err) != LF_OK) {
            cli_error(o->cmd, "%s", err.msg);
            return CLI_EXIT_USAGE;
        }
    }
    for (int k = 0; k < o->nsets; k++) {
        if (lf_config_set(cfg, o->sets[k], &err) != LF_OK) {
            cli_error(o->cmd, "%s", err.msg);
            return CLI_EXIT_USAGE;
        }
    }
    return CLI_EXIT_OK;
}

int cli_make_outdir(const cli_opts *o)
{
    char path[4096];
    size_t n = strlen(o->outdir);
    if (n >= sizeof path) {
        cli_error(o->cmd, "--out path too long");
        return -1;
    }
    memcpy(path, o->outdir, n + 1);
    for (size_t k = 1; k <= n; k++) {
        if (path[k] == '/' || path[k] == '\0') {
            char saved = path[k];
            path[k] = '\0';
            if (mkdir(path, 0777) != 0 && errno != EEXIST) {
                cli_error(o->cmd, "cannot create output directory %s: %s", path, strerror(errno));
                return -1;
            }
            path[k] = saved;
        }
    }
    struct stat st;
    if (stat(o->outdir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        cli_error(o->cmd, "output path %s is not a directory", o->outdir);
        return -1;
    }
    cli_out_clean_stale(o->outdir); /* temporaries of killed runs */
    return 0;
}

const char *cli_path(const cli_opts *o, const char *name, char *buf, size_t n)
{
    snprintf(buf, n, "%s/%s", o->outdir, name);
    return buf;
}

int cli_exit_for(lf_status s)
{
    switch (s) {
#define EXIT_(name, value, text, token, input)                                                     \
    case name: return name == LF_OK ? CLI_EXIT_OK : (input) ? CLI_EXIT_USAGE : CLI_EXIT_FAIL;
        LF_STATUS_LIST(EXIT_)
#undef EXIT_
    }
    return CLI_EXIT_FAIL;
}

int cli_fail_json(const cli_opts *o, const lf_error *err)
{
    int rc = cli_fail(o->cmd, err);
    if (o->json && rc == CLI_EXIT_FAIL) {
        /* exit 1 with --json: one JSON object on stdout, here the failure (docs/cli.md) */
        cli_json *j = cli_json_object();
        cli_json_str(j, "command", o->cmd);
        cli_json_int(j, "exit_code", rc);
        cli_json_str(j, "status", lf_status_name(err->code));
        cli_json_str(j, "error", err->msg[0] ? err->msg : lf_status_name(err->code));
        cli_json_print(j, stdout);
        cli_json_free(j);
    }
    return rc;
}

int cli_fail(const char *cmd, const lf_error *err)
{
    cli_error(cmd, "%s", err->msg[0] ? err->msg : lf_status_name(err->code));
    return cli_exit_for(err->code);
}

/* SPDX-License-Identifier: MIT */
/* leapflap validate: the published and analytic benchmarks (computed by the library,
 * lf_validate_run), one row per case: reference, ours, error, bound, verdict. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "json.h"
#include "leapflap/validate.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: leapflap validate [--json] [--quiet]\n\n"
            "Runs the published and analytic benchmarks and prints, per case, the reference,\n"
            "ours, the error (absolute, or relative where marked), the bound and the verdict\n"
            "(PASS: error <= bound; FAIL; SKIP: not run here). A bound is what the model\n"
            "achieves (rounded up), stated as such: a regression bound, not an accuracy claim.\n"
            "Cases: Norton Ex. 4-1 (linkage), the Freudenstein round trip, the D1 input torque,\n"
            "Theodorsen's C(k), Garrick's plunging plate, the steady glide, Scherer's (1968)\n"
            "finite-wing thrust for every wing model (MAE of C_T - C_d0, C_d0 = 0.057 and\n"
            "0.027), the MuJoCo leap (skipped: MuJoCo is not linked into the CLI).\n\n"
            "  --json    the cases as JSON on stdout (id, group, what, unit, reference, ours,\n"
            "            error, relative, bound, verdict, note) with the verdict counts\n"
            "  --quiet   no progress line on stderr\n"
            "  --help    this text\n\n"
            "Exit codes: 0 every case passed or was skipped, 1 a case failed, 2 usage error.\n");
}

static const char *verdict_name(lf_validate_verdict v)
{
    return v == LF_VALIDATE_PASS ? "PASS" : v == LF_VALIDATE_FAIL ? "FAIL" : "SKIP";
}

static void print_table(const lf_validate_report *r)
{
    printf("%-36s %-5s %13s %13s %10s %10s %-4s %s\n", "case", "unit", "reference", "ours", "error",
           "bound", "", "what");
    for (int i = 0; i < r->n; i++) {
        const lf_validate_case *c = &r->c[i];
        printf("%-36s %-5s %13.6g %13.6g %10.3g%s %10.3g %-4s %s\n", c->id, c->unit, c->reference,
               c->ours, c->error, c->relative ? "r" : " ", c->bound, verdict_name(c->verdict),
               c->what);
    }
    printf("\n%d cases: %d PASS, %d FAIL, %d SKIP (error r = relative)\n", r->n, r->npass, r->nfail,
           r->nskip);
}

static int print_json(const lf_validate_report *r)
{
    cli_json *j = cli_json_object();
    cli_json_int(j, "cases", r->n);
    cli_json_int(j, "pass", r->npass);
    cli_json_int(j, "fail", r->nfail);
    cli_json_int(j, "skip", r->nskip);
    cli_json *a = cli_json_array(j, "results");
    for (int i = 0; i < r->n; i++) {
        const lf_validate_case *c = &r->c[i];
        cli_json *o = cli_json_push_object(a);
        cli_json_str(o, "id", c->id);
        cli_json_str(o, "group", c->group);
        cli_json_str(o, "what", c->what);
        cli_json_str(o, "unit", c->unit);
        cli_json_num(o, "reference", c->reference);
        cli_json_num(o, "ours", c->ours);
        cli_json_num(o, "error", c->error);
        cli_json_bool(o, "relative", c->relative);
        cli_json_num(o, "bound", c->bound);
        cli_json_str(o, "verdict", verdict_name(c->verdict));
        cli_json_str(o, "note", c->note);
    }
    int rc = cli_json_print(j, stdout);
    cli_json_free(j);
    return rc;
}

int cli_cmd_validate(int argc, char **argv)
{
    int json = 0, quiet = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            usage(stdout);
            return CLI_EXIT_OK;
        } else if (strcmp(argv[i], "--json") == 0) {
            json = 1;
        } else if (strcmp(argv[i], "--quiet") == 0) {
            quiet = 1;
        } else {
            fprintf(stderr, "leapflap validate: error: unknown option '%s' (see --help)\n",
                    argv[i]);
            return CLI_EXIT_USAGE;
        }
    }
    if (!quiet) {
        fprintf(stderr, "leapflap validate: running the benchmarks (a few seconds)\n");
    }
    static lf_validate_report rep; /* (large; one per process) */
    lf_error e;
    if (lf_validate_run(&rep, &e) != LF_OK) {
        fprintf(stderr, "leapflap validate: error: %s\n", e.msg);
        return CLI_EXIT_FAIL;
    }
    if (json) {
        if (print_json(&rep) != 0) {
            fprintf(stderr, "leapflap validate: error: cannot write the JSON to stdout\n");
            return CLI_EXIT_FAIL;
        }
    } else {
        print_table(&rep);
    }
    return rep.nfail ? CLI_EXIT_FAIL : CLI_EXIT_OK;
}

/* SPDX-License-Identifier: MIT */
/* Helpers shared by `leapflap linkage` and `leapflap synth` (defined in
 * cmd_linkage.c): the JSON of a linkage's class, its figure, option parsing. */
#ifndef LF_LINKAGE_CLI_H
#define LF_LINKAGE_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "cli.h"
#include "json.h"
#include "leapflap/linkage.h"

int cli_link_json_class(cli_json *j, const char *cmd, const lf_fourbar *fb, double rtol);
int cli_link_figure(const cli_opts *o, const char *name, const char *title, const lf_fourbar *fb,
                    const double origin[2], double phi, int npose, const double *theta2,
                    const lf_branch *br, const char *const *labels, double p, double delta,
                    const double (*marks)[2], int nmarks, char *path, size_t pathlen);
const char *cli_link_branch_name(int br);
int cli_link_other_opt(int argc, char **argv, int *i, cli_opts *o, void (*usage)(FILE *),
                       const char *help);
int cli_link_parse_fixed(const char *cmd, const char *opt, const char *v, double *out, int n,
                         const char *what);
/* A link length given as option @p opt (naming link @p what): finite, > 0 and within
 * [LF_LENGTH_MIN, LF_LENGTH_MAX] of linkage_internal.h. 0, or -1 with a message. */
int cli_link_check_length(const char *cmd, const char *opt, const char *what, double v);
/* A coordinate given as option @p opt: finite and |v| <= LF_LENGTH_MAX. 0, or -1 with a
 * message. */
int cli_link_check_coord(const char *cmd, const char *opt, double v);

#endif

/* SPDX-License-Identifier: MIT */
/* The subcommands; each lives in its own cli/cmd_NAME.c. */
#ifndef LF_COMMANDS_H
#define LF_COMMANDS_H

int cli_cmd_config(int argc, char **argv);
int cli_cmd_synth(int argc, char **argv);
int cli_cmd_linkage(int argc, char **argv);
int cli_cmd_leap(int argc, char **argv);
int cli_cmd_export(int argc, char **argv);
int cli_cmd_aero(int argc, char **argv);
int cli_cmd_size(int argc, char **argv);
int cli_cmd_fly(int argc, char **argv);
int cli_cmd_trim(int argc, char **argv);
int cli_cmd_run(int argc, char **argv);
int cli_cmd_sweep(int argc, char **argv);
int cli_cmd_optimize(int argc, char **argv);
int cli_cmd_report(int argc, char **argv);
int cli_cmd_validate(int argc, char **argv);

#endif

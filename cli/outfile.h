/* SPDX-License-Identifier: MIT */
/* Output files written atomically: data go to a temporary file beside the
 * target and are renamed over it only on commit, so an interrupted or failed
 * run never leaves a half-written file under the final name. */
#ifndef LF_OUTFILE_H
#define LF_OUTFILE_H

#include <stdio.h>

typedef struct cli_outfile cli_outfile;

/* Open DIR/NAME for writing (through DIR/.NAME.tmp.PID). NULL on failure,
 * with a message printed naming the path and the reason. */
cli_outfile *cli_out_open(const char *dir, const char *name);
/* Same with a full path. */
cli_outfile *cli_out_open_path(const char *path);
FILE *cli_out_fp(cli_outfile *f);
/* The final path the file will have. */
const char *cli_out_path(const cli_outfile *f);
/* Flush, close and rename into place. 0 on success, -1 (message printed) on failure. */
int cli_out_commit(cli_outfile *f);
/* Close and delete the temporary file. */
void cli_out_abort(cli_outfile *f);

#endif

/* SPDX-License-Identifier: MIT */
/* Output files written atomically: data go to a temporary file beside the
 * target and are renamed over it only on commit, so an interrupted or failed
 * run never leaves a half-written file under the final name.
 *
 * Interrupts: cli_out_catch_signals makes SIGINT and SIGTERM set the CLI's one
 * process-wide flag (the handler does nothing else). From then on every write
 * to an output file fails, cli_out_commit removes the temporary file instead
 * of renaming it, and cli_out_open refuses: the command ends soon, leaving no
 * temporary file behind, and main() exits with 128 + the signal's number
 * (130 for SIGINT, 143 for SIGTERM). A second signal stops the process at
 * once (default action); the temporaries it leaves are removed by the next
 * run into the same directory (cli_out_clean_stale). */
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
/* Commit if @p write_rc is 0 (the writer's result), else abort with a message
 * naming the file; 0 if the file is in place, -1 (message printed) if not. */
int cli_out_finish(cli_outfile *f, int write_rc);

/* Install the SIGINT/SIGTERM handler (main() does, once). */
void cli_out_catch_signals(void);
/* The signal that interrupted the run, or 0. */
int cli_out_interrupted(void);
/* Remove DIR/.NAME.tmp.PID files left by processes that no longer run
 * (kill(PID, 0) says there is no such process). */
void cli_out_clean_stale(const char *dir);

#endif

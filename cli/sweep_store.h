/* SPDX-License-Identifier: MIT */
/* The sweep's output directory, built so that a run killed at any instant
 * (kill -9) loses at most the chunks being computed and never mistakes a
 * partial file for a complete one:
 *
 *   DIR/sweep.manifest        identity of the sweep (hash of its definition),
 *                             case and chunk counts; written once, atomically
 *   DIR/chunks/cNNNNNNNNN.csv the rows of chunk N, written atomically
 *                             (temporary file + rename) when all its cases
 *                             are done, closed by a trailer line naming the
 *                             chunk, its cases and the sweep's hash
 *   DIR/chunks/cNNNNNNNNN.claim  a process is computing chunk N (created
 *                             exclusively; stale ones are removed at start)
 *   DIR/sweep.csv             all rows in case order, merged from the chunks
 *                             when every chunk is complete, atomically
 *
 * A chunk file counts as done only if every row is there, in order, and the
 * trailer matches; anything else is removed and computed again. */
#ifndef LF_SWEEP_STORE_H
#define LF_SWEEP_STORE_H

#include <stdint.h>

#include "leapflap/sweep.h"

typedef struct cli_store {
    const char *cmd; /* for messages */
    char dir[4096];
    char chunkdir[4200];
    uint64_t hash;
    long ncases;
    long chunk; /* cases per chunk */
    long nchunks;
} cli_store;

/* Cases per chunk when the user does not choose: enough chunks for an even
 * spread over workers and little work lost at a kill, few enough files. */
long cli_store_default_chunk(long ncases);

/* Fill @p st for the directory @p outdir without touching it (a process other
 * than the one that opened it, with the chunk size that one found). */
void cli_store_attach(cli_store *st, const char *cmd, const char *outdir, uint64_t hash,
                      long ncases, long chunk);

/* Create DIR and DIR/chunks, then read DIR/sweep.manifest (resume) or write
 * it (new sweep). A manifest with another hash, or sweep files without a
 * manifest, is refused: returns CLI_EXIT_USAGE with the message printed and
 * nothing touched. *resumed = 1 when the manifest was already there; then the
 * manifest's chunk size is used. Returns CLI_EXIT_OK or an exit code. */
int cli_store_open(cli_store *st, const char *cmd, const char *outdir, uint64_t hash, long ncases,
                   long chunk, const char *definition, const char *header, int *resumed);

/* Remove stale claim and temporary files of earlier, killed runs. */
void cli_store_clean(const cli_store *st);

/* 1 if chunk k is complete and intact; a damaged chunk file is removed. */
int cli_store_chunk_done(const cli_store *st, long k);

/* 1 if chunk k's file is there (complete: chunk files appear only by rename). */
int cli_store_chunk_exists(const cli_store *st, long k);

/* Try to claim chunk k for this process: 1 claimed, 0 someone else has it. */
int cli_store_claim(const cli_store *st, long k);

/* Cases [first, first + count) of chunk k. */
void cli_store_chunk_cases(const cli_store *st, long k, long *first, long *count);

/* Write chunk k's rows (results of its cases) atomically. 0 or -1 (printed). */
int cli_store_write_chunk(const cli_store *st, long k, const lf_sweep *s, const lf_case_eval *ev,
                          const lf_case_result *res, const double *metrics);

/* What the merge tells its caller about each row. */
typedef void (*cli_store_row_fn)(long i, char **fields, int nfields, void *user);

/* Merge every chunk into DIR/sweep.csv (header first), calling @p fn on each
 * row's fields. 0 on success; -1 with a message if a chunk is missing or
 * damaged (*missing counts them) or the file cannot be written. */
int cli_store_merge(const cli_store *st, const char *header, cli_store_row_fn fn, void *user,
                    long *missing);

/* Remove the claim files once the sweep is complete. */
void cli_store_release(const cli_store *st);

#endif

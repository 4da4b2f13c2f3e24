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
 *                             chunk, its cases, the sweep's hash and the
 *                             CRC-32 of its rows (checksum.h)
 *   DIR/chunks/cNNNNNNNNN.claim  a process is computing chunk N (created
 *                             exclusively; stale ones are removed at start)
 *   DIR/sweep.csv             all rows in case order, merged from the chunks
 *                             when every chunk is complete, atomically
 *   DIR/sweep.lock            held (flock) by the process that opened the
 *                             directory, for the whole run: a second sweep on
 *                             the same directory is refused
 *
 * A chunk file counts as done only if every row is there, in order, the
 * trailer matches and the checksum of the rows is the trailer's; anything
 * else is removed (with a note on stderr) and computed again. */
#ifndef LF_SWEEP_STORE_H
#define LF_SWEEP_STORE_H

#include <stdint.h>
#include <stdio.h>

#include "leapflap/sweep.h"

#define CLI_STORE_MAX_CHUNK 1000000L /* cases per chunk, at most (--chunk) */

typedef struct cli_store {
    const char *cmd; /* for messages */
    char dir[4096];
    char chunkdir[4200];
    uint64_t hash;
    long ncases;
    long chunk; /* cases per chunk */
    long nchunks;
    int lockfd; /* DIR/sweep.lock, held by the process that opened DIR; -1 otherwise */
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

/* Release the directory's lock (cli_store_open); a no-op for an attached store. */
void cli_store_close(cli_store *st);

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

/* The readers under the two functions above, on any stream (for the fuzzer,
 * fuzz/fuzz_sweep_store.c). cli_store_read_manifest: 0 if @p f is a sweep
 * manifest (its hash, case count and chunk size set), -1 if not.
 * cli_store_scan: chunk k's text checked as cli_store_chunk_done does, with
 * @p line and @p work buffers of 65536 bytes; 0 if intact, -1 with *why. */
int cli_store_read_manifest(FILE *f, unsigned long long *hash, long *ncases, long *chunk);
int cli_store_scan(const cli_store *st, long k, FILE *f, FILE *out, cli_store_row_fn fn, void *user,
                   char *line, char *work, const char **why);

/* Remove the claim files once the sweep is complete. */
void cli_store_release(const cli_store *st);

#endif

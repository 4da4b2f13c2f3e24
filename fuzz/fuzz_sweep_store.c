/* SPDX-License-Identifier: MIT */
/* libFuzzer targets of the sweep's resumable directory (cli/sweep_store.h):
 * arbitrary bytes as a sweep manifest (built with -DLF_FUZZ_MANIFEST) or as a
 * chunk file (otherwise), read by the same functions a resumed sweep uses. A
 * manifest must be refused or give counts in range; a chunk must be refused
 * (with a reason) or pass only rows of its own cases. Never a crash, a hang,
 * a leak or undefined behaviour. */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep_store.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#ifdef LF_FUZZ_MANIFEST

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0) {
        return 0;
    }
    FILE *f = fmemopen((void *)data, size, "r");
    if (!f) {
        return 0;
    }
    unsigned long long hash = 0;
    long ncases = 0, chunk = 0;
    if (cli_store_read_manifest(f, &hash, &ncases, &chunk) == 0) {
        if (ncases <= 0 || ncases > LF_SWEEP_MAX_CASES || chunk <= 0 ||
            chunk > CLI_STORE_MAX_CHUNK) {
            abort(); /* accepted counts out of range */
        }
        cli_store st;
        cli_store_attach(&st, "fuzz", "/nonexistent", (uint64_t)hash, ncases, chunk);
        if (st.nchunks <= 0 || st.nchunks > ncases) {
            abort();
        }
    }
    fclose(f);
    return 0;
}

#else

/* The store of tests/data/sweep_chunk/: 10 cases in chunks of 4. */
#define FUZZ_HASH 0x250ebb9cc1ff60dbULL

typedef struct expect {
    long first, count, last; /* the chunk's cases; the last case passed on */
} expect;

static void on_row(long i, char **fields, int nfields, void *user)
{
    expect *e = user;
    if (i < e->first || i >= e->first + e->count || i <= e->last || nfields < 3 ||
        !fields[nfields - 1]) {
        abort(); /* a row that is not one of the chunk's next cases got through */
    }
    e->last = i;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char line[65536], work[65536];
    if (size == 0) {
        return 0;
    }
    cli_store st;
    cli_store_attach(&st, "fuzz", "/nonexistent", FUZZ_HASH, 10, 4);
    for (long k = 0; k < st.nchunks; k++) {
        FILE *f = fmemopen((void *)data, size, "r");
        char *copy = NULL;
        size_t len = 0;
        FILE *out = open_memstream(&copy, &len);
        if (!f || !out) {
            abort();
        }
        expect e = {0, 0, -1};
        cli_store_chunk_cases(&st, k, &e.first, &e.count);
        const char *why = NULL;
        int rc = cli_store_scan(&st, k, f, out, on_row, &e, line, work, &why);
        fclose(f);
        fclose(out);
        if (rc != 0 && (!why || !why[0])) {
            abort(); /* a refusal must say why */
        }
        if (rc == 0 && len >= size) {
            abort(); /* intact: the rows copied, never the trailer */
        }
        free(copy);
    }
    return 0;
}

#endif

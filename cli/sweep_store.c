/* SPDX-License-Identifier: MIT */
/* The sweep's resumable output directory (see sweep_store.h). */
#define _POSIX_C_SOURCE 200809L
#include "sweep_store.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "outfile.h"

#define LINE_MAX_BYTES 65536

long cli_store_default_chunk(long ncases)
{
    /* about 64 chunks, 1 to 256 cases each */
    long c = (ncases + 63) / 64;
    return c < 1 ? 1 : (c > 256 ? 256 : c);
}

static void chunk_name(long k, const char *ext, char *buf, size_t n)
{
    snprintf(buf, n, "c%09ld.%s", k, ext);
}

static void chunk_path(const cli_store *st, long k, const char *ext, char *buf, size_t n)
{
    char name[64];
    chunk_name(k, ext, name, sizeof name);
    snprintf(buf, n, "%s/%s", st->chunkdir, name);
}

void cli_store_chunk_cases(const cli_store *st, long k, long *first, long *count)
{
    *first = k * st->chunk;
    long left = st->ncases - *first;
    *count = left < st->chunk ? left : st->chunk;
}

static int file_exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0;
}

/* Does @p dir hold a chunk file (cNNN.csv)? */
static int has_chunk_files(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        return 0;
    }
    int found = 0;
    struct dirent *e;
    while (!found && (e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        found = e->d_name[0] == 'c' && n > 4 && strcmp(e->d_name + n - 4, ".csv") == 0;
    }
    closedir(d);
    return found;
}

/* Read the manifest's hash, case count and chunk size. 0 on success. */
static int read_manifest(const char *path, unsigned long long *hash, long *ncases, long *chunk)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        return -1;
    }
    char line[1024];
    int have = 0, format = 0;
    while (fgets(line, sizeof line, f)) {
        if (strcmp(line, "definition\n") == 0) {
            break;
        }
        have |= (sscanf(line, "format %d", &format) == 1) ? 1 : 0;
        have |= (sscanf(line, "hash %llx", hash) == 1) ? 2 : 0;
        have |= (sscanf(line, "cases %ld", ncases) == 1) ? 4 : 0;
        have |= (sscanf(line, "chunk %ld", chunk) == 1) ? 8 : 0;
    }
    fclose(f);
    return (have == 15 && format == 1 && *ncases > 0 && *chunk > 0) ? 0 : -1;
}

void cli_store_attach(cli_store *st, const char *cmd, const char *outdir, uint64_t hash,
                      long ncases, long chunk)
{
    memset(st, 0, sizeof *st);
    st->cmd = cmd;
    snprintf(st->dir, sizeof st->dir, "%s", outdir);
    snprintf(st->chunkdir, sizeof st->chunkdir, "%s/chunks", outdir);
    st->hash = hash;
    st->ncases = ncases;
    st->chunk = chunk;
    st->nchunks = chunk > 0 ? (ncases + chunk - 1) / chunk : 0;
}

int cli_store_open(cli_store *st, const char *cmd, const char *outdir, uint64_t hash, long ncases,
                   long chunk, const char *definition, const char *header, int *resumed)
{
    cli_store_attach(st, cmd, outdir, hash, ncases, 0);
    *resumed = 0;
    char path[4300], csv[4300];
    snprintf(path, sizeof path, "%s/sweep.manifest", outdir);
    snprintf(csv, sizeof csv, "%s/sweep.csv", outdir);
    if (file_exists(path)) {
        unsigned long long h = 0;
        long n = 0, c = 0;
        if (read_manifest(path, &h, &n, &c) != 0) {
            cli_error(cmd,
                      "%s is not a leapflap sweep manifest; give another --out (nothing "
                      "was changed)",
                      path);
            return CLI_EXIT_USAGE;
        }
        if (h != (unsigned long long)hash || n != ncases) {
            cli_error(cmd,
                      "%s holds a different sweep (manifest hash %016llx, %ld cases; this "
                      "sweep %016llx, %ld cases): give another --out, or delete that "
                      "directory to start over; nothing was changed",
                      outdir, h, n, (unsigned long long)hash, ncases);
            return CLI_EXIT_USAGE;
        }
        cli_store_attach(st, cmd, outdir, hash, ncases, c);
        *resumed = 1;
    } else {
        if (file_exists(csv) || has_chunk_files(st->chunkdir)) {
            cli_error(cmd,
                      "%s holds sweep results but no sweep.manifest, so they cannot be "
                      "checked against this sweep: give another --out (nothing was "
                      "changed)",
                      outdir);
            return CLI_EXIT_USAGE;
        }
        cli_store_attach(st, cmd, outdir, hash, ncases,
                         chunk > 0 ? chunk : cli_store_default_chunk(ncases));
    }
    if (mkdir(st->chunkdir, 0777) != 0 && errno != EEXIST) {
        cli_error(cmd, "cannot create %s: %s", st->chunkdir, strerror(errno));
        return CLI_EXIT_FAIL;
    }
    if (*resumed) {
        return CLI_EXIT_OK;
    }
    cli_outfile *f = cli_out_open(outdir, "sweep.manifest");
    if (!f) {
        return CLI_EXIT_FAIL;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp,
            "# leapflap sweep manifest: the identity of the sweep whose chunks are in chunks/.\n"
            "# Do not edit; to start over, delete this directory.\n"
            "format 1\nhash %016llx\ncases %ld\nchunk %ld\ncolumns %s\ndefinition\n%s",
            (unsigned long long)hash, ncases, st->chunk, header, definition);
    return cli_out_commit(f) == 0 ? CLI_EXIT_OK : CLI_EXIT_FAIL;
}

void cli_store_clean(const cli_store *st)
{
    char path[8400];
    const char *dirs[2] = {st->chunkdir, st->dir};
    for (int k = 0; k < 2; k++) {
        DIR *d = opendir(dirs[k]);
        if (!d) {
            continue;
        }
        struct dirent *e;
        while ((e = readdir(d)) != NULL) {
            const char *n = e->d_name;
            size_t len = strlen(n);
            int stale = 0;
            if (k == 0) {
                stale = (n[0] == 'c' && len > 6 && strcmp(n + len - 6, ".claim") == 0) ||
                        (strncmp(n, ".c", 2) == 0 && strstr(n, ".csv.tmp.") != NULL);
            } else {
                stale = strncmp(n, ".sweep.csv.tmp.", 15) == 0 ||
                        strncmp(n, ".sweep.manifest.tmp.", 20) == 0;
            }
            if (stale) {
                snprintf(path, sizeof path, "%s/%s", dirs[k], n);
                remove(path);
            }
        }
        closedir(d);
    }
}

int cli_store_chunk_exists(const cli_store *st, long k)
{
    char path[4400];
    chunk_path(st, k, "csv", path, sizeof path);
    return file_exists(path);
}

int cli_store_claim(const cli_store *st, long k)
{
    char path[4400];
    chunk_path(st, k, "claim", path, sizeof path);
    FILE *f = fopen(path, "wx"); /* C11 exclusive create: fails if it exists */
    if (!f) {
        return 0;
    }
    fclose(f);
    return 1;
}

static void trailer(const cli_store *st, long k, char *buf, size_t n)
{
    long first, count;
    cli_store_chunk_cases(st, k, &first, &count);
    snprintf(buf, n, "#end chunk=%ld first=%ld count=%ld hash=%016llx\n", k, first, count,
             (unsigned long long)st->hash);
}

int cli_store_write_chunk(const cli_store *st, long k, const lf_sweep *s, const lf_case_eval *ev,
                          const lf_case_result *res, const double *metrics)
{
    char name[64], end[160];
    long first, count;
    cli_store_chunk_cases(st, k, &first, &count);
    chunk_name(k, "csv", name, sizeof name);
    cli_outfile *f = cli_out_open(st->chunkdir, name);
    if (!f) {
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    for (long j = 0; j < count; j++) {
        if (lf_sweep_write_row(s, ev, first + j, &res[j],
                               metrics + (size_t)j * (size_t)ev->nmetrics, fp) != LF_OK) {
            cli_error(st->cmd, "writing chunk %s failed", name);
            cli_out_abort(f);
            return -1;
        }
    }
    trailer(st, k, end, sizeof end);
    fputs(end, fp);
    return cli_out_commit(f);
}

/* Split a CSV line in place into fields (quotes removed, "" -> "). */
static int split_fields(char *line, char **fields, int cap)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n == cap) {
            return -1;
        }
        if (*p == '"') {
            char *w = ++p;
            fields[n++] = w;
            for (;;) {
                if (*p == '\0') {
                    return -1;
                }
                if (*p == '"' && p[1] == '"') {
                    *w++ = '"';
                    p += 2;
                } else if (*p == '"') {
                    p++;
                    break;
                } else {
                    *w++ = *p++;
                }
            }
            *w = '\0';
            if (*p == ',') {
                p++;
                continue;
            }
            return *p == '\0' ? n : -1;
        }
        fields[n++] = p;
        char *c = strchr(p, ',');
        if (!c) {
            return n;
        }
        *c = '\0';
        p = c + 1;
    }
}

/* Read chunk k, checking every row and the trailer; copy the rows to @p out
 * (if non-NULL) and pass each to @p fn. 0 if intact, -1 if missing or damaged. */
static int scan_chunk(const cli_store *st, long k, FILE *out, cli_store_row_fn fn, void *user,
                      char *line, char *work)
{
    char path[4400], end[160];
    chunk_path(st, k, "csv", path, sizeof path);
    FILE *f = fopen(path, "r");
    if (!f) {
        return -1;
    }
    long first, count;
    cli_store_chunk_cases(st, k, &first, &count);
    trailer(st, k, end, sizeof end);
    long rows = 0;
    int ok = 0;
    while (fgets(line, LINE_MAX_BYTES, f)) {
        size_t n = strlen(line);
        if (n == 0 || line[n - 1] != '\n') {
            break; /* a cut line */
        }
        if (line[0] == '#') {
            ok = rows == count && strcmp(line, end) == 0 && fgetc(f) == EOF;
            break;
        }
        char *e = NULL;
        long idx = strtol(line, &e, 10);
        if (e == line || *e != ',' || idx != first + rows) {
            break;
        }
        if (out) {
            fputs(line, out);
        }
        if (fn) {
            char *fields[256];
            memcpy(work, line, n - 1);
            work[n - 1] = '\0';
            int nf = split_fields(work, fields, 256);
            if (nf > 2) {
                fn(idx, fields, nf, user);
            }
        }
        rows++;
    }
    fclose(f);
    return ok ? 0 : -1;
}

int cli_store_chunk_done(const cli_store *st, long k)
{
    char *line = malloc(LINE_MAX_BYTES);
    if (!line) {
        return 0;
    }
    int rc = scan_chunk(st, k, NULL, NULL, NULL, line, NULL);
    free(line);
    if (rc != 0) {
        char path[4400];
        chunk_path(st, k, "csv", path, sizeof path);
        remove(path); /* absent, or not complete: it will be computed again */
        return 0;
    }
    return 1;
}

int cli_store_merge(const cli_store *st, const char *header, cli_store_row_fn fn, void *user,
                    long *missing)
{
    *missing = 0;
    char *line = malloc(LINE_MAX_BYTES), *work = malloc(LINE_MAX_BYTES);
    cli_outfile *f = (line && work) ? cli_out_open(st->dir, "sweep.csv") : NULL;
    if (!f) {
        free(line);
        free(work);
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    fprintf(fp, "%s\n", header);
    for (long k = 0; k < st->nchunks; k++) {
        if (scan_chunk(st, k, *missing ? NULL : fp, *missing ? NULL : fn, user, line, work) != 0) {
            (*missing)++;
        }
    }
    free(line);
    free(work);
    if (*missing) {
        cli_out_abort(f);
        cli_error(st->cmd,
                  "%ld of %ld chunks are missing or incomplete in %s; run the same command "
                  "again to compute them",
                  *missing, st->nchunks, st->chunkdir);
        return -1;
    }
    return cli_out_commit(f);
}

void cli_store_release(const cli_store *st)
{
    char path[4400];
    for (long k = 0; k < st->nchunks; k++) {
        chunk_path(st, k, "claim", path, sizeof path);
        remove(path);
    }
}

/* SPDX-License-Identifier: MIT */
/* The sweep's resumable output directory (see sweep_store.h). */
#define _POSIX_C_SOURCE 200809L
#include "sweep_store.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "checksum.h"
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

/* "NAME VALUE\n" with VALUE a whole number (base 10 or 16) from 0 to @p hi:
 * 1 and *v set, 0 if the line is not that. */
static int manifest_field(const char *line, const char *name, int base, unsigned long long hi,
                          unsigned long long *v)
{
    size_t n = strlen(name);
    if (strncmp(line, name, n) != 0 || line[n] != ' ') {
        return 0;
    }
    const char *p = line + n + 1;
    int digits = 0;
    unsigned long long x = 0;
    for (; *p && *p != '\n'; p++, digits++) {
        int d = (*p >= '0' && *p <= '9')                 ? *p - '0'
                : (base == 16 && *p >= 'a' && *p <= 'f') ? *p - 'a' + 10
                                                         : -1;
        if (d < 0 || digits >= 16 || x > (hi - (unsigned)d) / (unsigned)base) {
            return 0;
        }
        x = x * (unsigned)base + (unsigned)d;
    }
    if (digits == 0 || *p != '\n') {
        return 0;
    }
    *v = x;
    return 1;
}

/* Read the manifest's hash, case count and chunk size from @p f. 0 when it
 * is a format-1 manifest with every field once and in range, -1 otherwise. */
int cli_store_read_manifest(FILE *f, unsigned long long *hash, long *ncases, long *chunk)
{
    char line[1024];
    int have = 0, twice = 0;
    unsigned long long v[4] = {0, 0, 0, 0};
    static const char *const names[4] = {"format", "hash", "cases", "chunk"};
    const unsigned long long hi[4] = {1000, ~0ULL, LF_SWEEP_MAX_CASES, CLI_STORE_MAX_CHUNK};
    while (fgets(line, sizeof line, f)) {
        if (strcmp(line, "definition\n") == 0) {
            break;
        }
        for (int k = 0; k < 4; k++) {
            if (manifest_field(line, names[k], k == 1 ? 16 : 10, hi[k], &v[k])) {
                twice |= have & (1 << k);
                have |= 1 << k;
            }
        }
    }
    if (have != 15 || twice || v[0] != 1 || v[2] == 0 || v[3] == 0) {
        return -1;
    }
    *hash = v[1];
    *ncases = (long)v[2];
    *chunk = (long)v[3];
    return 0;
}

static int read_manifest(const char *path, unsigned long long *hash, long *ncases, long *chunk)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        return -1;
    }
    int rc = cli_store_read_manifest(f, hash, ncases, chunk);
    fclose(f);
    return rc;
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
    st->lockfd = -1;
}

/* Take DIR/sweep.lock (flock, exclusive, without waiting) for the whole run,
 * so that a second sweep on the same directory is refused instead of
 * deleting the first one's claims. *created = 1 if the lock file is new.
 * CLI_EXIT_OK, or an exit code with the message printed. */
static int take_lock(cli_store *st, const char *cmd, int *created)
{
    char path[4300];
    snprintf(path, sizeof path, "%s/sweep.lock", st->dir);
    *created = 1;
    int fd = open(path, O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno == EEXIST) {
        *created = 0;
        fd = open(path, O_RDWR | O_CLOEXEC);
    }
    if (fd < 0) {
        cli_error(cmd, "cannot open the sweep's lock file %s: %s", path, strerror(errno));
        return CLI_EXIT_FAIL;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int e = errno;
        char pid[32] = "";
        ssize_t n = read(fd, pid, sizeof pid - 1);
        pid[n > 0 ? n : 0] = '\0';
        pid[strcspn(pid, "\n")] = '\0';
        close(fd);
        if (e == EWOULDBLOCK) {
            cli_error(cmd,
                      "%s is in use by another sweep (process %s holds %s): wait for it to "
                      "end, or give another --out; nothing was changed",
                      st->dir, pid[0] ? pid : "?", path);
            return CLI_EXIT_USAGE;
        }
        cli_error(cmd, "cannot lock %s: %s", path, strerror(e));
        return CLI_EXIT_FAIL;
    }
    st->lockfd = fd;
    return CLI_EXIT_OK;
}

/* Release the lock; remove the lock file too if this run created it. */
static void drop_lock(cli_store *st, int remove_file)
{
    if (st->lockfd < 0) {
        return;
    }
    if (remove_file) {
        char path[4300];
        snprintf(path, sizeof path, "%s/sweep.lock", st->dir);
        unlink(path);
    }
    close(st->lockfd);
    st->lockfd = -1;
}

void cli_store_close(cli_store *st)
{
    drop_lock(st, 0);
}

static int open_locked(cli_store *st, const char *cmd, const char *outdir, uint64_t hash,
                       long ncases, long chunk, const char *definition, const char *header,
                       int *resumed);

int cli_store_open(cli_store *st, const char *cmd, const char *outdir, uint64_t hash, long ncases,
                   long chunk, const char *definition, const char *header, int *resumed)
{
    cli_store_attach(st, cmd, outdir, hash, ncases, 0);
    *resumed = 0;
    int created = 0;
    int lrc = take_lock(st, cmd, &created);
    if (lrc != CLI_EXIT_OK) {
        return lrc;
    }
    int rc = open_locked(st, cmd, outdir, hash, ncases, chunk, definition, header, resumed);
    if (rc != CLI_EXIT_OK) {
        drop_lock(st, created && rc == CLI_EXIT_USAGE); /* a refused directory stays as it was */
        return rc;
    }
    /* this process's number in the lock file, for the message of a refused second sweep */
    char pid[32];
    int n = snprintf(pid, sizeof pid, "%ld\n", (long)getpid());
    if (ftruncate(st->lockfd, 0) != 0 || pwrite(st->lockfd, pid, (size_t)n, 0) != n) {
        pid[0] = '\0'; /* the message then says "process ?" */
    }
    return rc;
}

static int open_locked(cli_store *st, const char *cmd, const char *outdir, uint64_t hash,
                       long ncases, long chunk, const char *definition, const char *header,
                       int *resumed)
{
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
        int fd = st->lockfd;
        cli_store_attach(st, cmd, outdir, hash, ncases, c);
        st->lockfd = fd;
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
        int fd = st->lockfd;
        cli_store_attach(st, cmd, outdir, hash, ncases,
                         chunk > 0 ? chunk : cli_store_default_chunk(ncases));
        st->lockfd = fd;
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

/* The last line of chunk k: what it holds, and the CRC-32 of its rows (every
 * byte before this line). */
static void trailer(const cli_store *st, long k, uint32_t crc, char *buf, size_t n)
{
    long first, count;
    cli_store_chunk_cases(st, k, &first, &count);
    snprintf(buf, n, "#end chunk=%ld first=%ld count=%ld hash=%016llx crc32=%08lx\n", k, first,
             count, (unsigned long long)st->hash, (unsigned long)crc);
}

int cli_store_write_chunk(const cli_store *st, long k, const lf_sweep *s, const lf_case_eval *ev,
                          const lf_case_result *res, const double *metrics)
{
    char name[64], end[200];
    long first, count;
    cli_store_chunk_cases(st, k, &first, &count);
    chunk_name(k, "csv", name, sizeof name);
    /* the rows in memory first, for their checksum */
    char *rows = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&rows, &len);
    int bad = !mem;
    for (long j = 0; !bad && j < count; j++) {
        bad = lf_sweep_write_row(s, ev, first + j, &res[j],
                                 metrics + (size_t)j * (size_t)ev->nmetrics, mem) != LF_OK;
    }
    if (mem && fclose(mem) != 0) {
        bad = 1;
    }
    if (bad) {
        cli_error(st->cmd, "writing chunk %s failed (out of memory)", name);
        free(rows);
        return -1;
    }
    cli_outfile *f = cli_out_open(st->chunkdir, name);
    if (!f) {
        free(rows);
        return -1;
    }
    FILE *fp = cli_out_fp(f);
    trailer(st, k, cli_crc32(0, rows, len), end, sizeof end);
    fwrite(rows, 1, len, fp);
    fputs(end, fp);
    free(rows);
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

/* Check chunk k's text from @p f: every row there, in order, with the case
 * numbers of chunk k, then the trailer with the rows' checksum and nothing
 * after it. Copy the rows to @p out (if non-NULL) and pass each to @p fn
 * (before the checksum is known: a caller merging must drop the result of a
 * damaged chunk). 0 if intact; otherwise -1 with *why saying what is wrong. */
int cli_store_scan(const cli_store *st, long k, FILE *f, FILE *out, cli_store_row_fn fn, void *user,
                   char *line, char *work, const char **why)
{
    long first, count;
    cli_store_chunk_cases(st, k, &first, &count);
    long rows = 0;
    uint32_t crc = 0;
    *why = "it ends before its last line (cut short)";
    while (fgets(line, LINE_MAX_BYTES, f)) {
        size_t n = strlen(line);
        if (n == 0 || line[n - 1] != '\n') {
            *why = n + 1 == LINE_MAX_BYTES ? "a line is too long" : "a line is cut or holds a NUL";
            return -1;
        }
        if (line[0] == '#') {
            char end[200];
            trailer(st, k, crc, end, sizeof end);
            if (rows != count) {
                *why = "it has fewer rows than its cases";
            } else if (strcmp(line, end) != 0) {
                *why = strstr(line, " crc32=") ? "its checksum (CRC-32) does not match its rows "
                                                 "or its last line is damaged"
                                               : "its last line is not the expected one (no "
                                                 "checksum: written by an older leapflap, or "
                                                 "damaged)";
            } else if (fgetc(f) != EOF) {
                *why = "it goes on after its last line";
            } else {
                return 0;
            }
            return -1;
        }
        char *e = NULL;
        long idx = strtol(line, &e, 10);
        if (e == line || *e != ',' || rows >= count || idx != first + rows) {
            *why = "a row is not the expected case";
            return -1;
        }
        crc = cli_crc32(crc, line, n);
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
    return -1;
}

/* Chunk k's file through cli_store_scan: 0 intact, -1 absent, -2 damaged. */
static int scan_chunk(const cli_store *st, long k, FILE *out, cli_store_row_fn fn, void *user,
                      char *line, char *work, const char **why)
{
    char path[4400];
    chunk_path(st, k, "csv", path, sizeof path);
    FILE *f = fopen(path, "r");
    if (!f) {
        *why = "it is missing";
        return -1;
    }
    int rc = cli_store_scan(st, k, f, out, fn, user, line, work, why);
    fclose(f);
    return rc == 0 ? 0 : -2;
}

int cli_store_chunk_done(const cli_store *st, long k)
{
    char *line = malloc(LINE_MAX_BYTES);
    if (!line) {
        return 0;
    }
    const char *why = "";
    int rc = scan_chunk(st, k, NULL, NULL, NULL, line, NULL, &why);
    free(line);
    if (rc != 0) {
        char path[4400];
        chunk_path(st, k, "csv", path, sizeof path);
        if (rc == -2) {
            fprintf(stderr, "leapflap %s: note: %s fails its check (%s): computing it again\n",
                    st->cmd, path, why);
        }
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
        const char *why = "";
        if (scan_chunk(st, k, *missing ? NULL : fp, *missing ? NULL : fn, user, line, work, &why) !=
            0) {
            if (*missing < 3) {
                fprintf(stderr, "leapflap %s: note: chunk %ld of %s: %s\n", st->cmd, k,
                        st->chunkdir, why);
            }
            (*missing)++;
        }
    }
    free(line);
    free(work);
    if (*missing) {
        cli_out_abort(f);
        cli_error(st->cmd,
                  "%ld of %ld chunks are missing, incomplete or damaged in %s (sweep.csv "
                  "not written); run the same command again to compute them",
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

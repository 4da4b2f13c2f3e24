/* SPDX-License-Identifier: MIT */
#include "outfile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct cli_outfile {
    FILE *fp;
    char path[4096];
    char tmp[4200];
};

cli_outfile *cli_out_open_path(const char *path)
{
    cli_outfile *f = calloc(1, sizeof *f);
    if (!f) {
        fprintf(stderr, "leapflap: error: out of memory opening %s\n", path);
        return NULL;
    }
    snprintf(f->path, sizeof f->path, "%s", path);
    const char *slash = strrchr(path, '/');
    if (slash) {
        snprintf(f->tmp, sizeof f->tmp, "%.*s/.%s.tmp.%ld", (int)(slash - path), path, slash + 1,
                 (long)getpid());
    } else {
        snprintf(f->tmp, sizeof f->tmp, ".%s.tmp.%ld", path, (long)getpid());
    }
    f->fp = fopen(f->tmp, "w");
    if (!f->fp) {
        fprintf(stderr, "leapflap: error: cannot write %s: %s\n", path, strerror(errno));
        free(f);
        return NULL;
    }
    return f;
}

cli_outfile *cli_out_open(const char *dir, const char *name)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return cli_out_open_path(path);
}

FILE *cli_out_fp(cli_outfile *f)
{
    return f->fp;
}

const char *cli_out_path(const cli_outfile *f)
{
    return f->path;
}

int cli_out_commit(cli_outfile *f)
{
    /* the first failure's errno: a later successful call may change errno */
    int e = 0;
    errno = 0;
    if (fflush(f->fp) != 0) {
        e = errno ? errno : EIO;
    } else if (ferror(f->fp)) {
        e = EIO; /* an earlier write failed */
    }
    if (fclose(f->fp) != 0 && !e) {
        e = errno ? errno : EIO;
    }
    if (!e && rename(f->tmp, f->path) != 0) {
        e = errno;
    }
    if (e) {
        fprintf(stderr, "leapflap: error: writing %s failed: %s\n", f->path, strerror(e));
        remove(f->tmp);
    }
    free(f);
    return e ? -1 : 0;
}

void cli_out_abort(cli_outfile *f)
{
    if (!f) {
        return;
    }
    fclose(f->fp);
    remove(f->tmp);
    free(f);
}

/* SPDX-License-Identifier: MIT */
#define _GNU_SOURCE /* fopencookie */
#include "outfile.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

/* The CLI's one process-wide flag: the number of the signal that interrupted
 * the run (set only by the handler below, read by the writers). */
static volatile sig_atomic_t g_interrupted;

static void on_signal(int sig)
{
    g_interrupted = sig;
}

void cli_out_catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND; /* a second signal: the default action, at once */
    const int sigs[2] = {SIGINT, SIGTERM};
    for (int k = 0; k < 2; k++) {
        struct sigaction was;
        /* a signal ignored when the process started (a background job of a script, nohup)
         * stays ignored, as the one who started it asked */
        if (sigaction(sigs[k], NULL, &was) == 0 && was.sa_handler == SIG_IGN) {
            continue;
        }
        sigaction(sigs[k], &sa, NULL);
    }
}

int cli_out_interrupted(void)
{
    return (int)g_interrupted;
}

struct cli_outfile {
    FILE *fp;
    int fd;
    int werr; /* errno of the first failed write, or 0 */
    char path[4096];
    char tmp[4200];
};

/* The temporary file's stream: plain writes to its descriptor, refused once
 * the run is interrupted (the stream's error flag is then set, and the commit
 * removes the file). */
static ssize_t cookie_write(void *cookie, const char *buf, size_t n)
{
    cli_outfile *f = cookie;
    size_t done = 0;
    while (done < n) {
        if (g_interrupted) {
            errno = EINTR;
            return 0;
        }
        ssize_t w = write(f->fd, buf + done, n - done);
        if (w < 0 && errno == EINTR) {
            continue;
        }
        if (w <= 0) {
            if (!f->werr) {
                f->werr = w < 0 ? errno : EIO; /* ENOSPC, EIO, ... */
            }
            errno = f->werr;
            return 0;
        }
        done += (size_t)w;
    }
    return (ssize_t)n;
}

static int cookie_close(void *cookie)
{
    cli_outfile *f = cookie;
    int rc = close(f->fd);
    f->fd = -1;
    return rc;
}

cli_outfile *cli_out_open_path(const char *path)
{
    if (g_interrupted) {
        fprintf(stderr, "leapflap: error: interrupted: %s not written\n", path);
        return NULL;
    }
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
    f->fd = open(f->tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    cookie_io_functions_t io = {NULL, cookie_write, NULL, cookie_close};
    f->fp = f->fd >= 0 ? fopencookie(f, "w", io) : NULL;
    if (!f->fp) {
        fprintf(stderr, "leapflap: error: cannot write %s: %s\n", path, strerror(errno));
        if (f->fd >= 0) {
            close(f->fd);
            remove(f->tmp);
        }
        free(f);
        return NULL;
    }
    setvbuf(f->fp, NULL, _IOFBF, 65536);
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
    if (fflush(f->fp) != 0 || ferror(f->fp)) {
        e = f->werr ? f->werr : (errno ? errno : EIO); /* the first write that failed */
    }
    if (fclose(f->fp) != 0 && !e) {
        e = errno ? errno : EIO;
    }
    if (g_interrupted) {
        e = EINTR;
    }
    if (!e && rename(f->tmp, f->path) != 0) {
        e = errno;
    }
    if (e) {
        if (g_interrupted) {
            fprintf(stderr, "leapflap: error: interrupted: %s not written\n", f->path);
        } else {
            fprintf(stderr, "leapflap: error: writing %s failed: %s\n", f->path, strerror(e));
        }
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

int cli_out_finish(cli_outfile *f, int write_rc)
{
    if (write_rc == 0) {
        return cli_out_commit(f);
    }
    fflush(f->fp);
    int e = g_interrupted ? EINTR : f->werr;
    fprintf(stderr, "leapflap: error: writing %s failed%s%s\n", f->path, e ? ": " : "",
            e ? strerror(e) : "");
    cli_out_abort(f);
    return -1;
}

/* The PID of a temporary file's name ".NAME.tmp.PID", or 0 if it is not one. */
static long tmp_pid(const char *name)
{
    if (name[0] != '.') {
        return 0;
    }
    const char *last = NULL;
    for (const char *t = strstr(name + 1, ".tmp."); t; t = strstr(t + 1, ".tmp.")) {
        last = t;
    }
    if (!last || last == name + 1 || last[5] == '\0') {
        return 0;
    }
    long pid = 0;
    for (const char *p = last + 5; *p; p++) {
        if (!isdigit((unsigned char)*p) || pid > 100000000L) {
            return 0;
        }
        pid = pid * 10 + (*p - '0');
    }
    return pid;
}

void cli_out_clean_stale(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        return;
    }
    long self = (long)getpid();
    struct dirent *e;
    char path[8400];
    while ((e = readdir(d)) != NULL) {
        long pid = tmp_pid(e->d_name);
        if (pid <= 0 || pid == self) {
            continue;
        }
        if (kill((pid_t)pid, 0) == 0 || errno != ESRCH) {
            continue; /* its process runs (or may: EPERM), and may still write it */
        }
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        remove(path);
    }
    closedir(d);
}

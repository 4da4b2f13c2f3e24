/* SPDX-License-Identifier: MIT */
/* MPI for the sweep (see sweep_mpi.h). The only file that includes mpi.h. */
#define _POSIX_C_SOURCE 200809L
#include "sweep_mpi.h"

#include <stdlib.h>
#include <time.h>

#include "cli.h"

#ifdef LF_HAVE_MPI
#include <mpi.h>
#endif

static int env_int(const char *name, int fallback)
{
    const char *v = getenv(name);
    if (!v || !*v) {
        return fallback;
    }
    char *e = NULL;
    long n = strtol(v, &e, 10);
    return (*e == '\0' && n > 0 && n < 1000000) ? (int)n : fallback;
}

int cli_par_local_size(void)
{
    return env_int("OMPI_COMM_WORLD_LOCAL_SIZE", 1);
}

int cli_par_available(void)
{
#ifdef LF_HAVE_MPI
    return 1;
#else
    return 0;
#endif
}

int cli_par_init(cli_par *p, const char *cmd)
{
    p->rank = 0;
    p->size = 1;
    p->active = 0;
    int world = env_int("OMPI_COMM_WORLD_SIZE", 0);
    if (world == 0) {
        return 0; /* not under mpirun: no MPI at all */
    }
#ifdef LF_HAVE_MPI
    int provided = 0;
    /* only the main thread calls MPI; OpenMP threads compute */
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        cli_error(cmd, "MPI_Init_thread failed");
        return -1;
    }
    p->active = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &p->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &p->size);
    return 0;
#else
    if (world > 1) {
        cli_error(cmd,
                  "started by mpirun with %d processes, but this leapflap was built "
                  "without MPI (rebuild with Open MPI installed, -DLEAPFLAP_MPI=ON)",
                  world);
        return -1;
    }
    return 0;
#endif
}

void cli_par_finalize(cli_par *p)
{
#ifdef LF_HAVE_MPI
    if (p->active) {
        MPI_Finalize();
        p->active = 0;
    }
#else
    (void)p;
#endif
}

int cli_par_max_int(const cli_par *p, int v)
{
#ifdef LF_HAVE_MPI
    if (p->active) {
        int out = v;
        MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        return out;
    }
#else
    (void)p;
#endif
    return v;
}

void cli_par_bcast_long(const cli_par *p, long *v, int n)
{
#ifdef LF_HAVE_MPI
    if (p->active) {
        MPI_Bcast(v, n, MPI_LONG, 0, MPI_COMM_WORLD);
    }
#else
    (void)p;
    (void)v;
    (void)n;
#endif
}

long cli_par_sum_long(const cli_par *p, long v)
{
#ifdef LF_HAVE_MPI
    if (p->active) {
        long out = v;
        MPI_Allreduce(&v, &out, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
        return out;
    }
#else
    (void)p;
#endif
    return v;
}

void cli_par_gather_double(const cli_par *p, const double *v, int n, double *out)
{
#ifdef LF_HAVE_MPI
    if (p->active) {
        MPI_Gather(v, n, MPI_DOUBLE, out, n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
        return;
    }
#else
    (void)p;
#endif
    for (int i = 0; i < n; i++) {
        out[i] = v[i];
    }
}

void cli_par_barrier(const cli_par *p)
{
#ifdef LF_HAVE_MPI
    if (p->active) {
        /* Open MPI's blocking barrier spins a core; a process that finished
         * its share waits here while others compute, so poll gently */
        MPI_Request req;
        MPI_Ibarrier(MPI_COMM_WORLD, &req);
        int done = 0;
        struct timespec ms = {0, 1000000};
        for (;;) {
            MPI_Test(&req, &done, MPI_STATUS_IGNORE);
            if (done) {
                break;
            }
            nanosleep(&ms, NULL);
        }
    }
#else
    (void)p;
#endif
}

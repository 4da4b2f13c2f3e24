/* SPDX-License-Identifier: MIT */
/* The sweep's only contact with MPI (Open MPI), behind a small interface so
 * that a plain run never touches MPI: MPI_Init is called only when the
 * process was started by mpirun (OMPI_COMM_WORLD_SIZE in the environment).
 * Without MPI, or outside mpirun, everything is a single process of rank 0. */
#ifndef LF_SWEEP_MPI_H
#define LF_SWEEP_MPI_H

typedef struct cli_par {
    int rank;   /* this process, 0 .. size-1 */
    int size;   /* number of processes */
    int active; /* 1 when MPI was initialised (and must be finalised) */
} cli_par;

/* Start MPI if launched by mpirun. 0 on success; -1 with a message printed
 * (e.g. launched by mpirun with several processes but built without MPI). */
int cli_par_init(cli_par *p, const char *cmd);
/* Finalise MPI if it was started. */
void cli_par_finalize(cli_par *p);
/* The largest of @p v over all processes (every process gets it). */
int cli_par_max_int(const cli_par *p, int v);
/* Rank 0's v[0..n-1] to every process. */
void cli_par_bcast_long(const cli_par *p, long *v, int n);
/* Sum of @p v over all processes. */
long cli_par_sum_long(const cli_par *p, long v);
/* Rank 0 receives every process's v[0..n-1] in out[r * n ..] (others: out unused). */
void cli_par_gather_double(const cli_par *p, const double *v, int n, double *out);
/* Wait for every process, sleeping rather than spinning while waiting. */
void cli_par_barrier(const cli_par *p);
/* Processes of this job on this machine (OMPI_COMM_WORLD_LOCAL_SIZE, else 1). */
int cli_par_local_size(void);
/* 1 if this build can run under mpirun. */
int cli_par_available(void);

#endif

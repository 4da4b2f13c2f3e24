/* SPDX-License-Identifier: MIT */
/* Benchmark of design-space sweeps (issue #6), on the paper's sweep: the
 * flight stage from a given state over f = 0.2..18 Hz (90 values), U =
 * 0.05..20 m/s (100 values) and theta_a = 0..10 deg (11 values), 99,000
 * flights of 10 s. Every case is flown for the whole 10 s (start high above
 * the ground, the stall and divergence stops relaxed), the worst case of the
 * sweep's cost.
 *
 *  1. cases per second and CPU time per case on a uniform random subset of
 *     the 99,000 cases, with 1 and 2 OpenMP threads;
 *  2. scaling of `leapflap sweep` on a 200-case grid: 1 -> 2 threads, and
 *     1 -> 2 MPI ranks (mpirun, 1 thread each), parallel efficiency, and the
 *     result files compared byte for byte;
 *  3. the cost of one case against the number of strips and the simulated time;
 *  4. the same flights in bench/flight_numpy.py (plain NumPy, fixed-step RK4),
 *     run in this benchmark: the speed ratio per core and the agreement of
 *     the final states;
 *  5. the full sweep's time on 2 cores, extrapolated from 1 and 2;
 *  6. (section "steps", not in the default list) the four flights of section 4
 *     flown in C only for --steps-time seconds (default 10): steps, right-hand
 *     sides, CPU and the climb rate of each, to see what a setting (a model
 *     key or a tolerance, given with --set) does to the step count.
 *
 * With --compare-defaults (and --set options that change the flight's
 * numerics, e.g. sweep-grade tolerances), section 1 also runs the subset at
 * the default settings and reports how far each outcome metric moved and how
 * much CPU the settings saved; --compare-set KEY=VALUE (repeatable) adds
 * settings to that comparison run only, e.g. a tight reference tolerance
 * (--compare-set flight.rtol=1e-10 ...). Section 4 always flies each flight a third
 * time at rtol = 1e-11 and reports both codes' errors against it, so the
 * speed ratio is read at a known accuracy of each.
 *
 *   bench_sweep [--subset N] [--seed S] [--cli PATH] [--python PY] [--out DIR]
 *               [--np-cases K] [--np-time T] [--np-spc N] [--no-mpi] [--no-numpy]
 *               [--sections paper,cli,cost,numpy,steps] [--repeat R] [--compare-defaults]
 *               [--compare-set KEY=VALUE]... [--steps-time T] [--set KEY=VALUE]...
 *
 * --set applies further settings to every case (e.g. looser tolerances:
 * --set flight.rtol=1e-6 --set flight.atol=1e-8). Results on stdout and in
 * DIR/bench_sweep.json (DIR default bench-sweep-out).
 * Timings of a shared machine vary: the load average is printed beside them. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <omp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/model.h"
#include "leapflap/sweep.h"
#include "numeric/vmath.h"

#define FULL_F 90
#define FULL_U 100
#define FULL_TH 11

typedef struct opts {
    long subset;
    uint64_t seed;
    const char *cli, *python, *out;
    int np_cases, np_spc, mpi, numpy;
    double np_time, steps_time;
    const char *sections; /* comma-separated: paper, cli, cost, numpy, steps */
    int repeat;           /* CLI timings: best of this many runs */
    int compare_defaults; /* section 1: also the subset at the default settings */
} opts;

static int want(const opts *o, const char *name)
{
    return strstr(o->sections, name) != NULL;
}

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double loadavg(void)
{
    double l = -1;
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (fscanf(f, "%lf", &l) != 1) {
            l = -1;
        }
        fclose(f);
    }
    return l;
}

/* The sweep's base settings, as `--set` options (also passed to the CLI). */
static const char *const k_sets[] = {"flight.start=given",          "flight.z0_m=3000",
                                     "flight.t_end_s=10",           "flight.stall_speed_m_s=0",
                                     "flight.stall_alpha_rad=3.1",  "flight.pitch_limit_rad=10",
                                     "flight.speed_limit_m_s=1000", NULL};

/* Every setting of the benchmark's base model: k_sets, the vehicle's mass
 * properties, then the user's --set options (a benchmark program: globals). */
#define MAX_SETS 64
static const char *g_sets[MAX_SETS + 1];
static int g_nsets, g_nbase; /* g_sets[0 .. g_nbase-1]: the base settings, then the user's */
static char g_mass_set[64], g_inertia_set[64];
static const char *g_compare[MAX_SETS + 1]; /* --compare-set: the comparison run's own settings */

static void add_set(const char *s)
{
    if (g_nsets < MAX_SETS) {
        g_sets[g_nsets++] = s;
        g_sets[g_nsets] = NULL;
    }
}

/* The base model: defaults, the settings above (with the user's, or without them when
 * @p base_only), then @p extra. */
static int model_with(lf_model *m, int base_only, const char *const *extra)
{
    lf_config cfg;
    lf_error e;
    if (lf_model_init(m, &cfg, &e) != LF_OK) {
        fprintf(stderr, "bench_sweep: %s\n", e.msg);
        return -1;
    }
    const char *const *lists[2] = {g_sets, extra};
    for (int k = 0; k < 2; k++) {
        for (int i = 0; lists[k] && lists[k][i] && !(k == 0 && base_only && i >= g_nbase); i++) {
            if (lf_config_set(&cfg, lists[k][i], &e) != LF_OK) {
                fprintf(stderr, "bench_sweep: %s\n", e.msg);
                return -1;
            }
        }
    }
    return 0;
}

static int base_model(lf_model *m, const char *const *extra)
{
    return model_with(m, 0, extra);
}

static int vehicle_mass(void)
{
    lf_model *m = malloc(sizeof *m);
    lf_config cfg;
    lf_error e;
    lf_model_init(m, &cfg, &e);
    lf_leap_opts lo;
    lf_leap_opts_default(&lo);
    lo.stance_only = 1;
    lf_leap_result lr;
    int rc = -1;
    if (lf_leap_run(&m->leg, &m->body, &m->spring, &m->leap, &lo, &lr, &e) == LF_OK &&
        lr.mass_kg > 0 && lr.inertia_kg_m2 > 0) {
        snprintf(g_mass_set, sizeof g_mass_set, "flight.mass_kg=%.17g", lr.mass_kg);
        snprintf(g_inertia_set, sizeof g_inertia_set, "flight.pitch_inertia_kg_m2=%.17g",
                 lr.inertia_kg_m2);
        printf("vehicle from the leap stage: mass %.4g kg, pitch inertia %.4g kg m^2\n", lr.mass_kg,
               lr.inertia_kg_m2);
        rc = 0;
    } else {
        /* the paper's Table 1 mass; inertia of the body */
        snprintf(g_mass_set, sizeof g_mass_set, "flight.mass_kg=0.066");
        snprintf(g_inertia_set, sizeof g_inertia_set, "flight.pitch_inertia_kg_m2=1e-4");
        printf("vehicle: the leap stage gave no mass properties (%s); using 0.066 kg, 1e-4 "
               "kg m^2\n",
               e.msg);
        rc = 0;
    }
    free(m);
    return rc;
}

/* ---- 1. the paper's sweep: cases per second on a random subset ------------------ */

static uint64_t splitmix(uint64_t *s)
{
    uint64_t z = (*s += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

typedef struct rates {
    long n, k;               /* cases of the sweep, of the subset */
    double mean_cpu, se_cpu; /* CPU s per case (1 thread) and its standard error */
    double median_cpu, max_cpu;
    double wall1, wall2, eff; /* the subset on 1 and 2 threads */
    double grid_eff;          /* thread efficiency of section 2 (0: not measured) */
} rates;

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The paper's sweep on the base model (with the user's settings, or instead with
 * the --compare-set ones when @p base_only). */
static lf_sweep *paper_sweep(int base_only, lf_model **mout)
{
    lf_model *m = malloc(sizeof *m);
    lf_sweep *s = NULL;
    lf_error e;
    const char *axes[] = {"wing.frequency_hz=0.2:18:90", "flight.speed0_m_s=0.05:20:100",
                          "wing.theta_a_deg=0:10:11"};
    if (!m || model_with(m, base_only, base_only ? g_compare : NULL) != 0 ||
        lf_sweep_create(m, &s, &e) != LF_OK) {
        fprintf(stderr, "bench_sweep: cannot set up the paper's sweep\n");
        free(m);
        return NULL;
    }
    for (int a = 0; a < 3; a++) {
        if (lf_sweep_add_vary(s, axes[a], &e) != LF_OK) {
            fprintf(stderr, "bench_sweep: %s\n", e.msg);
            lf_sweep_free(s);
            free(m);
            return NULL;
        }
    }
    lf_sweep_prepare(s, &e);
    *mout = m;
    return s;
}

/* --compare-defaults: the same cases at the default settings, 1 thread; how far each
 * metric moved (max and median absolute difference where both are finite) and the CPU. */
static void compare_defaults(const lf_case_eval *ev, const long *idx, long k, const double *met,
                             const lf_case_result *res, double mean_cpu, FILE *js)
{
    lf_model *m = NULL;
    lf_sweep *s = paper_sweep(1, &m);
    if (!s) {
        return;
    }
    size_t nm = (size_t)ev->nmetrics;
    double *ref = malloc((size_t)k * nm * sizeof *ref), *d = malloc((size_t)k * sizeof *d);
    lf_case_result *rr = malloc((size_t)k * sizeof *rr);
    lf_error e;
    double sum = 0;
    for (long i = 0; i < k; i++) {
        double c0 = cpu_s();
        lf_sweep_run_cases(s, ev, &idx[i], 1, 1, &rr[i], ref + (size_t)i * nm, &e);
        sum += cpu_s() - c0;
    }
    long status_changes = 0;
    for (long i = 0; i < k; i++) {
        status_changes += rr[i].status != res[i].status;
    }
    printf("   against the default settings%s", g_compare[0] ? " with" : "");
    for (int i = 0; g_compare[i]; i++) {
        printf(" %s", g_compare[i]);
    }
    printf(" (same %ld cases, 1 thread): CPU per case %.3f s there, %.3f s here (%.2f times "
           "less); %ld status changes\n",
           k, sum / (double)k, mean_cpu, sum / (double)k / mean_cpu, status_changes);
    fprintf(js,
            "  \"compare_defaults\": {\"default_mean_cpu_s\": %.6g, \"status_changes\": %ld, "
            "\"metrics\": {",
            sum / (double)k, status_changes);
    for (size_t j = 0; j < nm; j++) {
        long nd = 0, changed = 0;
        for (long i = 0; i < k; i++) {
            double a = ref[(size_t)i * nm + j], b = met[(size_t)i * nm + j];
            if (isfinite(a) && isfinite(b)) {
                d[nd++] = fabs(a - b);
            } else if (isfinite(a) != isfinite(b)) {
                changed++;
            }
        }
        qsort(d, (size_t)nd, sizeof *d, cmp_double);
        double mx = nd ? d[nd - 1] : 0, med = nd ? d[nd / 2] : 0;
        printf("     %-24s max |diff| %.3g, median %.3g (%ld cases with both finite, %ld that "
               "exist in only one)\n",
               ev->metrics[j], mx, med, nd, changed);
        fprintf(js,
                "%s\"%s\": {\"max_abs_diff\": %.6g, \"median_abs_diff\": %.6g, \"n\": %ld, "
                "\"exist_in_one\": %ld}",
                j ? ", " : "", ev->metrics[j], mx, med, nd, changed);
    }
    fprintf(js, "}},\n");
    free(ref);
    free(d);
    free(rr);
    lf_sweep_free(s);
    free(m);
}

static int paper_subset(const opts *o, rates *out, FILE *js)
{
    lf_model *m = NULL;
    lf_sweep *s = paper_sweep(0, &m);
    if (!s) {
        return -1;
    }
    lf_case_eval ev;
    lf_error e;
    lf_sweep_stage_eval(LF_SWEEP_STAGE_FLIGHT, &ev, &e);
    long n = lf_sweep_ncases(s), k = o->subset;
    /* a uniform sample of k distinct cases (partial Fisher-Yates), run in the
     * drawn order (not sorted by cost, which would put the dearest last) */
    long *idx = malloc((size_t)n * sizeof *idx);
    for (long i = 0; i < n; i++) {
        idx[i] = i;
    }
    uint64_t st = o->seed;
    for (long i = 0; i < k; i++) {
        long j = i + (long)(splitmix(&st) % (uint64_t)(n - i));
        long t = idx[i];
        idx[i] = idx[j];
        idx[j] = t;
    }
    size_t nm = (size_t)ev.nmetrics;
    lf_case_result *res = malloc((size_t)k * sizeof *res);
    double *met = malloc((size_t)k * nm * sizeof *met);
    double *met2 = malloc((size_t)k * nm * sizeof *met2);
    double *cpu = malloc((size_t)k * sizeof *cpu);
    printf("\n1. the paper's sweep (%ld cases): a uniform random subset of %ld cases (seed %llu), "
           "every case 10 s of flight; load average %.2f\n",
           n, k, (unsigned long long)o->seed, loadavg());
    /* one thread, case by case, each case's CPU time */
    double w0 = wall_s(), sum = 0, sum2 = 0;
    for (long i = 0; i < k; i++) {
        double c0 = cpu_s();
        lf_sweep_run_cases(s, &ev, &idx[i], 1, 1, &res[i], met + (size_t)i * nm, &e);
        cpu[i] = cpu_s() - c0;
        sum += cpu[i];
        sum2 += cpu[i] * cpu[i];
    }
    out->wall1 = wall_s() - w0;
    w0 = wall_s();
    lf_sweep_run_cases(s, &ev, idx, k, 2, res, met2, &e);
    out->wall2 = wall_s() - w0;
    long nok = 0;
    int same = 1;
    for (long i = 0; i < (long)(k * (long)nm); i++) {
        same &= (isnan(met[i]) && isnan(met2[i])) || met[i] == met2[i];
    }
    for (long i = 0; i < k; i++) {
        nok += res[i].status == LF_OK;
    }
    out->n = n;
    out->k = k;
    out->mean_cpu = sum / (double)k;
    out->se_cpu = sqrt(fmax(sum2 / (double)k - out->mean_cpu * out->mean_cpu, 0) / (double)(k - 1));
    qsort(cpu, (size_t)k, sizeof *cpu, cmp_double);
    out->median_cpu = cpu[k / 2];
    out->max_cpu = cpu[k - 1];
    out->eff = out->wall1 / (2.0 * out->wall2);
    printf("   1 thread : %.2f s wall -> %.3f cases/s; CPU per case: mean %.3f s (standard error "
           "%.3f s), median %.3f s, largest %.3f s\n",
           out->wall1, (double)k / out->wall1, out->mean_cpu, out->se_cpu, out->median_cpu,
           out->max_cpu);
    printf("   2 threads: %.2f s wall -> %.3f cases/s, efficiency %.1f %% (on %ld cases the "
           "dearest, %.2f s, is a large part of the total); results %s; %ld ok, %ld failed\n",
           out->wall2, (double)k / out->wall2, 100 * out->eff, k, out->max_cpu,
           same ? "identical" : "DIFFERENT", nok, k - nok);
    fprintf(js,
            "  \"paper_sweep\": {\"cases\": %ld, \"subset\": %ld, \"seed\": %llu, "
            "\"mean_cpu_s\": %.6g, \"se_cpu_s\": %.6g, \"median_cpu_s\": %.6g, "
            "\"max_cpu_s\": %.6g, \"wall_1thread_s\": %.6g, \"wall_2threads_s\": %.6g, "
            "\"efficiency_2threads\": %.4g, \"ok\": %ld, \"identical_1_2_threads\": %s},\n",
            n, k, (unsigned long long)o->seed, out->mean_cpu, out->se_cpu, out->median_cpu,
            out->max_cpu, out->wall1, out->wall2, out->eff, nok, same ? "true" : "false");
    if (o->compare_defaults) {
        compare_defaults(&ev, idx, k, met, res, out->mean_cpu, js);
    }
    free(cpu);
    free(idx);
    free(res);
    free(met);
    free(met2);
    lf_sweep_free(s);
    free(m);
    return 0;
}

/* The full sweep's time on 2 cores from the subset's mean CPU per case and
 * the thread efficiency of the grid (section 2; else the subset's). */
static void summary(const rates *r, FILE *js)
{
    double eff = r->grid_eff > 0 ? r->grid_eff : r->eff;
    double total = (double)r->n * r->mean_cpu, t2 = total / (2.0 * eff);
    double lo = (double)r->n * (r->mean_cpu - 2 * r->se_cpu) / (2.0 * eff);
    double hi = (double)r->n * (r->mean_cpu + 2 * r->se_cpu) / (2.0 * eff);
    printf("\n5. the full sweep of %ld flights of 10 s, extrapolated from the %ld-case subset: "
           "%.0f s CPU; on 2 cores at %.1f %% efficiency %.0f s = %.2f h (2 standard errors: "
           "%.2f .. %.2f h); target < 0.5 h\n",
           r->n, r->k, total, 100 * eff, t2, t2 / 3600, lo / 3600, hi / 3600);
    fprintf(js,
            "  \"full_sweep\": {\"cpu_s\": %.6g, \"efficiency\": %.4g, \"two_cores_s\": %.6g, "
            "\"two_cores_s_low\": %.6g, \"two_cores_s_high\": %.6g},\n",
            total, eff, t2, lo, hi);
}

/* ---- 2. scaling of the CLI: threads and MPI ranks ------------------------------------ */

/* 200 cases: a run of several seconds at one thread, long against the process's start-up
 * (about 0.04 s; mpirun's about 0.6 s) and the last case's imbalance (the 50 cases of
 * sessions 1-4 took about 1 s once a case had become 2.5 times cheaper, and their
 * efficiency scattered from 83 to 103 % between runs) */
static const char *const k_grid = "--vary wing.frequency_hz=1:9:5 --vary flight.speed0_m_s=4:20:5 "
                                  "--vary wing.theta_a_deg=0:10:8";

/* Run the CLI sweep (prefix: "" or an mpirun command) into DIR; wall seconds or -1. */
static double run_cli(const opts *o, const char *prefix, int threads, const char *dir)
{
    char cmd[8192];
    int n = snprintf(cmd, sizeof cmd,
                     "rm -rf '%s' && %s '%s' sweep --stage flight %s --threads %d "
                     "--chunk 1 --no-figures --quiet --out '%s'",
                     dir, prefix, o->cli, k_grid, threads, dir);
    for (int i = 0; g_sets[i]; i++) {
        n += snprintf(cmd + n, sizeof cmd - (size_t)n, " --set '%s'", g_sets[i]);
    }
    snprintf(cmd + n, sizeof cmd - (size_t)n, " >/dev/null");
    double t0 = wall_s();
    int rc = system(cmd);
    double t = wall_s() - t0;
    if (rc != 0) {
        fprintf(stderr, "bench_sweep: failed (%d): %s\n", rc, cmd);
        return -1;
    }
    return t;
}

static int same_file(const char *a, const char *b)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "cmp -s '%s' '%s'", a, b);
    return system(cmd) == 0;
}

static double cli_scaling(const opts *o, FILE *js)
{
    char d[4][1024], csv[4][4200];
    const char *names[4] = {"t1", "t2", "r1", "r2"};
    for (int i = 0; i < 4; i++) {
        snprintf(d[i], sizeof d[i], "%s/cli_%s", o->out, names[i]);
        snprintf(csv[i], sizeof csv[i], "%s/sweep.csv", d[i]);
    }
    printf("\n2. leapflap sweep on a 200-case grid (%s), best of %d interleaved runs each; load "
           "average %.2f\n",
           k_grid, o->repeat, loadavg());
    const char *mpirun = "OMPI_MCA_plm=isolated OMPI_MCA_btl_vader_single_copy_mechanism=none "
                         "OMPI_MCA_rmaps_base_oversubscribe=1 mpirun --allow-run-as-root "
                         "--oversubscribe -np";
    int nconf = o->mpi && system("command -v mpirun >/dev/null 2>&1") == 0 ? 4 : 2;
    char pre[2][512];
    snprintf(pre[0], sizeof pre[0], "%s 1", mpirun);
    snprintf(pre[1], sizeof pre[1], "%s 2", mpirun);
    /* the configurations in rounds, so that each meets the machine's load alike; the
     * shortest time of each counts */
    double best[4] = {-1, -1, -1, -1};
    for (int r = 0; r < (o->repeat > 0 ? o->repeat : 1); r++) {
        for (int k = 0; k < nconf; k++) {
            double t = k < 2 ? run_cli(o, "", k + 1, d[k]) : run_cli(o, pre[k - 2], 1, d[k]);
            if (t > 0 && (best[k] < 0 || t < best[k])) {
                best[k] = t;
            }
        }
    }
    double t1 = best[0], t2 = best[1], r1 = best[2], r2 = best[3];
    int ident_t = t1 > 0 && t2 > 0 && same_file(csv[0], csv[1]);
    int ident_r = r1 > 0 && r2 > 0 && same_file(csv[0], csv[2]) && same_file(csv[0], csv[3]);
    printf("   threads: 1 -> %.2f s, 2 -> %.2f s wall: speed-up %.2f, efficiency %.1f %%; files "
           "%s\n",
           t1, t2, t1 / t2, 100 * t1 / (2 * t2), ident_t ? "identical" : "DIFFERENT");
    if (r1 > 0 && r2 > 0) {
        printf("   MPI ranks (1 thread each): 1 -> %.2f s, 2 -> %.2f s wall: speed-up %.2f, "
               "efficiency %.1f %%; files %s\n",
               r1, r2, r1 / r2, 100 * r1 / (2 * r2), ident_r ? "identical" : "DIFFERENT");
    } else {
        printf("   MPI ranks: not measured (no mpirun or --no-mpi)\n");
    }
    fprintf(js,
            "  \"cli_scaling\": {\"grid\": \"%s\", \"threads1_s\": %.6g, \"threads2_s\": %.6g, "
            "\"thread_efficiency\": %.4g, \"ranks1_s\": %.6g, \"ranks2_s\": %.6g, "
            "\"rank_efficiency\": %.4g, \"identical_threads\": %s, \"identical_ranks\": %s},\n",
            k_grid, t1, t2, t1 / (2 * t2), r1, r2, r1 > 0 && r2 > 0 ? r1 / (2 * r2) : -1,
            ident_t ? "true" : "false", ident_r ? "true" : "false");
    return t1 > 0 && t2 > 0 ? t1 / (2 * t2) : 0;
}

/* ---- 3. cost against strips and simulated time -------------------------------------- */

/* CPU seconds of one flight of the reference case with @p extra settings. */
static double one_case(const char *const *extra, lf_pipeline_result *r)
{
    lf_model *m = malloc(sizeof *m);
    if (base_model(m, extra) != 0) {
        free(m);
        return -1;
    }
    m->flight.start = LF_START_GIVEN;
    lf_error e;
    double c0 = cpu_s();
    lf_status st = lf_pipeline_run(m, NULL, r, &e);
    double c = cpu_s() - c0;
    free(m);
    if (st != LF_OK) {
        fprintf(stderr, "bench_sweep: %s\n", e.msg);
        return -1;
    }
    return c;
}

/* The cost of the reference flight (9 Hz, 10 m/s, 4.5 deg) for each value of one key. */
static void cost_curve(FILE *js, const char *name, const char *key, const double *v, int n)
{
    fprintf(js, "  \"%s\": [", name);
    for (int i = 0; i < n; i++) {
        char set[96];
        snprintf(set, sizeof set, "%s=%g", key, v[i]);
        const char *extra[] = {"wing.frequency_hz=9", "flight.speed0_m_s=10",
                               "wing.theta_a_deg=4.5", set, NULL};
        lf_pipeline_result r;
        double c = one_case(extra, &r);
        double sim = r.flight.t_end_s - r.flight.t0_s;
        printf("   %s = %-4g: %.3f s CPU, %ld steps, %ld right-hand sides, %.3f s CPU per "
               "simulated s\n",
               key, v[i], c, r.flight.nsteps, r.flight.nrhs, sim > 0 ? c / sim : 0);
        fprintf(js, "%s{\"%s\": %g, \"cpu_s\": %.6g, \"steps\": %ld, \"rhs\": %ld}", i ? ", " : "",
                key, v[i], c, r.flight.nsteps, r.flight.nrhs);
    }
    fprintf(js, "],\n");
}

static void cost_curves(FILE *js)
{
    const double strips[] = {4, 8, 12, 24, 48}, tend[] = {1, 2, 5, 10, 20};
    printf("\n3. one flight (f = 9 Hz, U = 10 m/s, theta_a = 4.5 deg; 12 strips, 10 s unless "
           "varied): CPU time; load average %.2f\n",
           loadavg());
    cost_curve(js, "cost_vs_strips", "wing.strips", strips, 5);
    cost_curve(js, "cost_vs_time", "flight.t_end_s", tend, 5);
}

/* ---- 4. NumPy ----------------------------------------------------------------------- */

/* the flights of sections 4 and 6: (f Hz, U m/s, theta_a deg) */
static const double k_np_cases[4][3] = {{9, 10, 4.5}, {5, 8, 0}, {15, 6, 10}, {2, 12, 6}};

/* CPU seconds of flight @p i of k_np_cases with the end time @p tend and the further
 * settings @p more (NULL-terminated, or NULL). */
static double np_case(int i, const char *tend, const char *const *more, lf_pipeline_result *r)
{
    char fa[64], ua[64], ta[64];
    snprintf(fa, sizeof fa, "wing.frequency_hz=%.17g", k_np_cases[i][0]);
    snprintf(ua, sizeof ua, "flight.speed0_m_s=%.17g", k_np_cases[i][1]);
    snprintf(ta, sizeof ta, "wing.theta_a_deg=%.17g", k_np_cases[i][2]);
    const char *extra[16] = {tend, fa, ua, ta};
    int n = 4;
    for (int k = 0; more && more[k] && n < 15; k++) {
        extra[n++] = more[k];
    }
    extra[n] = NULL;
    return one_case(extra, r);
}

static int has_numpy(const char *py)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s -c 'import numpy' >/dev/null 2>&1", py);
    return system(cmd) == 0;
}

static void write_params(FILE *f, const lf_model *m)
{
    const lf_wing_def *w = &m->wing;
    const lf_mst_def *s = &m->mst;
    const lf_flight_def *d = &m->flight;
    const lf_tail_def *t = &m->tail;
    fprintf(f,
            "{\"rho\": %.17g, \"nu\": %.17g, \"span\": %.17g, \"area\": %.17g, \"strips\": %d, "
            "\"amplitude\": %.17g, \"beta0\": %.17g, \"mean_pitch\": %.17g, \"twist\": %.17g, "
            "\"axis_chord_frac\": %.17g, \"alpha0\": %.17g, \"eta_s\": %.17g, "
            "\"stall_max\": %.17g, \"stall_min\": %.17g, \"stall_width\": %.17g, "
            "\"cd_cf\": %.17g, \"cmac\": %.17g, \"c1_num\": %.17g, \"c1_den\": %.17g, "
            "\"c2_const\": %.17g, \"c2_coef\": %.17g, \"cdf_coef\": %.17g, \"cdf_exp\": %.17g, "
            "\"re_min\": %.17g, \"sep_am\": %.17g, \"tau1\": %.17g, \"tau2\": %.17g, "
            "\"finite_ar\": %d, \"cd90_drop\": %.17g, \"cd90_scale\": %.17g, "
            "\"deep_a\": %.17g, \"deep_b\": %.17g,\n",
            m->air.density_kg_m3, m->air.kinematic_viscosity_m2_s, w->span_m, w->area_m2, w->strips,
            w->amplitude_rad, w->mean_dihedral_rad, w->mean_pitch_rad, w->twist_rad_per_m,
            w->axis_chord_frac, s->alpha0_rad, s->eta_s, s->stall_max_rad, s->stall_min_rad,
            s->stall_width_rad, s->cd_cf, s->cmac, s->jones_c1_num, s->jones_c1_den,
            s->jones_c2_const, s->jones_c2_coef, s->cdf_coef, s->cdf_exp, s->re_min,
            s->sep_apparent_factor, s->tau1, s->tau2, s->finite_ar_cd90, s->cd90_ar_drop,
            s->cd90_ar_scale, s->deep_stall_a, s->deep_stall_b);
    fprintf(f,
            " \"mass\": %.17g, \"inertia\": %.17g, \"z0\": %.17g, \"pitch0\": %.17g, "
            "\"path0\": %.17g, \"q0\": %.17g, \"hinge_x\": %.17g, \"hinge_z\": %.17g, "
            "\"body_cda\": %.17g, \"ground_z\": %.17g, \"crash_speed\": %.17g, "
            "\"pitch_limit\": %.17g, \"stall_speed\": %.17g, \"speed_limit\": %.17g, "
            "\"stall_alpha\": %.17g, \"steady_cycles\": %d, \"steady_tol\": %.17g, "
            "\"added_mass_coupling\": %d, \"theta_a_hold\": %d, \"t_end\": %.17g,\n"
            " \"tail\": %d, \"tail_area\": %.17g, \"tail_ar\": %.17g, \"tail_cla\": %.17g, "
            "\"tail_arm\": %.17g, \"tail_height\": %.17g, \"tail_incidence\": %.17g, "
            "\"tail_cd0\": %.17g, \"tail_cd90\": %.17g, \"downwash_factor\": %.17g, "
            "\"max_downwash\": %.17g}",
            d->mass_kg, d->pitch_inertia_kg_m2, d->z0_m, d->pitch0_rad, d->path0_rad, d->q0_rad_s,
            d->hinge_x_m, d->hinge_z_m, d->body_cda_m2, d->ground_z_m, d->crash_speed_m_s,
            d->pitch_limit_rad, d->stall_speed_m_s, d->speed_limit_m_s, d->stall_alpha_rad,
            d->steady_cycles, d->steady_tol_m_s, d->added_mass_coupling,
            m->drive.theta_a_mode == LF_THETA_A_HOLD, d->t_end_s, t->enabled, t->area_m2,
            t->aspect_ratio, t->cla_per_rad, t->arm_m, t->height_m, t->incidence_rad, t->cd0,
            t->cd90, t->downwash_factor, t->max_downwash_rad);
}

static void numpy_compare(const opts *o, FILE *js)
{
    const char *py = o->python;
    if (!py) {
        py = has_numpy("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    }
    if (!has_numpy(py)) {
        printf("\n4. NumPy: %s cannot import numpy; skipped\n", py);
        return;
    }
    const double(*cases)[3] = k_np_cases;
    int nc = o->np_cases < 4 ? o->np_cases : 4;
    char tend[64];
    snprintf(tend, sizeof tend, "flight.t_end_s=%.17g", o->np_time);
    char pj[4200], oj[4200];
    snprintf(pj, sizeof pj, "%s/flight_numpy_in.json", o->out);
    snprintf(oj, sizeof oj, "%s/flight_numpy_out.csv", o->out);
    FILE *f = fopen(pj, "w");
    lf_model *m = malloc(sizeof *m);
    const char *extra0[] = {tend, NULL};
    if (!f || base_model(m, extra0) != 0) {
        fprintf(stderr, "bench_sweep: cannot write %s\n", pj);
        free(m);
        return;
    }
    fprintf(f, "{\"params\": ");
    write_params(f, m);
    fprintf(f, ",\n \"steps_per_cycle\": %d, \"cases\": [", o->np_spc);
    for (int i = 0; i < nc; i++) {
        fprintf(f, "%s{\"f\": %.17g, \"U\": %.17g, \"theta_a\": %.17g}", i ? ", " : "", cases[i][0],
                cases[i][1], cases[i][2] * 3.14159265358979323846 / 180);
    }
    fprintf(f, "]}\n");
    fclose(f);
    free(m);
    printf("\n4. the same flights in NumPy (bench/flight_numpy.py, RK4, %d steps per flap "
           "cycle), %.3g s each; load average %.2f\n",
           o->np_spc, o->np_time, loadavg());
    char cmd[10000];
    snprintf(cmd, sizeof cmd, "%s '%s/bench/flight_numpy.py' '%s' '%s'", py, LF_SOURCE_DIR, pj, oj);
    if (system(cmd) != 0) {
        printf("   flight_numpy.py failed: %s\n", cmd);
        return;
    }
    FILE *in = fopen(oj, "r");
    char line[4096];
    if (!in || !fgets(line, sizeof line, in)) {
        printf("   no output from flight_numpy.py\n");
        if (in) {
            fclose(in);
        }
        return;
    }
    double sum_np = 0, sum_c = 0, worst = 0, worst_np = 0, worst_c = 0;
    fprintf(js, "  \"numpy\": {\"steps_per_cycle\": %d, \"t_end_s\": %g, \"cases\": [", o->np_spc,
            o->np_time);
    for (int i = 0; i < nc && fgets(line, sizeof line, in); i++) {
        double v[9], te = 0, wall = 0, npcpu = 0;
        char outcome[64] = "";
        long steps = 0;
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%63[^,],%lf,%ld,%lf,%lf", &v[0],
                   &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], outcome, &te, &steps,
                   &wall, &npcpu) != 14) {
            printf("   unreadable line: %s", line);
            break;
        }
        lf_pipeline_result r;
        double c = np_case(i, tend, NULL, &r);
        /* a reference for both: the same flight at rtol 1e-11 */
        static const char *const ref_sets[] = {"flight.rtol=1e-11", "flight.atol=1e-13",
                                               "flight.separation_atol=1e-11",
                                               "flight.nonlin_conv_coef=0.1", NULL};
        lf_pipeline_result rref;
        np_case(i, tend, ref_sets, &rref);
        /* largest difference of x, z, u, w, pitch, q, each scaled by max(|value|, 1) */
        double d = 0, dn = 0, dc = 0;
        for (int k = 0; k < 6; k++) {
            const double s = fmax(fabs(rref.flight.final[k]), 1.0);
            d = fmax(d, fabs(v[3 + k] - r.flight.final[k]) / fmax(fabs(r.flight.final[k]), 1.0));
            dn = fmax(dn, fabs(v[3 + k] - rref.flight.final[k]) / s);
            dc = fmax(dc, fabs(r.flight.final[k] - rref.flight.final[k]) / s);
        }
        worst = fmax(worst, d);
        worst_np = fmax(worst_np, dn);
        worst_c = fmax(worst_c, dc);
        sum_np += npcpu;
        sum_c += c;
        printf("   f %4.1f Hz, U %4.1f m/s, theta_a %4.1f deg: NumPy %.2f s CPU (%ld steps), C "
               "%.4f s CPU (%ld steps): ratio %.0f; outcome %s / %s; final state differs by "
               "%.2e; error against rtol 1e-11: NumPy %.2e, C %.2e\n",
               cases[i][0], cases[i][1], cases[i][2], npcpu, steps, c, r.flight.nsteps, npcpu / c,
               outcome, lf_flight_outcome_name(r.flight.outcome), d, dn, dc);
        fprintf(js,
                "%s{\"f_hz\": %g, \"U_m_s\": %g, \"theta_a_deg\": %g, \"numpy_cpu_s\": %.6g, "
                "\"numpy_wall_s\": %.6g, \"c_cpu_s\": %.6g, \"ratio\": %.6g, "
                "\"max_rel_diff\": %.3g, \"numpy_error\": %.3g, \"c_error\": %.3g}",
                i ? ", " : "", cases[i][0], cases[i][1], cases[i][2], npcpu, wall, c, npcpu / c, d,
                dn, dc);
    }
    fclose(in);
    printf("   overall: NumPy %.2f s CPU, C %.4f s CPU: C is %.0f times faster per core (target "
           ">= 100); "
           "largest final-state difference %.2e; largest error against rtol 1e-11: NumPy %.2e, "
           "C %.2e (C %s)\n",
           sum_np, sum_c, sum_np / sum_c, worst, worst_np, worst_c,
           worst_c <= worst_np ? "as accurate or more"
                               : "LESS accurate: the ratio is not at equal "
                                 "accuracy");
    fprintf(js,
            "], \"ratio\": %.6g, \"max_rel_diff\": %.3g, \"numpy_error\": %.3g, "
            "\"c_error\": %.3g},\n",
            sum_np / sum_c, worst, worst_np, worst_c);
}

/* ---- 6. steps of the four flights ------------------------------------------------- */

static void steps_section(const opts *o, FILE *js)
{
    printf("\n6. the four flights of section 4 in C, %g s each: steps and CPU; load average "
           "%.2f\n",
           o->steps_time, loadavg());
    char tend[64];
    snprintf(tend, sizeof tend, "flight.t_end_s=%.17g", o->steps_time);
    long steps = 0, rhs = 0;
    double cpu = 0;
    fprintf(js, "  \"steps\": {\"t_end_s\": %g, \"cases\": [", o->steps_time);
    for (int i = 0; i < 4; i++) {
        lf_pipeline_result r;
        double c = np_case(i, tend, NULL, &r);
        if (c < 0) {
            fprintf(js, "%s{\"f_hz\": %g, \"failed\": true}", i ? ", " : "", k_np_cases[i][0]);
            continue;
        }
        steps += r.flight.nsteps;
        rhs += r.flight.nrhs;
        cpu += c;
        printf("   f %4.1f Hz, U %4.1f m/s, theta_a %4.1f deg: %7ld steps, %7ld right-hand sides, "
               "%.4f s CPU; climb rate over the last cycle %.6f m/s\n",
               k_np_cases[i][0], k_np_cases[i][1], k_np_cases[i][2], r.flight.nsteps, r.flight.nrhs,
               c, r.flight.last_climb_m_s);
        fprintf(js,
                "%s{\"f_hz\": %g, \"U_m_s\": %g, \"theta_a_deg\": %g, \"steps\": %ld, "
                "\"rhs\": %ld, \"cpu_s\": %.6g, \"last_climb_m_s\": %.9g}",
                i ? ", " : "", k_np_cases[i][0], k_np_cases[i][1], k_np_cases[i][2],
                r.flight.nsteps, r.flight.nrhs, c, r.flight.last_climb_m_s);
    }
    printf("   all four: %ld steps, %ld right-hand sides, %.4f s CPU\n", steps, rhs, cpu);
    fprintf(js, "], \"steps\": %ld, \"rhs\": %ld, \"cpu_s\": %.6g},\n", steps, rhs, cpu);
}

int main(int argc, char **argv)
{
    opts o = {96, 2024, NULL, NULL, "bench-sweep-out",      4, 256,
              1,  1,    2.0,  10.0, "paper,cli,cost,numpy", 3, 0};
    int ncompare = 0;
    const char *user_sets[MAX_SETS];
    int nuser = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--subset") == 0 && v) {
            o.subset = atol(argv[++i]);
        } else if (strcmp(a, "--seed") == 0 && v) {
            o.seed = strtoull(argv[++i], NULL, 10);
        } else if (strcmp(a, "--cli") == 0 && v) {
            o.cli = argv[++i];
        } else if (strcmp(a, "--python") == 0 && v) {
            o.python = argv[++i];
        } else if (strcmp(a, "--out") == 0 && v) {
            o.out = argv[++i];
        } else if (strcmp(a, "--np-cases") == 0 && v) {
            o.np_cases = atoi(argv[++i]);
        } else if (strcmp(a, "--np-time") == 0 && v) {
            o.np_time = atof(argv[++i]);
        } else if (strcmp(a, "--np-spc") == 0 && v) {
            o.np_spc = atoi(argv[++i]);
        } else if (strcmp(a, "--set") == 0 && v && nuser < MAX_SETS) {
            user_sets[nuser++] = argv[++i];
        } else if (strcmp(a, "--repeat") == 0 && v) {
            o.repeat = atoi(argv[++i]);
        } else if (strcmp(a, "--sections") == 0 && v) {
            o.sections = argv[++i];
        } else if (strcmp(a, "--no-mpi") == 0) {
            o.mpi = 0;
        } else if (strcmp(a, "--no-numpy") == 0) {
            o.numpy = 0;
        } else if (strcmp(a, "--compare-defaults") == 0) {
            o.compare_defaults = 1;
        } else if (strcmp(a, "--compare-set") == 0 && v && ncompare < MAX_SETS) {
            g_compare[ncompare++] = argv[++i];
        } else if (strcmp(a, "--steps-time") == 0 && v) {
            o.steps_time = atof(argv[++i]);
        } else {
            fprintf(stderr,
                    "usage: bench_sweep [--subset N] [--seed S] [--cli PATH] [--python "
                    "PY] [--out DIR] [--np-cases K] [--np-time T] [--np-spc N] "
                    "[--no-mpi] [--no-numpy] [--sections paper,cli,cost,numpy,steps] "
                    "[--repeat R] [--compare-defaults] [--compare-set SECTION.KEY=VALUE]... "
                    "[--steps-time T] [--set SECTION.KEY=VALUE]...\n");
            return 2;
        }
    }
    if (!(o.steps_time > 0 && o.steps_time <= 1000)) {
        fprintf(stderr, "bench_sweep: --steps-time must be in (0, 1000] s\n");
        return 2;
    }
    if (o.subset < 2 || o.subset > FULL_F * FULL_U * FULL_TH) {
        fprintf(stderr, "bench_sweep: --subset must be 2..%d\n", FULL_F * FULL_U * FULL_TH);
        return 2;
    }
    /* the CLI beside this program's build directory (build/bench/bench_sweep -> build/leapflap) */
    char cli[4096];
    if (!o.cli) {
        const char *slash = strrchr(argv[0], '/');
        snprintf(cli, sizeof cli, "%.*s/../leapflap", slash ? (int)(slash - argv[0]) : 1,
                 slash ? argv[0] : ".");
        o.cli = cli;
    }
    mkdir(o.out, 0777);
    char jp[4200];
    snprintf(jp, sizeof jp, "%s/bench_sweep.json", o.out);
    FILE *js = fopen(jp, "w");
    if (!js) {
        perror(jp);
        return 1;
    }
    const char *vmath = lfi_num_vmath_vectorised() ? "libmvec (AVX2)" : "libm";
    printf("bench_sweep: leapflap %s, %d processors, OpenMP max threads %d, strip kernel's "
           "elementary functions: %s\n",
           lf_version(), omp_get_num_procs(), omp_get_max_threads(), vmath);
    fprintf(js, "{\n  \"version\": \"%s\", \"processors\": %d, \"vector_math\": \"%s\",\n",
            lf_version(), omp_get_num_procs(), vmath);
    for (int i = 0; k_sets[i]; i++) {
        add_set(k_sets[i]);
    }
    if (vehicle_mass() != 0) {
        return 1;
    }
    add_set(g_mass_set);
    add_set(g_inertia_set);
    g_nbase = g_nsets;
    for (int i = 0; i < nuser; i++) {
        add_set(user_sets[i]);
    }
    printf("settings:");
    for (int i = 0; g_sets[i]; i++) {
        printf(" %s", g_sets[i]);
    }
    printf("\n");
    rates r;
    memset(&r, 0, sizeof r);
    if (want(&o, "paper") && paper_subset(&o, &r, js) != 0) {
        return 1;
    }
    if (want(&o, "cli")) {
        r.grid_eff = cli_scaling(&o, js);
    }
    if (want(&o, "cost")) {
        cost_curves(js);
    }
    if (o.numpy && want(&o, "numpy")) {
        numpy_compare(&o, js);
    }
    if (want(&o, "steps")) {
        steps_section(&o, js);
    }
    if (want(&o, "paper")) {
        summary(&r, js);
    }
    fprintf(js, "  \"load_average_end\": %.3g\n}\n", loadavg());
    fclose(js);
    printf("\nresults: %s\n", jp);
    return 0;
}

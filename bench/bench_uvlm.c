/* SPDX-License-Identifier: MIT */
/* Benchmark of the vortex-lattice wing (src/aero/uvlm.c).
 *
 * 1. Against bench/uvlm_numpy.py, a plain NumPy implementation of the same equations, on the
 *    paper's wing (elliptical AR 4.8, span 0.241 m, 15 Hz, 20 deg, theta_a 4.5 deg, 10 m/s):
 *    N_c x N_s panels per wing, a prescribed wake growing one row per step: the force, moment
 *    and power histories must agree to 1e-9 relative (to the largest magnitude of each), and
 *    the speed ratio (steps per second, same steps) is printed.
 * 2. Steps per second of the C solver against panel count and wake length: the wake is
 *    filled to R rows (max_wake_rows = R), then K further steps are timed.
 * 3. With --scherer: Scherer's 14 thrust markers scored as spec section 6 (MAE of
 *    C_T,inv - C_d0), the settings of the spec's section 8.6.
 *
 *   bench_uvlm [--steps N] [--panels NCxNS] [--threads T] [--quick] [--scherer]
 *              [--python PYTHON]
 *
 * Exit status 0 when C and NumPy agree, 1 otherwise. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, mkstemp, fdopen */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "aero/uvlm_internal.h"

#define PI_ 3.14159265358979323846
#define TOL 1e-9

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int has_numpy(const char *py)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s -c 'import numpy' >/dev/null 2>&1", py);
    return system(cmd) == 0;
}

/* the paper's wing: elliptical, rigid, flapping about the leading-edge line */
typedef struct pwing {
    double s, cr, G, b0, f, cth, sth;
} pwing;

static void pwing_surface(void *ctx, double t, double xi, double eta, double p[3], double v[3])
{
    const pwing *w = ctx;
    const double om = 2 * PI_ * w->f;
    const double b = w->b0 + w->G * cos(om * t), bd = -w->G * om * sin(om * t);
    const double y = eta * w->s, c = w->cr * sqrt(fmax(0.0, 1 - eta * eta));
    const double xf = xi * c, y1 = y * cos(b), z1 = y * sin(b);
    const double y1d = -y * sin(b) * bd, z1d = y * cos(b) * bd;
    p[0] = xf * w->cth + z1 * w->sth;
    p[1] = y1;
    p[2] = -xf * w->sth + z1 * w->cth;
    v[0] = z1d * w->sth;
    v[1] = y1d;
    v[2] = z1d * w->cth;
}

static pwing paper_wing(void)
{
    const double span = 0.241, area = 0.0121;
    pwing w = {span / 2, 4 * area / (PI_ * span), 20 * PI_ / 180,      0,
               15,       cos(4.5 * PI_ / 180),    sin(4.5 * PI_ / 180)};
    return w;
}

static lfi_aero_uvlm_opts paper_opts(int nc, int ns, int threads)
{
    lfi_aero_uvlm_opts o;
    memset(&o, 0, sizeof o);
    o.nc = nc;
    o.ns = ns;
    o.cosine = 1;
    o.fw = 0.25;
    o.rho = 1.25;
    o.bound_core_m = 1e-6 * 0.0502;
    o.wake_core_m = 0.03 * 0.0502;
    o.threads = threads;
    return o;
}

/* nsteps steps at spc steps per cycle; rec (8 per step: t, F, M, P) may be NULL; returns the
 * seconds of steps [t0, nsteps) */
static double run_c(const lfi_aero_uvlm_opts *o, int nsteps, int spc, int t0, double *rec)
{
    pwing w = paper_wing();
    lfi_aero_uvlm *u = NULL;
    lf_error e;
    if (lfi_aero_uvlm_create(o, nsteps, &u, &e) != LF_OK) {
        fprintf(stderr, "bench_uvlm: %s\n", e.msg);
        return -1;
    }
    const double dt = 1.0 / (w.f * spc), vinf[3] = {10, 0, 0};
    double ts = 0;
    for (int j = 0; j < nsteps; j++) {
        lfi_aero_uvlm_loads ld;
        if (j == t0) {
            ts = now_s();
        }
        if (lfi_aero_uvlm_step(u, pwing_surface, &w, j * dt, dt, vinf, &ld, NULL, NULL, &e) !=
            LF_OK) {
            fprintf(stderr, "bench_uvlm: %s\n", e.msg);
            lfi_aero_uvlm_free(u);
            return -1;
        }
        if (rec) {
            double *r = rec + 8 * (size_t)j;
            r[0] = j * dt;
            memcpy(r + 1, ld.F, sizeof ld.F);
            memcpy(r + 4, ld.M, sizeof ld.M);
            r[7] = ld.P;
        }
    }
    const double el = now_s() - ts;
    lfi_aero_uvlm_free(u);
    return el;
}

static int compare_numpy(const char *py, int nc, int ns, int steps, int spc)
{
    lfi_aero_uvlm_opts o = paper_opts(nc, ns, 1);
    double *rc = malloc(sizeof(double) * 8 * (size_t)steps);
    double *rp = malloc(sizeof(double) * 8 * (size_t)steps);
    if (!rc || !rp) {
        return 1;
    }
    const double tc = run_c(&o, steps, spc, 0, rc);
    if (tc < 0) {
        return 1;
    }
    const pwing w = paper_wing();
    char pj[] = "/tmp/bench_uvlm_XXXXXX";
    int fd = mkstemp(pj);
    if (fd < 0) {
        perror("bench_uvlm: mkstemp");
        return 1;
    }
    FILE *f = fdopen(fd, "w");
    fprintf(f,
            "{\"U\": 10, \"f\": %.17g, \"rho\": %.17g, \"span\": 0.241, \"area\": 0.0121, "
            "\"amplitude\": %.17g, \"beta0\": 0, \"theta_a\": %.17g, \"nc\": %d, \"ns\": %d, "
            "\"fw\": %.17g, \"bound_core\": %.17g, \"wake_core\": %.17g, \"steps\": %d, "
            "\"steps_per_cycle\": %d}\n",
            w.f, o.rho, w.G, 4.5 * PI_ / 180, nc, ns, o.fw, o.bound_core_m, o.wake_core_m, steps,
            spc);
    fclose(f);
    char po[sizeof pj + 8];
    snprintf(po, sizeof po, "%s.csv", pj);
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s/bench/uvlm_numpy.py %s %s", py, LF_SOURCE_DIR, pj, po);
    int rcode = system(cmd);
    remove(pj);
    if (rcode != 0) {
        fprintf(stderr, "bench_uvlm: the NumPy reference failed: %s\n", cmd);
        return 1;
    }
    f = fopen(po, "r");
    double sps_py = 0;
    char line[2048];
    if (!f || fscanf(f, "# steps_per_s %lf\n", &sps_py) != 1 || !fgets(line, sizeof line, f)) {
        fprintf(stderr, "bench_uvlm: malformed NumPy output\n");
        return 1;
    }
    int rows = 0;
    while (rows < steps && fgets(line, sizeof line, f)) {
        double *r = rp + 8 * (size_t)rows;
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &r[0], &r[1], &r[2], &r[3], &r[4],
                   &r[5], &r[6], &r[7]) != 8) {
            break;
        }
        rows++;
    }
    fclose(f);
    remove(po);
    if (rows != steps) {
        fprintf(stderr, "bench_uvlm: NumPy gave %d of %d steps\n", rows, steps);
        return 1;
    }
    static const char *const qn[8] = {"t", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "P"};
    int agree = 1;
    const double sps_c = steps / tc;
    printf("bench_uvlm: paper wing (elliptical AR 4.8, 15 Hz, 20 deg, 10 m/s), %d x %d panels "
           "per wing, %d steps (%d per cycle), prescribed wake growing to %d rows\n",
           nc, ns, steps, spc, steps);
    printf("  C %.4g steps/s (1 thread), NumPy %.4g steps/s, ratio %.1f\n", sps_c, sps_py,
           sps_c / sps_py);
    for (int k = 1; k < 8; k++) {
        double mx = 0, dmax = 0;
        for (int j = 0; j < steps; j++) {
            mx = fmax(mx, fabs(rc[8 * j + k]));
            dmax = fmax(dmax, fabs(rc[8 * j + k] - rp[8 * j + k]));
        }
        const double rel = mx > 0 ? dmax / mx : dmax;
        const int ok = k == 2 || k == 4 || k == 6 ? dmax <= 1e-12 + TOL * mx : rel <= TOL;
        printf("    %-2s max |C - NumPy| / max |C| = %.3g (max |C| %.4g)%s\n", qn[k], rel, mx,
               ok ? "" : "  DISAGREE");
        agree = agree && ok;
    }
    free(rc);
    free(rp);
    return agree ? 0 : 1;
}

static void steps_table(int quick, int threads)
{
    static const int pan[3][2] = {{4, 8}, {6, 12}, {8, 16}};
    static const int rows[3] = {25, 100, 400};
    const int nr = quick ? 2 : 3, np = quick ? 2 : 3, K = quick ? 3 : 10;
    printf("steps per second (C, %d thread%s; paper wing, prescribed wake of R rows, the "
           "mirror half included in every sum):\n",
           threads, threads > 1 ? "s" : "");
    printf("  %-16s", "panels/wing");
    for (int r = 0; r < nr; r++) {
        printf(" | R = %-6d", rows[r]);
    }
    printf("\n");
    for (int p = 0; p < np; p++) {
        printf("  %2d x %-2d = %-5d", pan[p][0], pan[p][1], pan[p][0] * pan[p][1]);
        for (int r = 0; r < nr; r++) {
            lfi_aero_uvlm_opts o = paper_opts(pan[p][0], pan[p][1], threads);
            o.max_rows = rows[r];
            const double el = run_c(&o, rows[r] + K, 80, rows[r], NULL);
            printf(" | %-10.4g", el > 0 ? K / el : 0);
            fflush(stdout);
        }
        printf("\n");
    }
}

static int scherer(int threads)
{
    static const double tm[14] = {15, 15, 15, 15, 15, 15, 15, 15, 15, 25, 25, 25, 25, 25};
    static const double ps[14] = {15, 15, 30, 45, 60, 75, 75, 90, 105, 45, 60, 75, 90, 105};
    double meas[14], ci[14], tmr[14], psr[14];
    FILE *f = fopen(LF_SOURCE_DIR "/tests/data/scherer1968_ct.csv", "r");
    char line[512];
    int n = 0;
    while (f && fgets(line, sizeof line, f) && n < 14) {
        double a, b, c;
        if (line[0] != '#' && sscanf(line, "%lf,%lf,%lf", &a, &b, &c) == 3) {
            if (a != tm[n] || b != ps[n]) {
                break;
            }
            meas[n++] = c;
        }
    }
    if (f) {
        fclose(f);
    }
    if (n != 14) {
        fprintf(stderr, "bench_uvlm: tests/data/scherer1968_ct.csv: %d of 14 markers\n", n);
        return 1;
    }
    for (int i = 0; i < 14; i++) {
        tmr[i] = tm[i] * PI_ / 180;
        psr[i] = ps[i] * PI_ / 180;
    }
    lfi_aero_uvlm_opts o;
    memset(&o, 0, sizeof o);
    o.nc = 8;
    o.ns = 12;
    o.cosine = 1;
    o.fw = 0.25;
    o.rho = 1000;
    o.bound_core_m = o.wake_core_m = 1e-6 * 0.1016;
    o.threads = threads;
    lf_error e;
    const double t0 = now_s();
    if (lfi_aero_uvlm_scherer_ct(&o, 4, 48, 14, tmr, psr, ci, &e) != LF_OK) {
        fprintf(stderr, "bench_uvlm: %s\n", e.msg);
        return 1;
    }
    printf("Scherer (1968), attached UVLM (N_c 8, N_s 12 per wing, cosine, 48 steps/cycle, 4 "
           "cycles, %.1f s):\n",
           now_s() - t0);
    for (int i = 0; i < 14; i++) {
        printf("  theta_max %2.0f psi %3.0f: measured %.3f  C_T,inv - 0.057 = %.3f\n", tm[i], ps[i],
               meas[i], ci[i] - 0.057);
    }
    printf("  MAE %.4f (C_d0 0.057), %.4f (C_d0 0.027), %.4f (no C_d0)\n",
           lfi_aero_uvlm_scherer_mae(14, ci, meas, 0.057),
           lfi_aero_uvlm_scherer_mae(14, ci, meas, 0.027),
           lfi_aero_uvlm_scherer_mae(14, ci, meas, 0));
    return 0;
}

int main(int argc, char **argv)
{
    int steps = 120, nc = 4, ns = 8, quick = 0, threads = 1, sch = 0;
    const char *py = getenv("LF_PYTHON");
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--steps") && i + 1 < argc) {
            steps = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--panels") && i + 1 < argc) {
            if (sscanf(argv[++i], "%dx%d", &nc, &ns) != 2) {
                nc = 0;
            }
        } else if (!strcmp(argv[i], "--threads") && i + 1 < argc) {
            threads = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--quick")) {
            quick = 1;
        } else if (!strcmp(argv[i], "--scherer")) {
            sch = 1;
        } else if (!strcmp(argv[i], "--python") && i + 1 < argc) {
            py = argv[++i];
        } else {
            fprintf(stderr, "usage: bench_uvlm [--steps N] [--panels NCxNS] [--threads T] "
                            "[--quick] [--scherer] [--python PYTHON]\n");
            return 2;
        }
    }
    if (steps < 2 || nc < 1 || ns < 1 || nc > 64 || ns > 200 || threads < 1 || threads > 256) {
        fprintf(stderr, "bench_uvlm: --steps >= 2, --panels NCxNS with 1 <= NC <= 64, 1 <= NS "
                        "<= 200, --threads in [1, 256]\n");
        return 2;
    }
    if (quick) {
        steps = steps > 20 ? 20 : steps;
    }
    if (!py) {
        py = has_numpy("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    }
    if (!has_numpy(py)) {
        fprintf(stderr,
                "bench_uvlm: %s cannot import numpy (install python3-numpy or set "
                "LF_PYTHON)\n",
                py);
        return 1;
    }
    int rc = compare_numpy(py, nc, ns, steps, 80);
    steps_table(quick, threads);
    if (sch) {
        rc |= scherer(threads);
    }
    return rc;
}

/* SPDX-License-Identifier: MIT */
/* Benchmark of the wing: strip evaluations per second of lf_wing_eval for the
 * paper's MST case (elliptical AR 4.8, 12 strips per wing, 15 Hz, 10 m/s), in
 * DeLaurier's model (dynamic_stall = off) and in the extension (on, with the
 * quasi-static separation curve tau1 = tau2 = 0). In the same run it calls
 * bench/aero_numpy.py, a plain NumPy implementation of the same equations,
 * reports the speed ratio and checks that the lift, thrust and power
 * histories of the two agree to 1e-9 relative (to the largest magnitude of
 * each history).
 *
 *   bench_aero [--samples N] [--repeat R] [--python PYTHON]
 *
 * PYTHON defaults to $LF_PYTHON, else the first of /usr/bin/python3 and
 * python3 that imports numpy. Exit status 0 when the two agree, 1 otherwise. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, mkstemp, fdopen */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "leapflap/aero.h"
#include "numeric/vmath.h"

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
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s -c 'import numpy' >/dev/null 2>&1", py);
    return system(cmd) == 0;
}

/* L, T, P at M samples of one period; returns strip evaluations per second (best of R). */
static double run_c(const lf_wing *w, int M, int R, double *out)
{
    const lf_wing_def *d = lf_wing_get_def(w);
    double best = 1e300;
    volatile double sink = 0;
    for (int r = 0; r < R; r++) {
        double t0 = now_s();
        for (int j = 0; j < M; j++) {
            lf_aero_input in = {0};
            lf_aero_loads ld;
            in.t_s = j / (M * d->frequency_hz);
            in.u_air_m_s = 10;
            lf_wing_flap(w, in.t_s, 0, &in.beta_rad, &in.betadot_rad_s, &in.betaddot_rad_s2);
            lf_wing_eval(w, &in, NULL, NULL, &ld, NULL, NULL);
            out[3 * j] = ld.lift_N;
            out[3 * j + 1] = ld.thrust_N;
            out[3 * j + 2] = ld.power_W;
            sink += ld.lift_N;
        }
        double dt = now_s() - t0;
        best = dt < best ? dt : best;
    }
    (void)sink;
    return (double)M * lf_wing_strips(w) / best;
}

int main(int argc, char **argv)
{
    int M = 2000, R = 20;
    const char *py = getenv("LF_PYTHON");
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
            M = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
            R = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--python") == 0 && i + 1 < argc) {
            py = argv[++i];
        } else {
            fprintf(stderr, "usage: bench_aero [--samples N] [--repeat R] [--python PYTHON]\n");
            return 2;
        }
    }
    if (M < 16 || R < 1) {
        fprintf(stderr, "bench_aero: --samples must be >= 16 and --repeat >= 1\n");
        return 2;
    }
    if (!py) {
        py = has_numpy("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    }
    if (!has_numpy(py)) {
        fprintf(stderr,
                "bench_aero: %s cannot import numpy (install python3-numpy or set "
                "LF_PYTHON)\n",
                py);
        return 1;
    }
    lf_wing_def wd;
    lf_air_def air;
    lf_mst_def mst;
    lf_wing_default(&wd);
    lf_air_default(&air);
    lf_mst_default(&mst);
    air.density_kg_m3 = 1.25;
    mst.tau1 = 0;
    mst.tau2 = 0;
    double *c_res[2];
    double rate_c[2];
    for (int ext = 0; ext < 2; ext++) {
        mst.dynamic_stall = ext;
        lf_wing *w = NULL;
        lf_error e;
        if (lf_wing_create(&wd, &air, &mst, &w, &e) != LF_OK) {
            fprintf(stderr, "bench_aero: %s\n", e.msg);
            return 1;
        }
        c_res[ext] = malloc(sizeof(double) * 3 * M);
        rate_c[ext] = run_c(w, M, R, c_res[ext]);
        lf_wing_free(w);
    }
    /* the NumPy reference, on the same inputs */
    char pj[] = "/tmp/bench_aero_XXXXXX";
    int fd = mkstemp(pj);
    if (fd < 0) {
        perror("bench_aero: mkstemp");
        return 1;
    }
    FILE *f = fdopen(fd, "w");
    fprintf(f,
            "{\"U\": 10, \"f\": %.17g, \"rho\": %.17g, \"nu\": %.17g, \"span\": %.17g, "
            "\"area\": %.17g, \"strips\": %d, \"amplitude\": %.17g, \"beta0\": %.17g, "
            "\"theta_a\": %.17g, \"mean_pitch\": %.17g, \"alpha0\": %.17g, \"eta_s\": %.17g, "
            "\"stall_max\": %.17g, \"stall_min\": %.17g, \"stall_width\": %.17g, "
            "\"cd_cf\": %.17g, \"cmac\": %.17g, \"c1_num\": %.17g, \"c1_den\": %.17g, "
            "\"c2_const\": %.17g, \"c2_coef\": %.17g, \"cdf_coef\": %.17g, \"cdf_exp\": %.17g, "
            "\"re_min\": %.17g, \"sep_am\": %.17g, \"cd90_drop\": %.17g, \"cd90_scale\": %.17g, "
            "\"deep_a\": %.17g, \"deep_b\": %.17g, \"samples\": %d, \"py_repeat\": %d}\n",
            wd.frequency_hz, air.density_kg_m3, air.kinematic_viscosity_m2_s, wd.span_m, wd.area_m2,
            wd.strips, wd.amplitude_rad, wd.mean_dihedral_rad, wd.theta_a_rad, wd.mean_pitch_rad,
            mst.alpha0_rad, mst.eta_s, mst.stall_max_rad, mst.stall_min_rad, mst.stall_width_rad,
            mst.cd_cf, mst.cmac, mst.jones_c1_num, mst.jones_c1_den, mst.jones_c2_const,
            mst.jones_c2_coef, mst.cdf_coef, mst.cdf_exp, mst.re_min, mst.sep_apparent_factor,
            mst.cd90_ar_drop, mst.cd90_ar_scale, mst.deep_stall_a, mst.deep_stall_b, M,
            R > 3 ? 3 : R);
    fclose(f);
    char po[sizeof pj + 8];
    snprintf(po, sizeof po, "%s.csv", pj);
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s/bench/aero_numpy.py %s %s", py, LF_SOURCE_DIR, pj, po);
    int rc = system(cmd);
    remove(pj);
    if (rc != 0) {
        fprintf(stderr, "bench_aero: the NumPy reference failed: %s\n", cmd);
        return 1;
    }
    f = fopen(po, "r");
    if (!f) {
        fprintf(stderr, "bench_aero: no output from the NumPy reference\n");
        return 1;
    }
    double rate_py[2] = {0, 0};
    if (fscanf(f, "# strip_evals_per_s %lf %lf\n", &rate_py[0], &rate_py[1]) != 2) {
        fprintf(stderr, "bench_aero: malformed NumPy output\n");
        return 1;
    }
    char line[1024];
    if (!fgets(line, sizeof line, f)) { /* header */
        return 1;
    }
    double *py_res[2] = {malloc(sizeof(double) * 3 * M), malloc(sizeof(double) * 3 * M)};
    int rows = 0;
    while (rows < M && fgets(line, sizeof line, f)) {
        double t, v[6];
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &t, &v[0], &v[1], &v[2], &v[3], &v[4],
                   &v[5]) != 7) {
            break;
        }
        for (int k = 0; k < 3; k++) {
            py_res[0][3 * rows + k] = v[k];
            py_res[1][3 * rows + k] = v[3 + k];
        }
        rows++;
    }
    fclose(f);
    remove(po);
    if (rows != M) {
        fprintf(stderr, "bench_aero: NumPy gave %d of %d samples\n", rows, M);
        return 1;
    }
    static const char *const qn[3] = {"lift", "thrust", "power"};
    int agree = 1;
    printf("bench_aero: paper MST case (elliptical AR 4.8, 12 strips/wing, 15 Hz, 10 m/s), %d "
           "samples of one period, best of %d; elementary functions: %s\n",
           M, R, lfi_num_vmath_vectorised() ? "libmvec (AVX2)" : "libm");
    for (int ext = 0; ext < 2; ext++) {
        printf("  dynamic_stall %-3s  C %.4g strip evals/s, NumPy %.4g strip evals/s, ratio %.1f\n",
               ext ? "on" : "off", rate_c[ext], rate_py[ext], rate_c[ext] / rate_py[ext]);
        for (int k = 0; k < 3; k++) {
            double scale = 0, diff = 0;
            for (int j = 0; j < M; j++) {
                scale = fmax(scale, fabs(py_res[ext][3 * j + k]));
                diff = fmax(diff, fabs(c_res[ext][3 * j + k] - py_res[ext][3 * j + k]));
            }
            double rel = scale > 0 ? diff / scale : diff;
            printf("    %-6s max |C - NumPy| / max|NumPy| = %.2e (max |%s| %.4g)\n", qn[k], rel,
                   qn[k], scale);
            if (!(rel <= TOL)) {
                agree = 0;
            }
        }
        free(c_res[ext]);
        free(py_res[ext]);
    }
    printf("bench_aero: C and NumPy %s to %.0e relative\n", agree ? "agree" : "DISAGREE", TOL);
    return agree ? 0 : 1;
}

/* SPDX-License-Identifier: MIT */
/* The optimiser (src/optim, NLopt 2.7) on analytic problems with known optima:
 * NLopt's tutorial problem (docs: optimum (1/3, 8/27), f = sqrt(8/27)), a
 * constrained quadratic with a known KKT point (inequality and equality),
 * Rosenbrock, the six-hump camel (two global minima f = -1.0316284535), the
 * failure policy of spec trim-control-optim.md 4.4 (a region where the
 * evaluation fails), a forced stop, an infeasible problem, reproducibility
 * across thread counts and the input checks. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "leapflap/optim.h"
#include "lf_test.h"

/* ---- the problems ---------------------------------------------------------------- */

typedef struct prob {
    int kind;
    long fail_after; /* kind FORCED: evaluations from this index on fail */
} prob;

enum { TUTORIAL, QUAD_LE, QUAD_EQ, ROSEN, CAMEL, ROSEN_FAIL, FORCED, INFEASIBLE, NAN_OBJ };

static lf_status eval(const double *x, int n, lf_opt_eval_ctx *ctx, void *user, double *f,
                      double *c, int nc, lf_error *err)
{
    (void)n;
    (void)nc;
    const prob *p = user;
    switch (p->kind) {
    case TUTORIAL: /* NLopt tutorial: min sqrt(x2), x2 >= (a x1 + b)^3 for (a, b) = (2, 0), (-1, 1)
                    */
        *f = sqrt(x[1]);
        c[0] = pow(2.0 * x[0], 3) - x[1];
        c[1] = pow(-x[0] + 1.0, 3) - x[1];
        return LF_OK;
    case QUAD_LE: /* min (x1-2)^2 + (x2-1)^2, x1 + x2 <= 2: KKT (1.5, 0.5), lambda 1, f 0.5 */
    case QUAD_EQ: /* ... with x1 + 2 x2 = 2: (1.6, 0.2), f 0.8 */
        *f = (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
        c[0] = p->kind == QUAD_LE ? x[0] + x[1] - 2.0 : x[0] + 2.0 * x[1] - 2.0;
        return LF_OK;
    case ROSEN_FAIL:
        if (x[0] > 1.5) {
            return lf_error_set(err, LF_EMODEL, "x1 = %g is in the failure region x1 > 1.5", x[0]);
        }
        /* fall through */
    case ROSEN:
        *f = 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1.0 - x[0]) * (1.0 - x[0]);
        return LF_OK;
    case CAMEL: {
        double a = x[0], b = x[1];
        *f = (4.0 - 2.1 * a * a + a * a * a * a / 3.0) * a * a + a * b +
             (-4.0 + 4.0 * b * b) * b * b;
        return LF_OK;
    }
    case FORCED:
        if (ctx->eval >= p->fail_after) {
            return lf_error_set(err, LF_ESOLVER, "evaluation %ld fails on purpose", ctx->eval);
        }
        *f = (x[0] - 0.3) * (x[0] - 0.3) + (x[1] + 0.2) * (x[1] + 0.2);
        return LF_OK;
    case INFEASIBLE: /* x1 >= 3 on [-1, 1]: never met; x2 <= 0.5 is met */
        *f = x[0] * x[0] + x[1] * x[1];
        c[0] = 3.0 - x[0];
        c[1] = x[1] - 0.5;
        return LF_OK;
    case NAN_OBJ: *f = x[0] > 0.0 ? NAN : x[0] * x[0]; return LF_OK;
    default: return lf_error_set(err, LF_EINVAL, "no problem %d", p->kind);
    }
}

typedef struct counter {
    long observed, failed, cached;
    char reason[LF_ERROR_MSG_SIZE];
} counter;

static void observe(const lf_opt_record *r, void *user)
{
    counter *k = user;
    k->observed++;
    if (r->status != LF_OK) {
        k->failed++;
        snprintf(k->reason, sizeof k->reason, "%s", r->msg);
    }
    k->cached += r->cached;
}

static lf_status run(int kind, lf_opt_algorithm alg, long maxeval, double xtol, const double *lo,
                     const double *hi, const double *x0, int nstarts, int nc,
                     const lf_opt_ctype *ct, int threads, lf_opt_result *r, lf_opt_start_result *ps,
                     counter *k)
{
    prob pr = {kind, 30};
    lf_opt_problem p = {2, lo, hi, nc, ct, 0.0, eval, &pr, observe, k};
    lf_opt_settings s;
    lf_opt_settings_default(&s);
    s.algorithm = alg;
    s.max_evals = maxeval;
    s.xtol = xtol;
    s.threads = threads;
    s.seed = 42;
    if (kind == FORCED) {
        s.max_failures = 10;
    }
    memset(k, 0, sizeof *k);
    lf_error err;
    lf_error_clear(&err);
    lf_status st = lf_opt_run(&p, &s, x0, nstarts, r, ps, &err);
    if (st != LF_OK) {
        fprintf(stderr, "lf_opt_run: %s\n", err.msg);
    }
    return st;
}

/* ---- tests ----------------------------------------------------------------------------- */

static void test_tutorial(void)
{
    const double lo[2] = {-10, 1e-6}, hi[2] = {10, 10}, x0[2] = {1.234, 5.678};
    const double fstar = sqrt(8.0 / 27.0); /* 0.5443310539518 */
    lf_opt_result r;
    counter k;
    /* COBYLA: the spec's tolerance 2e-4 on f (its points lie on the constraints to ~1e-4;
     * the result here is feasible by construction: the best point with c <= 0) */
    LF_CHECK(run(TUTORIAL, LF_OPT_COBYLA, 2000, 1e-7, lo, hi, x0, 1, 2, NULL, 1, &r, NULL, &k) ==
             LF_OK);
    printf("tutorial COBYLA: x = (%.10f, %.10f), f = %.10f, %ld evaluations\n", r.x[0], r.x[1], r.f,
           r.nevals);
    LF_CHECK(r.feasible);
    LF_CHECK_NEAR(r.f, fstar, 2e-4);
    LF_CHECK_NEAR(r.x[0], 1.0 / 3.0, 1e-3);
    LF_CHECK(r.c[0] <= 0 && r.c[1] <= 0);
    LF_CHECK(k.observed == r.nevals);
    /* BOBYQA inside the augmented Lagrangian */
    LF_CHECK(run(TUTORIAL, LF_OPT_BOBYQA, 5000, 1e-8, lo, hi, x0, 1, 2, NULL, 1, &r, NULL, &k) ==
             LF_OK);
    printf("tutorial AUGLAG+BOBYQA: x = (%.10f, %.10f), f = %.10f, %ld evaluations\n", r.x[0],
           r.x[1], r.f, r.nevals);
    LF_CHECK(r.feasible);
    LF_CHECK_NEAR(r.f, fstar, 2e-4);
    /* ISRES on [-2, 2] x [0, 2], 20000 evaluations (spec: 0.544331060) */
    const double glo[2] = {-2, 0}, ghi[2] = {2, 2}, g0[2] = {1.234, 1.5};
    LF_CHECK(run(TUTORIAL, LF_OPT_ISRES, 20000, 0, glo, ghi, g0, 1, 2, NULL, 1, &r, NULL, &k) ==
             LF_OK);
    printf("tutorial ISRES: x = (%.10f, %.10f), f = %.10f, %ld evaluations\n", r.x[0], r.x[1], r.f,
           r.nevals);
    LF_CHECK(r.feasible);
    LF_CHECK_NEAR(r.f, fstar, 1e-4);
}

static void test_quadratic_kkt(void)
{
    const double lo[2] = {-5, -5}, hi[2] = {5, 5}, x0[2] = {-3, 4};
    lf_opt_result r;
    counter k;
    const lf_opt_algorithm algs[3] = {LF_OPT_COBYLA, LF_OPT_BOBYQA, LF_OPT_ISRES};
    for (int a = 0; a < 3; a++) {
        long me = algs[a] == LF_OPT_ISRES ? 20000 : 3000;
        double xt = algs[a] == LF_OPT_ISRES ? 0 : 1e-9;
        LF_CHECK(run(QUAD_LE, algs[a], me, xt, lo, hi, x0, 1, 1, NULL, 1, &r, NULL, &k) == LF_OK);
        printf("quadratic x1+x2<=2 %s: x = (%.9f, %.9f), f = %.9f, %ld evaluations\n",
               lf_opt_algorithm_name(algs[a]), r.x[0], r.x[1], r.f, r.nevals);
        /* ISRES, a stochastic search with a fixed budget, to the accuracy the spec found
         * for it on the camel (4e-4 in f); the local ones to their tolerance */
        double tol = algs[a] == LF_OPT_ISRES ? 1e-2 : 1e-5;
        LF_CHECK(r.feasible);
        LF_CHECK_NEAR(r.x[0], 1.5, tol);
        LF_CHECK_NEAR(r.x[1], 0.5, tol);
        LF_CHECK_NEAR(r.f, 0.5, algs[a] == LF_OPT_ISRES ? 1e-4 : 2 * tol);
        /* KKT: grad f = -lambda grad c with lambda = 1: -2 (x - (2, 1)) = (1, 1) */
        LF_CHECK_NEAR(-2.0 * (r.x[0] - 2.0), 1.0, 4 * tol);
        LF_CHECK_NEAR(-2.0 * (r.x[1] - 1.0), 1.0, 4 * tol);
    }
    const lf_opt_ctype eq[1] = {LF_OPT_EQ};
    for (int a = 0; a < 3; a++) {
        long me = algs[a] == LF_OPT_ISRES ? 20000 : 3000;
        double xt = algs[a] == LF_OPT_ISRES ? 0 : 1e-9;
        prob pr = {QUAD_EQ, 0};
        lf_opt_problem p = {2, lo, hi, 1, eq, 1e-6, eval, &pr, NULL, NULL};
        lf_opt_settings s;
        lf_opt_settings_default(&s);
        s.algorithm = algs[a];
        s.max_evals = me;
        s.xtol = xt;
        s.threads = 1;
        lf_error err;
        LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_OK);
        printf("quadratic x1+2x2=2 %s: x = (%.9f, %.9f), f = %.9f, %ld evaluations\n",
               lf_opt_algorithm_name(algs[a]), r.x[0], r.x[1], r.f, r.nevals);
        double tol = algs[a] == LF_OPT_ISRES ? 1e-2 : 1e-4;
        LF_CHECK(r.feasible);
        LF_CHECK(fabs(r.c[0]) <= 1e-6);
        LF_CHECK_NEAR(r.x[0], 1.6, tol);
        LF_CHECK_NEAR(r.x[1], 0.2, tol);
        LF_CHECK_NEAR(r.f, 0.8, algs[a] == LF_OPT_ISRES ? 1e-4 : 2 * tol);
    }
}

static void test_rosenbrock(void)
{
    const double lo[2] = {-5, -5}, hi[2] = {5, 5}, x0[2] = {-1.2, 1};
    lf_opt_result r;
    counter k;
    LF_CHECK(run(ROSEN, LF_OPT_BOBYQA, 5000, 1e-11, lo, hi, x0, 1, 0, NULL, 1, &r, NULL, &k) ==
             LF_OK);
    printf("Rosenbrock BOBYQA: x = (%.10f, %.10f), f = %.3g, %ld evaluations\n", r.x[0], r.x[1],
           r.f, r.nevals);
    LF_CHECK(r.f <= 1e-8);
    LF_CHECK_NEAR(r.x[0], 1.0, 1e-4);
    LF_CHECK_NEAR(r.x[1], 1.0, 2e-4);
    LF_CHECK(r.nevals < 5000);
}

static void test_camel(void)
{
    const double lo[2] = {-3, -2}, hi[2] = {3, 2}, x0[2] = {2.5, 1.5};
    const double fstar = -1.0316284535;
    const lf_opt_algorithm algs[3] = {LF_OPT_CRS2, LF_OPT_MLSL, LF_OPT_ISRES};
    for (int a = 0; a < 3; a++) {
        lf_opt_result r;
        counter k;
        LF_CHECK(run(CAMEL, algs[a], 3000, 0, lo, hi, x0, 1, 0, NULL, 1, &r, NULL, &k) == LF_OK);
        printf("camel %s: x = (%.7f, %.7f), f = %.10f, %ld evaluations\n",
               lf_opt_algorithm_name(algs[a]), r.x[0], r.x[1], r.f, r.nevals);
        LF_CHECK_NEAR(r.f, fstar, algs[a] == LF_OPT_ISRES ? 1e-3 : 1e-6);
        LF_CHECK_NEAR(fabs(r.x[0]), 0.0898420, algs[a] == LF_OPT_ISRES ? 3e-2 : 1e-3);
        LF_CHECK_NEAR(fabs(r.x[1]), 0.7126564, algs[a] == LF_OPT_ISRES ? 3e-2 : 1e-3);
        LF_CHECK(r.x[0] * r.x[1] < 0); /* (+-0.0898, -+0.7127) */
    }
    /* a BOBYQA multistart from 8 points: some end in the local minima, the best in a global one */
    double starts[16];
    for (int j = 0; j < 8; j++) {
        starts[2 * j] = -2.8 + 0.75 * j;
        starts[2 * j + 1] = 1.9 - 0.5 * j;
    }
    lf_opt_result r;
    lf_opt_start_result ps[8];
    counter k;
    LF_CHECK(run(CAMEL, LF_OPT_BOBYQA, 500, 1e-9, lo, hi, starts, 8, 0, NULL, 2, &r, ps, &k) ==
             LF_OK);
    int local = 0;
    for (int j = 0; j < 8; j++) {
        local += ps[j].f > fstar + 1e-3;
        LF_CHECK(r.f <= ps[j].f);
    }
    printf("camel BOBYQA x 8 starts: best start %d f = %.10f, %d starts in a local minimum, %ld "
           "evaluations\n",
           r.best_start, r.f, local, r.nevals);
    LF_CHECK_NEAR(r.f, fstar, 1e-8);
    LF_CHECK(local > 0);
    LF_CHECK(k.observed == r.nevals);
}

/* Spec 4.4: Rosenbrock failing where x1 > 1.5, start (1.4, 0); the optimum (1, 1) lies outside. */
static void test_failure_region(void)
{
    const double lo[2] = {-2, -2}, hi[2] = {2, 2}, x0[2] = {1.4, 0};
    const lf_opt_algorithm algs[4] = {LF_OPT_BOBYQA, LF_OPT_ISRES, LF_OPT_CRS2, LF_OPT_MLSL};
    for (int a = 0; a < 4; a++) {
        lf_opt_result r;
        counter k;
        long me = algs[a] == LF_OPT_BOBYQA ? 5000 : 20000;
        double xt = algs[a] == LF_OPT_BOBYQA ? 1e-10 : 0;
        LF_CHECK(run(ROSEN_FAIL, algs[a], me, xt, lo, hi, x0, 1, 0, NULL, 1, &r, NULL, &k) ==
                 LF_OK);
        printf("Rosenbrock failing at x1 > 1.5, %s: x = (%.6f, %.6f), f = %.3g, %ld of %ld "
               "evaluations failed\n",
               lf_opt_algorithm_name(algs[a]), r.x[0], r.x[1], r.f, r.nfailed, r.nevals);
        LF_CHECK(r.nfailed > 0);
        LF_CHECK(k.failed == r.nfailed);
        LF_CHECK(strstr(k.reason, "failure region") != NULL);
        LF_CHECK(strstr(r.last_failure, "failure region") != NULL);
        LF_CHECK(r.x[0] <= 1.5); /* never a failed point as the answer */
        LF_CHECK(r.f < 1e9);     /* never the barrier */
        LF_CHECK_NEAR(r.x[0], 1.0, 1e-2);
        LF_CHECK_NEAR(r.x[1], 1.0, 2e-2);
    }
}

static void test_forced_stop(void)
{
    const double lo[2] = {-1, -1}, hi[2] = {1, 1}, x0[2] = {0.9, 0.9};
    lf_opt_result r;
    lf_opt_start_result ps[1];
    counter k;
    /* every evaluation from the 31st on fails; max_failures 10 stops the start after 40 */
    LF_CHECK(run(FORCED, LF_OPT_COBYLA, 1000, 1e-12, lo, hi, x0, 1, 0, NULL, 1, &r, ps, &k) ==
             LF_OK);
    printf("forced stop: %s after %ld evaluations (%ld failed), best f = %.3g\n", ps[0].stop,
           r.nevals, r.nfailed, r.f);
    LF_CHECK(ps[0].nlopt_code == -5);
    LF_CHECK(strcmp(ps[0].stop, "FORCED_STOP") == 0);
    LF_CHECK(r.nevals == 40);
    LF_CHECK(r.nfailed == 10);
    LF_CHECK(r.feasible && isfinite(r.f) && r.f < 1.0);
}

static void test_infeasible(void)
{
    const double lo[2] = {-1, -1}, hi[2] = {1, 1}, x0[2] = {0, 0};
    const lf_opt_algorithm algs[2] = {LF_OPT_COBYLA, LF_OPT_ISRES};
    for (int a = 0; a < 2; a++) {
        lf_opt_result r;
        counter k;
        LF_CHECK(run(INFEASIBLE, algs[a], 500, 1e-6, lo, hi, x0, 1, 2, NULL, 1, &r, NULL, &k) ==
                 LF_OK);
        LF_CHECK(!r.feasible);
        LF_CHECK(r.never_met[0] == 1);
        LF_CHECK(r.never_met[1] == 0);
        LF_CHECK(r.worst_constraint == 0);
        /* the least-infeasible point approaches x1 = 1 (its upper bound), violation 3 - 1 = 2 */
        printf("infeasible %s: x1 = %.6f, largest violation %.6f\n", lf_opt_algorithm_name(algs[a]),
               r.x[0], r.max_violation);
        LF_CHECK(r.x[0] > 0.99);
        LF_CHECK(r.max_violation >= 2.0 && r.max_violation < 2.01);
    }
}

static void test_nan_is_failure(void)
{
    const double lo[1] = {-1}, hi[1] = {1}, x0[1] = {-0.5};
    prob pr = {NAN_OBJ, 0};
    counter k;
    memset(&k, 0, sizeof k);
    lf_opt_problem p = {1, lo, hi, 0, NULL, 0.0, eval, &pr, observe, &k};
    lf_opt_settings s;
    lf_opt_settings_default(&s);
    s.algorithm = LF_OPT_COBYLA;
    s.threads = 1;
    lf_opt_result r;
    lf_error err;
    LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_OK);
    printf("NaN for x > 0: x = %.3g, f = %.3g, %ld of %ld evaluations failed\n", r.x[0], r.f,
           r.nfailed, r.nevals);
    LF_CHECK(r.nfailed >= 1);
    LF_CHECK(k.failed == r.nfailed);
    LF_CHECK(strstr(k.reason, "not a finite number") != NULL);
    LF_CHECK(r.x[0] <= 0.0 && isfinite(r.f));
}

typedef struct seqhash {
    uint64_t h;
} seqhash;

static void hash_x(const lf_opt_record *r, void *user)
{
    seqhash *q = user;
    const unsigned char *b = (const unsigned char *)r->x;
    for (size_t i = 0; i < 2 * sizeof(double); i++) {
        q->h = (q->h ^ b[i]) * UINT64_C(0x100000001b3);
    }
}

/* The same starts on 1 and 2 threads: identical bits. Another seed: another search. */
static void test_reproducible(void)
{
    const double lo[2] = {-3, -2}, hi[2] = {3, 2};
    const double starts[8] = {2.5, 1.5, -2.5, -1.5, 0.5, -1.0, -1.0, 1.0};
    const lf_opt_algorithm algs[3] = {LF_OPT_CRS2, LF_OPT_ISRES, LF_OPT_MLSL};
    for (int a = 0; a < 3; a++) {
        lf_opt_start_result p1[4], p2[4];
        lf_opt_result r1, r2;
        counter k;
        LF_CHECK(run(CAMEL, algs[a], 400, 0, lo, hi, starts, 4, 0, NULL, 1, &r1, p1, &k) == LF_OK);
        LF_CHECK(run(CAMEL, algs[a], 400, 0, lo, hi, starts, 4, 0, NULL, 2, &r2, p2, &k) == LF_OK);
        LF_CHECK(memcmp(p1, p2, sizeof p1) == 0);
        LF_CHECK(r1.best_start == r2.best_start && memcmp(r1.x, r2.x, sizeof r1.x) == 0 &&
                 r1.f == r2.f && r1.nevals == r2.nevals);
        LF_CHECK(p1[0].seed != p1[1].seed);
    }
    /* the seed drives the stochastic searches: the sequence of points differs */
    for (int a = 0; a < 2; a++) {
        unsigned long long h[2];
        for (int sd = 0; sd < 2; sd++) {
            prob pr = {CAMEL, 0};
            seqhash q = {UINT64_C(0xcbf29ce484222325)};
            lf_opt_problem p = {2, lo, hi, 0, NULL, 0.0, eval, &pr, hash_x, &q};
            lf_opt_settings s;
            lf_opt_settings_default(&s);
            s.algorithm = algs[a];
            s.max_evals = 200;
            s.xtol = 0;
            s.seed = 7 + (uint64_t)sd;
            lf_opt_result r;
            lf_error err;
            LF_CHECK(lf_opt_run(&p, &s, starts, 1, &r, NULL, &err) == LF_OK);
            h[sd] = (unsigned long long)q.h;
        }
        LF_CHECK(h[0] != h[1]);
    }
    LF_CHECK(lf_opt_start_seed(1, 0) != lf_opt_start_seed(2, 0));
    LF_CHECK(lf_opt_start_seed(1, 0) == lf_opt_start_seed(1, 0));
}

static void test_bad_input(void)
{
    prob pr = {ROSEN, 0};
    double lo[2] = {-1, -1}, hi[2] = {1, 1}, x0[2] = {0, 0};
    lf_opt_problem p = {2, lo, hi, 0, NULL, 0.0, eval, &pr, NULL, NULL};
    lf_opt_settings s;
    lf_opt_settings_default(&s);
    lf_opt_result r;
    lf_error err;
    hi[1] = -1; /* lower == upper */
    LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "variable 2 has bounds [-1, -1]") != NULL);
    hi[1] = INFINITY;
    LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_EINVAL);
    hi[1] = 1;
    x0[0] = 2;
    LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "outside its bounds") != NULL);
    x0[0] = 0;
    s.max_evals = 0;
    LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "evaluations per start") != NULL);
    s.max_evals = 10;
    s.xtol = NAN;
    LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_EINVAL);
    s.xtol = 1e-4;
    p.n = 0;
    LF_CHECK(lf_opt_run(&p, &s, x0, 1, &r, NULL, &err) == LF_EINVAL);
    p.n = 2;
    LF_CHECK(lf_opt_run(&p, &s, x0, 0, &r, NULL, &err) == LF_EINVAL);
    lf_opt_algorithm a;
    LF_CHECK(lf_opt_algorithm_parse("nelder", &a, &err) == LF_ENOTFOUND);
    LF_CHECK(strstr(err.msg, "cobyla") != NULL && strstr(err.msg, "mlsl") != NULL);
    LF_CHECK(lf_opt_algorithm_parse("crs2", &a, &err) == LF_OK && a == LF_OPT_CRS2);
    LF_CHECK(strcmp(lf_opt_algorithm_name(LF_OPT_ISRES), "isres") == 0);
}

int main(void)
{
    LF_RUN(test_tutorial);
    LF_RUN(test_quadratic_kkt);
    LF_RUN(test_rosenbrock);
    LF_RUN(test_camel);
    LF_RUN(test_failure_region);
    LF_RUN(test_forced_stop);
    LF_RUN(test_infeasible);
    LF_RUN(test_nan_is_failure);
    LF_RUN(test_reproducible);
    LF_RUN(test_bad_input);
    LF_TEST_MAIN_END();
}

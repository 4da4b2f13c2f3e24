/* SPDX-License-Identifier: MIT */
/* A minimal test harness: CHECK macros count passes and failures, LF_RUN runs
 * one test function, and LF_TEST_MAIN_END prints the closing line "N passed,
 * N failed". A test function that makes no check, or a program that runs none,
 * fails: a test that asserts nothing cannot pass. */
#ifndef LF_TEST_H
#define LF_TEST_H

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct lf_test_state {
    int passed;
    int failed;
    const char *current;
} lf_test_state;

static lf_test_state lf_t_ = {0, 0, ""}; /* one per test program */

#define LF_CHECK(cond)                                                                             \
    do {                                                                                           \
        if (cond) {                                                                                \
            lf_t_.passed++;                                                                        \
        } else {                                                                                   \
            lf_t_.failed++;                                                                        \
            fprintf(stderr, "%s:%d: [%s] check failed: %s\n", __FILE__, __LINE__, lf_t_.current,   \
                    #cond);                                                                        \
        }                                                                                          \
    } while (0)

/* |a - b| <= tol, printing both values on failure. */
#define LF_CHECK_NEAR(a, b, tol)                                                                   \
    do {                                                                                           \
        double lf_a_ = (double)(a), lf_b_ = (double)(b), lf_tol_ = (double)(tol);                  \
        if (fabs(lf_a_ - lf_b_) <= lf_tol_ && !isnan(lf_a_) && !isnan(lf_b_)) {                    \
            lf_t_.passed++;                                                                        \
        } else {                                                                                   \
            lf_t_.failed++;                                                                        \
            fprintf(stderr, "%s:%d: [%s] %s = %.12g, expected %s = %.12g (tol %.3g)\n", __FILE__,  \
                    __LINE__, lf_t_.current, #a, lf_a_, #b, lf_b_, lf_tol_);                       \
        }                                                                                          \
    } while (0)

/* Relative closeness: |a - b| <= rtol * max(|b|, tiny). */
#define LF_CHECK_REL(a, b, rtol) LF_CHECK_NEAR((a), (b), (rtol)*fmax(fabs((double)(b)), 1e-300))

#define LF_RUN(fn)                                                                                 \
    do {                                                                                           \
        int lf_n0_ = lf_t_.passed + lf_t_.failed;                                                  \
        lf_t_.current = #fn;                                                                       \
        fn();                                                                                      \
        if (lf_t_.passed + lf_t_.failed == lf_n0_) {                                               \
            lf_t_.failed++;                                                                        \
            fprintf(stderr, "%s:%d: [%s] made no check\n", __FILE__, __LINE__, #fn);               \
        }                                                                                          \
    } while (0)

#define LF_TEST_MAIN_END()                                                                         \
    do {                                                                                           \
        if (lf_t_.passed + lf_t_.failed == 0) {                                                    \
            lf_t_.failed++;                                                                        \
            fprintf(stderr, "%s: no check ran\n", __FILE__);                                       \
        }                                                                                          \
        printf("%d passed, %d failed\n", lf_t_.passed, lf_t_.failed);                              \
        return lf_t_.failed ? 1 : 0;                                                               \
    } while (0)

#endif

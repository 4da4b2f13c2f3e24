/* SPDX-License-Identifier: MIT */
/* src/numeric/linalg.h against things outside GSL: linear systems with an
 * integer solution, singular matrices (which would make GSL's default error
 * handler abort) returned as LF_ESINGULAR with a message, least squares
 * against the normal equations solved by Cramer's rule, and the eigenvalues of
 * a rotation matrix (cos t +- i sin t) and of companion matrices of
 * polynomials with known roots. */
#include "lf_test.h"
#include "numeric/linalg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- linear solve ------------------------------------------------------------ */

static void test_solve_known(void)
{
    /* A x = b with x = (1, -2, 3, 0.5): b computed exactly (small integers) */
    const double A[16] = {4, -2, 1, 3, 3, 6, -4, 2, 2, 1, 8, -5, -1, 3, 2, 7};
    const double xt[4] = {1, -2, 3, 0.5};
    double b[4], x[4], det = 0;
    for (int i = 0; i < 4; i++) {
        b[i] = 0;
        for (int j = 0; j < 4; j++) {
            b[i] += A[4 * i + j] * xt[j];
        }
    }
    lf_error err;
    lf_error_clear(&err);
    LF_CHECK(lfi_num_linsolve(4, A, b, x, 1e-13, &det, &err) == LF_OK);
    for (int i = 0; i < 4; i++) {
        LF_CHECK_NEAR(x[i], xt[i], 1e-13);
    }
    /* det by cofactor expansion of the same matrix (exact integers): 2800 */
    LF_CHECK_REL(det, 2800.0, 1e-13);
    /* A is left as it was */
    LF_CHECK(A[0] == 4 && A[15] == 7);

    /* 2 x 2: [2 1; 1 3] x = (3, 5) -> x = (4/5, 7/5), det 5 */
    const double B[4] = {2, 1, 1, 3}, c[2] = {3, 5};
    LF_CHECK(lfi_num_linsolve(2, B, c, x, 0.0, &det, &err) == LF_OK);
    LF_CHECK_NEAR(x[0], 0.8, 1e-15);
    LF_CHECK_NEAR(x[1], 1.4, 1e-15);
    LF_CHECK_REL(det, 5.0, 1e-15);
}

static void test_solve_large(void)
{
    /* n > 16 takes the heap path: a diagonally dominant tridiagonal system
     * (2 on the diagonal, -1 beside) with solution x_i = i + 1 */
    enum { N = 30 };
    static double A[N * N];
    double b[N], x[N];
    memset(A, 0, sizeof A);
    for (int i = 0; i < N; i++) {
        A[i * N + i] = 2.0;
        if (i > 0) {
            A[i * N + i - 1] = -1.0;
        }
        if (i + 1 < N) {
            A[i * N + i + 1] = -1.0;
        }
    }
    for (int i = 0; i < N; i++) {
        double xi = i + 1, xl = i, xr = i + 2;
        b[i] = 2 * xi - (i > 0 ? xl : 0) - (i + 1 < N ? xr : 0);
    }
    double det = 0;
    LF_CHECK(lfi_num_linsolve(N, A, b, x, 1e-13, &det, NULL) == LF_OK);
    for (int i = 0; i < N; i++) {
        LF_CHECK_NEAR(x[i], i + 1.0, 1e-11);
    }
    /* det of the N x N second-difference matrix is N + 1 */
    LF_CHECK_REL(det, N + 1.0, 1e-12);
}

static void test_solve_singular(void)
{
    lf_error err;
    double x[3] = {-7, -7, -7}, det = 1;
    /* exactly singular: the LU of [1 2; 2 4] has an exact zero pivot, for which
     * gsl_linalg_LU_solve would call the default (aborting) error handler */
    const double S[4] = {1, 2, 2, 4}, b[2] = {1, 2};
    lf_error_clear(&err);
    LF_CHECK(lfi_num_linsolve(2, S, b, x, 0.0, &det, &err) == LF_ESINGULAR);
    LF_CHECK(err.code == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "singular") != NULL);
    LF_CHECK(strstr(err.msg, "2 x 2") != NULL);
    LF_CHECK(det == 0.0);
    LF_CHECK(x[0] == -7 && x[1] == -7); /* untouched */

    /* rank 2 of 3: third row = first + second */
    const double R[9] = {1, 2, 3, 4, 5, 6, 5, 7, 9}, r[3] = {1, 1, 2};
    lf_error_clear(&err);
    LF_CHECK(lfi_num_linsolve(3, R, r, x, 1e-13, NULL, &err) == LF_ESINGULAR);
    LF_CHECK(err.msg[0] != '\0');

    /* ill-conditioned (pivot ratio 1e-15): singular at 1e-13, solvable at 0 */
    const double I2[4] = {1, 1, 1, 1 + 1e-15}, e[2] = {2, 2};
    LF_CHECK(lfi_num_linsolve(2, I2, e, x, 1e-13, NULL, &err) == LF_ESINGULAR);
    LF_CHECK(lfi_num_linsolve(2, I2, e, x, 0.0, NULL, &err) == LF_OK);
    LF_CHECK_NEAR(x[0] + x[1], 2.0, 1e-12);

    /* invalid input */
    const double N1[4] = {1, NAN, 0, 1};
    lf_error_clear(&err);
    LF_CHECK(lfi_num_linsolve(2, N1, e, x, 0.0, NULL, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "(1, 2)") != NULL);
    const double okA[4] = {1, 0, 0, 1}, nb[2] = {1, INFINITY};
    LF_CHECK(lfi_num_linsolve(2, okA, nb, x, 0.0, NULL, &err) == LF_EINVAL);
    LF_CHECK(lfi_num_linsolve(0, okA, e, x, 0.0, NULL, &err) == LF_EINVAL);
    LF_CHECK(lfi_num_linsolve(2, okA, e, x, -1.0, NULL, &err) == LF_EINVAL);
}

/* ---- least squares ----------------------------------------------------------- */

static double det3(const double M[9])
{
    return M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
           M[2] * (M[3] * M[7] - M[4] * M[6]);
}

static void test_lstsq(void)
{
    /* a quadratic fit c0 + c1 t + c2 t^2 to 7 scattered points: the SVD
     * solution equals that of the normal equations A^T A c = A^T y, solved
     * here by Cramer's rule */
    enum { M = 7 };
    const double t[M] = {-1.5, -0.7, 0.0, 0.4, 1.1, 1.9, 2.6};
    const double y[M] = {3.1, 1.2, 0.9, 0.7, 1.8, 3.9, 7.2};
    double A[M * 3];
    for (int i = 0; i < M; i++) {
        A[3 * i] = 1.0;
        A[3 * i + 1] = t[i];
        A[3 * i + 2] = t[i] * t[i];
    }
    double N[9] = {0}, r[3] = {0};
    for (int i = 0; i < M; i++) {
        for (int a = 0; a < 3; a++) {
            r[a] += A[3 * i + a] * y[i];
            for (int b = 0; b < 3; b++) {
                N[3 * a + b] += A[3 * i + a] * A[3 * i + b];
            }
        }
    }
    double d = det3(N), cn[3];
    for (int k = 0; k < 3; k++) {
        double Nk[9];
        memcpy(Nk, N, sizeof Nk);
        for (int a = 0; a < 3; a++) {
            Nk[3 * a + k] = r[a];
        }
        cn[k] = det3(Nk) / d;
    }
    double c[3], cond = 0;
    lf_error err;
    lf_error_clear(&err);
    LF_CHECK(lfi_num_lstsq(M, 3, A, y, c, 1e-12, &cond, &err) == LF_OK);
    for (int k = 0; k < 3; k++) {
        LF_CHECK_NEAR(c[k], cn[k], 1e-11);
    }
    LF_CHECK(cond > 1.0 && isfinite(cond));
    /* the residual is orthogonal to the columns (the normal equations) */
    for (int a = 0; a < 3; a++) {
        double s = 0;
        for (int i = 0; i < M; i++) {
            s +=
                A[3 * i + a] * (A[3 * i] * c[0] + A[3 * i + 1] * c[1] + A[3 * i + 2] * c[2] - y[i]);
        }
        LF_CHECK_NEAR(s, 0.0, 1e-12);
    }

    /* data exactly on y = 2 - t + 0.5 t^2: the fit recovers it */
    double ye[M];
    for (int i = 0; i < M; i++) {
        ye[i] = 2 - t[i] + 0.5 * t[i] * t[i];
    }
    LF_CHECK(lfi_num_lstsq(M, 3, A, ye, c, 1e-12, NULL, &err) == LF_OK);
    LF_CHECK_NEAR(c[0], 2.0, 1e-13);
    LF_CHECK_NEAR(c[1], -1.0, 1e-13);
    LF_CHECK_NEAR(c[2], 0.5, 1e-13);

    /* a square system is solved exactly */
    const double S[9] = {2, 0, 1, 1, 3, 0, 0, 1, 4}, sb[3] = {3, 4, 5};
    LF_CHECK(lfi_num_lstsq(3, 3, S, sb, c, 1e-12, NULL, &err) == LF_OK);
    for (int i = 0; i < 3; i++) {
        LF_CHECK_NEAR(S[3 * i] * c[0] + S[3 * i + 1] * c[1] + S[3 * i + 2] * c[2], sb[i], 1e-13);
    }

    /* rank-deficient: the third column is twice the second */
    double D[M * 3];
    for (int i = 0; i < M; i++) {
        D[3 * i] = 1.0, D[3 * i + 1] = t[i], D[3 * i + 2] = 2 * t[i];
    }
    c[0] = c[1] = c[2] = -9;
    lf_error_clear(&err);
    LF_CHECK(lfi_num_lstsq(M, 3, D, y, c, 1e-12, &cond, &err) == LF_ESINGULAR);
    LF_CHECK(strstr(err.msg, "condition number") != NULL);
    LF_CHECK(cond > 1e12);
    LF_CHECK(c[0] == -9); /* untouched */

    /* fewer equations than unknowns, non-finite entries */
    LF_CHECK(lfi_num_lstsq(2, 3, A, y, c, 1e-12, NULL, &err) == LF_EINVAL);
    double An[M * 3];
    memcpy(An, A, sizeof An);
    An[5] = NAN;
    LF_CHECK(lfi_num_lstsq(M, 3, An, y, c, 1e-12, NULL, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "(2, 3)") != NULL);
}

/* ---- eigenvalues ------------------------------------------------------------- */

/* sort by real part, then imaginary part */
static void sort_eigs(int n, double *re, double *im)
{
    for (int i = 1; i < n; i++) {
        double r = re[i], m = im[i];
        int j = i - 1;
        while (j >= 0 && (re[j] > r || (re[j] == r && im[j] > m))) {
            re[j + 1] = re[j];
            im[j + 1] = im[j];
            j--;
        }
        re[j + 1] = r;
        im[j + 1] = m;
    }
}

static void test_eig(void)
{
    lf_error err;
    double re[4], im[4];
    /* rotation by t: cos t +- i sin t, modulus 1 */
    const double th = 0.7;
    const double Rm[4] = {cos(th), -sin(th), sin(th), cos(th)};
    LF_CHECK(lfi_num_eig_nonsym(2, Rm, re, im, &err) == LF_OK);
    sort_eigs(2, re, im);
    LF_CHECK_NEAR(re[0], cos(th), 1e-14);
    LF_CHECK_NEAR(re[1], cos(th), 1e-14);
    LF_CHECK_NEAR(im[0], -sin(th), 1e-14);
    LF_CHECK_NEAR(im[1], sin(th), 1e-14);
    LF_CHECK_NEAR(hypot(re[0], im[0]), 1.0, 1e-14);

    /* companion matrix of (x-1)(x-2)(x-3)(x+4) = x^4 - 2x^3 - 13x^2 + 38x - 24 */
    const double C4[16] = {2, 13, -38, 24, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    LF_CHECK(lfi_num_eig_nonsym(4, C4, re, im, &err) == LF_OK);
    sort_eigs(4, re, im);
    const double roots[4] = {-4, 1, 2, 3};
    for (int i = 0; i < 4; i++) {
        LF_CHECK_NEAR(re[i], roots[i], 1e-10);
        LF_CHECK_NEAR(im[i], 0.0, 1e-10);
    }
    /* companion of (x^2 - 2x + 5)(x - 3) = x^3 - 5x^2 + 11x - 15: 1 +- 2i and 3 */
    const double C3[9] = {5, -11, 15, 1, 0, 0, 0, 1, 0};
    LF_CHECK(lfi_num_eig_nonsym(3, C3, re, im, &err) == LF_OK);
    sort_eigs(3, re, im);
    LF_CHECK_NEAR(re[0], 1.0, 1e-12);
    LF_CHECK_NEAR(im[0], -2.0, 1e-12);
    LF_CHECK_NEAR(re[1], 1.0, 1e-12);
    LF_CHECK_NEAR(im[1], 2.0, 1e-12);
    LF_CHECK_NEAR(re[2], 3.0, 1e-12);
    LF_CHECK_NEAR(im[2], 0.0, 1e-12);
    /* the input is left as it was */
    LF_CHECK(C3[0] == 5 && C3[3] == 1);

    /* 1 x 1, and invalid input */
    const double one[1] = {-2.5};
    LF_CHECK(lfi_num_eig_nonsym(1, one, re, im, &err) == LF_OK);
    LF_CHECK(re[0] == -2.5 && im[0] == 0.0);
    LF_CHECK(lfi_num_eig_nonsym(0, one, re, im, &err) == LF_EINVAL);
    const double bad[4] = {1, 0, INFINITY, 1};
    lf_error_clear(&err);
    LF_CHECK(lfi_num_eig_nonsym(2, bad, re, im, &err) == LF_EINVAL);
    LF_CHECK(strstr(err.msg, "not finite") != NULL);
}

int main(void)
{
    LF_RUN(test_solve_known);
    LF_RUN(test_solve_large);
    LF_RUN(test_solve_singular);
    LF_RUN(test_lstsq);
    LF_RUN(test_eig);
    LF_TEST_MAIN_END();
}

/* SPDX-License-Identifier: MIT */
/* Dense linear algebra behind one internal interface (src/numeric/linalg.h):
 * LU solve, SVD least squares and nonsymmetric eigenvalues from GSL, with
 * every condition under which GSL would call its (aborting) error handler
 * checked first and returned as an lf_status. */
#include "numeric/linalg.h"

#include "leapflap/embed.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SMALL_N = 16 }; /* up to this size the LU works on the stack */

/* The first non-finite entry of an r x c array, or -1. */
static long first_nonfinite(const double *a, long count)
{
    for (long i = 0; i < count; i++) {
        if (!isfinite(a[i])) {
            return i;
        }
    }
    return -1;
}

static lf_status check_matrix(const char *what, int rows, int cols, const double *A, lf_error *err)
{
    long k = first_nonfinite(A, (long)rows * cols);
    if (k >= 0) {
        return lf_error_set(err, LF_EINVAL,
                            "%s: matrix entry (%ld, %ld) = %g is not finite; every entry must be "
                            "a finite number",
                            what, k / cols + 1, k % cols + 1, A[k]);
    }
    return LF_OK;
}

static lf_status check_vector(const char *what, int n, const double *b, lf_error *err)
{
    long k = first_nonfinite(b, n);
    if (k >= 0) {
        return lf_error_set(err, LF_EINVAL,
                            "%s: right-hand side entry %ld = %g is not finite; every entry must "
                            "be a finite number",
                            what, k + 1, b[k]);
    }
    return LF_OK;
}

lf_status lfi_num_linsolve(int n, const double *A_rowmajor, const double *b, double *x,
                           double pivot_rtol, double *det_out, lf_error *err)
{
    if (n < 1) {
        return lf_error_set(err, LF_EINVAL, "linear solve: n = %d: must be >= 1", n);
    }
    if (!(pivot_rtol >= 0.0 && pivot_rtol < 1.0)) {
        return lf_error_set(err, LF_EINVAL, "linear solve: pivot tolerance = %g: must be in [0, 1)",
                            pivot_rtol);
    }
    lf_status st = check_matrix("linear solve", n, n, A_rowmajor, err);
    if (st == LF_OK) {
        st = check_vector("linear solve", n, b, err);
    }
    if (st != LF_OK) {
        return st;
    }
    size_t nn = (size_t)n * (size_t)n;
    double lu_small[SMALL_N * SMALL_N];
    size_t perm_small[SMALL_N];
    double *lu = lu_small;
    size_t *pdata = perm_small;
    void *heap = NULL;
    if (n > SMALL_N) {
        heap = malloc(nn * sizeof(double) + (size_t)n * sizeof(size_t));
        if (!heap) {
            return lf_error_set(err, LF_ENOMEM, "linear solve: out of memory for a %d x %d matrix",
                                n, n);
        }
        lu = heap;
        pdata = (size_t *)(lu + nn);
    }
    memcpy(lu, A_rowmajor, nn * sizeof(double));
    gsl_matrix_view LU = gsl_matrix_view_array(lu, (size_t)n, (size_t)n);
    gsl_permutation perm = {(size_t)n, pdata};
    int sgn = 1;
    /* square matrix and matching permutation: LU_decomp has no error path */
    gsl_linalg_LU_decomp(&LU.matrix, &perm, &sgn);
    if (det_out) {
        *det_out = gsl_linalg_LU_det(&LU.matrix, sgn);
    }
    /* LU_solve raises an error (abort by default) on a zero pivot: check first */
    double umax = 0.0, umin = INFINITY;
    int finite = 1;
    for (int i = 0; i < n; i++) {
        double u = fabs(lu[(size_t)i * (size_t)n + (size_t)i]);
        finite = finite && isfinite(u);
        umax = fmax(umax, u);
        umin = fmin(umin, u);
    }
    if (!finite || !(umin > pivot_rtol * umax)) {
        free(heap);
        return lf_error_set(err, LF_ESINGULAR,
                            "linear solve: the %d x %d matrix is singular or ill-conditioned: the "
                            "smallest pivot of its LU factors is %.3g, the largest %.3g; the ratio "
                            "must exceed %.3g",
                            n, n, umin, umax, pivot_rtol);
    }
    gsl_vector_const_view B = gsl_vector_const_view_array(b, (size_t)n);
    gsl_vector_view X = gsl_vector_view_array(x, (size_t)n);
    int rc = gsl_linalg_LU_solve(&LU.matrix, &perm, &B.vector, &X.vector);
    free(heap);
    if (rc != GSL_SUCCESS) {
        return lf_error_set(err, LF_ESOLVER, "linear solve: GSL LU solve failed: %s",
                            gsl_strerror(rc));
    }
    return LF_OK;
}

lf_status lfi_num_lstsq(int m, int n, const double *A_rowmajor, const double *b, double *x,
                        double rcond_min, double *cond_out, lf_error *err)
{
    if (n < 1 || m < n) {
        return lf_error_set(err, LF_EINVAL,
                            "least squares: %d equations in %d unknowns: need at least one "
                            "unknown and at least as many equations as unknowns",
                            m, n);
    }
    if (!(rcond_min >= 0.0 && rcond_min < 1.0)) {
        return lf_error_set(err, LF_EINVAL,
                            "least squares: condition tolerance = %g: must be in [0, 1)",
                            rcond_min);
    }
    lf_status st = check_matrix("least squares", m, n, A_rowmajor, err);
    if (st == LF_OK) {
        st = check_vector("least squares", m, b, err);
    }
    if (st != LF_OK) {
        return st;
    }
    size_t mn = (size_t)m * (size_t)n, nn = (size_t)n * (size_t)n;
    double *buf = malloc((mn + nn + 3 * (size_t)n) * sizeof(double));
    if (!buf) {
        return lf_error_set(err, LF_ENOMEM, "least squares: out of memory for a %d x %d system", m,
                            n);
    }
    double *U = buf, *V = U + mn, *S = V + nn, *W = S + n, *K = W + n;
    memcpy(U, A_rowmajor, mn * sizeof(double));
    gsl_matrix_view Uv = gsl_matrix_view_array(U, (size_t)m, (size_t)n);
    gsl_matrix_view Vv = gsl_matrix_view_array(V, (size_t)n, (size_t)n);
    gsl_vector_view Sv = gsl_vector_view_array(S, (size_t)n);
    gsl_vector_view Wv = gsl_vector_view_array(W, (size_t)n);
    gsl_vector_view Kv = gsl_vector_view_array(K, (size_t)n);
    gsl_vector_const_view Bv = gsl_vector_const_view_array(b, (size_t)m);
    /* m >= n and matching sizes: the only remaining GSL error is a QR sweep
     * that does not converge on finite input (linalg.h) */
    int rc = gsl_linalg_SV_decomp(&Uv.matrix, &Vv.matrix, &Sv.vector, &Wv.vector);
    if (rc != GSL_SUCCESS) {
        free(buf);
        return lf_error_set(err, LF_ESOLVER, "least squares: GSL SVD failed: %s", gsl_strerror(rc));
    }
    double smax = S[0], smin = S[n - 1]; /* GSL orders them non-increasing */
    double cond = smin > 0 ? smax / smin : INFINITY;
    if (cond_out) {
        *cond_out = cond;
    }
    if (!(smin > rcond_min * smax)) {
        free(buf);
        return lf_error_set(err, LF_ESINGULAR,
                            "least squares: the %d x %d matrix is rank-deficient or "
                            "ill-conditioned: condition number %.3g, must stay below %.3g",
                            m, n, cond, rcond_min > 0 ? 1.0 / rcond_min : INFINITY);
    }
    rc = gsl_linalg_SV_solve(&Uv.matrix, &Vv.matrix, &Sv.vector, &Bv.vector, &Kv.vector);
    if (rc == GSL_SUCCESS) {
        memcpy(x, K, (size_t)n * sizeof(double));
    }
    free(buf);
    if (rc != GSL_SUCCESS) {
        return lf_error_set(err, LF_ESOLVER, "least squares: GSL SVD solve failed: %s",
                            gsl_strerror(rc));
    }
    return LF_OK;
}

lf_status lfi_num_eig_nonsym(int n, const double *A_rowmajor, double *re, double *im, lf_error *err)
{
    if (n < 1) {
        return lf_error_set(err, LF_EINVAL, "eigenvalues: n = %d: must be >= 1", n);
    }
    lf_status st = check_matrix("eigenvalues", n, n, A_rowmajor, err);
    if (st != LF_OK) {
        return st;
    }
    size_t nn = (size_t)n * (size_t)n;
    double *buf = malloc((nn + 2 * (size_t)n) * sizeof(double));
    gsl_eigen_nonsymm_workspace *ws = buf ? gsl_eigen_nonsymm_alloc((size_t)n) : NULL;
    if (!ws) {
        free(buf);
        return lf_error_set(err, LF_ENOMEM, "eigenvalues: out of memory for a %d x %d matrix", n,
                            n);
    }
    double *M = buf, *ev = buf + nn;
    memcpy(M, A_rowmajor, nn * sizeof(double));
    gsl_matrix_view Mv = gsl_matrix_view_array(M, (size_t)n, (size_t)n);
    gsl_vector_complex_view Ev = gsl_vector_complex_view_array(ev, (size_t)n);
    gsl_eigen_nonsymm_params(0, 1, ws); /* eigenvalues only; balance the matrix */
    int rc = gsl_eigen_nonsymm(&Mv.matrix, &Ev.vector, ws);
    gsl_eigen_nonsymm_free(ws);
    if (rc == GSL_SUCCESS) {
        for (int i = 0; i < n; i++) {
            gsl_complex z = gsl_vector_complex_get(&Ev.vector, (size_t)i);
            re[i] = GSL_REAL(z);
            im[i] = GSL_IMAG(z);
        }
    }
    free(buf);
    if (rc != GSL_SUCCESS) {
        return lf_error_set(err, LF_ESOLVER,
                            "eigenvalues: the QR iteration did not find all %d eigenvalues (%s)", n,
                            gsl_strerror(rc));
    }
    return LF_OK;
}

void lf_linalg_cli_init(void)
{
    lf_init(); /* the one mechanism (include/leapflap/embed.h) */
}

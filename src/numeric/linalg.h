/* SPDX-License-Identifier: MIT */
/* Dense linear algebra for the stages (internal): the only interface to GSL's
 * linear algebra, and the only files that include GSL headers are
 * src/numeric/linalg.c.
 *
 * GSL's default error handler calls abort(). The library never installs a
 * handler (it has no globals); instead each function here checks, before
 * calling GSL, every condition under which GSL would raise an error (sizes,
 * a zero pivot, non-finite entries) and returns an lf_status with a message.
 * Two GSL error paths cannot be checked beforehand: an allocation failure
 * inside gsl_eigen_nonsymm_alloc and a QR iteration that does not converge on
 * a finite matrix (eigenvalues, SVD). The CLI turns GSL's handler off once at
 * start-up (lf_linalg_cli_init / lf_init, include/leapflap/embed.h), so there those come back as
 * LF_ENOMEM / LF_ESOLVER too. All functions are thread-safe and leave their inputs untouched.
 * Matrices are row-major, n x n (or m x n) doubles. */
#ifndef LF_NUMERIC_LINALG_H
#define LF_NUMERIC_LINALG_H

#include "leapflap/common.h"

/* Solve A x = b by LU factorisation with partial pivoting (GSL LU). The
 * matrix is singular (LF_ESINGULAR, x untouched) when a pivot of U is zero or
 * when min |U_ii| <= pivot_rtol * max |U_ii| (ill-conditioned; pivot_rtol = 0
 * flags exact singularity only). det_out (may be NULL) receives det(A) from
 * the factors whenever the factorisation ran. LF_EINVAL for n < 1 or a
 * non-finite entry of A or b. */
lf_status lfi_num_linsolve(int n, const double *A_rowmajor, const double *b, double *x,
                           double pivot_rtol, double *det_out, lf_error *err);

/* Linear least squares min |A x - b|_2 for an m x n matrix, m >= n >= 1, by
 * the singular value decomposition (GSL Golub-Reinsch SVD). LF_ESINGULAR (x
 * untouched) when the smallest singular value is <= rcond_min times the
 * largest; cond_out (may be NULL) receives s_max / s_min (INFINITY if
 * s_min = 0) whenever the decomposition ran. LF_EINVAL for m < n, n < 1 or a
 * non-finite entry; LF_ENOMEM. */
lf_status lfi_num_lstsq(int m, int n, const double *A_rowmajor, const double *b, double *x,
                        double rcond_min, double *cond_out, lf_error *err);

/* Eigenvalues re[i] + j im[i] (i < n, in GSL's order) of a real nonsymmetric
 * n x n matrix, balanced first (GSL nonsymm: balancing, Hessenberg
 * reduction, Francis double-shift QR). LF_EINVAL for n < 1 or a non-finite
 * entry, LF_ENOMEM, LF_ESOLVER when the QR iteration does not converge (see
 * above). */
lf_status lfi_num_eig_nonsym(int n, const double *A_rowmajor, double *re, double *im,
                             lf_error *err);

#endif

/* SPDX-License-Identifier: MIT */
/* The unsteady vortex-lattice solver (uvlm_internal.h; equations: docs/aero.md "Vortex-lattice
 * wing", spec aero-uvlm-dynstall.md sections 4-5).
 *
 * Lattice. Panel (i, j), i = 0..nc-1 from the leading edge, j = 0..ns-1 from the root, spans
 * chord fractions [i/nc, (i+1)/nc] and span stations [eta_j, eta_j+1]. Its ring vortex has the
 * front leg on the panel's quarter-chord line and the back leg on the next panel's (the last
 * ring's back leg f_w |V_rel| dt behind the trailing edge), corners FL -> FR -> BR -> BL, so
 * Gamma > 0 is lift for a flow along +x. Collocation point at the panel's 3/4 chord and
 * mid-span; normal and area from the panel's surface corners.
 *
 * Segments. Every unique straight segment is stored once with its net strength (the
 * difference of the two rings that share it) and once more mirrored (y -> -y, strength
 * negated): vertex rows of the bound lattice r = 0..nc (row nc: the trailing-edge back legs,
 * merged with the front legs of the newest wake ring) and of the wake.
 *
 * Kernel. v = G/(4 pi) (r1 + r2)(r1 x r2) / (r1 r2 (r1 r2 + r1.r2) + rc^2 |r0|^2) (OLAF's form
 * with van Garrel's core offset). The loop over points is the inner loop, so that every point
 * sums the segments in one fixed order: the loop vectorises without reassociation and the
 * result is the same for any number of threads (the threads split the points). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero/uvlm_internal.h"

#define PI4_INV (1.0 / (4.0 * LFI_AERO_PI))
#define CHUNK 128 /* points per thread task */

typedef struct segs {
    int n, cap;
    double *ax, *ay, *az, *bx, *by, *bz, *g, *rc2, *r0sq;
} segs;

struct lfi_aero_uvlm {
    lfi_aero_uvlm_opts o;
    int nc, ns, N, nv; /* panels, ring vertices per row ns + 1 */
    int cap_rows;      /* wake ring rows that fit */
    int R;             /* wake ring rows held */
    int steps, max_steps;
    double *eta;               /* ns + 1 */
    double *rv, *rvv;          /* ring vertices and their velocities, (nc+1) nv x 3 */
    double *te;                /* trailing-edge points of the surface, nv x 3 */
    double *cp, *cn, *ca, *cv; /* collocation points, normals, areas, velocities */
    double *G, *Gold;          /* N */
    double *wv, *wvel;         /* wake vertices (cap_rows + 1) nv x 3, their velocities */
    double *gw;                /* wake ring strengths cap_rows x ns */
    double *A, *rhs;           /* AIC N x N, right-hand side */
    int *piv;
    segs sw, sl;                         /* wake-only segments, all segments (loads) */
    double *px, *py, *pz, *vx, *vy, *vz; /* point buffers */
    int pcap;
    double evals;
};

/* ---- small vector helpers --------------------------------------------------- */

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* ---- segments and the kernel ------------------------------------------------ */

static int segs_alloc(segs *s, int cap)
{
    s->n = 0;
    s->cap = cap;
    double *m = malloc(sizeof(double) * (size_t)cap * 9);
    if (!m) {
        return 0;
    }
    s->ax = m;
    s->ay = m + cap;
    s->az = m + 2 * (size_t)cap;
    s->bx = m + 3 * (size_t)cap;
    s->by = m + 4 * (size_t)cap;
    s->bz = m + 5 * (size_t)cap;
    s->g = m + 6 * (size_t)cap;
    s->rc2 = m + 7 * (size_t)cap;
    s->r0sq = m + 8 * (size_t)cap;
    return 1;
}

static void segs_free(segs *s)
{
    free(s->ax);
    memset(s, 0, sizeof *s);
}

/* Segment a -> b of strength g and core rc, and its mirror image (strength -g). Segments of
 * zero net strength are kept: they cost time, not accuracy, and keep the layout fixed. A
 * segment in the symmetry plane y = 0 coincides with its image: the two cancel (no vorticity
 * trails from the root of a symmetric wing), so both get strength 0 (its force is then 0 too,
 * and the kernel's rounding noise on the line is not multiplied by a strength). */
static void seg_add(segs *s, const double *a, const double *b, double g, double rc)
{
    if (a[1] == 0 && b[1] == 0) {
        g = 0;
    }
    const double r0x = b[0] - a[0], r0y = b[1] - a[1], r0z = b[2] - a[2];
    const double r0sq = r0x * r0x + r0y * r0y + r0z * r0z;
    for (int m = 0; m < 2; m++) {
        const double sg = m ? -1.0 : 1.0;
        const int k = s->n++;
        s->ax[k] = a[0];
        s->ay[k] = sg * a[1];
        s->az[k] = a[2];
        s->bx[k] = b[0];
        s->by[k] = sg * b[1];
        s->bz[k] = b[2];
        s->g[k] = sg * g;
        s->rc2[k] = rc * rc;
        s->r0sq[k] = r0sq;
    }
}

/* The kernel is compiled for AVX-512, AVX2 and the baseline, chosen at load time (GCC's
 * function multi-versioning): the same operations in wider vectors, no fused multiply-add
 * (-ffp-contract=off), so every variant gives the same bits. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define LFI_UVLM_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define LFI_UVLM_CLONES
#endif

/* v[p] += induced velocity of segments s at points p, for points [p0, p1). */
LFI_UVLM_CLONES static void induce_range(const segs *s, int p0, int p1, const double *restrict px,
                                         const double *restrict py, const double *restrict pz,
                                         double *restrict vx, double *restrict vy,
                                         double *restrict vz)
{
    for (int k = 0; k < s->n; k++) {
        const double Ax = s->ax[k], Ay = s->ay[k], Az = s->az[k];
        const double Bx = s->bx[k], By = s->by[k], Bz = s->bz[k];
        const double G = s->g[k] * PI4_INV, off = s->rc2[k] * s->r0sq[k];
        for (int p = p0; p < p1; p++) {
            const double r1x = px[p] - Ax, r1y = py[p] - Ay, r1z = pz[p] - Az;
            const double r2x = px[p] - Bx, r2y = py[p] - By, r2z = pz[p] - Bz;
            const double cx = r1y * r2z - r1z * r2y;
            const double cy = r1z * r2x - r1x * r2z;
            const double cz = r1x * r2y - r1y * r2x;
            const double n1 = sqrt(r1x * r1x + r1y * r1y + r1z * r1z);
            const double n2 = sqrt(r2x * r2x + r2y * r2y + r2z * r2z);
            const double d = n1 * n2 * (n1 * n2 + (r1x * r2x + r1y * r2y + r1z * r2z)) + off;
            /* d = 0 only where r1 x r2 = 0 (on the segment's line, no core): then 0 */
            const double f = G * (n1 + n2) / (d + 1e-300);
            vx[p] += f * cx;
            vy[p] += f * cy;
            vz[p] += f * cz;
        }
    }
}

/* The term segment k adds at point (x, y, z) in induce_range (the same operations). */
static void seg_term(const segs *s, int k, double x, double y, double z, double *v)
{
    double px[1] = {x}, py[1] = {y}, pz[1] = {z}, vx[1] = {0}, vy[1] = {0}, vz[1] = {0};
    segs one = *s;
    one.ax += k;
    one.ay += k;
    one.az += k;
    one.bx += k;
    one.by += k;
    one.bz += k;
    one.g += k;
    one.rc2 += k;
    one.r0sq += k;
    one.n = 1;
    induce_range(&one, 0, 1, px, py, pz, vx, vy, vz);
    v[0] = vx[0];
    v[1] = vy[0];
    v[2] = vz[0];
}

/* v = induced velocity of @p s at the np points (v zeroed first), threads over chunks. */
static void induce(const lfi_aero_uvlm *u, const segs *s, int np, const double *px,
                   const double *py, const double *pz, double *vx, double *vy, double *vz)
{
    memset(vx, 0, sizeof(double) * (size_t)np);
    memset(vy, 0, sizeof(double) * (size_t)np);
    memset(vz, 0, sizeof(double) * (size_t)np);
    const int nchunk = (np + CHUNK - 1) / CHUNK;
#pragma omp parallel for num_threads(u->o.threads) schedule(static) if (u->o.threads > 1)
    for (int c = 0; c < nchunk; c++) {
        const int p0 = c * CHUNK, p1 = p0 + CHUNK < np ? p0 + CHUNK : np;
        induce_range(s, p0, p1, px, py, pz, vx, vy, vz);
    }
}

/* ---- creation --------------------------------------------------------------- */

void lfi_aero_uvlm_free(lfi_aero_uvlm *u)
{
    if (!u) {
        return;
    }
    free(u->eta);
    free(u->rv);
    free(u->cp);
    free(u->G);
    free(u->wv);
    free(u->gw);
    free(u->A);
    free(u->piv);
    free(u->px);
    segs_free(&u->sw);
    segs_free(&u->sl);
    free(u);
}

static lf_status check_opts(const lfi_aero_uvlm_opts *o, lf_error *err)
{
    if (o->nc < 1 || o->nc > 64) {
        return lf_error_set(err, LF_EINVAL, "uvlm.chordwise_panels = %d must be in [1, 64]", o->nc);
    }
    if (o->ns < 1 || o->ns > 200) {
        return lf_error_set(err, LF_EINVAL, "uvlm.spanwise_panels = %d must be in [1, 200]", o->ns);
    }
    if (!(o->fw >= 0 && o->fw <= 1)) {
        return lf_error_set(err, LF_EINVAL, "uvlm.te_offset = %g must be in [0, 1]", o->fw);
    }
    if (!(o->rho > 0) || !isfinite(o->rho)) {
        return lf_error_set(err, LF_EINVAL, "density = %g kg/m^3 must be > 0", o->rho);
    }
    if (!(o->bound_core_m >= 0) || !(o->wake_core_m >= 0) || !isfinite(o->bound_core_m) ||
        !isfinite(o->wake_core_m)) {
        return lf_error_set(err, LF_EINVAL,
                            "vortex core radii (bound %g m, wake %g m) must be finite and >= 0",
                            o->bound_core_m, o->wake_core_m);
    }
    if (o->max_rows < 0 || o->threads < 1 || o->threads > 256) {
        return lf_error_set(err, LF_EINVAL,
                            "uvlm.max_wake_rows = %d must be >= 0 and uvlm.threads = %d in "
                            "[1, 256]",
                            o->max_rows, o->threads);
    }
    return LF_OK;
}

lf_status lfi_aero_uvlm_create(const lfi_aero_uvlm_opts *o, int max_steps, lfi_aero_uvlm **out,
                               lf_error *err)
{
    *out = NULL;
    lf_status st = check_opts(o, err);
    if (st != LF_OK) {
        return st;
    }
    if (max_steps < 1 || max_steps > 10000000) {
        return lf_error_set(err, LF_EINVAL, "UVLM: %d time steps must be in [1, 1e7]", max_steps);
    }
    lfi_aero_uvlm *u = calloc(1, sizeof *u);
    if (!u) {
        return lf_error_set(err, LF_ENOMEM, "UVLM: out of memory");
    }
    u->o = *o;
    u->max_steps = max_steps;
    u->nc = o->nc;
    u->ns = o->ns;
    u->N = o->nc * o->ns;
    u->nv = o->ns + 1;
    u->cap_rows = o->max_rows > 0 && o->max_rows < max_steps ? o->max_rows : max_steps;
    const size_t N = (size_t)u->N, nv = (size_t)u->nv, nc = (size_t)u->nc, ns = (size_t)u->ns;
    const size_t wrows = (size_t)u->cap_rows + 1;
    u->eta = malloc(sizeof(double) * nv);
    u->rv = malloc(sizeof(double) * ((nc + 1) * nv * 6 + nv * 3));
    u->cp = malloc(sizeof(double) * N * 10);
    u->G = calloc(N * 2, sizeof(double));
    u->wv = malloc(sizeof(double) * wrows * nv * 6);
    u->gw = calloc(wrows * ns, sizeof(double));
    u->A = malloc(sizeof(double) * (N * N + N));
    u->piv = malloc(sizeof(int) * N);
    /* segments: bound (nc + 1) ns spanwise + nc nv chordwise, wake wrows ns + cap_rows nv */
    const size_t nb = (nc + 1) * ns + nc * nv, nw = wrows * ns + (size_t)u->cap_rows * nv;
    /* points: collocation N, loads (nc + 1) ns + nc nv, wake vertices wrows nv */
    u->pcap = (int)(N + nb + wrows * nv);
    u->px = malloc(sizeof(double) * (size_t)u->pcap * 6);
    int ok = u->eta && u->rv && u->cp && u->G && u->wv && u->gw && u->A && u->piv && u->px;
    ok = ok && segs_alloc(&u->sw, (int)(2 * nw)) && segs_alloc(&u->sl, (int)(2 * (nb + nw)));
    if (!ok) {
        lfi_aero_uvlm_free(u);
        return lf_error_set(err, LF_ENOMEM, "UVLM: out of memory for %d panels and %d wake rows",
                            (int)N, u->cap_rows);
    }
    u->rvv = u->rv + (nc + 1) * nv * 3;
    u->te = u->rv + (nc + 1) * nv * 6;
    u->cn = u->cp + N * 3;
    u->cv = u->cp + N * 6;
    u->ca = u->cp + N * 9;
    u->Gold = u->G + N;
    u->wvel = u->wv + wrows * nv * 3;
    u->rhs = u->A + N * N;
    u->py = u->px + u->pcap;
    u->pz = u->py + u->pcap;
    u->vx = u->pz + u->pcap;
    u->vy = u->vx + u->pcap;
    u->vz = u->vy + u->pcap;
    for (int j = 0; j <= u->ns; j++) {
        u->eta[j] = o->cosine ? sin(LFI_AERO_PI * j / (2.0 * u->ns)) : (double)j / u->ns;
    }
    u->eta[u->ns] = 1.0;
    *out = u;
    return LF_OK;
}

int lfi_aero_uvlm_wake_rows(const lfi_aero_uvlm *u)
{
    return u->R;
}

const double *lfi_aero_uvlm_gamma(const lfi_aero_uvlm *u)
{
    return u->G;
}

double lfi_aero_uvlm_evals(const lfi_aero_uvlm *u)
{
    return u->evals;
}

/* ---- geometry --------------------------------------------------------------- */

#define RV(u, i, j) ((u)->rv + 3 * ((size_t)(i) * (u)->nv + (size_t)(j)))
#define RVV(u, i, j) ((u)->rvv + 3 * ((size_t)(i) * (u)->nv + (size_t)(j)))
#define WV(u, r, j) ((u)->wv + 3 * ((size_t)(r) * (u)->nv + (size_t)(j)))
#define WVEL(u, r, j) ((u)->wvel + 3 * ((size_t)(r) * (u)->nv + (size_t)(j)))
#define GW(u, r, j) ((u)->gw[(size_t)(r) * (u)->ns + (size_t)(j)])

/* Ring vertices, collocation points, normals, areas and velocities at t; the trailing-edge
 * back legs te_len (m) along the relative flow behind the trailing edge when te_len >= 0,
 * else -te_len along vinf's direction (the steady lattice's far ring is added separately). */
static lf_status geometry(lfi_aero_uvlm *u, lfi_aero_uvlm_surf_fn f, void *ctx, double t,
                          double dtoff, const double *vinf, lf_error *err)
{
    const int nc = u->nc, ns = u->ns;
    for (int i = 0; i < nc; i++) {
        const double xi = (i + 0.25) / nc;
        for (int j = 0; j <= ns; j++) {
            f(ctx, t, xi, u->eta[j], RV(u, i, j), RVV(u, i, j));
        }
    }
    for (int j = 0; j <= ns; j++) {
        double p[3], v[3];
        f(ctx, t, 1.0, u->eta[j], p, v);
        double *q = RV(u, nc, j), *qv = RVV(u, nc, j);
        memcpy(u->te + 3 * j, p, sizeof p);
        for (int d = 0; d < 3; d++) {
            q[d] = p[d] + u->o.fw * (vinf[d] - v[d]) * dtoff;
            qv[d] = v[d];
        }
    }
    for (int i = 0; i < nc; i++) {
        for (int j = 0; j < ns; j++) {
            const int k = i * ns + j;
            double fl[3], fr[3], br[3], bl[3], vfl[3], vfr[3], vbr[3], vbl[3], d1[3], d2[3], n[3];
            f(ctx, t, (double)i / nc, u->eta[j], fl, vfl);
            f(ctx, t, (double)i / nc, u->eta[j + 1], fr, vfr);
            f(ctx, t, (double)(i + 1) / nc, u->eta[j + 1], br, vbr);
            f(ctx, t, (double)(i + 1) / nc, u->eta[j], bl, vbl);
            for (int d = 0; d < 3; d++) {
                d1[d] = br[d] - fl[d];
                d2[d] = fr[d] - bl[d];
            }
            cross3(d1, d2, n);
            const double nn = sqrt(dot3(n, n));
            if (!(nn > 0) || !isfinite(nn)) {
                return lf_error_set(err, LF_EINVAL,
                                    "UVLM: panel (%d, %d) has no area at t = %g s (|n| = %g): "
                                    "the surface is degenerate",
                                    i, j, t, nn);
            }
            u->ca[k] = 0.5 * nn;
            for (int d = 0; d < 3; d++) {
                u->cn[3 * k + d] = n[d] / nn;
            }
            /* 3/4 chord, mid-span of the panel's bilinear surface (on the ring's plane even
             * where the chord changes fast, as at an elliptical tip) */
            for (int d = 0; d < 3; d++) {
                u->cp[3 * k + d] =
                    0.5 * ((0.25 * fl[d] + 0.75 * bl[d]) + (0.25 * fr[d] + 0.75 * br[d]));
                u->cv[3 * k + d] =
                    0.5 * ((0.25 * vfl[d] + 0.75 * vbl[d]) + (0.25 * vfr[d] + 0.75 * vbr[d]));
            }
        }
    }
    return LF_OK;
}

/* ---- linear algebra --------------------------------------------------------- */

/* LU with partial pivoting of the n x n row-major A in place; LF_ESINGULAR on a zero pivot. */
static lf_status lu_factor(int n, double *A, int *piv, lf_error *err)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        double m = fabs(A[(size_t)k * n + k]);
        for (int i = k + 1; i < n; i++) {
            const double a = fabs(A[(size_t)i * n + k]);
            if (a > m) {
                m = a;
                p = i;
            }
        }
        piv[k] = p;
        if (!(m > 0) || !isfinite(m)) {
            return lf_error_set(err, LF_ESINGULAR,
                                "UVLM: the influence matrix is singular (pivot %d = %g)", k, m);
        }
        if (p != k) {
            for (int j = 0; j < n; j++) {
                const double tmp = A[(size_t)k * n + j];
                A[(size_t)k * n + j] = A[(size_t)p * n + j];
                A[(size_t)p * n + j] = tmp;
            }
        }
        const double inv = 1.0 / A[(size_t)k * n + k];
        for (int i = k + 1; i < n; i++) {
            double *ri = A + (size_t)i * n;
            const double *rk = A + (size_t)k * n;
            const double l = ri[k] * inv;
            ri[k] = l;
            for (int j = k + 1; j < n; j++) {
                ri[j] -= l * rk[j];
            }
        }
    }
    return LF_OK;
}

static void lu_solve(int n, const double *A, const int *piv, double *b)
{
    for (int k = 0; k < n; k++) {
        const int p = piv[k];
        if (p != k) {
            const double tmp = b[k];
            b[k] = b[p];
            b[p] = tmp;
        }
    }
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int j = 0; j < i; j++) {
            s -= A[(size_t)i * n + j] * b[j];
        }
        b[i] = s;
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < n; j++) {
            s -= A[(size_t)i * n + j] * b[j];
        }
        b[i] = s / A[(size_t)i * n + i];
    }
}

/* ---- influence matrix ------------------------------------------------------- */

/* a_kl += normal velocity at collocation point k of the ring (c0 c1 c2 c3) of unit strength. */
static void add_ring_column(const lfi_aero_uvlm *u, segs *tmp, const double *c0, const double *c1,
                            const double *c2, const double *c3, double rc, int l, double *vx,
                            double *vy, double *vz)
{
    const int N = u->N;
    tmp->n = 0;
    seg_add(tmp, c0, c1, 1.0, rc);
    seg_add(tmp, c1, c2, 1.0, rc);
    seg_add(tmp, c2, c3, 1.0, rc);
    seg_add(tmp, c3, c0, 1.0, rc);
    memset(vx, 0, sizeof(double) * (size_t)N);
    memset(vy, 0, sizeof(double) * (size_t)N);
    memset(vz, 0, sizeof(double) * (size_t)N);
    induce_range(tmp, 0, N, u->px, u->py, u->pz, vx, vy, vz);
    for (int k = 0; k < N; k++) {
        const double *n = u->cn + 3 * k;
        u->A[(size_t)k * N + l] += vx[k] * n[0] + vy[k] * n[1] + vz[k] * n[2];
    }
}

/* The bound rings' influence matrix; with @p far (steady lattice) the trailing-edge rings also
 * get their far wake ring (front = the back leg, back = far along vinf). */
static lf_status build_aic(lfi_aero_uvlm *u, const double *far, lf_error *err)
{
    const int N = u->N, nc = u->nc, ns = u->ns;
    for (int k = 0; k < N; k++) {
        u->px[k] = u->cp[3 * k];
        u->py[k] = u->cp[3 * k + 1];
        u->pz[k] = u->cp[3 * k + 2];
    }
    memset(u->A, 0, sizeof(double) * (size_t)N * N);
    int fail = 0;
#pragma omp parallel num_threads(u->o.threads) if (u->o.threads > 1)
    {
        double sm[8 * 9];
        segs tmp = {0,       8,       sm,      sm + 8,  sm + 16, sm + 24,
                    sm + 32, sm + 40, sm + 48, sm + 56, sm + 64};
        double *buf = malloc(sizeof(double) * 3 * (size_t)N);
        if (!buf) {
#pragma omp atomic write
            fail = 1;
        }
#pragma omp for schedule(static)
        for (int l = 0; l < N; l++) {
            if (!buf) {
                continue;
            }
            const int i = l / ns, j = l % ns;
            const double rc = u->o.bound_core_m;
            add_ring_column(u, &tmp, RV(u, i, j), RV(u, i, j + 1), RV(u, i + 1, j + 1),
                            RV(u, i + 1, j), rc, l, buf, buf + N, buf + 2 * N);
            if (far && i == nc - 1) {
                const double *a = RV(u, nc, j), *b = RV(u, nc, j + 1);
                double fa[3], fb[3];
                for (int d = 0; d < 3; d++) {
                    fa[d] = a[d] + far[d];
                    fb[d] = b[d] + far[d];
                }
                add_ring_column(u, &tmp, a, b, fb, fa, u->o.bound_core_m, l, buf, buf + N,
                                buf + 2 * N);
            }
        }
        free(buf);
    }
    if (fail) {
        return lf_error_set(err, LF_ENOMEM, "UVLM: out of memory for the influence matrix");
    }
    u->evals += 8.0 * N * N * (far ? 1.0 + 1.0 / nc : 1.0);
    return lu_factor(N, u->A, u->piv, err);
}

/* ---- segment lists ---------------------------------------------------------- */

/* Wake segments: spanwise rows r = r0..R (net gw[r] - gw[r-1], gw[-1] = gw[R] = 0, plus
 * extra[j] on row 0 when r0 = 0: minus the trailing-edge ring strength for the loads list) and
 * the chordwise legs of rings 0..R-1. */
static void wake_segs(const lfi_aero_uvlm *u, segs *s, const double *te_minus)
{
    const int ns = u->ns, R = u->R;
    /* the newest ring keeps the bound core: its front legs lie on the trailing-edge back legs
     * and must cancel them exactly where the strengths are equal (a core there would leave a
     * fraction 2 rc^2 / h^2 of the shed legs' velocity at distance h, spec P-U2) */
    const double rw = u->o.wake_core_m, rb = u->o.bound_core_m;
    if (R == 0) {
        return;
    }
    for (int r = te_minus ? 1 : 0; r <= R; r++) {
        for (int j = 0; j < ns; j++) {
            const double g = (r < R ? GW(u, r, j) : 0) - (r > 0 ? GW(u, r - 1, j) : 0);
            seg_add(s, WV(u, r, j), WV(u, r, j + 1), g, r <= 1 ? rb : rw);
        }
    }
    for (int r = 0; r < R; r++) {
        for (int j = 0; j <= ns; j++) {
            const double g = (j > 0 ? GW(u, r, j - 1) : 0) - (j < ns ? GW(u, r, j) : 0);
            seg_add(s, WV(u, r, j), WV(u, r + 1, j), g, r == 0 ? rb : rw);
        }
    }
}

/* Bound segments in a fixed order: spanwise rows 0..nc (row nc: the trailing-edge back legs
 * with the newest wake ring's front legs, net gte[j] - G_TE), then chordwise legs column by
 * column, ring row by ring row. */
static void bound_segs(const lfi_aero_uvlm *u, segs *s, const double *gte)
{
    const int nc = u->nc, ns = u->ns;
    const double *G = u->G, rc = u->o.bound_core_m;
    for (int i = 0; i <= nc; i++) {
        for (int j = 0; j < ns; j++) {
            const double gf = i < nc ? G[i * ns + j] : (gte ? gte[j] : 0);
            const double gb = i > 0 ? G[(i - 1) * ns + j] : 0;
            seg_add(s, RV(u, i, j), RV(u, i, j + 1), gf - gb, rc);
        }
    }
    for (int i = 0; i < nc; i++) {
        for (int j = 0; j <= ns; j++) {
            const double g = (j > 0 ? G[i * ns + j - 1] : 0) - (j < ns ? G[i * ns + j] : 0);
            seg_add(s, RV(u, i, j), RV(u, i + 1, j), g, rc);
        }
    }
}

/* ---- loads ------------------------------------------------------------------ */

/* Joukowski force on every bound segment (midpoint velocity: free stream + every induced
 * velocity - the body's) and the dGamma/dt term (inv_dt > 0), summed per column. */
static void loads(lfi_aero_uvlm *u, const double *vinf, double inv_dt, lfi_aero_uvlm_loads *out,
                  double *colJ, double *colU)
{
    const int nc = u->nc, ns = u->ns, N = u->N;
    const double rho = u->o.rho;
    /* midpoints of the bound segments, in bound_segs' order (the first entries of sl) */
    const int nsp = (nc + 1) * ns, nb = nsp + nc * (ns + 1);
    int p = 0;
    for (int i = 0; i <= nc; i++) {
        for (int j = 0; j < ns; j++, p++) {
            const double *a = RV(u, i, j), *b = RV(u, i, j + 1);
            u->px[p] = 0.5 * (a[0] + b[0]);
            u->py[p] = 0.5 * (a[1] + b[1]);
            u->pz[p] = 0.5 * (a[2] + b[2]);
        }
    }
    for (int i = 0; i < nc; i++) {
        for (int j = 0; j <= ns; j++, p++) {
            const double *a = RV(u, i, j), *b = RV(u, i + 1, j);
            u->px[p] = 0.5 * (a[0] + b[0]);
            u->py[p] = 0.5 * (a[1] + b[1]);
            u->pz[p] = 0.5 * (a[2] + b[2]);
        }
    }
    induce(u, &u->sl, nb, u->px, u->py, u->pz, u->vx, u->vy, u->vz);
    u->evals += (double)nb * u->sl.n;
    /* a segment induces nothing on itself: its term at its own midpoint is rounding noise
     * divided by the core, removed */
    for (p = 0; p < nb; p++) {
        double v[3];
        seg_term(&u->sl, 2 * p, u->px[p], u->py[p], u->pz[p], v);
        u->vx[p] -= v[0];
        u->vy[p] -= v[1];
        u->vz[p] -= v[2];
    }
    memset(out, 0, sizeof *out);
    if (colJ) {
        memset(colJ, 0, sizeof(double) * 3 * (size_t)ns);
    }
    if (colU) {
        memset(colU, 0, sizeof(double) * 3 * (size_t)ns);
    }
    for (p = 0; p < nb; p++) {
        int i, j, ja, jb;
        const double *a, *b, *va, *vb;
        if (p < nsp) {
            i = p / ns;
            j = p % ns;
            a = RV(u, i, j);
            b = RV(u, i, j + 1);
            va = RVV(u, i, j);
            vb = RVV(u, i, j + 1);
            ja = jb = j;
        } else {
            i = (p - nsp) / (ns + 1);
            j = (p - nsp) % (ns + 1);
            a = RV(u, i, j);
            b = RV(u, i + 1, j);
            va = RVV(u, i, j);
            vb = RVV(u, i + 1, j);
            ja = j - 1;
            jb = j < ns ? j : -1;
        }
        const double g = u->sl.g[2 * p]; /* the unmirrored copy's net strength */
        double l[3], V[3], vbm[3], F[3], r[3], m[3];
        for (int d = 0; d < 3; d++) {
            l[d] = b[d] - a[d];
            vbm[d] = 0.5 * (va[d] + vb[d]);
        }
        V[0] = vinf[0] + u->vx[p] - vbm[0];
        V[1] = vinf[1] + u->vy[p] - vbm[1];
        V[2] = vinf[2] + u->vz[p] - vbm[2];
        cross3(V, l, F);
        for (int d = 0; d < 3; d++) {
            F[d] *= rho * g;
            out->F[d] += F[d];
        }
        /* application point: the midpoint, with the shed legs' ends (row nc) moved onto the
         * trailing edge, where their force acts on the wing (and where their velocity is) */
        const double *ea = a, *eb = b;
        if (p < nsp && i == nc) {
            ea = u->te + 3 * j;
            eb = u->te + 3 * (j + 1);
        } else if (p >= nsp && i == nc - 1) {
            eb = u->te + 3 * j;
        }
        for (int d = 0; d < 3; d++) {
            r[d] = 0.5 * (ea[d] + eb[d]);
        }
        cross3(r, F, m);
        for (int d = 0; d < 3; d++) {
            out->M[d] += m[d];
        }
        out->P -= dot3(F, vbm);
        if (colJ) {
            const double w = (ja >= 0 && jb >= 0 && ja != jb) ? 0.5 : 1.0;
            for (int d = 0; d < 3; d++) {
                if (ja >= 0) {
                    colJ[3 * ja + d] += w * F[d];
                }
                if (jb >= 0 && jb != ja) {
                    colJ[3 * jb + d] += w * F[d];
                }
            }
        }
    }
    if (inv_dt > 0) {
        for (int k = 0; k < N; k++) {
            const double s = rho * u->ca[k] * (u->G[k] - u->Gold[k]) * inv_dt;
            double F[3], m[3];
            for (int d = 0; d < 3; d++) {
                F[d] = s * u->cn[3 * k + d];
                out->F[d] += F[d];
            }
            cross3(u->cp + 3 * k, F, m);
            for (int d = 0; d < 3; d++) {
                out->M[d] += m[d];
            }
            out->P -= dot3(F, u->cv + 3 * k);
            if (colU) {
                for (int d = 0; d < 3; d++) {
                    colU[3 * (k % ns) + d] += F[d];
                }
            }
        }
    }
}

/* ---- the time step ---------------------------------------------------------- */

lf_status lfi_aero_uvlm_step(lfi_aero_uvlm *u, lfi_aero_uvlm_surf_fn f, void *ctx, double t,
                             double dt, const double vinf[3], lfi_aero_uvlm_loads *out,
                             double *colJ, double *colU, lf_error *err)
{
    const int nc = u->nc, ns = u->ns, N = u->N, nv = u->nv;
    if (!(dt > 0) || !isfinite(dt) || !isfinite(t)) {
        return lf_error_set(err, LF_EINVAL, "UVLM: time step dt = %g s at t = %g s must be > 0", dt,
                            t);
    }
    if (u->steps >= u->max_steps) {
        return lf_error_set(err, LF_EINVAL, "UVLM: more steps than the %d the solver was made for",
                            u->max_steps);
    }
    u->evals = 0;
    lf_status st = geometry(u, f, ctx, t, dt, vinf, err);
    if (st != LF_OK) {
        return st;
    }
    /* the newest wake row follows the trailing-edge back legs (re-set, never convected) */
    memcpy(WV(u, 0, 0), RV(u, nc, 0), sizeof(double) * 3 * (size_t)nv);
    st = build_aic(u, NULL, err);
    if (st != LF_OK) {
        return st;
    }
    /* right-hand side: -(vinf - V_body + v_wake) . n */
    u->sw.n = 0;
    wake_segs(u, &u->sw, NULL);
    induce(u, &u->sw, N, u->px, u->py, u->pz, u->vx, u->vy, u->vz);
    u->evals += (double)N * u->sw.n;
    for (int k = 0; k < N; k++) {
        const double *n = u->cn + 3 * k, *vb = u->cv + 3 * k;
        u->rhs[k] = -((vinf[0] - vb[0] + u->vx[k]) * n[0] + (vinf[1] - vb[1] + u->vy[k]) * n[1] +
                      (vinf[2] - vb[2] + u->vz[k]) * n[2]);
    }
    memcpy(u->Gold, u->G, sizeof(double) * (size_t)N);
    memcpy(u->G, u->rhs, sizeof(double) * (size_t)N);
    lu_solve(N, u->A, u->piv, u->G);
    /* loads: every segment with its net strength */
    double gte[LF_WING_MAX_STRIPS];
    for (int j = 0; j < ns; j++) {
        gte[j] = u->R > 0 ? GW(u, 0, j) : 0;
    }
    u->sl.n = 0;
    bound_segs(u, &u->sl, gte);
    wake_segs(u, &u->sl, gte);
    loads(u, vinf, 1.0 / dt, out, colJ, colU);
    for (int k = 0; k < N; k++) {
        if (!isfinite(u->G[k])) {
            return lf_error_set(err, LF_EINVAL, "UVLM: circulation of panel %d is %g at t = %g s",
                                k, u->G[k], t);
        }
    }
    /* wake: velocities of its vertices rows 0..R, convect, shift by one row, shed */
    const int R = u->R, nwv = (R + 1) * nv;
    if (u->o.free_wake) {
        for (int q = 0; q < nwv; q++) {
            u->px[q] = u->wv[3 * q];
            u->py[q] = u->wv[3 * q + 1];
            u->pz[q] = u->wv[3 * q + 2];
        }
        induce(u, &u->sl, nwv, u->px, u->py, u->pz, u->vx, u->vy, u->vz);
        u->evals += (double)nwv * u->sl.n;
    }
    for (int q = 0; q < nwv; q++) {
        double *w = u->wv + 3 * q;
        const double ix = u->o.free_wake ? u->vx[q] : 0, iy = u->o.free_wake ? u->vy[q] : 0,
                     iz = u->o.free_wake ? u->vz[q] : 0;
        w[0] += (vinf[0] + ix) * dt;
        w[1] += (vinf[1] + iy) * dt;
        w[2] += (vinf[2] + iz) * dt;
    }
    int Rn = R + 1 > u->cap_rows ? u->cap_rows : R + 1;
    /* rows 0..Rn-1 of the old wake become rows 1..Rn */
    memmove(WV(u, 1, 0), WV(u, 0, 0), sizeof(double) * 3 * (size_t)Rn * nv);
    memmove(&GW(u, 1, 0), &GW(u, 0, 0), sizeof(double) * (size_t)(Rn - 1) * ns);
    for (int j = 0; j < ns; j++) {
        GW(u, 0, j) = u->G[(nc - 1) * ns + j];
    }
    u->R = Rn;
    u->steps++;
    return LF_OK;
}

/* ---- the steady lattice ----------------------------------------------------- */

lf_status lfi_aero_uvlm_steady(const lfi_aero_uvlm_opts *o, lfi_aero_uvlm_surf_fn f, void *ctx,
                               double t, const double vinf[3], lfi_aero_uvlm_loads *out,
                               double *colJ, lf_error *err)
{
    lfi_aero_uvlm *u = NULL;
    lf_status st = lfi_aero_uvlm_create(o, 1, &u, err);
    if (st != LF_OK) {
        return st;
    }
    const double V = sqrt(dot3(vinf, vinf));
    if (!(V > 0)) {
        lfi_aero_uvlm_free(u);
        return lf_error_set(err, LF_EINVAL, "steady UVLM: the free stream |V| = %g m/s must be > 0",
                            V);
    }
    /* trailing-edge back legs a quarter panel behind the trailing edge (dt = dc / V) */
    double p0[3], p1[3], v[3], tip[3];
    f(ctx, t, 0, 0, p0, v);
    f(ctx, t, 1, 0, p1, v);
    f(ctx, t, 1, 1, tip, v);
    const double dc = sqrt((p1[0] - p0[0]) * (p1[0] - p0[0]) + (p1[1] - p0[1]) * (p1[1] - p0[1]) +
                           (p1[2] - p0[2]) * (p1[2] - p0[2])) /
                      o->nc;
    st = geometry(u, f, ctx, t, dc / V, vinf, err);
    double far[3];
    const double L = 1e4 * fmax(sqrt(dot3(tip, tip)), dc * o->nc);
    for (int d = 0; d < 3; d++) {
        far[d] = L * vinf[d] / V;
    }
    if (st == LF_OK) {
        st = build_aic(u, far, err);
    }
    if (st != LF_OK) {
        lfi_aero_uvlm_free(u);
        return st;
    }
    const int N = u->N, ns = u->ns, nc = u->nc, nv = u->nv;
    for (int k = 0; k < N; k++) {
        const double *n = u->cn + 3 * k, *vb = u->cv + 3 * k;
        u->G[k] = -((vinf[0] - vb[0]) * n[0] + (vinf[1] - vb[1]) * n[1] + (vinf[2] - vb[2]) * n[2]);
    }
    lu_solve(N, u->A, u->piv, u->G);
    /* the far rings as a one-row wake of the trailing-edge strengths */
    u->R = 1;
    for (int j = 0; j < nv; j++) {
        for (int d = 0; d < 3; d++) {
            WV(u, 0, j)[d] = RV(u, nc, j)[d];
            WV(u, 1, j)[d] = RV(u, nc, j)[d] + far[d];
        }
    }
    double gte[LF_WING_MAX_STRIPS];
    for (int j = 0; j < ns; j++) {
        GW(u, 0, j) = u->G[(nc - 1) * ns + j];
        gte[j] = GW(u, 0, j);
    }
    u->sl.n = 0;
    bound_segs(u, &u->sl, gte);
    wake_segs(u, &u->sl, gte);
    loads(u, vinf, 0, out, colJ, NULL);
    lfi_aero_uvlm_free(u);
    return LF_OK;
}

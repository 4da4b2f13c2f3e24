/* SPDX-License-Identifier: MIT */
/* The vortex-lattice wing on lf_wing's kinematics (`leapflap aero` with wing.model = uvlm) and
 * Scherer's finite-wing case (docs/aero.md "Vortex-lattice wing").
 *
 * Surface of the right wing in frame W (x aft, y right, z up; origin at the hinge): span
 * station y = eta b/2 with chord c(y) of the planform; the flapping-axis line (x = 0 in the
 * flapping-axis frame F) crosses the chord axis_chord_frac c aft of its leading edge; the chord
 * is pitched nose-up by phi = mean_pitch + theta_w(y, t) about that point, the wing rotated by
 * the flapping angle beta (wing-up +) about the axis, the axis pitched nose-up by theta_a
 * relative to the free stream V_inf = (U, 0, 0). Velocities are analytic (lf_wing_flap's beta
 * and its rate, the twist rate). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aero/uvlm_internal.h"

/* ---- the keys ----------------------------------------------------------------- */

lf_status lfi_aero_uvlm_validate(const lf_wing_def *wd, lf_error *err)
{
    if (wd->model != LF_WING_MODEL_MST && wd->model != LF_WING_MODEL_UVLM) {
        return lf_error_set(err, LF_EINVAL, "wing.model = %d is not one of mst (0), uvlm (1)",
                            wd->model);
    }
    if (wd->model == LF_WING_MODEL_MST) {
        return LF_OK;
    }
    const lf_uvlm_def *u = &wd->uvlm;
    if (wd->planform == LF_PLANFORM_STRIPS) {
        return lf_error_set(err, LF_EINVAL,
                            "wing.planform = strips has no chord between the strips: with "
                            "wing.model = uvlm use elliptical, rectangular, tapered or table");
    }
    if (u->chordwise_panels < 1 || u->chordwise_panels > 64) {
        return lf_error_set(err, LF_EINVAL, "uvlm.chordwise_panels = %d must be in [1, 64]",
                            u->chordwise_panels);
    }
    if (u->spanwise_panels < 1 || u->spanwise_panels > LF_WING_MAX_STRIPS) {
        return lf_error_set(err, LF_EINVAL, "uvlm.spanwise_panels = %d must be in [1, %d]",
                            u->spanwise_panels, LF_WING_MAX_STRIPS);
    }
    if (u->spacing < 0 || u->spacing > 1 || u->wake < 0 || u->wake > 1) {
        return lf_error_set(err, LF_EINVAL,
                            "uvlm.spacing = %d (cosine 0, uniform 1) and uvlm.wake = %d "
                            "(prescribed 0, free 1) must be one of their choices",
                            u->spacing, u->wake);
    }
    if (!(u->wake_length_chords >= 0 && u->wake_length_chords <= 1e6) || u->max_wake_rows < 0) {
        return lf_error_set(err, LF_EINVAL,
                            "uvlm.wake_length_chords = %g must be in [0, 1e6] and "
                            "uvlm.max_wake_rows = %d >= 0",
                            u->wake_length_chords, u->max_wake_rows);
    }
    if (!(u->te_offset >= 0 && u->te_offset <= 1) ||
        !(u->wake_core_chords >= 0 && u->wake_core_chords <= 1)) {
        return lf_error_set(err, LF_EINVAL,
                            "uvlm.te_offset = %g and uvlm.wake_core_chords = %g must be in [0, 1]",
                            u->te_offset, u->wake_core_chords);
    }
    if (u->threads < 1 || u->threads > 256) {
        return lf_error_set(err, LF_EINVAL, "uvlm.threads = %d must be in [1, 256]", u->threads);
    }
    return LF_OK;
}

void lfi_aero_uvlm_opts_from_def(const lf_wing *w, lfi_aero_uvlm_opts *o)
{
    const lf_uvlm_def *u = &w->def.uvlm;
    memset(o, 0, sizeof *o);
    o->nc = u->chordwise_panels;
    o->ns = u->spanwise_panels;
    o->cosine = u->spacing == 0;
    o->fw = u->te_offset;
    o->rho = w->air.density_kg_m3;
    o->bound_core_m = 1e-6 * w->info.mean_chord_m;
    o->wake_core_m = u->wake_core_chords * w->info.mean_chord_m;
    o->max_rows = u->max_wake_rows;
    o->free_wake = u->wake == 1;
    o->threads = u->threads;
}

/* ---- the flapping wing's surface ---------------------------------------------- */

typedef struct wing_surf {
    const lf_wing *w;
    double s, cr, ct, cth, sth; /* half-span, root and tip chord, cos/sin theta_a */
} wing_surf;

static double chord_at(const lf_wing *w, double cr, double ct, double eta)
{
    const lf_wing_def *d = &w->def;
    switch (d->planform) {
    case LF_PLANFORM_ELLIPTICAL: return cr * sqrt(fmax(0.0, 1 - eta * eta));
    case LF_PLANFORM_TABLE: {
        const int m = d->nchords;
        double x = eta * (m - 1);
        int i = (int)floor(x);
        i = i < 0 ? 0 : (i > m - 2 ? m - 2 : i);
        const double f = x - i;
        return d->chord_table_m[i] * (1 - f) + d->chord_table_m[i + 1] * f;
    }
    default: /* rectangular, tapered: linear */ return cr + (ct - cr) * eta;
    }
}

static void wing_surface(void *ctx, double t, double xi, double eta, double p[3], double v[3])
{
    const wing_surf *ws = ctx;
    const lf_wing *w = ws->w;
    const lf_wing_def *d = &w->def;
    double b, bd;
    lf_wing_flap(w, t, 0, &b, &bd, NULL);
    const double om = 2 * LFI_AERO_PI * d->frequency_hz;
    const double y = eta * ws->s, c = chord_at(w, ws->cr, ws->ct, eta);
    const double thw = -d->twist_rad_per_m * y * sin(om * t);
    const double thwd = -d->twist_rad_per_m * y * om * cos(om * t);
    const double phi = d->mean_pitch_rad + thw, cp = cos(phi), sp = sin(phi);
    const double dx = (xi - d->axis_chord_frac) * c; /* aft of the axis point along the chord */
    /* flapping-axis frame F: chord pitched nose-up by phi about the axis point */
    const double xf = dx * cp, zf = -dx * sp, xfd = -dx * sp * thwd, zfd = -dx * cp * thwd;
    /* flap about x_F (wing-up +) */
    const double cb = cos(b), sb = sin(b);
    const double y1 = y * cb - zf * sb, z1 = y * sb + zf * cb;
    const double y1d = -y * sb * bd - zfd * sb - zf * cb * bd;
    const double z1d = y * cb * bd + zfd * cb - zf * sb * bd;
    /* axis pitched nose-up by theta_a (x aft: the aft points go down) */
    p[0] = xf * ws->cth + z1 * ws->sth;
    p[1] = y1;
    p[2] = -xf * ws->sth + z1 * ws->cth;
    v[0] = xfd * ws->cth + z1d * ws->sth;
    v[1] = y1d;
    v[2] = -xfd * ws->sth + z1d * ws->cth;
}

/* ---- `leapflap aero` ----------------------------------------------------------- */

lf_status lfi_aero_uvlm_run(const lf_wing *w, const lf_aero_case_def *c, lf_aero_summary *sum,
                            lf_aero_series *ser, lf_error *err)
{
    if (!(c->speed_m_s > 0)) {
        return lf_error_set(err, LF_EINVAL,
                            "flight.speed_m_s = %g m/s: wing.model = uvlm with a prescribed wake "
                            "needs U > 0 (at U = 0 the wake would stay on the wing)",
                            c->speed_m_s);
    }
    const int n = lf_aero_run_samples(c), spc = c->steps_per_cycle, N = w->n;
    const double f = w->def.frequency_hz, dt = 1.0 / (f * spc), U = c->speed_m_s;
    lfi_aero_uvlm_opts o;
    lfi_aero_uvlm_opts_from_def(w, &o);
    if (w->def.uvlm.wake_length_chords > 0) {
        const double rows = ceil(w->def.uvlm.wake_length_chords * w->info.mean_chord_m / (U * dt));
        const int r = rows < 1 ? 1 : (rows > 1e7 ? 10000000 : (int)rows);
        o.max_rows = o.max_rows > 0 && o.max_rows < r ? o.max_rows : r;
    }
    lfi_aero_uvlm *u = NULL;
    lf_status st = lfi_aero_uvlm_create(&o, n, &u, err);
    if (st != LF_OK) {
        return st;
    }
    const int ns = o.ns;
    double *L = malloc(sizeof(double) * (size_t)n * 4);
    double *col = malloc(sizeof(double) * (size_t)ns * 12);
    if (!L || !col) {
        free(L);
        free(col);
        lfi_aero_uvlm_free(u);
        return lf_error_set(err, LF_ENOMEM, "UVLM: out of memory for %d samples", n);
    }
    double *T = L + n, *P = T + n, *BD = P + n;
    double *colJ = col, *colU = col + 3 * ns, *cn = col + 6 * ns, *ctv = col + 9 * ns;
    wing_surf ws = {w,
                    0.5 * w->def.span_m,
                    w->info.root_chord_m,
                    w->info.tip_chord_m,
                    cos(w->def.theta_a_rad),
                    sin(w->def.theta_a_rad)};
    const double vinf[3] = {U, 0, 0};
    double eta[LF_WING_MAX_STRIPS + 1];
    for (int j = 0; j <= ns; j++) {
        eta[j] = o.cosine ? sin(LFI_AERO_PI * j / (2.0 * ns)) : (double)j / ns;
    }
    eta[ns] = 1;
    for (int j = 0; j < n && st == LF_OK; j++) {
        const double t = j * dt;
        lfi_aero_uvlm_loads ld;
        st = lfi_aero_uvlm_step(u, wing_surface, &ws, t, dt, vinf, &ld, colJ, colU, err);
        if (st != LF_OK) {
            break;
        }
        /* both wings: the mirror half has the same x, z force and pitching moment */
        const double fxb = -2 * ld.F[0], fzb = -2 * ld.F[2];
        const double lift = -fzb, thrust = fxb; /* ab = 0: V_inf along the body axis */
        double beta, bd;
        lf_wing_flap(w, t, 0, &beta, &bd, NULL);
        L[j] = lift;
        T[j] = thrust;
        P[j] = 2 * ld.P;
        BD[j] = bd;
        if (!isfinite(lift) || !isfinite(thrust) || !isfinite(P[j])) {
            st = lf_error_set(err, LF_EINVAL, "UVLM: the loads are not finite at t = %g s", t);
            break;
        }
        if (!ser) {
            continue;
        }
        const double qS = 0.5 * w->air.density_kg_m3 * U * U * w->info.area_m2;
        if (ser->t_s) {
            ser->t_s[j] = t;
        }
        if (ser->lift_N) {
            ser->lift_N[j] = lift;
        }
        if (ser->thrust_N) {
            ser->thrust_N[j] = thrust;
        }
        if (ser->power_W) {
            ser->power_W[j] = P[j];
        }
        if (ser->cl) {
            ser->cl[j] = lift / qS;
        }
        if (ser->ct) {
            ser->ct[j] = thrust / qS;
        }
        if (ser->beta_rad) {
            ser->beta_rad[j] = beta;
        }
        if (ser->attached) {
            for (int i = 0; i < N; i++) {
                ser->attached[(size_t)j * N + i] = 1; /* no separation model */
            }
        }
        if (ser->strips) {
            /* each column's normal (mid-span, mid-chord) and chord direction (toward the TE) */
            for (int k = 0; k < ns; k++) {
                const double em = 0.5 * (eta[k] + eta[k + 1]);
                double p0[3], p1[3], pa[3], pb[3], v[3], d1[3], d2[3];
                wing_surface(&ws, t, 0, em, p0, v);
                wing_surface(&ws, t, 1, em, p1, v);
                wing_surface(&ws, t, 0.5, eta[k], pa, v);
                wing_surface(&ws, t, 0.5, eta[k + 1], pb, v);
                for (int d = 0; d < 3; d++) {
                    d1[d] = p1[d] - p0[d];
                    d2[d] = pb[d] - pa[d];
                }
                const double l1 = sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
                for (int d = 0; d < 3; d++) {
                    ctv[3 * k + d] = l1 > 0 ? d1[d] / l1 : 0;
                }
                /* n = chord x span direction (up for an unflapped wing) */
                double nn[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                                d1[0] * d2[1] - d1[1] * d2[0]};
                const double ln = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
                for (int d = 0; d < 3; d++) {
                    cn[3 * k + d] = ln > 0 ? nn[d] / ln : 0;
                }
            }
            double *row = ser->strips + (size_t)j * 2 * N * LF_STRIP_NCOMP;
            memset(row, 0, sizeof(double) * 2 * (size_t)N * LF_STRIP_NCOMP);
            for (int k = 0; k < ns; k++) {
                const double em = 0.5 * (eta[k] + eta[k + 1]);
                int i = (int)floor(em * N);
                i = i < 0 ? 0 : (i >= N ? N - 1 : i);
                const double *J = colJ + 3 * k, *Uu = colU + 3 * k, *nk = cn + 3 * k,
                             *tk = ctv + 3 * k;
                double *s = row + (size_t)i * LF_STRIP_NCOMP;
                const double jn = J[0] * nk[0] + J[1] * nk[1] + J[2] * nk[2];
                const double un = Uu[0] * nk[0] + Uu[1] * nk[1] + Uu[2] * nk[2];
                const double ft =
                    (J[0] + Uu[0]) * tk[0] + (J[1] + Uu[1]) * tk[1] + (J[2] + Uu[2]) * tk[2];
                s[LF_STRIP_DNC] += jn;
                s[LF_STRIP_DNA] += un;
                s[LF_STRIP_DTS] += -ft;
                s[LF_STRIP_DN] += jn + un;
                s[LF_STRIP_DL] += J[2] + Uu[2];
                s[LF_STRIP_DT] += -(J[0] + Uu[0]);
            }
            memcpy(row + (size_t)N * LF_STRIP_NCOMP, row,
                   sizeof(double) * (size_t)N * LF_STRIP_NCOMP);
        }
    }
    free(col);
    lfi_aero_uvlm_free(u);
    if (st != LF_OK) {
        free(L);
        return st;
    }
    lfi_aero_run_summary(w, c, L, 1.0, sum);
    free(L);
    return LF_OK;
}

/* ---- Scherer's wing -------------------------------------------------------------- */

typedef struct scherer_surf {
    double c, s, h, om, tm, ps, xp;
} scherer_surf;

/* (S1), (S2): heave z = h cos wt (up +), pitch theta = theta_max cos(wt + psi) nose-up about
 * x_p aft of the leading edge. */
static void scherer_surface(void *ctx, double t, double xi, double eta, double p[3], double v[3])
{
    const scherer_surf *x = ctx;
    const double th = x->tm * cos(x->om * t + x->ps), thd = -x->tm * x->om * sin(x->om * t + x->ps);
    const double z = x->h * cos(x->om * t), zd = -x->h * x->om * sin(x->om * t);
    const double d = xi * x->c - x->xp;
    p[0] = x->xp + d * cos(th);
    p[1] = eta * x->s;
    p[2] = z - d * sin(th);
    v[0] = -d * sin(th) * thd;
    v[1] = 0;
    v[2] = zd - d * cos(th) * thd;
}

lf_status lfi_aero_uvlm_scherer_ct(const lfi_aero_uvlm_opts *o, int cycles, int steps_per_cycle,
                                   int n, const double *theta_max_rad, const double *psi_rad,
                                   double *ct_inv, lf_error *err)
{
    const double c = 0.1016, b = 0.3048, U = 3.048, f = 5.0, rho = o->rho;
    if (cycles < 2 || steps_per_cycle < 8) {
        return lf_error_set(err, LF_EINVAL,
                            "Scherer UVLM: %d cycles (>= 2) of %d steps (>= 8) are too few", cycles,
                            steps_per_cycle);
    }
    const int nsteps = cycles * steps_per_cycle;
    const double dt = 1.0 / (f * steps_per_cycle);
    const double vinf[3] = {U, 0, 0};
    for (int m = 0; m < n; m++) {
        scherer_surf x = {c,          b / 2,   0.6 * c, 2 * LFI_AERO_PI * f, theta_max_rad[m],
                          psi_rad[m], 0.75 * c};
        lfi_aero_uvlm *u = NULL;
        lf_status st = lfi_aero_uvlm_create(o, nsteps, &u, err);
        if (st != LF_OK) {
            return st;
        }
        double Fx = 0;
        for (int j = 0; j < nsteps && st == LF_OK; j++) {
            lfi_aero_uvlm_loads ld;
            st = lfi_aero_uvlm_step(u, scherer_surface, &x, j * dt, dt, vinf, &ld, NULL, NULL, err);
            if (j >= nsteps - steps_per_cycle) {
                Fx += 2 * ld.F[0] / steps_per_cycle;
            }
        }
        lfi_aero_uvlm_free(u);
        if (st != LF_OK) {
            return st;
        }
        ct_inv[m] = -Fx / (0.5 * rho * U * U * c * b);
    }
    return LF_OK;
}

double lfi_aero_uvlm_scherer_mae(int n, const double *ct_inv, const double *ct_measured, double cd0)
{
    double s = 0;
    for (int m = 0; m < n; m++) {
        s += fabs(ct_inv[m] - cd0 - ct_measured[m]);
    }
    return n > 0 ? s / n : 0;
}

void lfi_aero_uvlm_scherer_opts(lfi_aero_uvlm_opts *o)
{
    memset(o, 0, sizeof *o);
    o->nc = 8;
    o->ns = 12;
    o->cosine = 1;
    o->fw = 0.25;
    o->rho = 1000;
    o->bound_core_m = 1e-6 * 0.1016;
    o->wake_core_m = 1e-6 * 0.1016;
    o->threads = 1;
}

/* ---- analytic cases --------------------------------------------------------------- */

/* flat wing at rest, chord c(eta), quarter-chord line straight at x = c_r / 4 */
typedef struct flat_surf {
    double s, cr;
    int elliptic;
} flat_surf;

static void flat_surface(void *ctx, double t, double xi, double eta, double p[3], double v[3])
{
    const flat_surf *f = ctx;
    (void)t;
    const double c = f->elliptic ? f->cr * sqrt(fmax(0.0, 1 - eta * eta)) : f->cr;
    p[0] = 0.25 * (f->cr - c) + xi * c;
    p[1] = eta * f->s;
    p[2] = 0;
    v[0] = v[1] = v[2] = 0;
}

static lfi_aero_uvlm_opts unit_opts(int nc, int ns, int cosine)
{
    lfi_aero_uvlm_opts o;
    memset(&o, 0, sizeof o);
    o.nc = nc;
    o.ns = ns;
    o.cosine = cosine;
    o.fw = 0.25;
    o.rho = 1;
    o.bound_core_m = 1e-6;
    o.threads = 1;
    return o;
}

lf_status lfi_aero_uvlm_lift_slope(double ar, int elliptic, int nc, int ns, double *cla,
                                   double *ind, lf_error *err)
{
    if (!(ar > 0 && ar <= 1000)) {
        return lf_error_set(err, LF_EINVAL, "lift slope: aspect ratio %g must be in (0, 1000]", ar);
    }
    flat_surf f = {0, 0, elliptic};
    double S;
    if (elliptic) {
        f.s = 2.0; /* b = 4 */
        f.cr = 8 * f.s / (LFI_AERO_PI * ar);
        S = LFI_AERO_PI * f.s * f.cr / 2;
    } else {
        f.cr = 1;
        f.s = ar / 2;
        S = 2 * f.s;
    }
    const double a = LFI_AERO_PI / 180, vinf[3] = {cos(a), 0, sin(a)};
    lfi_aero_uvlm_opts o = unit_opts(nc, ns, 1);
    lfi_aero_uvlm_loads ld;
    lf_status st = lfi_aero_uvlm_steady(&o, flat_surface, &f, 0, vinf, &ld, NULL, err);
    if (st != LF_OK) {
        return st;
    }
    const double L = 2 * (-ld.F[0] * sin(a) + ld.F[2] * cos(a));
    const double D = 2 * (ld.F[0] * cos(a) + ld.F[2] * sin(a));
    const double CL = L / (0.5 * S), CD = D / (0.5 * S);
    *cla = CL / a;
    if (ind) {
        *ind = CD * LFI_AERO_PI * ar / (CL * CL);
    }
    return LF_OK;
}

typedef struct plunge_surf {
    double c, s, h, om;
} plunge_surf;

static void plunge_surface(void *ctx, double t, double xi, double eta, double p[3], double v[3])
{
    const plunge_surf *x = ctx;
    p[0] = xi * x->c;
    p[1] = eta * x->s;
    p[2] = x->h * cos(x->om * t);
    v[0] = v[1] = 0;
    v[2] = -x->h * x->om * sin(x->om * t);
}

lf_status lfi_aero_uvlm_garrick(double k, double h_over_c, int nc, double *ct, double *cp,
                                double *cl, lf_error *err)
{
    if (!(k > 0.01 && k <= 10) || !(h_over_c > 0 && h_over_c <= 1) || nc < 1 || nc > 64) {
        return lf_error_set(err, LF_EINVAL,
                            "Garrick case: k = %g in (0.01, 10], h/c = %g in (0, 1], N_c = %d in "
                            "[1, 64]",
                            k, h_over_c, nc);
    }
    const double U = 1, c = 1, om = 2 * k * U / c;
    enum { NS = 6, CYCLES = 4 };
    plunge_surf x = {c, 100, h_over_c * c, om};
    const int spc = (int)lround(2 * LFI_AERO_PI / om * U / (c / nc));
    const double dt = 2 * LFI_AERO_PI / om / spc;
    lfi_aero_uvlm_opts o = unit_opts(nc, NS, 0);
    o.max_rows = 2 * spc;
    lfi_aero_uvlm *u = NULL;
    lf_status st = lfi_aero_uvlm_create(&o, CYCLES * spc, &u, err);
    if (st != LF_OK) {
        return st;
    }
    const double vinf[3] = {U, 0, 0};
    double colJ[3 * NS], colU[3 * NS], T = 0, P = 0, L = 0;
    for (int j = 0; j < CYCLES * spc && st == LF_OK; j++) {
        lfi_aero_uvlm_loads ld;
        const double t = j * dt;
        st = lfi_aero_uvlm_step(u, plunge_surface, &x, t, dt, vinf, &ld, colJ, colU, err);
        if (j >= (CYCLES - 1) * spc) {
            const double fx = colJ[0] + colU[0], fz = colJ[2] + colU[2];
            T += -fx / spc;
            L += fz / spc;
            P += -fz * (-x.h * om * sin(om * t)) / spc;
        }
    }
    lfi_aero_uvlm_free(u);
    if (st != LF_OK) {
        return st;
    }
    const double qc = 0.5 * 1 * U * U * c * (x.s / NS);
    *ct = T / qc;
    *cp = P / (qc * U);
    *cl = L / qc;
    return LF_OK;
}

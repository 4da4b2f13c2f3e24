/* SPDX-License-Identifier: MIT */
/* Running a leap: the stance integrated with CVODE (src/ode) in one degree of
 * freedom (foot clamped) or two (foot rotating about its toe once the heel
 * unloads), every event located by root finding (lift-off at zero normal
 * force, the mechanical stop, the leg stalling, slip onset, heel lift and
 * heel strike, the body touching the ground); the lock of the leg into one
 * rigid vehicle with linear and angular momentum conserved; the ballistic
 * flight (gravity, optional body drag, the external hook) to the apex and
 * the touchdown. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "leap/leap_internal.h"
#include "ode/ode.h"

#define DEG (LFI_LEAP_PI / 180.0)

/* stance states: th2, psi, w2, wpsi, damping work, external work; with slip = coulomb also
 * the foot's displacement along the ground, its rate and the friction work (S_NSLIP states;
 * without slip the vector keeps its S_N states, so those runs are unchanged) */
enum { S_TH2, S_PSI, S_W2, S_WPSI, S_WDAMP, S_WEXT, S_N, S_X = S_N, S_VX, S_WFRIC, S_NSLIP };
/* flight states: x, z, vx, vz, pitch, q, external work */
enum { F_X, F_Z, F_VX, F_VZ, F_TH, F_Q, F_WEXT, F_N };
/* stance events */
enum { E_NORMAL, E_STOP, E_STALL, E_SLIP, E_GROUND, E_HEEL, E_N };
/* points watched for the touchdown */
enum { P_TOE, P_HEEL, P_O2, P_A, P_B, P_O4, P_BODY, P_N };

typedef struct run_ctx {
    const lf_leap_chain *c;
    const lf_leap_def *leap;
    const lf_leap_opts *o;
    int toe_mode, free_foot, heel_dir;
    int slip;        /* slip = coulomb: the foot may slide */
    int sliding;     /* the foot slides now */
    int slip_dir;    /* direction of the slip velocity while sliding (+1 forward, -1 back) */
    int hook_rc;     /* non-zero return of the external hook */
    double hook_t;   /* its time */
    int eval_failed; /* the last eval failed */
    char eval_msg[LF_ERROR_MSG_SIZE];
    double ground_z0[4]; /* initial heights of A, B, body, O4 (watched if > 0) */
    /* flight */
    double M, IG, th0;
    double complex dp[P_N]; /* offsets from the vehicle CoM at the lock */
    int apex;
    double drag_k; /* 0.5 rho Cd A of the body */
} run_ctx;

void lf_leap_opts_default(lf_leap_opts *o)
{
    memset(o, 0, sizeof *o);
    o->ext_in_flight = 1;
}

size_t lf_leap_samples_bound(const lf_leap_def *leap)
{
    /* definitions lf_leap_run rejects (a spacing that is not finite and > 0, a time that is
     * not finite and >= 0) produce no samples: only the fixed margin, never a cast of NaN or
     * of a negative number */
    if (!leap || !(leap->stance_dt_s > 0.0) || !(leap->flight_dt_s > 0.0) ||
        !isfinite(leap->stance_dt_s) || !isfinite(leap->flight_dt_s) ||
        !(leap->max_stance_time_s >= 0.0) || !(leap->max_flight_time_s >= 0.0) ||
        !isfinite(leap->max_stance_time_s) || !isfinite(leap->max_flight_time_s)) {
        return 256;
    }
    double n = ceil(leap->max_stance_time_s / leap->stance_dt_s) +
               ceil(leap->max_flight_time_s / leap->flight_dt_s) + 256.0;
    return !(n <= 1e8) ? (size_t)1e8 : (size_t)n;
}

/* ---- stance ---------------------------------------------------------------------------------- */

typedef struct stance_pt {
    lfi_leap_ev e;
    double a2, apsi;
    double xs, vs, as; /* foot displacement along the ground, its rate and acceleration */
    double complex F;  /* ground reaction on the foot */
    double lambda;     /* heel generalised force (foot held) */
    lf_leap_body_state bs;
} stance_pt;

/* The external hook; a non-zero return is remembered and stops the run. */
static int call_hook(run_ctx *x, double t, const lf_leap_body_state *bs, double ext[3])
{
    ext[0] = ext[1] = ext[2] = 0.0;
    int rc = x->o->ext(t, bs, &ext[0], &ext[1], &ext[2], x->o->ext_user);
    if (rc != 0) {
        x->hook_rc = rc;
        x->hook_t = t;
    }
    return rc;
}

/* Accelerations with the foot sliding (slip = coulomb): the foot's displacement s along the
 * ground is a third generalised coordinate, v_i += s' for every body. Kane's equations in
 * (th2, [psi,] s), with the kinetic friction F_f = -dir mu_k N on s (the contact does not move
 * with th2, and a horizontal force on the ground line has no moment about the toe, so it
 * enters only the s row) and the normal force linear in the accelerations,
 *     N = sum m Im(v0) th2'' + sum m Im(v1) psi'' + sum m Im(c) + M g - F_ext,z:
 *     [ M00       M01       Ms0 ] [th2'']   [Q0 - b0                       ]
 *     [ M10       M11       Ms1 ] [psi'' ] = [Q1 - b1                       ]
 *     [ Ms0+k n0  Ms1+k n1  M   ] [s''   ]   [F_ext,x - k nc - sum m Re(c)   ]
 * with Msj = sum m Re(vj), k = dir mu_k, nj = sum m Im(vj), nc = sum m Im(c) + M g - F_ext,z
 * (the psi row and column only while the heel is up). */
static int slide_accel(const run_ctx *x, stance_pt *p, lf_error *err)
{
    const lfi_leap_ev *e = &p->e;
    double Mt = 0.0, Ms[2] = {0.0, 0.0}, bs = 0.0, nz[2] = {0.0, 0.0}, nc = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        const lfi_leap_bk *b = &e->b[i];
        Mt += b->m;
        Ms[0] += b->m * creal(b->v0);
        Ms[1] += b->m * creal(b->v1);
        bs += b->m * creal(b->c);
        nz[0] += b->m * cimag(b->v0);
        nz[1] += b->m * cimag(b->v1);
        nc += b->m * cimag(b->c);
    }
    nc += Mt * x->c->g_m_s2 - e->ext[1];
    double k = x->slip_dir * x->c->friction_kinetic;
    double A[3][3], r[3];
    int n = x->free_foot ? 3 : 2;
    if (x->free_foot) {
        double m3[3][3] = {{e->M[0][0], e->M[0][1], Ms[0]},
                           {e->M[1][0], e->M[1][1], Ms[1]},
                           {Ms[0] + k * nz[0], Ms[1] + k * nz[1], Mt}};
        memcpy(A, m3, sizeof A);
        r[0] = e->Qg[0] + e->Qs + e->Qd + e->Qe[0] - e->bias[0];
        r[1] = e->Qg[1] + e->Qe[1] - e->bias[1];
        r[2] = e->ext[0] - k * nc - bs;
    } else {
        A[0][0] = e->M[0][0];
        A[0][1] = Ms[0];
        A[1][0] = Ms[0] + k * nz[0];
        A[1][1] = Mt;
        r[0] = e->Qg[0] + e->Qs + e->Qd + e->Qe[0] - e->bias[0];
        r[1] = e->ext[0] - k * nc - bs;
    }
    /* Gaussian elimination with partial pivoting (2 or 3 unknowns) */
    for (int col = 0; col < n; col++) {
        int piv = col;
        for (int row = col + 1; row < n; row++) {
            if (fabs(A[row][col]) > fabs(A[piv][col])) {
                piv = row;
            }
        }
        if (!(fabs(A[piv][col]) > 1e-300)) {
            lf_error_set(err, LF_ESINGULAR,
                         "leap: singular equations of the sliding foot at crank angle %.4f deg "
                         "(mu_k = %g: a friction that locks the slide?)",
                         e->th2 / DEG, x->c->friction_kinetic);
            return 1;
        }
        if (piv != col) {
            for (int j = 0; j < n; j++) {
                double tmp = A[col][j];
                A[col][j] = A[piv][j];
                A[piv][j] = tmp;
            }
            double tmp = r[col];
            r[col] = r[piv];
            r[piv] = tmp;
        }
        for (int row = col + 1; row < n; row++) {
            double f = A[row][col] / A[col][col];
            for (int j = col; j < n; j++) {
                A[row][j] -= f * A[col][j];
            }
            r[row] -= f * r[col];
        }
    }
    double q[3];
    for (int row = n - 1; row >= 0; row--) {
        double acc = r[row];
        for (int j = row + 1; j < n; j++) {
            acc -= A[row][j] * q[j];
        }
        q[row] = acc / A[row][row];
    }
    p->a2 = q[0];
    p->apsi = x->free_foot ? q[1] : 0.0;
    p->as = q[n - 1];
    return 0;
}

static int stance_eval(run_ctx *x, double t, const double *y, stance_pt *p)
{
    lf_error err;
    double wpsi = x->free_foot ? y[S_WPSI] : 0.0;
    double psi = x->toe_mode ? y[S_PSI] : 0.0;
    if (lfi_leap_eval(x->c, y[S_TH2], psi, y[S_W2], wpsi, &p->e, &err) != LF_OK) {
        x->eval_failed = 1;
        snprintf(x->eval_msg, sizeof x->eval_msg, "%s", err.msg);
        return 1;
    }
    p->xs = x->slip ? y[S_X] : 0.0;
    p->vs = x->slip ? y[S_VX] : 0.0;
    p->as = 0.0;
    if (x->slip) {
        /* the whole chain translated by the foot's slide */
        for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
            p->e.b[i].r += p->xs;
        }
    }
    lfi_leap_ev_body_state(&p->e, &p->bs);
    if (x->slip) {
        p->bs.vx_m_s += p->vs;
    }
    p->bs.pitch_rad = p->e.b[LF_CHAIN_BODY].th + x->c->body_pitch_offset_rad;
    if (x->o->ext) {
        double ext[3];
        if (call_hook(x, t, &p->bs, ext) != 0) {
            return -1;
        }
        lfi_leap_ev_add_ext(&p->e, ext);
    }
    if (x->sliding) {
        if (slide_accel(x, p, &err) != 0) {
            x->eval_failed = 1;
            snprintf(x->eval_msg, sizeof x->eval_msg, "%s", err.msg);
            return 1;
        }
    } else if (lfi_leap_ev_accel(&p->e, x->free_foot, &p->a2, &p->apsi, &err) != LF_OK) {
        x->eval_failed = 1;
        snprintf(x->eval_msg, sizeof x->eval_msg, "%s", err.msg);
        return 1;
    }
    p->F = lfi_leap_ev_grf(&p->e, x->c, p->a2, p->apsi);
    p->lambda = x->free_foot ? 0.0 : lfi_leap_ev_heel(&p->e, p->a2);
    if (x->sliding) {
        double Mt = 0.0, Ms1 = 0.0;
        for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
            Mt += p->e.b[i].m;
            Ms1 += p->e.b[i].m * creal(p->e.b[i].v1);
        }
        p->F += Mt * p->as;
        p->lambda += Ms1 * p->as;
    }
    return 0;
}

static int stance_rhs(double t, const double *y, double *yd, void *user)
{
    run_ctx *x = user;
    stance_pt p;
    int rc = stance_eval(x, t, y, &p);
    if (rc != 0) {
        return rc;
    }
    x->eval_failed = 0;
    yd[S_TH2] = y[S_W2];
    yd[S_PSI] = x->free_foot ? y[S_WPSI] : 0.0;
    yd[S_W2] = p.a2;
    yd[S_WPSI] = x->free_foot ? p.apsi : 0.0;
    double wpsi = x->free_foot ? y[S_WPSI] : 0.0;
    yd[S_WDAMP] = -p.e.Qd * y[S_W2]; /* power dissipated, >= 0 */
    yd[S_WEXT] = p.e.Qe[0] * y[S_W2] + p.e.Qe[1] * wpsi;
    if (x->slip) {
        yd[S_X] = x->sliding ? y[S_VX] : 0.0;
        yd[S_VX] = x->sliding ? p.as : 0.0;
        yd[S_WEXT] += p.e.ext[0] * p.vs;
        /* friction power dissipated: -F_t s' = mu_k N |s'| >= 0 while sliding */
        yd[S_WFRIC] = x->sliding ? -creal(p.F) * p.vs : 0.0;
    }
    return 0;
}

static double min_ground(const run_ctx *x, const lfi_leap_ev *e)
{
    /* A, B, the body CoM and O4: the moving points that could hit the ground */
    double complex pa = lfi_leap_world(x->c, CMPLX(e->kin.ax_m, e->kin.ay_m), e->psi);
    double complex pb = lfi_leap_world(x->c, CMPLX(e->kin.bx_m, e->kin.by_m), e->psi);
    double complex po4 = lfi_leap_world(x->c, x->c->fb.ground_m, e->psi);
    double z[4] = {cimag(pa), cimag(pb), cimag(e->b[LF_CHAIN_BODY].r), cimag(po4)};
    double m = INFINITY;
    for (int i = 0; i < 4; i++) {
        if (x->ground_z0[i] > 1e-9) {
            m = fmin(m, z[i]);
        }
    }
    return isfinite(m) ? m : 1.0;
}

static int stance_roots(double t, const double *y, double *g, void *user)
{
    run_ctx *x = user;
    stance_pt p;
    int rc = stance_eval(x, t, y, &p);
    if (rc != 0) {
        return rc;
    }
    const lf_leap_chain *c = x->c;
    double N = cimag(p.F), Ft = creal(p.F);
    g[E_NORMAL] = N;
    g[E_STOP] = c->stroke_dir * (y[S_TH2] - c->stop_rad);
    g[E_STALL] = c->stroke_dir * y[S_W2];
    /* sticking (or slip = off): the slip onset; sliding: the slip velocity reaching zero */
    g[E_SLIP] = x->sliding ? x->slip_dir * y[S_VX] : c->friction * N - fabs(Ft);
    g[E_GROUND] = min_ground(x, &p.e);
    if (!x->toe_mode) {
        g[E_HEEL] = 1.0;
    } else if (!x->free_foot) {
        g[E_HEEL] = x->heel_dir * p.lambda;
    } else {
        g[E_HEEL] = x->heel_dir * y[S_PSI];
    }
    return 0;
}

/* Plastic heel strike while the foot slides: the impulse on psi with s free (the friction
 * impulse of the strike is neglected): q'+ = q'- - z psi'- / z_psi, M z = e_psi, M the mass
 * matrix in (th2, psi, s). Solved by Cramer's rule. */
static void heel_strike_sliding(const stance_pt *p, double *y)
{
    const lfi_leap_ev *e = &p->e;
    double Mt = 0.0, M0 = 0.0, M1 = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        Mt += e->b[i].m;
        M0 += e->b[i].m * creal(e->b[i].v0);
        M1 += e->b[i].m * creal(e->b[i].v1);
    }
    const double a = e->M[0][0], b = e->M[0][1], d = e->M[1][1];
    /* z = M^-1 e_psi: the second column of the inverse, by cofactors */
    double det = a * (d * Mt - M1 * M1) - b * (b * Mt - M1 * M0) + M0 * (b * M1 - d * M0);
    double z0 = -(b * Mt - M0 * M1) / det;
    double z1 = (a * Mt - M0 * M0) / det;
    double z2 = -(a * M1 - b * M0) / det;
    double k = y[S_WPSI] / z1;
    y[S_W2] -= z0 * k;
    y[S_VX] -= z2 * k;
}

/* ---- samples -----------------------------------------------------------------------------------
 */

static void push(lf_leap_result *r, const lf_leap_opts *o, const lf_leap_sample *s)
{
    if (o->samples && r->nsamples < o->samples_cap) {
        o->samples[r->nsamples++] = *s;
    }
    r->nsamples_total++;
}

static double vehicle_mass(const lf_leap_chain *c)
{
    double M = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        M += c->m[i].mass_kg;
    }
    return M;
}

/* Velocity of body i's CoM (the slide's rate added when the foot may slide). */
static double complex vel(const run_ctx *x, const stance_pt *p, int i)
{
    const lfi_leap_bk *b = &p->e.b[i];
    double wpsi = x->free_foot ? p->e.wpsi : 0.0;
    double complex v = b->v0 * p->e.w2 + b->v1 * wpsi;
    if (x->slip) {
        v += p->vs;
    }
    return v;
}

static void stance_sample(const run_ctx *x, double t, const double *y, const stance_pt *p,
                          lf_leap_sample *s)
{
    const lf_leap_chain *c = x->c;
    double M = vehicle_mass(c), W = M * c->g_m_s2;
    double w2 = y[S_W2], wpsi = x->free_foot ? y[S_WPSI] : 0.0;
    double complex rg = 0.0, vg = 0.0;
    double T = p->e.T; /* plus the slide's terms */
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        rg += p->e.b[i].m * p->e.b[i].r;
        vg += p->e.b[i].m * vel(x, p, i);
        if (x->slip) {
            T += p->e.b[i].m * p->vs *
                 (creal(p->e.b[i].v0 * w2 + p->e.b[i].v1 * wpsi) + 0.5 * p->vs);
        }
    }
    rg /= M;
    vg /= M;
    double h = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        const lfi_leap_bk *b = &p->e.b[i];
        double complex v = vel(x, p, i);
        h += b->Iz * (b->h * w2 + wpsi) + b->m * cimag(conj(b->r - rg) * v);
    }
    memset(s, 0, sizeof *s);
    s->t_s = t;
    s->phase = LF_LEAP_STANCE;
    s->x_m = p->bs.x_m;
    s->z_m = p->bs.z_m;
    s->pitch_rad = p->bs.pitch_rad;
    s->vx_m_s = p->bs.vx_m_s;
    s->vz_m_s = p->bs.vz_m_s;
    s->q_rad_s = p->bs.q_rad_s;
    s->com_x_m = creal(rg);
    s->com_z_m = cimag(rg);
    s->com_vx_m_s = creal(vg);
    s->com_vz_m_s = cimag(vg);
    s->speed_m_s = cabs(vg);
    s->crank_rad = y[S_TH2];
    s->crank_rate_rad_s = w2;
    s->foot_rad = x->toe_mode ? y[S_PSI] : 0.0;
    s->spring_angle_rad = p->e.phi;
    s->twist_rad = p->e.twist;
    s->spring_torque_Nm = p->e.torque;
    s->grf_n_N = cimag(p->F);
    s->grf_t_N = creal(p->F);
    s->grf_n_bw = W > 0.0 ? s->grf_n_N / W : 0.0;
    s->grf_t_bw = W > 0.0 ? s->grf_t_N / W : 0.0;
    s->kinetic_J = T;
    s->spring_J = p->e.Vs;
    s->gravity_J = p->e.Vg;
    s->total_J = T + p->e.Vs + p->e.Vg;
    s->mu_rad = p->e.kin.mu_rad;
    s->h_kg_m2_s = h;
    s->slip_m = p->xs;
    s->slip_speed_m_s = p->vs;
    s->sliding = x->sliding;
}

static void track_peaks(lf_leap_result *r, const lf_leap_sample *s)
{
    if (s->grf_n_N > r->peak_grf_N) {
        r->peak_grf_N = s->grf_n_N;
        r->peak_grf_bw = s->grf_n_bw;
    }
    r->peak_tangential_N = fmax(r->peak_tangential_N, fabs(s->grf_t_N));
    r->peak_resultant_N = fmax(r->peak_resultant_N, hypot(s->grf_n_N, s->grf_t_N));
    r->peak_speed_m_s = fmax(r->peak_speed_m_s, s->speed_m_s);
    r->peak_kinetic_J = fmax(r->peak_kinetic_J, s->kinetic_J);
    if (s->grf_n_N > 0.0) {
        r->max_friction_ratio = fmax(r->max_friction_ratio, fabs(s->grf_t_N) / s->grf_n_N);
    }
}

/* ---- the lock: one rigid vehicle, momentum conserved
 * ---------------------------------------------- */

static void lock_leg(run_ctx *x, const double *y, const stance_pt *p, lf_leap_result *r, double *fy)
{
    const lf_leap_chain *c = x->c;
    double w2 = y[S_W2], wpsi = x->free_foot ? y[S_WPSI] : 0.0;
    double M = vehicle_mass(c);
    double complex rg = 0.0, P = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        const lfi_leap_bk *b = &p->e.b[i];
        rg += b->m * b->r;
        P += b->m * vel(x, p, i);
    }
    rg /= M;
    double complex vg = P / M;
    double H = 0.0, IG = 0.0, ke0 = 0.0;
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        const lfi_leap_bk *b = &p->e.b[i];
        double complex v = vel(x, p, i), d = b->r - rg;
        double om = b->h * w2 + wpsi;
        H += b->Iz * om + b->m * cimag(conj(d) * v);
        IG += b->Iz + b->m * creal(d * conj(d));
        ke0 += 0.5 * b->m * creal(v * conj(v)) + 0.5 * b->Iz * om * om;
        lf_leap_link_state *ls = &r->links[i];
        ls->mass_kg = b->m;
        ls->inertia_kg_m2 = b->Iz;
        ls->x_m = creal(b->r);
        ls->z_m = cimag(b->r);
        ls->vx_m_s = creal(v);
        ls->vz_m_s = cimag(v);
        ls->omega_rad_s = om;
    }
    r->body_q_rad_s = p->bs.q_rad_s;
    r->momentum_x_N_s = creal(P);
    r->momentum_z_N_s = cimag(P);
    r->angular_momentum_kg_m2_s = H;
    r->kinetic_prelock_J = ke0;
    double om = IG > 0.0 ? H / IG : 0.0;
    double ke1 = 0.5 * M * creal(vg * conj(vg)) + 0.5 * IG * om * om;
    x->M = M;
    x->IG = IG;
    x->th0 = p->bs.pitch_rad;
    double psi = p->e.psi;
    double complex pts[P_N];
    pts[P_TOE] = c->toe_x_m;
    pts[P_HEEL] = c->toe_x_m + cexp(I * psi) * (c->heel_x_m - c->toe_x_m);
    pts[P_O2] = lfi_leap_world(c, 0.0, psi);
    pts[P_A] = lfi_leap_world(c, CMPLX(p->e.kin.ax_m, p->e.kin.ay_m), psi);
    pts[P_B] = lfi_leap_world(c, CMPLX(p->e.kin.bx_m, p->e.kin.by_m), psi);
    pts[P_O4] = lfi_leap_world(c, c->fb.ground_m, psi);
    for (int i = 0; x->slip && i < P_BODY; i++) {
        pts[i] += p->xs; /* the slid foot (the bodies' positions include it already) */
    }
    pts[P_BODY] = p->e.b[LF_CHAIN_BODY].r;
    for (int i = 0; i < P_N; i++) {
        x->dp[i] = pts[i] - rg;
    }
    r->x_m = creal(rg);
    r->z_m = cimag(rg);
    r->vx_m_s = creal(vg);
    r->vz_m_s = cimag(vg);
    r->pitch_rad = x->th0;
    r->q_rad_s = om;
    r->mass_kg = M;
    r->inertia_kg_m2 = IG;
    r->body_dx_m = creal(x->dp[P_BODY]);
    r->body_dz_m = cimag(x->dp[P_BODY]);
    r->crank_rad = y[S_TH2];
    r->foot_rad = psi;
    r->liftoff_speed_m_s = cabs(vg);
    r->liftoff_angle_rad = atan2(cimag(vg), creal(vg));
    double complex vb = vel(x, p, LF_CHAIN_BODY);
    r->body_speed_m_s = cabs(vb);
    r->kinetic_liftoff_J = ke1;
    r->lock_loss_J = ke0 - ke1;
    fy[F_X] = r->x_m;
    fy[F_Z] = r->z_m;
    fy[F_VX] = r->vx_m_s;
    fy[F_VZ] = r->vz_m_s;
    fy[F_TH] = x->th0;
    fy[F_Q] = om;
    fy[F_WEXT] = 0.0;
}

/* ---- flight ------------------------------------------------------------------------------------
 */

typedef struct flight_pt {
    double complex rb, vb; /* body CoM position and velocity */
    double complex F;      /* total force on the vehicle */
    double complex Fx;     /* external (hook) force at the body */
    double torque;         /* about the vehicle CoM */
    double My;             /* external moment */
    lf_leap_body_state bs;
} flight_pt;

static int flight_eval(run_ctx *x, double t, const double *y, flight_pt *p)
{
    double complex rot = cexp(I * (y[F_TH] - x->th0));
    double complex db = rot * x->dp[P_BODY];
    double complex v = CMPLX(y[F_VX], y[F_VZ]);
    p->rb = CMPLX(y[F_X], y[F_Z]) + db;
    p->vb = v + I * y[F_Q] * db;
    p->bs.x_m = creal(p->rb);
    p->bs.z_m = cimag(p->rb);
    p->bs.vx_m_s = creal(p->vb);
    p->bs.vz_m_s = cimag(p->vb);
    p->bs.pitch_rad = y[F_TH];
    p->bs.q_rad_s = y[F_Q];
    p->bs.on_ground = 0;
    double complex Fb = -x->drag_k * cabs(p->vb) * p->vb;
    p->Fx = 0.0;
    p->My = 0.0;
    if (x->o->ext && x->o->ext_in_flight) {
        double ext[3];
        if (call_hook(x, t, &p->bs, ext) != 0) {
            return -1;
        }
        p->Fx = CMPLX(ext[0], ext[1]);
        p->My = ext[2];
    }
    Fb += p->Fx;
    p->F = Fb + CMPLX(0.0, -x->M * x->c->g_m_s2);
    p->torque = creal(db) * cimag(Fb) - cimag(db) * creal(Fb) + p->My;
    return 0;
}

static int flight_rhs(double t, const double *y, double *yd, void *user)
{
    run_ctx *x = user;
    flight_pt p;
    int rc = flight_eval(x, t, y, &p);
    if (rc != 0) {
        return rc;
    }
    yd[F_X] = y[F_VX];
    yd[F_Z] = y[F_VZ];
    yd[F_VX] = creal(p.F) / x->M;
    yd[F_VZ] = cimag(p.F) / x->M;
    yd[F_TH] = y[F_Q];
    yd[F_Q] = x->IG > 0.0 ? p.torque / x->IG : 0.0;
    yd[F_WEXT] = creal(conj(p.vb) * p.Fx) + p.My * y[F_Q];
    return 0;
}

static double point_z(const run_ctx *x, const double *y, int i)
{
    return y[F_Z] + cimag(cexp(I * (y[F_TH] - x->th0)) * x->dp[i]);
}

static int flight_roots(double t, const double *y, double *g, void *user)
{
    run_ctx *x = user;
    (void)t;
    g[0] = x->apex ? 1.0 : y[F_VZ];
    for (int i = 0; i < P_N; i++) {
        g[1 + i] = x->apex ? point_z(x, y, i) : 1.0;
    }
    return 0;
}

static void flight_sample(const run_ctx *x, double t, const double *y, const flight_pt *p,
                          const lf_leap_result *r, const lf_leap_sample *last, lf_leap_sample *s)
{
    *s = *last; /* the locked leg keeps its angles and spring state */
    s->t_s = t;
    s->phase = LF_LEAP_AIR;
    s->x_m = creal(p->rb);
    s->z_m = cimag(p->rb);
    s->pitch_rad = y[F_TH];
    s->vx_m_s = creal(p->vb);
    s->vz_m_s = cimag(p->vb);
    s->q_rad_s = y[F_Q];
    s->com_x_m = y[F_X];
    s->com_z_m = y[F_Z];
    s->com_vx_m_s = y[F_VX];
    s->com_vz_m_s = y[F_VZ];
    s->speed_m_s = hypot(y[F_VX], y[F_VZ]);
    s->crank_rate_rad_s = 0.0;
    s->grf_n_N = s->grf_t_N = s->grf_n_bw = s->grf_t_bw = 0.0;
    s->kinetic_J =
        0.5 * x->M * (y[F_VX] * y[F_VX] + y[F_VZ] * y[F_VZ]) + 0.5 * x->IG * y[F_Q] * y[F_Q];
    s->gravity_J = x->M * x->c->g_m_s2 * y[F_Z];
    s->h_kg_m2_s = x->IG * y[F_Q];
    s->total_J = s->kinetic_J + s->spring_J + s->gravity_J;
    (void)r;
}

/* ---- the run
 * ------------------------------------------------------------------------------------- */

static lf_status hook_fail(const run_ctx *x, lf_error *err)
{
    return lf_error_set(err, LF_EMODEL,
                        "leap: the external-force hook returned %d at t = %.9g s and stopped the "
                        "run",
                        x->hook_rc, x->hook_t);
}

static lf_status eval_fail(run_ctx *x, double t, lf_error *err)
{
    return lf_error_set(err, LF_ESOLVER, "leap: at t = %.9g s: %s", t, x->eval_msg);
}

/* Integrate the flight of the locked vehicle from fy at t. */
static lf_status run_flight(run_ctx *x, double t, double *fy, lf_leap_result *r,
                            const lf_leap_sample *last, double x0, lf_error *err)
{
    const lf_leap_def *lp = x->leap;
    double t_end = t + lp->max_flight_time_s;
    flight_pt p;
    lf_leap_sample s;
    x->apex = 0;
    if (!(fy[F_VZ] > 0.0)) {
        /* no upward velocity: the apex is the lift-off point */
        x->apex = 1;
        r->apex_reached = 1;
        r->apex_time_s = t;
        r->apex_height_m = fy[F_Z];
    }
    r->end_time_s = t;
    if (!(lp->max_flight_time_s > 0.0)) {
        r->range_m = fy[F_X] - x0;
        return LF_OK;
    }
    lfi_ode_opts oo;
    lfi_ode_opts_default(&oo);
    oo.rtol = lp->rtol;
    oo.atol = lp->atol;
    oo.nroots = 1 + P_N;
    oo.roots = flight_roots;
    int dirs[1 + P_N];
    for (int i = 0; i < 1 + P_N; i++) {
        dirs[i] = -1;
    }
    oo.root_dir = dirs;
    oo.max_steps = 200000;
    if (flight_eval(x, t, fy, &p) != 0) {
        return hook_fail(x, err);
    }
    lfi_ode *ode = lfi_ode_create(F_N, flight_rhs, x, &oo, t, fy, err);
    if (!ode) {
        return x->hook_rc ? hook_fail(x, err) : LF_ESOLVER;
    }
    lf_status st = LF_OK;
    long j = 1;
    int done = 0;
    while (!done) {
        double tout = fmin(r->t_s + j * lp->flight_dt_s, t_end);
        int ev = -1, evs[1 + P_N];
        st = lfi_ode_advance(ode, tout, &t, fy, &ev, evs, err);
        if (st != LF_OK) {
            if (x->hook_rc) {
                st = hook_fail(x, err);
            }
            break;
        }
        if (flight_eval(x, t, fy, &p) != 0) {
            st = hook_fail(x, err);
            break;
        }
        flight_sample(x, t, fy, &p, r, last, &s);
        push(r, x->o, &s);
        if (ev < 0) {
            j++;
            if (t >= t_end) {
                done = 1;
            }
            continue;
        }
        if (!x->apex && evs[0] != 0) {
            x->apex = 1;
            r->apex_reached = 1;
            r->apex_time_s = t;
            r->apex_height_m = fy[F_Z];
            st = lfi_ode_reinit(ode, t, fy, err);
            if (st != LF_OK) {
                break;
            }
            /* a point already at or below the ground and sinking: touchdown now */
            for (int i = 0; i < P_N; i++) {
                if (point_z(x, fy, i) <= 0.0) {
                    r->touched_down = 1;
                    r->touchdown_time_s = t;
                    done = 1;
                }
            }
            continue;
        }
        for (int i = 0; i < P_N; i++) {
            if (evs[1 + i] != 0) {
                r->touched_down = 1;
                r->touchdown_time_s = t;
                done = 1;
            }
        }
    }
    long nst = 0, nrhs = 0;
    lfi_ode_stats(ode, &nst, &nrhs);
    r->nsteps += nst;
    r->nrhs += nrhs;
    lfi_ode_free(ode);
    r->end_time_s = t;
    r->range_m = fy[F_X] - x0;
    return st;
}

static void no_liftoff(lf_leap_result *r, double t, const char *why)
{
    r->lifted_off = 0;
    r->cause = LF_LIFTOFF_NONE;
    r->stance_time_s = t;
    r->end_time_s = t;
    snprintf(r->reason, sizeof r->reason, "no lift-off: %s", why);
}

lf_status lf_leap_run(const lf_leg_def *leg, const lf_body_def *body, const lf_spring_def *spring,
                      const lf_leap_def *leap, const lf_leap_opts *o, lf_leap_result *r,
                      lf_error *err)
{
    lf_leap_opts od;
    if (!o) {
        lf_leap_opts_default(&od);
        o = &od;
    }
    memset(r, 0, sizeof *r);
    r->slip_time_s = -1.0;
    r->heel_lift_time_s = -1.0;
    lf_leap_chain c;
    lfi_leap_stroke st;
    lf_status s = lfi_leap_setup(leg, body, spring, leap, &c, &st, err);
    if (s != LF_OK) {
        return s;
    }
    run_ctx x;
    memset(&x, 0, sizeof x);
    x.c = &c;
    x.leap = leap;
    x.o = o;
    x.toe_mode = leap->foot_mode == LF_FOOT_TOE;
    x.slip = c.slip == LF_SLIP_COULOMB;
    x.slip_dir = 1;
    x.heel_dir = lfi_leap_heel_lift_dir(&c);
    x.drag_k = 0.5 * leap->air_density_kg_m3 * body->drag_area_m2;
    r->stop_rad = st.stop_rad;
    r->stop_moved = st.stop_moved;
    snprintf(r->note, sizeof r->note, "%s", st.note);

    double y[S_NSLIP] = {leap->crouch_rad, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const int ny = x.slip ? S_NSLIP : S_N;
    double slide_t0 = 0.0; /* start of the current slide */
    int slip_events = 0;
    double t = 0.0;
    stance_pt p;
    lf_leap_sample smp, last;
    if (stance_eval(&x, t, y, &p) != 0) {
        return x.hook_rc ? hook_fail(&x, err) : eval_fail(&x, t, err);
    }
    {
        double complex p0 = lfi_leap_world(&c, CMPLX(p.e.kin.ax_m, p.e.kin.ay_m), 0.0);
        double complex p1 = lfi_leap_world(&c, CMPLX(p.e.kin.bx_m, p.e.kin.by_m), 0.0);
        double complex p3 = lfi_leap_world(&c, c.fb.ground_m, 0.0);
        x.ground_z0[0] = cimag(p0);
        x.ground_z0[1] = cimag(p1);
        x.ground_z0[2] = cimag(p.e.b[LF_CHAIN_BODY].r);
        x.ground_z0[3] = cimag(p3);
    }
    double x0 = 0.0, M = vehicle_mass(&c);
    for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
        x0 += p.e.b[i].m * creal(p.e.b[i].r);
    }
    x0 /= M;
    /* mass and inertia also without a lift-off (the lock replaces them by the
     * lift-off pose's): the vehicle locked in the crouch */
    r->mass_kg = M;
    r->inertia_kg_m2 = 0.0;
    {
        double complex rg = 0.0;
        for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
            rg += p.e.b[i].m * p.e.b[i].r;
        }
        rg /= M;
        for (int i = 0; i < LF_CHAIN_NBODIES; i++) {
            double complex d = p.e.b[i].r - rg;
            r->inertia_kg_m2 += p.e.b[i].Iz + p.e.b[i].m * creal(d * conj(d));
        }
    }
    r->spring_initial_J = p.e.Vs;
    if (x.toe_mode && x.heel_dir * p.lambda < 0.0) {
        x.free_foot = 1; /* the heel is unloaded from the start */
        r->heel_lifted = 1;
        r->heel_lift_time_s = 0.0;
        if (stance_eval(&x, t, y, &p) != 0) {
            return x.hook_rc ? hook_fail(&x, err) : eval_fail(&x, t, err);
        }
    }
    double N0 = cimag(p.F);
    if (c.friction * N0 < fabs(creal(p.F))) {
        r->slipped = 1;
        r->slip_time_s = 0.0;
        if (x.slip && N0 > 0.0) {
            /* the foot slides from the start, away from the force that would hold it */
            x.sliding = 1;
            x.slip_dir = creal(p.F) > 0.0 ? -1 : 1;
            r->slip_phases = 1;
            if (stance_eval(&x, t, y, &p) != 0) {
                return x.hook_rc ? hook_fail(&x, err) : eval_fail(&x, t, err);
            }
            N0 = cimag(p.F);
        }
    }
    stance_sample(&x, t, y, &p, &smp);
    push(r, o, &smp);
    track_peaks(r, &smp);
    last = smp;
    int lifted = 0;
    if (!(N0 > 0.0)) {
        lifted = LF_LIFTOFF_NORMAL;
    } else if (!(c.stroke_dir * p.a2 > 0.0)) {
        char why[300];
        snprintf(why, sizeof why,
                 "at the crouch the leg is driven against its extension (crank acceleration %+.4g "
                 "rad/s^2 while extending needs the crank angle to %s; spring torque %.4g N*m): "
                 "the spring cannot lift the vehicle",
                 p.a2, c.stroke_dir > 0 ? "increase" : "decrease", p.e.torque);
        no_liftoff(r, 0.0, why);
        return LF_OK;
    }

    lfi_ode *ode = NULL;
    if (!lifted) {
        lfi_ode_opts oo;
        lfi_ode_opts_default(&oo);
        oo.rtol = leap->rtol;
        oo.atol = leap->atol;
        oo.nroots = E_N;
        oo.roots = stance_roots;
        static const int dirs[E_N] = {-1, +1, -1, -1, -1, -1};
        oo.root_dir = dirs;
        oo.max_steps = 200000;
        ode = lfi_ode_create(ny, stance_rhs, &x, &oo, t, y, err);
        if (!ode) {
            return LF_ESOLVER;
        }
    }
    long j = 1;
    int heel_events = 0;
    while (!lifted) {
        double tout = fmin(j * leap->stance_dt_s, leap->max_stance_time_s);
        int ev = -1, evs[E_N];
        s = lfi_ode_advance(ode, tout, &t, y, &ev, evs, err);
        if (s != LF_OK) {
            if (x.hook_rc) {
                s = hook_fail(&x, err);
            } else if (x.eval_failed) {
                s = eval_fail(&x, t, err);
            }
            lfi_ode_free(ode);
            return s;
        }
        if (stance_eval(&x, t, y, &p) != 0) {
            lfi_ode_free(ode);
            return x.hook_rc ? hook_fail(&x, err) : eval_fail(&x, t, err);
        }
        stance_sample(&x, t, y, &p, &smp);
        push(r, o, &smp);
        track_peaks(r, &smp);
        last = smp;
        if (ev < 0) {
            j++;
            if (t >= leap->max_stance_time_s) {
                char why[200];
                snprintf(why, sizeof why,
                         "the stance lasted max_stance_time_s = %g s without the leg leaving "
                         "the ground",
                         leap->max_stance_time_s);
                no_liftoff(r, t, why);
                break;
            }
            continue;
        }
        if (evs[E_NORMAL]) {
            lifted = LF_LIFTOFF_NORMAL;
        } else if (evs[E_STOP]) {
            lifted = LF_LIFTOFF_STOP;
        } else if (evs[E_GROUND]) {
            char why[200];
            snprintf(why, sizeof why,
                     "the leg drove the body into the ground at t = %.6g s (crank %.2f deg)", t,
                     y[S_TH2] / DEG);
            no_liftoff(r, t, why);
            break;
        } else if (evs[E_STALL]) {
            char why[300];
            snprintf(why, sizeof why,
                     "the leg stopped extending at crank angle %.2f deg (t = %.6g s) with the "
                     "foot still loaded (N = %.4g N): the spring cannot lift the vehicle",
                     y[S_TH2] / DEG, t, cimag(p.F));
            no_liftoff(r, t, why);
            break;
        }
        if (evs[E_SLIP] && x.slip && !lifted) {
            if (++slip_events > 10000) {
                lfi_ode_free(ode);
                return lf_error_set(err, LF_ESOLVER,
                                    "leap: the foot chattered between sticking and sliding "
                                    "(more than 10000 switches by t = %.9g s)",
                                    t);
            }
            int was = x.sliding;
            if (was) {
                /* the slip velocity reached zero: stick if the friction can hold the foot */
                y[S_VX] = 0.0;
                x.sliding = 0;
                if (stance_eval(&x, t, y, &p) != 0) {
                    lfi_ode_free(ode);
                    return x.hook_rc ? hook_fail(&x, err) : eval_fail(&x, t, err);
                }
                if (fabs(creal(p.F)) > c.friction * cimag(p.F)) {
                    x.sliding = 1; /* slides on, in the direction the unheld foot takes */
                    x.slip_dir = creal(p.F) > 0.0 ? -1 : 1;
                } else {
                    r->slip_duration_s += t - slide_t0;
                }
            } else {
                x.sliding = 1;
                x.slip_dir = creal(p.F) > 0.0 ? -1 : 1;
                slide_t0 = t;
                r->slip_phases++;
            }
            s = lfi_ode_reinit(ode, t, y, err);
            if (s != LF_OK) {
                lfi_ode_free(ode);
                return s;
            }
            if (stance_eval(&x, t, y, &p) != 0) {
                lfi_ode_free(ode);
                return x.hook_rc ? hook_fail(&x, err) : eval_fail(&x, t, err);
            }
        }
        if (evs[E_SLIP] && !r->slipped) {
            r->slipped = 1;
            r->slip_time_s = t;
        }
        if (evs[E_HEEL] && x.toe_mode && !lifted) {
            if (++heel_events > 1000) {
                lfi_ode_free(ode);
                return lf_error_set(err, LF_ESOLVER,
                                    "leap: the heel chattered (more than 1000 lifts and strikes "
                                    "by t = %.9g s)",
                                    t);
            }
            if (!x.free_foot) {
                x.free_foot = 1;
                if (!r->heel_lifted) {
                    r->heel_lifted = 1;
                    r->heel_lift_time_s = t;
                }
            } else {
                /* plastic heel strike: psi' -> 0 by an impulse on psi */
                if (x.sliding) {
                    heel_strike_sliding(&p, y);
                    if (y[S_VX] != 0.0) {
                        x.slip_dir = y[S_VX] > 0.0 ? 1 : -1; /* the friction opposes it */
                    }
                } else {
                    double det = p.e.M[0][0] * p.e.M[1][1] - p.e.M[0][1] * p.e.M[1][0];
                    double inv01 = -p.e.M[0][1] / det, inv11 = p.e.M[0][0] / det;
                    y[S_W2] -= inv01 / inv11 * y[S_WPSI];
                }
                y[S_WPSI] = 0.0;
                y[S_PSI] = 0.0;
                x.free_foot = 0;
            }
            s = lfi_ode_reinit(ode, t, y, err);
            if (s != LF_OK) {
                lfi_ode_free(ode);
                return s;
            }
        }
    }
    if (ode) {
        long nst = 0, nrhs = 0;
        lfi_ode_stats(ode, &nst, &nrhs);
        r->nsteps = nst;
        r->nrhs = nrhs;
        lfi_ode_free(ode);
    }
    r->damping_loss_J = y[S_WDAMP];
    r->ext_work_J = y[S_WEXT];
    if (x.slip) {
        r->slip_distance_m = y[S_X];
        r->slip_speed_liftoff_m_s = y[S_VX];
        r->friction_loss_J = y[S_WFRIC];
        if (x.sliding) {
            r->slip_duration_s += t - slide_t0;
        }
    }
    if (!lifted) {
        return LF_OK;
    }
    /* lift-off */
    r->lifted_off = 1;
    r->cause = lifted;
    r->t_s = t;
    r->stance_time_s = t;
    r->spring_energy_J = r->spring_initial_J - p.e.Vs;
    double fy[F_N];
    lock_leg(&x, y, &p, r, fy);
    r->energy_efficiency =
        r->spring_energy_J > 0.0 ? r->kinetic_liftoff_J / r->spring_energy_J : 0.0;
    if (lifted == LF_LIFTOFF_NORMAL) {
        snprintf(r->reason, sizeof r->reason,
                 "lift-off at t = %.6g s: the normal ground force reached zero at crank angle %.2f "
                 "deg, before the stop at %.2f deg",
                 t, y[S_TH2] / DEG, c.stop_rad / DEG);
    } else {
        snprintf(r->reason, sizeof r->reason,
                 "lift-off at t = %.6g s: the leg reached its mechanical stop at crank angle %.2f "
                 "deg with the foot still loaded (N = %.4g N)",
                 t, y[S_TH2] / DEG, cimag(p.F));
    }
    r->end_time_s = t;
    r->range_m = fy[F_X] - x0;
    if (o->stance_only) {
        return LF_OK;
    }
    /* the lift-off sample as the rigid vehicle, then the flight */
    flight_pt fp;
    if (flight_eval(&x, t, fy, &fp) != 0) {
        return hook_fail(&x, err);
    }
    flight_sample(&x, t, fy, &fp, r, &last, &smp);
    push(r, o, &smp);
    return run_flight(&x, t, fy, r, &last, x0, err);
}

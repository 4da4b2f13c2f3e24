/* SPDX-License-Identifier: MIT */
/* The MJCF export against an independent solver: MuJoCo 2.2.2 (Debian's
 * libmujoco-dev) loads the exported vehicle and simulates the same leap
 * (its own maximal-coordinate tree, the loop closed by an equality
 * constraint, ground contact by soft constraints, RK4 at 2 us). Compared
 * with our stance (reduced Lagrange equation, CVODE, exact constraint):
 *  - masses: the exported tree carries exactly the vehicle's mass;
 *  - lift-off speed of the vehicle's centre of mass within 0.1 %, its
 *    direction within 0.05 deg;
 *  - stance time within 0.1 %.
 * Why these tolerances: MuJoCo's constraints (the loop closure at B and the
 * pins holding the foot) are soft. With impedance d = 0.9999 a fraction
 * 1 - d = 1e-4 of the unconstrained acceleration leaks through; the light
 * foot and links would accelerate about 10x faster than the constrained
 * chain under the 4 N*m spring, so the local error in the accelerations is up
 * to ~1e-3 (0.4 % was seen on the foot's rotation at t = 0 with d = 0.99 and
 * much more with d = 0.9). Its integral over the stance is smaller (the
 * leak acts as a stiff spring-damper that returns the energy), and RK4 at
 * 2 us (0.04 % of the stance) and the lift-off instant interpolated between
 * two steps on the vertical constraint force add less than 1e-5. The
 * measured differences (printed, about 0.004 %) sit well inside 0.1 %. */
#include <math.h>
#include <mujoco/mujoco.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "leapflap/leap.h"
#include "lf_test.h"

typedef struct vehicle {
    lf_leg_def leg;
    lf_body_def body;
    lf_spring_def spring;
    lf_leap_def leap;
} vehicle;

/* Write the export to a temporary file and load it. */
static mjModel *load(const vehicle *v, char *path, size_t pathlen)
{
    lf_error err;
    long n = lf_leap_export_mjcf(&v->leg, &v->body, &v->spring, &v->leap, NULL, 0, &err);
    LF_CHECK(n > 0);
    if (n <= 0) {
        fprintf(stderr, "export failed: %s\n", err.msg);
        return NULL;
    }
    char *xml = malloc((size_t)n + 1);
    LF_CHECK(lf_leap_export_mjcf(&v->leg, &v->body, &v->spring, &v->leap, xml, (size_t)n + 1,
                                 &err) == n);
    LF_CHECK(strlen(xml) == (size_t)n);
    snprintf(path, pathlen, "/tmp/leapflap_mjcf_XXXXXX");
    int fd = mkstemp(path);
    LF_CHECK(fd >= 0);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) {
        free(xml);
        return NULL;
    }
    fputs(xml, f);
    fclose(f);
    free(xml);
    char msg[1000] = "";
    mjModel *m = mj_loadXML(path, NULL, msg, sizeof msg);
    if (!m) {
        fprintf(stderr, "MuJoCo could not load %s: %s\n", path, msg);
    }
    LF_CHECK(m != NULL);
    return m;
}

/* Vertical force of the ground (holds and contacts) on the vehicle: the
 * constraint force on the root's vertical slide. The loop closure is internal
 * to the vehicle and adds nothing to it. */
static double normal_force(const mjModel *m, const mjData *d)
{
    int j = mj_name2id(m, mjOBJ_JOINT, "root_z");
    return d->qfrc_constraint[m->jnt_dofadr[j]];
}

typedef struct mj_leap {
    double t_s, speed_m_s, angle_rad, mass_kg;
    double mid_t_s, mid_slip_m, mid_vx_m_s, mid_vz_m_s; /* at a given instant of the stance */
    double slip_m;    /* the foot's displacement along the ground (root_x) at lift-off */
    double h_kg_m2_s; /* angular momentum about the vehicle CoM, counter-clockwise + */
    int lifted;
} mj_leap;

static void simulate(mjModel *m, mj_leap *out)
{
    memset(out, 0, sizeof *out);
    mjData *d = mj_makeData(m);
    int foot = mj_name2id(m, mjOBJ_BODY, "foot");
    LF_CHECK(foot > 0);
    mj_forward(m, d);
    LF_CHECK(m->neq >= 2); /* the foot hold(s) and the loop closure */
    out->mass_kg = m->body_subtreemass[foot];
    double Nprev = normal_force(m, d), tprev = d->time;
    double vprev[2] = {0.0, 0.0}, hprev = 0.0, xprev = 0.0;
    int qx = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root_x")];
    for (long k = 0; k < 200000; k++) {
        mj_step(m, d);
        mj_subtreeVel(m, d);
        double N = normal_force(m, d);
        double v[2] = {d->subtree_linvel[3 * foot + 0], d->subtree_linvel[3 * foot + 2]};
        /* about the subtree's CoM; the hinges turn about -y, so counter-clockwise is -y */
        double h = -d->subtree_angmom[3 * foot + 1];
        if (d->time > 1e-4 && N <= 0.0) {
            /* between the last loaded step and this one: interpolate on N */
            double s = Nprev > 0.0 ? Nprev / (Nprev - N) : 1.0;
            out->t_s = tprev + s * (d->time - tprev);
            double vx = vprev[0] + s * (v[0] - vprev[0]), vz = vprev[1] + s * (v[1] - vprev[1]);
            out->speed_m_s = hypot(vx, vz);
            out->angle_rad = atan2(vz, vx);
            out->h_kg_m2_s = hprev + s * (h - hprev);
            out->slip_m = xprev + s * (d->qpos[qx] - xprev);
            out->lifted = 1;
            break;
        }
        Nprev = N;
        tprev = d->time;
        vprev[0] = v[0];
        vprev[1] = v[1];
        hprev = h;
        xprev = d->qpos[qx];
    }
    mj_deleteData(d);
}

static void compare(const char *label, vehicle *v)
{
    /* no sliding in our stance model: take it out of MuJoCo's too */
    v->leap.friction = 50.0;
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    lf_leap_result r;
    lf_error err;
    LF_CHECK(lf_leap_run(&v->leg, &v->body, &v->spring, &v->leap, &o, &r, &err) == LF_OK);
    LF_CHECK(r.lifted_off && r.cause == LF_LIFTOFF_NORMAL);
    char path[64];
    mjModel *m = load(v, path, sizeof path);
    if (!m) {
        return;
    }
    mj_leap q;
    simulate(m, &q);
    mj_deleteModel(m);
    unlink(path);
    LF_CHECK(q.lifted);
    LF_CHECK_REL(q.mass_kg, r.mass_kg, 1e-6);
    LF_CHECK_REL(q.speed_m_s, r.liftoff_speed_m_s, 1e-3);
    LF_CHECK_REL(q.t_s, r.stance_time_s, 1e-3);
    LF_CHECK_NEAR(q.angle_rad, r.liftoff_angle_rad, 0.05 * M_PI / 180.0);
    /* the angular momentum about the CoM (the lift-off pitch rate times I_G): within 0.1 %
     * of the momentum scale m |v| sqrt(I_G / m), the tolerance of the speed */
    double hscale = r.mass_kg * r.liftoff_speed_m_s * sqrt(r.inertia_kg_m2 / r.mass_kg);
    LF_CHECK_NEAR(q.h_kg_m2_s, r.angular_momentum_kg_m2_s, 1e-3 * hscale);
    printf("%s: angular momentum about the CoM leapflap %.5e, MuJoCo %.5e kg m^2/s (%+.4f %% of "
           "m v r_g); pitch rate %.3f vs %.3f rad/s\n",
           label, r.angular_momentum_kg_m2_s, q.h_kg_m2_s,
           100.0 * (q.h_kg_m2_s - r.angular_momentum_kg_m2_s) / hscale, r.q_rad_s,
           q.h_kg_m2_s / r.inertia_kg_m2);
    printf("%s: lift-off speed leapflap %.5f m/s, MuJoCo %.5f m/s (%+.3f %%); stance "
           "%.4f ms vs %.4f ms (%+.3f %%); angle %.3f vs %.3f deg\n",
           label, r.liftoff_speed_m_s, q.speed_m_s,
           100.0 * (q.speed_m_s / r.liftoff_speed_m_s - 1.0), 1e3 * r.stance_time_s, 1e3 * q.t_s,
           100.0 * (q.t_s / r.stance_time_s - 1.0), r.liftoff_angle_rad * 180.0 / M_PI,
           q.angle_rad * 180.0 / M_PI);
}

/* The sliding foot in MuJoCo: its frictional contacts chatter while the foot slides (the light
 * foot bounces on the stiff contacts, ncon 0 -> 2 -> 0 with spikes of the normal force), so the
 * lift-off is not the first instant of N = 0 but the last step with contact before the foot
 * rises clear of the ground (root_z above 1 mm); the state at that step is compared. */
static void simulate_slide(mjModel *m, double mid_t_s, mj_leap *out)
{
    memset(out, 0, sizeof *out);
    out->mid_t_s = mid_t_s;
    mjData *d = mj_makeData(m);
    int foot = mj_name2id(m, mjOBJ_BODY, "foot");
    int qx = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root_x")];
    int qz = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root_z")];
    LF_CHECK(foot > 0);
    mj_forward(m, d);
    out->mass_kg = m->body_subtreemass[foot];
    for (long k = 0; k < 200000 && d->qpos[qz] < 1e-3; k++) {
        mj_step(m, d);
        if (out->mid_t_s > 0.0 && d->time >= out->mid_t_s - 1e-9 && d->time < out->mid_t_s + 1e-9) {
            mj_subtreeVel(m, d);
            out->mid_slip_m = d->qpos[qx];
            out->mid_vx_m_s = d->subtree_linvel[3 * foot + 0];
            out->mid_vz_m_s = d->subtree_linvel[3 * foot + 2];
        }
        if (normal_force(m, d) > 0.0) {
            mj_subtreeVel(m, d);
            out->t_s = d->time;
            out->speed_m_s =
                hypot(d->subtree_linvel[3 * foot + 0], d->subtree_linvel[3 * foot + 2]);
            out->angle_rad =
                atan2(d->subtree_linvel[3 * foot + 2], d->subtree_linvel[3 * foot + 0]);
            out->slip_m = d->qpos[qx];
            out->h_kg_m2_s = -d->subtree_angmom[3 * foot + 1];
        }
    }
    out->lifted = d->qpos[qz] >= 1e-3;
    mj_deleteData(d);
}

/* The sliding foot (slip = coulomb) against MuJoCo's frictional contacts on the same export
 * (toe and heel spheres on the ground, the flat foot kept level, one friction coefficient:
 * friction_kinetic_ratio = 1).
 *  - While both are on the ground the trajectories coincide: the foot's slip distance at
 *    4.4 ms and 5.0 ms within 0.5 % (measured at most 0.07 %) and the vehicle CoM's velocity
 *    within 0.5 % of the speed (measured at most 0.25 %): the same soft-constraint leak as in
 *    the pinned comparison, plus MuJoCo's contact chatter (below), averaged.
 *  - MuJoCo's contacts chatter while the foot slides (the light foot bounces on the stiff
 *    contacts: some 300 make-break events in a stance) and the contact lets go for good 0.1
 *    to 0.3 ms before leapflap's normal force reaches zero, while leapflap's N is still 10 to
 *    25 N. The foot slides at 5 to 9 m/s then, so the slip at lift-off differs by up to 40 %
 *    (15 % at mu = 1); that spread is MuJoCo's own: at mu = 1 its lift-off moves between 5.45
 *    and 5.62 ms and the slip between -4.4 and -5.6 mm with the cone (elliptic, pyramidal),
 *    impratio (1, 100), the time step (2, 0.5 us) and the contact solref (4e-5 to 4e-3 s).
 *    The vehicle's lift-off speed (within 1.5 %, measured at most 1.0 %) and direction (0.3
 *    deg, measured at most 0.23 deg) change less: the last 0.3 ms add little momentum. The
 *    slip at lift-off is checked for its sign and its size within 50 %. */
static void compare_slip(const char *label, vehicle *v, double mu)
{
    v->leap.slip = LF_SLIP_COULOMB;
    v->leap.friction = mu;
    v->leap.friction_kinetic_ratio = 1.0;
    static lf_leap_sample smp[4000];
    lf_leap_opts o;
    lf_leap_opts_default(&o);
    o.stance_only = 1;
    o.samples = smp;
    o.samples_cap = sizeof smp / sizeof smp[0];
    lf_leap_result r;
    lf_error err;
    LF_CHECK(lf_leap_run(&v->leg, &v->body, &v->spring, &v->leap, &o, &r, &err) == LF_OK);
    LF_CHECK(r.lifted_off && r.cause == LF_LIFTOFF_NORMAL);
    const double t_mid[2] = {4.4e-3, 5.0e-3}; /* sample instants, both sliding on the ground */
    mj_leap q;
    for (int k = 0; k < 2; k++) {
        const lf_leap_sample *sm = NULL;
        for (size_t i = 0; i < r.nsamples; i++) {
            if (fabs(smp[i].t_s - t_mid[k]) < 1e-9) {
                sm = &smp[i];
            }
        }
        LF_CHECK(sm != NULL && sm->sliding);
        char path[64];
        mjModel *m = load(v, path, sizeof path);
        if (!m || !sm) {
            return;
        }
        simulate_slide(m, t_mid[k], &q);
        mj_deleteModel(m);
        unlink(path);
        LF_CHECK(q.lifted && q.t_s > t_mid[k]);
        printf("%s, mu = %g, at t = %.1f ms: slip leapflap %.4f mm, MuJoCo %.4f mm (%+.3f %%); "
               "CoM velocity (%.4f, %.4f) vs (%.4f, %.4f) m/s\n",
               label, mu, 1e3 * t_mid[k], 1e3 * sm->slip_m, 1e3 * q.mid_slip_m,
               100.0 * (q.mid_slip_m / sm->slip_m - 1.0), sm->com_vx_m_s, sm->com_vz_m_s,
               q.mid_vx_m_s, q.mid_vz_m_s);
        LF_CHECK_REL(q.mid_slip_m, sm->slip_m, 5e-3);
        double vs = hypot(sm->com_vx_m_s, sm->com_vz_m_s);
        LF_CHECK_NEAR(q.mid_vx_m_s, sm->com_vx_m_s, 5e-3 * vs);
        LF_CHECK_NEAR(q.mid_vz_m_s, sm->com_vz_m_s, 5e-3 * vs);
    }
    printf("%s, mu = %g: lift-off speed leapflap %.4f m/s, MuJoCo %.4f m/s (%+.2f %%); angle "
           "%.3f vs %.3f deg; slip %.4f vs %.4f mm (%+.1f %%); stance %.4f vs %.4f ms\n",
           label, mu, r.liftoff_speed_m_s, q.speed_m_s,
           100.0 * (q.speed_m_s / r.liftoff_speed_m_s - 1.0), r.liftoff_angle_rad * 180.0 / M_PI,
           q.angle_rad * 180.0 / M_PI, 1e3 * r.slip_distance_m, 1e3 * q.slip_m,
           100.0 * (q.slip_m / r.slip_distance_m - 1.0), 1e3 * r.stance_time_s, 1e3 * q.t_s);
    LF_CHECK_REL(q.speed_m_s, r.liftoff_speed_m_s, 1.5e-2);
    LF_CHECK_NEAR(q.angle_rad, r.liftoff_angle_rad, 0.3 * M_PI / 180.0);
    LF_CHECK(r.slip_distance_m < 0.0 && q.slip_m < 0.0); /* the foot slides back */
    LF_CHECK_REL(q.slip_m, r.slip_distance_m, 0.5);
}

static void defaults(vehicle *v)
{
    lf_leg_default(&v->leg);
    lf_body_default(&v->body);
    lf_spring_default(&v->spring);
    lf_leap_default(&v->leap);
}

static void test_paper_vehicle(void)
{
    vehicle v;
    defaults(&v);
    compare("paper vehicle, spring at O2", &v);
}

static void test_spring_at_O4_damped(void)
{
    vehicle v;
    defaults(&v);
    v.spring.joint = LF_JOINT_O4;
    v.spring.damping_Nms_per_radian = 1e-4;
    compare("spring at O4 with damping", &v);
}

static void test_spring_at_B(void)
{
    vehicle v;
    defaults(&v);
    v.spring.joint = LF_JOINT_B;
    v.body.com_y_m = 0.01;
    compare("spring at B (fixed tendon), body off the coupler line", &v);
}

static void test_toe_mode(void)
{
    /* the foot pinned at a point behind O2 rotates back from the start (2 DOF) */
    vehicle v;
    defaults(&v);
    v.leap.foot_mode = LF_FOOT_TOE;
    v.leap.toe_x_m = -0.06;
    v.leap.heel_x_m = 0.02;
    compare("toe mode: foot rotating about a pin behind O2", &v);
}

static void test_liftoff_design(void)
{
    /* examples/liftoff.ini's leg: foot pinned 44 mm behind O2, body CoM off the coupler line
     * and short of B, half the spring: the lift-off pitch rate is a near-cancellation */
    vehicle v;
    defaults(&v);
    v.leap.foot_mode = LF_FOOT_TOE;
    v.leap.toe_x_m = -0.044;
    v.leap.heel_x_m = 0.02;
    v.leap.foot_angle_rad = 6.0 * M_PI / 180.0;
    v.body.com_x_m = 0.045;
    v.body.com_y_m = -0.010;
    v.body.pitch_offset_rad = 10.46 * M_PI / 180.0;
    v.spring.stiffness_Nm_per_radian = 0.8;
    v.leg.joint_mass_kg = 1.33298e-3; /* paper.ini's: the leg at Table 1's 11 g */
    compare("examples/liftoff.ini: body CoM offset, rotating foot", &v);
}

static void test_slip_paper(void)
{
    vehicle p;
    defaults(&p);
    p.leg.joint_mass_kg = 1.33298e-3;
    compare("examples/paper.ini, pinned foot", &p);
    const double mus[] = {0.5, 1.0, 2.0};
    for (int i = 0; i < 3; i++) {
        vehicle v;
        defaults(&v);
        v.leg.joint_mass_kg = 1.33298e-3; /* paper.ini's: the leg at Table 1's 11 g */
        compare_slip("examples/paper.ini, sliding foot", &v, mus[i]);
    }
}

int main(void)
{
    printf("MuJoCo %s\n", mj_versionString());
    LF_RUN(test_paper_vehicle);
    LF_RUN(test_spring_at_O4_damped);
    LF_RUN(test_spring_at_B);
    LF_RUN(test_toe_mode);
    LF_RUN(test_liftoff_design);
    LF_RUN(test_slip_paper);
    LF_TEST_MAIN_END();
}

/* SPDX-License-Identifier: MIT */
/**
 * @file leap.h
 * @brief The leap stage: a torsion spring drives the leg four-bar from a
 *        crouch; the foot stands on the ground, the body rides on the
 *        coupler; stance dynamics (one degree of freedom, or two when the
 *        foot may rotate about its toe), ground reaction and friction check,
 *        lift-off by root finding, the leg locked into one rigid vehicle with
 *        its momentum conserved, ballistic flight to the apex and touchdown,
 *        spring sizing for a target lift-off speed, and the MuJoCo (MJCF)
 *        export of the vehicle.
 *
 * Frames and signs (docs/leap.md):
 * - Foot frame = the four-bar's ground frame (linkage.h): origin O2, +x
 *   along O2->O4, angles counter-clockwise. The foot is the four-bar's ground
 *   link (kinematic inversion of the leg: the foot is held, the body moves).
 * - World frame: x forward (horizontal), z up, z = 0 the ground. The foot
 *   frame is the world frame rotated by foot_angle_rad (O2->O4 inclined that
 *   much above the ground), O2 at (0, joint_height_m). The toe touches the
 *   ground at (toe_x_m, 0), the heel at (heel_x_m, 0). In the toe mode the
 *   toe is a pin (claws gripping: it takes any force) and the heel a
 *   one-sided support.
 * - Pitch: the world angle of the body's longitudinal axis, counter-clockwise
 *   in the x-z plane seen with x to the right and z up, i.e. nose-up
 *   positive when the nose points to +x; pitch rate likewise. A moment
 *   my_Nm > 0 pitches nose-up.
 *
 * Nothing here prints, exits or keeps global state: every call owns its
 * integrator, so leaps may run in parallel threads.
 */
#ifndef LEAPFLAP_LEAP_H
#define LEAPFLAP_LEAP_H

#include <stddef.h>

#include "leapflap/common.h"
#include "leapflap/config.h"
#include "leapflap/linkage.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/* Definitions: [body], [spring], [leap]                                      */
/* ------------------------------------------------------------------------ */

/** [body]: the airframe, rigidly fixed to the leg's coupler. */
typedef struct lf_body_def {
    double mass_kg;             /**< body mass without the leg (paper Table 1: 55 g) */
    double pitch_inertia_kg_m2; /**< about the body's own centre of mass */
    double com_x_m;             /**< body CoM in the coupler frame: from joint A along A->B */
    double com_y_m;             /**< ... and to the left of A->B */
    double pitch_offset_rad;    /**< body axis relative to A->B (pitch = coupler angle + this) */
    double drag_area_m2;        /**< Cd*A of the body in the ballistic phase (0: no drag) */
} lf_body_def;

/** Joint that carries the torsion spring. */
typedef enum lf_spring_joint {
    LF_JOINT_O2 = 0, /**< foot-crank (ground pivot of the crank) */
    LF_JOINT_A = 1,  /**< crank-coupler */
    LF_JOINT_B = 2,  /**< coupler-rocker */
    LF_JOINT_O4 = 3  /**< foot-rocker (ground pivot of the rocker) */
} lf_spring_joint;

/** How the spring's rest angle is given. */
typedef enum lf_spring_preload {
    LF_PRELOAD_WINDUP = 0, /**< windup_rad: twist from rest at the crouch */
    LF_PRELOAD_TORQUE = 1, /**< preload_torque_Nm: torque at the crouch (twist from the law) */
    LF_PRELOAD_REST = 2    /**< rest_angle_rad: the joint angle at which the spring is relaxed */
} lf_spring_preload;

/** Capacity of the non-linear spring table. */
#define LF_SPRING_TABLE_MAX 32

/** [spring]: the torsion spring (the muscle), per leg. */
typedef struct lf_spring_def {
    int joint;                      /**< ::lf_spring_joint */
    double stiffness_Nm_per_radian; /**< k of the linear law (paper: 1.6 N*m/rad) */
    int preload;                    /**< ::lf_spring_preload */
    double windup_rad;        /**< twist at the crouch (ERRATA #4: 2.7 consistent, 2.6 printed) */
    double preload_torque_Nm; /**< torque at the crouch (paper: 4.32 N*m) */
    double rest_angle_rad;    /**< relaxed joint angle (joint angle as in docs/leap.md) */
    double damping_Nms_per_radian; /**< viscous damping in the spring joint */
    /** optional non-linear law: torque_Nm[i] at twist twist_rad[i] (both ascending from 0) */
    double twist_rad[LF_SPRING_TABLE_MAX];
    int ntwist;
    double torque_Nm[LF_SPRING_TABLE_MAX];
    int ntorque;
} lf_spring_def;

/** Foot contact model. */
typedef enum lf_foot_mode {
    LF_FOOT_FLAT = 0, /**< foot clamped to the ground: one degree of freedom */
    LF_FOOT_TOE = 1   /**< foot may rotate about its toe (heel lifts): two degrees of freedom */
} lf_foot_mode;

/** Parameter that spring sizing solves for. */
typedef enum lf_size_param {
    LF_SIZE_STIFFNESS = 0, /**< spring stiffness (windup kept) */
    LF_SIZE_WINDUP = 1     /**< windup / preload (stiffness kept) */
} lf_size_param;

/** Whether the foot may slide along the ground. */
typedef enum lf_slip_model {
    LF_SLIP_OFF = 0,    /**< the foot is held (any tangential force); slip is only reported */
    LF_SLIP_COULOMB = 1 /**< Coulomb stick-slip: slides when |F_t| > mu_s N, kinetic mu_k N */
} lf_slip_model;

/** [leap]: stroke, foot, ground, run control. */
typedef struct lf_leap_def {
    double crouch_rad;        /**< crank angle th2 at the crouch (start of the stance) */
    double stop_rad;          /**< crank angle of the mechanical stop (full extension) */
    double stop_margin_rad;   /**< the stop is kept this far short of a collinear pose */
    double collinear_mu_rad;  /**< a pose with transmission angle below this is collinear */
    double foot_angle_rad;    /**< inclination of the foot line O2->O4 above the ground */
    double joint_height_m;    /**< height of O2 above the ground */
    double toe_x_m;           /**< toe contact: world x relative to O2 (ahead +) */
    double heel_x_m;          /**< heel contact: world x relative to O2 (behind -) */
    int foot_mode;            /**< ::lf_foot_mode */
    int legs;                 /**< legs acting together in the plane (leg masses, spring x legs) */
    double friction;          /**< Coulomb coefficient for the slip check */
    double air_density_kg_m3; /**< for the body drag in the ballistic phase */
    double max_stance_time_s; /**< stance longer than this: no lift-off */
    double max_flight_time_s; /**< flight after lift-off ends here if no touchdown */
    double stance_dt_s;       /**< sample spacing in the stance */
    double flight_dt_s;       /**< sample spacing in the flight */
    double rtol;              /**< integrator relative tolerance */
    double atol;              /**< integrator absolute tolerance */
    int size_param;           /**< ::lf_size_param for --target-speed */
    double target_speed_m_s;  /**< > 0: size the spring for this lift-off speed */
    int slip;                 /**< ::lf_slip_model of the foot */
    double friction_kinetic_ratio; /**< mu_k / mu_s of the sliding foot, (0, 1] */
} lf_leap_def;

LF_API extern const lf_param_table lf_body_table;
LF_API extern const lf_param_table lf_spring_table;
LF_API extern const lf_param_table lf_leap_table;

/** Defaults: the paper's vehicle (Table 1 body, k = 1.6 N*m/rad, windup 2.7 rad). */
LF_API void lf_body_default(lf_body_def *d);
LF_API void lf_spring_default(lf_spring_def *d);
LF_API void lf_leap_default(lf_leap_def *d);

/** Name of a spring joint ("O2", "A", "B", "O4"). */
LF_API const char *lf_spring_joint_name(int joint);

/**
 * Check all four definitions together: ranges (also when the structs were
 * filled in code), the spring table, the crouch pose inside the assemblable
 * range, the stroke crouch -> stop assemblable on the configured branch, the
 * crouch away from collinear poses. LF_EINVAL / LF_EASSEMBLY with a message
 * naming the quantity, its value and the allowed range.
 */
LF_API lf_status lf_leap_validate(const lf_leg_def *leg, const lf_body_def *body,
                                  const lf_spring_def *spring, const lf_leap_def *leap,
                                  lf_error *err);

/* ------------------------------------------------------------------------ */
/* The vehicle as a mechanical chain (low level; used by the run, tests, MJCF)*/
/* ------------------------------------------------------------------------ */

/** Body indices of a chain: the four links (Norton numbers) and the body. */
enum { LF_CHAIN_BODY = 0, LF_CHAIN_NBODIES = 5 };

/** The vehicle ready for dynamics: all masses already multiplied by the
 *  number of legs, the spring law resolved to a rest angle and direction. */
typedef struct lf_leap_chain {
    lf_fourbar fb;
    lf_branch branch;
    double crouch_rad; /**< crank angle at the crouch */
    double stop_rad;   /**< crank angle of the mechanical stop (after any move) */
    int stroke_dir;    /**< +1: th2 increases from crouch to stop, -1: decreases */
    /** mass properties by index: [LF_GROUND..LF_ROCKER] the leg links in their
     *  link frames (linkage.h), [LF_CHAIN_BODY] the body in the coupler frame */
    lf_link_mass m[LF_CHAIN_NBODIES];
    double body_pitch_offset_rad;
    /* spring: twist w = dir * (rest - phi), phi the joint angle; torque T(w) >= 0 unwinds */
    int spring_joint;
    double spring_k_Nm_per_radian; /**< linear law (used when ntable == 0), all legs */
    double spring_rest_rad;        /**< joint angle at rest */
    int spring_dir;                /**< +1 or -1 */
    double spring_phi0_rad;        /**< joint angle at the crouch (reference for unwrapping) */
    double damping_Nms_per_radian; /**< all legs */
    int ntable;                    /**< > 0: piecewise-linear law, torque already x legs */
    double table_twist_rad[LF_SPRING_TABLE_MAX];
    double table_torque_Nm[LF_SPRING_TABLE_MAX];
    double table_energy_J[LF_SPRING_TABLE_MAX]; /**< V at each table point */
    /* world placement and ground */
    double foot_angle_rad;
    double o2_x_m, o2_z_m; /**< O2 in the world at the start */
    double toe_x_m, heel_x_m;
    int foot_mode;
    double g_m_s2; /**< gravity (0 allowed, for test vectors) */
    double friction;
    int slip;                /**< ::lf_slip_model */
    double friction_kinetic; /**< mu_k = friction x friction_kinetic_ratio */
} lf_leap_chain;

/** Build the chain of the configured vehicle (validates first). */
LF_API lf_status lf_leap_chain_build(const lf_leg_def *leg, const lf_body_def *body,
                                     const lf_spring_def *spring, const lf_leap_def *leap,
                                     lf_leap_chain *c, lf_error *err);

/** Joint angle phi of the spring joint for a kinematic state (O2: th2, A: th3 - th2,
 *  B: th4 - th3, O4: th4), its derivative d phi / d th2. */
LF_API void lf_leap_spring_angle(const lf_leap_chain *c, const lf_fourbar_kin *kin, double *phi_rad,
                                 double *dphi);

/** Spring law of the chain: torque (>= 0 unwinding) and stored energy at twist @p w.
 *  Both are NaN when c->ntable is not 0 or 2..LF_SPRING_TABLE_MAX (a chain not built by
 *  lf_leap_chain_build); the chain functions below return LF_EINVAL for such a chain. */
LF_API void lf_leap_spring_law(const lf_leap_chain *c, double w_rad, double *torque_Nm,
                               double *energy_J);

/** One-degree-of-freedom stance terms at (th2, w2), foot clamped (spec §4.7):
 *  J th2'' + J'/2 th2'^2 = Q. */
typedef struct lf_leap_eom {
    lf_fourbar_kin kin;
    double J_kg_m2;                        /**< generalised inertia */
    double dJ_kg_m2;                       /**< dJ/dth2 */
    double Q_grav_Nm;                      /**< generalised forces: gravity ... */
    double Q_spring_Nm;                    /**< ... spring ... */
    double Q_damp_Nm;                      /**< ... damping ... */
    double Q_ext_Nm;                       /**< ... external force on the body */
    double alpha_rad_s2;                   /**< th2'' from the equation */
    double phi_rad;                        /**< spring joint angle */
    double twist_rad;                      /**< spring twist */
    double spring_torque_Nm;               /**< spring torque (>= 0 unwinding) */
    double kinetic_J, spring_J, gravity_J; /**< energies (gravity: m g z, z above ground) */
    double grf_x_N, grf_z_N; /**< ground reaction on the foot, world axes (F_support) */
} lf_leap_eom;

/** Evaluate the stance terms; @p ext (fx_N, fz_N, my_Nm at the body CoM, world axes)
 *  may be NULL. LF_EINVAL for a non-finite omega2 or ext, or a rate or load so large
 *  that the acceleration or ground reaction is not finite. */
LF_API lf_status lf_leap_chain_eom(const lf_leap_chain *c, double theta2_rad, double omega2_rad_s,
                                   const double ext[3], lf_leap_eom *e, lf_error *err);

/** Newton-Euler joint forces (spec §4.7, Norton ch.11), foot frame. */
typedef struct lf_leap_joint_forces {
    double F12[2], F32[2], F43[2], F14[2]; /**< F_ij: force of link i on link j, N */
    double T12_Nm;    /**< input torque on the crank needed, beyond the spring */
    double ground[2]; /**< ground on the foot, foot frame */
} lf_leap_joint_forces;

/** Solve the 9x9 Newton-Euler system at (th2, w2, a2), foot clamped, with the
 *  spring and damping torques as known loads and @p ext on the body. */
LF_API lf_status lf_leap_chain_joint_forces(const lf_leap_chain *c, double theta2_rad,
                                            double omega2_rad_s, double alpha2_rad_s2,
                                            const double ext[3], lf_leap_joint_forces *jf,
                                            lf_error *err);

/** Points of the vehicle in the world for the stance pose (th2, foot rotation psi
 *  about the toe): joints, contacts, body CoM, the combined CoM. */
typedef struct lf_leap_pose {
    double o2[2], a[2], b[2], o4[2]; /**< joints (x, z) */
    double toe[2], heel[2];          /**< foot contacts */
    double body[2];                  /**< body CoM */
    double com[2];                   /**< whole-vehicle CoM */
    double pitch_rad;                /**< body pitch */
} lf_leap_pose;

/** LF_EINVAL for a non-finite theta2 or psi. */
LF_API lf_status lf_leap_chain_pose(const lf_leap_chain *c, double theta2_rad, double psi_rad,
                                    lf_leap_pose *p, lf_error *err);

/* ------------------------------------------------------------------------ */
/* Running a leap                                                             */
/* ------------------------------------------------------------------------ */

/** State of the body (its CoM) in world axes, for the external-force hook. */
typedef struct lf_leap_body_state {
    double x_m, z_m;       /**< body CoM (z above the ground) */
    double vx_m_s, vz_m_s; /**< its velocity */
    double pitch_rad;      /**< body pitch */
    double q_rad_s;        /**< pitch rate */
    int on_ground;         /**< 1 in the stance, 0 after lift-off */
} lf_leap_body_state;

/** External force on the body at its CoM (e.g. the flapping wings), world axes,
 *  and moment (nose-up +). Return 0, or non-zero to abort the run. */
typedef int (*lf_leap_ext_fn)(double t, const lf_leap_body_state *s, double *fx_N, double *fz_N,
                              double *my_Nm, void *user);

/** Phase of a sample. */
typedef enum lf_leap_phase {
    LF_LEAP_STANCE = 0, /**< foot on the ground */
    LF_LEAP_AIR = 1     /**< the rigid vehicle in the air */
} lf_leap_phase;

/** One time-series sample. */
typedef struct lf_leap_sample {
    double t_s;
    int phase;                             /**< ::lf_leap_phase */
    double x_m, z_m, pitch_rad;            /**< body CoM and pitch */
    double vx_m_s, vz_m_s, q_rad_s;        /**< their rates */
    double com_x_m, com_z_m;               /**< whole-vehicle CoM */
    double com_vx_m_s, com_vz_m_s;         /**< its velocity */
    double speed_m_s;                      /**< |vehicle CoM velocity| */
    double crank_rad, crank_rate_rad_s;    /**< th2 and its rate (foot frame) */
    double foot_rad;                       /**< foot rotation about the toe (toe mode) */
    double spring_angle_rad;               /**< spring joint angle phi */
    double twist_rad;                      /**< spring twist */
    double spring_torque_Nm;               /**< spring torque (all legs) */
    double grf_n_N, grf_t_N;               /**< ground reaction normal and tangential */
    double grf_n_bw, grf_t_bw;             /**< ... in vehicle weights */
    double kinetic_J, spring_J, gravity_J; /**< energies */
    double total_J;                        /**< their sum */
    double mu_rad;                         /**< transmission angle */
    double h_kg_m2_s;      /**< angular momentum of all bodies about the vehicle CoM (nose-up +) */
    double slip_m;         /**< foot displacement along the ground since the crouch (forward +) */
    double slip_speed_m_s; /**< its rate (0 while the foot sticks) */
    int sliding;           /**< 1 while the foot slides (slip = coulomb) */
} lf_leap_sample;

/** State of one body of the chain in the world (x forward, z up), for the
 *  hand-over: mass properties (all legs) and the motion of its CoM. */
typedef struct lf_leap_link_state {
    double mass_kg;        /**< mass (leg links: x legs) */
    double inertia_kg_m2;  /**< pitch inertia about its own CoM */
    double x_m, z_m;       /**< CoM position */
    double vx_m_s, vz_m_s; /**< CoM velocity */
    double omega_rad_s;    /**< angular velocity (counter-clockwise, nose-up +) */
} lf_leap_link_state;

/** Why the stance ended. */
typedef enum lf_liftoff_cause {
    LF_LIFTOFF_NONE = 0,   /**< no lift-off */
    LF_LIFTOFF_NORMAL = 1, /**< normal ground force reached zero */
    LF_LIFTOFF_STOP = 2    /**< the leg reached its mechanical stop */
} lf_liftoff_cause;

/** Size of the result's sentences. */
#define LF_LEAP_TEXT_SIZE 400

/** Result of a leap. The lift-off block is the rigid vehicle after the lock:
 *  the flight stage starts from it. */
typedef struct lf_leap_result {
    int lifted_off;                 /**< 1 if the vehicle left the ground */
    int cause;                      /**< ::lf_liftoff_cause */
    char reason[LF_LEAP_TEXT_SIZE]; /**< how the stance ended, in words */
    char note[LF_LEAP_TEXT_SIZE];   /**< remarks (stop moved off a collinear pose ...) */
    /* lift-off state of the rigid vehicle (valid when lifted_off) */
    double t_s;                  /**< lift-off time (= stance time) */
    double x_m, z_m;             /**< vehicle CoM */
    double vx_m_s, vz_m_s;       /**< vehicle CoM velocity */
    double pitch_rad;            /**< body pitch */
    double q_rad_s;              /**< pitch rate of the rigid vehicle */
    double mass_kg;              /**< vehicle mass (body + legs); set also without lift-off */
    double inertia_kg_m2;        /**< pitch inertia about the vehicle CoM, leg locked at the
                                      lift-off pose (at the crouch without lift-off) */
    double body_dx_m, body_dz_m; /**< body CoM minus vehicle CoM, world axes at lift-off */
    double crank_rad;            /**< locked crank angle */
    double foot_rad;             /**< foot rotation at lift-off (toe mode) */
    /* the moving chain at the lift-off instant, just before the lock (valid when lifted_off):
     * index LF_CHAIN_BODY the body, LF_GROUND..LF_ROCKER the leg links (linkage.h) */
    lf_leap_link_state links[LF_CHAIN_NBODIES];
    double body_q_rad_s;             /**< the body's own pitch rate just before the lock */
    double momentum_x_N_s;           /**< linear momentum of all bodies, x (= mass_kg vx_m_s) */
    double momentum_z_N_s;           /**< ... z */
    double angular_momentum_kg_m2_s; /**< about the vehicle CoM (= inertia_kg_m2 q_rad_s) */
    double kinetic_prelock_J;        /**< kinetic energy just before the lock */
    /* summary */
    double stance_time_s;
    double liftoff_speed_m_s;       /**< |vehicle CoM velocity| after the lock */
    double liftoff_angle_rad;       /**< its direction above the horizontal */
    double body_speed_m_s;          /**< body CoM speed just before the lock */
    double peak_grf_N, peak_grf_bw; /**< peak normal ground reaction (and in vehicle weights) */
    double peak_tangential_N;       /**< peak |tangential ground reaction| */
    double peak_resultant_N;        /**< peak magnitude of the ground reaction */
    double peak_speed_m_s;          /**< highest vehicle CoM speed in the stance */
    double peak_kinetic_J;          /**< highest kinetic energy in the stance */
    double spring_energy_J;         /**< spring energy released by lift-off */
    double spring_initial_J;        /**< spring energy stored at the crouch */
    double kinetic_liftoff_J;       /**< kinetic energy after the lock */
    double lock_loss_J;             /**< kinetic energy lost in the lock */
    double damping_loss_J;          /**< energy dissipated by joint damping */
    double energy_efficiency;       /**< kinetic_liftoff_J / spring_energy_J */
    double stop_rad;                /**< effective mechanical stop (crank angle) */
    int stop_moved;                 /**< 1: the stop was moved off a collinear pose */
    int slipped;                    /**< 1: |F_t| exceeded mu N in the stance */
    double slip_time_s;             /**< first instant of slip (-1: none) */
    double max_friction_ratio;      /**< max |F_t| / N in the stance */
    /* the sliding foot (slip = coulomb; all 0 with slip = off) */
    double slip_distance_m; /**< foot displacement along the ground at lift-off (forward +) */
    double slip_duration_s; /**< time the foot spent sliding */
    int slip_phases;        /**< number of slide intervals */
    double slip_speed_liftoff_m_s; /**< foot slip velocity at lift-off */
    double friction_loss_J;  /**< energy dissipated by the sliding friction, int mu_k N |s'| dt */
    double ext_work_J;       /**< work of the external hook in the stance */
    int heel_lifted;         /**< toe mode: the heel left the ground */
    double heel_lift_time_s; /**< -1: never */
    /* flight */
    int apex_reached;
    double apex_time_s, apex_height_m; /**< vehicle CoM */
    int touched_down;
    double touchdown_time_s;
    double range_m;    /**< vehicle CoM x at the end minus at the crouch */
    double end_time_s; /**< last simulated time */
    /* bookkeeping */
    long nsteps, nrhs;
    size_t nsamples;       /**< samples written */
    size_t nsamples_total; /**< samples produced (may exceed the capacity) */
} lf_leap_result;

/** Options of a run (physics comes from the definitions). */
typedef struct lf_leap_opts {
    lf_leap_ext_fn ext; /**< external force on the body, or NULL */
    void *ext_user;
    int ext_in_flight;       /**< 1: apply ext also after lift-off (default 1) */
    int stance_only;         /**< 1: end at lift-off (no ballistic flight) */
    lf_leap_sample *samples; /**< caller buffer, or NULL */
    size_t samples_cap;
} lf_leap_opts;

LF_API void lf_leap_opts_default(lf_leap_opts *o);

/**
 * Simulate the leap: stance from rest at the crouch until lift-off (normal
 * force zero, or the stop) or failure to leave the ground; lock; ballistic
 * flight until touchdown or max_flight_time_s. Returns LF_OK when the
 * simulation ran, whatever its outcome (r->lifted_off, r->reason); LF_EINVAL
 * / LF_EASSEMBLY for bad input, LF_ESOLVER for an integrator failure,
 * LF_EMODEL when the external-force hook returned non-zero (the run stops).
 */
LF_API lf_status lf_leap_run(const lf_leg_def *leg, const lf_body_def *body,
                             const lf_spring_def *spring, const lf_leap_def *leap,
                             const lf_leap_opts *o, lf_leap_result *r, lf_error *err);

/** Number of samples a run of these definitions may produce at most (capped at 1e8).
 *  For definitions lf_leap_run rejects (a sample spacing not finite and > 0, a time
 *  limit not finite and >= 0, NULL) it returns the fixed margin of 256. */
LF_API size_t lf_leap_samples_bound(const lf_leap_def *leap);

/** Result of spring sizing. */
typedef struct lf_leap_sizing {
    int found;
    int param;        /**< ::lf_size_param */
    double value;     /**< the stiffness (N*m/rad) or windup (rad) found */
    double speed_m_s; /**< lift-off speed it gives */
    int iterations;
    char reason[LF_LEAP_TEXT_SIZE];
} lf_leap_sizing;

/**
 * Find the stiffness or windup (leap->size_param) that gives lift-off speed
 * @p target_m_s: bracketed by steps of a factor 1.5 from the configured value
 * (stiffness within [1e-6, 1e4] N*m/rad, windup within [1e-6 rad, the last
 * twist of the torque table or 2 pi]), then regula falsi with the Illinois
 * modification (at most 200 steps; no GSL). The sized spring keeps the crouch
 * windup explicitly (preload = windup). On success @p spring_out holds the
 * sized spring. LF_EMODEL with the reason (also in @p s) when the target is
 * not bracketed or the speed jumps across it (the lift-off cause changes);
 * LF_EINVAL for size_param = stiffness with a torque table.
 */
LF_API lf_status lf_leap_size_spring(const lf_leg_def *leg, const lf_body_def *body,
                                     const lf_spring_def *spring, const lf_leap_def *leap,
                                     double target_m_s, lf_spring_def *spring_out,
                                     lf_leap_sizing *s, lf_error *err);

/**
 * Write the vehicle (leg four-bar, body, spring, stop, ground contacts) as a
 * MuJoCo MJCF model into @p buf (NUL-terminated, at most @p cap bytes).
 * Returns the length of the full text like snprintf (so a first call with
 * cap 0 sizes the buffer), or -1 with @p err set.
 */
LF_API long lf_leap_export_mjcf(const lf_leg_def *leg, const lf_body_def *body,
                                const lf_spring_def *spring, const lf_leap_def *leap, char *buf,
                                size_t cap, lf_error *err);

#ifdef __cplusplus
}
#endif
#endif

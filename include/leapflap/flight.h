/* SPDX-License-Identifier: MIT */
/**
 * @file flight.h
 * @brief The flight stage: longitudinal rigid-body flight of body, flapping
 *        wings and tail from lift-off (or a given state), ground contact,
 *        the hand-over from leg force to wing force, steady-state detection,
 *        periodic trim by shooting with Floquet stability, and the whole
 *        pipeline design -> leap -> flight in one thread-safe call.
 *
 * Frames and signs (docs/flight.md): world x forward (horizontal), z up
 * (height above the ground); body axes FRD (u forward, w down), pitch
 * positive nose-up, pitch rate q positive nose-up. The flight states are
 * x, z, u, w, pitch, q plus the wings' separation states.
 *
 * Nothing here prints, exits or keeps global state; every call owns its
 * integrators and wing objects, so cases may run in parallel threads.
 *
 * Ownership and thread safety: results and sample arrays are the caller's
 * storage (nothing returned needs freeing; the name functions return static
 * strings); calls are thread-safe on distinct output arguments.
 */
#ifndef LEAPFLAP_FLIGHT_H
#define LEAPFLAP_FLIGHT_H

#include <stddef.h>

#include "leapflap/aero.h"
#include "leapflap/common.h"
#include "leapflap/config.h"
#include "leapflap/leap.h"

#ifdef __cplusplus
extern "C" {
#endif

struct lf_model; /* include/leapflap/model.h */

/* ---- definitions (config sections [flight], [tail], [drive], [trim], [run]) ---- */

/** Where a flight starts. */
typedef enum lf_flight_start {
    LF_START_LEAP = 0,  /**< from the leap stage's lift-off state (pipeline) */
    LF_START_GIVEN = 1, /**< from the given initial state of [flight] */
    LF_START_GROUND = 2 /**< at rest on the ground (e.g. wings flapping, no leap) */
} lf_flight_start;

/** What happens at a touchdown after the vehicle has been airborne. */
typedef enum lf_touchdown_action {
    LF_TOUCHDOWN_STOP = 0,    /**< end the flight at the first touchdown */
    LF_TOUCHDOWN_CONTINUE = 1 /**< bounce, slide or sit on the ground until t_end */
} lf_touchdown_action;

/** The pitch rate the flight takes over from the leap. */
typedef enum lf_liftoff_rotation {
    LF_ROTATION_LEAP = 0,    /**< the locked vehicle's pitch rate from the leap */
    LF_ROTATION_NONE = 1,    /**< zero: the paper's assumption (its model shows no rotation) */
    LF_ROTATION_CONSERVE = 2 /**< recommended: velocity and pitch rate from the linear and
                                  angular momentum of all bodies (body + leg links) about the
                                  vehicle CoM at lift-off, computed in the hand-over */
} lf_liftoff_rotation;

/** Name of a ::lf_liftoff_rotation ("leap", "none", "conserve"; "?" otherwise). */
LF_API const char *lf_liftoff_rotation_name(int rotation);

/** [flight]: body, ground, run control, steady-state and failure criteria. */
typedef struct lf_flight_def {
    int start;                  /**< ::lf_flight_start */
    int aero;                   /**< 1: wings, tail and body drag on; 0: ballistic */
    double mass_kg;             /**< 0: from the vehicle ([body] + [leg]) */
    double pitch_inertia_kg_m2; /**< about the CG; 0: from the vehicle */
    /* given initial state (start = given) */
    double x0_m, z0_m; /**< position (z = height above the ground) */
    double speed0_m_s; /**< speed of the CG */
    double path0_rad;  /**< flight-path angle, climb positive */
    double pitch0_rad; /**< body pitch */
    double q0_rad_s;   /**< pitch rate */
    /* body */
    double body_cda_m2;          /**< drag area Cd*A with the legs folded (after lift-off) */
    double body_cda_legs_m2;     /**< drag area Cd*A with the legs out (stance, on the ground) */
    double hinge_x_m, hinge_z_m; /**< wing hinge relative to the CG, body axes FRD */
    /* ground */
    double ground_z_m;       /**< CG height when resting on the ground */
    double friction;         /**< Coulomb friction coefficient on the ground */
    double restitution;      /**< normal coefficient of restitution at an impact */
    double bounce_min_m_s;   /**< below this rebound speed the vehicle stays on the ground */
    double crash_speed_m_s;  /**< touchdown normal speed above which it is a crash */
    int touchdown;           /**< ::lf_touchdown_action */
    double liftoff_height_m; /**< height above ground_z_m that counts as airborne */
    int liftoff_rotation;    /**< ::lf_liftoff_rotation */
    /* run control */
    double t_end_s;          /**< flight duration from its start */
    double output_dt_s;      /**< spacing of the time-series samples */
    double rtol, atol;       /**< integrator tolerances */
    double separation_atol;  /**< absolute tolerance of the wing's separation states (1) */
    double nonlin_conv_coef; /**< corrector convergence-test coefficient (CVODE nlscoef) */
    double max_step_s;       /**< largest integrator step (0: a tenth of a flap period) */
    int added_mass_coupling; /**< 1: solve the wing loads' dependence on qdot consistently */
    /* steady state and failure */
    int steady_cycles;      /**< consecutive cycle averages compared */
    double steady_tol_m_s;  /**< max spread of cycle-mean airspeed and climb rate */
    double steady_window_s; /**< averaging window when the wings do not flap */
    double stall_speed_m_s; /**< cycle-mean airspeed below which an airborne vehicle stalls */
    double stall_alpha_rad; /**< cycle-mean body angle of attack beyond which it stalls */
    double pitch_limit_rad; /**< |pitch| beyond this: divergence (tumbling) */
    /* a vertical gust (docs/flies.md): off by default */
    int gust_shape;         /**< 0 off, 1 one_minus_cosine, 2 step */
    double gust_speed_m_s;  /**< upward air speed at the gust's peak */
    double gust_start_s;    /**< time the gust begins (the simulation's clock) */
    double gust_duration_s; /**< its length */
    double speed_limit_m_s; /**< airspeed beyond this: divergence */
} lf_flight_def;

/** [tail]: quasi-steady horizontal tail (spec aero-mst §5.2). */
typedef struct lf_tail_def {
    int enabled;             /**< 1: tail on */
    double area_m2;          /**< planform area */
    double aspect_ratio;     /**< for the lift slope 2*pi*AR/(AR+2) */
    double cla_per_rad;      /**< lift slope; 0: from the aspect ratio */
    double arm_m;            /**< CG to the tail's aerodynamic centre, behind the CG */
    double height_m;         /**< tail above (+) the CG */
    double incidence_rad;    /**< incidence relative to the body axis, nose-up + */
    double cd0;              /**< zero-lift drag coefficient */
    double cd90;             /**< drag coefficient broadside (90 deg) */
    double downwash_factor;  /**< epsilon = factor * 2 C_L,wing / (pi AR_wing) */
    double max_downwash_rad; /**< clamp of |epsilon| (low-speed guard, P15) */
} lf_tail_def;

/** Frequency schedule of the drive. */
typedef enum lf_drive_schedule {
    LF_DRIVE_OFF = 0,      /**< wings held still (gliding) */
    LF_DRIVE_CONSTANT = 1, /**< constant frequency from the start event */
    LF_DRIVE_RAMP = 2      /**< linear ramp from a start frequency over ramp_time_s */
} lf_drive_schedule;

/** When the drive starts. */
typedef enum lf_drive_start {
    LF_DRIVE_AT_LIFTOFF = 0, /**< at lift-off (the wings are held during the stance) */
    LF_DRIVE_AT_STANCE = 1   /**< at the start of the stance (wing force enters the leap) */
} lf_drive_start;

/** How the flapping axis' pitch relative to the wind (theta_a) is set. */
typedef enum lf_theta_a_mode {
    LF_THETA_A_BODY = 0, /**< theta_a = wing incidence + body angle of attack (free body) */
    LF_THETA_A_HOLD = 1  /**< flapping axis servoed so that theta_a = wing theta_a (the paper's
                              state variable) */
} lf_theta_a_mode;

/** [drive]: frequency schedule and theta_a. The frequency and theta_a values
 *  themselves are the wing's ([wing] frequency_hz, theta_a_rad). */
typedef struct lf_drive_def {
    int schedule;         /**< ::lf_drive_schedule */
    int start;            /**< ::lf_drive_start */
    double delay_s;       /**< delay after the start event */
    double ramp_time_s;   /**< ramp duration (schedule = ramp) */
    double ramp_start_hz; /**< frequency at the start of the ramp */
    int theta_a_mode;     /**< ::lf_theta_a_mode */
} lf_drive_def;

/** Trim conditions. */
typedef enum lf_trim_condition {
    LF_TRIM_LEVEL = 0,      /**< level flight (mean climb 0) at speed_m_s: two unknowns */
    LF_TRIM_CLIMB = 1,      /**< mean climb rate = climb_rate_m_s, speed free: one unknown */
    LF_TRIM_SPEED = 2,      /**< mean airspeed = speed_m_s, climb free: one unknown */
    LF_TRIM_SPEED_CLIMB = 3 /**< both given: two unknowns */
} lf_trim_condition;

/** Trim unknowns. */
typedef enum lf_trim_unknowns {
    LF_TRIM_FREQ = 0,    /**< flapping frequency */
    LF_TRIM_THETA_A = 1, /**< theta_a (wing incidence) */
    LF_TRIM_TAIL = 2,    /**< tail incidence */
    LF_TRIM_FREQ_THETA_A = 3,
    LF_TRIM_FREQ_TAIL = 4,
    LF_TRIM_THETA_A_TAIL = 5
} lf_trim_unknowns;

/** [trim]: periodic trim by shooting over one flap period. */
typedef struct lf_trim_def {
    int condition;           /**< ::lf_trim_condition */
    int unknowns;            /**< ::lf_trim_unknowns */
    double speed_m_s;        /**< requested mean airspeed */
    double climb_rate_m_s;   /**< requested mean climb rate */
    int max_iter;            /**< Newton iterations */
    double tol;              /**< convergence: scaled residual max-norm */
    double fd_step;          /**< relative finite-difference step of the Jacobian */
    double rtol;             /**< integrator tolerance inside the shooting */
    int settle_periods;      /**< periods simulated from the guess before Newton */
    int verify_periods;      /**< periods re-simulated from the trim to check it */
    int guess;               /**< ::lf_trim_guess */
    int jacobian;            /**< ::lf_trim_jacobian */
    double max_frequency_hz; /**< highest frequency the averaged model's margins consider */
    double tail_travel_rad;  /**< tail incidence range +-travel of the pitch-trim margin */
    double margin_tolerance; /**< epsilon of the verdict: a margin below -epsilon: no orbit */
    int separation;          /**< ::lf_trim_separation */
} lf_trim_def;

/** How the shooting makes the wings' separation states periodic. */
typedef enum lf_trim_separation {
    LF_TRIM_SEP_NEWTON = 0,     /**< Newton unknowns beside u, w, q, pitch (a square system) */
    LF_TRIM_SEP_FIXED_POINT = 1 /**< fixed-point iteration beside Newton (the earlier method) */
} lf_trim_separation;

/** Initial guess of the shooting. */
typedef enum lf_trim_guess {
    LF_TRIM_GUESS_AVERAGED = 0, /**< the cycle-averaged model's trim (settle if it fails) */
    LF_TRIM_GUESS_SETTLE = 1    /**< settle_periods simulated from level flight at speed_m_s */
} lf_trim_guess;

/** Finite differences of the shooting Jacobian. */
typedef enum lf_trim_jacobian {
    LF_TRIM_JAC_FORWARD = 0, /**< one-sided, step fd_step * max(|z|, z_typ) */
    LF_TRIM_JAC_CENTRAL = 1  /**< central, the same step (twice the integrations) */
} lf_trim_jacobian;

/** [run]: the paper's cases run by `leapflap run` (ERRATA, end). */
typedef struct lf_run_def {
    int ballistic; /**< leap with the wings off */
    int no_leap;   /**< wings flapping, no leap, at no_leap_count frequencies */
    double no_leap_min_hz, no_leap_max_hz; /**< frequency range of the no-leap case */
    int no_leap_count;                     /**< number of frequencies (evenly spaced) */
    double no_leap_time_s;                 /**< duration of each no-leap run */
    double case1_liftoff_m_s;              /**< text: 8.8 m/s leap ... */
    double case1_hz;                       /**< ... with 1 Hz flapping ... */
    double case1_theta_a_rad;              /**< ... and theta_a = 4.5 deg */
    double case1b_liftoff_m_s;             /**< Fig. 13 caption: 10 m/s (ERRATA #13); 0: skip */
    double case2_liftoff_m_s;              /**< text: 9.2 m/s leap ... */
    double case2_hz;                       /**< ... with 5 Hz flapping */
    double case2_theta_a_rad;              /**< theta_a of case 2 (the paper: same as case 1) */
    double t_end_s;                        /**< flight duration of the leap cases */
} lf_run_def;

LF_API extern const lf_param_table lf_flight_table;
LF_API extern const lf_param_table lf_tail_table;
LF_API extern const lf_param_table lf_drive_table;
LF_API extern const lf_param_table lf_trim_table;
LF_API extern const lf_param_table lf_run_table;

LF_API void lf_flight_default(lf_flight_def *d);
LF_API void lf_tail_default(lf_tail_def *d);
LF_API void lf_drive_default(lf_drive_def *d);
LF_API void lf_trim_default(lf_trim_def *d);
LF_API void lf_run_default(lf_run_def *d);

/** Most time-series samples one flight may produce: [flight] t_end_s over the sample spacing
 *  ([flight] output_dt_s, or lf_pipeline_opts::sample_dt_s) must not exceed it. */
#define LF_FLIGHT_MAX_SAMPLES 10000000

/** Checks of the flight-related sections of @p m, for models filled in code as for
 *  configuration files: every field of [flight], [tail], [drive], [trim] and [run] against the
 *  range of its parameter table row (doubles finite and in range, booleans 0 or 1, enums one of
 *  the choices), t_end_s / output_dt_s <= LF_FLIGHT_MAX_SAMPLES, then the cross-field checks.
 *  LF_EINVAL names the key, its value and the allowed range. */
LF_API lf_status lf_flight_validate(const struct lf_model *m, lf_error *err);

/* ---- results ---------------------------------------------------------------- */

/** Phase of one sample. */
typedef enum lf_flight_phase {
    LF_PHASE_STANCE = 0, /**< on the leg (leap stage) */
    LF_PHASE_AIR = 1,    /**< airborne */
    LF_PHASE_SLIDE = 2,  /**< on the ground, sliding */
    LF_PHASE_SIT = 3     /**< on the ground, at rest */
} lf_flight_phase;

/** One time-series sample (world x forward, z up; body axes FRD). */
typedef struct lf_flight_sample {
    double t_s;
    double x_m, z_m;             /**< CG position, z = height */
    double u_m_s, w_m_s;         /**< body-axis velocity of the CG */
    double pitch_rad, q_rad_s;   /**< pitch and pitch rate */
    double vx_m_s, vz_m_s;       /**< world velocity (vz = climb rate) */
    double airspeed_m_s;         /**< |velocity| (still air) */
    double alpha_rad;            /**< body angle of attack atan2(w, u) */
    double lift_N, thrust_N;     /**< wings: lift and thrust (wind axes) */
    double aero_fx_N, aero_fz_N; /**< all aerodynamic force (wings, tail, body), world axes */
    double tail_lift_N;          /**< tail lift */
    double leg_fx_N, leg_fz_N;   /**< leg / ground force on the vehicle, world axes */
    double frequency_hz;         /**< instantaneous flapping frequency */
    double beta_rad;             /**< flapping angle */
    double theta_a_rad;          /**< flapping-axis pitch relative to the wind, as the wings saw */
    double power_W;              /**< aerodynamic input power of the wings */
    int phase;                   /**< ::lf_flight_phase */
    /* [control] enabled only (0 otherwise) */
    double elevator_rad;        /**< elevator deflection (tail incidence - [tail] incidence) */
    double elevator_cmd_rad;    /**< elevator command held */
    double elevator_rate_rad_s; /**< elevator rate */
    double frequency_cmd_hz;    /**< frequency command held (after its limits) */
    double frequency_rate_hz_s; /**< rate of the flapping frequency */
    double elec_power_W;        /**< electrical power, max(wing power, 0) / drive efficiency */
    int control_mode;           /**< 0 launch (open loop), 1 loops engaged */
} lf_flight_sample;

/** Outcome of a flight. */
typedef enum lf_flight_outcome {
    LF_OUT_STEADY = 0,     /**< steady flight reached */
    LF_OUT_TIME_LIMIT = 1, /**< still airborne at t_end, not steady */
    LF_OUT_CRASH = 2,      /**< hit the ground after having been airborne */
    LF_OUT_STALL = 3,      /**< airspeed or angle of attack beyond the stall criteria */
    LF_OUT_DIVERGED = 4,   /**< tumbling (pitch) or runaway speed */
    LF_OUT_NO_LIFTOFF = 5, /**< never left the ground */
    LF_OUT_GROUNDED = 6    /**< landed and at rest / sliding at t_end (touchdown = continue) */
} lf_flight_outcome;

/** Size of the outcome sentence. */
#define LF_FLIGHT_REASON_SIZE 320

/** Steady state (criterion in docs/flight.md). */
typedef struct lf_flight_steady {
    int reached;
    double speed_m_s;      /**< mean airspeed over the last cycles */
    double vx_m_s;         /**< mean horizontal speed */
    double climb_rate_m_s; /**< mean climb rate */
    double path_angle_rad; /**< atan2(climb, vx) */
    double time_s;         /**< instant the criterion was met */
} lf_flight_steady;

/** Actuator use of a controlled flight ([control] enabled; zero otherwise). */
typedef struct lf_flight_control {
    int enabled;
    double engage_time_s;                      /**< loops engaged (-1: never) */
    long updates;                              /**< controller updates (one per flap cycle) */
    double time_elevator_travel_s;             /**< elevator command held at its travel limit */
    double time_elevator_rate_s;               /**< elevator servo at its rate limit */
    double time_frequency_max_s;               /**< frequency command held at frequency_max_hz */
    double time_power_limit_s;                 /**< frequency command held at the power limit */
    double time_frequency_rate_s;              /**< motor at its spin-up rate limit */
    double elevator_min_rad, elevator_max_rad; /**< range of the deflection flown */
    double max_abs_elevator_rate_rad_s;        /**< at the samples and updates */
    double frequency_min_hz, frequency_max_hz; /**< range of the frequency flown (airborne) */
    double max_abs_frequency_rate_hz_s;
    double max_cycle_elec_power_W; /**< largest cycle-mean electrical power */
    double elec_energy_J;          /**< electrical energy drawn */
} lf_flight_control;

/** Result of one flight. */
typedef struct lf_flight_result {
    int outcome;                        /**< ::lf_flight_outcome */
    char reason[LF_FLIGHT_REASON_SIZE]; /**< the outcome in words, with the time */
    double event_time_s;                /**< time of the crash / stall / divergence, or the end */
    lf_flight_steady steady;
    double t0_s, t_end_s;          /**< start and end of the flight */
    double max_z_m;                /**< highest CG height */
    double range_m;                /**< horizontal distance flown (x at the end - x at start) */
    double final[6];               /**< x, z, u, w, pitch, q at the end */
    double last_speed_m_s;         /**< mean airspeed over the last cycle (NAN: none complete) */
    double last_climb_m_s;         /**< mean climb rate over the last cycle (NAN: none complete) */
    double max_carry_fraction;     /**< largest cycle-mean vertical aero force / weight (NAN: no
                                        complete cycle) */
    double carry_time_s;           /**< first instant the cycle-mean vertical aero force reaches the
                                        weight (NaN-free: -1 if never) */
    double mass_kg, inertia_kg_m2; /**< the vehicle flown */
    double energy_initial_J;       /**< mechanical energy (kinetic + potential) at the start */
    double energy_final_J;         /**< ... at the end */
    double work_aero_J;            /**< work of the aerodynamic forces (wings, tail, body) */
    double work_ground_J;          /**< work of the ground (friction, impacts) */
    int touchdowns;                /**< number of ground impacts */
    long nsteps, nrhs;             /**< integrator statistics */
    size_t nsamples;               /**< samples written into the caller's buffer */
    size_t nsamples_total;         /**< samples produced (may exceed the buffer) */
    lf_flight_control control;     /**< actuator use ([control] enabled) */
} lf_flight_result;

/** Momentum and energy through the hand-over from the leap to the flight
 *  (lf_pipeline_result::handover; valid when the leap lifted off). "Before":
 *  the moving chain at the lift-off instant (lf_leap_result::links); "after":
 *  the flight's initial state, P = M v0, H = I_G q0, T = M |v0|^2 / 2 +
 *  I_G q0^2 / 2. T_before - T_after = lock_loss_J + rotation_removed_J. */
typedef struct lf_handover {
    int valid;                           /**< 1: a leap lifted off and the flight took it over */
    int rotation;                        /**< ::lf_liftoff_rotation used */
    double px_before_N_s, pz_before_N_s; /**< linear momentum of all bodies */
    double h_before_kg_m2_s;             /**< angular momentum about the vehicle CoM */
    double kinetic_before_J;             /**< kinetic energy of the moving chain */
    double body_q_before_rad_s;          /**< the body's own pitch rate */
    double px_after_N_s, pz_after_N_s;   /**< M v0 of the flight's initial state */
    double h_after_kg_m2_s;              /**< I_G q0 */
    double kinetic_after_J;              /**< kinetic energy of the flight's initial state */
    double q_after_rad_s;                /**< q0 */
    double lock_loss_J;        /**< the legs' relative motion stopped (momentum conserved) */
    double rotation_removed_J; /**< kinetic energy of the rotation not taken over
                                    (none: I_G q^2 / 2; else round-off) */
} lf_handover;

/** Options of a pipeline or flight run (the physics comes from the model). */
typedef struct lf_pipeline_opts {
    lf_flight_sample *samples; /**< caller buffer for the time series (stance + flight), or NULL */
    size_t samples_cap;        /**< its capacity */
    double sample_dt_s;        /**< sample spacing; 0: [flight] output_dt_s; else finite, > 0
                                    and t_end_s / sample_dt_s <= LF_FLIGHT_MAX_SAMPLES */
    int stop_at_steady;        /**< 1: end the flight once steady state is detected */
    int skip_flight;           /**< 1: stop after the leap (leap-only sweeps) */
} lf_pipeline_opts;

LF_API void lf_pipeline_opts_default(lf_pipeline_opts *o);

/** Result of design -> leap -> flight. */
typedef struct lf_pipeline_result {
    int leap_run;   /**< 1: the leap stage ran (start = leap) */
    int lifted_off; /**< the leap ended in lift-off */
    double liftoff_time_s;
    double liftoff_speed_m_s;
    double liftoff_angle_rad; /**< direction of the lift-off velocity above the horizontal */
    double liftoff_z_m;
    double stance_time_s;
    double peak_leg_force_N; /**< peak ground reaction during the stance */
    double peak_aero_fz_N;   /**< peak vertical aerodynamic force during the stance */
    double mass_kg, inertia_kg_m2;
    double liftoff_pitch_rad; /**< body pitch at lift-off (leap) */
    double liftoff_q_rad_s;   /**< the locked vehicle's pitch rate at lift-off (leap) */
    lf_flight_result flight;  /**< the flight (flight.outcome NO_LIFTOFF if no lift-off) */
    size_t nsamples;          /**< samples written into opts->samples (stance + flight) */
    size_t nsamples_total;    /**< samples produced (may exceed the buffer) */
    lf_handover handover;     /**< momentum and energy through the hand-over (leap start) */
} lf_pipeline_result;

/**
 * Momenta of a set of rigid bodies moving in the x-z plane (docs/flight.md,
 * "Hand-over"): M = sum m_i, r_G = sum m_i r_i / M, P = sum m_i v_i,
 * H_G = sum I_i w_i + m_i (r_i - r_G) x v_i, I_G = sum I_i + m_i |r_i - r_G|^2,
 * T = sum m_i |v_i|^2 / 2 + I_i w_i^2 / 2.
 */
typedef struct lf_momenta {
    double mass_kg;        /**< M */
    double x_m, z_m;       /**< r_G */
    double px_N_s, pz_N_s; /**< P */
    double h_kg_m2_s;      /**< H_G (nose-up +) */
    double inertia_kg_m2;  /**< I_G */
    double kinetic_J;      /**< T */
} lf_momenta;

/** Sum the momenta of @p n bodies. LF_EINVAL (naming the body and the value) for n = 0,
 *  a negative or non-finite mass or inertia, a non-finite state, or a total mass <= 0. */
LF_API lf_status lf_momenta_of(const lf_leap_link_state *bodies, size_t n, lf_momenta *out,
                               lf_error *err);

/**
 * Run the whole pipeline for @p m: the leg design and the leap (with the
 * wings flapping during the stance if [drive] start = stance), then the
 * flight from the lift-off state, or the flight alone if [flight] start is
 * given or ground. No files, no printing, thread-safe (@p m is read only).
 * Returns LF_OK when the simulation ran, whatever its outcome (see
 * r->flight.outcome and r->flight.reason); otherwise the error: invalid
 * input (LF_EINVAL: lf_flight_validate, the leap stage's checks and @p o's
 * sample_dt_s; LF_EASSEMBLY: the leg cannot be assembled), an integrator
 * failure (LF_ESOLVER) or an allocation failure (LF_ENOMEM).
 */
LF_API lf_status lf_pipeline_run(const struct lf_model *m, const lf_pipeline_opts *o,
                                 lf_pipeline_result *r, lf_error *err);

/** Name of a flight outcome ("steady", "crash", ...). */
LF_API const char *lf_flight_outcome_name(int outcome);

/* ---- trim ------------------------------------------------------------------- */

/** Largest number of shooting states (u, w, q, pitch + one separation state per strip, up to
 *  the aero stage's LF_WING_MAX_STRIPS = 200). */
#define LF_TRIM_MAX_STATES 204

/** Why the trim's Newton iteration stopped. */
typedef enum lf_trim_stop {
    LF_TRIM_STOP_CONVERGED = 0,   /**< scaled residual and separation drift <= tol */
    LF_TRIM_STOP_NO_ORBIT = 1,    /**< the averaged model's margins: no orbit can exist */
    LF_TRIM_STOP_LOCAL_MIN = 2,   /**< a local minimum of 1/2 |r|^2 (no descent, |J^T r| small) */
    LF_TRIM_STOP_INTEGRATION = 3, /**< a shooting integration failed */
    LF_TRIM_STOP_BUDGET = 4       /**< max_iter used up */
} lf_trim_stop;

/** The cycle-averaged quasi-steady model's trim and margins (body state frozen,
 *  loads averaged over a flap cycle; docs/flight.md). Margins are NAN when not
 *  evaluated; a margin below -margin_tolerance means no periodic orbit can exist. */
typedef struct lf_trim_avg {
    int evaluated;                                        /**< 1: the averaged model ran */
    int found;                                            /**< 1: its trim converged */
    int feasible;                                         /**< 0: a margin says no orbit exists */
    double speed_m_s, climb_m_s, alpha_rad, pitch_rad;    /**< its trimmed flight */
    double frequency_hz, theta_a_rad, tail_incidence_rad; /**< its trimmed parameters */
    double mean_power_W;                                  /**< mean wing power at its trim */
    double cl_required;      /**< 2 m g cos(gamma) / (rho V^2 S), S = the wings' area */
    double cl_max;           /**< largest cycle-mean C_L over the angle-of-attack scan */
    double cl_max_alpha_rad; /**< the angle of attack of cl_max (the stall angle) */
    double cl_max_frequency_hz;
    double margin_lift;   /**< cl_max / cl_required - 1 */
    double margin_thrust; /**< (N - m g sin gamma) / (m g) at the highest frequency considered */
    double margin_pitch;  /**< tail: min(travel - i, i + travel) / (2 travel); NAN without */
    double margin_stall;  /**< (alpha_s - alpha*) / alpha_s */
    char verdict[LF_FLIGHT_REASON_SIZE]; /**< in words */
} lf_trim_avg;

/** Result of a periodic trim. */
typedef struct lf_trim_result {
    int found;                          /**< 1: converged */
    char reason[LF_FLIGHT_REASON_SIZE]; /**< why not, or a summary */
    int iterations;
    double residual; /**< max-norm of the shooting residual (SI units) and the separation drift */
    double frequency_hz, theta_a_rad, tail_incidence_rad; /**< the trimmed parameters */
    double period_s;
    int nstates;                   /**< size of x0 */
    double x0[LF_TRIM_MAX_STATES]; /**< u, w, q, pitch, wing states at the period start */
    double mean_speed_m_s, mean_climb_m_s, mean_alpha_rad, mean_pitch_rad;
    double mult_re[LF_TRIM_MAX_STATES], mult_im[LF_TRIM_MAX_STATES]; /**< Floquet multipliers */
    int nmult;
    double max_abs_multiplier;
    int stable;          /**< all |mu| < 1 */
    double verify_drift; /**< max deviation from x0 at period ends over verify_periods */
    int stop;            /**< ::lf_trim_stop */
    double mean_power_W; /**< mean wing (shaft) power over the orbit */
    lf_trim_avg avg;     /**< the averaged model (guess and margins) */
} lf_trim_result;

/** Periodic trim of @p m's flight for [trim]'s condition; Floquet multipliers. The
 *  cycle-averaged model runs first (r->avg: margins, verdict, guess): when a margin says no
 *  orbit can exist, r->stop = LF_TRIM_STOP_NO_ORBIT and nothing is shot.
 *  Returns LF_OK when the trim was found, LF_EMODEL with the reason when not,
 *  LF_EINVAL for invalid input (lf_flight_validate's checks, except those about the
 *  flight's start and its samples). */
LF_API lf_status lf_trim_run(const struct lf_model *m, lf_trim_result *r, lf_error *err);

/** lf_trim_run starting from a found trim @p guess of a nearby model (continuation along a
 *  trim curve): its state and parameters are the first guess, the averaged model gives the
 *  margins and the fallback guess. @p guess may be NULL or not found (then lf_trim_run). */
LF_API lf_status lf_trim_run_from(const struct lf_model *m, const lf_trim_result *guess,
                                  lf_trim_result *r, lf_error *err);

/** Fly the trimmed orbit of @p t (from lf_trim_run on the same @p m) for
 *  @p periods periods (1 to LF_FLIGHT_MAX_SAMPLES / 100: 100 samples a period)
 *  from its exact initial state, samples into @p s (capacity @p cap, count in *n). */
LF_API lf_status lf_trim_orbit(const struct lf_model *m, const lf_trim_result *t, int periods,
                               lf_flight_sample *s, size_t cap, size_t *n, lf_error *err);

#ifdef __cplusplus
}
#endif
#endif

/* SPDX-License-Identifier: MIT */
/**
 * @file control.h
 * @brief Flight control (config section [control], docs/control.md): actuators with limits
 *        (an all-moving tail elevator with travel, rate limit and servo lag; the flapping
 *        frequency as the throttle with a continuous flap phase, maximum frequency, motor
 *        power limit, spin-up rate limit and motor lag), sensors (ideal, or with seeded noise
 *        and a delay), a once-per-flap-cycle state feedback on orbit-relative deviations
 *        designed by a discrete LQR on the period map of the trimmed orbit (or given by hand),
 *        integral action with anti-windup, and a launch sequence.
 *
 * With enabled = off (the default) nothing of this runs and every flight is the one without
 * a controller, bit for bit. Nothing here prints, exits or keeps global state.
 *
 * Ownership and thread safety: every function works in the caller's structs and
 * allocates nothing that outlives the call; calls are thread-safe on distinct
 * output arguments (inputs are read only).
 */
#ifndef LEAPFLAP_CONTROL_H
#define LEAPFLAP_CONTROL_H

#include "leapflap/common.h"
#include "leapflap/config.h"
#include "leapflap/flight.h"

#ifdef __cplusplus
extern "C" {
#endif

struct lf_model; /* include/leapflap/model.h */

/** Where the feedback gains come from. */
typedef enum lf_control_gains {
    LF_GAINS_LQR = 0,   /**< discrete LQR on the period map of the trimmed orbit */
    LF_GAINS_MANUAL = 1 /**< the named manual gains of [control] */
} lf_control_gains;

/** [control]: actuators, sensors, controller and launch sequence. */
typedef struct lf_control_def {
    int enabled; /**< 1: the controller flies the vehicle */
    int gains;   /**< ::lf_control_gains */
    /* elevator: tail incidence = [tail] incidence + deflection */
    double elevator_min_rad, elevator_max_rad; /**< travel */
    double elevator_rate_rad_s;                /**< servo rate limit */
    double servo_tau_s;                        /**< servo lag */
    /* motor: the flapping frequency */
    double frequency_max_hz;    /**< largest flapping frequency */
    double frequency_rate_hz_s; /**< spin-up / spin-down rate limit */
    double motor_tau_s;         /**< motor lag */
    double power_max_W;         /**< largest electrical power */
    double drive_efficiency;    /**< shaft power / electrical power */
    /* sensors */
    double gyro_noise_rad_s;   /**< pitch-rate noise (standard deviation per reading) */
    double gyro_bias_rad_s;    /**< constant gyro offset */
    double attitude_noise_rad; /**< pitch-attitude noise */
    double airspeed_noise_m_s; /**< airspeed noise */
    double height_noise_m;     /**< height noise (barometer) */
    double delay_s;            /**< sensing + computing delay of every command */
    double command_rate_hz;    /**< sample rate of the servo and motor commands (0: any time) */
    int seed;                  /**< noise seed */
    /* LQR weights (Bryson: the tolerated deviation of each) */
    double lqr_speed_m_s;      /**< u and w */
    double lqr_rate_rad_s;     /**< q */
    double lqr_pitch_rad;      /**< pitch */
    double lqr_height_m;       /**< height */
    double lqr_int_speed_m;    /**< integral of the airspeed error */
    double lqr_int_height_m_s; /**< integral of the height error */
    double lqr_elevator_rad;   /**< elevator command */
    double lqr_frequency_hz;   /**< frequency command */
    /* manual gains (gains = manual); commands = trim - gain * deviation */
    double k_elevator_pitch;       /**< rad per rad */
    double k_elevator_rate;        /**< rad per rad/s */
    double k_elevator_speed;       /**< rad per m/s */
    double k_frequency_speed;      /**< Hz per m/s */
    double k_frequency_int_speed;  /**< Hz per m */
    double k_frequency_height;     /**< Hz per m */
    double k_frequency_int_height; /**< Hz per m*s */
    /* launch sequence */
    double launch_frequency_hz; /**< motor command from the drive's start to engagement; 0: trim */
    double launch_elevator_rad; /**< elevator deflection held until engagement, from the trim's */
    double engage_delay_s;      /**< loops engage this long after the flight's start */
    /* capture mode between the launch and the loops (capture = on) */
    int capture;                  /**< 1: hold a pitch attitude at full frequency first */
    double capture_pitch_rad;     /**< pitch held, relative to the trimmed orbit's */
    double capture_frequency_hz;  /**< motor command in the capture; 0: frequency_max_hz */
    double capture_speed_tol_m_s; /**< the loops engage when |V - V*| is within this ... */
    double capture_climb_tol_m_s; /**< ... and the climb rate within this of 0 */
    /* start on the trimmed orbit ([flight] start = given) */
    int start_on_trim;        /**< 1: body, wing and actuator states of the [trim] orbit */
    double perturb_speed_m_s; /**< ... with the airspeed raised by this */
    double perturb_pitch_rad; /**< ... the pitch raised by this */
    double perturb_q_rad_s;   /**< ... the pitch rate raised by this */
} lf_control_def;

LF_API extern const lf_param_table lf_control_table;
LF_API void lf_control_default(lf_control_def *d);

/** Most states of the design model: u, w, q, pitch, height, elevator, frequency, two
 *  integrators. */
#define LF_CTRL_NX 9
/** Inputs: elevator, frequency. */
#define LF_CTRL_NU 2
/** Most states of the closed-loop period map (design states + the wing's separation
 *  states). */
#define LF_CTRL_MAX_CL 64

/** The controller designed about a trimmed orbit. */
typedef struct lf_control_design {
    double frequency_hz, tail_incidence_rad, theta_a_rad; /**< the trim's */
    double elevator_trim_rad;                             /**< its elevator deflection */
    double period_s;
    double x0[5];         /**< trimmed u, w, q, pitch at phase 0; height reference 0 */
    double speed_ref_m_s; /**< |(u, w)| at phase 0 of the orbit */
    double phi[LF_CTRL_NX * LF_CTRL_NX];   /**< period map (row-major), integrators appended */
    double gamma[LF_CTRL_NX * LF_CTRL_NU]; /**< input map */
    double K[LF_CTRL_NU * LF_CTRL_NX];     /**< feedback gains (row-major, 2 x 9) */
    int riccati_iterations;                /**< DARE iterations (0: manual gains) */
    double design_mult_abs[LF_CTRL_NX];    /**< |eig(Phi - Gamma K)|, descending */
    double open_mult_abs[LF_CTRL_NX];      /**< |eig(Phi)| of the 7 plant states, descending */
    int trim_n;                            /**< states of the trim (u, w, q, pitch, wing) */
    double trim_x[LF_TRIM_MAX_STATES];     /**< the trim's state at phase 0 */
    double trim_max_abs_multiplier;        /**< open loop, from lf_trim_run */
} lf_control_design;

/** Design the controller for @p m ([trim] gives the reference orbit, [control] the
 *  actuators and weights): lf_trim_run, the period map by central differences of the
 *  nonlinear simulation with state and input offsets, then the DARE by Riccati iteration
 *  (gains = lqr) or the manual gains. LF_EMODEL when no trim is found or the DARE does not
 *  converge (the message says why), LF_EINVAL for invalid input. */
LF_API lf_status lf_control_design_run(const struct lf_model *m, lf_control_design *d,
                                       lf_error *err);

/** Closed-loop Floquet multipliers of the designed loop: the Jacobian of the nonlinear
 *  closed-loop one-period map (body, height, actuators, separation states, integrators) by
 *  central differences about the trimmed orbit; moduli descending into @p mult_abs (capacity
 *  LF_CTRL_MAX_CL), their count in *n. */
LF_API lf_status lf_control_floquet(const struct lf_model *m, const lf_control_design *d,
                                    double *mult_abs, int *n, lf_error *err);

/** Discrete algebraic Riccati equation P = Q + A'PA - A'PB (R + B'PB)^-1 B'PA by Riccati
 *  iteration from P = Q (GSL LU for the inner solves), gain K = (R + B'PB)^-1 B'PA (m x n).
 *  Row-major A (n x n), B (n x m), Q (n x n), R (m x m). Stops when the max-norm change of P
 *  is <= tol * max(1, |P|); LF_EMODEL after max_iter iterations (not stabilisable, or
 *  too slow: the message says how far it got). n <= 16, m <= 4. */
LF_API lf_status lf_dare(int n, int m, const double *A, const double *B, const double *Q,
                         const double *R, double tol, int max_iter, double *P, double *K,
                         int *iterations, lf_error *err);

#ifdef __cplusplus
}
#endif
#endif

/* SPDX-License-Identifier: MIT */
/**
 * @file aero.h
 * @brief The wings: DeLaurier's Modified Strip Theory (MST) per strip, with an
 *        extension for high relative angle of attack and dynamic stall that
 *        stays finite down to zero airspeed; planforms from independent
 *        inputs; the flapping drive; one flapping condition over a few cycles;
 *        the paper's weight determination L = 1/2 C_L rho V^2 S.
 *
 * Equations: docs/aero.md (spec: aero-mst.md sections 1 and 2.3-2.4).
 *
 * Frames and signs
 * - Body axes FRD: x forward, y right, z down; pitch and pitch rate nose-up +.
 * - MST (DeLaurier): U > 0 free stream; plunge h positive downward; theta the
 *   chord pitch relative to U, nose-up +; theta_a the pitch of the flapping
 *   axis relative to U; beta the flapping (dihedral) angle, wing-up +.
 * - In lf_wing_eval, the strips see U = |(u, w)| and
 *   theta_a = lf_wing_def::theta_a_rad + atan2(w, u): the wing's built-in
 *   flapping-axis incidence (relative to the body x axis) plus the body angle
 *   of attack. With w = 0 (the stand-alone `leapflap aero` case) theta_a is
 *   the def's value. At U = 0, atan2(0, 0) = 0.
 *
 * Thread safety: an lf_wing is read-only after lf_wing_create; any number of
 * threads may call lf_wing_eval on the same wing. Nothing here prints, exits
 * or keeps global state.
 */
#ifndef LEAPFLAP_AERO_H
#define LEAPFLAP_AERO_H

#include <stddef.h>

#include "leapflap/common.h"
#include "leapflap/config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Largest number of strips per wing. */
#define LF_WING_MAX_STRIPS 200
/** Capacity of the chord table (planform = table or strips). */
#define LF_WING_MAX_CHORDS 200
/** Capacity of the flapping-angle table (flap = table). */
#define LF_WING_MAX_FLAP 256

/** Smallest airspeed lf_wing_eval accepts with mst.dynamic_stall = off, m/s: DeLaurier's
 *  small-angle MST divides by U (the extension is valid down to U = 0). */
#define LF_WING_MIN_AIRSPEED_OFF 1e-6

/** Number of force components reported per strip (the paper's 8 per strip). */
#define LF_STRIP_NCOMP 8

/** The force components of one strip, in newtons, index into a strip's
 *  LF_STRIP_NCOMP values. Normal forces are positive up (normal to the chord),
 *  chordwise forces positive toward the leading edge. In a separated or
 *  partly separated strip each component is what acts (weighted by the
 *  attached fraction), so DN = DNC + DNA and the chordwise force is
 *  DTS - DDC - DDF. */
typedef enum lf_strip_comp {
    LF_STRIP_DNC =
        0, /**< circulatory normal force (attached: at c/4; separated: cross-flow, c/2) */
    LF_STRIP_DNA = 1, /**< apparent-mass normal force (at c/2) */
    LF_STRIP_DTS = 2, /**< leading-edge suction (chordwise, forward) */
    LF_STRIP_DDC = 3, /**< camber force dD_camber (negative for positive lift; subtracted) */
    LF_STRIP_DDF = 4, /**< skin-friction drag (chordwise, subtracted) */
    LF_STRIP_DN = 5,  /**< total normal force */
    LF_STRIP_DL = 6,  /**< this strip's contribution to the wing's lift (includes cos beta) */
    LF_STRIP_DT = 7   /**< this strip's contribution to the wing's thrust */
} lf_strip_comp;

/** Short column names of the components ("dNc_N", ...), LF_STRIP_NCOMP entries. */
LF_API const char *lf_strip_comp_name(int comp);

/* ---- definitions ----------------------------------------------------------- */

/** [air] */
typedef struct lf_air_def {
    double density_kg_m3;            /**< rho */
    double kinematic_viscosity_m2_s; /**< nu */
} lf_air_def;

/** Planform shapes. */
typedef enum lf_planform {
    LF_PLANFORM_ELLIPTICAL = 0,  /**< c = c_r sqrt(1 - (y/s)^2) */
    LF_PLANFORM_RECTANGULAR = 1, /**< constant chord */
    LF_PLANFORM_TAPERED = 2,     /**< linear from c_r to taper_ratio * c_r */
    LF_PLANFORM_TABLE = 3,       /**< chords at equally spaced stations root..tip, linear between */
    LF_PLANFORM_STRIPS = 4       /**< chord_table_m holds the strip chords themselves, root first */
} lf_planform;

/** Flapping-angle law of the drive. */
typedef enum lf_flap_mode {
    LF_FLAP_SINE = 0, /**< beta = mean_dihedral + amplitude * cos(2 pi f t) */
    LF_FLAP_TABLE =
        1 /**< beta at equally spaced phases of one period, trigonometric interpolation */
} lf_flap_mode;

/** Wing models (`[wing] model`). */
typedef enum lf_wing_model {
    LF_WING_MODEL_MST = 0, /**< DeLaurier's modified strip theory (and its extension, [mst]) */
    LF_WING_MODEL_UVLM = 1 /**< unsteady vortex lattice ([uvlm]); a time-stepping model: `aero` */
} lf_wing_model;

/** [uvlm]: the unsteady vortex-lattice wing (docs/aero.md "Vortex-lattice wing"). */
typedef struct lf_uvlm_def {
    int chordwise_panels;      /**< panels along the chord N_c */
    int spanwise_panels;       /**< panels along one wing's span N_s */
    int spacing;               /**< 0: cosine (dense at the tip), 1: uniform */
    int wake;                  /**< 0: prescribed (free stream), 1: free (explicit Euler) */
    double wake_length_chords; /**< wake kept, in mean chords travelled at U (0: all) */
    int max_wake_rows;         /**< wake rows kept (0: all); the smaller limit applies */
    double te_offset;          /**< f_w: newest shed leg f_w |V_rel| dt behind the trailing edge */
    double wake_core_chords;   /**< wake vortex core radius, in mean chords */
    int threads;               /**< OpenMP threads (the results do not depend on it) */
} lf_uvlm_def;

/** [wing]: planform, strips and drive. Area and aspect ratio are independent
 *  inputs beside the span: give one of them (the other 0) or both consistent. */
typedef struct lf_wing_def {
    int planform;        /**< ::lf_planform */
    double span_m;       /**< tip-to-tip span b */
    double area_m2;      /**< area S of both wings; 0: from span and aspect ratio */
    double aspect_ratio; /**< b^2/S; 0: from span and area */
    double taper_ratio;  /**< tapered: tip chord / root chord */
    double chord_table_m[LF_WING_MAX_CHORDS]; /**< planform = table or strips */
    int nchords;                              /**< entries used in chord_table_m */
    double axis_chord_frac;   /**< the straight flapping-axis line crosses each chord this fraction
                                   aft of its leading edge (0: straight leading edge) */
    int strips;               /**< strips per wing N */
    int flap;                 /**< ::lf_flap_mode */
    double amplitude_rad;     /**< Gamma in beta = beta0 + Gamma cos(2 pi f t) */
    double frequency_hz;      /**< flapping frequency f (> 0) */
    double mean_dihedral_rad; /**< beta0 */
    double flap_table_rad[LF_WING_MAX_FLAP]; /**< flap = table: beta at t = j/(n f), j = 0..n-1 */
    int nflap;                               /**< entries used in flap_table_rad */
    double theta_a_rad; /**< flapping-axis pitch: relative to U stand-alone, to body x in flight */
    double mean_pitch_rad;  /**< mean chord pitch relative to the flapping axis (theta_bar_w) */
    double twist_rad_per_m; /**< linear dynamic twist theta_w = -tau_w y sin(2 pi f t) */
    int model;              /**< ::lf_wing_model */
    lf_uvlm_def uvlm;       /**< [uvlm] keys (model = uvlm) */
} lf_wing_def;

/** [mst]: DeLaurier's constants (each with its source in docs/aero.md) and the extension's. */
typedef struct lf_mst_def {
    int dynamic_stall;    /**< 0: exactly DeLaurier (spec section 1); 1: the extension */
    double eta_s;         /**< leading-edge suction efficiency */
    double alpha0_rad;    /**< section zero-lift angle (Cn = 2 pi (alpha' + alpha0 + theta_bar)) */
    double stall_max_rad; /**< upper stall limit of alpha_LE */
    double stall_min_rad; /**< lower stall limit of alpha_LE */
    double cd_cf;         /**< 2-D cross-flow drag coefficient of the separated flow */
    double cmac;          /**< section moment coefficient about the a.c., nose-up + */
    double jones_c1_num;  /**< C1 = num * AR / (den + AR) */
    double jones_c1_den;
    double jones_c2_const; /**< C2 = const + coef / AR */
    double jones_c2_coef;
    double cdf_coef; /**< Cdf = coef / (log10 Re)^exp (Hoerner turbulent plate) */
    double cdf_exp;
    double re_min;              /**< Reynolds number floor of the friction law */
    double sep_apparent_factor; /**< separated flow keeps this fraction of dNa */
    /* extension (dynamic_stall = 1) */
    double tau1;            /**< separation-state time constant, in c/V (chords travelled) */
    double tau2;            /**< separation-state rate lag, in c/V */
    double stall_width_rad; /**< width of the smooth static separation curve (0: a step) */
    int finite_ar_cd90;     /**< 1: post-stall normal force from the finite-AR CD90 fit */
    double cd90_ar_drop;    /**< CD90 = cd_cf - drop (1 - exp(-scale / AR)) (Montgomerie) */
    double cd90_ar_scale;
    double deep_stall_a; /**< CN = CD90 sin(a) / (deep_a + deep_b |sin a|) (Lindenburg) */
    double deep_stall_b;
} lf_mst_def;

/** [flight] speed_m_s and [sim] cycles, steps_per_cycle: the stand-alone
 *  flapping condition of `leapflap aero`. */
typedef struct lf_aero_case_def {
    double speed_m_s;    /**< free-stream speed U */
    int cycles;          /**< flapping cycles simulated; means are over the last one */
    int steps_per_cycle; /**< output samples per cycle */
} lf_aero_case_def;

/** [size]: the paper's weight determination L = 1/2 C_L rho V^2 S. */
typedef struct lf_size_def {
    double lift_coefficient; /**< cruise C_L */
    double weight_N;         /**< 0: compute the weight at [flight] speed_m_s; > 0: the speed */
} lf_size_def;

LF_API extern const lf_param_table lf_air_table;       /**< section [air] */
LF_API extern const lf_param_table lf_wing_table;      /**< section [wing] */
LF_API extern const lf_param_table lf_mst_table;       /**< section [mst] */
LF_API extern const lf_param_table lf_aero_case_table; /**< [flight] speed_m_s, [sim] */
LF_API extern const lf_param_table lf_size_table;      /**< section [size] */

LF_API void lf_air_default(lf_air_def *a);
LF_API void lf_wing_default(lf_wing_def *w);
LF_API void lf_mst_default(lf_mst_def *m);
LF_API void lf_aero_case_default(lf_aero_case_def *c);
LF_API void lf_size_default(lf_size_def *s);

/* ---- planform ---------------------------------------------------------------- */

/** Derived planform values (printed so that inconsistent wing tables show). */
typedef struct lf_wing_info {
    double span_m, semi_span_m;
    double area_m2;      /**< both wings, sum of the strip areas (area-preserving chords) */
    double aspect_ratio; /**< b^2/S, used in every MST formula */
    double root_chord_m, tip_chord_m;
    double mean_chord_m; /**< S/b */
    double mac_m;        /**< mean aerodynamic chord (2/S) int c^2 dy over the span */
    double strip_width_m;
    int strips;
    int nstates; /**< lf_wing_nstates */
    double cd90; /**< post-stall normal-force coefficient used (extension) */
} lf_wing_info;

/** Check @p wd, @p air and @p mst: every field against its row of ::lf_wing_table,
 *  ::lf_air_table, ::lf_mst_table (ranges, finiteness, on/off fields 0 or 1, enums one of their
 *  choices, list counts), then what involves several fields (chord count against strips, area
 *  and aspect ratio against span or chord table, flap table length, stall limits in order,
 *  CD90 > 0). */
LF_API lf_status lf_wing_validate(const lf_wing_def *wd, const lf_air_def *air,
                                  const lf_mst_def *mst, lf_error *err);

/* ---- the prepared wing and its evaluation (flight-coupling interface) ------------ */

typedef struct lf_wing lf_wing; /**< prepared wing (strips, chords, constants); opaque */

LF_API lf_status lf_wing_create(const lf_wing_def *wd, const lf_air_def *air, const lf_mst_def *mst,
                                lf_wing **out, lf_error *err);
LF_API void lf_wing_free(lf_wing *w);

/** Number of separation states: one per strip (the two wings flap symmetrically
 *  and share them) when dynamic_stall = on and tau1 > 0; 0 otherwise. */
LF_API int lf_wing_nstates(const lf_wing *w);
/** Attached-flow start: every separation state 1. */
LF_API void lf_wing_init_states(const lf_wing *w, double *x);
/** Number of strips per wing N. */
LF_API int lf_wing_strips(const lf_wing *w);
/** Derived planform values. */
LF_API void lf_wing_get_info(const lf_wing *w, lf_wing_info *info);
/** Strip centres y (from the hinge along the span) and strip chords, N values each (either may be
 *  NULL). */
LF_API void lf_wing_strip_geometry(const lf_wing *w, double *y_m, double *chord_m);
/** The definitions the wing was made from (copies). */
LF_API const lf_wing_def *lf_wing_get_def(const lf_wing *w);
LF_API const lf_mst_def *lf_wing_get_mst(const lf_wing *w);

/** What the wing sees at one instant. Zero-initialise it ({0}) before filling:
 *  fields may be added at the end. */
typedef struct lf_aero_input {
    double t_s;
    double u_air_m_s, w_air_m_s; /**< velocity of the wing hinge relative to the air, body axes
                                      (x forward, z down, FRD) */
    double q_rad_s, qdot_rad_s2; /**< body pitch rate and its derivative */
    double beta_rad, betadot_rad_s, betaddot_rad_s2; /**< flapping angle and derivatives */
    double frequency_hz; /**< drive frequency for the reduced frequency and the twist law;
                              <= 0: lf_wing_def::frequency_hz */
} lf_aero_input;

/** Loads of both wings at one instant. */
typedef struct lf_aero_loads {
    double fx_N, fz_N, my_Nm; /**< force in body axes (FRD) and pitching moment (nose-up +) about
                                   the hinge, both wings */
    double lift_N, thrust_N;  /**< wind axes: lift perpendicular to the relative wind (up +),
                                   thrust along the flight direction (forward +) */
    double power_W;           /**< aerodynamic input power, both wings */
    double airspeed_m_s, theta_a_rad; /**< the U and theta_a the strips saw */
    double hinge_moment_Nm;           /**< moment of one wing's air loads about its flapping hinge,
                                           positive raising the wing (the drive torque is minus this) */
    double attached_fraction;         /**< span-area-weighted mean attached fraction (1 attached, 0
                                           separated) */
} lf_aero_loads;

/**
 * Loads at one instant. Thread-safe (w is read-only).
 * @param x       separation states (lf_wing_nstates values), or NULL for the quasi-static
 *                state X = X0 (the target of the separation ODE); each must be finite, values
 *                outside [0, 1] are clamped to it (an integrator may step slightly past the
 *                bounds) while xdot still relaxes the unclamped value towards X0
 * @param xdot    their time derivatives, or NULL
 * @param strips  NULL or 2*N*LF_STRIP_NCOMP doubles: strips[(wing*N + i)*LF_STRIP_NCOMP + comp],
 *                wing 0 right, 1 left, strip i = 0 at the root
 * @return LF_OK; LF_EINVAL for non-finite input or separation state, for an airspeed
 *         U < LF_WING_MIN_AIRSPEED_OFF with dynamic_stall = off (DeLaurier's small-angle MST
 *         divides by U), and for finite input too large for the model (e.g. |u|, |w| ~ 1e155
 *         m/s): then a load would not be finite, and the outputs must not be used
 */
LF_API lf_status lf_wing_eval(const lf_wing *w, const lf_aero_input *in, const double *x,
                              double *xdot, lf_aero_loads *out, double *strips, lf_error *err);

/** Flapping angle and its derivatives at time t for the wing's drive law (sine or table) at
 *  frequency f (frequency_hz <= 0: the def's). */
LF_API void lf_wing_flap(const lf_wing *w, double t_s, double frequency_hz, double *beta,
                         double *betadot, double *betaddot);

/** Modified Theodorsen function (R. T. Jones finite-span form, Scherer fit) at reduced frequency
 *  k >= 0 for whole-wing aspect ratio AR: F'(k), G'(k) and G'(k)/k (finite at k = 0). Constants
 *  from @p mst (NULL: the defaults). At the ends the limits are returned (finite): AR -> 0
 *  gives F' = 1, G' = G'/k = 0; AR = inf the two-dimensional constants c1 = jones_c1_num,
 *  c2 = jones_c2_const; |k| with k^2 beyond the double range F' = 1 - c1, G' = G'/k = 0.
 *  AR < 0, AR NaN or k NaN give NaN. */
LF_API void lf_jones_ck(const lf_mst_def *mst, double aspect_ratio, double k, double *F, double *G,
                        double *G_over_k);

/* ---- one flapping condition over a few cycles (`leapflap aero`) --------------------- */

/** Cycle means and extremes, over the last simulated cycle. */
typedef struct lf_aero_summary {
    double speed_m_s, frequency_hz, reduced_frequency_root; /**< k = c_r omega / (2U) (0 if U=0) */
    double dynamic_pressure_area_N; /**< 1/2 rho U^2 S (0 at U = 0: then CL, CT are 0) */
    double mean_lift_N, mean_thrust_N, mean_power_W;
    double CL_mean, CT_mean;
    double efficiency;    /**< propulsive efficiency T U / P, valid only if efficiency_valid */
    int efficiency_valid; /**< 0 when mean thrust or power is not positive */
    double lift_max_N, lift_min_N;         /**< extremes of L(t) */
    double lift_down_amp_N, lift_up_amp_N; /**< largest |L| during the downstroke (betadot < 0) and
                                               during the upstroke (betadot > 0) */
    double thrust_max_N, thrust_min_N;
    double min_attached_fraction; /**< smallest strip attached fraction over the cycle */
    double cycle_change; /**< |mean lift of last - previous cycle| / max(|L|): periodicity */
} lf_aero_summary;

/** Caller-sized output buffers of lf_aero_run; every pointer may be NULL. n is
 *  lf_aero_run_samples(): cycles * steps_per_cycle + 1 samples from t = 0. */
typedef struct lf_aero_series {
    double *t_s, *lift_N, *thrust_N, *power_W, *cl, *ct, *beta_rad;
    double *strips;   /**< n * 2N * LF_STRIP_NCOMP, sample-major */
    double *attached; /**< n * N attached fractions */
} lf_aero_series;

/** Samples written by lf_aero_run for @p c: cycles * steps_per_cycle + 1, computed without
 *  overflow and capped at INT_MAX; 0 for NULL or negative counts (cases lf_aero_run rejects). */
LF_API int lf_aero_run_samples(const lf_aero_case_def *c);

/** Fly the wing at constant speed U (body fixed, theta_a from the def) over c->cycles cycles of
 *  its own drive; separation states integrated in time from attached flow. LF_EINVAL for a
 *  field of @p c outside its row of ::lf_aero_case_table or U = 0 with dynamic_stall = off;
 *  LF_ENOMEM, or the integrator's or lf_wing_eval's status, with its message. */
LF_API lf_status lf_aero_run(const lf_wing *w, const lf_aero_case_def *c, lf_aero_summary *sum,
                             lf_aero_series *ser, lf_error *err);

/* ---- weight determination (`leapflap size`) ------------------------------------------ */

/** Weight carried: W = 1/2 C_L rho V^2 S. LF_EINVAL, naming the input, unless C_L, rho and S
 *  are finite and > 0 and V finite and >= 0, and, naming all four, if W overflows. */
LF_API lf_status lf_size_weight(double lift_coefficient, double density_kg_m3, double speed_m_s,
                                double area_m2, double *weight_N, lf_error *err);
/** Speed needed for a weight: V = sqrt(2 W / (C_L rho S)). LF_EINVAL, naming the input, unless
 *  C_L, rho, S and W are finite and > 0, and, naming all four, if V is not a positive finite
 *  double. */
LF_API lf_status lf_size_speed(double lift_coefficient, double density_kg_m3, double weight_N,
                               double area_m2, double *speed_m_s, lf_error *err);

#ifdef __cplusplus
}
#endif
#endif

/* SPDX-License-Identifier: MIT */
/* Internal interface of the flight simulator: longitudinal rigid body with a
 * pluggable wing model (the aero stage in production, a stand-in in tests),
 * tail, body drag, gravity, ground contact with events, drive schedule,
 * steady-state detection and sampling. docs/flight.md has the equations. */
#ifndef LF_FL_SIM_H
#define LF_FL_SIM_H

#include <stddef.h>

#include "leapflap/common.h"
#include "leapflap/flight.h"

/* Inputs and loads of a wing model: the same quantities as the aero stage's
 * lf_aero_input / lf_aero_loads (hinge velocity relative to the air in body
 * axes FRD, force in body axes, moment about the hinge, nose-up +). */
typedef struct lfi_flight_aero_in {
    double t_s;          /* phase time: the drive's phase is 2 pi frequency_hz t_s */
    double frequency_hz; /* instantaneous drive frequency (> 0) */
    double u_air_m_s, w_air_m_s;
    double q_rad_s, qdot_rad_s2;
    double beta_rad, betadot_rad_s, betaddot_rad_s2;
} lfi_flight_aero_in;

typedef struct lfi_flight_aero_out {
    double fx_N, fz_N, my_Nm;
    double lift_N, thrust_N, power_W, airspeed_m_s, theta_a_rad;
} lfi_flight_aero_out;

/* A wing model (both wings). */
typedef struct lfi_flight_wingmodel {
    void *ctx;
    int nstates; /* separation states, may be 0 */
    lf_status (*eval)(void *ctx, const lfi_flight_aero_in *in, const double *x, double *xdot,
                      lfi_flight_aero_out *out, lf_error *err);
    /* Optional split evaluation (NULL: eval only): prepare at an instant with everything
     * but in->qdot_rad_s2 into a cache of cache_bytes, then finish at any pitch
     * acceleration; prepare + finish at qdot gives what eval gives at qdot. */
    size_t cache_bytes;
    lf_status (*prepare)(void *ctx, const lfi_flight_aero_in *in, const double *x, void *cache,
                         lf_error *err);
    void (*finish)(void *ctx, const void *cache, double qdot_rad_s2, double *xdot,
                   lfi_flight_aero_out *out);
    void (*init_states)(void *ctx, double *x);
    /* flapping angle and its derivatives at time t for a drive at f (sinusoidal or the
     * wing's own history); t is the drive's equivalent time (see lfi_flight_drive). */
    void (*flap)(void *ctx, double t_s, double f_hz, double *b, double *bd, double *bdd);
    double area_m2;      /* both wings, for C_L of the downwash */
    double aspect_ratio; /* whole-wing b^2/S */
} lfi_flight_wingmodel;

/* The drive: phase of the flapping as an equivalent time tau(t) at the target
 * frequency, so that beta(t) = B(tau(t)) for the wing's stroke shape B. */
typedef struct lfi_flight_drive {
    int schedule;  /* lf_drive_schedule */
    double t0_s;   /* absolute start time of the drive */
    double f_hz;   /* target frequency */
    double f_a_hz; /* ramp start frequency */
    double ramp_s; /* ramp duration */
} lfi_flight_drive;

/* Frequency, tau, tau', tau'' at absolute time t (tau = 0 before t0). */
void lfi_flight_drive_at(const lfi_flight_drive *d, double t, double *f_hz, double *tau,
                         double *taud, double *taudd);
/* Absolute time at which the drive completes cycle k (k >= 1); t0 for k = 0. */
double lfi_flight_drive_cycle_time(const lfi_flight_drive *d, long k);
/* Flapping angle and derivatives at absolute time t; also the instantaneous
 * frequency and a phase time t_ph with 2 pi f t_ph = the drive's phase (what
 * the wing's twist law and reduced frequency see; f = 1e-6 Hz, t_ph = 0 while
 * the wings are held). */
void lfi_flight_drive_beta(const lfi_flight_drive *d, const lfi_flight_wingmodel *w, double t,
                           double *b, double *bd, double *bdd, double *f_hz, double *t_ph);

/* The aero stage's wing as a wing model (fl_wing.c); @p w stays owned by the caller. */
struct lf_wing;
void lfi_flight_wingmodel_from_wing(lfi_flight_wingmodel *wm, const struct lf_wing *w);

struct lf_control_def;
struct lfi_flight_sim;

/* The controller's hook into a run ([control] enabled; src/control/): called at the run's
 * start (LFI_FLIGHT_CTRL_START), at every flap-cycle boundary (the flap phase crossing an integer,
 * LFI_FLIGHT_CTRL_CYCLE, with the cycle's duration) and at the time it asked for in
 * sim->ctl_timer_t (LFI_FLIGHT_CTRL_TIMER). It sets the held commands with lfi_flight_sim_command
 * or schedules them with sim->pend_*; 0, or -1 with sim->rhs_err set. */
enum { LFI_FLIGHT_CTRL_START = 0, LFI_FLIGHT_CTRL_CYCLE = 1, LFI_FLIGHT_CTRL_TIMER = 2 };
typedef struct lfi_flight_ctrl_hook {
    void *ctx;
    int (*update)(void *ctx, struct lfi_flight_sim *sim, double t, const double *y, int event,
                  double cycle_s);
} lfi_flight_ctrl_hook;

/* Everything the simulator needs, resolved from the model. */
typedef struct lfi_flight_setup {
    const lf_flight_def *fd;
    const lf_tail_def *td;
    const lfi_flight_wingmodel *wing; /* NULL: no wings (or aero off) */
    lfi_flight_drive drive;
    int theta_a_hold;          /* lf_theta_a_mode */
    double theta_a_offset_rad; /* extra flapping-axis incidence (trim unknown) */
    double tail_incidence_rad;
    double rho_kg_m3;
    double mass_kg, inertia_kg_m2;
    double g_m_s2;
    int aero;              /* any aerodynamics at all */
    int legs_out_in_air;   /* 1: body drag with the legs out also in the air */
    double ground_z_m;     /* CG height on the ground */
    int airborne_at_start; /* 1: the flight begins as real flight (leap, given) */
    /* [control] (NULL: off, the drive of [drive] and the fixed tail incidence): the actuator
     * states follow the held commands; the tail incidence is elevator_zero_rad + deflection */
    const struct lf_control_def *ctl;
    double elevator_zero_rad;  /* tail incidence at zero deflection ([tail] incidence) */
    lfi_flight_ctrl_hook hook; /* the controller (hook.update NULL: commands stay as set) */
} lfi_flight_setup;

#define LFI_FLIGHT_PI 3.14159265358979323846
#define LFI_FLIGHT_RAD2DEG (180.0 / LFI_FLIGHT_PI)

/* State layout. */
enum {
    LFI_FLIGHT_X = 0,   /* world x, m */
    LFI_FLIGHT_Z,       /* height, m */
    LFI_FLIGHT_U,       /* body-axis u, m/s */
    LFI_FLIGHT_W,       /* body-axis w, m/s */
    LFI_FLIGHT_TH,      /* pitch, rad */
    LFI_FLIGHT_Q,       /* pitch rate, rad/s */
    LFI_FLIGHT_WAERO,   /* work of the aerodynamic forces, J */
    LFI_FLIGHT_WGROUND, /* work of the ground friction, J */
    LFI_FLIGHT_IU,      /* integral of the airspeed, m */
    LFI_FLIGHT_IFZ,     /* integral of the vertical aerodynamic force, N*s */
    LFI_FLIGHT_IAL,     /* integral of the body angle of attack, rad*s */
    LFI_FLIGHT_NBASE
};

/* Actuator states and quadratures appended after the wing states when [control] is on
 * (index sim->ic + LFI_FLIGHT_C_*). */
enum {
    LFI_FLIGHT_C_DE = 0, /* elevator deflection, rad */
    LFI_FLIGHT_C_F,      /* flapping frequency, Hz */
    LFI_FLIGHT_C_PH,     /* flap phase, cycles */
    LFI_FLIGHT_C_EEL,    /* electrical energy, J */
    LFI_FLIGHT_C_TRE,    /* time the elevator servo is at its rate limit, s */
    LFI_FLIGHT_C_TRF,    /* time the motor is at its rate limit, s */
    LFI_FLIGHT_C_N
};

/* Contact modes. */
enum { LFI_FLIGHT_MODE_AIR = 0, LFI_FLIGHT_MODE_SLIDE = 1, LFI_FLIGHT_MODE_SIT = 2 };

/* Loads at one instant. */
typedef struct lfi_flight_loads {
    lfi_flight_aero_out wing; /* wing loads (body axes after the flapping-axis rotation) */
    double fx_N, fz_N, my_Nm; /* all aerodynamic force on the body (axes FRD) and moment about CG */
    double aero_power_W;      /* rate of work of the aerodynamic forces on the vehicle */
    double tail_lift_N;
    double fwx_N, fwz_N; /* aerodynamic force in world axes (z up) */
    double qdot_rad_s2;  /* pitch acceleration used */
    double beta_rad, f_hz;
    double normal_N, friction_N; /* ground (contact modes) */
} lfi_flight_loads;

/* The wings' input at one (t, y) but for the pitch acceleration, and the frame it is in. */
typedef struct lfi_flight_wing_frame {
    lfi_flight_aero_in in;
    double uh, wh; /* hinge velocity relative to the air, body axes */
    double c, sn;  /* cos, sin of the flapping axis' rotation from body axes */
} lfi_flight_wing_frame;

/* The simulator. */
typedef struct lfi_flight_sim {
    lfi_flight_setup s;
    int n; /* number of states */
    int mode;
    int slide_dir;
    double pitch_hold_rad;
    double *xd0, *xd1;            /* scratch for the wing-state derivatives */
    void *wcache;                 /* the wing model's split-evaluation cache (NULL: none) */
    lfi_flight_wing_frame wframe; /* the wings' input of the last loads_at without reuse */
    /* trigonometry of the state of the last loads_at without reuse: the pitch, and the
     * tail's relative flow (its speed, angle, and the angle's cos and sin) */
    double cth, sth, tail_v, tail_a, tail_sa, tail_ca;
    lf_error rhs_err; /* failure inside the right-hand side */
    int rhs_failed;
    /* [control] on: first actuator state, the held commands, a scheduled command (applied at
     * pend_t, INFINITY: none), the controller's timer (INFINITY: none), its mode, and the
     * hold bookkeeping of the limits' times */
    int ic;
    double hold_elev_rad, hold_freq_hz;
    double pend_t, pend_elev_rad, pend_freq_hz;
    int pend_flags; /* the scheduled command's limit flags: 1 travel, 2 f_max, 4 power */
    double ctl_timer_t;
    double ph_next; /* the next whole flap phase (cycle boundary event) */
    int ctl_mode;
    int hold_at_travel, hold_at_fmax, hold_at_power;
    double hold_since_t;
    lf_flight_control *cstats; /* the run's result, while lfi_flight_sim_run runs */
} lfi_flight_sim;

/* Hold the commands @p elev_rad, @p freq_hz from t on (flags: the elevator command sits at
 * its travel limit, the frequency command at frequency_max_hz or at the power limit), with
 * the times at the limits accounted. */
void lfi_flight_sim_command(lfi_flight_sim *sim, double t, double elev_rad, double freq_hz,
                            int at_travel, int at_fmax, int at_power);

/* Rates of the actuator states at y under the held commands; lim_e, lim_f (may be NULL):
 * 1 when the servo / motor is at its rate limit. */
void lfi_flight_sim_actuator_rates(const lfi_flight_sim *sim, const double *y, double *elev_rate,
                                   double *freq_rate, int *lim_e, int *lim_f);

/* Initialise @p sim (allocates scratch); lfi_flight_sim_free releases it. */
lf_status lfi_flight_sim_init(lfi_flight_sim *sim, const lfi_flight_setup *s, lf_error *err);
void lfi_flight_sim_free(lfi_flight_sim *sim);

/* Loads at (t, y) in the current mode, pitch acceleration solved consistently;
 * wdot (may be NULL) receives the wing-state derivatives. 0 or -1 (rhs_err). */
int lfi_flight_sim_loads(lfi_flight_sim *sim, double t, const double *y, lfi_flight_loads *L,
                         double *wdot);

/* Right-hand side for the ODE wrapper (user = lfi_flight_sim *). */
int lfi_flight_sim_rhs(double t, const double *y, double *ydot, void *user);

/* Initial state vector from position/velocity (world) and attitude. */
void lfi_flight_sim_state(const lfi_flight_sim *sim, double x, double z, double vx, double vz,
                          double pitch, double q, double *y);

/* Mechanical energy of state y. */
double lfi_flight_sim_energy(const lfi_flight_sim *sim, const double *y);

/* Loads on the body during the leap's stance (legs out, wings' separation
 * quasi-static, qdot = 0), from the body state in world axes. */
int lfi_flight_sim_stance_loads(lfi_flight_sim *sim, double t, double x, double z, double vx,
                                double vz, double pitch, double q, lfi_flight_loads *L);

/* A sample of the stance from a body state, its loads and the leg force. */
void lfi_flight_sim_stance_sample(lfi_flight_sim *sim, double t, double x, double z, double vx,
                                  double vz, double pitch, double q, double leg_fx_N,
                                  double leg_fz_N, lf_flight_sample *smp);

/* Options of one flight run. */
typedef struct lfi_flight_run_opts {
    double t0_s, t_end_s; /* absolute times */
    double sample_dt_s;
    lf_flight_sample *samples; /* may be NULL */
    size_t samples_cap;
    size_t samples_used; /* samples already in the buffer (stance), appended after */
    int stop_at_steady;
    int start_mode; /* LFI_FLIGHT_MODE_* at t0 */
} lfi_flight_run_opts;

/* Integrate from y0 (length sim->n) at opts->t0_s; fills r; y0 is updated to
 * the final state. Returns LF_OK whatever the outcome, LF_ESOLVER on failure. */
lf_status lfi_flight_sim_run(lfi_flight_sim *sim, double *y0, const lfi_flight_run_opts *o,
                             lf_flight_result *r, lf_error *err);

/* Convert a state into a sample (loads evaluated at it). */
void lfi_flight_sim_sample(lfi_flight_sim *sim, double t, const double *y, lf_flight_sample *smp);

struct lf_model;
/* lf_flight_validate, with (with_start = 1) or without the checks that concern only a
 * flight's start ([flight] start, speed0_m_s, z0_m; [drive] start): a trim has no start. */
lf_status lfi_flight_validate(const struct lf_model *m, int with_start, lf_error *err);

#endif

/* SPDX-License-Identifier: MIT */
/* The controller inside a flight (src/control/control.c): what the pipeline attaches to a
 * flight case when [control] is enabled, and the control law it runs once per flap cycle.
 * docs/control.md has the equations. */
#ifndef LF_CONTROL_INTERNAL_H
#define LF_CONTROL_INTERNAL_H

#include "flight/fl_case.h"
#include "flight/fl_sim.h"
#include "leapflap/control.h"
#include "leapflap/model.h"
#include "sweep/sweep_internal.h"

/* The controller of one flight. */
typedef struct lfi_ctrl {
    const lf_control_def *cd;
    lf_control_design d;
    lfi_sweep_rng rng;
    double f_launch_hz;     /* motor command before engagement */
    double elev_launch_rad; /* elevator command before engagement */
    double drive_t0_s;      /* the motor starts (launch sequence) */
    double engage_t_s;      /* the loops engage */
    double watchdog_t_s;    /* the loop runs by then even without a flap-cycle end */
    int motor_on, engaged;
    int capturing;     /* capture mode (capture = on): from engage_t_s until the loops engage */
    int bumpless;      /* engage with the integrators set to hold the actuators */
    double xi[2];      /* integrators: airspeed error (m), height error (m*s) */
    double z_ref_m;    /* height held */
    double eel_prev_J; /* electrical energy at the last cycle boundary */
    lf_flight_control *stats;
} lfi_ctrl;

/* Cross-field checks of [control] (the table's ranges come first, in lfi_flight_validate). */
lf_status lfi_ctrl_validate(const lf_model *m, int with_start, lf_error *err);

/* Design the controller for @p m and attach it to the flight case @p c (the actuators as
 * simulator states, the stance's drive at the launch frequency and its elevator held). */
lf_status lfi_ctrl_attach(const lf_model *m, lfi_flight_case *c, lfi_ctrl *k, lf_error *err);

/* The actuator states of the flight's initial state @p y at @p t0 (and, for [control]
 * start_on_trim, the trimmed orbit's body and wing states with the perturbation). */
void lfi_ctrl_init_state(lfi_ctrl *k, const lf_model *m, lfi_flight_sim *sim, double t0, double *y);

#endif

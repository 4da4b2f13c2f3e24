/* SPDX-License-Identifier: MIT */
/* A flight case prepared from the model: the aero stage's wing, the
 * simulator setup, the vehicle's mass properties; and the paper's own inputs
 * of its leap cases (paper_cases.c). Shared by the pipeline, the trim and the
 * CLI commands. */
#ifndef LF_FL_CASE_H
#define LF_FL_CASE_H

#include <stddef.h>

#include "flight/fl_sim.h"
#include "leapflap/aero.h"
#include "leapflap/flight.h"
#include "leapflap/model.h"

typedef struct lfi_flight_case {
    lf_wing *wing; /* owned (NULL when the aerodynamics are off) */
    lfi_flight_wingmodel wm;
    lfi_flight_setup s;
} lfi_flight_case;

/* Prepare @p c from @p m for a vehicle of @p mass_kg and @p inertia_kg_m2,
 * the drive starting at absolute time @p t_drive_s (plus [drive] delay_s). */
lf_status lfi_flight_case_init(lfi_flight_case *c, const lf_model *m, double mass_kg,
                               double inertia_kg_m2, double t_drive_s, lf_error *err);
void lfi_flight_case_free(lfi_flight_case *c);

/* The vehicle's mass and pitch inertia: [flight] mass_kg / pitch_inertia_kg_m2
 * when given, else the leap stage's vehicle (body + legs, leg locked at the
 * lift-off pose). */
lf_status lfi_flight_vehicle_mass(const lf_model *m, double *mass_kg, double *inertia_kg_m2,
                                  lf_error *err);

/* The paper's own inputs of its leap case @p k (LF_PAPER_CASE1 ...; §6.2,
 * ERRATA #13), whatever [run] says, and where the paper gives them. */
typedef struct lfi_flight_paper_inputs {
    double liftoff_m_s, frequency_hz, theta_a_rad;
    const char *source; /* e.g. "paper 6.2, Fig. 13 text" */
} lfi_flight_paper_inputs;
void lfi_flight_paper_case_inputs(int k, lfi_flight_paper_inputs *in);

/* How many of @p pc's inputs (lift-off speed, frequency, theta_a) differ from
 * the paper's for case @p k; 0: the case is the paper's. When @p buf is given,
 * the differences in words ("lift-off 100 m/s (the paper's 8.8 m/s)"). */
int lfi_flight_paper_case_differs(int k, const lf_paper_case *pc, char *buf, size_t len);

/* What case @p k flies, in words from its values ("9.2 m/s leap, 5 Hz, theta_a
 * 4.5 deg (paper 6.2, Fig. 14)"), saying so when its inputs are not the paper's. */
void lfi_flight_paper_case_label(int k, const lf_paper_case *pc, char *buf, size_t len);

#endif

/* SPDX-License-Identifier: MIT */
/* A flight case prepared from the model: the aero stage's wing, the
 * simulator setup, the vehicle's mass properties. Shared by the pipeline and
 * the trim. */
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

#endif

/* SPDX-License-Identifier: MIT */
/* Output shared by the flight commands (fly, trim, run): the time-series CSV,
 * the flight figures (paper Figs. 13/14: displacements and lift; airspeed and
 * climb rate; the hand-over of forces) and the JSON of a flight. */
#ifndef LF_FLIGHT_OUT_H
#define LF_FLIGHT_OUT_H

#include <stddef.h>
#include <stdio.h>

#include "cli.h"
#include "json.h"
#include "leapflap/flight.h"

/* Parse argv when a command takes the common options only (--help/-h prints
 * @p usage). Returns -1 to go on, else the exit code to return. */
int cli_fo_parse_common(int argc, char **argv, cli_opts *o, void (*usage)(FILE *));

/* The model: defaults, then --config FILE and every --set. Returns CLI_EXIT_OK or
 * the exit code (message printed). */
int cli_fo_load_model(const cli_opts *o, struct lf_model *m, lf_config *cfg);

/* Write the samples as DIR/NAME (CSV, SI units, one row per sample). 0 or -1. */
int cli_fo_write_csv(const cli_opts *o, const char *name, const lf_flight_sample *s, size_t n);
/* The same with the actuator columns of [control] appended when @p control is set. */
int cli_fo_write_csv_control(const cli_opts *o, const char *name, const lf_flight_sample *s,
                             size_t n, int control);

/* Figures PREFIX_displacement.svg (height, distance, lift over time),
 * PREFIX_speed.svg (airspeed, climb rate) and, when the samples hold a
 * stance, PREFIX_handover.svg (leg and aerodynamic vertical force against the
 * weight around lift-off). @p what names the case in the titles. 0 or -1. */
int cli_fo_figures(const cli_opts *o, const char *prefix, const char *what,
                   const lf_flight_sample *s, size_t n, double weight_N, char *err, size_t errlen);

/* 1 when the samples hold a stance followed by flight (a hand-over figure is drawn). */
int cli_fo_has_handover(const lf_flight_sample *s, size_t n);

/* The flight's results into @p j: outcome, reason, steady {...}, leap {...},
 * handover {...}, extent and energy. */
void cli_fo_json_flight(cli_json *j, const lf_pipeline_result *r);

/* Capacity of a sample buffer for a pipeline run of @p m. */
size_t cli_fo_samples_capacity(const struct lf_model *m, double dt_s);

#endif

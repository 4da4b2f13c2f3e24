/* SPDX-License-Identifier: MIT */
/**
 * @file model.h
 * @brief The whole vehicle and run definition: every stage's definition
 *        struct in one aggregate, bound to the configuration system.
 *
 * `lf_model_init` writes every stage's defaults and binds its parameter
 * table, so one INI file (examples/paper.ini) configures every command and an
 * unknown key is an error wherever it appears.
 *
 * Each stage adds its member below and one row to the section table in
 * src/model/model.c.
 *
 * Ownership and thread safety: @p m and @p cfg are the caller's (no allocation;
 * cfg points into m, so m must not move while cfg is used); thread-safe on
 * distinct models. An embedding program may prefer the opaque lf_session
 * (embed.h), which keeps the pair on the heap.
 */
#ifndef LEAPFLAP_MODEL_H
#define LEAPFLAP_MODEL_H

#include "leapflap/common.h"
#include "leapflap/config.h"
/* stage headers (each stage adds its include here) */
#include "leapflap/aero.h"
#include "leapflap/control.h"
#include "leapflap/flight.h"
#include "leapflap/leap.h"
#include "leapflap/linkage.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct lf_model {
    int reserved_; /* keeps the struct non-empty; stages add members below */
    /* stage members */
    lf_air_def air;            /* [air] (aero stage) */
    lf_wing_def wing;          /* [wing] planform and drive (aero stage) */
    lf_mst_def mst;            /* [mst] strip-theory constants (aero stage) */
    lf_aero_case_def aerocase; /* [flight] speed_m_s, [sim] cycles, steps_per_cycle (aero) */
    lf_size_def size;          /* [size] weight determination (aero stage) */
    lf_leg_def leg;            /* [leg] the leg four-bar (linkage stage) */
    lf_body_def body;          /* [body] airframe on the coupler (leap stage) */
    lf_spring_def spring;      /* [spring] torsion spring (leap stage) */
    lf_leap_def leap;          /* [leap] stroke, foot, run control (leap stage) */
    lf_flight_def flight;      /* [flight] body, ground, run control (flight stage) */
    lf_tail_def tail;          /* [tail] horizontal tail (flight stage) */
    lf_drive_def drive;        /* [drive] flapping schedule, theta_a mode (flight stage) */
    lf_trim_def trim;          /* [trim] periodic trim (flight stage) */
    lf_run_def run;            /* [run] the paper's cases of `leapflap run` (flight stage) */
    lf_control_def control;    /* [control] actuators, sensors, controller (flight control) */
} lf_model;

/** Fill @p m with defaults and bind all its tables into @p cfg (initialised here). */
LF_API lf_status lf_model_init(lf_model *m, lf_config *cfg, lf_error *err);

/** Bind all tables of an already filled @p m into @p cfg (initialised here)
 *  without touching its values: used to apply overrides to a copy. */
LF_API lf_status lf_model_bind(lf_model *m, lf_config *cfg, lf_error *err);

#ifdef __cplusplus
}
#endif
#endif

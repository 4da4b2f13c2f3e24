/* SPDX-License-Identifier: MIT */
/* The [body], [spring] and [leap] parameter tables, their defaults (the
 * paper's vehicle) and the cross-field validation of the leap stage. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "config/config_internal.h"
#include "leap/leap_internal.h"
#include "leapflap/leap.h"

#define DEG (LFI_LEAP_PI / 180.0)

/* ---- [body] ------------------------------------------------------------------------------- */

#define BODY(unit, def, lo, hi, field, doc)                                                        \
    LF_R_DOUBLE("body", unit, def, lo, hi, lf_body_def, field, doc)

static const lf_param body_rows[] = {
    LF_R_DOUBLE_F("body", "kg", 0.055, 0.0, 100.0, lf_body_def, mass_kg, LF_PF_MIN_EXCL,
                  "body mass without the legs (paper Table 1: 55 g)"),
    BODY("kg*m^2", 1.0e-4, 0.0, 100.0, pitch_inertia_kg_m2,
         "pitch inertia of the body about its own CoM (not in the paper: a 55 g, 0.15 m "
         "fuselage as a slender rod, m L^2/12 = 1.0e-4)"),
    BODY("m", 0.05306, -10.0, 10.0, com_x_m,
         "body CoM in the coupler frame: distance from joint A along A->B (default: at B); "
         "with com_y_m and the foot pose a design variable of the lift-off pitch rate "
         "(examples/liftoff.ini)"),
    BODY("m", 0.0, -10.0, 10.0, com_y_m,
         "body CoM in the coupler frame: distance to the left of A->B (right: negative)"),
    BODY("rad", 0.0, -LFI_LEAP_PI, LFI_LEAP_PI, pitch_offset_rad,
         "body axis relative to the coupler line A->B: pitch = coupler world angle + offset "
         "(+ foot rotation); changes no dynamics, only the pitch the flight starts from"),
    BODY("m^2", 0.0, 0.0, 10.0, drag_area_m2,
         "body drag area Cd*A in the ballistic phase (0: none, the paper's ballistic leap)"),
};

const lf_param_table lf_body_table = {"body", body_rows, sizeof body_rows / sizeof body_rows[0]};

LFI_CFG_DEFAULT_FN(lf_body_default, lf_body_def, lf_body_table)

/* ---- [spring] ----------------------------------------------------------------------------- */

static const char *const joint_names[] = {"O2", "A", "B", "O4", NULL};
static const char *const preload_names[] = {"windup", "torque", "rest_angle", NULL};

const char *lf_spring_joint_name(int joint)
{
    return joint >= 0 && joint <= 3 ? joint_names[joint] : "?";
}

static const lf_param spring_rows[] = {
    LF_R_ENUM("spring", 0, joint_names, lf_spring_def, joint,
              "joint carrying the torsion spring: O2 foot-crank, A crank-coupler, B "
              "coupler-rocker, O4 foot-rocker"),
    LF_R_DOUBLE_F("spring", "N*m/rad", 1.6, 0.0, 1.0e4, lf_spring_def, stiffness_Nm_per_radian,
                  LF_PF_MIN_EXCL,
                  "stiffness k of the linear law, per leg (paper 6.1: 1.6 N*m/rad); not used when "
                  "a torque table is given"),
    LF_R_ENUM("spring", 0, preload_names, lf_spring_def, preload,
              "how the preload is given: windup (windup_rad), torque (preload_torque_Nm) or "
              "rest_angle (rest_angle_rad)"),
    LF_R_DOUBLE_F("spring", "rad", 2.7, 0.0, 2.0 * LFI_LEAP_PI, lf_spring_def, windup_rad,
                  LF_PF_MIN_EXCL,
                  "twist of the spring from rest at the crouch (paper theta_max; ERRATA #4: 2.7 "
                  "is the self-consistent reading, 2.6 the printed value)"),
    LF_R_DOUBLE_F("spring", "N*m", 4.32, 0.0, 1.0e4, lf_spring_def, preload_torque_Nm,
                  LF_PF_MIN_EXCL,
                  "spring torque at the crouch, per leg, when preload = torque (paper: 4.32 N*m)"),
    LF_R_DOUBLE("spring", "rad", 0.0, -4.0 * LFI_LEAP_PI, 4.0 * LFI_LEAP_PI, lf_spring_def,
                rest_angle_rad,
                "joint angle at which the spring is relaxed, when preload = rest_angle (joint "
                "angles: O2 th2, A th3-th2, B th4-th3, O4 th4)"),
    LF_R_DOUBLE("spring", "N*m*s/rad", 0.0, 0.0, 1.0e3, lf_spring_def, damping_Nms_per_radian,
                "viscous damping in the spring joint, per leg"),
    LF_R_DLIST("spring", "rad", 0.0, 2.0 * LFI_LEAP_PI, lf_spring_def, twist_rad, ntwist,
               LF_SPRING_TABLE_MAX,
               "non-linear spring: twists of the torque table, ascending from 0 (empty: linear)"),
    LF_R_DLIST("spring", "N*m", 0.0, 1.0e4, lf_spring_def, torque_Nm, ntorque, LF_SPRING_TABLE_MAX,
               "non-linear spring: torque per leg at each twist (first 0), linear in between"),
};

const lf_param_table lf_spring_table = {"spring", spring_rows,
                                        sizeof spring_rows / sizeof spring_rows[0]};

LFI_CFG_DEFAULT_FN(lf_spring_default, lf_spring_def, lf_spring_table)

/* ---- [leap] ------------------------------------------------------------------------------- */

static const char *const foot_names[] = {"flat", "toe", NULL};
static const char *const size_names[] = {"stiffness", "windup", NULL};
static const char *const slip_names[] = {"off", "coulomb", NULL};

#define LEAP(unit, def, lo, hi, field, doc)                                                        \
    LF_R_DOUBLE("leap", unit, def, lo, hi, lf_leap_def, field, doc)
#define LEAPX(unit, def, lo, hi, field, doc)                                                       \
    LF_R_DOUBLE_F("leap", unit, def, lo, hi, lf_leap_def, field, LF_PF_MIN_EXCL, doc)

static const lf_param leap_rows[] = {
    LEAP("rad", 160.0 * DEG, -2.0 * LFI_LEAP_PI, 2.0 * LFI_LEAP_PI, crouch_rad,
         "crank angle th2 (from the foot line O2->O4) at the crouch, where the stance starts"),
    LEAP("rad", 0.0, -2.0 * LFI_LEAP_PI, 2.0 * LFI_LEAP_PI, stop_rad,
         "crank angle of the mechanical stop at full extension (moved short of a collinear "
         "pose by stop_margin_rad)"),
    LEAP("rad", 5.0 * DEG, 0.0, 0.5 * LFI_LEAP_PI, stop_margin_rad,
         "the stop is kept at least this crank angle short of a collinear pose (spec 3.1: the "
         "paper's leg sits on the change point)"),
    LEAP("rad", 1.0 * DEG, 0.0, 0.25 * LFI_LEAP_PI, collinear_mu_rad,
         "a pose whose transmission angle falls below this counts as collinear (singular)"),
    LEAP("rad", 42.0 * DEG, -LFI_LEAP_PI, LFI_LEAP_PI, foot_angle_rad,
         "inclination of the foot line O2->O4 above the ground (the tarsus); the default gives "
         "a leap near 45 degrees"),
    LEAP("m", 0.02, 0.0, 10.0, joint_height_m,
         "height of the foot joint O2 above the ground (the toes below it; the crank at the "
         "crouch reaches 15 mm below O2)"),
    LEAP("m", 0.02, -10.0, 10.0, toe_x_m,
         "toe contact on the ground: world x relative to O2 (ahead +); in the toe mode a pin "
         "(claws gripping) about which the foot may rotate"),
    LEAP("m", -0.01, -10.0, 10.0, heel_x_m,
         "heel contact on the ground: world x relative to O2 (behind -); one-sided support"),
    LF_R_ENUM("leap", 0, foot_names, lf_leap_def, foot_mode,
              "flat: foot clamped to the ground (1 DOF); toe: the foot may rotate about its toe "
              "when the heel unloads (2 DOF)"),
    LF_R_INT("leap", 1, 1, 8, lf_leap_def, legs,
             "legs acting together in the plane: leg masses and spring torque are multiplied"),
    LEAP("1", 0.8, 0.0, 1.0e6, friction,
         "Coulomb friction coefficient of the foot for the slip check |F_t| <= mu N (with "
         "slip = coulomb the static coefficient mu_s of the sliding foot)"),
    LF_R_ENUM("leap", 0, slip_names, lf_leap_def, slip,
              "off: the foot is held whatever the tangential force (slip only reported); "
              "coulomb: Coulomb stick-slip, the foot slides along the ground when |F_t| > mu_s N, "
              "kinetic friction mu_k N opposes the slip, it sticks again when the slip velocity "
              "crosses zero with |F_t| <= mu_s N"),
    LEAPX("1", 1.0, 0.0, 1.0, friction_kinetic_ratio,
          "kinetic over static friction coefficient mu_k / mu_s of the sliding foot (slip = "
          "coulomb)"),
    LEAP("kg/m^3", 1.25, 0.0, 10.0, air_density_kg_m3,
         "air density for the body drag (paper 5: 1.25)"),
    LEAPX("s", 0.5, 0.0, 100.0, max_stance_time_s, "a stance longer than this ends as no lift-off"),
    LEAP("s", 10.0, 0.0, 1000.0, max_flight_time_s,
         "the ballistic flight ends here if there is no touchdown before"),
    LEAPX("s", 2.0e-5, 0.0, 1.0, stance_dt_s, "sample spacing in the stance"),
    LEAPX("s", 2.0e-3, 0.0, 10.0, flight_dt_s, "sample spacing in the flight"),
    LEAP("1", 1.0e-10, 1.0e-14, 1.0e-3, rtol, "integrator relative tolerance"),
    LEAP("1", 1.0e-12, 1.0e-16, 1.0, atol, "integrator absolute tolerance (all states)"),
    LF_R_ENUM("leap", 0, size_names, lf_leap_def, size_param,
              "what spring sizing solves for: stiffness (windup kept) or windup (stiffness kept)"),
    LEAP("m/s", 0.0, 0.0, 1000.0, target_speed_m_s,
         "> 0: size the spring for this lift-off speed (paper: 10 m/s); the CLI's "
         "--target-speed"),
};

const lf_param_table lf_leap_table = {"leap", leap_rows, sizeof leap_rows / sizeof leap_rows[0]};

LFI_CFG_DEFAULT_FN(lf_leap_default, lf_leap_def, lf_leap_table)

/* ---- validation ----------------------------------------------------------------------------- */

static lf_status check_table(const lf_spring_def *s, lf_error *err)
{
    if (s->ntwist != s->ntorque) {
        return lf_error_set(err, LF_EINVAL,
                            "[spring] twist_rad has %d values but torque_Nm has %d: the torque "
                            "table needs one torque per twist",
                            s->ntwist, s->ntorque);
    }
    if (s->ntwist == 0) {
        return LF_OK;
    }
    if (s->ntwist < 2 || s->ntwist > LF_SPRING_TABLE_MAX) {
        return lf_error_set(err, LF_EINVAL, "[spring] torque table has %d points: needs 2 to %d",
                            s->ntwist, LF_SPRING_TABLE_MAX);
    }
    if (s->twist_rad[0] != 0.0 || s->torque_Nm[0] != 0.0) {
        return lf_error_set(err, LF_EINVAL,
                            "[spring] torque table must start at twist 0 with torque 0 (a relaxed "
                            "spring), got (%g rad, %g N*m)",
                            s->twist_rad[0], s->torque_Nm[0]);
    }
    for (int i = 1; i < s->ntwist; i++) {
        if (!(s->twist_rad[i] > s->twist_rad[i - 1])) {
            return lf_error_set(err, LF_EINVAL,
                                "[spring] twist_rad[%d] = %g rad must be greater than "
                                "twist_rad[%d] = %g rad (ascending)",
                                i, s->twist_rad[i], i - 1, s->twist_rad[i - 1]);
        }
        if (!(s->torque_Nm[i] >= 0.0) || !isfinite(s->torque_Nm[i])) {
            return lf_error_set(err, LF_EINVAL, "[spring] torque_Nm[%d] = %g N*m must be >= 0", i,
                                s->torque_Nm[i]);
        }
    }
    return LF_OK;
}

lf_status lfi_leap_check_defs(const lf_leg_def *leg, const lf_body_def *body,
                              const lf_spring_def *spring, const lf_leap_def *leap, lf_error *err)
{
    if (!leg || !body || !spring || !leap) {
        return lf_error_set(err, LF_EINVAL, "leap: a definition (leg, body, spring, leap) is NULL");
    }
    lf_status s = lf_leg_validate(leg, err);
    if (s == LF_OK) {
        s = lfi_cfg_check_struct(&lf_body_table, body, err);
    }
    if (s == LF_OK) {
        s = lfi_cfg_check_struct(&lf_spring_table, spring, err);
    }
    if (s == LF_OK) {
        s = lfi_cfg_check_struct(&lf_leap_table, leap, err);
    }
    if (s == LF_OK) {
        s = check_table(spring, err);
    }
    if (s != LF_OK) {
        return s;
    }
    if (spring->preload == LF_PRELOAD_WINDUP && spring->ntwist > 0 &&
        spring->windup_rad > spring->twist_rad[spring->ntwist - 1]) {
        return lf_error_set(err, LF_EINVAL,
                            "[spring] windup_rad = %g rad lies beyond the torque table, which "
                            "ends at twist %g rad",
                            spring->windup_rad, spring->twist_rad[spring->ntwist - 1]);
    }
    if (fabs(leap->stop_rad - leap->crouch_rad) < 1e-6) {
        return lf_error_set(err, LF_EINVAL,
                            "[leap] stop_rad = %g rad equals crouch_rad = %g rad: the stroke "
                            "must have a length",
                            leap->stop_rad, leap->crouch_rad);
    }
    if (leap->foot_mode == LF_FOOT_TOE && !(fabs(leap->toe_x_m - leap->heel_x_m) > 1e-9)) {
        return lf_error_set(err, LF_EINVAL,
                            "[leap] foot_mode = toe needs a foot: toe_x_m = %g m and heel_x_m = "
                            "%g m must differ",
                            leap->toe_x_m, leap->heel_x_m);
    }
    return LF_OK;
}

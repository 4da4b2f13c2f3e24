/* SPDX-License-Identifier: MIT */
/* Parameter table of [control] (docs/control.md): each row is the only description of
 * its parameter. The actuator and sensor defaults are the engineering estimates of spec
 * trim-control-optim 2.2-2.3 for a ~66 g ornithopter (not datasheet values). */
#include <stddef.h>

#include "leapflap/config.h"
#include "leapflap/control.h"

#include "config/config_internal.h"

#define DEG (0.017453292519943295)

static const char *const k_gains[] = {"lqr", "manual", NULL};

#define C_ lf_control_def
static const lf_param k_control_rows[] = {
    LF_R_BOOL("control", 0, C_, enabled,
              "the controller flies the vehicle (off: no actuators, sensors or controller; "
              "the drive follows [drive])"),
    LF_R_ENUM("control", 0, k_gains, C_, gains,
              "feedback gains: lqr (discrete LQR on the period map of the [trim] orbit) or "
              "manual (the k_* gains below)"),
    LF_R_DOUBLE("control", "rad", -20 * DEG, -1.0, 0, C_, elevator_min_rad,
                "elevator travel, lower end (tail leading edge down)"),
    LF_R_DOUBLE("control", "rad", 20 * DEG, 0, 1.0, C_, elevator_max_rad,
                "elevator travel, upper end (tail leading edge up: nose-down moment)"),
    LF_R_DOUBLE_F("control", "rad/s", 400 * DEG, 0, 100, C_, elevator_rate_rad_s, LF_PF_MIN_EXCL,
                  "servo rate limit (spec 2.2: ~400 deg/s under load)"),
    LF_R_DOUBLE_F("control", "s", 0.025, 0, 1, C_, servo_tau_s, LF_PF_MIN_EXCL,
                  "servo lag (first order)"),
    LF_R_DOUBLE_F("control", "Hz", 10, 0, 100, C_, frequency_max_hz, LF_PF_MIN_EXCL,
                  "largest flapping frequency the motor can drive"),
    LF_R_DOUBLE_F("control", "Hz/s", 15, 0, 1000, C_, frequency_rate_hz_s, LF_PF_MIN_EXCL,
                  "spin-up and spin-down rate limit"),
    LF_R_DOUBLE_F("control", "s", 0.1, 0, 10, C_, motor_tau_s, LF_PF_MIN_EXCL,
                  "motor lag (first order)"),
    LF_R_DOUBLE_F("control", "W", 6, 0, 1000, C_, power_max_W, LF_PF_MIN_EXCL,
                  "largest electrical power of the drive (1S LiPo estimate)"),
    LF_R_DOUBLE_F("control", "1", 0.5, 0, 1, C_, drive_efficiency, LF_PF_MIN_EXCL,
                  "wing shaft power / electrical power"),
    LF_R_DOUBLE("control", "rad/s", 0, 0, 10, C_, gyro_noise_rad_s,
                "pitch-rate reading noise, standard deviation of each reading (0: ideal)"),
    LF_R_DOUBLE("control", "rad/s", 0, -1, 1, C_, gyro_bias_rad_s,
                "constant gyro offset (left after the prelaunch calibration)"),
    LF_R_DOUBLE("control", "rad", 0, 0, 1, C_, attitude_noise_rad,
                "pitch-attitude reading noise, standard deviation (0: ideal)"),
    LF_R_DOUBLE("control", "m/s", 0, 0, 10, C_, airspeed_noise_m_s,
                "airspeed reading noise, standard deviation (0: ideal)"),
    LF_R_DOUBLE("control", "m", 0, 0, 10, C_, height_noise_m,
                "height (barometer) reading noise, standard deviation (0: ideal)"),
    LF_R_DOUBLE("control", "s", 0, 0, 0.1, C_, delay_s,
                "sensing and computing delay: each command acts this long after the readings "
                "it is computed from"),
    LF_R_DOUBLE("control", "Hz", 0, 0, 10000, C_, command_rate_hz,
                "sample rate at which the servo and the motor controller take a new command "
                "(analog servos 50 Hz, digital up to 333 Hz); a command acts at the first sample "
                "instant after delay_s; 0: at once"),
    LF_R_INT("control", 1, 0, 2147483647, C_, seed,
             "seed of the sensor noise (the same seed gives the same flight)"),
    LF_R_DOUBLE_F("control", "m/s", 1.0, 0, 100, C_, lqr_speed_m_s, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated deviation of u and w"),
    LF_R_DOUBLE_F("control", "rad/s", 1.0, 0, 100, C_, lqr_rate_rad_s, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated deviation of the pitch rate"),
    LF_R_DOUBLE_F("control", "rad", 0.1, 0, 10, C_, lqr_pitch_rad, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated deviation of the pitch"),
    LF_R_DOUBLE_F("control", "m", 3.0, 0, 1000, C_, lqr_height_m, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated deviation of the height"),
    LF_R_DOUBLE_F("control", "m", 2.0, 0, 1e6, C_, lqr_int_speed_m, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated integral of the airspeed error (error x time scale)"),
    LF_R_DOUBLE_F("control", "m*s", 10.0, 0, 1e6, C_, lqr_int_height_m_s, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated integral of the height error"),
    LF_R_DOUBLE_F("control", "rad", 0.15, 0, 10, C_, lqr_elevator_rad, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated elevator command (about half travel)"),
    LF_R_DOUBLE_F("control", "Hz", 1.0, 0, 100, C_, lqr_frequency_hz, LF_PF_MIN_EXCL,
                  "LQR weight: tolerated frequency command"),
    LF_R_DOUBLE("control", "rad/rad", 0, -100, 100, C_, k_elevator_pitch,
                "gains = manual: elevator per rad of pitch above the orbit's"),
    LF_R_DOUBLE("control", "rad/(rad/s)", 0, -100, 100, C_, k_elevator_rate,
                "gains = manual: elevator per rad/s of pitch rate above the orbit's"),
    LF_R_DOUBLE("control", "rad/(m/s)", 0, -100, 100, C_, k_elevator_speed,
                "gains = manual: elevator per m/s of airspeed above the orbit's"),
    LF_R_DOUBLE("control", "Hz/(m/s)", 0, -100, 100, C_, k_frequency_speed,
                "gains = manual: frequency per m/s of airspeed above the orbit's"),
    LF_R_DOUBLE("control", "Hz/m", 0, -100, 100, C_, k_frequency_int_speed,
                "gains = manual: frequency per m of integrated speed error"),
    LF_R_DOUBLE("control", "Hz/m", 0, -100, 100, C_, k_frequency_height,
                "gains = manual: frequency per m above the height reference"),
    LF_R_DOUBLE("control", "Hz/(m*s)", 0, -100, 100, C_, k_frequency_int_height,
                "gains = manual: frequency per m*s of integrated height error"),
    LF_R_DOUBLE("control", "Hz", 0, 0, 100, C_, launch_frequency_hz,
                "launch: motor command from the drive's start until the loops engage (0: the "
                "trim's frequency)"),
    LF_R_DOUBLE("control", "rad", 0, -1, 1, C_, launch_elevator_rad,
                "launch: elevator held until the loops engage, relative to the trim's "
                "deflection"),
    LF_R_DOUBLE("control", "s", 0, 0, 100, C_, engage_delay_s,
                "the loops engage this long after the flight's start (lift-off for a leap)"),
    LF_R_BOOL("control", 0, C_, capture,
              "capture mode from engage_delay_s: the elevator holds a pitch attitude (the "
              "law's pitch and rate gains) at capture_frequency_hz until airspeed and climb "
              "are near the orbit's, then the loops engage"),
    LF_R_DOUBLE("control", "rad", 0, -1, 1, C_, capture_pitch_rad,
                "capture: pitch attitude held, relative to the trimmed orbit's pitch"),
    LF_R_DOUBLE("control", "Hz", 0, 0, 100, C_, capture_frequency_hz,
                "capture: motor command (0: frequency_max_hz), under the power limit"),
    LF_R_DOUBLE_F("control", "m/s", 1.0, 0, 10, C_, capture_speed_tol_m_s, LF_PF_MIN_EXCL,
                  "capture ends when the airspeed is within this of the orbit's ..."),
    LF_R_DOUBLE_F("control", "m/s", 1.0, 0, 10, C_, capture_climb_tol_m_s, LF_PF_MIN_EXCL,
                  "... and the climb rate within this of zero"),
    LF_R_BOOL("control", 0, C_, start_on_trim,
              "[flight] start = given: start on the [trim] orbit at its phase 0 (body, wing "
              "and actuator states; [flight] x0_m, z0_m give the position) instead of "
              "speed0_m_s .. q0_rad_s"),
    LF_R_DOUBLE("control", "m/s", 0, -10, 10, C_, perturb_speed_m_s,
                "start_on_trim: airspeed added to the orbit's at the start (u and w scaled)"),
    LF_R_DOUBLE("control", "rad", 0, -1, 1, C_, perturb_pitch_rad,
                "start_on_trim: pitch added to the orbit's at the start"),
    LF_R_DOUBLE("control", "rad/s", 0, -100, 100, C_, perturb_q_rad_s,
                "start_on_trim: pitch rate added to the orbit's at the start"),
};
#undef C_

const lf_param_table lf_control_table = {"control", k_control_rows,
                                         sizeof k_control_rows / sizeof k_control_rows[0]};

LFI_CFG_DEFAULT_FN(lf_control_default, lf_control_def, lf_control_table)

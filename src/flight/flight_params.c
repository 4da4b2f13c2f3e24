/* SPDX-License-Identifier: MIT */
/* Parameter tables of the flight stage: [flight], [tail], [drive], [trim], [run].
 * Each row is the only description of its parameter (docs/flight.md). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/config_internal.h"
#include "leapflap/config.h"
#include "leapflap/flight.h"

#define DEG (0.017453292519943295)
#define PI_ (3.14159265358979323846)

static const char *const k_start[] = {"leap", "given", "ground", NULL};
static const char *const k_touchdown[] = {"stop", "continue", NULL};
static const char *const k_gust[] = {"off", "one_minus_cosine", "step", NULL};
static const char *const k_rotation[] = {"leap", "none", "conserve", NULL};
static const char *const k_schedule[] = {"off", "constant", "ramp", NULL};
static const char *const k_drive_start[] = {"liftoff", "stance", NULL};
static const char *const k_theta_a_mode[] = {"body", "hold", NULL};
static const char *const k_condition[] = {"level", "climb", "speed", "speed_climb", NULL};
static const char *const k_trim_guess[] = {"averaged", "settle", NULL};
static const char *const k_trim_jacobian[] = {"forward", "central", NULL};
static const char *const k_trim_separation[] = {"newton", "fixed_point", NULL};
static const char *const k_unknowns[] = {"frequency",
                                         "theta_a",
                                         "tail_incidence",
                                         "frequency_theta_a",
                                         "frequency_tail_incidence",
                                         "theta_a_tail_incidence",
                                         NULL};

#define F_ lf_flight_def
static const lf_param k_flight_rows[] = {
    LF_R_ENUM("flight", 0, k_start, F_, start,
              "where the flight starts: leap (lift-off state of the leap), given (x0..q0 "
              "below), ground (at rest on the ground)"),
    LF_R_BOOL("flight", 1, F_, aero,
              "aerodynamic forces of wings, tail and body on (off: ballistic flight)"),
    LF_R_DOUBLE("flight", "kg", 0, 0, 100, F_, mass_kg,
                "vehicle mass; 0: body + legs from [body] and [leg] (paper Table 1: 66 g)"),
    LF_R_DOUBLE("flight", "kg*m^2", 0, 0, 1e12, F_, pitch_inertia_kg_m2,
                "pitch moment of inertia about the CG; 0: from the vehicle (a huge value holds the "
                "pitch: glide checks)"),
    LF_R_DOUBLE("flight", "m", 0, -1e6, 1e6, F_, x0_m,
                "start = given: horizontal position of the CG"),
    LF_R_DOUBLE("flight", "m", 1.0, 0, 1e5, F_, z0_m,
                "start = given: height of the CG above the ground"),
    LF_R_DOUBLE("flight", "m/s", 8.0, 0, 100, F_, speed0_m_s, "start = given: speed of the CG"),
    LF_R_DOUBLE("flight", "rad", 0, -PI_ / 2, PI_ / 2, F_, path0_rad,
                "start = given: flight-path angle above the horizontal"),
    LF_R_DOUBLE("flight", "rad", 0, -PI_, PI_, F_, pitch0_rad,
                "start = given: body pitch, nose-up positive"),
    LF_R_DOUBLE("flight", "rad/s", 0, -100, 100, F_, q0_rad_s, "start = given: pitch rate"),
    LF_R_DOUBLE("flight", "m^2", 4.0e-4, 0, 1, F_, body_cda_m2,
                "body drag area Cd*A with the legs folded along the body after lift-off "
                "(assumed: ~9 cm^2 frontal area, Cd 0.45; the paper gives none)"),
    LF_R_DOUBLE("flight", "m^2", 8.0e-4, 0, 1, F_, body_cda_legs_m2,
                "body drag area Cd*A with the legs out (stance, on the ground); the paper: "
                "folding the legs lowers the drag (Sec. 6.1)"),
    LF_R_DOUBLE("flight", "m", 0.01, -1, 1, F_, hinge_x_m,
                "wing hinge (leading edge at the root) ahead (+) of the CG, body axis"),
    LF_R_DOUBLE("flight", "m", -0.01, -1, 1, F_, hinge_z_m,
                "wing hinge below (+) the CG (FRD z down; negative: above)"),
    LF_R_DOUBLE("flight", "m", 0.03, 0, 10, F_, ground_z_m,
                "height of the CG when the vehicle rests on the ground"),
    LF_R_DOUBLE("flight", "1", 0.5, 0, 5, F_, friction,
                "Coulomb friction coefficient between the vehicle and the ground"),
    LF_R_DOUBLE("flight", "1", 0.2, 0, 1, F_, restitution,
                "normal coefficient of restitution at a ground impact"),
    LF_R_DOUBLE("flight", "m/s", 0.3, 0, 100, F_, bounce_min_m_s,
                "rebound speeds below this end the bounce: the vehicle stays on the ground"),
    LF_R_DOUBLE("flight", "m/s", 2.0, 0, 100, F_, crash_speed_m_s,
                "touchdown normal speed from which a touchdown counts as a crash (below: landing)"),
    LF_R_ENUM("flight", 0, k_touchdown, F_, touchdown,
              "after a touchdown that follows real flight: stop the run, or continue "
              "(bounce, slide, sit)"),
    LF_R_DOUBLE("flight", "m", 0.05, 0, 100, F_, liftoff_height_m,
                "height above ground_z_m that counts as airborne (hops below it are not flight)"),
    LF_R_ENUM("flight", 0, k_rotation, F_, liftoff_rotation,
              "pitch rate taken over from the leap: leap (the locked vehicle's, e.g. -85 rad/s "
              "for the paper's flat-foot leg), none (zero: the paper's assumption, it reports "
              "no body rotation; the angular momentum is assumed taken up, e.g. by the folding "
              "legs), or conserve (recommended: velocity and pitch rate from the linear and "
              "angular momentum of body and leg links about the vehicle CoM, reported in the "
              "hand-over bookkeeping)"),
    LF_R_DOUBLE_F("flight", "s", 10.0, 0, 3600, F_, t_end_s, LF_PF_MIN_EXCL,
                  "flight duration from its start"),
    LF_R_DOUBLE_F("flight", "s", 0.005, 0, 10, F_, output_dt_s, LF_PF_MIN_EXCL,
                  "spacing of the time-series samples"),
    LF_R_DOUBLE_F("flight", "1", 1e-8, 1e-14, 1e-2, F_, rtol, 0u,
                  "relative tolerance of the flight integrator (CVODE)"),
    LF_R_DOUBLE_F("flight", "1", 1e-10, 1e-16, 1e-2, F_, atol, 0u,
                  "absolute tolerance of the flight integrator (SI units of each state)"),
    LF_R_DOUBLE_F("flight", "1", 1e-8, 1e-16, 1e-2, F_, separation_atol, 0u,
                  "absolute tolerance of the wing's separation states (attached fractions "
                  "X in [0, 1], dynamic_stall = on); the other states use atol"),
    LF_R_DOUBLE_F("flight", "1", 0.1, 1e-3, 10, F_, nonlin_conv_coef, 0u,
                  "safety factor of the corrector's convergence test, relative to the local "
                  "error test (CVODE's nlscoef; 0.1 is CVODE's default, larger stops the "
                  "fixed-point iteration sooner: fewer right-hand sides per step)"),
    LF_R_DOUBLE("flight", "s", 0, 0, 10, F_, max_step_s,
                "largest integrator step; 0: a twentieth of a flap period"),
    LF_R_BOOL("flight", 1, F_, added_mass_coupling,
              "solve the wing loads' dependence on the pitch acceleration consistently "
              "(off: the wings see qdot = 0)"),
    LF_R_INT("flight", 5, 2, 1000, F_, steady_cycles,
             "number of consecutive cycle means that must agree for steady flight"),
    LF_R_DOUBLE_F("flight", "m/s", 0.02, 0, 10, F_, steady_tol_m_s, LF_PF_MIN_EXCL,
                  "steady when the cycle-mean airspeed and climb rate each spread by at most "
                  "this over steady_cycles cycles"),
    LF_R_DOUBLE_F("flight", "s", 0.5, 0, 100, F_, steady_window_s, LF_PF_MIN_EXCL,
                  "averaging window used as a 'cycle' while the wings do not flap"),
    LF_R_ENUM("flight", 0, k_gust, F_, gust_shape,
              "vertical gust: off, one_minus_cosine (w = gust_speed (1 - cos(2 pi (t - "
              "gust_start) / gust_duration)) / 2 over gust_duration) or step (gust_speed from "
              "gust_start for gust_duration)"),
    LF_R_DOUBLE("flight", "m/s", 1.0, -100, 100, F_, gust_speed_m_s,
                "gust: upward air speed at its peak"),
    LF_R_DOUBLE("flight", "s", 0, 0, 1e6, F_, gust_start_s,
                "gust: time it begins (the simulation's clock: 0 at the leap's start)"),
    LF_R_DOUBLE_F("flight", "s", 0.5, 0, 1e6, F_, gust_duration_s, LF_PF_MIN_EXCL,
                  "gust: its length"),
    LF_R_DOUBLE("flight", "m/s", 1.0, 0, 100, F_, stall_speed_m_s,
                "an airborne vehicle whose cycle-mean airspeed falls below this has stalled"),
    LF_R_DOUBLE_F("flight", "rad", 50 * DEG, 0, PI_, F_, stall_alpha_rad, LF_PF_MIN_EXCL,
                  "stalled when |cycle-mean body angle of attack| exceeds this for "
                  "steady_cycles cycles"),
    LF_R_DOUBLE_F("flight", "rad", 120 * DEG, 0, 10, F_, pitch_limit_rad, LF_PF_MIN_EXCL,
                  "|pitch| beyond this is divergence (tumbling)"),
    LF_R_DOUBLE_F("flight", "m/s", 60, 0, 1000, F_, speed_limit_m_s, LF_PF_MIN_EXCL,
                  "airspeed beyond this is divergence"),
};
#undef F_

#define T_ lf_tail_def
static const lf_param k_tail_rows[] = {
    LF_R_BOOL("tail", 1, T_, enabled, "horizontal tail on"),
    LF_R_DOUBLE_F("tail", "m^2", 0.003, 0, 1, T_, area_m2, LF_PF_MIN_EXCL,
                  "tail planform area (assumed: a quarter of the paper's wing area; the paper "
                  "gives no tail)"),
    LF_R_DOUBLE_F("tail", "1", 2.0, 0, 50, T_, aspect_ratio, LF_PF_MIN_EXCL,
                  "tail aspect ratio, for the lift slope 2*pi*AR/(AR+2)"),
    LF_R_DOUBLE("tail", "1/rad", 0, 0, 10, T_, cla_per_rad, "tail lift slope; 0: 2*pi*AR/(AR+2)"),
    LF_R_DOUBLE("tail", "m", 0.12, 0, 10, T_, arm_m,
                "distance from the CG back to the tail's aerodynamic centre"),
    LF_R_DOUBLE("tail", "m", 0, -1, 1, T_, height_m, "tail aerodynamic centre above (+) the CG"),
    LF_R_DOUBLE("tail", "rad", 0, -0.7, 0.7, T_, incidence_rad,
                "tail incidence relative to the body axis, leading edge up +"),
    LF_R_DOUBLE("tail", "1", 0.02, 0, 2, T_, cd0, "tail zero-lift drag coefficient"),
    LF_R_DOUBLE("tail", "1", 1.2, 0, 3, T_, cd90,
                "tail drag coefficient broadside (flat plate of finite AR, spec aero-mst 2.4-D)"),
    LF_R_DOUBLE("tail", "1", 1.0, 0, 3, T_, downwash_factor,
                "downwash at the tail eps = factor * 2 C_L,wing / (pi AR_wing) (far wake of an "
                "elliptic wing; quasi-steady)"),
    LF_R_DOUBLE("tail", "rad", 20 * DEG, 0, 1.5, T_, max_downwash_rad,
                "clamp of |eps| (at low airspeed C_L,wing is unbounded, pitfall P15)"),
};
#undef T_

#define D_ lf_drive_def
static const lf_param k_drive_rows[] = {
    LF_R_ENUM("drive", 1, k_schedule, D_, schedule,
              "flapping frequency: off (wings held still, gliding), constant ([wing] "
              "frequency_hz), ramp (from ramp_start_hz up to it)"),
    LF_R_ENUM("drive", 0, k_drive_start, D_, start,
              "the drive starts at lift-off, or at the start of the stance (then the wing "
              "force enters the leap dynamics)"),
    LF_R_DOUBLE("drive", "s", 0, 0, 100, D_, delay_s,
                "delay of the drive start after its start event"),
    LF_R_DOUBLE_F("drive", "s", 0.5, 0, 100, D_, ramp_time_s, LF_PF_MIN_EXCL,
                  "duration of the frequency ramp"),
    LF_R_DOUBLE("drive", "Hz", 0, 0, 100, D_, ramp_start_hz, "frequency at the start of the ramp"),
    LF_R_ENUM("drive", 0, k_theta_a_mode, D_, theta_a_mode,
              "theta_a seen by the wings: body (= [wing] theta_a + body angle of attack), or "
              "hold (flapping axis servoed so theta_a stays at [wing] theta_a, the paper's "
              "state variable)"),
};
#undef D_

#define R_ lf_trim_def
static const lf_param k_trim_rows[] = {
    LF_R_ENUM("trim", 0, k_condition, R_, condition,
              "level (mean climb 0 at speed_m_s, two unknowns), climb (mean climb = "
              "climb_rate_m_s, one unknown), speed (mean airspeed = speed_m_s, one unknown), "
              "speed_climb (both, two unknowns)"),
    LF_R_ENUM("trim", 3, k_unknowns, R_, unknowns,
              "parameters solved for, as many as the condition has equations"),
    LF_R_DOUBLE_F("trim", "m/s", 8.0, 0, 100, R_, speed_m_s, LF_PF_MIN_EXCL,
                  "requested cycle-mean airspeed"),
    LF_R_DOUBLE("trim", "m/s", 0, -50, 50, R_, climb_rate_m_s, "requested cycle-mean climb rate"),
    LF_R_INT("trim", 40, 1, 1000, R_, max_iter,
             "Newton iterations at most for each initial guess (the given trim, the averaged "
             "model's, the settled one; half as many while another guess remains), 2 "
             "max_iter over all guesses"),
    LF_R_DOUBLE_F("trim", "1", 1e-9, 0, 1e-2, R_, tol, LF_PF_MIN_EXCL,
                  "convergence: max-norm of the residual (periodicity of u, w, q, pitch and of "
                  "the separation states in SI units; mean climb and speed errors in m/s)"),
    LF_R_DOUBLE_F("trim", "1", 1e-6, 0, 1e-1, R_, fd_step, LF_PF_MIN_EXCL,
                  "relative finite-difference step of the shooting Jacobian: h = fd_step * "
                  "max(|z|, z_typ), z_typ = V (u, w), 1 rad/s, 0.1 rad (pitch), the guess's "
                  "frequency, 0.05 rad (angles), 1 (separation states)"),
    LF_R_DOUBLE_F("trim", "1", 1e-11, 1e-14, 1e-4, R_, rtol, 0u,
                  "relative tolerance of the integrator inside the shooting"),
    LF_R_INT("trim", 30, 0, 100000, R_, settle_periods,
             "flap periods simulated from level flight at speed_m_s for the settled guess"),
    LF_R_INT("trim", 20, 0, 100000, R_, verify_periods,
             "flap periods re-simulated from the trimmed state to check it stays on the orbit"),
    LF_R_ENUM("trim", 0, k_trim_guess, R_, guess,
              "initial guess of the shooting: averaged (the cycle-averaged model's trim; "
              "settle when it does not converge) or settle (settle_periods simulated from level "
              "flight at speed_m_s)"),
    LF_R_ENUM("trim", 0, k_trim_jacobian, R_, jacobian,
              "finite differences of the shooting Jacobian: forward or central (twice the "
              "integrations), step fd_step * max(|z|, z_typ)"),
    LF_R_DOUBLE_F("trim", "Hz", 20.0, 0, 1000, R_, max_frequency_hz, LF_PF_MIN_EXCL,
                  "highest flapping frequency the averaged model's lift and thrust margins "
                  "consider"),
    LF_R_DOUBLE_F("trim", "rad", 0.35, 0, 1.5, R_, tail_travel_rad, LF_PF_MIN_EXCL,
                  "tail incidence range +-travel over which the pitch-trim margin looks for a "
                  "zero cycle-mean pitching moment"),
    LF_R_DOUBLE("trim", "1", 0.1, 0, 1, R_, margin_tolerance,
                "a margin of the averaged model below -margin_tolerance: no periodic orbit, "
                "the shooting is not attempted (covers the averaging error)"),
    LF_R_ENUM("trim", 1, k_trim_separation, R_, separation,
              "the wings' separation states in the shooting: fixed_point (made periodic by "
              "fixed-point iteration beside Newton, 4 + unknowns integrations per Jacobian) or "
              "newton (unknowns of a square Newton system beside u, w, q, pitch: one more "
              "integration per state, more robust in deep separation, harder from a settled "
              "guess)"),
};
#undef R_

#define U_ lf_run_def
static const lf_param k_run_rows[] = {
    LF_R_BOOL("run", 1, U_, ballistic, "case: leap with the wings off (paper Sec. 6.1, Fig. 10)"),
    LF_R_BOOL("run", 1, U_, no_leap,
              "case: wings flapping with no leap, at frequencies no_leap_min_hz.."
              "no_leap_max_hz (paper: no lift-off at any frequency)"),
    LF_R_DOUBLE_F("run", "Hz", 1.0, 0, 100, U_, no_leap_min_hz, LF_PF_MIN_EXCL,
                  "lowest frequency of the no-leap case"),
    LF_R_DOUBLE_F("run", "Hz", 18.0, 0, 100, U_, no_leap_max_hz, LF_PF_MIN_EXCL,
                  "highest frequency of the no-leap case (paper's range: 18 Hz)"),
    LF_R_INT("run", 18, 1, 200, U_, no_leap_count,
             "number of frequencies of the no-leap case (evenly spaced)"),
    LF_R_DOUBLE_F("run", "s", 3.0, 0, 3600, U_, no_leap_time_s, LF_PF_MIN_EXCL,
                  "duration of each no-leap run"),
    LF_R_DOUBLE("run", "m/s", 8.8, 0, 100, U_, case1_liftoff_m_s,
                "case: lift-off speed of the 1 Hz leap (paper text Sec. 6.2); 0: skip"),
    LF_R_DOUBLE_F("run", "Hz", 1.0, 0, 100, U_, case1_hz, LF_PF_MIN_EXCL,
                  "flapping frequency of case 1"),
    LF_R_DOUBLE("run", "rad", 4.5 * DEG, -0.7, 0.7, U_, case1_theta_a_rad,
                "theta_a of case 1 (paper: 4.5 deg)"),
    LF_R_DOUBLE("run", "m/s", 10.0, 0, 100, U_, case1b_liftoff_m_s,
                "case 1 again at the Fig. 13 caption's lift-off speed (ERRATA #13); 0: skip"),
    LF_R_DOUBLE("run", "m/s", 9.2, 0, 100, U_, case2_liftoff_m_s,
                "case: lift-off speed of the 5 Hz leap (paper text Sec. 6.2, Fig. 14); 0: skip"),
    LF_R_DOUBLE_F("run", "Hz", 5.0, 0, 100, U_, case2_hz, LF_PF_MIN_EXCL,
                  "flapping frequency of case 2"),
    LF_R_DOUBLE("run", "rad", 4.5 * DEG, -0.7, 0.7, U_, case2_theta_a_rad,
                "theta_a of case 2 (the paper keeps theta_a of case 1)"),
    LF_R_DOUBLE_F("run", "s", 10.0, 0, 3600, U_, t_end_s, LF_PF_MIN_EXCL,
                  "flight duration of the leap cases (the paper's figures span 10 s)"),
};
#undef U_

#define NROWS(a) (sizeof(a) / sizeof((a)[0]))
const lf_param_table lf_flight_table = {"flight", k_flight_rows, NROWS(k_flight_rows)};
const lf_param_table lf_tail_table = {"tail", k_tail_rows, NROWS(k_tail_rows)};
const lf_param_table lf_drive_table = {"drive", k_drive_rows, NROWS(k_drive_rows)};
const lf_param_table lf_trim_table = {"trim", k_trim_rows, NROWS(k_trim_rows)};
const lf_param_table lf_run_table = {"run", k_run_rows, NROWS(k_run_rows)};

LFI_CFG_DEFAULT_FN(lf_flight_default, lf_flight_def, lf_flight_table)

LFI_CFG_DEFAULT_FN(lf_tail_default, lf_tail_def, lf_tail_table)

LFI_CFG_DEFAULT_FN(lf_drive_default, lf_drive_def, lf_drive_table)

LFI_CFG_DEFAULT_FN(lf_trim_default, lf_trim_def, lf_trim_table)

LFI_CFG_DEFAULT_FN(lf_run_default, lf_run_def, lf_run_table)

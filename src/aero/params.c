/* SPDX-License-Identifier: MIT */
/* Parameter tables of the aero stage: [air], [wing], [mst], the stand-alone
 * case ([flight] speed_m_s, [sim]) and [size]. Every default carries its
 * source; docs/aero.md discusses them. */
#include <stddef.h>

#include "aero/aero_internal.h"
#include "config/config_internal.h"

#define DEG (LFI_AERO_PI / 180.0)

/* ---- [air] ---- */
#define A_ lf_air_def
static const lf_param k_air_rows[] = {
    LF_R_DOUBLE_F("air", "kg/m^3", 1.225, 0, 2000, A_, density_kg_m3, LF_PF_MIN_EXCL,
                  "air density rho (ISA sea level 1.225; the paper uses 1.25)"),
    LF_R_DOUBLE_F("air", "m^2/s", 1.5e-5, 0, 1e-2, A_, kinematic_viscosity_m2_s, LF_PF_MIN_EXCL,
                  "kinematic viscosity nu for Re = U c / nu (1.5e-5 as in public MST codes; "
                  "water 1.0e-6)"),
};
#undef A_

/* ---- [wing] ---- */
static const char *const k_planforms[] = {"elliptical", "rectangular", "tapered",
                                          "table",      "strips",      NULL};
static const char *const k_flaps[] = {"sine", "table", NULL};
static const char *const k_models[] = {"mst", "uvlm", NULL};
static const char *const k_spacings[] = {"cosine", "uniform", NULL};
static const char *const k_wakes[] = {"prescribed", "free", NULL};

#define W_ lf_wing_def
static const lf_param k_wing_rows[] = {
    LF_R_ENUM("wing", 0, k_planforms, W_, planform,
              "planform shape; table/strips take their chords from chord_table_m"),
    LF_R_DOUBLE_F("wing", "m", 0.241, 0, 100, W_, span_m, LF_PF_MIN_EXCL,
                  "tip-to-tip span b (0.241 m: AR 4.8 with the paper's 0.0121 m^2, ERRATA #11)"),
    LF_R_DOUBLE("wing", "m^2", 0.0121, 0, 1000, W_, area_m2,
                "area S of both wings (paper Table 1: 0.0121); 0: from span and aspect_ratio"),
    LF_R_DOUBLE("wing", "1", 0, 0, 100, W_, aspect_ratio,
                "aspect ratio b^2/S; 0: from span and area; both given must agree within 0.1%"),
    LF_R_DOUBLE("wing", "1", 0.5, 0, 10, W_, taper_ratio,
                "tapered planform: tip chord / root chord"),
    LF_R_DLIST("wing", "m", 0, 100, W_, chord_table_m, nchords, LF_WING_MAX_CHORDS,
               "planform = table: chords at equally spaced stations from root to tip (>= 2); "
               "planform = strips: the chord of each strip, root first (one per strip)"),
    LF_R_DOUBLE("wing", "1", 0, 0, 1, W_, axis_chord_frac,
                "chordwise position of the straight flapping-axis line, fraction of the local "
                "chord aft of the leading edge (0: straight leading edge)"),
    LF_R_INT("wing", 12, 1, LF_WING_MAX_STRIPS, W_, strips, "strips per wing N (the paper: 12)"),
    LF_R_ENUM("wing", 0, k_flaps, W_, flap,
              "flapping law: sine (beta0 + amplitude cos 2 pi f t) or table (flap_table_rad over "
              "one period)"),
    LF_R_DOUBLE("wing", "rad", 20 * DEG, 0, LFI_AERO_PI / 2, W_, amplitude_rad,
                "flapping amplitude Gamma (20 deg as in DeLaurier's sample case)"),
    LF_R_DOUBLE_F("wing", "Hz", 15, 0, 1000, W_, frequency_hz, LF_PF_MIN_EXCL,
                  "flapping frequency f (the paper's MST case: 15 Hz)"),
    LF_R_DOUBLE("wing", "rad", 0, -LFI_AERO_PI / 2, LFI_AERO_PI / 2, W_, mean_dihedral_rad,
                "mean flapping angle beta0 (sine law)"),
    LF_R_DLIST("wing", "rad", -LFI_AERO_PI / 2, LFI_AERO_PI / 2, W_, flap_table_rad, nflap,
               LF_WING_MAX_FLAP,
               "flap = table: beta at t = j/(n f), j = 0..n-1 (e.g. from the linkage), "
               "trigonometric interpolation"),
    LF_R_DOUBLE("wing", "rad", 4.5 * DEG, -LFI_AERO_PI, LFI_AERO_PI, W_, theta_a_rad,
                "flapping-axis pitch: to U in `aero`, to body x in flight (+ body AoA)"),
    LF_R_DOUBLE("wing", "rad", 0, -LFI_AERO_PI / 2, LFI_AERO_PI / 2, W_, mean_pitch_rad,
                "mean chord pitch relative to the flapping axis theta_bar_w"),
    LF_R_DOUBLE("wing", "rad/m", 0, -100, 100, W_, twist_rad_per_m,
                "linear dynamic twist tau_w: theta_w = -tau_w y sin(2 pi f t) (0: rigid wing, as "
                "in the paper)"),
    LF_R_ENUM("wing", 0, k_models, W_, model,
              "wing model: mst (DeLaurier's strip theory, [mst]) or uvlm (unsteady vortex "
              "lattice, [uvlm]; `aero` only)"),
    LF_P_INT("uvlm", "chordwise_panels", 6, 1, 64, W_, uvlm.chordwise_panels,
             "panels along the chord N_c (uniform; 4-8 is usual, spec 7.3)"),
    LF_P_INT("uvlm", "spanwise_panels", 12, 1, LF_WING_MAX_STRIPS, W_, uvlm.spanwise_panels,
             "panels along one wing's span N_s (12-18 usual, spec 7.3)"),
    LF_P_ENUM("uvlm", "spacing", 0, k_spacings, W_, uvlm.spacing,
              "spanwise panel spacing: cosine (dense at the tip) or uniform"),
    LF_P_ENUM("uvlm", "wake", 0, k_wakes, W_, uvlm.wake,
              "wake convection: prescribed (with the free stream) or free (free stream plus every "
              "induced velocity, explicit Euler)"),
    LF_P_DOUBLE("uvlm", "wake_length_chords", "1", 0, 0, 1e6, W_, uvlm.wake_length_chords,
                "wake kept behind the wing in mean chords travelled at U (older rows dropped; 0: "
                "the whole wake; >= 5 keeps C_L, C_T within about 1 %, spec 4.5)"),
    LF_P_INT("uvlm", "max_wake_rows", 0, 0, 10000000, W_, uvlm.max_wake_rows,
             "largest number of wake rows kept (0: no limit); with wake_length_chords the "
             "smaller limit applies"),
    LF_P_DOUBLE(
        "uvlm", "te_offset", "1", 0.25, 0, 1, W_, uvlm.te_offset,
        "f_w: the newest shed vortex leg lies f_w V_rel dt behind the trailing edge (V_rel the "
        "relative speed there) "
        "(0.25: PteraSoftware; 0.3: Katz & Plotkin's program)"),
    LF_P_DOUBLE("uvlm", "wake_core_chords", "1", 0.03, 0, 1, W_, uvlm.wake_core_chords,
                "core radius of the wake vortices in mean chords (0.03: PteraSoftware after "
                "Ramasamy & Leishman 2007)"),
    LF_P_INT("uvlm", "threads", 1, 1, 256, W_, uvlm.threads,
             "OpenMP threads of the vortex-lattice kernel (results bit-identical for any count)"),
};
#undef W_

/* ---- [mst] ---- */
#define M_ lf_mst_def
static const lf_param k_mst_rows[] = {
    LF_R_BOOL("mst", 1, M_, dynamic_stall,
              "on: the extension (exact flow angles, separation state, finite-AR post-stall, "
              "valid at U = 0); off: exactly DeLaurier's MST (small angles, static switch)"),
    LF_R_DOUBLE("mst", "1", 0.98, 0, 1, M_, eta_s,
                "leading-edge suction efficiency (0.98: code default of public MST codes, no "
                "first-hand source)"),
    LF_R_DOUBLE("mst", "rad", 0.5 * DEG, -0.5, 0.5, M_, alpha0_rad,
                "section zero-lift angle alpha0 (0.5 deg: public MST codes; 0 for symmetric "
                "sections)"),
    LF_R_DOUBLE("mst", "rad", 13 * DEG, 0, LFI_AERO_PI, M_, stall_max_rad,
                "upper stall limit of alpha_LE (13 deg: Liebeck LPT 110A in public codes)"),
    LF_R_DOUBLE("mst", "rad", -13 * DEG, -LFI_AERO_PI, 0, M_, stall_min_rad,
                "lower stall limit of alpha_LE (-13 deg: symmetric guess, spec pitfall P9)"),
    LF_R_DOUBLE_F("mst", "1", 1.98, 0, 5, M_, cd_cf, LF_PF_MIN_EXCL,
                  "cross-flow drag coefficient of separated flow (1.98: 2-D flat plate, "
                  "Hoerner)"),
    LF_R_DOUBLE("mst", "1", 0.025, -1, 1, M_, cmac,
                "moment coefficient about the a.c., nose-up + (0.025: public codes; sign "
                "unverified, pitfall P11)"),
    LF_R_DOUBLE_F("mst", "1", 0.5, 0, 10, M_, jones_c1_num, LF_PF_MIN_EXCL,
                  "C1 = num AR / (den + AR) (Scherer fit of Jones' function)"),
    LF_R_DOUBLE_F("mst", "1", 2.32, 0, 100, M_, jones_c1_den, LF_PF_MIN_EXCL,
                  "C1 = num AR / (den + AR)"),
    LF_R_DOUBLE_F("mst", "1", 0.181, 0, 10, M_, jones_c2_const, LF_PF_MIN_EXCL,
                  "C2 = const + coef / AR"),
    LF_R_DOUBLE("mst", "1", 0.772, 0, 100, M_, jones_c2_coef, "C2 = const + coef / AR"),
    LF_R_DOUBLE("mst", "1", 0.89, 0, 10, M_, cdf_coef,
                "friction Cdf = coef / (log10 Re)^exp (Hoerner turbulent plate; 0: no friction)"),
    LF_R_DOUBLE_F("mst", "1", 2.58, 0, 10, M_, cdf_exp, LF_PF_MIN_EXCL,
                  "exponent of the friction law"),
    LF_R_DOUBLE("mst", "1", 1000, 10, 1e9, M_, re_min,
                "Reynolds-number floor of the friction law (the law has a pole at Re = 1)"),
    LF_R_DOUBLE("mst", "1", 0.5, 0, 1, M_, sep_apparent_factor,
                "fraction of the apparent-mass force kept in separated flow (DeLaurier: 0.5)"),
    LF_R_DOUBLE("mst", "1", 3.75, 0, 100, M_, tau1,
                "separation-state time constant in chords travelled c/V (An et al. 2021, "
                "NACA 0009, Re 4.9e4); 0: no state"),
    LF_R_DOUBLE("mst", "1", 4.375, 0, 100, M_, tau2,
                "separation rate lag in c/V: X0(alpha_LE - tau2 c/V dalpha/dt) (An et al. 2021)"),
    LF_R_DOUBLE("mst", "rad", 2 * DEG, 0, 1, M_, stall_width_rad,
                "width of the smooth static separation curve beyond each stall limit (0: step)"),
    LF_R_BOOL("mst", 1, M_, finite_ar_cd90,
              "extension: post-stall normal force CD90(AR) sin a / (a_ + b_ abs(sin a)) instead of "
              "the 2-D cd_cf"),
    LF_R_DOUBLE("mst", "1", 0.81, 0, 5, M_, cd90_ar_drop,
                "CD90 = cd_cf - drop (1 - exp(-scale/AR)) (Montgomerie, via Lindenburg)"),
    LF_R_DOUBLE_F("mst", "1", 20, 0, 1000, M_, cd90_ar_scale, LF_PF_MIN_EXCL,
                  "scale of the CD90(AR) fit"),
    LF_R_DOUBLE_F("mst", "1", 0.56, 0, 10, M_, deep_stall_a, LF_PF_MIN_EXCL,
                  "deep-stall saturation CN = CD90 sin a / (a_ + b_ abs(sin a)) (Lindenburg)"),
    LF_R_DOUBLE("mst", "1", 0.44, 0, 10, M_, deep_stall_b, "deep-stall saturation coefficient b_"),
};
#undef M_

/* ---- stand-alone case ---- */
#define C_ lf_aero_case_def
static const lf_param k_case_rows[] = {
    LF_R_DOUBLE("flight", "m/s", 10, 0, 200, C_, speed_m_s,
                "flight speed U of `leapflap aero` and `leapflap size` (the paper: 10 m/s)"),
    LF_R_INT("sim", 4, 1, 10000, C_, cycles,
             "flapping cycles of `leapflap aero`; means are over the last one"),
    LF_R_INT("sim", 200, 8, 100000, C_, steps_per_cycle,
             "output samples per flapping cycle of `leapflap aero`"),
};
#undef C_

/* ---- [size] ---- */
#define S_ lf_size_def
static const lf_param k_size_rows[] = {
    LF_R_DOUBLE_F("size", "1", 0.873, 0, 10, S_, lift_coefficient, LF_PF_MIN_EXCL,
                  "cruise lift coefficient C_L of L = 1/2 C_L rho V^2 S (the "
                  "paper: 0.873)"),
    LF_R_DOUBLE("size", "N", 0, 0, 1e6, S_, weight_N,
                "0: compute the weight carried at [flight] speed_m_s; > 0: the speed needed"),
};
#undef S_

#define NROWS(a) (sizeof(a) / sizeof((a)[0]))
const lf_param_table lf_air_table = {"air", k_air_rows, NROWS(k_air_rows)};
const lf_param_table lf_wing_table = {"wing", k_wing_rows, NROWS(k_wing_rows)};
const lf_param_table lf_mst_table = {"mst", k_mst_rows, NROWS(k_mst_rows)};
const lf_param_table lf_aero_case_table = {"aero", k_case_rows, NROWS(k_case_rows)};
const lf_param_table lf_size_table = {"size", k_size_rows, NROWS(k_size_rows)};

LFI_CFG_DEFAULT_FN(lf_air_default, lf_air_def, lf_air_table)

LFI_CFG_DEFAULT_FN(lf_wing_default, lf_wing_def, lf_wing_table)

LFI_CFG_DEFAULT_FN(lf_mst_default, lf_mst_def, lf_mst_table)

LFI_CFG_DEFAULT_FN(lf_aero_case_default, lf_aero_case_def, lf_aero_case_table)

LFI_CFG_DEFAULT_FN(lf_size_default, lf_size_def, lf_size_table)

const char *lf_strip_comp_name(int comp)
{
    static const char *const names[LF_STRIP_NCOMP] = {"dNc_N", "dNa_N", "dTs_N", "dDc_N",
                                                      "dDf_N", "dN_N",  "dL_N",  "dT_N"};
    return comp >= 0 && comp < LF_STRIP_NCOMP ? names[comp] : "?";
}

/* SPDX-License-Identifier: MIT */
/* Parameter tables of the aero stage: [air], [wing], [mst], the stand-alone
 * case ([flight] speed_m_s, [sim]) and [size]. Every default carries its
 * source; docs/aero.md discusses them. */
#include <stddef.h>

#include "aero/aero_internal.h"

#define DEG (LFI_AERO_PI / 180.0)

/* ---- [air] ---- */
#define A_ lf_air_def
static const lf_param k_air_rows[] = {
    LF_P_DOUBLE_F("air", "density_kg_m3", "kg/m^3", 1.225, 0, 2000, A_, density_kg_m3,
                  LF_PF_MIN_EXCL, "air density rho (ISA sea level 1.225; the paper uses 1.25)"),
    LF_P_DOUBLE_F("air", "kinematic_viscosity_m2_s", "m^2/s", 1.5e-5, 0, 1e-2, A_,
                  kinematic_viscosity_m2_s, LF_PF_MIN_EXCL,
                  "kinematic viscosity nu for Re = U c / nu (1.5e-5 as in public MST codes; "
                  "water 1.0e-6)"),
};
#undef A_

/* ---- [wing] ---- */
static const char *const k_planforms[] = {"elliptical", "rectangular", "tapered",
                                          "table",      "strips",      NULL};
static const char *const k_flaps[] = {"sine", "table", NULL};

#define W_ lf_wing_def
static const lf_param k_wing_rows[] = {
    LF_P_ENUM("wing", "planform", 0, k_planforms, W_, planform,
              "planform shape; table/strips take their chords from chord_table_m"),
    LF_P_DOUBLE_F("wing", "span_m", "m", 0.241, 0, 100, W_, span_m, LF_PF_MIN_EXCL,
                  "tip-to-tip span b (0.241 m: AR 4.8 with the paper's 0.0121 m^2, ERRATA #11)"),
    LF_P_DOUBLE("wing", "area_m2", "m^2", 0.0121, 0, 1000, W_, area_m2,
                "area S of both wings (paper Table 1: 0.0121); 0: from span and aspect_ratio"),
    LF_P_DOUBLE("wing", "aspect_ratio", "1", 0, 0, 100, W_, aspect_ratio,
                "aspect ratio b^2/S; 0: from span and area; both given must agree within 0.1%"),
    LF_P_DOUBLE("wing", "taper_ratio", "1", 0.5, 0, 10, W_, taper_ratio,
                "tapered planform: tip chord / root chord"),
    LF_P_DLIST("wing", "chord_table_m", "m", 0, 100, W_, chord_table_m, nchords, LF_WING_MAX_CHORDS,
               "planform = table: chords at equally spaced stations from root to tip (>= 2); "
               "planform = strips: the chord of each strip, root first (one per strip)"),
    LF_P_DOUBLE("wing", "axis_chord_frac", "1", 0, 0, 1, W_, axis_chord_frac,
                "chordwise position of the straight flapping-axis line, fraction of the local "
                "chord aft of the leading edge (0: straight leading edge)"),
    LF_P_INT("wing", "strips", 12, 1, LF_WING_MAX_STRIPS, W_, strips,
             "strips per wing N (the paper: 12)"),
    LF_P_ENUM("wing", "flap", 0, k_flaps, W_, flap,
              "flapping law: sine (beta0 + amplitude cos 2 pi f t) or table (flap_table_rad over "
              "one period)"),
    LF_P_DOUBLE("wing", "amplitude_rad", "rad", 20 * DEG, 0, LFI_AERO_PI / 2, W_, amplitude_rad,
                "flapping amplitude Gamma (20 deg as in DeLaurier's sample case)"),
    LF_P_DOUBLE_F("wing", "frequency_hz", "Hz", 15, 0, 1000, W_, frequency_hz, LF_PF_MIN_EXCL,
                  "flapping frequency f (the paper's MST case: 15 Hz)"),
    LF_P_DOUBLE("wing", "mean_dihedral_rad", "rad", 0, -LFI_AERO_PI / 2, LFI_AERO_PI / 2, W_,
                mean_dihedral_rad, "mean flapping angle beta0 (sine law)"),
    LF_P_DLIST("wing", "flap_table_rad", "rad", -LFI_AERO_PI / 2, LFI_AERO_PI / 2, W_,
               flap_table_rad, nflap, LF_WING_MAX_FLAP,
               "flap = table: beta at t = j/(n f), j = 0..n-1 (e.g. from the linkage), "
               "trigonometric interpolation"),
    LF_P_DOUBLE("wing", "theta_a_rad", "rad", 4.5 * DEG, -LFI_AERO_PI, LFI_AERO_PI, W_, theta_a_rad,
                "flapping-axis pitch: to U in `aero`, to body x in flight (+ body AoA)"),
    LF_P_DOUBLE("wing", "mean_pitch_rad", "rad", 0, -LFI_AERO_PI / 2, LFI_AERO_PI / 2, W_,
                mean_pitch_rad, "mean chord pitch relative to the flapping axis theta_bar_w"),
    LF_P_DOUBLE("wing", "twist_rad_per_m", "rad/m", 0, -100, 100, W_, twist_rad_per_m,
                "linear dynamic twist tau_w: theta_w = -tau_w y sin(2 pi f t) (0: rigid wing, as "
                "in the paper)"),
};
#undef W_

/* ---- [mst] ---- */
static const char *const k_dynstall[] = {"off", "on", "beddoes_leishman", NULL};

#define M_ lf_mst_def
static const lf_param k_mst_rows[] = {
    LF_P_ENUM("mst", "dynamic_stall", 1, k_dynstall, M_, dynamic_stall,
              "on: the extension (exact flow angles, separation state, finite-AR post-stall, "
              "valid at U = 0); off: exactly DeLaurier's MST (small angles, static switch); "
              "beddoes_leishman: the extension's flow with a Beddoes-Leishman state-space "
              "dynamic-stall model per strip (5 states, docs/aero.md)"),
    LF_P_DOUBLE("mst", "eta_s", "1", 0.98, 0, 1, M_, eta_s,
                "leading-edge suction efficiency (0.98: code default of public MST codes, no "
                "first-hand source)"),
    LF_P_DOUBLE("mst", "alpha0_rad", "rad", 0.5 * DEG, -0.5, 0.5, M_, alpha0_rad,
                "section zero-lift angle alpha0 (0.5 deg: public MST codes; 0 for symmetric "
                "sections)"),
    LF_P_DOUBLE("mst", "stall_max_rad", "rad", 13 * DEG, 0, LFI_AERO_PI, M_, stall_max_rad,
                "upper stall limit of alpha_LE (13 deg: Liebeck LPT 110A in public codes)"),
    LF_P_DOUBLE("mst", "stall_min_rad", "rad", -13 * DEG, -LFI_AERO_PI, 0, M_, stall_min_rad,
                "lower stall limit of alpha_LE (-13 deg: symmetric guess, spec pitfall P9)"),
    LF_P_DOUBLE_F("mst", "cd_cf", "1", 1.98, 0, 5, M_, cd_cf, LF_PF_MIN_EXCL,
                  "cross-flow drag coefficient of separated flow (1.98: 2-D flat plate, "
                  "Hoerner)"),
    LF_P_DOUBLE("mst", "cmac", "1", 0.025, -1, 1, M_, cmac,
                "moment coefficient about the a.c., nose-up + (0.025: public codes; sign "
                "unverified, pitfall P11)"),
    LF_P_DOUBLE_F("mst", "jones_c1_num", "1", 0.5, 0, 10, M_, jones_c1_num, LF_PF_MIN_EXCL,
                  "C1 = num AR / (den + AR) (Scherer fit of Jones' function)"),
    LF_P_DOUBLE_F("mst", "jones_c1_den", "1", 2.32, 0, 100, M_, jones_c1_den, LF_PF_MIN_EXCL,
                  "C1 = num AR / (den + AR)"),
    LF_P_DOUBLE_F("mst", "jones_c2_const", "1", 0.181, 0, 10, M_, jones_c2_const, LF_PF_MIN_EXCL,
                  "C2 = const + coef / AR"),
    LF_P_DOUBLE("mst", "jones_c2_coef", "1", 0.772, 0, 100, M_, jones_c2_coef,
                "C2 = const + coef / AR"),
    LF_P_DOUBLE("mst", "cdf_coef", "1", 0.89, 0, 10, M_, cdf_coef,
                "friction Cdf = coef / (log10 Re)^exp (Hoerner turbulent plate; 0: no friction)"),
    LF_P_DOUBLE_F("mst", "cdf_exp", "1", 2.58, 0, 10, M_, cdf_exp, LF_PF_MIN_EXCL,
                  "exponent of the friction law"),
    LF_P_DOUBLE("mst", "re_min", "1", 1000, 10, 1e9, M_, re_min,
                "Reynolds-number floor of the friction law (the law has a pole at Re = 1)"),
    LF_P_DOUBLE("mst", "sep_apparent_factor", "1", 0.5, 0, 1, M_, sep_apparent_factor,
                "fraction of the apparent-mass force kept in separated flow (DeLaurier: 0.5)"),
    LF_P_DOUBLE("mst", "tau1", "1", 3.75, 0, 100, M_, tau1,
                "separation-state time constant in chords travelled c/V (An et al. 2021, "
                "NACA 0009, Re 4.9e4); 0: no state"),
    LF_P_DOUBLE("mst", "tau2", "1", 4.375, 0, 100, M_, tau2,
                "separation rate lag in c/V: X0(alpha_LE - tau2 c/V dalpha/dt) (An et al. 2021)"),
    LF_P_DOUBLE("mst", "stall_width_rad", "rad", 2 * DEG, 0, 1, M_, stall_width_rad,
                "width of the smooth static separation curve beyond each stall limit (0: step)"),
    LF_P_BOOL("mst", "finite_ar_cd90", 1, M_, finite_ar_cd90,
              "extension: post-stall normal force CD90(AR) sin a / (a_ + b_ abs(sin a)) instead of "
              "the 2-D cd_cf"),
    LF_P_DOUBLE("mst", "cd90_ar_drop", "1", 0.81, 0, 5, M_, cd90_ar_drop,
                "CD90 = cd_cf - drop (1 - exp(-scale/AR)) (Montgomerie, via Lindenburg)"),
    LF_P_DOUBLE_F("mst", "cd90_ar_scale", "1", 20, 0, 1000, M_, cd90_ar_scale, LF_PF_MIN_EXCL,
                  "scale of the CD90(AR) fit"),
    LF_P_DOUBLE_F("mst", "deep_stall_a", "1", 0.56, 0, 10, M_, deep_stall_a, LF_PF_MIN_EXCL,
                  "deep-stall saturation CN = CD90 sin a / (a_ + b_ abs(sin a)) (Lindenburg)"),
    LF_P_DOUBLE("mst", "deep_stall_b", "1", 0.44, 0, 10, M_, deep_stall_b,
                "deep-stall saturation coefficient b_"),
    /* Beddoes-Leishman (dynamic_stall = beddoes_leishman); sources in docs/aero.md */
    LF_P_DOUBLE_F("mst", "bl_tp", "semichords", 1.7, 0, 100, M_, bl_tp, LF_PF_MIN_EXCL,
                  "BL lag T_p of the leading-edge pressure (1.7: OpenFAST UnsteadyAero default)"),
    LF_P_DOUBLE_F("mst", "bl_tf", "semichords", 3.0, 0, 100, M_, bl_tf, LF_PF_MIN_EXCL,
                  "BL lag T_f of the separation point f (3.0: OpenFAST UnsteadyAero default)"),
    LF_P_DOUBLE_F("mst", "bl_tv", "semichords", 6.0, 0, 100, M_, bl_tv, LF_PF_MIN_EXCL,
                  "BL decay T_v of the vortex lift (6.0: OpenFAST UnsteadyAero default)"),
    LF_P_DOUBLE_F("mst", "bl_tvl", "semichords", 11.0, 0, 100, M_, bl_tvl, LF_PF_MIN_EXCL,
                  "BL vortex travel time T_VL over the chord (11.0: OpenFAST default, range "
                  "6-13)"),
    LF_P_DOUBLE_F("mst", "bl_cn1", "1", 0.87, 0, 10, M_, bl_cn1, LF_PF_MIN_EXCL,
                  "BL vortex onset C_n1: lagged normal force x3 > cn1 (0.87 = 2 pi sin 8 deg, "
                  "the attached C_n at the default alpha1; no flat-plate value published)"),
    LF_P_DOUBLE_F("mst", "bl_cn2", "1", 0.87, 0, 10, M_, bl_cn2, LF_PF_MIN_EXCL,
                  "BL negative-stall onset: x3 < -cn2 (a magnitude; symmetric section: cn1)"),
    LF_P_DOUBLE_F("mst", "bl_alpha1_rad", "rad", 8 * DEG, 0, LFI_AERO_PI / 2, M_, bl_alpha1_rad,
                  LF_PF_MIN_EXCL,
                  "BL break angle alpha1 of f_st (f_st = 0.7 there; 8 deg: thin-plate suggestion "
                  "of the spec, not verified; NACA 0012 at M 0.035: 15 deg)"),
    LF_P_DOUBLE_F("mst", "bl_s1_rad", "rad", 2 * DEG, 0, 1, M_, bl_s1_rad, LF_PF_MIN_EXCL,
                  "BL width S1 of f_st's fall below alpha1 (2 deg: spec suggestion; NACA 0012 "
                  "3-3.5 deg)"),
    LF_P_DOUBLE_F("mst", "bl_s2_rad", "rad", 3 * DEG, 0, 1, M_, bl_s2_rad, LF_PF_MIN_EXCL,
                  "BL width S2 of f_st's fall above alpha1 (3 deg: spec suggestion; NACA 0012 "
                  "0.7-2.3 deg)"),
    LF_P_DOUBLE("mst", "bl_xcp", "1", 0.2, 0, 1, M_, bl_xcp,
                "BL centre-of-pressure travel of the vortex lift, chords (0.2: OpenFAST)"),
    LF_P_DOUBLE_F("mst", "bl_onset_width", "1", 0.02, 0, 1, M_, bl_onset_width, LF_PF_MIN_EXCL,
                  "BL width in C_n of the smoothed (logistic) vortex switch (0.02: spec P-B11)"),
};
#undef M_

/* ---- stand-alone case ---- */
#define C_ lf_aero_case_def
static const lf_param k_case_rows[] = {
    LF_P_DOUBLE("flight", "speed_m_s", "m/s", 10, 0, 200, C_, speed_m_s,
                "flight speed U of `leapflap aero` and `leapflap size` (the paper: 10 m/s)"),
    LF_P_INT("sim", "cycles", 4, 1, 10000, C_, cycles,
             "flapping cycles of `leapflap aero`; means are over the last one"),
    LF_P_INT("sim", "steps_per_cycle", 200, 8, 100000, C_, steps_per_cycle,
             "output samples per flapping cycle of `leapflap aero`"),
};
#undef C_

/* ---- [size] ---- */
#define S_ lf_size_def
static const lf_param k_size_rows[] = {
    LF_P_DOUBLE_F("size", "lift_coefficient", "1", 0.873, 0, 10, S_, lift_coefficient,
                  LF_PF_MIN_EXCL,
                  "cruise lift coefficient C_L of L = 1/2 C_L rho V^2 S (the "
                  "paper: 0.873)"),
    LF_P_DOUBLE("size", "weight_N", "N", 0, 0, 1e6, S_, weight_N,
                "0: compute the weight carried at [flight] speed_m_s; > 0: the speed needed"),
};
#undef S_

#define NROWS(a) (sizeof(a) / sizeof((a)[0]))
const lf_param_table lf_air_table = {"air", k_air_rows, NROWS(k_air_rows)};
const lf_param_table lf_wing_table = {"wing", k_wing_rows, NROWS(k_wing_rows)};
const lf_param_table lf_mst_table = {"mst", k_mst_rows, NROWS(k_mst_rows)};
const lf_param_table lf_aero_case_table = {"aero", k_case_rows, NROWS(k_case_rows)};
const lf_param_table lf_size_table = {"size", k_size_rows, NROWS(k_size_rows)};

void lf_air_default(lf_air_def *a)
{
    lf_param_defaults(&lf_air_table, a);
}

void lf_wing_default(lf_wing_def *w)
{
    lf_param_defaults(&lf_wing_table, w);
}

void lf_mst_default(lf_mst_def *m)
{
    lf_param_defaults(&lf_mst_table, m);
}

void lf_aero_case_default(lf_aero_case_def *c)
{
    lf_param_defaults(&lf_aero_case_table, c);
}

void lf_size_default(lf_size_def *s)
{
    lf_param_defaults(&lf_size_table, s);
}

const char *lf_strip_comp_name(int comp)
{
    static const char *const names[LF_STRIP_NCOMP] = {"dNc_N", "dNa_N", "dTs_N", "dDc_N",
                                                      "dDf_N", "dN_N",  "dL_N",  "dT_N"};
    return comp >= 0 && comp < LF_STRIP_NCOMP ? names[comp] : "?";
}

/* SPDX-License-Identifier: MIT */
/**
 * @file linkage.h
 * @brief The leg four-bar: classification (Grashof, Barker), closed-form
 *        position on both assembly branches, velocity, acceleration,
 *        kinematic coefficients, transmission angle, toggles and range,
 *        branch-keeping tracker, kinematic inversion, link masses from hollow
 *        tubes, and precision-point synthesis (Freudenstein function
 *        generation, three-position motion generation).
 *
 * Conventions (Norton, Design of Machinery, ch.4; spec/linkage.md §0):
 * - link 1 ground, length d, from the fixed pivot O2 (origin) to the fixed
 *   pivot O4 on the +x axis; link 2 crank (input) a, O2->A; link 3 coupler b,
 *   A->B; link 4 rocker (output) c, O4->B. Loop:
 *   a e^{i th2} + b e^{i th3} - c e^{i th4} - d = 0.
 * - All angles in radians, counter-clockwise from the ground line O2->O4.
 * - Lengths are called `_m`; every function is scale-free, so any length unit
 *   used consistently works (the CLI passes millimetres through unchanged).
 * - Branch: LF_BRANCH_OPEN is Norton's "open" solution (minus sign in his
 *   quadratic), geometrically sin(th4 - th3) > 0: B lies to the left of the
 *   directed line A->O4. LF_BRANCH_CROSSED is the mirror solution. The label
 *   can only change where coupler and rocker are collinear (a toggle).
 * - Arrays indexed by link use the Norton link numbers LF_GROUND (1) ..
 *   LF_ROCKER (4); element 0 is unused and set to 0.
 *
 * Nothing here prints or keeps global state. Only lf_fgen_synth allocates:
 * working storage for its pairs, freed before it returns (LF_ENOMEM if that
 * fails); everything else works in the caller's structs.
 *
 * Ownership and thread safety: nothing returned needs freeing; every function
 * is thread-safe on distinct output arguments (inputs are read only).
 */
#ifndef LEAPFLAP_LINKAGE_H
#define LEAPFLAP_LINKAGE_H

#include "leapflap/common.h"
#include "leapflap/config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/* Geometry                                                                   */
/* ------------------------------------------------------------------------ */

/** Link numbers (Norton). */
enum { LF_GROUND = 1, LF_CRANK = 2, LF_COUPLER = 3, LF_ROCKER = 4 };

/** Assembly branch. */
typedef enum lf_branch { LF_BRANCH_OPEN = 0, LF_BRANCH_CROSSED = 1 } lf_branch;

/** Allowed link lengths (any one unit) and the largest ratio longest/shortest, checked by
 *  lf_fourbar_check and for the ground of function generation; a front end names its options
 *  against the same bounds. Inside the range the analysis is scale-free (lengths of extreme
 *  magnitude are normalised by a power of two); the bounds keep derived lengths, squares and
 *  sums finite, and a larger ratio is a degenerate chain whose short link is below the
 *  closure tolerances. */
#define LF_LENGTH_MIN 1e-100
#define LF_LENGTH_MAX 1e100
#define LF_LENGTH_RATIO_MAX 1e12

/** A four-bar by its link lengths (any consistent unit; > 0). */
typedef struct lf_fourbar {
    double ground_m;  /**< d, O2->O4 */
    double crank_m;   /**< a, O2->A (input) */
    double coupler_m; /**< b, A->B */
    double rocker_m;  /**< c, O4->B (output) */
} lf_fourbar;

/** Length of link @p link (LF_GROUND..LF_ROCKER); 0 for another number. */
LF_API double lf_fourbar_length(const lf_fourbar *fb, int link);

/** Check that all four lengths are finite, within [1e-100, 1e100] and that the longest is at
 *  most 1e12 times the shortest (LF_EINVAL otherwise, the message naming the link). */
LF_API lf_status lf_fourbar_check(const lf_fourbar *fb, lf_error *err);

/** Constants of Freudenstein's equation (Norton form), spec §1.1:
 *  K1 cos th4 - K2 cos th2 + K3 = cos(th2 - th4),
 *  K1 = d/a, K2 = d/c, K3 = (a^2 - b^2 + c^2 + d^2)/(2ac),
 *  companion K4 = d/b, K5 = (c^2 - d^2 - a^2 - b^2)/(2ab). */
typedef struct lf_freudenstein_k {
    double K1, K2, K3, K4, K5;
} lf_freudenstein_k;

/** Freudenstein constants of @p fb (lengths must be valid). */
LF_API void lf_fourbar_k(const lf_fourbar *fb, lf_freudenstein_k *k);

/* ------------------------------------------------------------------------ */
/* Classification                                                             */
/* ------------------------------------------------------------------------ */

/** Default relative tolerance of the change-point test: s + l = p + q is taken
 *  as an equality when |s + l - (p + q)| <= rtol * l (l the longest link). */
#define LF_GRASHOF_RTOL_DEFAULT 1e-9

/** Grashof condition and Barker type (spec §3). */
typedef struct lf_fourbar_class {
    double grashof_margin_m; /**< s + l - (p + q): < 0 Grashof, > 0 non-Grashof */
    int grashof;             /**< 1 for Barker class I and III (s + l <= p + q), else 0 */
    int barker_class;        /**< 1 (I, Grashof), 2 (II, non-Grashof), 3 (III, change point) */
    int barker_type;         /**< 1..14 (table in spec §3) */
    char barker_code[8];     /**< "GCCC", "GCRR", ..., "RRR3", "SCRR", "S2X", "S3X" */
    const char *name;        /**< e.g. "Grashof crank-rocker" (static text) */
    int shortest;            /**< link number of s (first of equals) */
    int longest;             /**< link number of l (first of equals) */
    int rotates[5];          /**< [i] = 1 if link i makes full turns relative to the
                                  ground; for S2X/S3X the coupler's value is branch
                                  dependent and reported 0 */
} lf_fourbar_class;

/** Classify @p fb; @p rtol as in ::LF_GRASHOF_RTOL_DEFAULT (0 allowed: exact). */
LF_API lf_status lf_fourbar_classify(const lf_fourbar *fb, double rtol, lf_fourbar_class *cls,
                                     lf_error *err);

/* ------------------------------------------------------------------------ */
/* Position, velocity, acceleration                                           */
/* ------------------------------------------------------------------------ */

/** Kinematic state of the four-bar at one input angle, in the ground frame. */
typedef struct lf_fourbar_kin {
    lf_branch branch;
    double theta_rad[5];    /**< link angles; [LF_GROUND] = 0, [LF_CRANK] = th2 (as given) */
    double omega_rad_s[5];  /**< angular velocities (0 from lf_fourbar_position) */
    double alpha_rad_s2[5]; /**< angular accelerations (0 from lf_fourbar_position) */
    double h[5];            /**< first-order coefficients d th_i / d th2 (1); h[2] = 1 */
    double dh_per_rad[5];   /**< second-order coefficients d^2 th_i / d th2^2 (1/rad) */
    double ax_m, ay_m;      /**< joint A (O2 = (0, 0)) */
    double bx_m, by_m;      /**< joint B (O4 = (d, 0)) */
    double mu_rad;          /**< transmission angle (coupler vs rocker) folded into [0, pi/2] */
    double toggle_margin;   /**< sin(th4 - th3) on the open branch, -sin on the crossed:
                                 >= 0, 0 at a toggle (coupler and rocker collinear) */
} lf_fourbar_kin;

/**
 * Closed-form position at input angle @p theta2_rad on branch @p br (circle
 * intersection, robust at toggles: a discriminant that is negative by
 * rounding only is taken as zero). Fills angles, joints, mu, toggle_margin
 * and h, dh_per_rad when they are finite (zeros otherwise); omega and alpha
 * are set to 0. Returns LF_EASSEMBLY, naming the input angle and the
 * distance A-O4 against its allowed range, when the chain cannot close.
 */
LF_API lf_status lf_fourbar_position(const lf_fourbar *fb, lf_branch br, double theta2_rad,
                                     lf_fourbar_kin *kin, lf_error *err);

/**
 * Position, velocity and acceleration for input angle, rate and angular
 * acceleration (spec §4.2-4.3), with the kinematic coefficients
 * h_i = w_i / w2 and h_i' = d h_i / d th2 (alpha with w2 = 1, alpha2 = 0).
 * LF_ESINGULAR at a toggle (|sin(th3 - th4)| below 1e-12), where the rates
 * are unbounded.
 */
LF_API lf_status lf_fourbar_kinematics(const lf_fourbar *fb, lf_branch br, double theta2_rad,
                                       double omega2_rad_s, double alpha2_rad_s2,
                                       lf_fourbar_kin *kin, lf_error *err);

/** Position, velocity, acceleration and kinematic coefficients of one point. */
typedef struct lf_point_kin {
    double x_m, y_m;         /**< position */
    double vx_m_s, vy_m_s;   /**< velocity */
    double ax_m_s2, ay_m_s2; /**< acceleration */
    double kx_m, ky_m;       /**< d r / d th2 (m/rad) */
    double dkx_m, dky_m;     /**< d^2 r / d th2^2 (m/rad^2) */
} lf_point_kin;

/**
 * A point fixed to link @p link, at polar coordinates (@p p_m, @p delta_rad)
 * from the link's base joint, measured from the link's direction: ground from
 * O2 along O2->O4, crank from O2 along O2->A, coupler from A along A->B
 * (Norton's coupler point p, delta3), rocker from O4 along O4->B. @p kin must
 * come from lf_fourbar_kinematics (velocities used) or lf_fourbar_position
 * (then velocity/acceleration are 0 but k, dk are still valid if finite).
 */
LF_API lf_status lf_fourbar_link_point(const lf_fourbar *fb, const lf_fourbar_kin *kin, int link,
                                       double p_m, double delta_rad, lf_point_kin *pt,
                                       lf_error *err);

/* ------------------------------------------------------------------------ */
/* Range, toggles, limits                                                     */
/* ------------------------------------------------------------------------ */

/** Assemblable range of the input and the special positions. */
typedef struct lf_fourbar_range {
    int full_rotation; /**< 1 if the input turns fully (then nintervals = 1, [-pi, pi]) */
    int nintervals;    /**< 0 (never assembles), 1 or 2 */
    double lo_rad[2];  /**< interval starts, ascending; an interval through 0 starts < 0 */
    double hi_rad[2];  /**< interval ends (lo < hi, within (-pi, 2 pi)) */
    int ntoggles;      /**< input toggles (coupler and rocker collinear): interval ends */
    double toggle_rad[4];
    int nlimits;                /**< output limit positions (crank and coupler collinear) */
    double limit_theta2_rad[4]; /**< input angle at each limit */
    double limit_theta4_rad[4]; /**< output angle there */
    lf_branch limit_branch[4];  /**< branch on which that limit is met */
    int limit_extended[4];      /**< 1 crank and coupler extended (O2B = a + b), 0 folded */
} lf_fourbar_range;

/** Input range, toggle angles (spec §3.1 formula) and rocker limit positions (§4.5). */
LF_API lf_status lf_fourbar_range_of(const lf_fourbar *fb, lf_fourbar_range *r, lf_error *err);

/** 1 if @p theta2_rad (any turn) lies in the assemblable range (with a 1e-12 slack). */
LF_API int lf_fourbar_assemblable(const lf_fourbar *fb, double theta2_rad);

/* ------------------------------------------------------------------------ */
/* Continuity tracking                                                        */
/* ------------------------------------------------------------------------ */

/** Events reported by lf_fourbar_track (bit flags). */
enum {
    LF_TRACK_TOGGLE = 1u << 0,  /**< the step reached or passed a toggle of the input (both
                                     branches met); the tracker kept its branch label */
    LF_TRACK_REVERSED = 1u << 1 /**< the input changed direction */
};

/** State of a branch-keeping tracker along a motion of the input. */
typedef struct lf_fourbar_tracker {
    lf_fourbar fb;
    lf_branch branch;     /**< kept unless the caller changes it */
    double theta2_rad;    /**< last input angle (continuous, not wrapped) */
    double last_step_rad; /**< last input increment */
    double toggle_tol;    /**< toggle_margin below which a pose counts as at a toggle */
    int ntoggles_passed;  /**< toggles reached so far */
    lf_fourbar_kin kin;   /**< last pose */
} lf_fourbar_tracker;

/** Start tracking at @p theta2_rad on @p br (LF_EASSEMBLY if it does not assemble). */
LF_API lf_status lf_fourbar_track_init(lf_fourbar_tracker *t, const lf_fourbar *fb, lf_branch br,
                                       double theta2_rad, lf_error *err);

/**
 * Move the input to @p theta2_rad, keeping the branch label (never a silent
 * switch). @p events receives LF_TRACK_* flags: TOGGLE when the new pose is at
 * a toggle or the step passed one (input reversing at an interval end).
 * Returns LF_EASSEMBLY if the new angle cannot be assembled or the step jumps
 * over a region where the chain cannot close (both named in the message).
 * On error the tracker is unchanged.
 */
LF_API lf_status lf_fourbar_track(lf_fourbar_tracker *t, double theta2_rad, lf_fourbar_kin *kin,
                                  unsigned *events, lf_error *err);

/* ------------------------------------------------------------------------ */
/* Kinematic inversion: any link fixed, any adjacent link as input            */
/* ------------------------------------------------------------------------ */

/**
 * The same chain analysed with link @p fixed held still and its neighbour
 * @p input driven. The inverted chain `chain` is an ordinary lf_fourbar in
 * its own frame: origin at the joint between fixed and input links, +x
 * towards the fixed link's other joint. Analyse it with the functions above,
 * then map back with lf_fourbar_inv_link / lf_fourbar_inv_point, which speak
 * in the ORIGINAL link numbers and directions (link 1 O2->O4, 2 O2->A,
 * 3 A->B, 4 O4->B) and give the angles and points in the inverted frame
 * (rotate by the fixed link's world angle to place it in the world).
 * Identity: fixed = LF_GROUND, input = LF_CRANK.
 */
typedef struct lf_fourbar_inv {
    int fixed;        /**< original link held fixed */
    int input;        /**< original link driven (adjacent to fixed) */
    lf_fourbar chain; /**< inverted chain: ground = fixed, crank = input, ... */
    int role[5];      /**< role[k]: chain link (LF_GROUND..LF_ROCKER) played by original k */
    int flip[5];      /**< flip[k] = 1: original k's direction is the role's + pi */
} lf_fourbar_inv;

/** Build the inversion (LF_EINVAL if the links are not adjacent or out of 1..4). */
LF_API lf_status lf_fourbar_invert(const lf_fourbar *fb, int fixed, int input, lf_fourbar_inv *inv,
                                   lf_error *err);

/** Angle of original link @p link in the inverted frame, its h and h' with
 *  respect to the chain's input angle (kin = a kinematic state of inv->chain). */
LF_API lf_status lf_fourbar_inv_link(const lf_fourbar_inv *inv, const lf_fourbar_kin *kin, int link,
                                     double *theta_rad, double *h, double *dh_per_rad,
                                     lf_error *err);

/** A point on ORIGINAL link @p link, polar (p, delta) from that link's base joint
 *  and direction (see lf_fourbar_link_point), in the inverted frame. */
LF_API lf_status lf_fourbar_inv_point(const lf_fourbar_inv *inv, const lf_fourbar_kin *kin,
                                      int link, double p_m, double delta_rad, lf_point_kin *pt,
                                      lf_error *err);

/**
 * Given a configuration of the ORIGINAL chain (@p orig from lf_fourbar_position
 * of the original lengths), return the inverted chain's input angle and
 * branch that describe the same shape, so a motion synthesized with link 1
 * fixed can be continued with another link fixed.
 */
LF_API lf_status lf_fourbar_inv_from_original(const lf_fourbar_inv *inv, const lf_fourbar_kin *orig,
                                              double *theta_in_rad, lf_branch *br, lf_error *err);

/** Coupler curve: @p n points of the coupler point (p, delta3) with the input
 *  stepped uniformly over [th_from, th_to] on one branch, tracked; points
 *  where the chain cannot close are skipped. Returns the count written. */
LF_API int lf_fourbar_coupler_curve(const lf_fourbar *fb, lf_branch br, double p_m,
                                    double delta3_rad, double theta_from_rad, double theta_to_rad,
                                    int n, double *x_m, double *y_m);

/* ------------------------------------------------------------------------ */
/* The leg: lengths, tubes, masses ([leg] section)                            */
/* ------------------------------------------------------------------------ */

/** The leg four-bar as configured: lengths, branch, hollow tubes, point masses.
 *  Arrays are indexed by link number LF_GROUND..LF_ROCKER. */
typedef struct lf_leg_def {
    double ground_m, crank_m, coupler_m, rocker_m; /**< link lengths, joint to joint */
    int branch;                                    /**< lf_branch: 0 open, 1 crossed */
    double od_m[5];                                /**< tube outer diameters */
    double id_m[5];                                /**< tube inner diameters (< od) */
    double density_kg_m3;                          /**< tube material density */
    double joint_mass_kg;    /**< point mass at each of the 4 joints, half to each link */
    double point_mass_kg[5]; /**< an extra point mass on each link */
    double point_frac[5];    /**< its position along the link from the base joint (0..1) */
    double grashof_rtol;     /**< change-point tolerance, see LF_GRASHOF_RTOL_DEFAULT */
} lf_leg_def;

/** The [leg] parameter table. */
LF_API extern const lf_param_table lf_leg_table;

/** Fill @p def with the table defaults (the paper's analytical linkage). */
LF_API void lf_leg_default(lf_leg_def *def);

/** Every field against its row of ::lf_leg_table (except the link lengths, which
 *  lf_fourbar_check takes in any unit) and inner < outer diameter. */
LF_API lf_status lf_leg_validate(const lf_leg_def *def, lf_error *err);

/** The four-bar of @p def. */
LF_API void lf_leg_fourbar(const lf_leg_def *def, lf_fourbar *fb);

/** Mass properties of one link (in the link's own frame: x along the link
 *  from its base joint, y to the left). */
typedef struct lf_link_mass {
    double mass_kg;
    double com_x_m, com_y_m; /**< centre of mass */
    double com_p_m;          /**< polar form of the CoM (for lf_fourbar_link_point) */
    double com_delta_rad;
    double inertia_kg_m2; /**< pitch (in-plane) moment of inertia about the CoM */
    double tube_kg;       /**< of which the tube */
} lf_link_mass;

/** Mass properties of the whole leg. */
typedef struct lf_leg_mass {
    lf_link_mass link[5]; /**< by link number; [0] zero */
    double total_kg;      /**< sum of the four links */
} lf_leg_mass;

/** Hollow tube + point masses per link: m = rho pi (OD^2 - ID^2)/4 L,
 *  I_G = m (L^2/12 + (OD^2 + ID^2)/16) for the tube, parallel axis for masses. */
LF_API lf_status lf_leg_masses(const lf_leg_def *def, lf_leg_mass *out, lf_error *err);

/* ------------------------------------------------------------------------ */
/* Synthesis: precision-point defects                                         */
/* ------------------------------------------------------------------------ */

/**
 * Defects of a synthesized linkage driven by its crank (spec §2.5), for the
 * precision positions in the given order:
 * - circuit: positions on different circuits, unreachable from each other
 *   without disassembly (full-rotation crank: different branch labels; crank
 *   with a limited range: positions in different assemblable intervals);
 * - branch: same circuit, but a toggle lies between them (limited range,
 *   different branch labels: the crank must reverse at a toggle);
 * - order: the crank cannot visit them in the given order moving one way
 *   (full rotation: not cyclically ordered; limited range: not monotone).
 */
typedef struct lf_defects {
    int circuit;
    int branch;
    int order;
    int direction; /**< +1 CCW or -1 CW crank motion that visits them in order; 0 if none */
} lf_defects;

/** Defects of the positions @p theta2_rad[0..n-1] (ground frame) with branch labels @p br;
 *  LF_EINVAL for n < 1, a non-finite angle or a label other than open/crossed. */
LF_API lf_status lf_fourbar_defects(const lf_fourbar *fb, const double *theta2_rad,
                                    const lf_branch *br, int n, lf_defects *def, lf_error *err);

/* ------------------------------------------------------------------------ */
/* Freudenstein function generation (spec §1)                                 */
/* ------------------------------------------------------------------------ */

/** How the given output angles are measured: Norton (O4->B from the ground
 *  line O2->O4) or Uicker/Shigley (r4 = B->O4, i.e. Norton + pi). The input
 *  angle is the same in both (O2->A from O2->O4). */
typedef enum lf_fgen_form { LF_FGEN_NORTON = 0, LF_FGEN_UICKER = 1 } lf_fgen_form;

/** Result of function generation. */
typedef struct lf_fgen {
    int npoints;
    int least_squares;      /**< 1 if more than three pairs were fitted */
    double K1, K2, K3;      /**< Norton constants (spec §1.1) */
    double K1U, K2U, K3U;   /**< the same linkage in Uicker form: K2, K1, -K3 */
    double crank_signed_m;  /**< a = d / K1, sign kept */
    double rocker_signed_m; /**< c = d / K2, sign kept */
    double coupler_sq_m2;   /**< b^2 = a^2 + c^2 + d^2 - 2 a c K3 with the signed a, c */
    lf_fourbar fb;          /**< |a|, b, |c|, d */
    int crank_flipped;      /**< a < 0: the physical crank points at th2 + pi */
    int rocker_flipped;     /**< c < 0: the physical rocker points at th4 + pi */
    int branch;             /**< branch holding the precision points (-1: none) */
    lf_defects defects;     /**< of the pairs in the given order */
    double residual_rms;    /**< rms residual of Freudenstein's equation (0 if exact) */
    double max_error_rad;   /**< max |generated - specified output| on `branch` */
} lf_fgen;

/**
 * Function generation for @p n >= 3 precision pairs (input @p theta2_rad[j],
 * output @p theta4_rad[j], measured per @p form) with ground length
 * @p ground_m: exact for three pairs, linear least squares (GSL SVD) for
 * more. Errors: LF_EINVAL (n < 3, non-finite), LF_ESINGULAR (two input or
 * two output angles coincide, or the system is rank deficient),
 * LF_EASSEMBLY (b^2 <= 0: no linkage), LF_ENOMEM (its working storage).
 * Signed links and the datum flip are reported, the assembly branch of the
 * pairs and the defects checked.
 */
LF_API lf_status lf_fgen_synth(const double *theta2_rad, const double *theta4_rad, int n,
                               double ground_m, lf_fgen_form form, lf_fgen *res, lf_error *err);

/** Lengths from Uicker-form constants: r2 = d/K2U, r4 = d/K1U,
 *  r3^2 = 2 r2 r4 K3U + d^2 + r2^2 + r4^2 (signs kept; LF_EASSEMBLY if r3^2 <= 0). */
LF_API lf_status lf_fgen_uicker_lengths(double K1U, double K2U, double K3U, double ground_m,
                                        double *r2_m, double *r3_m, double *r4_m, lf_error *err);

/** Chebyshev spacing of @p n >= 1 points on [xs, xf] (spec §1.3):
 *  x_j = (xs + xf)/2 - (xf - xs)/2 cos((2j - 1) pi / (2n)), j = 1..n. */
LF_API lf_status lf_chebyshev_points(double xs, double xf, int n, double *x, lf_error *err);

/* ------------------------------------------------------------------------ */
/* Three-position motion generation (spec §2)                                 */
/* ------------------------------------------------------------------------ */

/** A coupler pose in the fixed frame: point P and the angle of a line fixed
 *  to the coupler. */
typedef struct lf_pose {
    double x_m, y_m;
    double angle_rad;
} lf_pose;

/** Result of three-position motion generation (all points in the fixed frame). */
typedef struct lf_mgen {
    lf_fourbar fb;               /**< d = |O4 - O2|, a = |A - O2|, b = |B - A|, c = |B - O4| */
    double o2_m[2], o4_m[2];     /**< fixed pivots (centre points) */
    double a_m[3][2], b_m[3][2]; /**< moving pivots (circle points) at each pose */
    double ground_angle_rad;     /**< direction of O2->O4 in the fixed frame */
    double theta2_rad[3];        /**< crank angle at each pose, Norton (from O2->O4) */
    double theta3_rad[3];        /**< coupler angle, Norton */
    double theta4_rad[3];        /**< rocker angle, Norton */
    lf_branch branch[3];         /**< assembly branch at each pose */
    double coupler_p_m;          /**< coupler point P: distance from A */
    double coupler_delta_rad;    /**< and angle from A->B (Norton's p, delta3) */
    double pose_error_m;         /**< max distance between re-analysed and given P */
    double pose_error_rad;       /**< max coupler-angle error of the re-analysis */
    lf_defects defects;          /**< circuit, branch, order */
} lf_mgen;

/** Circumcentre of three points; LF_ESINGULAR when two coincide or they are collinear. */
LF_API lf_status lf_circumcenter(const double p[3][2], double c[2], lf_error *err);

/** The paper's graphical method done analytically (spec §2.2): moving
 *  pivots A1, B1 given at pose 1 (@p moving_m[0] = A1, [1] = B1); the fixed
 *  pivots are the circumcentres of their three images. */
LF_API lf_status lf_mgen_circle_points(const lf_pose poses[3], const double moving_m[2][2],
                                       lf_mgen *res, lf_error *err);

/** Inversion (spec §2.3): fixed pivots given (@p fixed_m[0] = O2, [1] = O4);
 *  the moving pivots are found in the coupler frame and reported at each pose. */
LF_API lf_status lf_mgen_inversion(const lf_pose poses[3], const double fixed_m[2][2], lf_mgen *res,
                                   lf_error *err);

/** Standard-form dyads (spec §2.1): crank rotations beta2, beta3 and rocker
 *  rotations gamma2, gamma3 (from pose 1) as @p free_rad[0..3]. */
LF_API lf_status lf_mgen_dyads(const lf_pose poses[3], const double free_rad[4], lf_mgen *res,
                               lf_error *err);

#ifdef __cplusplus
}
#endif
#endif

/* SPDX-License-Identifier: MIT */
/* The vehicle as a MuJoCo MJCF model: a planar root (slide x, slide z, hinge
 * pitch) carrying the foot, the crank and the rocker hinged on it, the
 * coupler hinged on the crank with the airframe welded to it, the loop
 * closed by an equality `connect` at joint B, the torsion spring as joint
 * stiffness with springref (linear law), joint damping, the mechanical stop
 * as a joint range, toe and heel spheres on a ground plane. Hinge axes are
 * (0, -1, 0) so that positive joint angles are counter-clockwise in the x-z
 * plane seen with x to the right and z up, the convention of leap.h. The
 * model starts in the crouch pose, every joint at 0. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "leap/leap_internal.h"

#define DEG (LFI_LEAP_PI / 180.0)

typedef struct wbuf {
    char *buf;
    size_t cap, len;
} wbuf;

static void put(wbuf *w, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(wbuf *w, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    size_t room = w->len < w->cap ? w->cap - w->len : 0;
    int n = vsnprintf(room ? w->buf + w->len : NULL, room, fmt, ap);
    va_end(ap);
    if (n > 0) {
        w->len += (size_t)n;
    }
}

/* <inertial> of a body: mass at (x, z) of the body frame, pitch inertia I. MuJoCo
 * needs a positive, triangle-satisfying diagonal; only the y entry acts in the plane. */
static void inertial(wbuf *w, const char *ind, double m, double x, double z, double Iyy)
{
    double mm = m > 1e-9 ? m : 1e-9, ii = Iyy > 1e-14 ? Iyy : 1e-14;
    put(w, "%s<inertial pos=\"%.9g 0 %.9g\" mass=\"%.9g\" diaginertia=\"%.9g %.9g %.9g\"/>\n", ind,
        x, z, mm, ii, ii, ii);
}

static void capsule(wbuf *w, const char *ind, const char *name, double L, double r,
                    const char *rgba)
{
    put(w,
        "%s<geom name=\"%s\" type=\"capsule\" fromto=\"0 0 0 %.9g 0 0\" size=\"%.6g\" "
        "contype=\"0\" conaffinity=\"0\" mass=\"0\" rgba=\"%s\"/>\n",
        ind, name, L, r, rgba);
}

/* End a hinge joint's element, with the spring if it sits in this joint. */
static void joint_end(wbuf *w, const lf_leap_chain *c, int joint, double k, double ref)
{
    if (c->spring_joint == joint) {
        put(w, " stiffness=\"%.9g\" springref=\"%.12g\" damping=\"%.9g\"", k, ref,
            c->damping_Nms_per_radian);
    }
    put(w, "/>\n");
}

long lf_leap_export_mjcf(const lf_leg_def *leg, const lf_body_def *body,
                         const lf_spring_def *spring, const lf_leap_def *leap, char *buf,
                         size_t cap, lf_error *err)
{
    lf_leap_chain c;
    lfi_leap_stroke st;
    if (lfi_leap_setup(leg, body, spring, leap, &c, &st, err) != LF_OK) {
        return -1;
    }
    lf_fourbar_kin k;
    if (lf_fourbar_position(&c.fb, c.branch, c.crouch_rad, &k, err) != LF_OK) {
        return -1;
    }
    wbuf w = {buf, cap, 0};
    if (cap > 0) {
        buf[0] = '\0';
    }
    const double a = c.fb.crank_m, b = c.fb.coupler_m, d = c.fb.ground_m, cr = c.fb.rocker_m;
    const double th2 = k.theta_rad[LF_CRANK], th3 = k.theta_rad[LF_COUPLER],
                 th4 = k.theta_rad[LF_ROCKER];
    const double r_toe = 5e-4; /* contact sphere radius; the vehicle is lifted by it */
    const int slide = c.slip == LF_SLIP_COULOMB;
    /* spheres this far above the ground while the pins hold; on it when the foot may slide */
    const double gap = slide ? 0.0 : 2e-5;
    const double mu = c.friction > 0.0 ? c.friction : 1e-6;
    const double r_tube = 0.5 * leg->od_m[LF_CRANK];
    /* spring: linear law about the rest angle; joint angles measured from the crouch */
    double k_lin = c.spring_k_Nm_per_radian;
    double w0 = c.spring_dir * (c.spring_rest_rad - c.spring_phi0_rad);
    if (c.ntable > 0) {
        double V;
        lf_leap_spring_law(&c, w0, NULL, &V);
        k_lin = w0 != 0.0 ? 2.0 * V / (w0 * w0) : 0.0;
    }
    double springref = c.spring_rest_rad - c.spring_phi0_rad;
    static const char *const jname[] = {"O2", "A", "B", "O4"};
    const char *sj = jname[c.spring_joint];
    double lo = fmin(0.0, c.stop_rad - c.crouch_rad), hi = fmax(0.0, c.stop_rad - c.crouch_rad);

    put(&w, "<!-- leapflap %s: the leap stage's vehicle as MJCF (docs/leap.md).\n", lf_version());
    put(&w,
        "     Four-bar %.6g / %.6g / %.6g / %.6g m (ground / crank / coupler / rocker), %s "
        "branch,\n",
        d, a, b, cr, c.branch == LF_BRANCH_OPEN ? "open" : "crossed");
    put(&w,
        "     %d leg(s) lumped in the plane; spring at %s, k = %.6g N*m/rad%s, twist %.6g rad at "
        "the crouch;\n",
        leap->legs, sj, k_lin,
        c.ntable > 0 ? " (linear fit of the torque table: same energy at the crouch)" : "", w0);
    put(&w,
        "     crouch crank angle %.4f deg, mechanical stop %.4f deg (joint O2 range). Foot "
        "inclined %.4f deg.\n",
        c.crouch_rad / DEG, c.stop_rad / DEG, c.foot_angle_rad / DEG);
    put(&w,
        "     Planar: hinge axes (0 -1 0), counter-clockwise positive seen from -y. The vehicle "
        "stands\n     %.3g mm higher than in leapflap (contact sphere radius + clearance). "
        "-->\n",
        1e3 * (r_toe + gap));
    put(&w, "<mujoco model=\"leapflap_leap\">\n");
    put(&w, "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n");
    put(&w,
        "  <option timestep=\"2e-06\" gravity=\"0 0 %.9g\" integrator=\"RK4\" cone=\"elliptic\" "
        "impratio=\"1\"/>\n",
        -c.g_m_s2);
    put(&w, "  <size nconmax=\"20\" njmax=\"60\"/>\n");
    put(&w, "  <default>\n");
    put(&w, "    <geom solref=\"4e-05 1\" solimp=\"0.9999 0.9999 0.001\"/>\n");
    put(&w, "    <equality solref=\"4e-05 1\" solimp=\"0.9999 0.9999 0.001\"/>\n");
    put(&w, "  </default>\n");
    put(&w, "  <worldbody>\n");
    put(&w,
        "    <geom name=\"ground\" type=\"plane\" size=\"50 50 0.1\" friction=\"%.6g 0.005 "
        "0.0001\" contype=\"1\" conaffinity=\"1\"/>\n",
        mu);
    /* the foot: root of the vehicle, a world-aligned frame at O2 (so that root_x and
     * root_z are the world's horizontal and vertical); the foot line is inclined */
    double cb = cos(c.foot_angle_rad), sb = sin(c.foot_angle_rad);
    put(&w, "    <body name=\"foot\" pos=\"%.9g 0 %.9g\">\n", c.o2_x_m, c.o2_z_m + r_toe + gap);
    put(&w, "      <joint name=\"root_x\" type=\"slide\" axis=\"1 0 0\" pos=\"0 0 0\"/>\n");
    put(&w, "      <joint name=\"root_z\" type=\"slide\" axis=\"0 0 1\" pos=\"0 0 0\"/>\n");
    put(&w, "      <joint name=\"root_pitch\" type=\"hinge\" axis=\"0 -1 0\" pos=\"0 0 0\"/>\n");
    const lf_link_mass *m1 = &c.m[LF_GROUND];
    inertial(&w, "      ", m1->mass_kg, cb * m1->com_x_m - sb * m1->com_y_m,
             sb * m1->com_x_m + cb * m1->com_y_m, m1->inertia_kg_m2);
    put(&w,
        "      <geom name=\"foot_link\" type=\"capsule\" fromto=\"0 0 0 %.9g 0 %.9g\" "
        "size=\"%.6g\" contype=\"0\" conaffinity=\"0\" mass=\"0\" rgba=\"0.3 0.3 0.3 1\"/>\n",
        d * cb, d * sb, r_tube);
    /* toe and heel: world points (x, 0) relative to O2; the spheres clear the
     * ground by `gap` so that they do not fight the soft pins in the stance */
    double px[2] = {c.toe_x_m - c.o2_x_m, c.heel_x_m - c.o2_x_m}, pz = -c.o2_z_m;
    const char *pn[2] = {"toe", "heel"};
    for (int i = 0; i < 2; i++) {
        if (slide) {
            /* MuJoCo takes the larger of the two geoms' friction: the same mu on both */
            put(&w,
                "      <geom name=\"%s\" type=\"sphere\" pos=\"%.9g 0 %.9g\" size=\"%.6g\" "
                "contype=\"1\" conaffinity=\"1\" mass=\"0\" friction=\"%.6g 0.005 0.0001\" "
                "rgba=\"0.8 0.2 0.2 1\"/>\n",
                pn[i], px[i], pz, r_toe, mu);
        } else {
            put(&w,
                "      <geom name=\"%s\" type=\"sphere\" pos=\"%.9g 0 %.9g\" size=\"%.6g\" "
                "contype=\"1\" conaffinity=\"1\" mass=\"0\" rgba=\"0.8 0.2 0.2 1\"/>\n",
                pn[i], px[i], pz, r_toe);
        }
    }
    /* crank */
    const lf_link_mass *m2 = &c.m[LF_CRANK], *m3 = &c.m[LF_COUPLER], *m4 = &c.m[LF_ROCKER],
                       *mb = &c.m[LF_CHAIN_BODY];
    put(&w, "      <body name=\"crank\" pos=\"0 0 0\" axisangle=\"0 -1 0 %.12g\">\n",
        th2 + c.foot_angle_rad);
    put(&w,
        "        <joint name=\"O2\" type=\"hinge\" axis=\"0 -1 0\" pos=\"0 0 0\" limited=\"true\" "
        "range=\"%.12g %.12g\"",
        lo, hi);
    joint_end(&w, &c, LF_JOINT_O2, k_lin, springref);
    inertial(&w, "        ", m2->mass_kg, m2->com_x_m, m2->com_y_m, m2->inertia_kg_m2);
    capsule(&w, "        ", "crank_link", a, r_tube, "0.2 0.4 0.8 1");
    /* coupler on the crank, airframe welded to it */
    put(&w, "        <body name=\"coupler\" pos=\"%.9g 0 0\" axisangle=\"0 -1 0 %.12g\">\n", a,
        th3 - th2);
    put(&w, "          <joint name=\"A\" type=\"hinge\" axis=\"0 -1 0\" pos=\"0 0 0\"");
    joint_end(&w, &c, LF_JOINT_A, k_lin, springref);
    inertial(&w, "          ", m3->mass_kg, m3->com_x_m, m3->com_y_m, m3->inertia_kg_m2);
    capsule(&w, "          ", "coupler_link", b, r_tube, "0.2 0.7 0.3 1");
    put(&w, "          <site name=\"B_coupler\" pos=\"%.9g 0 0\" size=\"0.001\"/>\n", b);
    put(&w, "          <body name=\"airframe\" pos=\"%.9g 0 %.9g\" axisangle=\"0 -1 0 %.12g\">\n",
        mb->com_x_m, mb->com_y_m, c.body_pitch_offset_rad);
    inertial(&w, "            ", mb->mass_kg, 0.0, 0.0, mb->inertia_kg_m2);
    put(&w, "            <geom name=\"airframe\" type=\"ellipsoid\" size=\"0.04 0.01 0.012\" "
            "contype=\"0\" conaffinity=\"0\" mass=\"0\" rgba=\"0.9 0.8 0.3 0.6\"/>\n");
    put(&w, "          </body>\n");
    put(&w, "        </body>\n");
    put(&w, "      </body>\n");
    /* rocker on the foot at O4 */
    put(&w, "      <body name=\"rocker\" pos=\"%.9g 0 %.9g\" axisangle=\"0 -1 0 %.12g\">\n", d * cb,
        d * sb, th4 + c.foot_angle_rad);
    put(&w, "        <joint name=\"O4\" type=\"hinge\" axis=\"0 -1 0\" pos=\"0 0 0\"");
    joint_end(&w, &c, LF_JOINT_O4, k_lin, springref);
    inertial(&w, "        ", m4->mass_kg, m4->com_x_m, m4->com_y_m, m4->inertia_kg_m2);
    capsule(&w, "        ", "rocker_link", cr, r_tube, "0.8 0.4 0.2 1");
    put(&w, "      </body>\n");
    put(&w, "    </body>\n");
    put(&w, "  </worldbody>\n");
    put(&w, "  <equality>\n");
    if (slide) {
        put(&w,
            "    <!-- the foot may slide (slip = coulomb, mu = %.6g; MuJoCo's static and kinetic "
            "friction\n"
            "         are one coefficient): it stands on the toe and heel spheres, whose contacts "
            "carry\n"
            "         the normal force and the friction; lift-off is when the contacts' vertical "
            "force on\n"
            "         root_z (qfrc_constraint) reaches zero.%s -->\n",
            c.friction,
            c.foot_mode == LF_FOOT_TOE
                ? ""
                : " The flat foot is kept level by foot_level\n"
                  "         (leapflap's flat foot takes any couple); disable it at lift-off");
        if (c.foot_mode != LF_FOOT_TOE) {
            put(&w, "    <joint name=\"foot_level\" joint1=\"root_pitch\" polycoef=\"0 0 0 0 "
                    "0\"/>\n");
        }
    }
    if (!slide) {
        put(&w,
            "    <!-- the foot held on the ground as in leapflap's stance (%s): %s. MuJoCo does "
            "not "
            "release\n"
            "         it by itself: lift-off is when the vertical constraint force on root_z "
            "(qfrc_constraint)\n"
            "         reaches zero; then set eq_active of toe_hold%s to 0 and the toe and heel "
            "spheres take over. -->\n",
            c.foot_mode == LF_FOOT_TOE ? "toe mode" : "flat foot",
            c.foot_mode == LF_FOOT_TOE ? "a pin at the toe (claws gripping), the heel on its sphere"
                                       : "pins at the toe and the heel clamp it",
            c.foot_mode == LF_FOOT_TOE ? "" : " and heel_hold");
        for (int i = 0; i < (c.foot_mode == LF_FOOT_TOE ? 1 : 2); i++) {
            put(&w, "    <connect name=\"%s_hold\" body1=\"foot\" anchor=\"%.9g 0 %.9g\"/>\n",
                pn[i], px[i], pz);
        }
    }
    put(&w, "    <!-- loop closure at joint B: the coupler's end meets the rocker's end -->\n");
    put(&w, "    <connect name=\"B\" body1=\"coupler\" body2=\"rocker\" anchor=\"%.9g 0 0\"/>\n",
        b);
    put(&w, "  </equality>\n");
    if (c.spring_joint == LF_JOINT_B) {
        /* B is not a hinge of the tree: th4 - th3 changes from the crouch by
         * O4 - O2 - A, a fixed tendon with a spring on that combination. MuJoCo
         * takes a negative springlength as "the length at qpos0", so the tendon's
         * sign is chosen to make it positive (same potential). */
        double sg = springref < 0.0 ? -1.0 : 1.0;
        put(&w, "  <tendon>\n");
        put(&w,
            "    <fixed name=\"spring_B\" stiffness=\"%.9g\" springlength=\"%.12g\" "
            "damping=\"%.9g\">\n",
            k_lin, sg * springref, c.damping_Nms_per_radian);
        put(&w, "      <joint joint=\"O4\" coef=\"%g\"/>\n", sg);
        put(&w, "      <joint joint=\"O2\" coef=\"%g\"/>\n", -sg);
        put(&w, "      <joint joint=\"A\" coef=\"%g\"/>\n", -sg);
        put(&w, "    </fixed>\n");
        put(&w, "  </tendon>\n");
    }
    put(&w, "</mujoco>\n");
    return (long)w.len;
}

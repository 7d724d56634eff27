#!/usr/bin/env python3
"""Writes urdf/shadow_hand.urdf: our own Shadow Dexterous Hand (right hand, sr_common names).

Written from the published numbers in shared/reference/shadow-hand.md (no model file is copied).
Python 3 standard library only (Debian has no xacro outside ROS).

    python3 scripts/gen_shadow_hand_urdf.py [--out urdf/shadow_hand.urdf]

Hand frame (every link at zero joint angles): fingers point along +z, the palm faces -y (the
side the fingers flex towards: positive flexion about +x turns +z towards -y), the thumb and
first finger are on +x, the little finger on -x. Root link: rh_forearm (its origin is the
forearm's base). The scene placement (palm up, fingers along -y in the world) is the MJCF
generator's job (tgrl_envs/src/hand_model.cpp), not this file's.

Geometry is primitives only: boxes, cylinders and spheres. A finger segment is a capsule,
written as a cylinder plus one sphere at each end (URDF has no capsule); the MJCF generator
turns that triple back into one capsule. Inertias are computed from the same shapes (uniform
density, the link's mass). Visual and collision shapes are the same, so rviz shows what
MuJoCo collides with.
"""
import argparse
import math
import os

# ---------------------------------------------------------------- numbers (shadow-hand.md)
WRIST_Z = 0.21          # forearm origin -> WRJ2
PALM_Z = 0.034          # WRJ2 -> WRJ1 (palm origin)
PALM_HALF = (0.032, 0.011, 0.049)   # palm collision box half-sizes
PALM_CENTER = (0.011, 0.0, 0.049)   # box centre: spans x -0.021..0.043, z 0..0.098
KNUCKLES = {"ff": (0.033, 0.0, 0.095), "mf": (0.011, 0.0, 0.099), "rf": (-0.011, 0.0, 0.095)}
LFJ5_POS = (-0.033, 0.0, 0.0207)
LFJ5_AXIS = (0.573576, 0.0, 0.819152)
LF_KNUCKLE_ON_METACARPAL = 0.066
THUMB_BASE = (0.034, -0.009, 0.029)
THUMB_BASE_PITCH = math.pi / 4      # rotated 45 degrees about the palm's y axis
FINGER_LEN = (0.045, 0.025, 0.026)  # proximal, middle, distal (to the tip)
FINGER_R = (0.010, 0.008, 0.007)
FINGER_MASS = (0.030, 0.017, 0.012)
THUMB_LEN = (0.038, 0.032, 0.0275)  # proximal, middle, distal (to the tip)
THUMB_R = (0.013, 0.011, 0.009)
THUMB_MASS = (0.040, 0.020, 0.015)

# joint limits (rad), axes (link frame)
LIM = {
    "WRJ2": (-0.524, 0.175), "WRJ1": (-0.698, 0.489),
    "J4": (-0.349, 0.349), "J3": (-0.262, 1.571), "J2": (0.0, 1.571), "J1": (0.0, 1.571),
    "LFJ5": (0.0, 0.785),
    "THJ5": (-1.047, 1.047), "THJ4": (0.0, 1.222), "THJ3": (-0.209, 0.209),
    "THJ2": (-0.698, 0.698), "THJ1": (-0.262, 1.571),
}
DAMP_WRIST, DAMP_FINGER = 0.5, 0.1
EFFORT_WRIST, EFFORT_FINGER = 10.0, 2.0
VELOCITY = 2.0

COLORS = {
    "forearm": (0.25, 0.25, 0.28, 1.0),
    "dark": (0.12, 0.12, 0.12, 1.0),
    "palm": (0.15, 0.15, 0.17, 1.0),
    "seg_a": (0.55, 0.55, 0.58, 1.0),
    "seg_b": (0.80, 0.80, 0.82, 1.0),
    "metacarpal": (0.30, 0.30, 0.33, 1.0),
}


# ---------------------------------------------------------------- inertia of primitives
def box_inertia(m, hx, hy, hz):
    return (m * (hy * hy + hz * hz) / 3.0, m * (hx * hx + hz * hz) / 3.0,
            m * (hx * hx + hy * hy) / 3.0)


def cylinder_inertia(m, r, h):  # axis z, length h
    t = m * (3 * r * r + h * h) / 12.0
    return (t, t, m * r * r / 2.0)


def sphere_inertia(m, r):
    i = 2.0 * m * r * r / 5.0
    return (i, i, i)


def capsule_inertia(m, r, h):
    """Capsule along z (core length h, radius r), uniform density, about its centre."""
    vc = math.pi * r * r * h
    vs = 4.0 / 3.0 * math.pi * r ** 3
    mc, ms = m * vc / (vc + vs), m * vs / (vc + vs)
    axial = mc * r * r / 2.0 + ms * 2.0 * r * r / 5.0
    trans = mc * (r * r / 4.0 + h * h / 12.0) + ms * (2.0 * r * r / 5.0 + h * h / 4.0
                                                      + 3.0 * h * r / 8.0)
    return (trans, trans, axial)


# ---------------------------------------------------------------- XML helpers
def f(x):
    s = "%.6g" % x
    return "0" if s in ("-0", "0") else s


def vec(v):
    return " ".join(f(x) for x in v)


def origin(xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return '<origin xyz="%s" rpy="%s"/>' % (vec(xyz), vec(rpy))


def geometry(shape):
    kind = shape[0]
    if kind == "box":
        return '<box size="%s"/>' % vec([2 * h for h in shape[1]])
    if kind == "cylinder":
        return '<cylinder radius="%s" length="%s"/>' % (f(shape[1]), f(shape[2]))
    if kind == "sphere":
        return '<sphere radius="%s"/>' % f(shape[1])
    raise ValueError(kind)


class Urdf:
    def __init__(self):
        self.lines = []

    def link(self, name, mass=None, inertia=None, com=(0, 0, 0), shapes=(), color=None,
             collide=True):
        """shapes: list of (geometry tuple, xyz, rpy)."""
        out = ['  <link name="%s">' % name]
        if mass is not None:
            out += ['    <inertial>', '      ' + origin(com),
                    '      <mass value="%s"/>' % f(mass),
                    '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
                    % (f(inertia[0]), f(inertia[1]), f(inertia[2])),
                    '    </inertial>']
        for shape, xyz, rpy in shapes:
            out += ['    <visual>', '      ' + origin(xyz, rpy),
                    '      <geometry>' + geometry(shape) + '</geometry>',
                    '      <material name="%s"/>' % color, '    </visual>']
            if collide:
                out += ['    <collision>', '      ' + origin(xyz, rpy),
                        '      <geometry>' + geometry(shape) + '</geometry>', '    </collision>']
        out.append('  </link>')
        self.lines += out

    def joint(self, name, parent, child, xyz, rpy=(0, 0, 0), axis=None, limit=None,
              damping=None, effort=None):
        kind = "fixed" if axis is None else "revolute"
        out = ['  <joint name="%s" type="%s">' % (name, kind), '    ' + origin(xyz, rpy),
               '    <parent link="%s"/>' % parent, '    <child link="%s"/>' % child]
        if axis is not None:
            out += ['    <axis xyz="%s"/>' % vec(axis),
                    '    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                    % (f(limit[0]), f(limit[1]), f(effort), f(VELOCITY)),
                    '    <dynamics damping="%s" friction="0"/>' % f(damping)]
        out.append('  </joint>')
        self.lines += out


def capsule(r, length, z0=0.0):
    """A capsule along z from z0 to z0+length: cylinder + two end spheres."""
    return [(("cylinder", r, length), (0, 0, z0 + length / 2), (0, 0, 0)),
            (("sphere", r), (0, 0, z0), (0, 0, 0)),
            (("sphere", r), (0, 0, z0 + length), (0, 0, 0))]


def segment_link(u, name, r, length, mass, color):
    u.link(name, mass, capsule_inertia(mass, r, length), (0, 0, length / 2),
           capsule(r, length), color)


def finger(u, f_, knuckle_parent, knuckle_xyz, j4_axis):
    """Knuckle (J4), proximal (J3), middle (J2), distal (J1), tip (fixed)."""
    up = f_.upper()
    u.joint("rh_%sJ4" % up, knuckle_parent, "rh_%sknuckle" % f_, knuckle_xyz,
            axis=j4_axis, limit=LIM["J4"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    u.link("rh_%sknuckle" % f_, 0.008, sphere_inertia(0.008, 0.009),
           shapes=[(("sphere", 0.009), (0, 0, 0), (0, 0, 0))], color="dark", collide=False)
    u.joint("rh_%sJ3" % up, "rh_%sknuckle" % f_, "rh_%sproximal" % f_, (0, 0, 0),
            axis=(1, 0, 0), limit=LIM["J3"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    segment_link(u, "rh_%sproximal" % f_, FINGER_R[0], FINGER_LEN[0], FINGER_MASS[0], "seg_a")
    u.joint("rh_%sJ2" % up, "rh_%sproximal" % f_, "rh_%smiddle" % f_, (0, 0, FINGER_LEN[0]),
            axis=(1, 0, 0), limit=LIM["J2"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    segment_link(u, "rh_%smiddle" % f_, FINGER_R[1], FINGER_LEN[1], FINGER_MASS[1], "seg_b")
    u.joint("rh_%sJ1" % up, "rh_%smiddle" % f_, "rh_%sdistal" % f_, (0, 0, FINGER_LEN[1]),
            axis=(1, 0, 0), limit=LIM["J1"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    segment_link(u, "rh_%sdistal" % f_, FINGER_R[2], FINGER_LEN[2], FINGER_MASS[2], "seg_a")
    u.joint("rh_%stip" % f_, "rh_%sdistal" % f_, "rh_%stip" % f_, (0, 0, FINGER_LEN[2]))
    u.link("rh_%stip" % f_)


def build():
    u = Urdf()
    # forearm (root, fixed in the scene) and wrist
    u.link("rh_forearm", 3.0, cylinder_inertia(3.0, 0.035, 0.18), (0, 0, 0.09),
           [(("cylinder", 0.035, 0.18), (0, 0, 0.09), (0, 0, 0))], "forearm")
    u.joint("rh_WRJ2", "rh_forearm", "rh_wrist", (0, 0, WRIST_Z), axis=(0, 1, 0),
            limit=LIM["WRJ2"], damping=DAMP_WRIST, effort=EFFORT_WRIST)
    wi = cylinder_inertia(0.1, 0.015, 0.06)  # cylinder along x: swap the axial term onto x
    u.link("rh_wrist", 0.1, (wi[2], wi[0], wi[1]), (0, 0, PALM_Z / 2),
           [(("cylinder", 0.015, 0.06), (0, 0, PALM_Z / 2), (0, math.pi / 2, 0))], "dark")
    u.joint("rh_WRJ1", "rh_wrist", "rh_palm", (0, 0, PALM_Z), axis=(1, 0, 0),
            limit=LIM["WRJ1"], damping=DAMP_WRIST, effort=EFFORT_WRIST)
    u.link("rh_palm", 0.3, box_inertia(0.3, *PALM_HALF), PALM_CENTER,
           [(("box", PALM_HALF), PALM_CENTER, (0, 0, 0))], "palm")
    # first, middle, ring finger
    finger(u, "ff", "rh_palm", KNUCKLES["ff"], (0, -1, 0))
    finger(u, "mf", "rh_palm", KNUCKLES["mf"], (0, -1, 0))
    finger(u, "rf", "rh_palm", KNUCKLES["rf"], (0, 1, 0))
    # little finger on its metacarpal
    u.joint("rh_LFJ5", "rh_palm", "rh_lfmetacarpal", LFJ5_POS, axis=LFJ5_AXIS,
            limit=LIM["LFJ5"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    mc_half, mc_center = (0.011, 0.011, 0.030), (0, 0, 0.022)
    u.link("rh_lfmetacarpal", 0.03, box_inertia(0.03, *mc_half), mc_center,
           [(("box", mc_half), mc_center, (0, 0, 0))], "metacarpal")
    finger(u, "lf", "rh_lfmetacarpal", (0, 0, LF_KNUCKLE_ON_METACARPAL), (0, 1, 0))
    # thumb
    u.joint("rh_THJ5", "rh_palm", "rh_thbase", THUMB_BASE, (0, THUMB_BASE_PITCH, 0),
            axis=(0, 0, -1), limit=LIM["THJ5"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    u.link("rh_thbase", 0.010, sphere_inertia(0.010, 0.011),
           shapes=[(("sphere", 0.011), (0, 0, 0), (0, 0, 0))], color="dark", collide=False)
    u.joint("rh_THJ4", "rh_thbase", "rh_thproximal", (0, 0, 0), axis=(1, 0, 0),
            limit=LIM["THJ4"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    segment_link(u, "rh_thproximal", THUMB_R[0], THUMB_LEN[0], THUMB_MASS[0], "seg_a")
    u.joint("rh_THJ3", "rh_thproximal", "rh_thhub", (0, 0, THUMB_LEN[0]), axis=(1, 0, 0),
            limit=LIM["THJ3"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    u.link("rh_thhub", 0.005, sphere_inertia(0.005, 0.010))
    u.joint("rh_THJ2", "rh_thhub", "rh_thmiddle", (0, 0, 0), axis=(0, -1, 0),
            limit=LIM["THJ2"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    segment_link(u, "rh_thmiddle", THUMB_R[1], THUMB_LEN[1], THUMB_MASS[1], "seg_b")
    u.joint("rh_THJ1", "rh_thmiddle", "rh_thdistal", (0, 0, THUMB_LEN[1]), axis=(1, 0, 0),
            limit=LIM["THJ1"], damping=DAMP_FINGER, effort=EFFORT_FINGER)
    segment_link(u, "rh_thdistal", THUMB_R[2], THUMB_LEN[2], THUMB_MASS[2], "seg_a")
    u.joint("rh_thtip", "rh_thdistal", "rh_thtip", (0, 0, THUMB_LEN[2]))
    u.link("rh_thtip")
    return u


HEADER = """<?xml version="1.0"?>
<!--
  Shadow Dexterous Hand (right), the TGRL project's own model.

  GENERATED FILE, do not edit: python3 scripts/gen_shadow_hand_urdf.py (writes this file).
  Written from the published numbers collected in shared/reference/shadow-hand.md; no model
  file was copied. Joint and link names follow Shadow Robot's sr_common (rh_ prefix).

  Frames: at zero joint angles fingers point along +z and the palm faces -y (fingers flex
  towards -y); thumb and first finger on +x. Root link rh_forearm. 24 revolute joints
  (rh_WRJ2 ... rh_THJ1); J1 and J2 of each finger are coupled by one actuator in the MuJoCo
  scene (fixed tendon J1+J2), which URDF cannot express. Finger segments are capsules written
  as a cylinder plus two end spheres (URDF has no capsule). Inertias are computed from the
  primitive shapes.
-->
<robot name="shadow_hand">
"""


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "urdf", "shadow_hand.urdf"))
    args = ap.parse_args()
    u = build()
    mats = ['  <material name="%s"><color rgba="%s"/></material>' % (k, vec(v))
            for k, v in COLORS.items()]
    text = HEADER + "\n".join(mats + u.lines) + "\n</robot>\n"
    with open(args.out, "w") as fh:
        fh.write(text)
    print("wrote %s" % os.path.normpath(args.out))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Generates models/icub/icub.urdf, the twin's iCub description, from the iKin DH tables.

Written by us from the iKin DH tables of iCub v1/v2, the joint limits, link lengths and the
0.068 m stereo baseline (docs/robot.md); python3 standard library only. Run it from anywhere:

    python3 models/icub/generate_urdf.py            # rewrites models/icub/icub.urdf

DH -> URDF. iKin uses standard DH: frame k = frame k-1 * Rz(q_k + offset_k) Tz(D_k) Tx(A_k)
Rx(alpha_k), joint k turns about z_{k-1}. Each URDF revolute joint k therefore has axis z and an
origin equal to the fixed part of the previous row, P_{k-1} = Rz(offset) Tz(D) Tx(A) Rx(alpha)
(P_0 is iKin's H0, root -> frame 0). The child link of joint k has the frame F_{k-1} Rz(q_k),
so every DH frame of the tables can be recovered from a link (tests compose the chain
independently and compare). The end frames (DH frame 10 of an arm, frame 8 of an eye) are fixed
links: r_hand_dh_frame / l_hand_dh_frame and r_eye_camera / l_eye_camera.

Rows as in iKin (iCubArm, iCubEye). Some copies of the arm table name each row one joint later
than iKin's joint for that row (their "r_shoulder_pitch" row is iKin's arm-chain torso_yaw row,
their "hand" row the wrist_yaw row): here row k turns joint k of [torso_pitch, torso_roll, torso_yaw,
shoulder_pitch, shoulder_roll, shoulder_yaw, elbow, wrist_prosup, wrist_pitch, wrist_yaw].
The torso_yaw row differs between the arm chains (shoulder offset) and the eye chain (neck
offset): the chest link carries all three as origins of its child joints.

Root frame (iKin "root", at the waist): x backwards, y to the robot's right, z up. The twin
places root_link at the robot's base pose (default: 0.6 m above the floor, turned by pi so the
robot faces world +x).

Hands (ours, sized from the iCub's: phalanges 0.0259/0.022 m index, 0.026/0.022 m thumb), in the hand
DH frame (origin at the palm centre, x towards the fingers, +z out of the palm for the right
hand, -z for the left, which mirrors it):
  <s>_hand_thumb_0  thumb opposition: lifts the thumb (lying beside the palm) up from the palm
  <s>_hand_thumb_1, <s>_hand_thumb_2  thumb proximal / distal flexion, towards the fingers
  <s>_hand_index_1, <s>_hand_index_2   index proximal / distal flexion
  <s>_hand_middle_1, <s>_hand_middle_2 middle proximal / distal flexion
  <s>_hand_ring_1, <s>_hand_ring_2     ring proximal / distal flexion
  <s>_hand_little_1, <s>_hand_little_2 little proximal / distal (coupled to ring by the twin)
Fingertip frames are fixed links <s>_hand_<finger>_tip.
"""

import math
import os
import sys

DEG = math.pi / 180.0


# --- 4x4 homogeneous transforms (row-major lists) -------------------------------------------
def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]


def trans(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def identity():
    return trans(0, 0, 0)


def dh_fixed(a, d, alpha, offset):
    """The fixed part of a DH row: Rz(offset) Tz(d) Tx(a) Rx(alpha)."""
    return mat_mul(mat_mul(mat_mul(rot_z(offset), trans(0, 0, d)), trans(a, 0, 0)), rot_x(alpha))


def inverse(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * t[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [p[0]], r[1] + [p[1]], r[2] + [p[2]], [0, 0, 0, 1]]


def apply(t, p):
    return [sum(t[i][k] * p[k] for k in range(3)) + t[i][3] for i in range(3)]


def rotate(t, v):
    return [sum(t[i][k] * v[k] for k in range(3)) for i in range(3)]


def rpy_of(t):
    """URDF rpy (R = Rz(yaw) Ry(pitch) Rx(roll))."""
    pitch = math.atan2(-t[2][0], math.hypot(t[0][0], t[1][0]))
    if abs(math.cos(pitch)) < 1e-9:
        roll = 0.0
        yaw = math.atan2(-t[0][1], t[1][1])
    else:
        roll = math.atan2(t[2][1], t[2][2])
        yaw = math.atan2(t[1][0], t[0][0])
    return [roll, pitch, yaw]


def fmt(values):
    return " ".join("%.9g" % (0.0 if abs(v) < 1e-12 else v) for v in values)


def origin_xml(t):
    return '<origin xyz="%s" rpy="%s"/>' % (fmt([t[0][3], t[1][3], t[2][3]]), fmt(rpy_of(t)))


def frame_along(direction):
    """A rotation whose z axis is `direction` (for cylinders)."""
    n = math.sqrt(sum(c * c for c in direction))
    z = [c / n for c in direction]
    helper = [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0]
    x = [helper[1] * z[2] - helper[2] * z[1], helper[2] * z[0] - helper[0] * z[2],
         helper[0] * z[1] - helper[1] * z[0]]
    nx = math.sqrt(sum(c * c for c in x))
    x = [c / nx for c in x]
    y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]]
    return [[x[0], y[0], z[0], 0], [x[1], y[1], z[1], 0], [x[2], y[2], z[2], 0], [0, 0, 0, 1]]


# --- shapes and inertia -----------------------------------------------------------------------
class Shape:
    """A primitive in its link frame: kind box (size = full extents), cylinder (radius, length),
    sphere (radius). `pose` is a 4x4 transform from the link frame."""

    def __init__(self, kind, dims, pose, material, collision=False, visual=True):
        self.kind, self.dims, self.pose, self.material = kind, dims, pose, material
        self.collision, self.visual = collision, visual

    def geometry_xml(self):
        if self.kind == "box":
            return '<box size="%s"/>' % fmt(self.dims)
        if self.kind == "cylinder":
            return '<cylinder radius="%.9g" length="%.9g"/>' % tuple(self.dims)
        return '<sphere radius="%.9g"/>' % self.dims[0]

    def volume(self):
        if self.kind == "box":
            return self.dims[0] * self.dims[1] * self.dims[2]
        if self.kind == "cylinder":
            return math.pi * self.dims[0] ** 2 * self.dims[1]
        return 4.0 / 3.0 * math.pi * self.dims[0] ** 3

    def local_inertia(self, m):
        if self.kind == "box":
            x, y, z = self.dims
            return [m / 12 * (y * y + z * z), m / 12 * (x * x + z * z), m / 12 * (x * x + y * y)]
        if self.kind == "cylinder":
            r, h = self.dims
            side = m / 12 * (3 * r * r + h * h)
            return [side, side, m / 2 * r * r]
        r = self.dims[0]
        return [0.4 * m * r * r] * 3


def box(center, size, material, collision=False):
    return Shape("box", size, trans(*center), material, collision)


def sphere(center, radius, material, collision=False):
    return Shape("sphere", [radius], trans(*center), material, collision)


def bone(start, end, radius, material, collision=False):
    """A cylinder from point `start` to point `end` of the link frame."""
    mid = [(s + e) / 2 for s, e in zip(start, end)]
    direction = [e - s for s, e in zip(start, end)]
    length = math.sqrt(sum(c * c for c in direction))
    pose = mat_mul(trans(*mid), frame_along(direction))
    return Shape("cylinder", [radius, length], pose, material, collision)


def inertial_xml(mass, shapes):
    """Mass spread over the link's visual shapes by volume; inertia about the centre of mass."""
    solids = [s for s in shapes if s.visual] or shapes
    total = sum(s.volume() for s in solids)
    com = [0.0, 0.0, 0.0]
    for s in solids:
        c = [s.pose[0][3], s.pose[1][3], s.pose[2][3]]
        com = [a + s.volume() / total * b for a, b in zip(com, c)]
    tensor = [[0.0] * 3 for _ in range(3)]
    for s in solids:
        m = mass * s.volume() / total
        diag = s.local_inertia(m)
        r = s.pose
        for i in range(3):
            for j in range(3):
                tensor[i][j] += sum(r[i][k] * diag[k] * r[j][k] for k in range(3))
        d = [s.pose[0][3] - com[0], s.pose[1][3] - com[1], s.pose[2][3] - com[2]]
        dd = sum(c * c for c in d)
        for i in range(3):
            for j in range(3):
                tensor[i][j] += m * ((dd if i == j else 0.0) - d[i] * d[j])
    return ('<inertial><origin xyz="%s" rpy="0 0 0"/><mass value="%.6g"/>'
            '<inertia ixx="%.6g" ixy="%.6g" ixz="%.6g" iyy="%.6g" iyz="%.6g" izz="%.6g"/>'
            '</inertial>' % (fmt(com), mass, tensor[0][0], tensor[0][1], tensor[0][2],
                             tensor[1][1], tensor[1][2], tensor[2][2]))


# --- the robot --------------------------------------------------------------------------------
class Robot:
    def __init__(self):
        self.links = []  # (name, mass or None, shapes)
        self.joints = []  # (name, kind, parent, child, origin, axis, lower, upper, effort, velocity)
        # Zero-configuration pose of each link in world coordinates, for the default base pose
        # (root 0.6 m above the floor, robot facing world +x): lets shapes be placed in the world.
        self.pose = {"root_link": mat_mul(trans(0, 0, ROOT_HEIGHT), rot_z(math.pi))}

    def world_box(self, link, centre, size, material, collision=False):
        """A box axis-aligned with the world at the zero configuration."""
        return Shape("box", size, mat_mul(inverse(self.pose[link]), trans(*centre)), material,
                     collision)

    def world_sphere(self, link, centre, radius, material):
        return Shape("sphere", [radius], mat_mul(inverse(self.pose[link]), trans(*centre)),
                     material)

    def world_bone(self, link, start, end, radius, material):
        to_link = inverse(self.pose[link])
        return bone(apply(to_link, start), apply(to_link, end), radius, material)

    def link(self, name, mass=None, shapes=()):
        self.links.append((name, mass, list(shapes)))

    def revolute(self, name, parent, child, origin, lower, upper, axis=(0, 0, 1), effort=20.0,
                 velocity=3.0):
        self.pose[child] = mat_mul(self.pose[parent], origin)
        self.joints.append((name, "revolute", parent, child, origin, axis, lower, upper, effort,
                            velocity))

    def fixed(self, name, parent, child, origin):
        self.pose[child] = mat_mul(self.pose[parent], origin)
        self.joints.append((name, "fixed", parent, child, origin, None, 0, 0, 0, 0))

    def xml(self):
        out = ['<?xml version="1.0"?>',
               '<!-- Generated by models/icub/generate_urdf.py from the iKin DH tables',
               '     (docs/robot.md). Do not edit by hand: edit the generator and run it again. -->',
               '<robot name="icub_twin">']
        for name, rgba in MATERIALS.items():
            out.append('  <material name="%s"><color rgba="%s"/></material>' % (name, rgba))
        for name, mass, shapes in self.links:
            out.append('  <link name="%s">' % name)
            if mass is not None:
                out.append("    " + inertial_xml(mass, shapes))
            for s in shapes:
                if s.visual:
                    out.append('    <visual>%s<geometry>%s</geometry><material name="%s"/></visual>'
                               % (origin_xml(s.pose), s.geometry_xml(), s.material))
                if s.collision:
                    out.append('    <collision>%s<geometry>%s</geometry></collision>'
                               % (origin_xml(s.pose), s.geometry_xml()))
            out.append('  </link>')
        for name, kind, parent, child, origin, axis, lower, upper, effort, velocity in self.joints:
            out.append('  <joint name="%s" type="%s">' % (name, kind))
            out.append('    <parent link="%s"/><child link="%s"/>' % (parent, child))
            out.append('    ' + origin_xml(origin))
            if kind == "revolute":
                out.append('    <axis xyz="%s"/>' % fmt(axis))
                out.append('    <limit lower="%.9g" upper="%.9g" effort="%g" velocity="%g"/>'
                           % (lower, upper, effort, velocity))
            out.append('  </joint>')
        out.append('</robot>')
        return "\n".join(out) + "\n"


MATERIALS = {
    "white": "0.92 0.92 0.90 1",
    "grey": "0.55 0.56 0.58 1",
    "dark": "0.18 0.18 0.2 1",
    "skin": "0.93 0.80 0.70 1",
    "black": "0.05 0.05 0.05 1",
    "eye_white": "0.97 0.97 0.97 1",
    "stand": "0.3 0.3 0.33 1",
}

ROOT_HEIGHT = 0.6  # root (waist) above the floor with the default base pose [m]

# iKin H0: root -> frame 0 of every chain.
H0 = [[0, -1, 0, 0], [0, 0, -1, 0], [1, 0, 0, 0], [0, 0, 0, 1]]

TORSO_ROWS = [  # A, D, alpha, offset; joint range [deg]  (iKin iCubArm / iCubEye, rows 1-2)
    ("torso_pitch", 0.032, 0.0, math.pi / 2, 0.0, -22.0, 84.0),
    ("torso_roll", 0.0, -0.0055, math.pi / 2, -math.pi / 2, -39.0, 39.0),
]
TORSO_YAW_RANGE = (-59.0, 59.0)
EYE_TORSO_YAW_ROW = (0.00231, -0.1933, -math.pi / 2, -math.pi / 2)  # iKin iCubEye row 3
ARM_TORSO_YAW_ROW = {  # iKin iCubArm row 3 (includes the shoulder offset)
    "r": (-0.0233647, -0.1433, math.pi / 2, -105.0 * DEG),
    "l": (0.0233647, -0.1433, -math.pi / 2, 105.0 * DEG),
}
ARM_ROWS = {  # joint, A, D, alpha, offset, range [deg] (iKin iCubArm v2 rows 4-10)
    "r": [("shoulder_pitch", 0.0, -0.10774, math.pi / 2, -math.pi / 2, -95.5, 5.0),
          ("shoulder_roll", 0.0, 0.0, -math.pi / 2, -math.pi / 2, 0.0, 160.8),
          ("shoulder_yaw", -0.015, -0.15228, -math.pi / 2, -105.0 * DEG, -37.0, 100.0),
          ("elbow", 0.015, 0.0, math.pi / 2, 0.0, 5.5, 106.0),
          ("wrist_prosup", 0.0, -0.1413, math.pi / 2, -math.pi / 2, -50.0, 50.0),
          ("wrist_pitch", 0.0, 0.0, math.pi / 2, math.pi / 2, -65.0, 10.0),
          ("wrist_yaw", 0.0625, 0.02598, 0.0, math.pi, -25.0, 25.0)],
    "l": [("shoulder_pitch", 0.0, 0.10774, -math.pi / 2, math.pi / 2, -95.5, 5.0),
          ("shoulder_roll", 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0, 160.8),
          ("shoulder_yaw", 0.015, 0.15228, -math.pi / 2, 75.0 * DEG, -37.0, 100.0),
          ("elbow", -0.015, 0.0, math.pi / 2, 0.0, 5.5, 106.0),
          ("wrist_prosup", 0.0, 0.1413, math.pi / 2, -math.pi / 2, -50.0, 50.0),
          ("wrist_pitch", 0.0, 0.0, math.pi / 2, math.pi / 2, -65.0, 10.0),
          ("wrist_yaw", 0.0625, -0.02598, 0.0, 0.0, -25.0, 25.0)],
}
ARM_LINKS = ["shoulder_1", "shoulder_2", "upper_arm", "elbow_1", "forearm", "wrist_1", "hand"]
ARM_MASSES = [0.25, 0.35, 0.95, 0.2, 0.6, 0.05, 0.25]
ARM_EFFORT = [30.0, 30.0, 20.0, 20.0, 8.0, 8.0, 8.0]
HEAD_ROWS = [  # joint, A, D, alpha, offset (iKin iCubEye v1 rows 4-6); one robot's head limits [deg]
    ("neck_pitch", 0.033, 0.0, math.pi / 2, math.pi / 2, -30.0, 22.0),
    ("neck_roll", 0.0, 0.001, -math.pi / 2, -math.pi / 2, -20.0, 20.0),
    ("neck_yaw", -0.054, 0.0825, -math.pi / 2, math.pi / 2, -45.0, 45.0),
]
EYES_TILT_RANGE = (-30.0, 30.0)
EYE_TILT_D = {"r": 0.034, "l": -0.034}  # iKin eye_tilt row: A 0, D, alpha -pi/2, offset 0
EYE_PAN_ROW = (0.0, 0.0, math.pi / 2, -math.pi / 2)
EYE_PAN_RANGE = {"r": (-55.0, 30.0), "l": (-30.0, 55.0)}  # official icub-models URDF limits


def add_torso_and_head(robot):
    """Pelvis, static legs, stand, torso and head. Shapes are placed in world coordinates of the
    zero configuration (x forward, y left, z up; the waist is ROOT_HEIGHT above the floor)."""
    h = ROOT_HEIGHT
    robot.link("root_link", 2.6, [robot.world_box("root_link", [0, 0, h - 0.045],
                                                  [0.09, 0.16, 0.09], "grey")])
    # The legs do not move (the twin's robot stands at its table): one static link, feet on the
    # floor. The stand is a post behind the robot holding the pelvis, on a floor plate.
    robot.fixed("legs_fixed", "root_link", "legs", identity())
    leg_shapes = []
    for y in (-0.068, 0.068):
        leg_shapes += [robot.world_bone("legs", [0, y, h - 0.07], [0, y, h - 0.31], 0.04, "white"),
                       robot.world_bone("legs", [0, y, h - 0.31], [0, y, 0.035], 0.034, "white"),
                       robot.world_box("legs", [0.03, y, 0.015], [0.14, 0.07, 0.03], "dark")]
    robot.link("legs", 7.0, leg_shapes)
    robot.fixed("stand_fixed", "root_link", "stand", identity())
    robot.link("stand", 20.0, [
        robot.world_box("stand", [-0.2, 0, 0.01], [0.3, 0.3, 0.02], "stand"),
        robot.world_bone("stand", [-0.2, 0, 0.02], [-0.2, 0, h - 0.04], 0.02, "stand"),
        robot.world_bone("stand", [-0.2, 0, h - 0.04], [-0.04, 0, h - 0.04], 0.018, "stand")])

    previous, origin = "root_link", H0
    for (name, a, d, alpha, offset, lo, hi), child, mass in zip(TORSO_ROWS, ["torso_1", "torso_2"],
                                                                 [0.4, 0.5]):
        robot.revolute(name, previous, child, origin, lo * DEG, hi * DEG, effort=40.0)
        robot.link(child, mass, [robot.world_sphere(child, [-0.01, 0, h + 0.02], 0.04, "dark")])
        previous, origin = child, dh_fixed(a, d, alpha, offset)
    robot.revolute("torso_yaw", previous, "chest", origin, TORSO_YAW_RANGE[0] * DEG,
                   TORSO_YAW_RANGE[1] * DEG, effort=40.0)
    neck_origin = dh_fixed(*EYE_TORSO_YAW_ROW)
    shoulder_origin = {s: dh_fixed(*ARM_TORSO_YAW_ROW[s]) for s in "rl"}
    robot.link("chest", 5.6, [
        robot.world_box("chest", [-0.005, 0, h + 0.14], [0.11, 0.17, 0.2], "white"),
        robot.world_box("chest", [0.0, 0, h + 0.07], [0.09, 0.13, 0.06], "dark"),
        robot.world_bone("chest", [0.005, 0, h + 0.2], [0.008, 0, h + 0.225], 0.025, "dark")])
    add_head(robot, neck_origin)
    return shoulder_origin


def add_head(robot, origin):
    previous = "chest"
    for (name, a, d, alpha, offset, lo, hi), child in zip(HEAD_ROWS, ["neck_1", "neck_2", "head"]):
        robot.revolute(name, previous, child, origin, lo * DEG, hi * DEG, effort=10.0)
        origin = dh_fixed(a, d, alpha, offset)
        if child != "head":
            robot.link(child, 0.15, [robot.world_sphere(child, [0.008, 0, h_of(robot, child)],
                                                        0.02, "dark")])
        previous = child
    # The head: the eyes (tilt axis) are at `origin`; the skull stays behind the eye cameras and
    # the face below them, so no geometry of the robot encloses a camera.
    eyes = apply(robot.pose["head"], apply(origin, [0, 0, 0]))
    robot.link("head", 1.3, [
        robot.world_sphere("head", [eyes[0] - 0.085, 0, eyes[2] + 0.01], 0.07, "white"),
        robot.world_box("head", [eyes[0] - 0.035, 0, eyes[2] - 0.055], [0.08, 0.1, 0.05], "skin"),
        robot.world_box("head", [eyes[0] - 0.04, 0, eyes[2] + 0.035], [0.07, 0.12, 0.04],
                        "white"),
        robot.world_bone("head", [eyes[0] - 0.05, 0, eyes[2] - 0.1], [eyes[0] - 0.05, 0,
                                                                       eyes[2] - 0.06], 0.02,
                         "dark")])
    robot.revolute("eyes_tilt", "head", "eyes_tilt_link", origin, EYES_TILT_RANGE[0] * DEG,
                   EYES_TILT_RANGE[1] * DEG, effort=2.0)
    robot.link("eyes_tilt_link", 0.03, [sphere([0, 0, 0], 0.006, "dark")])
    for s in "rl":
        tilt_to_pan = dh_fixed(0.0, EYE_TILT_D[s], -math.pi / 2, 0.0)
        lo, hi = EYE_PAN_RANGE[s]
        robot.revolute("%s_eye_pan" % s, "eyes_tilt_link", "%s_eye" % s, tilt_to_pan, lo * DEG,
                       hi * DEG, effort=2.0)
        camera = dh_fixed(*EYE_PAN_ROW)  # the eye's DH end frame: z = optical axis
        z_axis = rotate(camera, [0, 0, 1])
        # The eyeball sits just behind the optical centre, so the camera is outside it.
        robot.link("%s_eye" % s, 0.05, [sphere([c * -0.0135 for c in z_axis], 0.0125, "dark")])
        robot.fixed("%s_eye_camera_fixed" % s, "%s_eye" % s, "%s_eye_camera" % s, camera)
        robot.link("%s_eye_camera" % s)


def h_of(robot, link):
    return robot.pose[link][2][3]


def add_arm(robot, s, origin):
    previous = "chest"
    rows = ARM_ROWS[s]
    origins = [origin] + [dh_fixed(a, d, al, off) for _, a, d, al, off, _, _ in rows]
    for k, ((joint, a, d, alpha, offset, lo, hi), link, mass, effort) in enumerate(
            zip(rows, ARM_LINKS, ARM_MASSES, ARM_EFFORT)):
        name, child = "%s_%s" % (s, joint), "%s_%s" % (s, link)
        robot.revolute(name, previous, child, origins[k], lo * DEG, hi * DEG, effort=effort)
        end = apply(origins[k + 1], [0, 0, 0])
        length = math.sqrt(sum(c * c for c in end))
        shapes = []
        if link == "upper_arm":
            shapes = [bone([0, 0, 0], end, 0.031, "white"), sphere([0, 0, 0], 0.036, "grey")]
        elif link == "forearm":
            shapes = [bone([0, 0, 0], [c * 0.93 for c in end], 0.026, "white", collision=True)]
        elif link == "hand":
            shapes = hand_shapes(s, origins[k + 1])
        elif length > 0.012:
            shapes = [bone([0, 0, 0], end, 0.028, "grey")]
        else:
            shapes = [sphere([0, 0, 0], 0.03 if k < 3 else 0.022, "grey")]
        robot.link(child, mass, shapes)
        previous = child
    robot.fixed("%s_hand_dh_frame_fixed" % s, previous, "%s_hand_dh_frame" % s, origins[-1])
    robot.link("%s_hand_dh_frame" % s)
    add_fingers(robot, s, origins[-1])


# Hand geometry in the right hand's DH frame (x to the fingers, +z out of the palm); the left
# hand mirrors z.
PALM_BOX = ([-0.033, 0.0, -0.0125], [0.066, 0.058, 0.025])
FINGERS = [  # name, base (right hand), phalanx lengths, radius
    ("index", [0.0, -0.021, -0.008], [0.0259, 0.036], 0.0068),
    ("middle", [0.002, -0.007, -0.008], [0.0285, 0.038], 0.0068),
    ("ring", [0.0, 0.007, -0.008], [0.0259, 0.036], 0.0065),
    ("little", [-0.004, 0.021, -0.008], [0.0219, 0.032], 0.006),
]
THUMB_BASE = [-0.068, -0.01, -0.008]  # at the heel of the palm, index side
THUMB_LENGTHS = [0.0211, 0.026, 0.03]
FINGER_RANGE = (-5.0, 90.0)  # a little hyperextension: the open hand (0) rests off its limit


def mirror(s, p):
    return [p[0], p[1], -p[2]] if s == "l" else list(p)


def hand_shapes(s, hand_frame):
    """The palm, in the hand link's frame (the DH frame is `hand_frame` from it)."""
    centre, size = PALM_BOX
    pose = mat_mul(hand_frame, trans(*mirror(s, centre)))
    back = mat_mul(hand_frame, trans(*mirror(s, [-0.075, 0.0, -0.012])))
    return [Shape("box", size, pose, "skin", collision=True),
            Shape("box", [0.03, 0.05, 0.026], back, "dark")]


def add_fingers(robot, s, hand_frame):
    """Fingers as children of the hand link; joint origins = hand DH frame * base offset."""
    flex_axis = (0, 1, 0) if s == "l" else (0, -1, 0)  # positive = curl towards the palm side
    parent = "%s_hand" % s
    for finger, base, lengths, radius in FINGERS:
        previous, origin = parent, mat_mul(hand_frame, trans(*mirror(s, base)))
        for k, length in enumerate(lengths):
            joint = "%s_hand_%s_%d" % (s, finger, k + 1)
            link = joint + "_link"
            robot.revolute(joint, previous, link, origin, FINGER_RANGE[0] * DEG,
                           FINGER_RANGE[1] * DEG, axis=flex_axis, effort=1.0, velocity=6.0)
            shapes = [bone([0, 0, 0], [length, 0, 0], radius, "skin", collision=True)]
            if k == len(lengths) - 1:
                shapes.append(sphere([length, 0, 0], radius, "skin", collision=True))
            robot.link(link, 0.012 if k == 0 else 0.008, shapes)
            previous, origin = link, trans(length, 0, 0)
        robot.fixed("%s_hand_%s_tip_fixed" % (s, finger), previous,
                    "%s_hand_%s_tip" % (s, finger), trans(lengths[-1] + radius * 0.8, 0, 0))
        robot.link("%s_hand_%s_tip" % (s, finger))
    # Thumb: lies in the palm plane pointing away from the hand (-y) when open; thumb_0
    # (opposition) lifts it up from the palm, thumb_1/2 curl it towards the fingers (+x), so
    # an object on the palm is squeezed between the thumb and the fingers.
    opposition_axis = (-1, 0, 0) if s == "r" else (1, 0, 0)
    previous = parent
    origin = mat_mul(hand_frame, trans(*mirror(s, THUMB_BASE)))
    ranges = [FINGER_RANGE] * 3
    for k, length in enumerate(THUMB_LENGTHS):
        joint = "%s_hand_thumb_%d" % (s, k)
        link = joint + "_link"
        robot.revolute(joint, previous, link, origin, ranges[k][0] * DEG, ranges[k][1] * DEG,
                       axis=opposition_axis if k == 0 else (0, 0, 1), effort=1.0, velocity=6.0)
        end = [0, -length, 0]
        shapes = [bone([0, 0, 0], end, 0.0075, "skin", collision=True)]
        if k == len(THUMB_LENGTHS) - 1:
            shapes.append(sphere(end, 0.0075, "skin", collision=True))
        robot.link(link, 0.015 if k == 0 else 0.008, shapes)
        previous, origin = link, trans(*end)
    robot.fixed("%s_hand_thumb_tip_fixed" % s, previous, "%s_hand_thumb_tip" % s,
                trans(0, -(THUMB_LENGTHS[-1] + 0.006), 0))
    robot.link("%s_hand_thumb_tip" % s)


def main():
    robot = Robot()
    shoulder_origin = add_torso_and_head(robot)
    for s in "rl":
        add_arm(robot, s, shoulder_origin[s])
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "icub.urdf")
    if len(sys.argv) > 1:
        path = sys.argv[1]
    temporary = path + ".tmp"
    with open(temporary, "w") as out:
        out.write(robot.xml())
    os.replace(temporary, path)
    total = sum(m for _, m, _ in robot.links if m is not None) - 20.0  # without the stand
    print("wrote %s: %d links, %d joints, robot mass %.1f kg" %
          (path, len(robot.links), len(robot.joints), total))


if __name__ == "__main__":
    main()

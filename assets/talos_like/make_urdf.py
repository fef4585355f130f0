#!/usr/bin/env python3
"""Writes talos_like.urdf: a humanoid after TALOS's public figures (PAL Robotics: 1.75 m, 95 kg,
6-DoF legs, a 2-DoF torso, 7-DoF arms, a 2-DoF head), primitives only. Not the real robot's
model. Run it from anywhere; it writes beside itself."""

import math
import pathlib

THIGH, SHIN, ANKLE = 0.38, 0.325, 0.107  # hip pitch to knee, knee to ankle, ankle to sole, m
HIP_Y = 0.085                             # hip axes 0.17 m apart
SOLE = (0.21, 0.13, 0.02)                 # sole box, m; centred 0.02 m ahead of the ankle
SHOULDER = (0.0, 0.25, 0.42)              # from the torso pitch axis
UPPER_ARM, FOREARM = 0.30, 0.26           # shoulder to elbow, elbow to wrist, m

out = []


def w(line=""):
    out.append(line)


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12)


def link(name, mass, shapes, com=None, material="talos_grey"):
    """shapes: ("box", (x, y, z), (sx, sy, sz)) or ("cyl", (x, y, z), (r, length), rpy)."""
    w(f'  <link name="{name}">')
    if mass > 0:
        kind, xyz, size = shapes[0][:3]
        bx = size if kind == "box" else (2 * size[0], 2 * size[0], size[1])
        ixx, iyy, izz = box_inertia(mass, *bx)
        c = com or xyz
        w(f"    <!-- inertia of a solid {bx[0]:g} x {bx[1]:g} x {bx[2]:g} m box -->")
        w("    <inertial>")
        w(f'      <origin xyz="{c[0]:g} {c[1]:g} {c[2]:g}" rpy="0 0 0"/>')
        w(f'      <mass value="{mass:g}"/>')
        w(f'      <inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/>')
        w("    </inertial>")
    for shape in shapes:
        kind, xyz, size = shape[:3]
        rpy = shape[3] if len(shape) > 3 else (0, 0, 0)
        geom = (f'<box size="{size[0]:g} {size[1]:g} {size[2]:g}"/>' if kind == "box" else
                f'<cylinder radius="{size[0]:g}" length="{size[1]:g}"/>')
        origin = f'<origin xyz="{xyz[0]:g} {xyz[1]:g} {xyz[2]:g}" rpy="{rpy[0]:g} {rpy[1]:g} {rpy[2]:g}"/>'
        mat = shape[4] if len(shape) > 4 else material
        w(f"    <visual>\n      {origin}\n      <geometry>{geom}</geometry>\n"
          f'      <material name="{mat}"/>\n    </visual>')
        w(f"    <collision>\n      {origin}\n      <geometry>{geom}</geometry>\n    </collision>")
    w("  </link>")


def joint(name, parent, child, xyz, axis, lower, upper, velocity, effort, kind="revolute"):
    w(f'  <joint name="{name}" type="{kind}">')
    w(f'    <parent link="{parent}"/>')
    w(f'    <child link="{child}"/>')
    w(f'    <origin xyz="{xyz[0]:g} {xyz[1]:g} {xyz[2]:g}" rpy="0 0 0"/>')
    if kind != "fixed":
        w(f'    <axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>')
        w(f'    <limit lower="{math.radians(lower):.6f}" upper="{math.radians(upper):.6f}" '
          f'velocity="{velocity:g}" effort="{effort:g}"/>')
    w("  </joint>")


def empty(name):
    w(f'  <link name="{name}">\n  </link>')


X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
UPRIGHT = (0, 0, 0)
ALONG_Y = (math.pi / 2, 0, 0)

w('<?xml version="1.0"?>')
w("<!-- A TALOS-like humanoid (not the real robot's model), written by make_urdf.py from TALOS's")
w("     public figures: 1.72 m tall standing straight (TALOS: 1.75 m), 95 kg, 6-DoF legs (hip yaw,")
w("     roll, pitch, knee, ankle pitch, roll), a 2-DoF torso (yaw, pitch), 7-DoF arms (shoulder")
w("     pitch, roll, yaw, elbow, wrist yaw, roll, pitch) with a 1-DoF gripper, a 2-DoF head. x")
w("     forward, y left, z up; root link base_link on a floating base, its origin at the hip")
w(f"     axes' height. Thigh {THIGH} m, shank {SHIN} m, ankle axis {ANKLE} m above the sole, hip")
w(f"     axes {2 * HIP_Y:g} m apart, sole {SOLE[0]:g} x {SOLE[1]:g} m, upper arm {UPPER_ARM} m, forearm")
w(f"     {FOREARM} m. Its heavy trunk (batteries, computers) carries 44 of the 95 kg. -->")
w('<robot name="talos_like">')
w('  <material name="talos_grey"><color rgba="0.55 0.57 0.60 1"/></material>')
w('  <material name="talos_dark"><color rgba="0.16 0.17 0.19 1"/></material>')
w('  <material name="talos_orange"><color rgba="0.90 0.45 0.10 1"/></material>')
w('  <material name="talos_sole"><color rgba="0.08 0.08 0.08 1"/></material>')
w()
link("base_link", 14.0, [("box", (0, 0, 0.06), (0.20, 0.30, 0.18))], material="talos_dark")

for side, s in (("left", 1), ("right", -1)):
    p = f"leg_{side}"
    w(f"  <!-- {side} leg: hip yaw, roll, pitch, knee, ankle pitch, roll -->")
    joint(f"{p}_1_joint", "base_link", f"{p}_1_link", (0, s * HIP_Y, 0), Z,
          *((-20, 45) if s > 0 else (-45, 20)), 4, 100)
    link(f"{p}_1_link", 1.5, [("box", (0, 0, 0.03), (0.12, 0.10, 0.06))], material="talos_dark")
    joint(f"{p}_2_joint", f"{p}_1_link", f"{p}_2_link", (0, 0, 0), X,
          *((-30, 30) if s > 0 else (-30, 30)), 4, 160)
    link(f"{p}_2_link", 1.5, [("cyl", (0, 0, 0), (0.05, 0.12), (0, math.pi / 2, 0))])
    joint(f"{p}_3_joint", f"{p}_2_link", f"{p}_3_link", (0, 0, 0), Y, -120, 45, 5, 160)
    link(f"{p}_3_link", 6.5, [("box", (0, 0, -THIGH / 2), (0.12, 0.11, THIGH - 0.10))])
    joint(f"{p}_4_joint", f"{p}_3_link", f"{p}_4_link", (0, 0, -THIGH), Y, 0, 150, 6, 300)
    link(f"{p}_4_link", 4.0, [("box", (0, 0, -SHIN / 2), (0.10, 0.09, SHIN - 0.10)),
                             ("cyl", (0.03, 0, 0), (0.055, 0.09), ALONG_Y, "talos_orange")])
    joint(f"{p}_5_joint", f"{p}_4_link", f"{p}_5_link", (0, 0, -SHIN), Y, -75, 45, 5, 160)
    link(f"{p}_5_link", 0.5, [("cyl", (0, 0, 0), (0.04, 0.09), ALONG_Y)], material="talos_dark")
    joint(f"{p}_6_joint", f"{p}_5_link", f"{p}_6_link", (0, 0, 0), X, -30, 30, 4, 100)
    link(f"{p}_6_link", 1.5, [("box", (0.02, 0, -(ANKLE - SOLE[2] / 2)), SOLE, UPRIGHT, "talos_sole"),
                             ("box", (0, 0, -0.05), (0.10, 0.09, 0.07), UPRIGHT, "talos_dark")])
    w("  <!-- sole frame: centre of the sole rectangle, on the ground -->")
    joint(f"{side}_sole_joint", f"{p}_6_link", f"{side}_sole_link", (0.02, 0, -ANKLE), None,
          0, 0, 0, 0, kind="fixed")
    empty(f"{side}_sole_link")

w("  <!-- torso yaw, pitch -->")
joint("torso_1_joint", "base_link", "torso_1_link", (0, 0, 0.17), Z, -75, 75, 3, 200)
link("torso_1_link", 2.0, [("cyl", (0, 0, 0), (0.08, 0.08))], material="talos_dark")
joint("torso_2_joint", "torso_1_link", "torso_2_link", (0, 0, 0), Y, -15, 45, 3, 200)
link("torso_2_link", 28.0, [("box", (-0.02, 0, 0.25), (0.26, 0.34, 0.40))], com=(-0.03, 0, 0.22))
w("  <!-- head yaw, pitch -->")
joint("head_1_joint", "torso_2_link", "head_1_link", (0, 0, 0.47), Z, -75, 75, 3, 10)
link("head_1_link", 0.5, [("cyl", (0, 0, 0.02), (0.04, 0.06))], material="talos_dark")
joint("head_2_joint", "head_1_link", "head_2_link", (0, 0, 0.05), Y, -15, 45, 3, 10)
link("head_2_link", 3.0, [("box", (0.02, 0, 0.11), (0.20, 0.19, 0.22))])

for side, s in (("left", 1), ("right", -1)):
    p = f"arm_{side}"
    w(f"  <!-- {side} arm: shoulder pitch, roll, yaw, elbow, wrist yaw, roll, pitch; gripper -->")
    joint(f"{p}_1_joint", "torso_2_link", f"{p}_1_link", (SHOULDER[0], s * SHOULDER[1], SHOULDER[2]),
          Y, -180, 60, 3, 80)
    link(f"{p}_1_link", 2.0, [("cyl", (0, 0, 0), (0.06, 0.10), ALONG_Y)], material="talos_dark")
    joint(f"{p}_2_joint", f"{p}_1_link", f"{p}_2_link", (0, 0, 0), X,
          *((-10, 95) if s > 0 else (-95, 10)), 3, 80)
    link(f"{p}_2_link", 2.0, [("cyl", (0, 0, -0.12), (0.055, 0.20))])
    joint(f"{p}_3_joint", f"{p}_2_link", f"{p}_3_link", (0, 0, -0.18), Z, -120, 120, 3, 50)
    link(f"{p}_3_link", 1.0, [("cyl", (0, 0, -(UPPER_ARM - 0.18) / 2), (0.05, UPPER_ARM - 0.18))])
    joint(f"{p}_4_joint", f"{p}_3_link", f"{p}_4_link", (0, 0, -(UPPER_ARM - 0.18)), Y,
          -135, 0, 3, 50)
    link(f"{p}_4_link", 1.5, [("cyl", (0, 0, -FOREARM / 2), (0.035, FOREARM - 0.06)),
                             ("cyl", (0, 0, 0), (0.045, 0.09), ALONG_Y, "talos_orange")])
    joint(f"{p}_5_joint", f"{p}_4_link", f"{p}_5_link", (0, 0, -FOREARM), Z, -120, 120, 3, 20)
    link(f"{p}_5_link", 0.4, [("cyl", (0, 0, 0), (0.028, 0.04))], material="talos_dark")
    joint(f"{p}_6_joint", f"{p}_5_link", f"{p}_6_link", (0, 0, 0), X, -80, 80, 3, 20)
    link(f"{p}_6_link", 0.3, [("cyl", (0, 0, 0), (0.028, 0.05), (0, math.pi / 2, 0))],
         material="talos_dark")
    joint(f"{p}_7_joint", f"{p}_6_link", f"{p}_7_link", (0, 0, 0), Y, -70, 70, 3, 20)
    # The palm: its inner face (towards the other hand) 0.08 m inside the wrist axis.
    link(f"{p}_7_link", 0.8, [("box", (0, -s * 0.04, -0.08), (0.09, 0.08, 0.10))])
    joint(f"gripper_{side}_joint", f"{p}_7_link", f"gripper_{side}_link", (0.045, -s * 0.04, -0.06),
          Y, -60, 0, 2, 10)
    link(f"gripper_{side}_link", 0.2, [("box", (0.01, 0, -0.03), (0.02, 0.04, 0.06))],
         material="talos_dark")
    w(f"  <!-- hand frame: contact point on the palm's inner face; its normal is {'-y' if s > 0 else '+y'} -->")
    joint(f"{side}_hand_joint", f"{p}_7_link", f"{side}_hand_link", (0, -s * 0.08, -0.06), None,
          0, 0, 0, 0, kind="fixed")
    empty(f"{side}_hand_link")
w("</robot>")

here = pathlib.Path(__file__).resolve().parent
(here / "talos_like.urdf").write_text("\n".join(out) + "\n")

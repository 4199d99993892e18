#!/usr/bin/env python3
"""Writes robots/hrp2/hrp2.urdf, the project's own HRP-2-like model, from the published numbers in
shared/hrp2/FACTS.md.

Run `python3 robots/hrp2/generate_urdf.py` from the workspace root. The script computes every
inertia tensor from the primitive (box or cylinder) that carries the link's mass, and prints the
whole-body mass and centre of mass at half-sitting so the budget can be checked by hand; the Rust
test `sim/tests/suite/urdf_model.rs` checks the same totals independently by parsing the file.
No model file from any lab was used: only the numbers (offsets, limits, masses) listed in FACTS.
"""

import math
import sys

HALF_SITTING_LEG = [0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0]
HALF_SITTING_RARM = [0.2618, -0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1]
HALF_SITTING_LARM = [0.2618, 0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1]
WAIST_Z = 0.648702

# ---- primitives -------------------------------------------------------------------------------


def box_inertia(m, sx, sy, sz):
    """Inertia (ixx, iyy, izz) of a solid box of mass m and full sizes sx, sy, sz."""
    return (m * (sy * sy + sz * sz) / 12.0, m * (sx * sx + sz * sz) / 12.0, m * (sx * sx + sy * sy) / 12.0)


def cyl_inertia(m, r, h, axis):
    """Inertia of a solid cylinder of mass m, radius r, length h along `axis` ('x', 'y' or 'z')."""
    a = m * r * r / 2.0
    t = m * (3.0 * r * r + h * h) / 12.0
    return {"x": (a, t, t), "y": (t, a, t), "z": (t, t, a)}[axis]


# Cylinders in URDF are along local z; an rpy turns them onto x or y.
CYL_RPY = {"x": (0.0, math.pi / 2.0, 0.0), "y": (math.pi / 2.0, 0.0, 0.0), "z": (0.0, 0.0, 0.0)}


class Link:
    """A link: mass carried by one primitive at `com`, optional collision (same primitive)."""

    def __init__(self, name, mass, shape, com, collide):
        self.name, self.mass, self.shape, self.com, self.collide = name, mass, shape, com, collide

    def inertia(self):
        kind = self.shape[0]
        if kind == "box":
            return box_inertia(self.mass, *self.shape[1])
        _, r, h, axis = self.shape
        return cyl_inertia(self.mass, r, h, axis)


def mirror(v):
    return (v[0], -v[1], v[2])


# ---- the model (right side; left mirrors y) -----------------------------------------------------
# Mass budget (FACTS, JSK aggregate, approx): BODY 15.0, chest 12.3, head 1.3, arm 6.3, leg 8.6 kg
# sums to 58.4 kg; the waist is trimmed to 14.6 kg so that the robot weighs the published 58 kg.

# Leg, 8.6 kg. Joint offsets from FACTS; the shank slants inwards by the 0.035 m ankle offset.
LEG = [
    # joint suffix, offset from parent joint, axis, lower, upper, vel, effort, link mass, shape, com, collide
    ("JOINT0", (0.0, -0.06, 0.0), "z", -0.7854, 0.5236, 3.54, 86.0,
     0.8, ("cyl", 0.045, 0.06, "z"), (0.0, 0.0, 0.04), False),
    ("JOINT1", (0.0, 0.0, 0.0), "x", -0.6109, 0.3491, 3.81, 175.0,
     1.0, ("box", (0.10, 0.08, 0.08)), (0.0, 0.0, 0.0), False),
    ("JOINT2", (0.0, 0.0, 0.0), "y", -2.1817, 0.7330, 4.42, 151.0,
     3.0, ("cyl", 0.06, 0.20, "z"), (0.0, 0.0, -0.13), True),
    ("JOINT3", (0.0, 0.0, -0.30), "y", -0.0349, 2.6180, 3.98, 168.0,
     2.0, ("cyl", 0.05, 0.18, "z"), (0.0, -0.0175, -0.15), True),
    ("JOINT4", (0.0, -0.035, -0.30), "y", -1.3090, 0.7330, 5.08, 131.0,
     0.6, ("box", (0.08, 0.06, 0.06)), (0.0, 0.0, 0.0), False),
    # Foot: the sole box is 0.230 x 0.131 m, front +0.130 / rear -0.100 from the ankle axis,
    # inner 0.056 / outer 0.075 (FACTS); 0.04 m thick, bottom face 0.105 m below the ankle.
    ("JOINT5", (0.0, 0.0, 0.0), "x", -0.3491, 0.6109, 9.14, 73.0,
     1.2, ("box", (0.230, 0.131, 0.04)), (0.015, -0.0095, -0.085), True),
]

# Arm, 6.3 kg. Shoulder offset from the chest link (FACTS, approx); upper arm and forearm 0.25 m.
ARM = [
    ("JOINT0", (0.008, -0.28, 0.181), "y", -3.1416, 1.0472, 4.17, 160.0,
     0.8, ("cyl", 0.05, 0.08, "y"), (0.0, 0.0, 0.0), False),
    ("JOINT1", (0.0, 0.0, 0.0), "x", -1.6581, 0.1745, 2.42, 100.0,
     0.8, ("box", (0.08, 0.08, 0.08)), (0.0, 0.0, -0.04), False),
    ("JOINT2", (0.0, 0.0, 0.0), "z", -1.6057, 1.6057, 4.16, 48.0,
     1.6, ("cyl", 0.045, 0.17, "z"), (0.0, 0.0, -0.14), True),
    ("JOINT3", (0.0, 0.0, -0.25), "y", -2.3911, 0.0349, 2.24, 108.0,
     1.2, ("cyl", 0.04, 0.17, "z"), (0.0, 0.0, -0.12), True),
    ("JOINT4", (0.0, 0.0, -0.25), "z", -1.6057, 1.6057, 4.73, 13.9,
     0.6, ("cyl", 0.035, 0.04, "z"), (0.0, 0.0, 0.0), False),
    # Hand: a palm box spanning z in [-0.19, -0.07] below the wrist, 0.04 m thick in y.
    ("JOINT5", (0.0, 0.0, 0.0), "y", -1.6057, 1.6057, 3.17, 16.0,
     1.0, ("box", (0.10, 0.04, 0.12)), (0.0, 0.0, -0.13), True),
    # Gripper finger: hinged on the outer side of the palm, closing about x towards it.
    ("JOINT6", (0.0, -0.03, -0.10), "x", -1.0, 1.0, 5.68, 3.0,
     0.3, ("box", (0.03, 0.015, 0.08)), (0.0, 0.0, -0.04), False),
]

# Trunk. Waist box holds the batteries; the chest box the computers (HRP-2's "backpack").
BODY = Link("BODY", 14.6, ("box", (0.22, 0.30, 0.26)), (-0.010, 0.0, 0.22), True)
CHEST = [
    ("CHEST_JOINT0", "BODY", (0.032, 0.0, 0.3507), "z", -0.7854, 0.7854, 4.40, 151.0,
     Link("CHEST_LINK0", 1.3, ("cyl", 0.07, 0.06, "z"), (0.0, 0.0, 0.0), False)),
    ("CHEST_JOINT1", "CHEST_LINK0", (0.0, 0.0, 0.0), "y", -0.0873, 1.0472, 2.40, 278.0,
     Link("CHEST_LINK1", 11.0, ("box", (0.26, 0.36, 0.28)), (-0.035, 0.0, 0.19), True)),
    ("HEAD_JOINT0", "CHEST_LINK1", (-0.007, 0.0, 0.2973), "z", -0.7854, 0.7854, 6.88, 9.6,
     Link("HEAD_LINK0", 0.3, ("cyl", 0.03, 0.04, "z"), (0.0, 0.0, 0.0), False)),
    ("HEAD_JOINT1", "HEAD_LINK0", (0.0, 0.0, 0.0), "y", -0.5236, 0.7854, 6.88, 9.6,
     Link("HEAD_LINK1", 1.0, ("box", (0.16, 0.14, 0.16)), (0.01, 0.0, 0.10), True)),
]

ROLL_YAW = {"x", "z"}


def limb(prefix, table, parent, left):
    """Joints of one limb as tuples (name, parent, offset, axis, lo, hi, vel, eff, Link)."""
    out = []
    for i, (suf, off, axis, lo, hi, vel, eff, m, shape, com, coll) in enumerate(table):
        if left:
            off, com = mirror(off), mirror(com)
            if axis in ROLL_YAW:
                lo, hi = -hi, -lo
        out.append((f"{prefix}_{suf}", parent, off, axis, lo, hi, vel, eff,
                    Link(f"{prefix}_LINK{i}", m, shape, com, coll)))
        parent = f"{prefix}_LINK{i}"
    return out


JOINTS = (limb("RLEG", LEG, "BODY", False) + limb("LLEG", LEG, "BODY", True) + CHEST
          + limb("RARM", ARM, "CHEST_LINK1", False) + limb("LARM", ARM, "CHEST_LINK1", True))

# Fixed frames: (name, parent link, xyz, rpy, comment)
FRAMES = [
    ("RLEG_FT", "RLEG_LINK5", (0.0, 0.0, -0.105), (0.0, 0.0, 0.0), "right ankle F/T sensor, at the sole"),
    ("LLEG_FT", "LLEG_LINK5", (0.0, 0.0, -0.105), (0.0, 0.0, 0.0), "left ankle F/T sensor, at the sole"),
    ("RARM_FT", "RARM_LINK5", (0.005, 0.0, -0.05925), (0.0, 0.0, -math.pi / 2.0), "right wrist F/T sensor"),
    ("LARM_FT", "LARM_LINK5", (0.005, 0.0, -0.05925), (0.0, 0.0, -math.pi / 2.0), "left wrist F/T sensor"),
    ("IMU", "CHEST_LINK1", (-0.13, 0.0, 0.118), (0.0, 0.0, 0.0), "chest IMU"),
    ("RARM_GRASP", "RARM_LINK5", (0.0, 0.02, -0.17), (0.0, 0.0, 0.0), "right grasp frame, on the palm"),
    ("LARM_GRASP", "LARM_LINK5", (0.0, -0.02, -0.17), (0.0, 0.0, 0.0), "left grasp frame, on the palm"),
]

# ---- kinematics for the CoM check ---------------------------------------------------------------


def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    if axis == "x":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def mm(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def half_sitting():
    q = {}
    for side, arm in (("R", HALF_SITTING_RARM), ("L", HALF_SITTING_LARM)):
        for i, v in enumerate(HALF_SITTING_LEG):
            q[f"{side}LEG_JOINT{i}"] = v
        for i, v in enumerate(arm):
            q[f"{side}ARM_JOINT{i}"] = v
    return q


def com_at(q):
    """Whole-body mass and CoM with BODY at (0, 0, WAIST_Z), upright, joints at q."""
    ident = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    pose = {"BODY": ((0.0, 0.0, WAIST_Z), ident)}
    links = [BODY]
    for (name, parent, off, axis, *_rest, link) in JOINTS:
        p, r = pose[parent]
        pj = add(p, mv(r, off))
        rj = mm(r, rot(axis, q.get(name, 0.0)))
        pose[link.name] = (pj, rj)
        links.append(link)
    mass = sum(l.mass for l in links)
    c = [0.0, 0.0, 0.0]
    for l in links:
        p, r = pose[l.name]
        w = add(p, mv(r, l.com))
        for k in range(3):
            c[k] += l.mass * w[k] / mass
    return mass, c, pose


# ---- writer -------------------------------------------------------------------------------------


def f(x):
    s = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def v3(v):
    return " ".join(f(x) for x in v)


def geometry(shape):
    if shape[0] == "box":
        return f'<box size="{v3(shape[1])}"/>'
    return f'<cylinder radius="{f(shape[1])}" length="{f(shape[2])}"/>'


def link_xml(link):
    ixx, iyy, izz = link.inertia()
    rpy = CYL_RPY[link.shape[3]] if link.shape[0] == "cyl" else (0.0, 0.0, 0.0)
    out = [f'  <link name="{link.name}">',
           "    <inertial>",
           f'      <origin xyz="{v3(link.com)}" rpy="0 0 0"/>',
           f'      <mass value="{f(link.mass)}"/>',
           f'      <inertia ixx="{ixx:.6e}" ixy="0" ixz="0" iyy="{iyy:.6e}" iyz="0" izz="{izz:.6e}"/>',
           "    </inertial>",
           "    <visual>",
           f'      <origin xyz="{v3(link.com)}" rpy="{v3(rpy)}"/>',
           f"      <geometry>{geometry(link.shape)}</geometry>",
           "    </visual>"]
    if link.collide:
        out += ["    <collision>",
                f'      <origin xyz="{v3(link.com)}" rpy="{v3(rpy)}"/>',
                f"      <geometry>{geometry(link.shape)}</geometry>",
                "    </collision>"]
    out.append("  </link>")
    return "\n".join(out)


AXIS = {"x": "1 0 0", "y": "0 1 0", "z": "0 0 1"}


def main():
    q = half_sitting()
    mass, com, pose = com_at(q)
    ankle_r = pose["RLEG_LINK5"][0]
    ankle_l = pose["LLEG_LINK5"][0]
    mid = tuple((a + b) / 2 for a, b in zip(ankle_r, ankle_l))
    print(f"mass {mass:.4f} kg; CoM relative to BODY origin at ({0:.0f}, 0, {WAIST_Z}): {com}", file=sys.stderr)
    print(f"ankles {ankle_r} {ankle_l}; CoM - ankle midpoint: x {com[0]-mid[0]:.5f} y {com[1]-mid[1]:.5f}; "
          f"ankle z {ankle_r[2]:.6f}", file=sys.stderr)
    waist_x = -mid[0]
    hs = ", ".join(f"{k}={v}" for k, v in q.items() if v != 0.0)
    head = f"""<?xml version="1.0"?>
<!--
  hrp2.urdf: the haul project's own HRP-2-like humanoid, written from the published numbers in
  shared/hrp2/FACTS.md by robots/hrp2/generate_urdf.py (run it to regenerate; do not hand-edit).
  No lab model file was used.

  Layout: floating base BODY (the waist; the file has no world joint); 30 revolute joints in this
  document order, which is the joint index everywhere in haul:
    RLEG_JOINT0..5, LLEG_JOINT0..5, CHEST_JOINT0..1, HEAD_JOINT0..1, RARM_JOINT0..6, LARM_JOINT0..6
  (JOINT6 of each arm is the gripper finger). Then fixed, massless frames:
    RLEG_FT / LLEG_FT   ankle 6-axis F/T sensors, in LINK5 of each leg, 0.105 m below the ankle,
                        i.e. on the sole plane; axes parallel to the foot.
    RARM_FT / LARM_FT   wrist 6-axis F/T sensors, in LINK5 of each arm at (0.005, 0, -0.05925),
                        rotated -90 deg about z.
    IMU                 chest IMU, in CHEST_LINK1 at (-0.13, 0, 0.118).
    RARM_GRASP / LARM_GRASP
                        grasp frames, in LINK5 of each arm, 0.17 m below the wrist axis and on the
                        palm surface (y = +0.02 m for the right hand, -0.02 m for the left: the palms
                        face inwards). Orientation equals LINK5's. A grasp point on an object is
                        reached when this frame's origin touches it.
  Limits: lower/upper (rad), velocity (rad/s) and effort (N*m) from FACTS; the left side mirrors y and
  swaps the roll (x) and yaw (z) limits. All joint axes are +x, +y or +z on both sides.

  Masses: BODY 14.6, chest 12.3 (CHEST_LINK0 1.3 + CHEST_LINK1 11.0), head 1.3, each arm 6.3, each
  leg 8.6 kg; total {mass:.3f} kg. Each link's mass is carried by one box or cylinder whose solid
  inertia is written below; links marked collide carry the same primitive as collision shape.
  The sole collision box is 0.230 x 0.131 x 0.04 m: front +0.130 / rear -0.100 from the ankle axis,
  inner 0.056 / outer 0.075, bottom face 0.105 m below the ankle.

  Half-sitting pose (rad; joints not listed are 0):
    each leg (0, 0, -0.4538, 0.8727, -0.4189, 0); chest (0, 0); head (0, 0);
    right arm (0.2618, -0.1745, 0, -0.5236, 0, 0, gripper 0.1); left arm (0.2618, 0.1745, 0, -0.5236, 0, 0, 0.1).
  With the waist upright, BODY at height {WAIST_Z} m and feet flat, the ankles are {-waist_x:.5f} m ahead of
  the waist; the CoM is then {com[2]:.4f} m high and {com[0]-mid[0]:.4f} m ahead of the ankle midpoint.
-->
<robot name="hrp2">
"""
    body = [link_xml(BODY)]
    for (name, parent, off, axis, lo, hi, vel, eff, link) in JOINTS:
        body.append(link_xml(link))
        body.append("\n".join([
            f'  <joint name="{name}" type="revolute">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{link.name}"/>',
            f'    <origin xyz="{v3(off)}" rpy="0 0 0"/>',
            f'    <axis xyz="{AXIS[axis]}"/>',
            f'    <limit lower="{f(lo)}" upper="{f(hi)}" velocity="{f(vel)}" effort="{f(eff)}"/>',
            "  </joint>"]))
    for (name, parent, xyz, rpy, comment) in FRAMES:
        body.append("\n".join([
            f"  <!-- {comment} -->",
            f'  <link name="{name}"/>',
            f'  <joint name="{name}_FIXED" type="fixed">',
            f'    <parent link="{parent}"/>',
            f'    <child link="{name}"/>',
            f'    <origin xyz="{v3(xyz)}" rpy="{v3(rpy)}"/>',
            "  </joint>"]))
    text = head + "\n".join(body) + "\n</robot>\n"
    with open("robots/hrp2/hrp2.urdf.tmp", "w") as fh:
        fh.write(text)
    import os
    os.replace("robots/hrp2/hrp2.urdf.tmp", "robots/hrp2/hrp2.urdf")
    _ = hs


if __name__ == "__main__":
    main()

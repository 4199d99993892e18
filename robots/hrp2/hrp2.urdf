<?xml version="1.0"?>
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
  leg 8.6 kg; total 58.000 kg. Each link's mass is carried by one box or cylinder whose solid
  inertia is written below; links marked collide carry the same primitive as collision shape.
  The sole collision box is 0.230 x 0.131 x 0.04 m: front +0.130 / rear -0.100 from the ankle axis,
  inner 0.056 / outer 0.075, bottom face 0.105 m below the ankle.

  Half-sitting pose (rad; joints not listed are 0):
    each leg (0, 0, -0.4538, 0.8727, -0.4189, 0); chest (0, 0); head (0, 0);
    right arm (0.2618, -0.1745, 0, -0.5236, 0, 0, gripper 0.1); left arm (0.2618, 0.1745, 0, -0.5236, 0, 0, 0.1).
  With the waist upright, BODY at height 0.648702 m and feet flat, the ankles are 0.00949 m ahead of
  the waist; the CoM is then 0.8102 m high and 0.0076 m ahead of the ankle midpoint.
-->
<robot name="hrp2">
  <link name="BODY">
    <inertial>
      <origin xyz="-0.01 0 0.22" rpy="0 0 0"/>
      <mass value="14.6"/>
      <inertia ixx="1.917467e-01" ixy="0" ixz="0" iyy="1.411333e-01" iyz="0" izz="1.683867e-01"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.22 0.3 0.26"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.22 0.3 0.26"/></geometry>
    </collision>
  </link>
  <link name="RLEG_LINK0">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="6.450000e-04" ixy="0" ixz="0" iyy="6.450000e-04" iyz="0" izz="8.100000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="RLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="RLEG_LINK0"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7854" upper="0.5236" velocity="3.54" effort="86"/>
  </joint>
  <link name="RLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="1.066667e-03" ixy="0" ixz="0" iyy="1.366667e-03" iyz="0" izz="1.366667e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="RLEG_JOINT1" type="revolute">
    <parent link="RLEG_LINK0"/>
    <child link="RLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6109" upper="0.3491" velocity="3.81" effort="175"/>
  </joint>
  <link name="RLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="1.270000e-02" ixy="0" ixz="0" iyy="1.270000e-02" iyz="0" izz="5.400000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_JOINT2" type="revolute">
    <parent link="RLEG_LINK1"/>
    <child link="RLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1817" upper="0.733" velocity="4.42" effort="151"/>
  </joint>
  <link name="RLEG_LINK3">
    <inertial>
      <origin xyz="0 -0.0175 -0.15" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="6.650000e-03" ixy="0" ixz="0" iyy="6.650000e-03" iyz="0" izz="2.500000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.0175 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.0175 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_JOINT3" type="revolute">
    <parent link="RLEG_LINK2"/>
    <child link="RLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0349" upper="2.618" velocity="3.98" effort="168"/>
  </joint>
  <link name="RLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="3.600000e-04" ixy="0" ixz="0" iyy="5.000000e-04" iyz="0" izz="5.000000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.06"/></geometry>
    </visual>
  </link>
  <joint name="RLEG_JOINT4" type="revolute">
    <parent link="RLEG_LINK3"/>
    <child link="RLEG_LINK4"/>
    <origin xyz="0 -0.035 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.309" upper="0.733" velocity="5.08" effort="131"/>
  </joint>
  <link name="RLEG_LINK5">
    <inertial>
      <origin xyz="0.015 -0.0095 -0.085" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="1.876100e-03" ixy="0" ixz="0" iyy="5.450000e-03" iyz="0" izz="7.006100e-03"/>
    </inertial>
    <visual>
      <origin xyz="0.015 -0.0095 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.23 0.131 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.015 -0.0095 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.23 0.131 0.04"/></geometry>
    </collision>
  </link>
  <joint name="RLEG_JOINT5" type="revolute">
    <parent link="RLEG_LINK4"/>
    <child link="RLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3491" upper="0.6109" velocity="9.14" effort="73"/>
  </joint>
  <link name="LLEG_LINK0">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="6.450000e-04" ixy="0" ixz="0" iyy="6.450000e-04" iyz="0" izz="8.100000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="LLEG_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="LLEG_LINK0"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5236" upper="0.7854" velocity="3.54" effort="86"/>
  </joint>
  <link name="LLEG_LINK1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="1.066667e-03" ixy="0" ixz="0" iyy="1.366667e-03" iyz="0" izz="1.366667e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="LLEG_JOINT1" type="revolute">
    <parent link="LLEG_LINK0"/>
    <child link="LLEG_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3491" upper="0.6109" velocity="3.81" effort="175"/>
  </joint>
  <link name="LLEG_LINK2">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="1.270000e-02" ixy="0" ixz="0" iyy="1.270000e-02" iyz="0" izz="5.400000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_JOINT2" type="revolute">
    <parent link="LLEG_LINK1"/>
    <child link="LLEG_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1817" upper="0.733" velocity="4.42" effort="151"/>
  </joint>
  <link name="LLEG_LINK3">
    <inertial>
      <origin xyz="0 0.0175 -0.15" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="6.650000e-03" ixy="0" ixz="0" iyy="6.650000e-03" iyz="0" izz="2.500000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0175 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.0175 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_JOINT3" type="revolute">
    <parent link="LLEG_LINK2"/>
    <child link="LLEG_LINK3"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0349" upper="2.618" velocity="3.98" effort="168"/>
  </joint>
  <link name="LLEG_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="3.600000e-04" ixy="0" ixz="0" iyy="5.000000e-04" iyz="0" izz="5.000000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.06"/></geometry>
    </visual>
  </link>
  <joint name="LLEG_JOINT4" type="revolute">
    <parent link="LLEG_LINK3"/>
    <child link="LLEG_LINK4"/>
    <origin xyz="0 0.035 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.309" upper="0.733" velocity="5.08" effort="131"/>
  </joint>
  <link name="LLEG_LINK5">
    <inertial>
      <origin xyz="0.015 0.0095 -0.085" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="1.876100e-03" ixy="0" ixz="0" iyy="5.450000e-03" iyz="0" izz="7.006100e-03"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0.0095 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.23 0.131 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.015 0.0095 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.23 0.131 0.04"/></geometry>
    </collision>
  </link>
  <joint name="LLEG_JOINT5" type="revolute">
    <parent link="LLEG_LINK4"/>
    <child link="LLEG_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6109" upper="0.3491" velocity="9.14" effort="73"/>
  </joint>
  <link name="CHEST_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="1.982500e-03" ixy="0" ixz="0" iyy="1.982500e-03" iyz="0" izz="3.185000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.06"/></geometry>
    </visual>
  </link>
  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="BODY"/>
    <child link="CHEST_LINK0"/>
    <origin xyz="0.032 0 0.3507" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7854" upper="0.7854" velocity="4.4" effort="151"/>
  </joint>
  <link name="CHEST_LINK1">
    <inertial>
      <origin xyz="-0.035 0 0.19" rpy="0 0 0"/>
      <mass value="11"/>
      <inertia ixx="1.906667e-01" ixy="0" ixz="0" iyy="1.338333e-01" iyz="0" izz="1.807667e-01"/>
    </inertial>
    <visual>
      <origin xyz="-0.035 0 0.19" rpy="0 0 0"/>
      <geometry><box size="0.26 0.36 0.28"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.035 0 0.19" rpy="0 0 0"/>
      <geometry><box size="0.26 0.36 0.28"/></geometry>
    </collision>
  </link>
  <joint name="CHEST_JOINT1" type="revolute">
    <parent link="CHEST_LINK0"/>
    <child link="CHEST_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0873" upper="1.0472" velocity="2.4" effort="278"/>
  </joint>
  <link name="HEAD_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="1.075000e-04" ixy="0" ixz="0" iyy="1.075000e-04" iyz="0" izz="1.350000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </visual>
  </link>
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="HEAD_LINK0"/>
    <origin xyz="-0.007 0 0.2973" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7854" upper="0.7854" velocity="6.88" effort="9.6"/>
  </joint>
  <link name="HEAD_LINK1">
    <inertial>
      <origin xyz="0.01 0 0.1" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="3.766667e-03" ixy="0" ixz="0" iyy="4.266667e-03" iyz="0" izz="3.766667e-03"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.16 0.14 0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.01 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.16 0.14 0.16"/></geometry>
    </collision>
  </link>
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_LINK0"/>
    <child link="HEAD_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="0.7854" velocity="6.88" effort="9.6"/>
  </joint>
  <link name="RARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="9.266667e-04" ixy="0" ixz="0" iyy="1.000000e-03" iyz="0" izz="9.266667e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </visual>
  </link>
  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="RARM_LINK0"/>
    <origin xyz="0.008 -0.28 0.181" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="1.0472" velocity="4.17" effort="160"/>
  </joint>
  <link name="RARM_LINK1">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="8.533333e-04" ixy="0" ixz="0" iyy="8.533333e-04" iyz="0" izz="8.533333e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_LINK0"/>
    <child link="RARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6581" upper="0.1745" velocity="2.42" effort="100"/>
  </joint>
  <link name="RARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="4.663333e-03" ixy="0" ixz="0" iyy="4.663333e-03" iyz="0" izz="1.620000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_LINK1"/>
    <child link="RARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.16" effort="48"/>
  </joint>
  <link name="RARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="3.370000e-03" ixy="0" ixz="0" iyy="3.370000e-03" iyz="0" izz="9.600000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.17"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_LINK2"/>
    <child link="RARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3911" upper="0.0349" velocity="2.24" effort="108"/>
  </joint>
  <link name="RARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="2.637500e-04" ixy="0" ixz="0" iyy="2.637500e-04" iyz="0" izz="3.675000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </visual>
  </link>
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_LINK3"/>
    <child link="RARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.73" effort="13.9"/>
  </joint>
  <link name="RARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="1.333333e-03" ixy="0" ixz="0" iyy="2.033333e-03" iyz="0" izz="9.666667e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.1 0.04 0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.1 0.04 0.12"/></geometry>
    </collision>
  </link>
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_LINK4"/>
    <child link="RARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6057" upper="1.6057" velocity="3.17" effort="16"/>
  </joint>
  <link name="RARM_LINK6">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="1.656250e-04" ixy="0" ixz="0" iyy="1.825000e-04" iyz="0" izz="2.812500e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.03 0.015 0.08"/></geometry>
    </visual>
  </link>
  <joint name="RARM_JOINT6" type="revolute">
    <parent link="RARM_LINK5"/>
    <child link="RARM_LINK6"/>
    <origin xyz="0 -0.03 -0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="5.68" effort="3"/>
  </joint>
  <link name="LARM_LINK0">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="9.266667e-04" ixy="0" ixz="0" iyy="1.000000e-03" iyz="0" izz="9.266667e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </visual>
  </link>
  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_LINK1"/>
    <child link="LARM_LINK0"/>
    <origin xyz="0.008 0.28 0.181" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="1.0472" velocity="4.17" effort="160"/>
  </joint>
  <link name="LARM_LINK1">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="8.533333e-04" ixy="0" ixz="0" iyy="8.533333e-04" iyz="0" izz="8.533333e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_LINK0"/>
    <child link="LARM_LINK1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1745" upper="1.6581" velocity="2.42" effort="100"/>
  </joint>
  <link name="LARM_LINK2">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="4.663333e-03" ixy="0" ixz="0" iyy="4.663333e-03" iyz="0" izz="1.620000e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_LINK1"/>
    <child link="LARM_LINK2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.16" effort="48"/>
  </joint>
  <link name="LARM_LINK3">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="3.370000e-03" ixy="0" ixz="0" iyy="3.370000e-03" iyz="0" izz="9.600000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.17"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_LINK2"/>
    <child link="LARM_LINK3"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3911" upper="0.0349" velocity="2.24" effort="108"/>
  </joint>
  <link name="LARM_LINK4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="2.637500e-04" ixy="0" ixz="0" iyy="2.637500e-04" iyz="0" izz="3.675000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </visual>
  </link>
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_LINK3"/>
    <child link="LARM_LINK4"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6057" upper="1.6057" velocity="4.73" effort="13.9"/>
  </joint>
  <link name="LARM_LINK5">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="1.333333e-03" ixy="0" ixz="0" iyy="2.033333e-03" iyz="0" izz="9.666667e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.1 0.04 0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.1 0.04 0.12"/></geometry>
    </collision>
  </link>
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_LINK4"/>
    <child link="LARM_LINK5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6057" upper="1.6057" velocity="3.17" effort="16"/>
  </joint>
  <link name="LARM_LINK6">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="1.656250e-04" ixy="0" ixz="0" iyy="1.825000e-04" iyz="0" izz="2.812500e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.03 0.015 0.08"/></geometry>
    </visual>
  </link>
  <joint name="LARM_JOINT6" type="revolute">
    <parent link="LARM_LINK5"/>
    <child link="LARM_LINK6"/>
    <origin xyz="0 0.03 -0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="5.68" effort="3"/>
  </joint>
  <!-- right ankle F/T sensor, at the sole -->
  <link name="RLEG_FT"/>
  <joint name="RLEG_FT_FIXED" type="fixed">
    <parent link="RLEG_LINK5"/>
    <child link="RLEG_FT"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
  </joint>
  <!-- left ankle F/T sensor, at the sole -->
  <link name="LLEG_FT"/>
  <joint name="LLEG_FT_FIXED" type="fixed">
    <parent link="LLEG_LINK5"/>
    <child link="LLEG_FT"/>
    <origin xyz="0 0 -0.105" rpy="0 0 0"/>
  </joint>
  <!-- right wrist F/T sensor -->
  <link name="RARM_FT"/>
  <joint name="RARM_FT_FIXED" type="fixed">
    <parent link="RARM_LINK5"/>
    <child link="RARM_FT"/>
    <origin xyz="0.005 0 -0.05925" rpy="0 0 -1.570796"/>
  </joint>
  <!-- left wrist F/T sensor -->
  <link name="LARM_FT"/>
  <joint name="LARM_FT_FIXED" type="fixed">
    <parent link="LARM_LINK5"/>
    <child link="LARM_FT"/>
    <origin xyz="0.005 0 -0.05925" rpy="0 0 -1.570796"/>
  </joint>
  <!-- chest IMU -->
  <link name="IMU"/>
  <joint name="IMU_FIXED" type="fixed">
    <parent link="CHEST_LINK1"/>
    <child link="IMU"/>
    <origin xyz="-0.13 0 0.118" rpy="0 0 0"/>
  </joint>
  <!-- right grasp frame, on the palm -->
  <link name="RARM_GRASP"/>
  <joint name="RARM_GRASP_FIXED" type="fixed">
    <parent link="RARM_LINK5"/>
    <child link="RARM_GRASP"/>
    <origin xyz="0 0.02 -0.17" rpy="0 0 0"/>
  </joint>
  <!-- left grasp frame, on the palm -->
  <link name="LARM_GRASP"/>
  <joint name="LARM_GRASP_FIXED" type="fixed">
    <parent link="LARM_LINK5"/>
    <child link="LARM_GRASP"/>
    <origin xyz="0 -0.02 -0.17" rpy="0 0 0"/>
  </joint>
</robot>

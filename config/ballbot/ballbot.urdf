<?xml version="1.0"?>
<!--
  CMU ballbot with two 7-DOF arms and lumped Barrett hands, written for Momentum from
  shared/robot/cmu-ballbot-parameters.md.

  Conventions
  - Frames: z up. The robot faces +y (forward); the right arm is at +x, the left arm at -x.
  - Link_Body is the root. Its origin is the ball centre; the body rests on the ball through a
    spherical contact, which URDF cannot express: the ball is a child link on a floating joint.
    The planning model does not use that joint: it builds the ball's translation and rolling
    from config/ballbot/model.pbtxt (ball link name and radius).
  - Where the sources disagree we use the PyBullet description (iamlab-cmu/mrest-pybullet) throughout:
    ball 2.72 kg, 0.0122 kg m^2; body 64.86 kg, COM 0.7025 m above the ball centre,
    ixx = iyy = 10.61648, izz = 0.66440 kg m^2. The planar-model figures (2.437 kg ball, 51.663 kg body)
    predate the 7-DOF arms.
  - Each Barrett hand (3.0 kg palm + 9 x 0.1 kg fingers) is lumped into one 3.9 kg rigid link.
  - The laser, camera and pan-tilt turret (about 0.3 kg together) are one fixed sensor link.
  - Total mass: 102.654 kg.
  - Visual and collision shapes are simple primitives.
-->
<robot name="cmu_ballbot">
  <material name="body_grey"><color rgba="0.6 0.6 0.65 1"/></material>
  <material name="ball_black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="arm_blue"><color rgba="0.2 0.35 0.7 1"/></material>
  <material name="hand_grey"><color rgba="0.3 0.3 0.3 1"/></material>

  <link name="Link_Body">
    <inertial>
      <origin xyz="0 0 0.7025" rpy="0 0 0"/>
      <mass value="64.86"/>
      <inertia ixx="10.61648" ixy="0" ixz="0" iyy="10.61648" iyz="0" izz="0.66440"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.8" rpy="0 0 0"/>
      <geometry><cylinder radius="0.184" length="1.2"/></geometry>
      <material name="body_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.8" rpy="0 0 0"/>
      <geometry><cylinder radius="0.184" length="1.2"/></geometry>
    </collision>
  </link>

  <link name="Link_Ball">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.72"/>
      <inertia ixx="0.0122" ixy="0" ixz="0" iyy="0.0122" iyz="0" izz="0.0122"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.105838"/></geometry>
      <material name="ball_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.105838"/></geometry>
    </collision>
  </link>
  <!-- The ball rolls freely under the body; see the header comment. -->
  <joint name="JBall" type="floating">
    <parent link="Link_Body"/>
    <child link="Link_Ball"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="Link_Sensors">
    <inertial>
      <origin xyz="0 0.05 1.42" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0.05 1.42" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.08"/></geometry>
      <material name="hand_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.05 1.42" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.08"/></geometry>
    </collision>
  </link>
  <joint name="JSensors" type="fixed">
    <parent link="Link_Body"/>
    <child link="Link_Sensors"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Right arm -->
  <link name="RArm0">
    <inertial>
      <origin xyz="-0.00832 0.0 -0.0418" rpy="0 0 0"/>
      <mass value="2.367"/>
      <inertia ixx="0.00366" ixy="0.0" ixz="-0.0000208" iyy="0.00398" iyz="0.0" izz="0.00461"/>
    </inertial>
    <visual>
      <origin xyz="-0.00832 0.0 -0.0418" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.00832 0.0 -0.0418" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="RArm1">
    <inertial>
      <origin xyz="0.0 0.00329 0.0865" rpy="0 0 0"/>
      <mass value="4.181"/>
      <inertia ixx="0.0172" ixy="0.0000173" ixz="0.0" iyy="0.0170" iyz="-0.000935" izz="0.00602"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.00329 0.0865" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.00329 0.0865" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="RArm2">
    <inertial>
      <origin xyz="-0.123 0.000 -0.0507" rpy="0 0 0"/>
      <mass value="1.832"/>
      <inertia ixx="0.00241" ixy="0.0" ixz="-0.000742" iyy="0.00559" iyz="0.0" izz="0.00563"/>
    </inertial>
    <visual>
      <origin xyz="-0.123 0.000 -0.0507" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.123 0.000 -0.0507" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="RArm3">
    <inertial>
      <origin xyz="0.0 -0.00963 0.0773" rpy="0 0 0"/>
      <mass value="1.821"/>
      <inertia ixx="0.00375" ixy="0.0" ixz="0.0" iyy="0.00338" iyz="0.000169" izz="0.00278"/>
    </inertial>
    <visual>
      <origin xyz="0.0 -0.00963 0.0773" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0 -0.00963 0.0773" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="RArm4">
    <inertial>
      <origin xyz="-0.0758 0.0594 -0.0448" rpy="0 0 0"/>
      <mass value="1.105"/>
      <inertia ixx="0.00186" ixy="0.000915" ixz="-0.000456" iyy="0.00276" iyz="0.000276" izz="0.00356"/>
    </inertial>
    <visual>
      <origin xyz="-0.0758 0.0594 -0.0448" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.0758 0.0594 -0.0448" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="RArm5">
    <inertial>
      <origin xyz="-0.00147 0.0 -0.0537" rpy="0 0 0"/>
      <mass value="0.973"/>
      <inertia ixx="0.00106" ixy="0.0" ixz="-0.0000188" iyy="0.00123" iyz="0.0" izz="0.00101"/>
    </inertial>
    <visual>
      <origin xyz="-0.00147 0.0 -0.0537" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.00147 0.0 -0.0537" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="RArm6">
    <inertial>
      <origin xyz="0.0947 0.00543 0.0386" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.00106" ixy="-0.0000831" ixz="-0.000236" iyy="0.00193" iyz="-0.0000139" izz="0.00215"/>
    </inertial>
    <visual>
      <origin xyz="0.0947 0.00543 0.0386" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0947 0.00543 0.0386" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="RArm7">
    <inertial>
      <origin xyz="0.0235 -0.000000178 0.0295" rpy="0 0 0"/>
      <mass value="0.195"/>
      <inertia ixx="0.000257" ixy="0.0" ixz="-0.0000691" iyy="0.000325" iyz="0.0" izz="0.000362"/>
    </inertial>
    <visual>
      <origin xyz="0.0235 -0.000000178 0.0295" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0235 -0.000000178 0.0295" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <joint name="JRA0" type="fixed">
    <parent link="Link_Body"/>
    <child link="RArm0"/>
    <origin xyz="0.12314 -0.00635 1.32915" rpy="-1.57079632679 -1.57079632679 -1.57079632679"/>
  </joint>
  <joint name="JRA1" type="revolute">
    <parent link="RArm0"/>
    <child link="RArm1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JRA2" type="revolute">
    <parent link="RArm1"/>
    <child link="RArm2"/>
    <origin xyz="0.00000 0.05436 0.14900" rpy="-1.5707963705062866 0.0 -0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0349065850399" upper="1.57079632679" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JRA3" type="revolute">
    <parent link="RArm2"/>
    <child link="RArm3"/>
    <origin xyz="-0.17786 0.00000 -0.05436" rpy="3.141592653589793 -1.570796282091413 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JRA4" type="revolute">
    <parent link="RArm3"/>
    <child link="RArm4"/>
    <origin xyz="0.00000 -0.05436 0.08522" rpy="-2.3561944901923457 1.5707962635746238 2.3561944901923457"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.349065850399" upper="2.79252680319" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JRA5" type="revolute">
    <parent link="RArm4"/>
    <child link="RArm5"/>
    <origin xyz="-0.13200 0.07000 -0.05073" rpy="0 1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.82743338823" upper="2.82743338823" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JRA6" type="revolute">
    <parent link="RArm5"/>
    <child link="RArm6"/>
    <origin xyz="-0.04115 0.0 -0.06" rpy="0 1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.49599650171" upper="1.49599650171" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JRA7" type="revolute">
    <parent link="RArm6"/>
    <child link="RArm7"/>
    <origin xyz="0.10750 0.04650 0.041150" rpy="1.57079632679 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.49599650171" upper="1.49599650171" effort="30.0" velocity="3.0"/>
  </joint>
  <link name="R_bh_base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.0052" ixy="0" ixz="0" iyy="0.0052" iyz="0" izz="0.0040"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="hand_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="R_bh_base_joint" type="fixed">
    <parent link="RArm7"/>
    <child link="R_bh_base_link"/>
    <origin xyz="0.055 0 0.04065" rpy="0 1.57079632679 0"/>
  </joint>
  <!-- End-effector point used for reaching. -->
  <link name="toolR"/>
  <joint name="RArm7-toolR" type="fixed">
    <parent link="RArm7"/>
    <child link="toolR"/>
    <origin xyz="0.155 0 0.04065" rpy="0 1.57079632679 0"/>
  </joint>

  <!-- Left arm -->
  <link name="LArm0">
    <inertial>
      <origin xyz="-0.00832 0.0 -0.0418" rpy="0 0 0"/>
      <mass value="2.367"/>
      <inertia ixx="0.00366" ixy="0.0" ixz="-0.0000208" iyy="0.00398" iyz="0.0" izz="0.00461"/>
    </inertial>
    <visual>
      <origin xyz="-0.00832 0.0 -0.0418" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.00832 0.0 -0.0418" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="LArm1">
    <inertial>
      <origin xyz="0.0 0.00329 0.0865" rpy="0 0 0"/>
      <mass value="4.181"/>
      <inertia ixx="0.0172" ixy="0.0000173" ixz="0.0" iyy="0.0170" iyz="-0.000935" izz="0.00602"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.00329 0.0865" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0 0.00329 0.0865" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="LArm2">
    <inertial>
      <origin xyz="-0.123 0.000 -0.0507" rpy="0 0 0"/>
      <mass value="1.832"/>
      <inertia ixx="0.00241" ixy="0.0" ixz="-0.000742" iyy="0.00559" iyz="0.0" izz="0.00563"/>
    </inertial>
    <visual>
      <origin xyz="-0.123 0.000 -0.0507" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.123 0.000 -0.0507" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="LArm3">
    <inertial>
      <origin xyz="0.0 -0.00963 0.0773" rpy="0 0 0"/>
      <mass value="1.821"/>
      <inertia ixx="0.00375" ixy="0.0" ixz="0.0" iyy="0.00338" iyz="0.000169" izz="0.00278"/>
    </inertial>
    <visual>
      <origin xyz="0.0 -0.00963 0.0773" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0 -0.00963 0.0773" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="LArm4">
    <inertial>
      <origin xyz="-0.0758 -0.0594 -0.0448" rpy="0 0 0"/>
      <mass value="1.105"/>
      <inertia ixx="0.00186" ixy="-0.000915" ixz="-0.000456" iyy="0.00276" iyz="-0.000276" izz="0.00356"/>
    </inertial>
    <visual>
      <origin xyz="-0.0758 -0.0594 -0.0448" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.0758 -0.0594 -0.0448" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="LArm5">
    <inertial>
      <origin xyz="-0.00147 0.0 -0.0537" rpy="0 0 0"/>
      <mass value="0.973"/>
      <inertia ixx="0.00106" ixy="0.0" ixz="-0.0000188" iyy="0.00123" iyz="0.0" izz="0.00101"/>
    </inertial>
    <visual>
      <origin xyz="-0.00147 0.0 -0.0537" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.00147 0.0 -0.0537" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="LArm6">
    <inertial>
      <origin xyz="0.0947 0.00543 0.0386" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.00106" ixy="-0.0000831" ixz="-0.000236" iyy="0.00193" iyz="-0.0000139" izz="0.00215"/>
    </inertial>
    <visual>
      <origin xyz="0.0947 0.00543 0.0386" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0947 0.00543 0.0386" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <link name="LArm7">
    <inertial>
      <origin xyz="0.0235 -0.000000178 0.0295" rpy="0 0 0"/>
      <mass value="0.195"/>
      <inertia ixx="0.000257" ixy="0.0" ixz="-0.0000691" iyy="0.000325" iyz="0.0" izz="0.000362"/>
    </inertial>
    <visual>
      <origin xyz="0.0235 -0.000000178 0.0295" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0235 -0.000000178 0.0295" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <joint name="JLA0" type="fixed">
    <parent link="Link_Body"/>
    <child link="LArm0"/>
    <origin xyz="-0.12314 -0.00635 1.32915" rpy="1.57079632679 -1.57079632679 -1.57079632679"/>
  </joint>
  <joint name="JLA1" type="revolute">
    <parent link="LArm0"/>
    <child link="LArm1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JLA2" type="revolute">
    <parent link="LArm1"/>
    <child link="LArm2"/>
    <origin xyz="0.00000 -0.05436 0.14900" rpy="1.5707963705062866 -0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="0.0349065850399" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JLA3" type="revolute">
    <parent link="LArm2"/>
    <child link="LArm3"/>
    <origin xyz="-0.17786 0.00000 -0.05436" rpy="2.0344439357957036 1.5707962290814481 -1.1071487177940917"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JLA4" type="revolute">
    <parent link="LArm3"/>
    <child link="LArm4"/>
    <origin xyz="0.00000 -0.05436 0.08522" rpy="-2.3561944901923457 1.5707962635746238 2.3561944901923457"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.79252680319" upper="0.349065850399" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JLA5" type="revolute">
    <parent link="LArm4"/>
    <child link="LArm5"/>
    <origin xyz="-0.13200 -0.07000 -0.05073" rpy="-1.57079632679 -1.57079632679 -1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.82743338823" upper="2.82743338823" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JLA6" type="revolute">
    <parent link="LArm5"/>
    <child link="LArm6"/>
    <origin xyz="-0.041150 0.0 -0.06000" rpy="0 1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.49599650171" upper="1.49599650171" effort="30.0" velocity="3.0"/>
  </joint>
  <joint name="JLA7" type="revolute">
    <parent link="LArm6"/>
    <child link="LArm7"/>
    <origin xyz="0.10750 0.04650 0.041150" rpy="1.57079632679 0.0 0.0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.49599650171" upper="1.49599650171" effort="30.0" velocity="3.0"/>
  </joint>
  <link name="L_bh_base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.0052" ixy="0" ixz="0" iyy="0.0052" iyz="0" izz="0.0040"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="hand_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="L_bh_base_joint" type="fixed">
    <parent link="LArm7"/>
    <child link="L_bh_base_link"/>
    <origin xyz="0.055 0 0.04065" rpy="0 -1.57079632679 3.14159265359"/>
  </joint>
  <!-- End-effector point used for reaching. -->
  <link name="toolL"/>
  <joint name="LArm7-toolL" type="fixed">
    <parent link="LArm7"/>
    <child link="toolL"/>
    <origin xyz="0.155 0 0.04065" rpy="0 1.57079632679 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!--
  solo12_like: a small electric quadruped with the proportions of the Open
  Dynamic Robot Initiative's Solo 12, written by the actpoly authors from
  published numbers: F. Grimminger et al., "An Open Torque-Controlled Modular
  Robot Architecture for Legged Locomotion Research", IEEE RA-L 5(2), 2020
  (0.16 m upper and lower legs, 2.7 N·m peak joint torque, about 2.5 kg), and
  P.-A. Léziart et al., "Implementation of a Reactive Walking Controller for
  the New Open-Hardware Quadruped Solo-12", ICRA 2021. The hip positions and
  the lateral offsets below are approximate, not the CAD model's.
  A design unlike HyQ's: every HAA turns about +x, HFE sits beside HAA
  (lateral offset, no vertical one) and the knee and foot are offset
  sideways, so the leg plane does not contain the HAA axis.
-->
<robot name="solo12_like">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.0025" iyy="0.012" izz="0.014" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="FL_SHOULDER">
    <inertial>
      <origin xyz="0.02 0.012 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="9e-05" iyy="0.0002" izz="0.00015" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="FL_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="FL_SHOULDER"/>
    <origin xyz="0.1946 0.0875 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.2" effort="2.7" velocity="30"/>
  </joint>
  <link name="FL_UPPER_LEG">
    <inertial>
      <origin xyz="0 0.016 -0.078" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004" iyy="0.0004" izz="2e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="FL_HFE" type="revolute">
    <parent link="FL_SHOULDER"/>
    <child link="FL_UPPER_LEG"/>
    <origin xyz="0 0.014 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="2.7" velocity="30"/>
  </joint>
  <link name="FL_LOWER_LEG">
    <inertial>
      <origin xyz="0 0.008 -0.08" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="2e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="FL_KFE" type="revolute">
    <parent link="FL_UPPER_LEG"/>
    <child link="FL_LOWER_LEG"/>
    <origin xyz="0 0.03745 -0.16" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="-0.1" effort="2.7" velocity="30"/>
  </joint>
  <link name="FL_FOOT"/>
  <joint name="FL_ANKLE" type="fixed">
    <parent link="FL_LOWER_LEG"/>
    <child link="FL_FOOT"/>
    <origin xyz="0 0.008 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="FR_SHOULDER">
    <inertial>
      <origin xyz="0.02 -0.012 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="9e-05" iyy="0.0002" izz="0.00015" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="FR_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="FR_SHOULDER"/>
    <origin xyz="0.1946 -0.0875 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.2" effort="2.7" velocity="30"/>
  </joint>
  <link name="FR_UPPER_LEG">
    <inertial>
      <origin xyz="0 -0.016 -0.078" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004" iyy="0.0004" izz="2e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="FR_HFE" type="revolute">
    <parent link="FR_SHOULDER"/>
    <child link="FR_UPPER_LEG"/>
    <origin xyz="0 -0.014 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="2.7" velocity="30"/>
  </joint>
  <link name="FR_LOWER_LEG">
    <inertial>
      <origin xyz="0 -0.008 -0.08" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="2e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="FR_KFE" type="revolute">
    <parent link="FR_UPPER_LEG"/>
    <child link="FR_LOWER_LEG"/>
    <origin xyz="0 -0.03745 -0.16" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="-0.1" effort="2.7" velocity="30"/>
  </joint>
  <link name="FR_FOOT"/>
  <joint name="FR_ANKLE" type="fixed">
    <parent link="FR_LOWER_LEG"/>
    <child link="FR_FOOT"/>
    <origin xyz="0 -0.008 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="HL_SHOULDER">
    <inertial>
      <origin xyz="-0.02 0.012 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="9e-05" iyy="0.0002" izz="0.00015" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="HL_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="HL_SHOULDER"/>
    <origin xyz="-0.1946 0.0875 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.2" effort="2.7" velocity="30"/>
  </joint>
  <link name="HL_UPPER_LEG">
    <inertial>
      <origin xyz="0 0.016 -0.078" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004" iyy="0.0004" izz="2e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="HL_HFE" type="revolute">
    <parent link="HL_SHOULDER"/>
    <child link="HL_UPPER_LEG"/>
    <origin xyz="0 0.014 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="2.7" velocity="30"/>
  </joint>
  <link name="HL_LOWER_LEG">
    <inertial>
      <origin xyz="0 0.008 -0.08" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="2e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="HL_KFE" type="revolute">
    <parent link="HL_UPPER_LEG"/>
    <child link="HL_LOWER_LEG"/>
    <origin xyz="0 0.03745 -0.16" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.1" upper="3.0" effort="2.7" velocity="30"/>
  </joint>
  <link name="HL_FOOT"/>
  <joint name="HL_ANKLE" type="fixed">
    <parent link="HL_LOWER_LEG"/>
    <child link="HL_FOOT"/>
    <origin xyz="0 0.008 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="HR_SHOULDER">
    <inertial>
      <origin xyz="-0.02 -0.012 0" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="9e-05" iyy="0.0002" izz="0.00015" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="HR_HAA" type="revolute">
    <parent link="base_link"/>
    <child link="HR_SHOULDER"/>
    <origin xyz="-0.1946 -0.0875 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.2" effort="2.7" velocity="30"/>
  </joint>
  <link name="HR_UPPER_LEG">
    <inertial>
      <origin xyz="0 -0.016 -0.078" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0004" iyy="0.0004" izz="2e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="HR_HFE" type="revolute">
    <parent link="HR_SHOULDER"/>
    <child link="HR_UPPER_LEG"/>
    <origin xyz="0 -0.014 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.7" upper="1.7" effort="2.7" velocity="30"/>
  </joint>
  <link name="HR_LOWER_LEG">
    <inertial>
      <origin xyz="0 -0.008 -0.08" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="0.0001" iyy="0.0001" izz="2e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="HR_KFE" type="revolute">
    <parent link="HR_UPPER_LEG"/>
    <child link="HR_LOWER_LEG"/>
    <origin xyz="0 -0.03745 -0.16" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.1" upper="3.0" effort="2.7" velocity="30"/>
  </joint>
  <link name="HR_FOOT"/>
  <joint name="HR_ANKLE" type="fixed">
    <parent link="HR_LOWER_LEG"/>
    <child link="HR_FOOT"/>
    <origin xyz="0 -0.008 -0.16" rpy="0 0 0"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!--
  HyQ (IIT), written by the actpoly authors from published numbers:
  C. Semini et al., "Design of HyQ - a hydraulically and electrically actuated
  quadruped robot", Proc. IMechE Part I, 225(6), 2011; and the stance of
  R. Orsolino et al., "Application of Wrench-Based Feasibility Analysis to the
  Online Trajectory Optimization of Legged Robots", IEEE RA-L 3(4), 2018.
  Geometry (m): HAA axes at (±0.3735, ±0.207, 0) from the base origin, HAA→HFE
  0.08 along the leg, upper leg 0.35, lower leg 0.341. Joint ranges (rad) as
  in actpoly's analytic HyQLeg (legs/hyq.h); efforts 50/100/100 N·m, the seed
  paper's torque limits. The kinematics match HyQLeg exactly (tested to 1e-12).
  Link masses (kg) are rounded approximations of the order of IIT's public
  model (hip 2.9, upper leg 2.6, lower leg 0.9, centres of mass on the leg
  axis), with the trunk making the published total of 85 kg; use them for
  leg-gravity torques of that order, not for identification.
-->
<robot name="hyq">
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="59.4"/>
      <inertia ixx="1.2" iyy="5.5" izz="6.0" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="lf_hipassembly">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.012" iyy="0.012" izz="0.006" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="lf_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="lf_hipassembly"/>
    <origin xyz="0.3735 0.207 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.2217" upper="0.4363" effort="50" velocity="12"/>
  </joint>
  <link name="lf_upperleg">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="lf_hfe_joint" type="revolute">
    <parent link="lf_hipassembly"/>
    <child link="lf_upperleg"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8727" upper="1.2217" effort="100" velocity="12"/>
  </joint>
  <link name="lf_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.0008" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="lf_kfe_joint" type="revolute">
    <parent link="lf_upperleg"/>
    <child link="lf_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4435" upper="-0.3491" effort="100" velocity="12"/>
  </joint>
  <link name="lf_foot"/>
  <joint name="lf_foot_joint" type="fixed">
    <parent link="lf_lowerleg"/>
    <child link="lf_foot"/>
    <origin xyz="0 0 -0.341" rpy="0 0 0"/>
  </joint>
  <link name="rf_hipassembly">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.012" iyy="0.012" izz="0.006" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="rf_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="rf_hipassembly"/>
    <origin xyz="0.3735 -0.207 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2217" upper="0.4363" effort="50" velocity="12"/>
  </joint>
  <link name="rf_upperleg">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="rf_hfe_joint" type="revolute">
    <parent link="rf_hipassembly"/>
    <child link="rf_upperleg"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8727" upper="1.2217" effort="100" velocity="12"/>
  </joint>
  <link name="rf_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.0008" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="rf_kfe_joint" type="revolute">
    <parent link="rf_upperleg"/>
    <child link="rf_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4435" upper="-0.3491" effort="100" velocity="12"/>
  </joint>
  <link name="rf_foot"/>
  <joint name="rf_foot_joint" type="fixed">
    <parent link="rf_lowerleg"/>
    <child link="rf_foot"/>
    <origin xyz="0 0 -0.341" rpy="0 0 0"/>
  </joint>
  <link name="lh_hipassembly">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.012" iyy="0.012" izz="0.006" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="lh_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="lh_hipassembly"/>
    <origin xyz="-0.3735 0.207 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.2217" upper="0.4363" effort="50" velocity="12"/>
  </joint>
  <link name="lh_upperleg">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="lh_hfe_joint" type="revolute">
    <parent link="lh_hipassembly"/>
    <child link="lh_upperleg"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217" upper="0.8727" effort="100" velocity="12"/>
  </joint>
  <link name="lh_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.0008" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="lh_kfe_joint" type="revolute">
    <parent link="lh_upperleg"/>
    <child link="lh_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.3491" upper="2.4435" effort="100" velocity="12"/>
  </joint>
  <link name="lh_foot"/>
  <joint name="lh_foot_joint" type="fixed">
    <parent link="lh_lowerleg"/>
    <child link="lh_foot"/>
    <origin xyz="0 0 -0.341" rpy="0 0 0"/>
  </joint>
  <link name="rh_hipassembly">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="2.9"/>
      <inertia ixx="0.012" iyy="0.012" izz="0.006" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="rh_haa_joint" type="revolute">
    <parent link="trunk"/>
    <child link="rh_hipassembly"/>
    <origin xyz="-0.3735 -0.207 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2217" upper="0.4363" effort="50" velocity="12"/>
  </joint>
  <link name="rh_upperleg">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="rh_hfe_joint" type="revolute">
    <parent link="rh_hipassembly"/>
    <child link="rh_upperleg"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2217" upper="0.8727" effort="100" velocity="12"/>
  </joint>
  <link name="rh_lowerleg">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.0008" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="rh_kfe_joint" type="revolute">
    <parent link="rh_upperleg"/>
    <child link="rh_lowerleg"/>
    <origin xyz="0 0 -0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.3491" upper="2.4435" effort="100" velocity="12"/>
  </joint>
  <link name="rh_foot"/>
  <joint name="rh_foot_joint" type="fixed">
    <parent link="rh_lowerleg"/>
    <child link="rh_foot"/>
    <origin xyz="0 0 -0.341" rpy="0 0 0"/>
  </joint>
</robot>

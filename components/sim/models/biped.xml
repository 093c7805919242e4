<!-- Footfall's simulated biped: the contract is docs/robot_model.md (masses, frames, joint
     order, limits, sensors, contact parameters); tests/sim/test_biped_model.cpp checks it.
     The scene builder (scene_builder.cpp) adds the floor and a scenario's terrain before
     </worldbody> and places the robot by setting qpos; this file alone is the robot. -->
<mujoco model="footfall_biped">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" integrator="Euler" gravity="0 0 -9.81"/>
  <!-- MuJoCo 2.2.2 does not grow the constraint buffers: set them explicitly. -->
  <size njmax="600" nconmax="150"/>

  <default>
    <joint armature="0.05" damping="0.5" limited="true"/>
    <!-- Robot geoms: group 1, contype 2 / conaffinity 1; terrain: group 0, contype 1 /
         conaffinity 2 (so a ray cast with group 0 alone sees only terrain), so the
         robot touches the terrain but neither itself nor terrain touches terrain. -->
    <geom group="1" contype="2" conaffinity="1" condim="3" friction="1 0.005 0.0001"
          solref="0.02 1" solimp="0.9 0.95 0.001"/>
    <motor ctrllimited="true"/>
    <default class="terrain">
      <geom group="0" contype="1" conaffinity="2" condim="3" friction="1 0.005 0.0001"
            solref="0.02 1" solimp="0.9 0.95 0.001" rgba="0.6 0.6 0.55 1"/>
    </default>
  </default>

  <worldbody>
    <!-- Origin midway between the hip centres; the torso's CoM is 0.10 m above it. The
         scene builder overwrites the free joint's pose with the scenario's start. -->
    <body name="pelvis" pos="0 0 0.768">
      <freejoint name="root"/>
      <inertial pos="0 0 0.10" mass="26.0" diaginertia="0.54 0.433 0.28"/>
      <geom name="torso" type="box" pos="0 0 0.20" size="0.10 0.15 0.25" rgba="0.3 0.4 0.6 1"/>
      <site name="imu" pos="0 0 0"/>
      <!-- Head camera mount (Kinect Azure on the head, as in the paper): the site frame IS
           the optical frame (x right, y down, z forward), 45 deg down from the horizon. -->
      <site name="head_camera" pos="0.10 0 0.50" xyaxes="0 -1 0 -0.70710678 0 -0.70710678"/>

      <body name="left_hip_yaw_link" pos="0 0.10 0">
        <joint name="left_hip_yaw" axis="0 0 1" range="-0.8 0.8"/>
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
        <body name="left_hip_roll_link" pos="0 0 0">
          <joint name="left_hip_roll" axis="1 0 0" range="-0.6 0.6"/>
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
          <body name="left_thigh" pos="0 0 0">
            <joint name="left_hip_pitch" axis="0 1 0" range="-1.8 1.0"/>
            <inertial pos="0 0 -0.20" mass="2.0" diaginertia="0.0267 0.0267 0.002"/>
            <geom name="left_thigh_geom" type="capsule" fromto="0 0 -0.06 0 0 -0.34" size="0.05"/>
            <body name="left_shank" pos="0 0 -0.40">
              <joint name="left_knee" axis="0 1 0" range="0 2.4"/>
              <inertial pos="0 0 -0.20" mass="1.2" diaginertia="0.016 0.016 0.0012"/>
              <geom name="left_shank_geom" type="capsule" fromto="0 0 -0.06 0 0 -0.34" size="0.04"/>
              <body name="left_ankle_link" pos="0 0 -0.40">
                <joint name="left_ankle_pitch" axis="0 1 0" range="-1.2 1.0"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0003 0.0003 0.0003"/>
                <body name="left_foot" pos="0 0 0">
                  <joint name="left_ankle_roll" axis="1 0 0" range="-0.6 0.6"/>
                  <inertial pos="0 0 -0.035" mass="0.6" diaginertia="0.000765 0.00247 0.00314"/>
                  <geom name="left_foot_geom" type="box" pos="0 0 -0.035" size="0.11 0.06 0.015"
                        rgba="0.2 0.2 0.2 1"/>
                  <site name="left_ankle_ft" pos="0 0 0"/>
                  <site name="left_sole" pos="0 0 -0.05"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <body name="right_hip_yaw_link" pos="0 -0.10 0">
        <joint name="right_hip_yaw" axis="0 0 1" range="-0.8 0.8"/>
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
        <body name="right_hip_roll_link" pos="0 0 0">
          <joint name="right_hip_roll" axis="1 0 0" range="-0.6 0.6"/>
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.0005 0.0005 0.0005"/>
          <body name="right_thigh" pos="0 0 0">
            <joint name="right_hip_pitch" axis="0 1 0" range="-1.8 1.0"/>
            <inertial pos="0 0 -0.20" mass="2.0" diaginertia="0.0267 0.0267 0.002"/>
            <geom name="right_thigh_geom" type="capsule" fromto="0 0 -0.06 0 0 -0.34" size="0.05"/>
            <body name="right_shank" pos="0 0 -0.40">
              <joint name="right_knee" axis="0 1 0" range="0 2.4"/>
              <inertial pos="0 0 -0.20" mass="1.2" diaginertia="0.016 0.016 0.0012"/>
              <geom name="right_shank_geom" type="capsule" fromto="0 0 -0.06 0 0 -0.34" size="0.04"/>
              <body name="right_ankle_link" pos="0 0 -0.40">
                <joint name="right_ankle_pitch" axis="0 1 0" range="-1.2 1.0"/>
                <inertial pos="0 0 0" mass="0.2" diaginertia="0.0003 0.0003 0.0003"/>
                <body name="right_foot" pos="0 0 0">
                  <joint name="right_ankle_roll" axis="1 0 0" range="-0.6 0.6"/>
                  <inertial pos="0 0 -0.035" mass="0.6" diaginertia="0.000765 0.00247 0.00314"/>
                  <geom name="right_foot_geom" type="box" pos="0 0 -0.035" size="0.11 0.06 0.015"
                        rgba="0.2 0.2 0.2 1"/>
                  <site name="right_ankle_ft" pos="0 0 0"/>
                  <site name="right_sole" pos="0 0 -0.05"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Torque motors; the PD servo (robot_model.md "Servos") runs in SimRobot every step and
       its output is clamped to these limits. Order = the joint order of RobotState. -->
  <actuator>
    <motor name="left_hip_yaw"      joint="left_hip_yaw"      ctrlrange="-60 60"/>
    <motor name="left_hip_roll"     joint="left_hip_roll"     ctrlrange="-150 150"/>
    <motor name="left_hip_pitch"    joint="left_hip_pitch"    ctrlrange="-150 150"/>
    <motor name="left_knee"         joint="left_knee"         ctrlrange="-200 200"/>
    <motor name="left_ankle_pitch"  joint="left_ankle_pitch"  ctrlrange="-100 100"/>
    <motor name="left_ankle_roll"   joint="left_ankle_roll"   ctrlrange="-60 60"/>
    <motor name="right_hip_yaw"     joint="right_hip_yaw"     ctrlrange="-60 60"/>
    <motor name="right_hip_roll"    joint="right_hip_roll"    ctrlrange="-150 150"/>
    <motor name="right_hip_pitch"   joint="right_hip_pitch"   ctrlrange="-150 150"/>
    <motor name="right_knee"        joint="right_knee"        ctrlrange="-200 200"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch" ctrlrange="-100 100"/>
    <motor name="right_ankle_roll"  joint="right_ankle_roll"  ctrlrange="-60 60"/>
  </actuator>

  <sensor>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
    <force name="left_ankle_force" site="left_ankle_ft"/>
    <torque name="left_ankle_torque" site="left_ankle_ft"/>
    <force name="right_ankle_force" site="right_ankle_ft"/>
    <torque name="right_ankle_torque" site="right_ankle_ft"/>
  </sensor>
</mujoco>

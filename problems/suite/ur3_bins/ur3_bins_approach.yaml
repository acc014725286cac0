# SPDX-License-Identifier: BSD-3-Clause
# ur3_bins.yaml with approach, retreat, lift and set-down motions (docs/problem-format.md, "Approach, retreat and
# lift"): the jaw comes down 0.03-0.06 m along its x axis (the approach, its reverse the retreat); the cube is
# lifted 0.05 m out of and set down 0.05 m into each bin. Everything else is ur3_bins.yaml's; measured against it in
# problems/suite/README.md ("Approach motions").
# Suite: a UR3 with its fixed jaw (HPP's "ur3-spheres" robot of example-robot-data, shared data) standing on a
# table moves a 0.04 m cube from one bin to another. The bins (0.16 x 0.16 m inside, walls 0.08 m high) are on
# either side of the robot, within the UR3's 0.5 m reach; the cube is taken from above, the jaw turned about the
# vertical. Gripper frame: tool0 * (0 0 0.055, quaternion w x y z = 0.5 -0.5 -0.5 -0.5) as in ur3_gripper.srdf.
name: ur3_bins_approach

packages:
  example-robot-data: ${OMPL_MANIP_SHARED_DATA}/robots/ur3_gripper

robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur3_gripper/robots/ur_description/urdf/ur3_gripper.urdf
  srdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur3_gripper/robots/ur_description/srdf/ur3_gripper.srdf
  group: {base_link: base_link, tip_link: tool0}
  gripper:
    offset: {xyz: [0, 0, 0.055], quat: [0.5, -0.5, -0.5, -0.5]}
    links: [tool0]

object:
  name: cube
  shapes:
    - box: [0.04, 0.04, 0.04]

scene:
  - name: table                      # top at z = 0
    pose: {xyz: [0, 0, -0.02]}
    shapes: [{box: [1.2, 1.2, 0.04]}]
  - name: bin_a                      # inside x in [0.17, 0.33], y in [0.17, 0.33]
    pose: {xyz: [0.25, 0.25, 0]}
    shapes: &bin
      - box: [0.18, 0.18, 0.01]      # bottom, top at z = 0.01
        origin: {xyz: [0, 0, 0.005]}
      - box: [0.01, 0.18, 0.08]
        origin: {xyz: [0.085, 0, 0.04]}
      - box: [0.01, 0.18, 0.08]
        origin: {xyz: [-0.085, 0, 0.04]}
      - box: [0.16, 0.01, 0.08]
        origin: {xyz: [0, 0.085, 0.04]}
      - box: [0.16, 0.01, 0.08]
        origin: {xyz: [0, -0.085, 0.04]}
  - name: bin_b
    pose: {xyz: [0.25, -0.25, 0]}
    shapes: *bin

grasps:
  # Pose of the gripper frame in the cube frame: approach from above (gripper x = -z), fingers on the cube's x
  # faces, the frame 0.01 m under the top face; turned about the vertical.
  - name: top
    base: {xyz: [0, 0, 0.01], quat: [0.5, 0.5, 0.5, -0.5]}
    params:
      - {name: yaw, rotate: x, interval: [-3.14159265358979, 3.14159265358979]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}

placements:
  - name: bin_a
    support: {xyz: [0.25, 0.25, 0.01]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: bin_a
    lift: {distance: 0.05}
  - name: bin_b
    support: {xyz: [0.25, -0.25, 0.01]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: bin_b
    lift: {distance: 0.05}

start:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: bin_a, x: 0.02, y: 0.01, theta: 0.4}
goal:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: bin_b, x: -0.02, y: 0.0, theta: -0.3}

planner:
  time_limit: 60
  seed: 1

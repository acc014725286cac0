# SPDX-License-Identifier: BSD-3-Clause
# Suite, infeasible: the UR3 of ur3_bins must put the cube on a side table whose nearest point is 1.1 m from the
# robot; the UR3 reaches less than that. A closed-form bound proves it: the gripper frame is at most 0.9014 m from
# the shoulder (the sum of the lengths of the joint origins from the shoulder to tool0, plus the 0.055 m gripper
# offset), the cube's centre at most 0.01 m from the gripper frame, and every goal placement's centre is more than
# 1.0 m from the shoulder (tests/scenes/test_suite.cpp computes both from the model). The planner must end without
# a solution.
name: ur3_out_of_reach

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
  - name: table                      # top at z = 0, around the robot
    pose: {xyz: [0, 0, -0.02]}
    shapes: [{box: [0.8, 0.8, 0.04]}]
  - name: side_table                 # top at z = 0, x in [1.1, 1.5]
    pose: {xyz: [1.3, 0, -0.02]}
    shapes: [{box: [0.4, 0.6, 0.04]}]

grasps:
  - name: top                        # as in ur3_bins
    base: {xyz: [0, 0, 0.01], quat: [0.5, 0.5, 0.5, -0.5]}
    params:
      - {name: yaw, rotate: x, interval: [-3.14159265358979, 3.14159265358979]}

placements:
  - name: table
    support: {xyz: [0.3, 0.1, 0]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table
  - name: side_table
    support: {xyz: [1.3, 0, 0]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.15, 0.15]
    y: [-0.2, 0.2]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: side_table

start:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: table, x: 0.0, y: 0.0, theta: 0.0}
goal:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: side_table, x: 0.0, y: 0.0, theta: 0.0}

planner:
  time_limit: 60
  seed: 1

# SPDX-License-Identifier: BSD-3-Clause
# mobile_far_tables.yaml with approach, retreat, lift and set-down motions (docs/problem-format.md, "Approach,
# retreat and lift"): the hand comes down 0.03-0.06 m along the gripper's x axis; the carton is lifted 0.05 m off
# each table. Everything else is mobile_far_tables.yaml's; measured against it in problems/suite/README.md
# ("Approach motions").
# Suite: a mobile manipulator made of the shared UR5 (example-robot-data's URDF, used as is) on a planar base
# (x, y, theta: the SRDF virtual joint of ../common/mobile_ur5.srdf) carrying a 0.6 x 0.5 m cart (a tool under
# base_link; the arm's base at 0.45 m) moves a carton between two tables 4 m apart, around a pillar between them.
# 9 DOF. The base's URDF-less planar joint is unbounded: joint_limits keep it in the room.
name: mobile_far_tables_approach

packages:
  example-robot-data: ${OMPL_MANIP_SHARED_DATA}/robots/ur5

robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf
  srdf:
    - ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/srdf/ur5_gripper.srdf
    - ../common/mobile_ur5.srdf
  base_pose: {xyz: [0, 0, 0.45]}     # the plane of the virtual joint: base_link 0.45 m above the floor
  tools:
    - name: cart                     # x in [-0.45, 0.15] of base_link, 0.02 m above the floor
      parent: base_link
      shapes:
        - box: [0.6, 0.5, 0.42]
          origin: {xyz: [-0.15, 0, -0.22]}
  joint_limits:
    base/x: [-2.5, 2.5]
    base/y: [-1.5, 1.5]
    base/theta: [-6.2831853071796, 6.2831853071796]
  group: {srdf_group: mobile_arm}    # base/x, base/y, base/theta, then the arm from base_link to tool0
  gripper:
    offset: {xyz: [0, 0, 0.055], quat: [0.5, -0.5, -0.5, -0.5]}
    links: [tool0]

object:
  name: carton
  shapes:
    - box: [0.04, 0.04, 0.1]

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.01]}
    shapes: [{box: [6, 4, 0.02]}]
  - name: table_a                    # top 0.6 x 0.6 m at z = 0.4
    pose: {xyz: [-2.0, 0, 0.2]}
    shapes: [{box: [0.6, 0.6, 0.4]}]
  - name: table_b
    pose: {xyz: [2.0, 0, 0.2]}
    shapes: [{box: [0.6, 0.6, 0.4]}]
  - name: pillar
    pose: {xyz: [0, 0, 0.75]}
    shapes: [{box: [0.5, 0.5, 1.5]}]

grasps:
  - name: top                        # from above, fingers on the carton's x faces, frame 0.02 m under its top
    base: {xyz: [0, 0, 0.03], quat: [0.5, 0.5, 0.5, -0.5]}
    params:
      - {name: yaw, rotate: x, interval: [-3.14159265358979, 3.14159265358979]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}

placements:
  - name: table_a
    support: {xyz: [-2.0, 0, 0.4]}
    stable: {xyz: [0, 0, 0.05]}
    x: [-0.1, 0.1]
    y: [-0.1, 0.1]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table_a
    lift: {distance: 0.05}
  - name: table_b
    support: {xyz: [2.0, 0, 0.4]}
    stable: {xyz: [0, 0, 0.05]}
    x: [-0.1, 0.1]
    y: [-0.1, 0.1]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table_b
    lift: {distance: 0.05}

start:
  robot: [-1.2, 0, 3.14159265358979, 0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: table_a, x: 0.05, y: -0.03, theta: 0.5}
goal:
  robot: [1.2, 0, 0, 0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: table_b, x: 0.0, y: 0.05, theta: -0.2}

planner:
  time_limit: 60
  seed: 1

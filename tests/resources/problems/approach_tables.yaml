# SPDX-License-Identifier: BSD-3-Clause
# Approach test c): a table-to-table move with an approach from above and a lift on both tables.
# The arm of ../urdf/approach_arm.urdf moves a 0.04 x 0.04 x 0.08 m box from one end of a table to the other
# (0.6 m apart): the gripper comes down 0.03 to 0.08 m along its z axis onto the box (`top`: from above, fingers
# on its x faces, turned by `yaw` about the vertical), the box is lifted by 0.04 m, carried, set down from 0.04 m
# above, and the gripper retreats the way it came (the approach reversed).
name: approach_tables
robot:
  urdf: ../urdf/approach_arm.urdf
  group: {base_link: base_link, tip_link: hand}
  gripper:
    offset: {xyz: [0, 0, 0.07]}
object:
  name: box
  shapes:
    - {box: [0.04, 0.04, 0.08]}
scene:
  - name: table
    pose: {xyz: [0.5, 0, 0.1]}
    shapes:
      - {box: [0.6, 1.2, 0.2]}
grasps:
  - name: top
    base: {xyz: [0, 0, 0.015], quat: [0, 0.707106781186548, 0.707106781186548, 0]}
    params:
      - {name: yaw, rotate: z, interval: [-3.14159265358979, 3.14159265358979]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}
placements:
  - name: table_a
    support: {xyz: [0.5, -0.3, 0.2]}
    stable: {xyz: [0, 0, 0.04]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table
    lift: {distance: 0.04}
  - name: table_b
    support: {xyz: [0.5, 0.3, 0.2]}
    stable: {xyz: [0, 0, 0.04]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table
    lift: {distance: 0.04}
start:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: table_a, x: 0.02, y: -0.01, theta: 0.5}
goal:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: table_b, x: -0.02, y: 0.03, theta: -0.7}
planner:
  time_limit: 30
  seed: 1

# SPDX-License-Identifier: BSD-3-Clause
# Approach test a): a box standing between two walls, whose only free approach is from above.
# The 6-DOF arm of ../urdf/approach_arm.urdf (parallel-jaw hand, fingers 0.08 m apart) takes a 0.04 x 0.04 x
# 0.08 m box standing between two walls (inner faces 0.045 m from its centre, 0.12 m high, along x) on a table
# and puts it on the open part of the table. The grasp class `pinch` holds the box from above, the fingers on its
# x faces (closing along the walls), the gripper frame 0.015 m above its centre, tilted by `tilt` about the walls'
# direction. Its approach comes along the gripper's z axis for 0.04 to 0.08 m: between the walls only a nearly
# vertical one is free, while the grasp itself is collision-free for larger tilts too
# (tests/planners/test_approach_motions.cpp checks both, and plans this problem).
name: approach_walls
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
  - name: walls
    shapes:
      - box: [0.3, 0.02, 0.15]
        origin: {xyz: [0.5, -0.355, 0.275]}
      - box: [0.3, 0.02, 0.15]
        origin: {xyz: [0.5, -0.245, 0.275]}
grasps:
  - name: pinch
    base: {xyz: [0, 0, 0.015], quat: [0, 0.707106781186548, 0.707106781186548, 0]}
    params:
      - {name: tilt, rotate: y, interval: [-0.7, 0.7]}
    approach: {direction: [0, 0, 1], min: 0.04, max: 0.08}
placements:
  - name: between_walls
    support: {xyz: [0.5, -0.3, 0.2]}
    stable: {xyz: [0, 0, 0.04]}
    x: [-0.03, 0.03]
    y: [0, 0]
    theta: [-0.2, 0.2]
    clearance: 0.002
    support_body: table
    lift: {distance: 0.05}
  - name: open_table
    support: {xyz: [0.5, 0.3, 0.2]}
    stable: {xyz: [0, 0, 0.04]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table
    lift: {distance: 0.03}
start:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: between_walls, x: 0, y: 0, theta: 0}
goal:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: open_table, x: 0, y: 0, theta: 1.0}
planner:
  time_limit: 30
  seed: 1

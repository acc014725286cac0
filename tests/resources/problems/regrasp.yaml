# SPDX-License-Identifier: BSD-3-Clause
# Test problem b) needs at least one regrasp. Same arm, bar, table and grasp class as pick_place.yaml.
# The gripper frame (its position does not depend on `yaw`) is at distance r from the shoulder axis, and the arm
# reaches r <= 0.65 m only.
#   start: bar centre (0.75, 0), along +x   -> gripper at (0.75 + along, 0): reachable only for along <= -0.10
#   goal:  bar centre (0, 0.75), along -y   -> gripper at (0, 0.75 - along): reachable only for along >= +0.10
# So no grasp works at both the start and the goal placement: the bar must be put down and grasped again,
# e.g. put down at (0.35, 0.25, 0) with along = -0.2 and picked up again with along = +0.2.
# tests/problem/test_test_problems.cpp checks this by IK over a grid of grasps.
name: regrasp
robot:
  urdf: ../urdf/test_scara_4dof.urdf
  group:
    base_link: base_link
    tip_link: gripper
    fixed: {finger_joint: 0.0}
  gripper:
    offset: {xyz: [0, 0, -0.07], rpy: [0, 0, 0]}
object:
  name: bar
  urdf: ../urdf/test_bar.urdf
scene:
  - name: table
    shapes:
      - {box: [2.4, 2.4, 0.05]}
    pose: {xyz: [0.2, 0.2, -0.025], rpy: [0, 0, 0]}
grasps:
  - name: along
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    params:
      - {name: along, translate: x, interval: [-0.25, 0.25]}
      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}
placements:
  - name: table
    support: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    stable: {xyz: [0, 0, 0.02], rpy: [0, 0, 0]}
    x: [-0.9, 1.1]
    y: [-0.9, 1.1]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
start:
  robot: [-1.0, 1.0, 0.05, 0.0]
  object: {region: table, x: 0.75, y: 0.0, theta: 0.0}
goal:
  robot: [-1.0, 1.0, 0.05, 0.0]
  object: {region: table, x: 0.0, y: 0.75, theta: -1.5707963267948966}
planner:
  time_limit: 10
  seed: 1

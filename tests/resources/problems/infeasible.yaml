# SPDX-License-Identifier: BSD-3-Clause
# Test problem c) infeasible: the goal placement is on a second table out of the arm's reach.
# Same arm, bar, table and grasp class as pick_place.yaml, same (valid) start. The goal region "far_table" has its
# centre 2.0 m from the shoulder axis and half-sizes 0.1 m: the gripper frame would be at least
# 2.0 - 0.1*sqrt(2) - 0.25 = 1.61 m from the shoulder axis, and the arm reaches 0.65 m. No grasp, no
# sequence of regrasps can put the bar there; a planner must report failure (not crash or hang).
name: infeasible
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
  shapes:
    - {box: [0.6, 0.04, 0.04]}
scene:
  - name: table
    shapes:
      - {box: [2.4, 2.4, 0.05]}
    pose: {xyz: [0.2, 0.2, -0.025], rpy: [0, 0, 0]}
  - name: far_table
    shapes:
      - {box: [0.8, 0.8, 0.05]}
    pose: {xyz: [2.0, 0.0, -0.025], rpy: [0, 0, 0]}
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
  - name: far_table
    support: {xyz: [2.0, 0.0, 0.0], rpy: [0, 0, 0]}
    stable: {xyz: [0, 0, 0.02], rpy: [0, 0, 0]}
    x: [-0.1, 0.1]
    y: [-0.1, 0.1]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
start:
  robot: [-1.5, 1.2, 0.05, 0.0]
  object: {region: table, x: 0.45, y: -0.25, theta: 0.4}
goal:
  robot: [-1.5, 1.2, 0.05, 0.0]
  object: {region: far_table, x: 0.0, y: 0.0, theta: 0.0}
planner:
  time_limit: 2
  seed: 1

# SPDX-License-Identifier: BSD-3-Clause
# Test problem a) pick - carry - place, no regrasp needed.
# A SCARA-like 4-DOF arm (../urdf/test_scara_4dof.urdf, wrist axis reach 0.18..0.65 m from the shoulder axis)
# moves a 0.6 m bar lying on the table. Grasp class "along": gripper frame at the bar's centre line, slid by
# `along` in [-0.25, 0.25] m along the bar and turned by `yaw` in [-0.5, 0.5] rad about the vertical; the fingers
# (0.09 m apart) straddle the 0.04 m wide bar without touching it, and stay 0.012 m above the table.
# The centre grasp (along = 0, yaw = 0) is reachable both at the start (r = 0.515 m) and at the goal (r = 0.474 m).
name: pick_place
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
  robot: [-1.5, 1.2, 0.05, 0.0]
  object: {region: table, x: 0.45, y: -0.25, theta: 0.4}
goal:
  robot: [1.8, -0.8, 0.05, 0.0]
  object: {region: table, x: -0.15, y: 0.45, theta: -0.6}
planner:
  time_limit: 5
  seed: 1

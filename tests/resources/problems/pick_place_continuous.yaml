# SPDX-License-Identifier: BSD-3-Clause
# pick_place.yaml on ../urdf/test_scara_4dof_continuous.urdf (shoulder and wrist continuous), the start's wrist
# turned by 2 rad: CG∩CP nodes seeded by it and the transits between them go beyond pi on the wrist, where OMPL's
# RRTConnect, sampling the continuous joint in [-pi, pi], cannot start ("Motion planning start tree could not be
# initialized!"). tests/planners/test_exploration.cpp checks that a run solves without such error lines.
name: pick_place_continuous
robot:
  urdf: ../urdf/test_scara_4dof_continuous.urdf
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
  robot: [-1.5, 1.2, 0.05, 2.0]
  object: {region: table, x: 0.45, y: -0.25, theta: 0.4}
goal:
  robot: [1.8, -0.8, 0.05, 0.0]
  object: {region: table, x: -0.15, y: 0.45, theta: -0.6}
planner:
  time_limit: 5
  seed: 1

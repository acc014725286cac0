# SPDX-License-Identifier: BSD-3-Clause
# Test problem of the path validator and CLI tests (tests/path/, tests/cli/): a 4-DOF gantry moves a bar on a
# table past a pillar. Everything is a primitive, and the gripper pose is Trans(x, y, z) * Rz(yaw), so the
# hand-made paths of the tests are exact (grasp configuration at placement (x, y, theta) with grasp (slide, twist):
# q = (x + slide cos(theta), y + slide sin(theta), 0.022, theta + twist)).
name: validator_gantry
robot:
  urdf: ../urdf/validator_gantry.urdf
  group: {base_link: base, tip_link: tool}
object:
  name: bar
  shapes:
    - {box: [0.2, 0.04, 0.04]}
scene:
  - name: table
    shapes:
      - {box: [1.6, 1.6, 0.05]}
    pose: {xyz: [0, 0, -0.025], rpy: [0, 0, 0]}
  - name: pillar
    shapes:
      - {box: [0.1, 0.1, 0.4]}
    pose: {xyz: [0.5, -0.5, 0.2], rpy: [0, 0, 0]}
grasps:
  - name: top
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    params:
      - {name: slide, translate: x, interval: [-0.06, 0.06]}
      - {name: twist, rotate: z, interval: [-0.2, 0.2]}
placements:
  - name: table
    support: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    stable: {xyz: [0, 0, 0.02], rpy: [0, 0, 0]}
    x: [-0.6, 0.6]
    y: [-0.6, 0.6]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
start:
  robot: [0, 0, 0.3, 0]
  object: {region: table, x: -0.3, y: 0, theta: 0}
goal:
  robot: [0, 0, 0.3, 0]
  object: {region: table, x: 0.3, y: 0.2, theta: 1.5707963267948966}
planner:
  time_limit: 5
  seed: 1

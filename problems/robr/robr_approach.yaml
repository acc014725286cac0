# SPDX-License-Identifier: BSD-3-Clause
# robr.yaml with approach and retreat motions (docs/problem-format.md, "Approach, retreat and lift"): the hook comes
# down 0.03-0.08 m along the gripper's z axis onto a ring. The line region has no lift: the hoist raises the load
# within its transfers, as in robr.yaml. Everything else is robr.yaml's; measured against it in
# problems/suite/README.md ("Approach motions").
# "RoBr" (Sahbani, Cortes, Simeon, IROS 2002, Fig. 8 bottom and section 4; the MOLOG project): a 4-DOF rolling
# bridge (bridge x, trolley y, hoist z, hook yaw) moves a large load (1.2 x 0.6 x 0.5 m) with two rings on top
# (at x = -0.45 "a" and x = +0.45 "b" in the load frame) along a manufacturing line (the floor strip
# y in [-0.2, 0.2], yaw within 0.4 rad of the line) from x = -2.5 to x = +2.5, through an arch at x = 0 (pillars at |y| > 1.2, lintel
# x in [-0.15, 0.15], z in [1.2, 1.6], across all of the trolley's travel).
# The load fits under the lintel, but the hoist rod does not pass it while the hook is low, and when the hook is
# raised over the lintel (>= 1.75 m) the load hanging under it hits the lintel; the hoist cannot lift the load over
# the arch. So the load is set down under the arch (rings on both sides of the lintel), and regrasped by the
# other ring from the other side.
name: robr_approach

robot:
  urdf: rolling_bridge.urdf
  base_pose: {xyz: [0, 0, 3.0]}
  group: {base_link: rail, tip_link: hook}
  gripper:
    offset: {xyz: [0, 0, -0.10], rpy: [3.14159265358979, 0, 0]}
    links: [hook]

object:
  name: load
  shapes:
    - box: [1.2, 0.6, 0.5]
    # ring a: two posts and a bar along y, 0.10-0.13 m above the top
    - box: [0.03, 0.03, 0.1]
      origin: {xyz: [-0.45, -0.08, 0.30]}
    - box: [0.03, 0.03, 0.1]
      origin: {xyz: [-0.45, 0.08, 0.30]}
    - box: [0.03, 0.19, 0.03]
      origin: {xyz: [-0.45, 0, 0.365]}
    # ring b
    - box: [0.03, 0.03, 0.1]
      origin: {xyz: [0.45, -0.08, 0.30]}
    - box: [0.03, 0.03, 0.1]
      origin: {xyz: [0.45, 0.08, 0.30]}
    - box: [0.03, 0.19, 0.03]
      origin: {xyz: [0.45, 0, 0.365]}

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shapes:
      - box: [10.0, 5.0, 0.1]
  - name: arch
    shapes:
      - box: [0.3, 0.8, 1.2]           # south pillar, y in [-2.0, -1.2]
        origin: {xyz: [0, -1.6, 0.6]}
      - box: [0.3, 0.8, 1.2]           # north pillar, y in [1.2, 2.0]
        origin: {xyz: [0, 1.6, 0.6]}
      - box: [0.3, 4.0, 0.4]           # lintel, z in [1.2, 1.6]
        origin: {xyz: [0, 0, 1.4]}
  - name: stations                     # machines at both ends of the line
    shapes:
      - box: [0.6, 0.6, 1.0]
        origin: {xyz: [-3.6, 0.9, 0.5]}
      - box: [0.6, 0.6, 1.0]
        origin: {xyz: [3.6, -0.9, 0.5]}

grasps:
  # Gripper frame (z down) at the middle of a ring's bar; fingers on both sides of it; slides along the bar.
  - name: ring_a
    base: {xyz: [-0.45, 0, 0.365], rpy: [3.14159265358979, 0, 0]}
    params:
      - {name: along, translate: y, interval: [-0.03, 0.03]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}
  - name: ring_b
    base: {xyz: [0.45, 0, 0.365], rpy: [3.14159265358979, 0, 0]}
    params:
      - {name: along, translate: y, interval: [-0.03, 0.03]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}

placements:
  - name: line
    support: {xyz: [0, 0, 0]}
    stable: {xyz: [0, 0, 0.25]}
    x: [-3.0, 3.0]
    y: [-0.2, 0.2]
    theta: [-0.4, 0.4]                 # the line's guides keep the load roughly aligned with it
    clearance: 0.002

start:
  robot: [-2.0, 0, -1.0, 0]
  object: {region: line, x: -2.5, y: 0, theta: 0}
goal:
  robot: [2.0, 0, -1.0, 0]
  object: {region: line, x: 2.5, y: 0, theta: 0}

planner:
  time_limit: 300
  seed: 1

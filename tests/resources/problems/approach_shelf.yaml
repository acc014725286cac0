# SPDX-License-Identifier: BSD-3-Clause
# Approach test b): a shelf where the lift must stay short.
# The arm of ../urdf/approach_arm.urdf takes a 0.04 x 0.04 x 0.08 m box from a table into a shelf compartment
# (board top z = 0.3, the board above it from z = 0.412: 0.03 m over the box) with a side grasp (`side`: the
# gripper frame at the box's centre, its z axis horizontal along the box's x, fingers on the y faces, turned by
# `yaw` about the vertical), approached along the gripper's z axis. In the shelf the box can be lifted by 0.028 m
# at most before it touches the board above: the region's lift is 0.02 m, the table's 0.05 m.
name: approach_shelf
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
    pose: {xyz: [0.5, -0.3, 0.1]}
    shapes:
      - {box: [0.4, 0.4, 0.2]}
  - name: shelf
    shapes:
      - box: [0.2, 0.3, 0.3]          # under the compartment, top at z = 0.3
        origin: {xyz: [0.55, 0.3, 0.15]}
      - box: [0.2, 0.3, 0.02]         # the board above, z in [0.412, 0.432]
        origin: {xyz: [0.55, 0.3, 0.422]}
      - box: [0.02, 0.3, 0.112]       # back wall, x in [0.65, 0.67]
        origin: {xyz: [0.66, 0.3, 0.356]}
grasps:
  - name: side
    base: {rpy: [0, 1.5707963267949, 0]}
    params:
      - {name: yaw, rotate: x, interval: [-0.8, 0.8]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}
placements:
  - name: table
    support: {xyz: [0.5, -0.3, 0.2]}
    stable: {xyz: [0, 0, 0.04]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-0.8, 0.8]
    clearance: 0.002
    support_body: table
    lift: {distance: 0.05}
  - name: shelf
    support: {xyz: [0.55, 0.3, 0.3]}
    stable: {xyz: [0, 0, 0.04]}
    x: [-0.03, 0.03]
    y: [-0.05, 0.05]
    theta: [-0.5, 0.5]
    clearance: 0.002
    support_body: shelf
    lift: {distance: 0.02}
start:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: table, x: 0, y: 0, theta: 0.3}
goal:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: shelf, x: 0, y: 0, theta: 0.4}
planner:
  time_limit: 30
  seed: 1

# SPDX-License-Identifier: BSD-3-Clause
# scara_offset_axis.yaml with approach, retreat, lift and set-down motions (docs/problem-format.md, "Approach,
# retreat and lift"): the hand comes 0.03-0.06 m sideways along the gripper's x axis (towards the cylinder's axis)
# onto the cylinder, and the cylinder is lifted 0.02 m off each table. Everything else is scara_offset_axis.yaml's;
# measured against it in problems/suite/README.md ("Approach motions").
# Suite: a SCARA with a side hand (scara_side_hand.urdf, 4 DOF) moves a cylinder (r = 0.03 m, 0.16 m tall) from a
# table with a wall close behind it to a place under an overhanging board. The grasp turns about the cylinder's
# axis, which does not pass through the tool frame: the gripper frame is on the wrist axis, 0.12 m from the
# cylinder's axis, so turning the grasp moves the wrist on a circle around the cylinder.
# - At the start the wall (0.08 m behind the axis) leaves no room for the wrist on the far side: grasps with the
#   wrist on the near side (towards the robot) or beside the cylinder.
# - At the goal the board over the cylinder leaves room only for a wrist in front of it (on the robot's side).
#   With the object's theta = 0 at both ends, a grasp that works at the start has its wrist where the board is at
#   the goal: the cylinder is put down once away from the wall and grasped again.
# The URDF's safety-zone volume is not a body: its collision geometry is ignored.
name: scara_offset_axis_approach

robot:
  urdf: scara_side_hand.urdf
  ignore_collisions: [safety_zone]
  group: {base_link: base_link, tip_link: hand}
  gripper:
    offset: {xyz: [0, 0, -0.15]}     # on the wrist axis, at the fingers' height
    links: [hand]

object:
  name: cylinder
  shapes:
    - cylinder: {radius: 0.03, length: 0.16}

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.01]}
    shapes: [{box: [3, 3, 0.02]}]
  - name: table_a                    # top at z = 0.25, x in [0, 0.3], y in [0.25, 0.65]; wall at y in [0.58, 0.6]
    shapes:
      - box: [0.3, 0.4, 0.25]
        origin: {xyz: [0.15, 0.45, 0.125]}
      - box: [0.3, 0.02, 0.3]
        origin: {xyz: [0.15, 0.59, 0.4]}
  - name: table_b                    # top at z = 0.25, y in [-0.7, -0.4]; board over y in [-0.7, -0.45] at z 0.45
    shapes:
      - box: [0.3, 0.3, 0.25]
        origin: {xyz: [0.15, -0.55, 0.125]}
      - box: [0.3, 0.02, 0.22]
        origin: {xyz: [0.15, -0.69, 0.36]}
      - box: [0.3, 0.25, 0.02]
        origin: {xyz: [0.15, -0.575, 0.46]}

grasps:
  # Pose of the gripper frame in the cylinder frame (its centre, z along the axis): up or down along the axis, a
  # turn about the axis, then out to the tool frame at 0.12 m (a fixed translation: lower == upper).
  - name: around
    params:
      - {name: height, translate: z, interval: [-0.03, 0.03]}
      - {name: angle, rotate: z, interval: [-3.14159265358979, 3.14159265358979]}
      - {name: reach, translate: x, interval: [-0.12, -0.12]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}

placements:
  - name: table_a
    support: {xyz: [0.15, 0.45, 0.25]}
    stable: {xyz: [0, 0, 0.08]}
    x: [-0.08, 0.08]
    y: [-0.1, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table_a
    lift: {distance: 0.02}
  - name: table_b
    support: {xyz: [0.15, -0.5, 0.25]}
    stable: {xyz: [0, 0, 0.08]}
    x: [-0.04, 0.04]
    y: [-0.03, 0.03]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table_b
    lift: {distance: 0.02}

start:
  robot: [0, 0, 0, 0]
  object: {region: table_a, x: 0.0, y: 0.05, theta: 0.0}
goal:
  robot: [0, 0, 0, 0]
  object: {region: table_b, x: 0.0, y: 0.0, theta: 0.0}

planner:
  time_limit: 60
  seed: 1

# SPDX-License-Identifier: BSD-3-Clause
# ur5_shelf.yaml with approach, retreat, lift and set-down motions (docs/problem-format.md, "Approach, retreat and
# lift"): both grasp classes approach 0.03-0.06 m along the gripper's x axis (side: along -x of the box; top: from
# above); the box is lifted 0.02 m off the table and off the shelf board. Everything else is ur5_shelf.yaml's; measured against it in problems/suite/README.md ("Approach motions").
# Suite: a UR5 with its two-finger gripper (example-robot-data, shared data) on a pedestal puts a tall box from a
# side table into the lower compartment of a shelf (0.25 m high, open towards the robot). Inside the compartment
# the wrist does not fit above the box: only a side grasp places it there; both grasps work on the table.
# Gripper frame: tool0 * (0 0 0.055, quaternion w x y z = 0.5 -0.5 -0.5 -0.5) as in ur5_gripper.srdf: x is the
# approach direction, y the axis the fingers close along (0.055 m apart inside).
name: ur5_shelf_approach

packages:
  example-robot-data: ${OMPL_MANIP_SHARED_DATA}/robots/ur5

robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf
  srdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/srdf/ur5_gripper.srdf
  base_pose: {xyz: [0, 0, 0.3]}      # on a 0.3 m pedestal
  group: {base_link: base_link, tip_link: tool0}
  gripper:
    offset: {xyz: [0, 0, 0.055], quat: [0.5, -0.5, -0.5, -0.5]}
    links: [tool0]

object:
  name: box                          # 0.04 x 0.04 x 0.12 m, its frame at its centre
  shapes:
    - box: [0.04, 0.04, 0.12]

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.01]}
    shapes: [{box: [3, 3, 0.02]}]
  - name: pedestal
    pose: {xyz: [0, 0, 0.15]}
    shapes: [{box: [0.2, 0.2, 0.3]}]
  - name: table                      # top 0.4 x 0.3 m at z = 0.3
    pose: {xyz: [0, 0.5, 0.15]}
    shapes: [{box: [0.4, 0.3, 0.3]}]
  - name: shelf                      # x in [0.45, 0.77], y in [-0.27, 0.27]; compartment z in [0.45, 0.70]
    shapes:
      - box: [0.32, 0.54, 0.45]      # base, top at z = 0.45
        origin: {xyz: [0.61, 0, 0.225]}
      - box: [0.32, 0.54, 0.02]      # board over the compartment, z in [0.70, 0.72]
        origin: {xyz: [0.61, 0, 0.71]}
      - box: [0.32, 0.54, 0.02]      # top board, z in [0.95, 0.97]
        origin: {xyz: [0.61, 0, 0.96]}
      - box: [0.02, 0.54, 0.97]      # back
        origin: {xyz: [0.76, 0, 0.485]}
      - box: [0.32, 0.02, 0.97]      # sides
        origin: {xyz: [0.61, -0.26, 0.485]}
      - box: [0.32, 0.02, 0.97]
        origin: {xyz: [0.61, 0.26, 0.485]}

grasps:
  # Pose of the gripper frame in the box frame.
  - name: side                       # approach along -x of the box, fingers on its y faces, 0.02 m above its
    base: {xyz: [0, 0, 0.02], rpy: [0, 3.14159265358979, 0]}   # centre; turned about the box's vertical axis
    params:
      - {name: around, rotate: z, interval: [-3.14159265358979, 3.14159265358979]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}
  - name: top                        # approach from above, fingers on its x faces, frame 0.02 m under its top
    base: {xyz: [0, 0, 0.04], quat: [0.5, 0.5, 0.5, -0.5]}
    params:
      - {name: yaw, rotate: x, interval: [-3.14159265358979, 3.14159265358979]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}

placements:
  - name: table
    support: {xyz: [0, 0.5, 0.3]}
    stable: {xyz: [0, 0, 0.06]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table
    lift: {distance: 0.02}
  - name: shelf
    support: {xyz: [0.55, 0, 0.45]}
    stable: {xyz: [0, 0, 0.06]}
    x: [-0.04, 0.04]
    y: [-0.12, 0.12]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: shelf
    lift: {distance: 0.02}

start:
  robot: [-1.5707963267949, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: table, x: 0.02, y: -0.01, theta: 0.3}
goal:
  robot: [-1.5707963267949, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: shelf, x: 0.0, y: 0.05, theta: 0.0}

planner:
  time_limit: 60
  seed: 1

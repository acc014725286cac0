# SPDX-License-Identifier: BSD-3-Clause
# iiwa_turnover.yaml with approach, retreat, lift and set-down motions (docs/problem-format.md, "Approach, retreat
# and lift"): the gripper comes 0.03-0.06 m along its z axis (along the carton's axis) onto either end, and the
# carton is lifted 0.03 m off the table and off the pedestal. Everything else is iiwa_turnover.yaml's; measured
# against it in problems/suite/README.md ("Approach motions").
# Suite: a KUKA LBR iiwa (bullet3's pybullet model, shared data; 7 DOF) without a gripper of its own gets a
# parallel gripper made of boxes (a tool on its flange) and must turn a carton (0.06 x 0.06 x 0.16 m) upside down.
# The gripper holds the carton from one end (fingers on its x faces); the end that rests on the table cannot be
# reached, so no grasp works at both the start (end a up) and the goal (end b up). Laid on its side across a
# narrow pedestal, both ends stick out: put it there with a grasp at end a, regrasp at end b, stand it on end a.
name: iiwa_turnover_approach

robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/kuka_iiwa_pybullet/data/kuka_iiwa/model.urdf
  tools:
    - name: gripper                  # palm 0.02 m thick, fingers 0.07 m long, 0.08 m apart inside
      parent: lbr_iiwa_link_7
      origin: {xyz: [0, 0, 0.045]}   # on the flange (the link_7 mesh ends at z = 0.045)
      shapes:
        - box: [0.05, 0.12, 0.02]
          origin: {xyz: [0, 0, 0.01]}
        - box: [0.02, 0.01, 0.07]
          origin: {xyz: [0, 0.045, 0.055]}
        - box: [0.02, 0.01, 0.07]
          origin: {xyz: [0, -0.045, 0.055]}
  group: {base_link: lbr_iiwa_link_0, tip_link: gripper}
  gripper:
    offset: {xyz: [0, 0, 0.08]}      # between the fingers, 0.01 m before their tips; z: approach, y: closing
    links: [gripper]

object:
  name: carton
  shapes:
    - box: [0.06, 0.06, 0.16]

scene:
  - name: table                      # top at z = 0; the robot stands on it
    pose: {xyz: [0.3, 0, -0.02]}
    shapes: [{box: [1.4, 1.4, 0.04]}]
  - name: pedestal                   # 0.06 m (y) x 0.1 m (x), top at z = 0.2
    pose: {xyz: [0.5, 0.0, 0.1]}
    shapes: [{box: [0.1, 0.06, 0.2]}]

grasps:
  # Pose of the gripper frame in the carton frame (its centre; ends a at z = +0.08, b at z = -0.08): approach
  # along the carton's axis, 0.04 m inside the end, fingers across its x faces; turned about the axis.
  - name: end_a
    base: {xyz: [0, 0, 0.04], quat: [0, 0.707106781186548, 0.707106781186548, 0]}
    params:
      - {name: turn, rotate: z, interval: [-3.14159265358979, 3.14159265358979]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.06}
  - name: end_b
    base: {xyz: [0, 0, -0.04], quat: [0.707106781186548, 0, 0, -0.707106781186548]}
    params:
      - {name: turn, rotate: z, interval: [-3.14159265358979, 3.14159265358979]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.06}

placements:
  - name: upright                    # end b down
    lift: {distance: 0.03}
    support: {xyz: [0.55, 0.25, 0]}
    stable: {xyz: [0, 0, 0.08]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table
  - name: inverted                   # end a down
    lift: {distance: 0.03}
    support: {xyz: [0.55, -0.25, 0]}
    stable: {xyz: [0, 0, 0.08], rpy: [3.14159265358979, 0, 0]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: table
  - name: pedestal                   # lying on a y face across the pedestal: its axis along the world's y
    lift: {distance: 0.03}
    support: {xyz: [0.5, 0.0, 0.2]}
    stable: {xyz: [0, 0, 0.03], rpy: [1.5707963267949, 0, 0]}
    x: [-0.02, 0.02]
    y: [-0.005, 0.005]
    theta: [-0.2, 0.2]
    clearance: 0.002
    support_body: pedestal

start:
  robot: [0, 0.5, 0, -1.5, 0, 1.0, 0]
  object: {region: upright, x: 0.0, y: 0.0, theta: 0.3}
goal:
  robot: [0, 0.5, 0, -1.5, 0, 1.0, 0]
  object: {region: inverted, x: 0.0, y: 0.0, theta: -0.2}

planner:
  time_limit: 60
  seed: 1

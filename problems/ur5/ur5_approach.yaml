# SPDX-License-Identifier: BSD-3-Clause
# ur5.yaml with approach, retreat, lift and set-down motions (docs/problem-format.md, "Approach, retreat and lift"):
# every grasp class approaches 0.03-0.06 m along the gripper's x axis (along the box's axis), and the box is lifted
# 0.02 m off the table in each of its regions. Everything else is ur5.yaml's; measured against it in
# problems/suite/README.md ("Approach motions").
# A real-robot pick and place that needs a regrasp: the UR5 with its two-finger gripper (example-robot-data) and
# the open box (a square tube, walls 2 mm thick, open at both ends) of HPP's ur_benchmark scene, on its table.
# The box stands on one open end ("b") at the start and must end standing on the other ("a"). A grasp straddles
# one wall at one end with the fingers open (0.055 m between them, the wall is 0.002 m): grasps at the end resting
# on the table are blocked by the table, so no grasp works at both the start and the goal. Lying on its side
# (the third placement) both ends are free: pick it at end a, lay it down, regrasp at end b, stand it up on a.
# Gripper frame: tool0 * (0 0 0.055, quaternion w x y z = 0.5 -0.5 -0.5 -0.5) as in ur5_gripper.srdf (HPP writes
# x y z then w x y z in <position>): x is the approach direction, y the axis the fingers close along.
name: ur5_approach

packages:
  example-robot-data: ${OMPL_MANIP_SHARED_DATA}/robots/ur5

robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf
  srdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/srdf/ur5_gripper.srdf
  group: {base_link: base_link, tip_link: tool0}
  gripper:
    offset: {xyz: [0, 0, 0.055], quat: [0.5, -0.5, -0.5, -0.5]}
    links: [tool0]

object:
  name: box
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/box.urdf

scene:
  - name: ground
    urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/ground.urdf
  - name: table
    urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/table.urdf
    pose: {xyz: [0.45, 0, 0.3]}        # top (0.3 x 0.3 m) at z = 0.296
  - name: obstacles
    urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/obstacles.urdf

grasps:
  # Pose of the gripper frame in the box frame (box centred, walls at x = +-0.041 and y = +-0.04, ends at
  # z = +-0.04): gripper 0.025 m inside the end, approach along the box axis, fingers across the wall, sliding
  # along the wall by up to 0.02 m.
  - name: a_px
    base: {xyz: [0.041, 0, 0.015], rpy: [1.5707963267949, 1.5707963267949, 0]}
    params:
      - {name: along, translate: z, interval: [-0.02, 0.02]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}
  - name: a_nx
    base: {xyz: [-0.041, 0, 0.015], rpy: [1.5707963267949, 1.5707963267949, 3.14159265358979]}
    params:
      - {name: along, translate: z, interval: [-0.02, 0.02]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}
  - name: b_px
    base: {xyz: [0.041, 0, -0.015], rpy: [-1.5707963267949, -1.5707963267949, 0]}
    params:
      - {name: along, translate: z, interval: [-0.02, 0.02]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}
  - name: b_nx
    base: {xyz: [-0.041, 0, -0.015], rpy: [-1.5707963267949, -1.5707963267949, 3.14159265358979]}
    params:
      - {name: along, translate: z, interval: [-0.02, 0.02]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}

placements:
  - name: table_upright                # end b on the table
    lift: {distance: 0.02}
    support: {xyz: [0.45, 0, 0.296]}
    stable: {xyz: [0, 0, 0.04]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
  - name: table_inverted               # end a on the table
    lift: {distance: 0.02}
    support: {xyz: [0.45, 0, 0.296]}
    stable: {xyz: [0, 0, 0.04], rpy: [3.14159265358979, 0, 0]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
  - name: table_side                   # lying on its -y wall, both ends free
    lift: {distance: 0.02}
    support: {xyz: [0.45, 0, 0.296]}
    stable: {xyz: [0, 0, 0.041], rpy: [1.5707963267949, 0, 0]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002

start:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: table_upright, x: -0.03, y: 0.02, theta: 0.3}
goal:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: table_inverted, x: 0.03, y: -0.02, theta: -0.4}

planner:
  time_limit: 60
  seed: 1

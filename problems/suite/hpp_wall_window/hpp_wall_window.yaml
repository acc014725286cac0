# SPDX-License-Identifier: BSD-3-Clause
# Suite: HPP's ur_benchmark scene (hpp-environments, shared data): the UR5 with its gripper on a pedestal behind
# the "puzzle" wall (wall.urdf: 0.07 m thick, a window 0.4 m wide and 0.2 m high at z in [0.375, 0.575]) passes
# HPP's open box (a square tube 0.082 x 0.08 x 0.08 m) lying on its side from a table beside it, through the
# window, to HPP's table behind the wall. The hand holds the box by the top wall at its open end b (the grasps of
# problems/ur5): arm, hand and box go through the window together, a narrow passage.
name: hpp_wall_window

packages:
  example-robot-data: ${OMPL_MANIP_SHARED_DATA}/robots/ur5

robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf
  srdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/srdf/ur5_gripper.srdf
  base_pose: {xyz: [-0.45, 0, 0.4]}  # on a 0.4 m pedestal, 0.45 m behind the wall's plane
  group: {base_link: base_link, tip_link: tool0}
  gripper:
    offset: {xyz: [0, 0, 0.055], quat: [0.5, -0.5, -0.5, -0.5]}
    links: [tool0]

object:
  name: box
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/box.urdf

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.01]}
    shapes: [{box: [2.5, 2.5, 0.02]}]
  - name: pedestal
    pose: {xyz: [-0.45, 0, 0.2]}
    shapes: [{box: [0.2, 0.2, 0.4]}]
  - name: wall                       # x in [0.235, 0.305]; window y in [-0.2, 0.2], z in [0.375, 0.575]
    urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/wall.urdf
  - name: near_table                 # HPP's table: top 0.3 x 0.3 m at z = 0.446
    urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/table.urdf
    pose: {xyz: [-0.3, 0.45, 0.45]}
  - name: far_table
    urdf: ${OMPL_MANIP_SHARED_DATA}/robots/hpp_ur_benchmark_scene/urdf/ur_benchmark/table.urdf
    pose: {xyz: [0.5, 0, 0.45]}

grasps:
  # As in problems/ur5/ur5.yaml: pose of the gripper frame in the box frame (walls at x = +-0.041, y = +-0.04,
  # open ends a and b at z = +-0.04): the fingers straddle a wall 0.025 m inside an open end, sliding along it.
  - name: a_nx
    base: {xyz: [-0.041, 0, 0.015], rpy: [1.5707963267949, 1.5707963267949, 3.14159265358979]}
    params:
      - {name: along, translate: z, interval: [-0.02, 0.02]}
  - name: b_nx
    base: {xyz: [-0.041, 0, -0.015], rpy: [-1.5707963267949, -1.5707963267949, 3.14159265358979]}
    params:
      - {name: along, translate: z, interval: [-0.02, 0.02]}

placements:
  # Lying on its +x wall, its axis along the support's x at theta = 0 (end a at +x): the -x wall is on top.
  - name: near_table
    support: {xyz: [-0.3, 0.45, 0.446]}
    stable: {xyz: [0, 0, 0.042], rpy: [0, 1.5707963267949, 0]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [1.2707963267949, 1.8707963267949]
    clearance: 0.002
    support_body: near_table
  - name: far_table
    support: {xyz: [0.5, 0, 0.446]}
    stable: {xyz: [0, 0, 0.042], rpy: [0, 1.5707963267949, 0]}
    x: [-0.1, 0.0]
    y: [-0.05, 0.05]
    theta: [-0.3, 0.3]
    clearance: 0.002
    support_body: far_table

start:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: near_table, x: 0.0, y: 0.0, theta: 1.5707963267949}
goal:
  robot: [0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: far_table, x: -0.05, y: 0.0, theta: 0.0}

planner:
  time_limit: 60
  seed: 1

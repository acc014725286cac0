# SPDX-License-Identifier: BSD-3-Clause
# mobm.yaml with approach and retreat motions (docs/problem-format.md, "Approach, retreat and lift"): the hand comes
# down 0.03-0.08 m along the gripper's z axis onto the frame. The table regions have no lift: the frame is slid
# along the tables, transfers that start and end on their support. Everything else is mobm.yaml's; measured against
# it in problems/suite/README.md ("Approach motions").
# "MobM" (Sahbani, Cortes, Simeon, IROS 2002, Fig. 8 top and section 4): a holonomic mobile manipulator (base x,
# y, yaw + 6-DOF arm: 9 DOF, redundant) must move a big square frame (1.4 m, bars 0.04 m) from a table on one
# side of a big vertical wall (the plane x = 0, 2 m high) to a table on the other side.
# - The robot crosses the wall through a passage under it (y in [-1.9, -1.0], 1.0 m high): with its arm folded
#   it is 0.77 m tall and 0.4 m wide. The frame does not fit: crossing the wall its centre is on the plane x = 0
#   and a chord through the centre, at least the frame's width (1.4 m), must lie in the opening, whose diagonal
#   is 1.35 m. So the frame cannot be carried through.
# - A central table, 3 m long, goes through a low window in the wall (y in [0, 1.8], z in [0.5, 0.7]): the frame,
#   lying flat, slides through it on the table; the arm does not (the hand and wrist need 0.3 m above the bar).
#   So the robot puts the frame on the central table, pushes it across the wall, goes through the passage, and
#   regrasps it from the other side: one regrasp. Grasps are continuous along each of the four bars (top grasps, fingers across the bar).
name: mobm_approach

robot:
  urdf: mobm_robot.urdf
  group: {base_link: base_link, tip_link: hand, extra_joints: [base_x, base_y, base_yaw]}
  gripper:
    offset: {xyz: [0, 0, 0.10]}
    links: [hand]

object:
  name: frame
  shapes:
    - box: [1.4, 0.04, 0.04]
      origin: {xyz: [0, -0.68, 0]}
    - box: [1.4, 0.04, 0.04]
      origin: {xyz: [0, 0.68, 0]}
    - box: [0.04, 1.32, 0.04]
      origin: {xyz: [-0.68, 0, 0]}
    - box: [0.04, 1.32, 0.04]
      origin: {xyz: [0.68, 0, 0]}

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shapes:
      - box: [8.0, 8.0, 0.1]
  - name: wall
    shapes:
      - box: [0.1, 2.1, 2.0]     # wall south of the passage, y in [-4, -1.9]
        origin: {xyz: [0, -2.95, 1.0]}
      - box: [0.1, 0.9, 1.0]     # lintel over the passage, y in [-1.9, -1.0], z in [1.0, 2]
        origin: {xyz: [0, -1.45, 1.5]}
      - box: [0.1, 1.0, 2.0]     # between passage and window, y in [-1, 0]
        origin: {xyz: [0, -0.5, 1.0]}
      - box: [0.1, 1.8, 0.5]     # under the window, y in [0, 1.8], z in [0, 0.5]
        origin: {xyz: [0, 0.9, 0.25]}
      - box: [0.1, 1.8, 1.3]     # over the window, y in [0, 1.8], z in [0.7, 2]
        origin: {xyz: [0, 0.9, 1.35]}
      - box: [0.1, 2.2, 2.0]     # north of the window, y in [1.8, 4]
        origin: {xyz: [0, 2.9, 1.0]}
  - name: table_a
    pose: {xyz: [-2.3, 0.9, 0]}
    shapes:
      - box: [1.5, 1.5, 0.04]          # top at z = 0.5
        origin: {xyz: [0, 0, 0.48]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [-0.55, -0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [-0.55, 0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [0.55, -0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [0.55, 0.55, 0.23]}
  - name: table_center               # 3 m long, through the window: x in [-1.5, 1.5]
    pose: {xyz: [0.0, 0.9, 0]}
    shapes:
      - box: [3.0, 1.5, 0.04]          # top at z = 0.5
        origin: {xyz: [0, 0, 0.48]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [-1.4, -0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [-1.4, 0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [1.4, -0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [1.4, 0.55, 0.23]}
  - name: table_b
    pose: {xyz: [2.3, 0.9, 0]}
    shapes:
      - box: [1.5, 1.5, 0.04]          # top at z = 0.5
        origin: {xyz: [0, 0, 0.48]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [-0.55, -0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [-0.55, 0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [0.55, -0.55, 0.23]}
      - box: [0.04, 0.04, 0.46]
        origin: {xyz: [0.55, 0.55, 0.23]}

grasps:
  - name: south                      # bar y = -0.68 (along x)
    base: {xyz: [0, -0.68, 0], rpy: [3.14159265358979, 0, 0]}
    params:
      - {name: along, translate: x, interval: [-0.6, 0.6]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}
  - name: north                      # bar y = +0.68 (along x)
    base: {xyz: [0, 0.68, 0], rpy: [3.14159265358979, 0, 3.14159265358979]}
    params:
      - {name: along, translate: x, interval: [-0.6, 0.6]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}
  - name: west                      # bar x = -0.68 (along y)
    base: {xyz: [-0.68, 0, 0], rpy: [3.14159265358979, 0, -1.570796326794895]}
    params:
      - {name: along, translate: x, interval: [-0.6, 0.6]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}
  - name: east                      # bar x = +0.68 (along y)
    base: {xyz: [0.68, 0, 0], rpy: [3.14159265358979, 0, 1.570796326794895]}
    params:
      - {name: along, translate: x, interval: [-0.6, 0.6]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}

placements:
  - name: table_a
    support: {xyz: [-2.3, 0.9, 0.5]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-0.1, 0.1]
    clearance: 0.002
  - name: table_center               # from wholly on the start side (x = -0.8) to wholly on the goal side
    support: {xyz: [0.0, 0.9, 0.5]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.8, 0.8]
    y: [-0.05, 0.05]
    theta: [-0.05, 0.05]
    clearance: 0.002
  - name: table_b
    support: {xyz: [2.3, 0.9, 0.5]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.05, 0.05]
    y: [-0.05, 0.05]
    theta: [-0.1, 0.1]
    clearance: 0.002

start:
  robot: [-1.2, -0.8, 0, 0, 0, 1.5707963267949, 0, 1.5707963267949, 0]
  object: {region: table_a, x: 0, y: 0, theta: 0}
goal:
  robot: [1.2, -0.8, 0, 0, 0, 1.5707963267949, 0, 1.5707963267949, 0]
  object: {region: table_b, x: 0, y: 0, theta: 0}

planner:
  time_limit: 300
  seed: 1

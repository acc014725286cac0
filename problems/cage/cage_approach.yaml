# SPDX-License-Identifier: BSD-3-Clause
# cage.yaml with approach and retreat motions (docs/problem-format.md, "Approach, retreat and lift"): the hand comes
# down 0.03-0.08 m along the gripper's z axis onto the bar. The floor region has no lift: the bar is pushed along
# the floor out of the cage, a transfer that starts and ends on its support. Everything else is cage.yaml's;
# measured against it in problems/suite/README.md ("Approach motions").
# "Cage" (Sahbani, Cortes, Simeon, IROS 2002, Fig. 1 and section 4): a 6-DOF arm must take a long bar out of a
# low cage lying on the floor and carry it to a goal outside, then return home.
#
# The cage (interior x in [0.5, 0.7], y in [0, 0.72], height 0.2) is closed on three sides and open at y = 0.
# Its roof has a cross slot (y in [0.10, 0.25], across the whole width) through which only the arm's wrist rod
# passes: the hand works under the roof. The 0.6 m bar lies along y under the roof; lifting it collides with
# the roof, and it cannot turn in the 0.2 m wide cage to leave through the slot, so it can only be slid out of
# the open side on the floor. Through the slot the gripper can only be at y in about [0.125, 0.225]: the bar
# slides in the gripper's jaws (grasp translation along the bar) while it slides on the floor (placement), a
# CG∩CP path that the refinement splits into many short pushes and regrasps. Once one end is out, the bar is
# regrasped by that end outside the cage, pulled out, carried to the goal, and the arm returns home.
name: cage_approach

robot:
  urdf: cage_arm.urdf
  base_pose: {xyz: [0, 0, 0]}
  group: {base_link: base_link, tip_link: hand}
  gripper:
    offset: {xyz: [0, 0, 0.10]}
    links: [hand]

object:
  name: bar
  shapes:
    - box: [0.6, 0.04, 0.04]

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.05]}
    shapes:
      - box: [4.0, 4.0, 0.1]
  - name: cage
    shapes:
      - box: [0.03, 0.75, 0.22]          # west side wall, x in [0.47, 0.50]
        origin: {xyz: [0.485, 0.375, 0.11]}
      - box: [0.03, 0.75, 0.22]          # east side wall, x in [0.70, 0.73]
        origin: {xyz: [0.715, 0.375, 0.11]}
      - box: [0.26, 0.03, 0.22]          # back wall, y in [0.72, 0.75]
        origin: {xyz: [0.6, 0.735, 0.11]}
      - box: [0.26, 0.10, 0.02]          # roof in front of the slot, y in [0, 0.10], z in [0.20, 0.22]
        origin: {xyz: [0.6, 0.05, 0.21]}
      - box: [0.26, 0.50, 0.02]          # roof behind the slot, y in [0.25, 0.75]
        origin: {xyz: [0.6, 0.50, 0.21]}

grasps:
  # Top grasp: gripper z pointing down, fingers across the bar; slides along the bar and turns about the vertical.
  - name: along
    base: {xyz: [0, 0, 0], rpy: [3.14159265358979, 0, 0]}
    params:
      - {name: along, translate: x, interval: [-0.27, 0.27]}
      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}
    approach: {direction: [0, 0, 1], min: 0.03, max: 0.08}

placements:
  - name: floor
    support: {xyz: [0, 0, 0]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-1.1, 1.1]
    y: [-1.1, 1.1]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002

start:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: floor, x: 0.6, y: 0.38, theta: 1.5707963267949}
goal:
  robot: [0, 0, 0, 0, 0, 0]
  object: {region: floor, x: -0.5, y: -0.35, theta: 0.0}

planner:
  time_limit: 300
  seed: 1

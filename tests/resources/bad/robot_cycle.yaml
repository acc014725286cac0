# SPDX-License-Identifier: BSD-3-Clause
# Bad input: a problem whose robot URDF has links in a cycle (robot_cycle.urdf); loading reports the URDF's line.
name: robot_cycle
robot:
  urdf: robot_cycle.urdf
  group: {base_link: a, tip_link: b}
object: {name: cube, shapes: [{box: [0.1, 0.1, 0.1]}]}
grasps: [{name: top}]
placements: [{name: floor, x: [0, 0], y: [0, 0], theta: [0, 0]}]
start: {robot: [0], object: {region: floor, x: 0, y: 0, theta: 0}}
goal: {robot: [0], object: {region: floor, x: 0, y: 0, theta: 0}}

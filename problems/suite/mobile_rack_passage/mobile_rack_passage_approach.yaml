# SPDX-License-Identifier: BSD-3-Clause
# mobile_rack_passage.yaml with approach, retreat, lift and set-down motions (docs/problem-format.md, "Approach,
# retreat and lift"): the hand comes down 0.03-0.06 m along the gripper's x axis onto the bar, and the bar is lifted
# 0.03 m off the bench and off the goal table. The rack has no lift: the bar only slides out of it, a transfer that
# starts on its support. Everything else is mobile_rack_passage.yaml's; measured against it in
# problems/suite/README.md ("Approach motions").
# Suite: the mobile UR5 of mobile_far_tables (9 DOF) pulls a 1 m bar out of a rack and carries it through a door.
# - The rack is a tunnel (0.07 m wide, 0.06 m high inside, 0.8 m long) on a 1.8 m bench; the bar lies in it with
#   0.25 m sticking out. The hand reaches the bar only outside the tunnel, by the end that sticks out, and slides
#   it out along its axis (the rack region allows only that) onto the bench.
# - The door in the wall (0.9 m wide) is narrower than the bar: the bar goes through lengthwise, pointing through
#   the door, and is laid on the goal table across the robot's way (along y).
# Each half alone is a problem of this folder: mobile_rack_passage_pull.yaml (the bar out of the tunnel onto the
# bench) and mobile_rack_passage_pass.yaml (from the bench through the door).
name: mobile_rack_passage_approach

packages:
  example-robot-data: ${OMPL_MANIP_SHARED_DATA}/robots/ur5

robot:
  urdf: ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf
  srdf:
    - ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/srdf/ur5_gripper.srdf
    - ../common/mobile_ur5.srdf
  base_pose: {xyz: [0, 0, 0.45]}
  tools:
    - name: cart
      parent: base_link
      shapes:
        - box: [0.6, 0.5, 0.42]
          origin: {xyz: [-0.15, 0, -0.22]}
  joint_limits:
    base/x: [-2.5, 2.5]
    base/y: [-1.5, 1.5]
    base/theta: [-6.2831853071796, 6.2831853071796]
  group: {srdf_group: mobile_arm}
  gripper:
    offset: {xyz: [0, 0, 0.055], quat: [0.5, -0.5, -0.5, -0.5]}
    links: [tool0]

object:
  name: bar
  shapes:
    - box: [1.0, 0.04, 0.04]

scene:
  - name: floor
    pose: {xyz: [0, 0, -0.01]}
    shapes: [{box: [6, 4, 0.02]}]
  - name: rack                       # bench x in [-2.4, -0.6], y in [0.7, 1.3], top at z = 0.4; tunnel over
    shapes:                          # x in [-2.4, -1.6] around y = 1.0, inside 0.07 (y) x 0.06 (z)
      - box: [1.8, 0.6, 0.4]
        origin: {xyz: [-1.5, 1.0, 0.2]}
      - box: [0.8, 0.1, 0.08]        # tunnel sides, y in [0.865, 0.965] and [1.035, 1.135]
        origin: {xyz: [-2.0, 0.915, 0.44]}
      - box: [0.8, 0.1, 0.08]
        origin: {xyz: [-2.0, 1.085, 0.44]}
      - box: [0.8, 0.27, 0.02]       # roof, z in [0.46, 0.48]
        origin: {xyz: [-2.0, 1.0, 0.47]}
  - name: wall                       # x in [0.45, 0.55], 2 m high; door y in [-0.45, 0.45]
    shapes:
      - box: [0.1, 1.55, 2.0]
        origin: {xyz: [0.5, -1.225, 1.0]}
      - box: [0.1, 1.55, 2.0]
        origin: {xyz: [0.5, 1.225, 1.0]}
  - name: goal_table                 # top 0.5 x 1.4 m at z = 0.4
    pose: {xyz: [1.95, 0, 0.2]}
    shapes: [{box: [0.5, 1.4, 0.4]}]

grasps:
  # Pose of the gripper frame in the bar frame (its centre, x along it): from above, fingers on its y faces,
  # anywhere along it; the hand a little turned about the vertical, or turned by half a turn.
  - name: along
    base: {quat: [0.707106781186548, 0, 0.707106781186548, 0]}
    params:
      - {name: along, translate: z, interval: [-0.45, 0.45]}
      - {name: yaw, rotate: x, interval: [-0.3, 0.3]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}
  - name: along_flipped
    base: {quat: [0, 0.707106781186548, 0, -0.707106781186548]}
    params:
      - {name: along, translate: z, interval: [-0.45, 0.45]}
      - {name: yaw, rotate: x, interval: [-0.3, 0.3]}
    approach: {direction: [1, 0, 0], min: 0.03, max: 0.06}

placements:
  - name: rack                       # in the tunnel's axis: the bar only slides, from 0.25 m out (x = 0) to out
    support: {xyz: [-1.85, 1.0, 0.4]}
    stable: {xyz: [0, 0, 0.02]}
    x: [0, 1.0]
    y: [0, 0]
    theta: [0, 0]
    clearance: 0.002
    support_body: rack
  - name: bench                      # the bench beyond the tunnel, any heading
    lift: {distance: 0.03}
    support: {xyz: [-0.85, 1.0, 0.4]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.2, 0.2]
    y: [-0.2, 0.2]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: rack
  - name: goal_table
    lift: {distance: 0.03}
    support: {xyz: [1.95, 0, 0.4]}
    stable: {xyz: [0, 0, 0.02]}
    x: [-0.1, 0.1]
    y: [-0.2, 0.2]
    theta: [-3.14159265358979, 3.14159265358979]
    clearance: 0.002
    support_body: goal_table

start:
  robot: [-1.45, 0.25, 1.5707963267949, 0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: rack, x: 0.0, y: 0.0, theta: 0.0}
goal:
  robot: [1.3, 0, 0, 0, -1.5707963267949, 1.5707963267949, -1.5707963267949, -1.5707963267949, 0]
  object: {region: goal_table, x: 0.0, y: 0.0, theta: 1.5707963267949}

planner:
  time_limit: 60
  seed: 1

# SPDX-License-Identifier: BSD-3-Clause
# A complete, commented ompl_manip problem file (schema: docs/problem-format.md). It uses every key of the
# format once; tests/problem/test_problem_loader.cpp loads it. Paths are relative to this file.
# Units: metres and radians. Poses: {xyz: [x, y, z], rpy: [roll, pitch, yaw]} (URDF convention) or
# {xyz: [x, y, z], quat: [w, x, y, z]}; a missing xyz is 0, a missing rotation is the identity.

name: example                      # required: a name for logs and outputs

# Optional. Directories searched (in this order, after this file's directory) for relative paths of this file,
# and by the URDF loader for package:// and relative mesh URIs.
resource_paths:
  - ../tests/resources/urdf
# Optional. package://NAME/rest -> DIR/rest. Relative DIRs are relative to this file.
packages:
  ompl_manip_tests: ../tests/resources

robot:
  # Required. "${OMPL_MANIP_SHARED_DATA}" expands to that environment variable (default: the build-time data
  # directory), e.g. ${OMPL_MANIP_SHARED_DATA}/robots/ur5/robots/ur_description/urdf/ur5_gripper.urdf.
  urdf: package://ompl_manip_tests/urdf/test_scara_4dof.urdf
  srdf: [test_scara_4dof.srdf]     # optional: one SRDF or a list, read in order (found via resource_paths):
                                   # <disable_collisions>, <virtual_joint> (planar/floating base) and <group>
  base_pose: {xyz: [0, 0, 0], quat: [1, 0, 0, 0]}   # optional: pose of the robot's root link in the world
  tools:                           # optional: bodies fixed to a link (e.g. a gripper for a robot that has none)
    - name: camera                 # a one-link tool made of shapes (or 'urdf: FILE': its links join the robot)
      parent: forearm              # the link it is fixed to ...
      origin: {xyz: [0.1, 0, 0.04]}                 # ... at this pose of the tool link in the parent link frame
      shapes:
        - box: [0.04, 0.03, 0.03]
  ignore_collisions: []            # optional: links whose collision geometry is dropped (e.g. safety zones)
  joint_limits: {elbow: [-2.5, 2.5]}                # optional: new [lower, upper] of joints (planar parts: J/x ...)
  group:                           # required: the joints that plan (or {srdf_group: NAME} from the SRDF)
    base_link: base_link           # required: the chain from base_link ...
    tip_link: gripper              # required: ... to tip_link
    extra_joints: []               # optional: URDF joints planned in addition (e.g. a mobile base), listed first
    fixed: {finger_joint: 0.0}     # optional: values of joints outside the group (others: 0, clamped to limits)
  gripper:                         # optional
    offset: {xyz: [0, 0, -0.07], rpy: [0, 0, 0]}   # gripper frame = tip_link frame * offset
    links: [gripper, finger_left, finger_right]     # links allowed to touch the grasped object
                                                    # (default: tip_link and every link below it)

object:                            # required: the movable object, from shapes (or {name: bar, urdf: FILE})
  name: bar
  shapes:
    - box: [0.6, 0.04, 0.04]       # full side lengths, centred on the origin
      origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}      # optional: pose of the shape in the object frame

scene:                             # optional: static bodies, each from shapes or a URDF with fixed joints only
  - name: table
    pose: {xyz: [0.2, 0.2, -0.025], rpy: [0, 0, 0]} # optional: pose of the body in the world
    shapes:
      - {box: [2.4, 2.4, 0.05]}
  - name: post
    pose: {xyz: [-0.6, -0.6, 0.0]}
    shapes:
      - cylinder: {radius: 0.03, length: 0.3}       # along z, centred on the origin
        origin: {xyz: [0, 0, 0.15]}
      - sphere: 0.05
        origin: {xyz: [0, 0, 0.35]}
  - name: wedge
    pose: {xyz: [-0.6, 0.6, 0.0], rpy: [0, 0, 0.5]}
    shapes:
      - mesh: {file: test_wedge.stl, scale: [1.0, 1.0, 2.0]}   # STL, OBJ or COLLADA; scale per axis
  - name: spare_bar                # a URDF body: all its links' geometry in its root link frame
    urdf: test_bar.urdf
    pose: {xyz: [-0.5, 0.0, 0.022]}

grasps:                            # required, at least one continuous grasp class
  # Pose of the gripper frame in the object frame: base * M_1(q_1) * M_2(q_2) * ..., each M a translation along
  # or a rotation about an axis (x, y or z) of the frame built so far, each q in its interval.
  - name: along
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
    params:
      - {name: along, translate: x, interval: [-0.25, 0.25]}
      - {name: yaw, rotate: z, interval: [-0.5, 0.5]}
    # Optional: the gripper comes to each grasp of this class straight along this direction (gripper frame; here
    # down: the gripper's z is up) for min to max metres, the fingers open; and leaves a release the way it came
    # (the approach reversed) unless `retreat` says otherwise.
    approach: {direction: [0, 0, -1], min: 0.02, max: 0.06}
  - name: along_flipped            # the same grasp, hand turned by half a turn
    base: {rpy: [0, 0, 3.14159265358979]}
    params:
      - {name: along, translate: x, interval: [-0.25, 0.25]}
    retreat: {direction: [0, 0, 1], min: 0.01, max: 0.05}   # optional: a straight retreat after each release
  # A grasp about an axis that does not pass through the gripper frame (as around a cylinder): move to a point of
  # the axis, rotate about it, then go out to the gripper frame by a fixed translation (an interval with
  # lower == upper). Here the frame turns about the bar's long axis (x) and stays 0.02 m from it. (This 4-DOF
  # robot cannot roll its hand, so only roll = 0 is reachable: the class shows the form.)
  - name: around
    params:
      - {name: along, translate: x, interval: [-0.25, 0.25]}   # a point of the axis
      - {name: roll, rotate: x, interval: [-0.6, 0.6]}         # about the axis ...
      - {name: standoff, translate: z, interval: [0.02, 0.02]} # ... then 0.02 m out along the turned z (fixed)

placements:                        # required, at least one continuous placement region
  # World pose of the object: support * Trans(x, y, clearance) * Rz(theta) * stable.
  - name: table
    support: {xyz: [0, 0, 0], rpy: [0, 0, 0]}      # the support frame: x-y plane on the surface, z up
    stable: {xyz: [0, 0, 0.02], rpy: [0, 0, 0]}    # a stable pose of the object resting on z = 0
    x: [-0.9, 1.1]                 # rectangle in the support frame, metres
    y: [-0.9, 1.1]
    theta: [-3.14159265358979, 3.14159265358979]   # rotation about the support's z axis, radians
    clearance: 0.002               # optional (default 0.001): the object is held this high above the surface
    support_body: table            # optional: the scene body it rests on (default: any); the centre of the
                                   # object's bounding box must be over it everywhere in the region
    lift: {direction: [0, 0, 1], distance: 0.03}    # optional: the object leaves (and reaches) the region by a
                                   # straight lift (set-down) of this length along this world direction (default:
                                   # the support's +z); distance 0 or no lift: none (e.g. a push along the floor)

start:                             # required
  robot: [-1.5, 1.2, 0.05, 0.0]    # group variables, in PlanningGroup order (extra joints, then base -> tip)
  object: {region: table, x: 0.45, y: -0.25, theta: 0.4}
goal:                              # required
  robot: [1.8, -0.8, 0.05, 0.0]
  object: {region: table, x: -0.15, y: 0.45, theta: -0.6}

planner:                           # optional
  time_limit: 5.0                  # default 10 (s): used by the command-line tool and the demos
  seed: 42                         # default 1: ompl::RNG seed
  params: {max_nodes: 200}         # ManipulationPlanner parameters by name (checked by the planner setup)
  collision:
    robot_meshes: convex_hull      # convex_hull (default) or mesh: how robot link meshes are checked

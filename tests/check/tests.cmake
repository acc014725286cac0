# SPDX-License-Identifier: BSD-3-Clause
# Tests of `ompl_manip check` (docs/cli.md): the reasons a state is invalid, the reachability report, bad options.
# Each runs the built executable through tests/cli/run_cli.sh (exit code and output lines).
if(NOT TARGET ompl_manip_cli)
  return()
endif()

set(_check_cli $<TARGET_FILE:ompl_manip_cli>)
set(_check_res ${CMAKE_CURRENT_LIST_DIR}/../resources/problems)
set(_check_bad ${CMAKE_CURRENT_LIST_DIR}/../resources/bad)

# check_cli_test(name CODE c REGEX r... ARGS a...): `ompl_manip check a...` exits with c and each regex matches.
function(check_cli_test name)
  cmake_parse_arguments(T "" "CODE" "REGEX;ARGS" ${ARGN})
  add_test(NAME check.${name}
    COMMAND bash ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../cli/run_cli.sh ${T_CODE} ${T_REGEX} -- ${_check_cli} check ${T_ARGS})
  set_tests_properties(check.${name} PROPERTIES TIMEOUT 120)
endfunction()

check_cli_test(start_and_goal_valid CODE 0 REGEX "^start: valid" "^goal: valid" "gripper frame in the world: xyz="
  ARGS ${_check_res}/regrasp.yaml)
# The start of this problem collides with the pillar: the pair is named, exit code 4.
check_cli_test(start_collision_named CODE 4
  REGEX "^start: INVALID" "^  collision: link 'tool' with scene body 'pillar' \\(" "^goal: valid"
  ARGS ${_check_res}/validator_gantry_start_collision.yaml)
check_cli_test(joints_bounds_and_pairs CODE 4
  REGEX "^joints \\(object at rest at table,0.75,0,0\\): INVALID"
        "^  joint 'elbow' \\(q\\[1\\]\\) = 3 is outside its limits \\[-2.6, 2.6\\]"
        "^  collision: link 'upper_arm' with link 'quill'"
  ARGS ${_check_res}/regrasp.yaml --joints 0,3,0.05,0 --placement table,0.75,0,0)
check_cli_test(joints_holding_a_grasp CODE 0 REGEX "^joints \\(object held with grasp along,0.1,0\\): valid"
  ARGS ${_check_res}/regrasp.yaml --joints -1,1,0.05,0 --grasp along,0.1,0)
check_cli_test(reachability_table CODE 0
  REGEX "^reachability: 8 samples per grasp class x region \\(seed 3\\)"
        "^  along +table +[0-9]+/8 \\([0-9]+ %\\) +[0-9]+/8" "^  along +far_table +0/8 \\(0 %\\) +0/8 \\(0 %\\)"
  ARGS ${_check_res}/infeasible.yaml --reachability --samples 8 --seed 3)
# Bad input: exit 2, the message names the option.
check_cli_test(bad_joints CODE 2 REGEX "^error: command line: --joints: expected 4 comma-separated values \\(shoulder, elbow, wrist_slide, wrist\\), got 3"
  ARGS ${_check_res}/regrasp.yaml --joints 0,1,2)
check_cli_test(bad_joint_value CODE 2 REGEX "^error: command line: --joints: expected a finite number for 'elbow', got 'x'"
  ARGS ${_check_res}/regrasp.yaml --joints 0,x,0,0)
check_cli_test(bad_region CODE 2 REGEX "^error: command line: --placement: unknown placement region 'shelf' \\(placement regions: table\\)"
  ARGS ${_check_res}/regrasp.yaml --joints 0,1,0,0 --placement shelf,0,0,0)
check_cli_test(placement_needs_joints CODE 2 REGEX "^error: command line: --placement: only with --joints"
  ARGS ${_check_res}/regrasp.yaml --placement table,0,0,0)
check_cli_test(bad_grasp_size CODE 2 REGEX "^error: command line: --grasp: expected class,p1,...: grasp class 'along' has 2 parameters, got 1"
  ARGS ${_check_res}/regrasp.yaml --joints 0,1,0,0 --grasp along,0.1)
# A robot URDF whose links form a cycle: a load error naming the URDF, not a crash.
check_cli_test(robot_cycle_is_bad_input CODE 2 REGEX "^error: .*robot_cycle\\.urdf:8: joint 'b_c': the joints form a cycle of links"
  ARGS ${_check_bad}/robot_cycle.yaml)
# The bad-input cases of tests/resources/bad: each a load error (exit 2) naming the file, the line and the key.
check_cli_test(bad_theta_too_wide CODE 2
  REGEX "^error: .*theta_too_wide\\.yaml:32: placements\\[0\\]\\.theta: expected an interval at most 2 pi wide"
  ARGS ${_check_bad}/theta_too_wide.yaml)
check_cli_test(bad_huge_region CODE 2
  REGEX "^error: .*huge_region\\.yaml:30: placements\\[0\\]\\.x\\[0\\]: expected a number of magnitude at most 1000000, got '-1e308'"
  ARGS ${_check_bad}/huge_region.yaml)
check_cli_test(bad_huge_grasp CODE 2 REGEX "^error: .*huge_grasp\\.yaml:24: grasps\\[0\\]\\.params\\[0\\]\\.interval\\[1\\]: "
  ARGS ${_check_bad}/huge_grasp.yaml)
check_cli_test(bad_huge_box CODE 2 REGEX "^error: .*huge_box\\.yaml:18: scene\\[0\\]\\.shapes\\[0\\]\\.box\\[1\\]: "
  ARGS ${_check_bad}/huge_box.yaml)
check_cli_test(bad_object_cycle CODE 2
  REGEX "^error: .*object_cycle\\.urdf:7: joint 'b_c': the joints form a cycle of links b -> c -> b"
  ARGS ${_check_bad}/object_cycle.yaml)
check_cli_test(bad_two_parents CODE 2
  REGEX "^error: .*two_parents\\.urdf:13: link 'forearm': has two parent joints, 'elbow' and 'shortcut'"
  ARGS ${_check_bad}/two_parents.yaml)
check_cli_test(bad_overhang CODE 2
  REGEX "^error: .*overhang\\.yaml:27: placements\\[0\\]: the object is not supported at x = 1\\.5, y = -0\\.9"
  ARGS ${_check_bad}/overhang.yaml)

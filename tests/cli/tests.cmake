# SPDX-License-Identifier: BSD-3-Clause
# Tests of the ompl_manip command-line tool (docs/cli.md): exit codes and messages, run on the built executable.
if(NOT TARGET ompl_manip_cli)
  return()
endif()

set(_cli $<TARGET_FILE:ompl_manip_cli>)
set(_run bash ${CMAKE_CURRENT_LIST_DIR}/run_cli.sh)
set(_res ${CMAKE_CURRENT_LIST_DIR}/../resources)
set(_gantry ${_res}/problems/validator_gantry.yaml)

# ompl_manip_cli_test(name CODE c REGEX r... ARGS a...): runs `ompl_manip a...`, expects exit code c and each regex
# r (grep -E) to match a line of stdout+stderr ("!r": no line may match).
function(ompl_manip_cli_test name)
  cmake_parse_arguments(T "" "CODE" "REGEX;ARGS" ${ARGN})
  add_test(NAME cli.${name} COMMAND ${_run} ${T_CODE} ${T_REGEX} -- ${_cli} ${T_ARGS})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 120)
endfunction()

ompl_manip_cli_test(help CODE 0 REGEX "Exit codes:" "4  plan: invalid start or goal" ARGS --help)
ompl_manip_cli_test(no_subcommand CODE 2 REGEX "A subcommand is required" ARGS)
ompl_manip_cli_test(info CODE 0 REGEX "^robot: validator_gantry" "^group: 4 joints" "^grasp classes: 1" "slide: translate x in \\[-0.06, 0.06\\]"
  "^start: robot \\[0, 0, 0.3, 0\\], object region 'table' x=-0.3 y=0 theta=0" ARGS info ${_gantry})
# Bad input: exit 2, the message names the file and the key; never a crash.
ompl_manip_cli_test(bad_path_file_names_file_and_key CODE 2
  REGEX "^error: .*validator_gantry_bad_region\\.path\\.json: segments\\[2\\]\\.placement\\.region: expected a placement region of problem 'validator_gantry' \\(table\\), got 'shelf'"
  ARGS validate ${_gantry} ${_res}/paths/validator_gantry_bad_region.path.json)
ompl_manip_cli_test(missing_path_file CODE 2 REGEX "^error: .*no_such_path\\.json: cannot open the file"
  ARGS validate ${_gantry} ${CMAKE_CURRENT_BINARY_DIR}/no_such_path.json)
ompl_manip_cli_test(missing_problem_file CODE 2 REGEX "^error: .*no_such_problem\\.yaml"
  ARGS info ${CMAKE_CURRENT_BINARY_DIR}/no_such_problem.yaml)
ompl_manip_cli_test(bad_option_value CODE 2 REGEX "--resolution"
  ARGS validate ${_gantry} ${_res}/paths/validator_gantry.path.json --resolution -1)
# Validation: exit 0 for a valid path, 3 with each error for a corrupted one.
ompl_manip_cli_test(validate_valid CODE 0 REGEX "^segments: 3 \\(transits 2, transfers 1\\), regrasps 0" "^result: valid" "!^error"
  ARGS validate ${_gantry} ${_res}/paths/validator_gantry.path.json)
ompl_manip_cli_test(validate_corrupted CODE 3
  REGEX "^error: segments\\[2\\] motion waypoints\\[2\\] -> waypoints\\[3\\]: collision between 'tool' and 'pillar'"
        "^result: INVALID \\(1 error\\)"
  ARGS validate ${_gantry} ${_res}/paths/validator_gantry_collision.path.json)
# At a resolution coarser than the colliding motion only its (collision-free) ends are checked.
ompl_manip_cli_test(validate_resolution CODE 0 REGEX "^result: valid"
  ARGS validate ${_gantry} ${_res}/paths/validator_gantry_collision.path.json --resolution 0.5)

# Planning (tests/resources/problems/ by helper "problem"). pick_place: solved, and the written path passes the
# independent validator; the HTML replay and the graph are written too.
set(_problems ${_res}/problems)
add_test(NAME cli.plan_pick_place_validates
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/plan_and_validate.sh ${_cli} ${_problems}/pick_place.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_pick_place --seed 2 --time 10
          --html pick_place.html --graph pick_place.graphml)
set_tests_properties(cli.plan_pick_place_validates PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "PASS")
ompl_manip_cli_test(plan_infeasible_not_solved CODE 1 REGEX "^status: " "^not solved: no path written"
  ARGS plan ${_problems}/infeasible.yaml --time 1 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_infeasible.path.json)
ompl_manip_cli_test(plan_invalid_start CODE 4 REGEX "^status: Invalid start"
  ARGS plan ${_problems}/validator_gantry_start_collision.yaml --time 1 --quiet
       --out ${CMAKE_CURRENT_BINARY_DIR}/cli_start_collision.path.json)
# An unknown --param is the command line's fault, not the problem file's planner.params.
ompl_manip_cli_test(plan_unknown_parameter CODE 2
  REGEX "^error: command line: --param no_such_param: unknown planner parameter 'no_such_param' \\(known: " "!planner\\.params"
  ARGS plan ${_problems}/pick_place.yaml --param no_such_param=1 --quiet)
ompl_manip_cli_test(params_unknown_parameter CODE 2
  REGEX "^error: command line: --param foo: unknown planner parameter 'foo'"
  ARGS params ${_problems}/pick_place.yaml --param foo=1)
ompl_manip_cli_test(plan_parameter_given_twice CODE 2
  REGEX "^error: command line: --param max_nodes: given twice \\('max_nodes=5' and 'max_nodes=6'\\)"
  ARGS plan ${_problems}/pick_place.yaml --param max_nodes=5 --param max_nodes=6 --quiet)
ompl_manip_cli_test(plan_bad_param_syntax CODE 2 REGEX "^error: command line: --param: expected name=value, got 'oops'"
  ARGS plan ${_problems}/pick_place.yaml --param oops --quiet)
ompl_manip_cli_test(plan_bad_graph_extension CODE 2 REGEX "^error: command line: --graph: expected a file ending in"
  ARGS plan ${_problems}/pick_place.yaml --graph out.txt --quiet)
ompl_manip_cli_test(plan_unknown_subplanner CODE 2 REGEX "^error: .*unknown planner 'NoSuchPlanner'"
  ARGS plan ${_problems}/pick_place.yaml --planner NoSuchPlanner --quiet)

# params: every planner parameter with the value a plan would use (default < problem's planner.params < --param)
ompl_manip_cli_test(params_lists_defaults_and_overrides CODE 0
  REGEX "^planner parameters of ManipulationPlanner for 'pick_place'" "^  lazy_transits = 1  \\[0,1\\]$"
        "^  removal_queries = 4  \\[0:1000\\]$" "^  max_nodes = 77  " "^  transit_planner = RRTConnect"
  ARGS params ${_problems}/pick_place.yaml --param max_nodes=77)
ompl_manip_cli_test(params_bad_value CODE 2 REGEX "^error: command line: --param regrasp_cost: bad value '-1': regrasp_cost: -1 is out of range: expected a real number in \\[0, 100\\]$"
  ARGS params ${_problems}/pick_place.yaml --param regrasp_cost=-1)

# A seed fixes the run under load (two busy loops on both cores), with one thread and with threads=2: every budget
# inside the planner counts work (collision checks), none is time. Run alone: the busy loops would slow other tests.
set(_same_seed_problems ${_res}/problems/pick_place.yaml ${_res}/problems/regrasp.yaml
  ${PROJECT_SOURCE_DIR}/problems/robr/robr.yaml ${PROJECT_SOURCE_DIR}/problems/mobm/mobm.yaml
  ${PROJECT_SOURCE_DIR}/problems/cage/cage.yaml)
# and runs through the second planners (LBKPIECE1, which has generators of its own): hpp_wall_window, whose
# exploration stalls (its transfers through the window then run stall_transfer_planner) and whose goal transits run
# query_transit_planner (seed 3: about 9 s alone with one thread, 2 s with two); approach_walls with a 1e-4 RRTConnect
# step for the transits, so that every planned query transit runs query_transit_planner after the first (seed 3:
# about 7 s alone, and a time-out with query_transit_planner=none)
if(EXISTS ${OMPL_MANIP_SHARED_DATA}/robots)
  list(APPEND _same_seed_problems ${PROJECT_SOURCE_DIR}/problems/ur5/ur5.yaml)  # the shared UR5
  list(APPEND _same_seed_problems ${PROJECT_SOURCE_DIR}/problems/suite/hpp_wall_window/hpp_wall_window.yaml)
endif()
list(APPEND _same_seed_problems ${_res}/problems/approach_walls.yaml@transit_planner.range=0.0001)
add_test(NAME cli.same_seed_same_path_under_load
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/same_seed_under_load.sh ${_cli} ${_same_seed_problems})
set_tests_properties(cli.same_seed_same_path_under_load PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
  ENVIRONMENT "OMPL_MANIP_SHARED_DATA=${OMPL_MANIP_SHARED_DATA}")
# Bad input in the command line and the files (tests/resources/bad/): exit 2 with file, key and what was expected,
# before any planning ("planning ..." and "status:" never printed).
set(_bad ${_res}/bad)
set(_no_dir ${CMAKE_CURRENT_BINARY_DIR}/no_such_dir)
foreach(t nan 0 -1 1e10 inf 5s)
  ompl_manip_cli_test(plan_time_${t} CODE 2
    REGEX "^error: command line: --time: expected a time limit in seconds in \\(0, 1e\\+09., got '?(nan|0|-1|1e\\+10|inf|5s)'?$"
          "!^status:" "!^planning "
    ARGS plan ${_problems}/pick_place.yaml --time ${t} --out ${_no_dir}/x.json)
endforeach()
ompl_manip_cli_test(plan_problem_time_limit_1e308 CODE 2
  REGEX "^error: .*time_limit_1e308\\.yaml:[0-9]+: planner\\.time_limit: expected a number of magnitude at most 1000000, got '1e308'$"
        "!^status:"
  ARGS plan ${_bad}/time_limit_1e308.yaml)
foreach(seed 4294967296 9223372036854775808 18446744073709551616 -1 0 12abc)
  ompl_manip_cli_test(plan_seed_${seed} CODE 2
    REGEX "^error: command line: --seed: expected an integer in \\[1, 4294967295\\], got '?${seed}'?$" "!^status:"
    ARGS plan ${_problems}/pick_place.yaml --seed ${seed} --quiet)
endforeach()
ompl_manip_cli_test(plan_seed_largest CODE 1 REGEX "^status: " "!^error"
  ARGS plan ${_problems}/infeasible.yaml --seed 4294967295 --time 1 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_seed_largest.path.json)
foreach(opt out html graph)
  ompl_manip_cli_test(plan_unwritable_${opt} CODE 2
    REGEX "^error: command line: --${opt}: cannot write '.*no_such_dir/x\\.dot': directory '.*no_such_dir' does not exist$"
          "!^status:" "!^planning "
    ARGS plan ${_problems}/pick_place.yaml --${opt} ${_no_dir}/x.dot)
endforeach()
ompl_manip_cli_test(plan_output_is_a_directory CODE 2 REGEX "^error: command line: --out: cannot write '.*': it is a directory$"
  ARGS plan ${_problems}/pick_place.yaml --out ${CMAKE_CURRENT_BINARY_DIR})
ompl_manip_cli_test(info_truncated_ascii_stl CODE 2
  REGEX "^error: .*truncated_mesh_object\\.yaml:[0-9]+: object\\.shapes\\[0\\]\\.mesh\\.file: .*truncated_ascii\\.stl: malformed ASCII STL: truncated: the file ends inside the facet of line 16"
  ARGS info ${_bad}/truncated_mesh_object.yaml)
ompl_manip_cli_test(plan_truncated_ascii_stl CODE 2 REGEX "truncated_ascii\\.stl: malformed ASCII STL: truncated" "!^status:"
  ARGS plan ${_bad}/truncated_mesh_object.yaml --quiet)
ompl_manip_cli_test(validate_deep_nesting CODE 2
  REGEX "^error: .*deep_nesting\\.path\\.json: (\\[0\\]){16}: arrays and objects nested deeper than 16 levels"
  ARGS validate ${_gantry} ${_bad}/deep_nesting.path.json)
ompl_manip_cli_test(validate_duplicate_key CODE 2
  REGEX "^error: .*duplicate_key\\.path\\.json: segments\\[0\\]\\.placement\\.x: duplicate key"
  ARGS validate ${_gantry} ${_bad}/duplicate_key.path.json)

# SIGINT: status "interrupted", graph statistics, exit 1 (the infeasible problem with limits it never reaches).
add_test(NAME cli.plan_interrupted
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/interrupt.sh ${_cli} ${_problems}/infeasible.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupt --param max_ntry=1000000000 --param max_nodes=1000000000)
set_tests_properties(cli.plan_interrupted PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "PASS")
# One seed, one path file, byte for byte.
add_test(NAME cli.plan_same_seed_same_bytes
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/same_seed_same_bytes.sh ${_cli} ${_gantry}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_same_seed --seed 1 --time 10 --param subquery_budget_factor=0
          --param shortcut_steps=0)
set_tests_properties(cli.plan_same_seed_same_bytes PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "PASS")
# A URDF without a root link (urdfdom leaks on this path: .ci/lsan.supp) is bad input naming the URDF.
ompl_manip_cli_test(info_no_root_link CODE 2
  REGEX "^error: .*no_root_link\\.urdf: urdfdom could not parse the URDF: .*No root link found"
  ARGS info ${_bad}/no_root_link_object.yaml)

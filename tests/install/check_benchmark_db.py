#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Checks the database that ompl_benchmark_statistics made from benchmark_example's log (tests/install):
the experiment's version is "OMPL <version>", the status enum names every status (ABORT as "Aborted"), both
planner configurations ran every run of the default Request and solved it, the solution and the simplified
solution are correct (PathGeometric::check) and simplification did not lengthen the path, and the columns that
ManipulationPlanner::postRunEvent adds are there with plausible values.

Usage: check_benchmark_db.py DB OMPL_VERSION RUNS PLANNER [PLANNER ...]"""
import sqlite3
import statistics
import sys

db_file, ompl_version, runs, planners = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
db = sqlite3.connect(db_file)
errors = []


def expect(condition, message):
    if not condition:
        errors.append(message)


versions = [row[0] for row in db.execute("SELECT version FROM experiments")]
expect(versions == ["OMPL " + ompl_version], f"experiment versions {versions}, expected ['OMPL {ompl_version}']")

status = dict(db.execute("SELECT value, description FROM enums WHERE name = 'status'"))
print("status enum:", "|".join(status[v] for v in sorted(status)))
expect(status.get(8) == "Aborted", f"status 8 (ABORT) is {status.get(8)!r}, expected 'Aborted'")
expect(status.get(6) == "Exact solution", f"status 6 is {status.get(6)!r}, expected 'Exact solution'")
unknown = [v for v, d in status.items() if d == "Unknown status" and v != 0]
expect(not unknown, f"statuses named 'Unknown status' besides UNKNOWN: {unknown}")

columns = {row[1] for row in db.execute("PRAGMA table_info(runs)")}
custom = ["nodes", "components", "manipulation_paths", "regrasps", "time_cgcp", "time_transit", "time_transfer",
          "path_segments"]
for column in custom + ["status", "solved", "correct_solution", "simplified_correct_solution", "solution_length",
                        "simplified_solution_length", "simplification_time", "time"]:
    expect(column in columns, f"runs has no column {column}")
if errors:
    sys.exit("\n".join(errors))

names = dict(db.execute("SELECT id, name FROM plannerConfigs"))
expect(sorted(names.values()) == sorted("geometric_" + p for p in planners),
       f"planner configurations {sorted(names.values())}, expected {planners}")
for pid, name in sorted(names.items()):
    rows = db.execute(
        "SELECT r.solved, r.correct_solution, r.simplified_correct_solution, r.solution_length, "
        "r.simplified_solution_length, r.simplification_time, r.time, r.nodes, r.components, r.manipulation_paths, "
        "r.regrasps, r.path_segments, e.description FROM runs r JOIN enums e ON e.name = 'status' AND "
        "e.value = r.status WHERE r.plannerid = ?", (pid,)).fetchall()
    expect(len(rows) == runs, f"{name}: {len(rows)} runs, expected {runs}")
    statuses = {}
    for row in rows:
        statuses[row[12]] = statuses.get(row[12], 0) + 1
    solved = [r for r in rows if r[0] == 1]
    expect(len(solved) == len(rows), f"{name}: {len(rows) - len(solved)} runs unsolved ({statuses})")
    for r in solved:
        expect(r[1] == 1 and r[2] == 1, f"{name}: a solved run with correct {r[1]}, simplified correct {r[2]}")
        expect(r[4] <= r[3] + 1e-9, f"{name}: simplification lengthened a path from {r[3]} to {r[4]}")
        expect(r[7] >= 1 and r[8] >= 1 and r[9] >= 1 and r[10] >= 0 and r[11] >= 1,
               f"{name}: implausible nodes/components/manipulation paths/regrasps/segments {r[7:12]}")
    if solved:
        print(f"{name}: {len(rows)} runs, statuses {statuses}, median time {statistics.median(r[6] for r in rows):.3f}"
              f" s, simplification median {statistics.median(r[5] for r in solved) * 1e3:.2f} ms max "
              f"{max(r[5] for r in solved) * 1e3:.2f} ms, length median {statistics.median(r[3] for r in solved):.3f}"
              f" -> {statistics.median(r[4] for r in solved):.3f}, median nodes "
              f"{statistics.median(r[7] for r in solved)}, regrasps max {max(r[10] for r in solved)}")
if errors:
    sys.exit("\n".join(errors))
print("benchmark database checked")

// SPDX-License-Identifier: BSD-3-Clause
// MobM demo: a 9-DOF mobile manipulator hands a big frame over a wall (through a window) and regrasps it from the other
// side. Usage: mobm_demo [problem.yaml] [--out-dir DIR] [--time SECONDS] [--seed N] [--param NAME=VALUE]... (default
// problem: problems/mobm/mobm.yaml). Prints the Figure 10 row; writes mobm_path.json, mobm_replay.html, mobm_graph.dot
// and mobm_graph.png into DIR.
#include "DemoCommon.h"

int main(int argc, char **argv)
{
    return ompl_manip::demo::runDemo("mobm", argc, argv);
}

// SPDX-License-Identifier: BSD-3-Clause
// UR5 demo: the UR5 turns HPP's open box upside down on the table, regrasping it lying on its side.
// Usage: ur5_demo [problem.yaml] [--out-dir DIR] [--time SECONDS] [--seed N] [--param NAME=VALUE]...
// (default problem: problems/ur5/ur5.yaml). Prints the Figure 10 row; writes ur5_path.json, ur5_replay.html,
// ur5_graph.dot and ur5_graph.png into DIR.
#include "DemoCommon.h"

int main(int argc, char **argv)
{
    return ompl_manip::demo::runDemo("ur5", argc, argv);
}

// SPDX-License-Identifier: BSD-3-Clause
// Cage demo: the bar is slid out of the cage on the floor with many regrasps, carried to the goal, and the arm returns
// home. Usage: cage_demo [problem.yaml] [--out-dir DIR] [--time SECONDS] [--seed N] [--param NAME=VALUE]... (default
// problem: problems/cage/cage.yaml). Prints the Figure 10 row; writes cage_path.json, cage_replay.html, cage_graph.dot
// and cage_graph.png into DIR.
#include "DemoCommon.h"

int main(int argc, char **argv)
{
    return ompl_manip::demo::runDemo("cage", argc, argv);
}

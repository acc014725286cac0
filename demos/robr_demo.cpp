// SPDX-License-Identifier: BSD-3-Clause
// RoBr demo: a 4-DOF rolling bridge sets a large load down under an arch and regrasps it by its other ring.
// Usage: robr_demo [problem.yaml] [--out-dir DIR] [--time SECONDS] [--seed N] [--param NAME=VALUE]...
// (default problem: problems/robr/robr.yaml). Prints the Figure 10 row; writes robr_path.json, robr_replay.html,
// robr_graph.dot and robr_graph.png into DIR.
#include "DemoCommon.h"

int main(int argc, char **argv)
{
    return ompl_manip::demo::runDemo("robr", argc, argv);
}

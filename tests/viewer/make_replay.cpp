// SPDX-License-Identifier: BSD-3-Clause
// Writes the HTML replay of the hand-made test path (tests/io/ReplayFixture.h, with its approach, retreat, lift and
// set-down segments: withRoles()) on a problem file, with a small manipulation graph drawn in the scene, for the
// browser test (tests/viewer/replay.test.mjs) and the README picture.
// Usage: make_replay PROBLEM.yaml OUT.html
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <iostream>

#include "io/ReplayFixture.h"
#include "ompl_manip/io/HtmlReplay.h"
#include "ompl_manip/planners/ManipulationGraphData.h"

namespace ob = ompl::base;

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: make_replay PROBLEM.yaml OUT.html\n";
        return 2;
    }
    try
    {
        ompl_manip_test::ReplayFixture f = ompl_manip_test::makeReplayFixture(argv[1]);
        f.path = ompl_manip_test::withRoles(f.path);
        // The graph: every waypoint of the path as a node (component = segment index / 2), consecutive ones joined
        // by an edge of the segment's kind.
        const unsigned int dim = static_cast<unsigned int>(f.problem->group->dimension());
        auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
        space->setBounds(-10, 10);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        ob::PlannerData graph(si);
        std::vector<ob::State *> states;
        for (std::size_t s = 0; s < f.path.segments.size(); ++s)
        {
            const auto &seg = f.path.segments[s];
            for (std::size_t i = 0; i < seg.waypoints.size(); ++i)
            {
                ob::State *st = si->allocState();
                for (unsigned int k = 0; k < dim; ++k)
                    st->as<ob::RealVectorStateSpace::StateType>()->values[k] = seg.waypoints[i][k];
                states.push_back(st);
                const unsigned int v = graph.addVertex(ob::PlannerDataVertex(st, static_cast<int>(s / 2)));
                if (i > 0)
                    graph.addEdge(v - 1, v,
                                  ompl_manip::ManipulationGraphEdge(seg.kind == ompl_manip::PathSegment::Kind::Transit
                                                                        ? ompl_manip::ManipulationEdgeKind::Transit
                                                                        : ompl_manip::ManipulationEdgeKind::Transfer));
            }
        }
        ompl_manip::ReplayOptions options;
        options.title = "ompl_manip replay: " + f.problem->name + " (hand-made test path)";
        options.graph = &graph;
        ompl_manip::writeHtmlReplay(*f.problem, f.path, argv[2], options);
        graph.clear();
        for (ob::State *st : states)
            si->freeState(st);
        std::cout << "wrote " << argv[2] << "\n";
        return 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "make_replay: " << e.what() << "\n";
        return 1;
    }
}

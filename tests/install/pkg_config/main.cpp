// SPDX-License-Identifier: BSD-3-Clause
// A program built without CMake against the installed package: c++ main.cpp $(pkg-config --cflags --libs ompl_manip).
// Loads a problem file and prints what it holds, through the installed shared libraries.
#include <iostream>

#include "ompl_manip/problem/ManipulationProblem.h"
#include "ompl_manip/tools/Version.h"
#include "ompl_manip/util/Exception.h"

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    std::cout << ompl_manip::versionText() << std::endl;
    try
    {
        const auto problem = ompl_manip::loadProblem(argv[1]);
        std::cout << "problem " << problem->name << ": " << problem->grasps.size() << " grasp class(es), "
                  << problem->placements.size() << " placement region(s)" << std::endl;
        ompl_manip::loadProblem(std::string(argv[1]) + ".missing");
        return 1;
    }
    catch (const ompl_manip::Exception &e)
    {
        std::cout << "error as expected: " << e.what() << std::endl;
    }
    return 0;
}

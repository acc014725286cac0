// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/PlannerData.h>

#include <string>

#include "ompl_manip/planners/ManipulationGraphData.h"

namespace ompl_manip
{
    /** \brief Kind name of a PlannerData edge: toString(kind) for a ManipulationGraphEdge, "unknown" otherwise. */
    std::string edgeKindName(const ompl::base::PlannerDataEdge &edge);

    /** \brief Colour (#rrggbb) of a component: the \e rank-th distinct vertex tag in vertex order (a fixed
        palette of 12 colours, repeated). */
    std::string componentColor(unsigned int rank);

    /** \brief Colour (#rrggbb) of an edge kind ("cgcp", "transit", "transfer", "transit_transfer", "unknown"). */
    std::string edgeKindColor(const std::string &kind);

    /** \brief Writes the graph as GraphML: one node per vertex (keys "component" = vertex tag, "color",
        "start"/"goal" flags) and one undirected edge per connected vertex pair (an edge stored in both directions
        is written once; keys "kind", "color", "weight"). Throws Exception if the file cannot be written. */
    void writeGraphML(const ompl::base::PlannerData &data, const std::string &file);
    /** \brief GraphML text of writeGraphML(). */
    std::string graphMLString(const ompl::base::PlannerData &data);

    /** \brief Writes the graph in graphviz DOT (undirected): nodes filled with their component colour, edges
        coloured by kind, and a legend (edge kinds and the components). Throws Exception if the file cannot be
        written. */
    void writeGraphviz(const ompl::base::PlannerData &data, const std::string &file);
    /** \brief DOT text of writeGraphviz(). */
    std::string graphvizString(const ompl::base::PlannerData &data);

    /** \brief Renders the DOT graph to a PNG with graphviz's `dot -Tpng` (Debian package graphviz). Throws Exception
        if `dot` is not on the PATH ("install graphviz: scripts/install_deps.sh"), fails, or the file cannot be
        written. */
    void writeGraphPng(const ompl::base::PlannerData &data, const std::string &file);

    /** \brief Full path of the graphviz `dot` program found on the PATH, or "" if there is none. */
    std::string findDotProgram();
}  // namespace ompl_manip

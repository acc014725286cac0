// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/io/GraphExport.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/TextFile.h"

extern char **environ;

namespace ompl_manip
{
    namespace
    {
        const char *const kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                        "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#637939"};
        const char *const kKinds[] = {"cgcp", "transit", "transfer", "transit_transfer", "unknown"};

        /** One undirected edge of the export. */
        struct ExportEdge
        {
            unsigned int a, b;
            std::string kind;
            double weight;
            bool planned;  // false: a lazy transit not planned yet (ManipulationGraphEdge::planned)
        };

        /** Everything the writers need, read once from the PlannerData. */
        struct ExportGraph
        {
            std::vector<int> tags;
            std::vector<unsigned int> rank;  // colour rank of each vertex's component
            std::vector<int> rankTags;       // tag of each rank
            std::vector<bool> start, goal;
            std::vector<ExportEdge> edges;
        };

        ExportGraph readGraph(const ompl::base::PlannerData &data)
        {
            ExportGraph g;
            const unsigned int n = data.numVertices();
            std::map<int, unsigned int> rankOf;
            for (unsigned int i = 0; i < n; ++i)
            {
                const int tag = data.getVertex(i).getTag();
                g.tags.push_back(tag);
                auto it = rankOf.find(tag);
                if (it == rankOf.end())
                {
                    it = rankOf.emplace(tag, static_cast<unsigned int>(g.rankTags.size())).first;
                    g.rankTags.push_back(tag);
                }
                g.rank.push_back(it->second);
                g.start.push_back(data.isStartVertex(i));
                g.goal.push_back(data.isGoalVertex(i));
            }
            for (unsigned int i = 0; i < n; ++i)
            {
                std::vector<unsigned int> out;
                data.getEdges(i, out);
                for (unsigned int j : out)
                {
                    // An undirected graph stores (i, j) and (j, i): write it once.
                    if (j < i && data.edgeExists(j, i))
                        continue;
                    ompl::base::Cost w;
                    double weight = data.getEdgeWeight(i, j, &w) ? w.value() : 1.0;
                    const ompl::base::PlannerDataEdge &edge = data.getEdge(i, j);
                    const auto *me = dynamic_cast<const ManipulationGraphEdge *>(&edge);
                    g.edges.push_back({i, j, edgeKindName(edge), weight, me == nullptr || me->planned});
                }
            }
            return g;
        }

        std::string xmlEscape(const std::string &s)
        {
            std::string out;
            for (char c : s)
            {
                switch (c)
                {
                    case '&':
                        out += "&amp;";
                        break;
                    case '<':
                        out += "&lt;";
                        break;
                    case '>':
                        out += "&gt;";
                        break;
                    case '"':
                        out += "&quot;";
                        break;
                    default:
                        out += c;
                }
            }
            return out;
        }
    }  // namespace

    std::string edgeKindName(const ompl::base::PlannerDataEdge &edge)
    {
        if (const auto *e = dynamic_cast<const ManipulationGraphEdge *>(&edge))
            return toString(e->kind);
        return "unknown";
    }

    std::string componentColor(unsigned int rank)
    {
        return kPalette[rank % (sizeof(kPalette) / sizeof(kPalette[0]))];
    }

    std::string edgeKindColor(const std::string &kind)
    {
        if (kind == "cgcp")
            return "#2ca02c";
        if (kind == "transit")
            return "#1f77b4";
        if (kind == "transfer")
            return "#d62728";
        if (kind == "transit_transfer")
            return "#9467bd";
        return "#7f7f7f";
    }

    std::string graphMLString(const ompl::base::PlannerData &data)
    {
        const ExportGraph g = readGraph(data);
        std::ostringstream s;
        s.precision(17);
        s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
             "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
             "xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
             "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n"
             "  <key id=\"component\" for=\"node\" attr.name=\"component\" attr.type=\"int\"/>\n"
             "  <key id=\"ncolor\" for=\"node\" attr.name=\"color\" attr.type=\"string\"/>\n"
             "  <key id=\"start\" for=\"node\" attr.name=\"start\" "
             "attr.type=\"boolean\"><default>false</default></key>\n"
             "  <key id=\"goal\" for=\"node\" attr.name=\"goal\" attr.type=\"boolean\"><default>false</default></key>\n"
             "  <key id=\"kind\" for=\"edge\" attr.name=\"kind\" attr.type=\"string\"/>\n"
             "  <key id=\"ecolor\" for=\"edge\" attr.name=\"color\" attr.type=\"string\"/>\n"
             "  <key id=\"weight\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>\n"
             "  <key id=\"planned\" for=\"edge\" attr.name=\"planned\" attr.type=\"boolean\"><default>true</default>"
             "</key>\n"
             "  <graph id=\"manipulation_graph\" edgedefault=\"undirected\">\n";
        for (std::size_t i = 0; i < g.tags.size(); ++i)
        {
            s << "    <node id=\"n" << i << "\"><data key=\"component\">" << g.tags[i] << "</data><data key=\"ncolor\">"
              << componentColor(g.rank[i]) << "</data>";
            if (g.start[i])
                s << "<data key=\"start\">true</data>";
            if (g.goal[i])
                s << "<data key=\"goal\">true</data>";
            s << "</node>\n";
        }
        for (std::size_t k = 0; k < g.edges.size(); ++k)
        {
            const ExportEdge &e = g.edges[k];
            s << "    <edge id=\"e" << k << "\" source=\"n" << e.a << "\" target=\"n" << e.b << "\"><data key=\"kind\">"
              << xmlEscape(e.kind) << "</data><data key=\"ecolor\">" << edgeKindColor(e.kind)
              << "</data><data key=\"weight\">" << e.weight << "</data>"
              << (e.planned ? "" : "<data key=\"planned\">false</data>") << "</edge>\n";
        }
        s << "  </graph>\n</graphml>\n";
        return s.str();
    }

    void writeGraphML(const ompl::base::PlannerData &data, const std::string &file)
    {
        writeTextFile(file, graphMLString(data));
    }

    std::string graphvizString(const ompl::base::PlannerData &data)
    {
        const ExportGraph g = readGraph(data);
        std::ostringstream s;
        s << "graph manipulation_graph {\n"
             "  graph [fontname=\"Helvetica\", label=\"manipulation graph: "
          << g.tags.size() << " nodes, " << g.rankTags.size() << " components, " << g.edges.size()
          << " edges\", labelloc=t, overlap=false];\n"
             "  node [shape=circle, style=filled, fontname=\"Helvetica\", fontsize=9, width=0.3, fixedsize=true];\n"
             "  edge [penwidth=1.5];\n";
        for (std::size_t i = 0; i < g.tags.size(); ++i)
        {
            s << "  n" << i << " [label=\"" << i << "\", fillcolor=\"" << componentColor(g.rank[i])
              << "\", component=" << g.tags[i];
            if (g.start[i] || g.goal[i])
                s << ", shape=doublecircle, xlabel=\"" << (g.start[i] ? "start" : "goal") << "\"";
            s << "];\n";
        }
        for (const ExportEdge &e : g.edges)
            s << "  n" << e.a << " -- n" << e.b << " [color=\"" << edgeKindColor(e.kind) << "\", kind=\"" << e.kind
              << "\"" << (e.planned ? "" : ", style=dashed") << "];\n";
        // Legend: one row per edge kind, then one swatch per component (at most 12, the palette's size).
        s << "  subgraph cluster_legend {\n    label=\"legend\"; fontname=\"Helvetica\"; style=rounded;\n"
             "    legend [shape=plaintext, style=\"\", fixedsize=false, fontsize=10, label=<<table border=\"0\" "
             "cellspacing=\"2\">";
        for (const char *kind : kKinds)
            s << "<tr><td><font color=\"" << edgeKindColor(kind)
              << "\">&#9472;&#9472;&#9472;</font></td><td align=\"left\">" << kind << " edge</td></tr>";
        if (std::any_of(g.edges.begin(), g.edges.end(), [](const ExportEdge &e) { return !e.planned; }))
            s << "<tr><td>- - -</td><td align=\"left\">dashed: transit not planned yet (lazy)</td></tr>";
        const std::size_t shown = std::min<std::size_t>(g.rankTags.size(), 12);
        for (std::size_t r = 0; r < shown; ++r)
            s << "<tr><td bgcolor=\"" << componentColor(static_cast<unsigned int>(r))
              << "\"> </td><td align=\"left\">component " << g.rankTags[r] << "</td></tr>";
        if (g.rankTags.size() > shown)
            s << "<tr><td></td><td align=\"left\">(" << g.rankTags.size() - shown << " more, colours repeat)</td></tr>";
        s << "</table>>];\n  }\n}\n";
        return s.str();
    }

    void writeGraphviz(const ompl::base::PlannerData &data, const std::string &file)
    {
        writeTextFile(file, graphvizString(data));
    }

    std::string findDotProgram()
    {
        const char *path = std::getenv("PATH");
        std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
        std::string dir;
        while (std::getline(dirs, dir, ':'))
        {
            if (dir.empty())
                continue;
            const std::string candidate = dir + "/dot";
            struct stat st;
            if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
                return candidate;
        }
        return "";
    }

    void writeGraphPng(const ompl::base::PlannerData &data, const std::string &file)
    {
        const std::string dot = findDotProgram();
        if (dot.empty())
            throw Exception(
                "writeGraphPng: graphviz 'dot' not found on the PATH; install graphviz "
                "(scripts/install_deps.sh) to render '" +
                file + "'");
        const std::string dotFile = file + ".tmp.dot";
        writeGraphviz(data, dotFile);
        std::vector<std::string> args = {dot, "-Tpng", "-o", file, dotFile};
        std::vector<char *> argv;
        for (std::string &a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        pid_t pid = 0;
        int rc = ::posix_spawn(&pid, dot.c_str(), nullptr, nullptr, argv.data(), environ);
        if (rc != 0)
        {
            std::remove(dotFile.c_str());
            throw Exception("writeGraphPng: cannot run '" + dot + "': " + std::strerror(rc));
        }
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
        {
        }
        std::remove(dotFile.c_str());
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            throw Exception("writeGraphPng: '" + dot + " -Tpng -o " + file + "' failed (exit status " +
                            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec) || std::filesystem::file_size(file, ec) == 0)
            throw Exception("writeGraphPng: dot did not write '" + file + "'");
    }
}  // namespace ompl_manip

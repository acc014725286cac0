// SPDX-License-Identifier: BSD-3-Clause
// GraphML / graphviz / PNG export of a hand-built manipulation graph: counts, colours by component, kinds.
#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include "ompl_manip/io/GraphExport.h"
#include "ompl_manip/util/Exception.h"

namespace ob = ompl::base;
using namespace ompl_manip;

namespace
{
    /** 5 vertices in 3 components (tags 4, 4, 9, 9, 2); 5 undirected edges, one of each kind plus a plain
        PlannerDataEdge ("unknown"); the cgcp edge is stored in both directions, as undirected planners do; the
        transit is not planned yet (lazy). */
    struct TestGraph
    {
        TestGraph()
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(-1, 1);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State *) { return true; });
            si->setup();
            data = std::make_unique<ob::PlannerData>(si);
            const int tags[] = {4, 4, 9, 9, 2};
            for (int i = 0; i < 5; ++i)
            {
                ob::State *s = si->allocState();
                s->as<ob::RealVectorStateSpace::StateType>()->values[0] = 0.1 * i;
                s->as<ob::RealVectorStateSpace::StateType>()->values[1] = 0.0;
                ob::PlannerDataVertex v(s, tags[i]);
                if (i == 0)
                    data->addStartVertex(v);
                else if (i == 4)
                    data->addGoalVertex(v);
                else
                    data->addVertex(v);
                states.push_back(s);
            }
            data->addEdge(0, 1, ManipulationGraphEdge(ManipulationEdgeKind::CGCP), ob::Cost(0.5));
            data->addEdge(1, 0, ManipulationGraphEdge(ManipulationEdgeKind::CGCP), ob::Cost(0.5));
            data->addEdge(1, 2, ManipulationGraphEdge(ManipulationEdgeKind::Transit, false), ob::Cost(1.5));
            data->addEdge(2, 3, ManipulationGraphEdge(ManipulationEdgeKind::Transfer), ob::Cost(2.5));
            data->addEdge(4, 3, ManipulationGraphEdge(ManipulationEdgeKind::TransitTransfer), ob::Cost(3.5));
            data->addEdge(0, 4, ob::PlannerDataEdge(), ob::Cost(4.5));
        }
        ~TestGraph()
        {
            data.reset();
            for (ob::State *s : states)
                si->freeState(s);
        }
        ob::SpaceInformationPtr si;
        std::unique_ptr<ob::PlannerData> data;
        std::vector<ob::State *> states;
    };

    std::string tmpFile(const std::string &name)
    {
        return (std::filesystem::temp_directory_path() / ("ompl_manip_test_graph_" + name)).string();
    }

    std::string readAll(const std::string &file)
    {
        std::ifstream in(file, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }

    const tinyxml2::XMLElement *dataWithKey(const tinyxml2::XMLElement *e, const char *key)
    {
        for (auto *d = e->FirstChildElement("data"); d != nullptr; d = d->NextSiblingElement("data"))
            if (std::string(d->Attribute("key")) == key)
                return d;
        return nullptr;
    }
}  // namespace

TEST(GraphExport, EdgeKindNamesAndColours)
{
    EXPECT_EQ(edgeKindName(ManipulationGraphEdge(ManipulationEdgeKind::CGCP)), "cgcp");
    EXPECT_EQ(edgeKindName(ManipulationGraphEdge(ManipulationEdgeKind::Transit)), "transit");
    EXPECT_EQ(edgeKindName(ManipulationGraphEdge(ManipulationEdgeKind::Transfer)), "transfer");
    EXPECT_EQ(edgeKindName(ManipulationGraphEdge(ManipulationEdgeKind::TransitTransfer)), "transit_transfer");
    EXPECT_EQ(edgeKindName(ob::PlannerDataEdge()), "unknown");
    // Distinct colours for the kinds and for the first 12 components, then the palette repeats.
    std::set<std::string> kindColours;
    for (const char *k : {"cgcp", "transit", "transfer", "transit_transfer", "unknown"})
        kindColours.insert(edgeKindColor(k));
    EXPECT_EQ(kindColours.size(), 5u);
    std::set<std::string> comp;
    for (unsigned int r = 0; r < 12; ++r)
        comp.insert(componentColor(r));
    EXPECT_EQ(comp.size(), 12u);
    EXPECT_EQ(componentColor(12), componentColor(0));
}

TEST(GraphExport, GraphMLHasNodesEdgesColoursAndKinds)
{
    TestGraph g;
    const std::string file = tmpFile("graph.graphml");
    writeGraphML(*g.data, file);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
    const auto *graph = doc.FirstChildElement("graphml")->FirstChildElement("graph");
    ASSERT_NE(graph, nullptr);
    EXPECT_STREQ(graph->Attribute("edgedefault"), "undirected");

    std::map<std::string, int> component;
    std::map<std::string, std::string> colour;
    int nodes = 0;
    for (auto *n = graph->FirstChildElement("node"); n != nullptr; n = n->NextSiblingElement("node"), ++nodes)
    {
        component[n->Attribute("id")] = std::stoi(dataWithKey(n, "component")->GetText());
        colour[n->Attribute("id")] = dataWithKey(n, "ncolor")->GetText();
    }
    ASSERT_EQ(nodes, 5);
    EXPECT_EQ(component["n0"], 4);
    EXPECT_EQ(component["n2"], 9);
    EXPECT_EQ(component["n4"], 2);
    // Colour by component, in order of first appearance.
    EXPECT_EQ(colour["n0"], componentColor(0));
    EXPECT_EQ(colour["n1"], componentColor(0));
    EXPECT_EQ(colour["n2"], componentColor(1));
    EXPECT_EQ(colour["n3"], componentColor(1));
    EXPECT_EQ(colour["n4"], componentColor(2));
    EXPECT_STREQ(dataWithKey(graph->FirstChildElement("node"), "start")->GetText(), "true");

    std::map<std::string, std::string> kindOf;  // "a-b" (a < b) -> kind
    std::map<std::string, double> weightOf;
    int edges = 0;
    for (auto *e = graph->FirstChildElement("edge"); e != nullptr; e = e->NextSiblingElement("edge"), ++edges)
    {
        std::string a = e->Attribute("source"), b = e->Attribute("target");
        if (b < a)
            std::swap(a, b);
        const std::string kind = dataWithKey(e, "kind")->GetText();
        kindOf[a + "-" + b] = kind;
        weightOf[a + "-" + b] = std::stod(dataWithKey(e, "weight")->GetText());
        EXPECT_EQ(dataWithKey(e, "ecolor")->GetText(), edgeKindColor(kind));
        // only the lazy transit says planned = false (the key's default is true)
        const auto *planned = dataWithKey(e, "planned");
        EXPECT_EQ(planned != nullptr, kind == "transit") << a << "-" << b;
        if (planned != nullptr)
            EXPECT_STREQ(planned->GetText(), "false");
    }
    EXPECT_EQ(edges, 5) << "the cgcp edge stored in both directions must be written once";
    EXPECT_EQ(kindOf["n0-n1"], "cgcp");
    EXPECT_EQ(kindOf["n1-n2"], "transit");
    EXPECT_EQ(kindOf["n2-n3"], "transfer");
    EXPECT_EQ(kindOf["n3-n4"], "transit_transfer");
    EXPECT_EQ(kindOf["n0-n4"], "unknown");
    EXPECT_DOUBLE_EQ(weightOf["n2-n3"], 2.5);
    std::filesystem::remove(file);
}

TEST(GraphExport, GraphvizHasNodesEdgesAndLegend)
{
    TestGraph g;
    const std::string dot = graphvizString(*g.data);
    EXPECT_EQ(dot.rfind("graph manipulation_graph {", 0), 0u);
    const std::regex node(R"re(\n  n(\d+) \[label="\d+", fillcolor="(#[0-9a-f]{6})")re");
    std::map<int, std::string> fill;
    for (auto it = std::sregex_iterator(dot.begin(), dot.end(), node); it != std::sregex_iterator(); ++it)
        fill[std::stoi((*it)[1])] = (*it)[2];
    ASSERT_EQ(fill.size(), 5u);
    EXPECT_EQ(fill[1], componentColor(0));
    EXPECT_EQ(fill[3], componentColor(1));
    EXPECT_EQ(fill[4], componentColor(2));
    const std::regex edge(R"re(\n  n(\d+) -- n(\d+) \[color="(#[0-9a-f]{6})", kind="(\w+)"(, style=dashed)?\])re");
    std::map<std::string, int> kinds;
    for (auto it = std::sregex_iterator(dot.begin(), dot.end(), edge); it != std::sregex_iterator(); ++it)
    {
        ++kinds[(*it)[4]];
        EXPECT_EQ((*it)[3], edgeKindColor((*it)[4]));
        EXPECT_EQ((*it)[5].matched, (*it)[4] == "transit") << "only the lazy transit is dashed";
    }
    EXPECT_NE(dot.find("dashed: transit not planned yet"), std::string::npos);
    EXPECT_EQ(kinds, (std::map<std::string, int>{
                         {"cgcp", 1}, {"transit", 1}, {"transfer", 1}, {"transit_transfer", 1}, {"unknown", 1}}));
    EXPECT_NE(dot.find("cluster_legend"), std::string::npos);
    EXPECT_NE(dot.find("transit_transfer edge"), std::string::npos);
    EXPECT_NE(dot.find("component 9"), std::string::npos);
    EXPECT_NE(dot.find("5 nodes, 3 components, 5 edges"), std::string::npos);

    const std::string file = tmpFile("graph.dot");
    writeGraphviz(*g.data, file);
    EXPECT_EQ(readAll(file), dot);
    std::filesystem::remove(file);
}

TEST(GraphExport, PngIsWrittenByDot)
{
    if (findDotProgram().empty())
        GTEST_SKIP() << "graphviz 'dot' not on the PATH (install graphviz: scripts/install_deps.sh); skipping";
    TestGraph g;
    const std::string file = tmpFile("graph.png");
    std::filesystem::remove(file);
    writeGraphPng(*g.data, file);
    const std::string png = readAll(file);
    ASSERT_GT(png.size(), 1000u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_FALSE(std::filesystem::exists(file + ".tmp.dot"));
    std::filesystem::remove(file);
}

TEST(GraphExport, PngWithoutDotThrowsAClearError)
{
    TestGraph g;
    const char *old = std::getenv("PATH");
    const std::string saved = old != nullptr ? old : "";
    setenv("PATH", "/nonexistent_ompl_manip_dir", 1);
    try
    {
        writeGraphPng(*g.data, tmpFile("nodot.png"));
        setenv("PATH", saved.c_str(), 1);
        FAIL() << "expected an Exception";
    }
    catch (const Exception &e)
    {
        setenv("PATH", saved.c_str(), 1);
        EXPECT_NE(std::string(e.what()).find("graphviz 'dot' not found on the PATH"), std::string::npos) << e.what();
    }
}

TEST(GraphExport, UnwritableFileThrows)
{
    TestGraph g;
    EXPECT_THROW(writeGraphML(*g.data, "/nonexistent_ompl_manip_dir/g.graphml"), Exception);
    EXPECT_THROW(writeGraphviz(*g.data, "/nonexistent_ompl_manip_dir/g.dot"), Exception);
}

// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/UrdfReader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "ompl_manip/model/MeshLoader.h"
#include "ompl_manip/util/Exception.h"

namespace fs = std::filesystem;

namespace
{
    using ompl_manip::InputError;
    using tinyxml2::XMLElement;

    std::string fmt(double v)
    {
        std::ostringstream os;
        os.precision(6);
        os << v;
        return os.str();
    }

    /** \brief Parses whitespace-separated numbers; false if a token is not a number. */
    bool parseNumbers(const char *text, std::vector<double> &out)
    {
        out.clear();
        std::istringstream is(text);
        std::string tok;
        while (is >> tok)
        {
            double v = 0.0;
            const char *b = tok.data();
            const char *e = tok.data() + tok.size();
            if (*b == '+')
                ++b;
            auto r = std::from_chars(b, e, v);
            if (r.ec != std::errc() || r.ptr != e)
                return false;
            out.push_back(v);
        }
        return true;
    }

    /** \brief Checks that attribute \e attr of \e el, if present, holds \e count finite numbers. */
    void checkNumbers(const XMLElement *el, const char *attr, std::size_t count, const std::string &src,
                      const std::string &key, bool positive = false)
    {
        const char *text = el->Attribute(attr);
        if (text == nullptr)
            return;
        std::vector<double> v;
        const std::string k = key + " " + attr;
        const std::string expected = count == 1 ? "a finite number" : std::to_string(count) + " finite numbers";
        if (!parseNumbers(text, v) || v.size() != count)
            throw InputError(src, k, "expected " + expected + ", got '" + text + "'", el->GetLineNum());
        for (double x : v)
        {
            if (!std::isfinite(x))
                throw InputError(src, k, "expected " + expected + ", got '" + text + "' (NaN or infinite)",
                                 el->GetLineNum());
            if (positive && !(x > 0.0))
                throw InputError(src, k, std::string("expected positive values, got '") + text + "'", el->GetLineNum());
        }
    }

    void checkOrigin(const XMLElement *parent, const std::string &src, const std::string &key)
    {
        if (const XMLElement *o = parent->FirstChildElement("origin"))
        {
            checkNumbers(o, "xyz", 3, src, key + " <origin>");
            checkNumbers(o, "rpy", 3, src, key + " <origin>");
        }
    }

    double attrNumber(const XMLElement *el, const char *attr, double dflt)
    {
        const char *t = el->Attribute(attr);
        std::vector<double> v;
        if (t == nullptr || !parseNumbers(t, v) || v.size() != 1)
            return dflt;
        return v[0];
    }

    struct DomInfo
    {
        std::vector<std::pair<std::string, int>> links, joints;  // name, line; document order
    };

    /** \brief Value checks of one <link>'s collision elements, with line numbers. */
    void checkLinkDom(const XMLElement *link, const std::string &lname, const std::string &src)
    {
        int i = 0;
        for (const XMLElement *c = link->FirstChildElement("collision"); c != nullptr;
             c = c->NextSiblingElement("collision"), ++i)
        {
            const std::string key = "link '" + lname + "' <collision> " + std::to_string(i);
            checkOrigin(c, src, key);
            const XMLElement *g = c->FirstChildElement("geometry");
            if (g == nullptr)
                continue;  // urdfdom reports it
            if (const XMLElement *s = g->FirstChildElement("box"))
                checkNumbers(s, "size", 3, src, key + " <box>", true);
            if (const XMLElement *s = g->FirstChildElement("sphere"))
                checkNumbers(s, "radius", 1, src, key + " <sphere>", true);
            if (const XMLElement *s = g->FirstChildElement("cylinder"))
            {
                checkNumbers(s, "radius", 1, src, key + " <cylinder>", true);
                checkNumbers(s, "length", 1, src, key + " <cylinder>", true);
            }
            if (const XMLElement *s = g->FirstChildElement("mesh"))
            {
                checkNumbers(s, "scale", 3, src, key + " <mesh>");
                std::vector<double> v;
                if (s->Attribute("scale") != nullptr && parseNumbers(s->Attribute("scale"), v) &&
                    (v[0] == 0.0 || v[1] == 0.0 || v[2] == 0.0))
                    throw InputError(src, key + " <mesh> scale",
                                     std::string("expected non-zero factors, got '") + s->Attribute("scale") + "'",
                                     s->GetLineNum());
            }
        }
    }

    /** \brief Value checks of one <joint> (origin, axis, limits, mimic), with line numbers. */
    void checkJointDom(const XMLElement *joint, const std::string &jname, const std::string &jtype,
                       const std::string &src)
    {
        const std::string key = "joint '" + jname + "'";
        checkOrigin(joint, src, key);
        if (const XMLElement *axis = joint->FirstChildElement("axis"))
        {
            checkNumbers(axis, "xyz", 3, src, key + " <axis>");
            std::vector<double> v;
            if (jtype != "fixed" && jtype != "floating" && axis->Attribute("xyz") != nullptr &&
                parseNumbers(axis->Attribute("xyz"), v) && std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < 1e-12)
                throw InputError(src, key + " <axis> xyz",
                                 std::string("expected a non-zero axis, got '") + axis->Attribute("xyz") + "'",
                                 axis->GetLineNum());
        }
        if (const XMLElement *limit = joint->FirstChildElement("limit"))
        {
            for (const char *a : {"lower", "upper", "effort", "velocity"})
                checkNumbers(limit, a, 1, src, key + " <limit>");
            const double lo = attrNumber(limit, "lower", 0.0);
            const double hi = attrNumber(limit, "upper", 0.0);
            if ((jtype == "revolute" || jtype == "prismatic") && lo > hi)
                throw InputError(src, key + " <limit>",
                                 "expected lower <= upper, got lower=" + fmt(lo) + " > upper=" + fmt(hi),
                                 limit->GetLineNum());
        }
        if (const XMLElement *mimic = joint->FirstChildElement("mimic"))
        {
            checkNumbers(mimic, "multiplier", 1, src, key + " <mimic>");
            checkNumbers(mimic, "offset", 1, src, key + " <mimic>");
        }
    }

    /** \brief Well-formedness and value checks with line numbers, before urdfdom sees the text. */
    DomInfo checkDom(const std::string &xml, const std::string &src)
    {
        tinyxml2::XMLDocument doc;
        ompl_manip::detail::parseXml(doc, xml, src);
        const XMLElement *robot = doc.RootElement();
        if (robot == nullptr || std::string(robot->Name()) != "robot")
            throw InputError(
                src, "",
                std::string("expected root element <robot>, got <") + (robot != nullptr ? robot->Name() : "") + ">",
                robot != nullptr ? robot->GetLineNum() : 0);
        DomInfo info;
        for (const XMLElement *link = robot->FirstChildElement("link"); link != nullptr;
             link = link->NextSiblingElement("link"))
        {
            const char *name = link->Attribute("name");
            const std::string lname = name != nullptr ? name : "";
            info.links.emplace_back(lname, link->GetLineNum());
            checkLinkDom(link, lname, src);
        }
        for (const XMLElement *joint = robot->FirstChildElement("joint"); joint != nullptr;
             joint = joint->NextSiblingElement("joint"))
        {
            const char *name = joint->Attribute("name");
            const char *type = joint->Attribute("type");
            const std::string jname = name != nullptr ? name : "";
            info.joints.emplace_back(jname, joint->GetLineNum());
            checkJointDom(joint, jname, type != nullptr ? type : "", src);
        }
        return info;
    }

    /** \brief Collects urdfdom's console_bridge messages while it parses (the handler is global: one parse at a time).
     */
    class CaptureHandler : public console_bridge::OutputHandler
    {
    public:
        void log(const std::string &text, console_bridge::LogLevel level, const char *, int) override
        {
            if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
                errors += (errors.empty() ? "" : "; ") + text;
        }
        std::string errors;
    };

    std::mutex parseMutex;

    urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string &xml, const std::string &src)
    {
        std::lock_guard<std::mutex> lock(parseMutex);
        CaptureHandler handler;
        console_bridge::OutputHandler *previous = console_bridge::getOutputHandler();
        console_bridge::useOutputHandler(&handler);
        urdf::ModelInterfaceSharedPtr model;
        std::string exceptionText;
        try
        {
            model = urdf::parseURDF(xml);
        }
        catch (const std::exception &e)
        {
            exceptionText = e.what();
        }
        console_bridge::useOutputHandler(previous);
        if (!model)
        {
            std::string reason = handler.errors;
            if (!exceptionText.empty())
                reason += (reason.empty() ? "" : "; ") + exceptionText;
            throw InputError(src, "", "urdfdom could not parse the URDF" + (reason.empty() ? "" : ": " + reason));
        }
        return model;
    }

    ompl_manip::Pose toPose(const urdf::Pose &p)
    {
        return ompl_manip::poseFromXyzQuat(Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
                                           Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
    }
}  // namespace

void ompl_manip::detail::parseXml(tinyxml2::XMLDocument &doc, const std::string &text, const std::string &file)
{
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(file, "", "malformed XML: the document is empty");
    if (doc.Parse(text.c_str(), text.size()) == tinyxml2::XML_SUCCESS)
        return;
    // ErrorStr() reads "Error=NAME ErrorID=N (0xN) Line number=L: DETAIL"; keep NAME and DETAIL.
    std::string detail = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
    const auto colon = detail.find(": ");
    detail = colon == std::string::npos ? std::string() : detail.substr(colon + 2);
    std::string msg = std::string("malformed XML: ") + doc.ErrorName();
    if (!detail.empty())
        msg += " (" + detail + ")";
    throw InputError(file, "", msg, doc.ErrorLineNum());
}

std::string ompl_manip::detail::readTextFile(const std::string &path, const std::string &what)
{
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw InputError(path, "", what + " file does not exist or is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, "", "cannot open " + what + " file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

namespace
{
    using ompl_manip::CollisionGeometry;
    using ompl_manip::detail::UrdfInfo;
    using ompl_manip::detail::UrdfJointInfo;
    using ompl_manip::detail::UrdfLinkInfo;

    /** \brief One <collision> element's geometry (a mesh loaded through \e res). */
    CollisionGeometry readCollision(const urdf::Collision &c, const std::string &key, const std::string &sourceName,
                                    int line, const ompl_manip::ResourceResolver &res, const std::string &referring)
    {
        CollisionGeometry g;
        g.origin = toPose(c.origin);
        switch (c.geometry->type)
        {
            case urdf::Geometry::BOX:
            {
                const auto *b = static_cast<const urdf::Box *>(c.geometry.get());
                g.shape = ompl_manip::Shape::box(Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z));
                break;
            }
            case urdf::Geometry::SPHERE:
                g.shape = ompl_manip::Shape::sphere(static_cast<const urdf::Sphere *>(c.geometry.get())->radius);
                break;
            case urdf::Geometry::CYLINDER:
            {
                const auto *cy = static_cast<const urdf::Cylinder *>(c.geometry.get());
                g.shape = ompl_manip::Shape::cylinder(cy->radius, cy->length);
                break;
            }
            case urdf::Geometry::MESH:
            {
                const auto *m = static_cast<const urdf::Mesh *>(c.geometry.get());
                std::string path;
                try
                {
                    path = res.resolve(m->filename, referring);
                }
                catch (const InputError &e)
                {
                    throw InputError(sourceName, key + " <mesh>", e.message(), line);
                }
                try
                {
                    g.shape = ompl_manip::Shape::fromMesh(
                        ompl_manip::loadMesh(path, Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z)));
                }
                catch (const InputError &e)
                {
                    throw InputError(sourceName, key + " <mesh>", "mesh '" + m->filename + "': " + e.what(), line);
                }
                break;
            }
            default:
                throw InputError(sourceName, key, "unsupported geometry type", line);
        }
        return g;
    }

    const char *jointTypeName(int type)
    {
        switch (type)
        {
            case urdf::Joint::REVOLUTE:
                return "revolute";
            case urdf::Joint::CONTINUOUS:
                return "continuous";
            case urdf::Joint::PRISMATIC:
                return "prismatic";
            case urdf::Joint::FIXED:
                return "fixed";
            case urdf::Joint::PLANAR:
                return "planar";
            case urdf::Joint::FLOATING:
                return "floating";
            default:
                return nullptr;
        }
    }

    UrdfJointInfo readJoint(const urdf::Joint &j, const std::string &jname, int line, const std::string &sourceName)
    {
        UrdfJointInfo ji;
        ji.name = jname;
        ji.line = line;
        ji.parent = j.parent_link_name;
        ji.child = j.child_link_name;
        ji.origin = toPose(j.parent_to_joint_origin_transform);
        const char *type = jointTypeName(j.type);
        if (type == nullptr)
            throw InputError(sourceName, "joint '" + jname + "'", "unknown joint type", line);
        ji.type = type;
        Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
        if (ji.type == "fixed" || ji.type == "floating")
            axis = Eigen::Vector3d::UnitX();
        else if (axis.norm() < 1e-12)
            throw InputError(sourceName, "joint '" + jname + "' <axis> xyz", "expected a non-zero axis", line);
        ji.axis = axis.normalized();
        if (j.limits)
        {
            ji.hasLimits = true;
            ji.lower = j.limits->lower;
            ji.upper = j.limits->upper;
        }
        if (j.mimic)
        {
            ji.hasMimic = true;
            ji.mimicJoint = j.mimic->joint_name;
            ji.mimicMultiplier = j.mimic->multiplier;
            ji.mimicOffset = j.mimic->offset;
        }
        if (!ji.origin.matrix().allFinite())
            throw InputError(sourceName, "joint '" + jname + "' <origin>", "non-finite origin", line);
        return ji;
    }
}  // namespace

void ompl_manip::detail::checkTree(const UrdfInfo &info, const std::string &sourceName)
{
    // Each link has at most one parent joint.
    std::map<std::string, const UrdfJointInfo *> parentOf;
    std::map<std::string, std::vector<std::string>> children;
    for (const UrdfJointInfo &j : info.joints)
    {
        const auto [it, inserted] = parentOf.emplace(j.child, &j);
        if (!inserted)
            throw InputError(sourceName, "link '" + j.child + "'",
                             "has two parent joints, '" + it->second->name + "' and '" + j.name +
                                 "' (the links of a URDF form a tree: each link has at most one parent)",
                             j.line);
        children[j.parent].push_back(j.child);
    }
    if (parentOf.count(info.rootLink) != 0)
        throw InputError(sourceName, "link '" + info.rootLink + "'",
                         "the root link has a parent joint '" + parentOf.at(info.rootLink)->name + "'",
                         parentOf.at(info.rootLink)->line);
    // Every link hangs below the root; a link that does not lies on, or below, a cycle of joints.
    std::set<std::string> reached{info.rootLink};
    std::vector<std::string> todo{info.rootLink};
    while (!todo.empty())
    {
        const std::string l = todo.back();
        todo.pop_back();
        for (const std::string &c : children[l])
            if (reached.insert(c).second)
                todo.push_back(c);
    }
    for (const UrdfJointInfo &j : info.joints)
    {
        if (reached.count(j.child) != 0)
            continue;
        // Walk up the parents from this link until a link repeats: from there on the walk is the cycle.
        std::vector<std::string> walk{j.child};
        std::map<std::string, std::size_t> at{{j.child, 0}};
        std::size_t first = 0;
        while (true)
        {
            const auto p = parentOf.find(walk.back());
            if (p == parentOf.end())
                throw InputError(sourceName, "link '" + walk.back() + "'",
                                 "is not connected to the root link '" + info.rootLink + "'");
            const std::string up = p->second->parent;
            const auto seen = at.find(up);
            if (seen != at.end())
            {
                first = seen->second;
                break;
            }
            at.emplace(up, walk.size());
            walk.push_back(up);
        }
        std::string cycle;
        for (std::size_t k = walk.size(); k-- > first;)
            cycle += walk[k] + " -> ";
        cycle += walk.back();
        const UrdfJointInfo *closing = parentOf.at(walk[first]);
        throw InputError(sourceName, "joint '" + closing->name + "'",
                         "the joints form a cycle of links " + cycle + " (the links of a URDF form a tree)",
                         closing->line);
    }
}

ompl_manip::detail::UrdfInfo ompl_manip::detail::readUrdf(const std::string &xml, const std::string &sourceName,
                                                          const std::string &baseDir, const ResourceResolver &resolver)
{
    const DomInfo dom = checkDom(xml, sourceName);
    const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(xml, sourceName);

    ResourceResolver res = resolver;
    std::string referring = sourceName;
    if (!baseDir.empty())
    {
        res.addSearchPath(baseDir);
        referring = (fs::path(baseDir) / fs::path(sourceName).filename()).string();
    }

    UrdfInfo info;
    info.robotName = model->getName();
    if (!model->getRoot())
        throw InputError(sourceName, "", "the URDF has no root link");
    info.rootLink = model->getRoot()->name;

    for (const auto &[lname, line] : dom.links)
    {
        urdf::LinkConstSharedPtr link = model->getLink(lname);
        if (!link)
            continue;
        UrdfLinkInfo li;
        li.name = lname;
        li.line = line;
        for (std::size_t i = 0; i < link->collision_array.size(); ++i)
        {
            const urdf::CollisionSharedPtr &c = link->collision_array[i];
            if (!c || !c->geometry)
                continue;
            const std::string key = "link '" + lname + "' <collision> " + std::to_string(i);
            li.collisions.push_back(readCollision(*c, key, sourceName, line, res, referring));
            li.collisions.back().label = "link '" + lname + "' collision " + std::to_string(i);
        }
        info.links.push_back(std::move(li));
    }
    for (const auto &[jname, line] : dom.joints)
        if (urdf::JointConstSharedPtr j = model->getJoint(jname))
            info.joints.push_back(readJoint(*j, jname, line, sourceName));
    checkTree(info, sourceName);
    return info;
}

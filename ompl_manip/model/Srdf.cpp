// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/Srdf.h"

#include <tinyxml2.h>

#include "ompl_manip/model/UrdfReader.h"
#include "ompl_manip/util/Exception.h"

namespace
{
    using ompl_manip::InputError;
    using tinyxml2::XMLElement;

    /** \brief Attribute \e attr of \e el; throws InputError "KEY ATTR: missing attribute" when absent or empty. */
    std::string required(const XMLElement *el, const char *attr, const std::string &file, const std::string &key)
    {
        const char *v = el->Attribute(attr);
        if (v == nullptr || *v == '\0')
            throw InputError(file, key + " " + attr, "missing attribute", el->GetLineNum());
        return v;
    }

    ompl_manip::SrdfGroup readGroup(const XMLElement *g, const std::string &file)
    {
        ompl_manip::SrdfGroup group;
        group.file = file;
        group.line = g->GetLineNum();
        group.name = required(g, "name", file, "group");
        const std::string key = "group '" + group.name + "'";
        for (const XMLElement *m = g->FirstChildElement(); m != nullptr; m = m->NextSiblingElement())
        {
            const std::string tag = m->Name();
            if (tag == "chain")
                group.chains.emplace_back(required(m, "base_link", file, key + " <chain>"),
                                          required(m, "tip_link", file, key + " <chain>"));
            else if (tag == "joint")
                group.joints.push_back(required(m, "name", file, key + " <joint>"));
            else if (tag == "link")
                group.links.push_back(required(m, "name", file, key + " <link>"));
            else if (tag == "group")
                group.subgroups.push_back(required(m, "name", file, key + " <group>"));
            else
                throw InputError(file, key + " <" + tag + ">",
                                 "unknown group member (expected <chain>, <joint>, <link> or <group>)",
                                 m->GetLineNum());
        }
        return group;
    }
}  // namespace

ompl_manip::SrdfInfo ompl_manip::readSrdfFile(const std::string &path)
{
    const std::string text = detail::readTextFile(path, "SRDF");
    tinyxml2::XMLDocument doc;
    detail::parseXml(doc, text, path);
    const XMLElement *robot = doc.RootElement();
    if (robot == nullptr || std::string(robot->Name()) != "robot")
        throw InputError(path, "", "expected root element <robot>", robot != nullptr ? robot->GetLineNum() : 0);
    SrdfInfo info;
    info.file = path;
    info.robotName = robot->Attribute("name") != nullptr ? robot->Attribute("name") : "";
    for (const XMLElement *e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement())
    {
        const std::string tag = e->Name();
        if (tag == "disable_collisions")
            info.disabledPairs.push_back({required(e, "link1", path, "disable_collisions"),
                                          required(e, "link2", path, "disable_collisions"), e->GetLineNum()});
        else if (tag == "virtual_joint")
        {
            SrdfVirtualJoint v;
            v.line = e->GetLineNum();
            v.name = required(e, "name", path, "virtual_joint");
            const std::string key = "virtual_joint '" + v.name + "'";
            v.type = required(e, "type", path, key);
            v.parentFrame = required(e, "parent_frame", path, key);
            v.childLink = required(e, "child_link", path, key);
            if (v.type != "fixed" && v.type != "planar" && v.type != "floating")
                throw InputError(path, key + " type", "expected fixed, planar or floating, got '" + v.type + "'",
                                 v.line);
            info.virtualJoints.push_back(v);
        }
        else if (tag == "group")
        {
            SrdfGroup g = readGroup(e, path);
            for (const SrdfGroup &other : info.groups)
                if (other.name == g.name)
                    throw InputError(path, "group '" + g.name + "'",
                                     "duplicate group name (first at line " + std::to_string(other.line) + ")", g.line);
            info.groups.push_back(std::move(g));
        }
    }
    return info;
}

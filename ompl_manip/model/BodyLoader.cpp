// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/BodyLoader.h"

#include <deque>
#include <filesystem>
#include <map>

#include "ompl_manip/model/UrdfReader.h"
#include "ompl_manip/util/Exception.h"

ompl_manip::RigidBody ompl_manip::loadRigidBodyUrdf(const std::string &urdfPath, const ResourceResolver &resolver)
{
    const std::string xml = detail::readTextFile(urdfPath, "URDF");
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(urdfPath, ec);
    return loadRigidBodyUrdfString(xml, urdfPath, (ec ? std::filesystem::path(urdfPath) : abs).parent_path().string(),
                                   resolver);
}

ompl_manip::RigidBody ompl_manip::loadRigidBodyUrdfString(const std::string &xml, const std::string &sourceName,
                                                          const std::string &baseDir, const ResourceResolver &resolver)
{
    const detail::UrdfInfo info = detail::readUrdf(xml, sourceName, baseDir, resolver);
    for (const auto &j : info.joints)
        if (j.type != "fixed")
            throw InputError(sourceName, "joint '" + j.name + "'",
                             "a rigid body may only have fixed joints, got a " + j.type + " joint", j.line);

    // Pose of each link in the root link frame.
    std::map<std::string, Pose> pose{{info.rootLink, Pose::Identity()}};
    std::deque<std::string> todo{info.rootLink};
    while (!todo.empty())
    {
        const std::string l = todo.front();
        todo.pop_front();
        for (const auto &j : info.joints)
            if (j.parent == l)
            {
                pose[j.child] = pose[l] * j.origin;
                todo.push_back(j.child);
            }
    }

    RigidBody body;
    body.name = info.robotName;
    for (const auto &link : info.links)
    {
        const Pose &p = pose.at(link.name);
        for (const auto &g : link.collisions)
        {
            CollisionGeometry c = g;
            c.origin = p * g.origin;
            body.geometries.push_back(std::move(c));
        }
    }
    if (body.geometries.empty())
        throw InputError(sourceName, "", "body '" + body.name + "' has no <collision> geometry");
    return body;
}

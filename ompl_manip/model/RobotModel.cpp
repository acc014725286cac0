// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/RobotModel.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

#include "ompl_manip/model/UrdfReader.h"
#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"

namespace fs = std::filesystem;

namespace
{
    using ompl_manip::Exception;
    using ompl_manip::InputError;
    using ompl_manip::Joint;
    using ompl_manip::Link;
    using ompl_manip::Variable;

    template <typename T>
    std::string listNames(const std::vector<T> &v)
    {
        std::string s;
        for (const auto &x : v)
            s += (s.empty() ? "" : ", ") + x.name;
        return s;
    }

    std::string num(double v)
    {
        return ompl_manip::formatNumber(v, 6);
    }

    /** \brief Two unit vectors u, v with (u, v, n) right-handed and orthonormal: u is the coordinate axis least
        aligned with n, projected on the plane (n = z gives u = x, v = y). */
    void planeBasis(const Eigen::Vector3d &n, Eigen::Vector3d &u, Eigen::Vector3d &v)
    {
        int k = 0;
        for (int i = 1; i < 3; ++i)
            if (std::abs(n[i]) < std::abs(n[k]) - 1e-12)
                k = i;
        Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
        u = (e - e.dot(n) * n).normalized();
        v = n.cross(u);
    }

    /** \brief Turns a parsed URDF into links, elementary joints and variables (depth-first from the root, children in
        document order). */
    struct TreeBuilder
    {
        const ompl_manip::detail::UrdfInfo &info;
        const std::string &src;
        std::vector<Link> links;
        std::vector<Joint> joints;
        std::vector<Variable> variables;
        std::map<std::string, const ompl_manip::detail::UrdfLinkInfo *> linkInfo;
        std::map<std::string, std::vector<const ompl_manip::detail::UrdfJointInfo *>> children;

        TreeBuilder(const ompl_manip::detail::UrdfInfo &i, const std::string &s) : info(i), src(s)
        {
            for (const auto &l : info.links)
                linkInfo[l.name] = &l;
            for (const auto &j : info.joints)
                children[j.parent].push_back(&j);
        }

        int addLink(const std::string &name, int parentJoint, bool isVirtual)
        {
            Link l;
            l.name = name;
            l.parentJoint = parentJoint;
            l.isVirtual = isVirtual;
            if (!isVirtual)
            {
                auto it = linkInfo.find(name);
                if (it != linkInfo.end())
                    l.collisions = it->second->collisions;
            }
            links.push_back(std::move(l));
            const int idx = static_cast<int>(links.size()) - 1;
            if (parentJoint >= 0)
                joints[parentJoint].childLink = idx;
            return idx;
        }

        /** \brief Adds an elementary joint below \e parent; its child link is set by addLink. */
        int addJoint(const std::string &name, const std::string &urdfName, Joint::Type type, int parent,
                     const ompl_manip::Pose &origin, const Eigen::Vector3d &axis)
        {
            Joint j;
            j.name = name;
            j.urdfName = urdfName;
            j.type = type;
            j.parentLink = parent;
            j.origin = origin;
            j.axis = axis;
            joints.push_back(j);
            const int idx = static_cast<int>(joints.size()) - 1;
            links[parent].childJoints.push_back(idx);
            return idx;
        }

        void addVariable(int joint, double lower, double upper, bool bounded)
        {
            Variable v;
            v.name = joints[joint].name;
            v.joint = joint;
            v.lower = lower;
            v.upper = upper;
            v.bounded = bounded;
            variables.push_back(v);
            joints[joint].variable = static_cast<int>(variables.size()) - 1;
        }

        void expand(int parentLink)
        {
            auto it = children.find(links[parentLink].name);
            if (it == children.end())
                return;
            for (const ompl_manip::detail::UrdfJointInfo *ji : it->second)
            {
                const std::string key = "joint '" + ji->name + "'";
                int last = -1;
                const bool multi = ji->type == "planar" || ji->type == "floating";
                if (multi && ji->hasMimic)
                    throw InputError(src, key + " <mimic>", "a " + ji->type + " joint cannot be a mimic joint",
                                     ji->line);
                if (ji->type == "fixed")
                {
                    last = addJoint(ji->name, ji->name, Joint::Type::Fixed, parentLink, ji->origin, ji->axis);
                }
                else if (ji->type == "revolute" || ji->type == "prismatic" || ji->type == "continuous")
                {
                    const Joint::Type t = ji->type == "revolute"    ? Joint::Type::Revolute
                                          : ji->type == "prismatic" ? Joint::Type::Prismatic
                                                                    : Joint::Type::Continuous;
                    last = addJoint(ji->name, ji->name, t, parentLink, ji->origin, ji->axis);
                    if (ji->hasMimic)
                    {
                        joints[last].mimicMultiplier = ji->mimicMultiplier;
                        joints[last].mimicOffset = ji->mimicOffset;
                    }
                    else if (t == Joint::Type::Continuous)
                        addVariable(last, -M_PI, M_PI, false);
                    else
                    {
                        if (!ji->hasLimits)
                            throw InputError(src, key, "a " + ji->type + " joint needs a <limit>", ji->line);
                        addVariable(last, ji->lower, ji->upper, true);
                    }
                }
                else if (ji->type == "planar")
                {
                    Eigen::Vector3d u, v;
                    planeBasis(ji->axis, u, v);
                    const auto id = ompl_manip::Pose::Identity();
                    int j = addJoint(ji->name + "/x", ji->name, Joint::Type::Prismatic, parentLink, ji->origin, u);
                    addVariable(j, -10.0, 10.0, false);
                    int l = addLink(ji->name + "/x", j, true);
                    j = addJoint(ji->name + "/y", ji->name, Joint::Type::Prismatic, l, id, v);
                    addVariable(j, -10.0, 10.0, false);
                    l = addLink(ji->name + "/y", j, true);
                    last = addJoint(ji->name + "/theta", ji->name, Joint::Type::Continuous, l, id, ji->axis);
                    addVariable(last, -M_PI, M_PI, false);
                }
                else if (ji->type == "floating")
                {
                    const char *names[6] = {"x", "y", "z", "yaw", "pitch", "roll"};
                    const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                                     Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(),
                                                     Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
                    int l = parentLink;
                    for (int k = 0; k < 6; ++k)
                    {
                        const bool translation = k < 3;
                        const std::string n = ji->name + "/" + names[k];
                        const int j =
                            addJoint(n, ji->name, translation ? Joint::Type::Prismatic : Joint::Type::Continuous, l,
                                     k == 0 ? ji->origin : ompl_manip::Pose::Identity(), axes[k]);
                        addVariable(j, translation ? -10.0 : -M_PI, translation ? 10.0 : M_PI, false);
                        if (k < 5)
                            l = addLink(n, j, true);
                        else
                            last = j;
                    }
                }
                else
                    throw InputError(src, key, "unsupported joint type '" + ji->type + "'", ji->line);
                const int child = addLink(ji->child, last, false);
                expand(child);
            }
        }

        /** \brief Resolves mimic joints to the variable they finally follow (chains of mimics compose). */
        void resolveMimics()
        {
            std::map<std::string, int> single;
            std::map<std::string, const ompl_manip::detail::UrdfJointInfo *> byName;
            for (const auto &ji : info.joints)
                byName[ji.name] = &ji;
            for (std::size_t j = 0; j < joints.size(); ++j)
                if (joints[j].name == joints[j].urdfName)
                    single[joints[j].name] = static_cast<int>(j);
            for (std::size_t j = 0; j < joints.size(); ++j)
            {
                const auto bit = byName.find(joints[j].urdfName);
                if (bit == byName.end() || !bit->second->hasMimic || joints[j].name != joints[j].urdfName)
                    continue;
                double mult = 1.0, off = 0.0;
                const ompl_manip::detail::UrdfJointInfo *cur = bit->second;
                std::size_t depth = 0;
                while (true)
                {
                    const std::string key = "joint '" + cur->name + "' <mimic>";
                    // value(cur) = m * value(target) + o; compose with what we had so far
                    off += mult * cur->mimicOffset;
                    mult *= cur->mimicMultiplier;
                    auto t = single.find(cur->mimicJoint);
                    if (t == single.end())
                        throw InputError(src, key,
                                         "mimics '" + cur->mimicJoint + "', which is not a 1-DOF joint of the robot",
                                         cur->line);
                    const Joint &target = joints[t->second];
                    if (target.type == Joint::Type::Fixed)
                        throw InputError(src, key, "mimics fixed joint '" + cur->mimicJoint + "'", cur->line);
                    if (target.variable >= 0)
                    {
                        joints[j].mimicVariable = target.variable;
                        break;
                    }
                    cur = byName.at(target.urdfName);
                    if (++depth > joints.size())
                        throw InputError(src, key, "mimic joints form a cycle", cur->line);
                }
                joints[j].mimicMultiplier = mult;
                joints[j].mimicOffset = off;
            }
        }
    };

    std::vector<std::string> linkNames(const ompl_manip::detail::UrdfInfo &info)
    {
        std::vector<std::string> names;
        for (const auto &l : info.links)
            names.push_back(l.name);
        return names;
    }

    bool hasLink(const ompl_manip::detail::UrdfInfo &info, const std::string &name)
    {
        for (const auto &l : info.links)
            if (l.name == name)
                return true;
        return false;
    }

    bool hasJoint(const ompl_manip::detail::UrdfInfo &info, const std::string &name)
    {
        for (const auto &j : info.joints)
            if (j.name == name)
                return true;
        return false;
    }

    /** \brief An SRDF <virtual_joint>: its parent frame becomes the root link, joined to the old root. */
    void addVirtualJoint(ompl_manip::detail::UrdfInfo &info, const ompl_manip::SrdfVirtualJoint &vj,
                         const std::string &srdf)
    {
        const std::string key = "virtual_joint '" + vj.name + "'";
        if (vj.childLink != info.rootLink)
            throw InputError(srdf, key + " child_link",
                             "expected the root link '" + info.rootLink + "' of robot '" + info.robotName + "', got '" +
                                 vj.childLink + "'",
                             vj.line);
        if (hasLink(info, vj.parentFrame))
            throw InputError(srdf, key + " parent_frame",
                             "'" + vj.parentFrame + "' is a link of robot '" + info.robotName +
                                 "'; the parent frame of a virtual joint is outside the robot (e.g. world)",
                             vj.line);
        if (hasJoint(info, vj.name))
            throw InputError(srdf, key, "robot '" + info.robotName + "' already has a joint named '" + vj.name + "'",
                             vj.line);
        ompl_manip::detail::UrdfJointInfo j;
        j.name = vj.name;
        j.type = vj.type;
        j.parent = vj.parentFrame;
        j.child = vj.childLink;
        j.axis = vj.type == "planar" ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
        j.line = vj.line;
        info.joints.insert(info.joints.begin(), j);
        ompl_manip::detail::UrdfLinkInfo root;
        root.name = vj.parentFrame;
        info.links.insert(info.links.begin(), root);
        info.rootLink = vj.parentFrame;
    }

    /** \brief Adds the links and joints of \e tool to \e info, its (root) link fixed to its parent link. */
    void attachTool(ompl_manip::detail::UrdfInfo &info, const ompl_manip::AttachedTool &tool, const std::string &file,
                    const ompl_manip::ResourceResolver &resolver)
    {
        const std::string key = tool.key.empty() ? "tool '" + tool.name + "'" : tool.key;
        if (tool.name.empty())
            throw InputError(file, key, "a tool needs a name");
        if (!hasLink(info, tool.parentLink))
            throw InputError(file, key + ".parent",
                             "robot '" + info.robotName + "' has no link '" + tool.parentLink +
                                 "' (links: " + ompl_manip::joinNames(linkNames(info)) + ")");
        if (!tool.origin.matrix().allFinite())
            throw InputError(file, key + ".origin", "expected a finite pose");
        ompl_manip::detail::UrdfInfo part;
        if (!tool.urdf.empty())
        {
            const std::string xml = ompl_manip::detail::readTextFile(tool.urdf, "URDF");
            std::error_code ec;
            const fs::path abs = fs::absolute(tool.urdf, ec);
            part = ompl_manip::detail::readUrdf(xml, tool.urdf, (ec ? fs::path(tool.urdf) : abs).parent_path().string(),
                                                resolver);
        }
        else
        {
            if (tool.geometry.empty())
                throw InputError(file, key, "tool '" + tool.name + "' has no geometry and no URDF");
            ompl_manip::detail::UrdfLinkInfo link;
            link.name = tool.name;
            link.collisions = tool.geometry;
            part.links.push_back(link);
            part.rootLink = tool.name;
        }
        ompl_manip::detail::UrdfJointInfo mount;
        mount.name = tool.name + "_mount";
        mount.type = "fixed";
        mount.parent = tool.parentLink;
        mount.child = part.rootLink;
        mount.origin = tool.origin;
        part.joints.insert(part.joints.begin(), mount);
        for (const auto &l : part.links)
            if (hasLink(info, l.name))
                throw InputError(file, key,
                                 "tool link '" + l.name + "' has the name of a link of robot '" + info.robotName + "'");
        for (const auto &j : part.joints)
            if (hasJoint(info, j.name))
                throw InputError(
                    file, key, "tool joint '" + j.name + "' has the name of a joint of robot '" + info.robotName + "'");
        info.links.insert(info.links.end(), part.links.begin(), part.links.end());
        info.joints.insert(info.joints.end(), part.joints.begin(), part.joints.end());
    }

    void ignoreCollisions(ompl_manip::detail::UrdfInfo &info, const std::string &link, const std::string &key,
                          const std::string &file)
    {
        for (auto &l : info.links)
            if (l.name == link)
            {
                l.collisions.clear();
                return;
            }
        throw InputError(file, key.empty() ? "ignored collision link" : key,
                         "robot '" + info.robotName + "' has no link '" + link +
                             "' (links: " + ompl_manip::joinNames(linkNames(info)) + ")");
    }

    /** \brief Replaces the bounds of the variable of joint \e o.joint. */
    void overrideLimits(TreeBuilder &b, const ompl_manip::JointLimitsOverride &o, const std::string &file)
    {
        const std::string key = o.key.empty() ? "joint limits '" + o.joint + "'" : o.key;
        if (!std::isfinite(o.lower) || !std::isfinite(o.upper) || o.lower > o.upper)
            throw InputError(
                file, key,
                "expected finite [lower, upper] with lower <= upper, got [" + num(o.lower) + ", " + num(o.upper) + "]");
        for (Variable &v : b.variables)
            if (v.name == o.joint)
            {
                v.lower = o.lower;
                v.upper = o.upper;
                v.bounded = true;
                return;
            }
        std::vector<std::string> parts, all;
        for (const Joint &j : b.joints)
        {
            if (j.urdfName == o.joint && j.variable >= 0)
                parts.push_back(j.name);
            if (j.name == o.joint)
                throw InputError(file, key,
                                 "joint '" + o.joint + "' has no degree of freedom of its own (fixed or mimic)");
            if (j.variable >= 0)
                all.push_back(j.name);
        }
        if (!parts.empty())
            throw InputError(file, key,
                             "joint '" + o.joint + "' has several degrees of freedom (" + ompl_manip::joinNames(parts) +
                                 "): give the limits of each by name");
        throw InputError(file, key,
                         "robot '" + b.info.robotName + "' has no joint '" + o.joint +
                             "' (joints with a degree of freedom: " + ompl_manip::joinNames(all) + ")");
    }

    ompl_manip::RobotModel::ConstPtr build(ompl_manip::detail::UrdfInfo info, const std::string &sourceName,
                                           const ompl_manip::ResourceResolver &resolver,
                                           const ompl_manip::RobotModelOptions &options)
    {
        std::vector<ompl_manip::SrdfInfo> srdfs;
        for (const std::string &f : options.srdfFiles)
            srdfs.push_back(ompl_manip::readSrdfFile(f));
        for (const auto &srdf : srdfs)
            for (const auto &vj : srdf.virtualJoints)
                addVirtualJoint(info, vj, srdf.file);
        for (const auto &tool : options.tools)
            attachTool(info, tool, options.sourceFile, resolver);
        for (const auto &[link, key] : options.ignoredCollisionLinks)
            ignoreCollisions(info, link, key, options.sourceFile);
        ompl_manip::detail::checkTree(info, sourceName);

        TreeBuilder b(info, sourceName);
        const int root = b.addLink(info.rootLink, -1, false);
        b.expand(root);
        b.resolveMimics();
        for (const auto &o : options.jointLimits)
            overrideLimits(b, o, options.sourceFile);
        auto model = std::make_shared<ompl_manip::RobotModel>(info.robotName, std::move(b.links), std::move(b.joints),
                                                              std::move(b.variables), sourceName);
        for (const auto &srdf : srdfs)
            model->applySrdf(srdf);
        model->checkSrdfSubgroups();
        return model;
    }

    std::string parentDir(const std::string &path)
    {
        std::error_code ec;
        const fs::path abs = fs::absolute(path, ec);
        return (ec ? fs::path(path) : abs).parent_path().string();
    }
}  // namespace

ompl_manip::RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
                                   std::vector<Variable> variables, std::string sourceFile)
    : name_(std::move(name))
    , links_(std::move(links))
    , joints_(std::move(joints))
    , variables_(std::move(variables))
    , sourceFile_(std::move(sourceFile))
{
    checkLinks();
    checkJoints();
    checkVariables();
    computeAdjacency();
}

void ompl_manip::RobotModel::checkLinks() const
{
    const std::string who = "robot '" + name_ + "': ";
    const int nl = static_cast<int>(links_.size());
    const int nj = static_cast<int>(joints_.size());
    if (nl == 0)
        throw Exception(who + "has no link");
    if (links_[0].parentJoint != -1)
        throw Exception(who + "root link '" + links_[0].name + "' has a parent joint");
    std::map<std::string, int> names;
    for (int l = 0; l < nl; ++l)
    {
        const Link &link = links_[l];
        if (!names.emplace(link.name, l).second)
            throw Exception(who + "two links are named '" + link.name + "'");
        if (l > 0 && (link.parentJoint < 0 || link.parentJoint >= nj || joints_[link.parentJoint].childLink != l))
            throw Exception(who + "link '" + link.name + "' has an invalid parent joint");
        for (int c : link.childJoints)
            if (c < 0 || c >= nj || joints_[c].parentLink != l)
                throw Exception(who + "link '" + link.name + "' lists an invalid child joint");
        for (const auto &g : link.collisions)
        {
            if (!g.origin.matrix().allFinite())
                throw Exception(who + "link '" + link.name + "' has a non-finite collision origin");
            if (g.shape.type == Shape::Type::Mesh && !g.shape.mesh)
                throw Exception(who + "link '" + link.name + "' has a mesh shape without a mesh");
        }
    }
}

void ompl_manip::RobotModel::checkJoints() const
{
    const std::string who = "robot '" + name_ + "': ";
    const int nl = static_cast<int>(links_.size());
    const int nj = static_cast<int>(joints_.size());
    const int nv = static_cast<int>(variables_.size());
    std::map<std::string, int> names;
    for (int j = 0; j < nj; ++j)
    {
        const Joint &joint = joints_[j];
        const std::string jw = who + "joint '" + joint.name + "' ";
        if (!names.emplace(joint.name, j).second)
            throw Exception(who + "two joints are named '" + joint.name + "'");
        if (joint.parentLink < 0 || joint.parentLink >= nl || joint.childLink <= 0 || joint.childLink >= nl)
            throw Exception(jw + "has an invalid parent or child link");
        if (links_[joint.childLink].parentJoint != j)
            throw Exception(jw + "is not the parent joint of its child link");
        if (links_[joint.parentLink].parentJoint >= j)
            throw Exception(jw + "is not in topological order");
        if (!joint.origin.matrix().allFinite())
            throw Exception(jw + "has a non-finite origin");
        if (joint.type != Joint::Type::Fixed && (!joint.axis.allFinite() || std::abs(joint.axis.norm() - 1.0) > 1e-9))
            throw Exception(jw + "has a non-unit axis");
        if (joint.type == Joint::Type::Fixed && (joint.variable != -1 || joint.mimicVariable != -1))
            throw Exception(jw + "is fixed but has a variable");
        if (joint.type == Joint::Type::Fixed)
            continue;
        const bool mimic = joint.mimicVariable >= 0;
        if (mimic == (joint.variable >= 0))
            throw Exception(jw + "must have either a variable or a mimicked variable");
        if (joint.variable >= nv || joint.mimicVariable >= nv)
            throw Exception(jw + "has an invalid variable index");
        if (joint.variable >= 0 && variables_[joint.variable].joint != j)
            throw Exception(jw + "and its variable disagree");
        if (!std::isfinite(joint.mimicMultiplier) || !std::isfinite(joint.mimicOffset))
            throw Exception(jw + "has a non-finite mimic multiplier or offset");
    }
}

void ompl_manip::RobotModel::checkVariables() const
{
    const std::string who = "robot '" + name_ + "': ";
    const int nj = static_cast<int>(joints_.size());
    for (int v = 0; v < static_cast<int>(variables_.size()); ++v)
    {
        const Variable &var = variables_[v];
        const std::string vw = who + "variable '" + var.name + "' ";
        if (var.joint < 0 || var.joint >= nj || joints_[var.joint].variable != v)
            throw Exception(vw + "has an invalid joint");
        if (!std::isfinite(var.lower) || !std::isfinite(var.upper))
            throw Exception(vw + "has non-finite bounds");
        if (var.lower > var.upper)
            throw Exception(vw + "has lower bound " + num(var.lower) + " > upper bound " + num(var.upper));
    }
}

void ompl_manip::RobotModel::computeAdjacency()
{
    // Links joined by one joint, seen through links without geometry (MoveIt's rule).
    const int nl = static_cast<int>(links_.size());
    for (int a = 0; a < nl; ++a)
    {
        if (links_[a].collisions.empty())
            continue;
        std::vector<bool> seen(nl, false);
        std::deque<int> todo{a};
        seen[a] = true;
        while (!todo.empty())
        {
            const int l = todo.front();
            todo.pop_front();
            std::vector<int> nbrs;
            if (links_[l].parentJoint >= 0)
                nbrs.push_back(joints_[links_[l].parentJoint].parentLink);
            for (int c : links_[l].childJoints)
                nbrs.push_back(joints_[c].childLink);
            for (int n : nbrs)
            {
                if (seen[n])
                    continue;
                seen[n] = true;
                if (links_[n].collisions.empty())
                    todo.push_back(n);
                else
                    adjacent_.emplace(std::min(a, n), std::max(a, n));
            }
        }
    }
}

ompl_manip::RobotModel::ConstPtr ompl_manip::RobotModel::loadUrdfFile(const std::string &urdfPath,
                                                                      const ResourceResolver &resolver,
                                                                      const std::string &srdfPath)
{
    RobotModelOptions options;
    if (!srdfPath.empty())
        options.srdfFiles.push_back(srdfPath);
    return load(urdfPath, resolver, options);
}

ompl_manip::RobotModel::ConstPtr ompl_manip::RobotModel::load(const std::string &urdfPath,
                                                              const ResourceResolver &resolver,
                                                              const RobotModelOptions &options)
{
    const std::string xml = detail::readTextFile(urdfPath, "URDF");
    return build(detail::readUrdf(xml, urdfPath, parentDir(urdfPath), resolver), urdfPath, resolver, options);
}

ompl_manip::RobotModel::ConstPtr ompl_manip::RobotModel::loadUrdfString(const std::string &xml,
                                                                        const std::string &sourceName,
                                                                        const std::string &baseDir,
                                                                        const ResourceResolver &resolver,
                                                                        const std::string &srdfPath)
{
    RobotModelOptions options;
    if (!srdfPath.empty())
        options.srdfFiles.push_back(srdfPath);
    return build(detail::readUrdf(xml, sourceName, baseDir, resolver), sourceName, resolver, options);
}

void ompl_manip::RobotModel::applySrdf(const SrdfInfo &srdf)
{
    auto linkOf = [&](const std::string &name, const std::string &key, int line)
    {
        const int l = findLink(name);
        if (l < 0)
            throw InputError(srdf.file, key,
                             "unknown link '" + name + "' (robot '" + name_ + "' has: " + listNames(links_) + ")",
                             line);
        return l;
    };
    for (const SrdfDisabledPair &d : srdf.disabledPairs)
    {
        const int a = linkOf(d.link1, "disable_collisions link1", d.line);
        const int b = linkOf(d.link2, "disable_collisions link2", d.line);
        if (a != b)
            disableCollision(a, b);
    }
    for (const SrdfGroup &g : srdf.groups)
    {
        const std::string key = "group '" + g.name + "'";
        for (const SrdfGroup &other : srdfGroups_)
            if (other.name == g.name)
                throw InputError(srdf.file, key, "duplicate group name (also in " + other.file + ")", g.line);
        for (const auto &[base, tip] : g.chains)
        {
            const int b = linkOf(base, key + " <chain> base_link", g.line);
            const int t = linkOf(tip, key + " <chain> tip_link", g.line);
            if (!isDescendant(t, b))
                throw InputError(srdf.file, key + " <chain>",
                                 "base link '" + base + "' is not an ancestor of tip link '" + tip + "'", g.line);
        }
        for (const std::string &j : g.joints)
            if (findJoint(j) < 0)
                throw InputError(srdf.file, key + " <joint>",
                                 "unknown joint '" + j + "' (robot '" + name_ + "' has: " + listNames(joints_) + ")",
                                 g.line);
        for (const std::string &l : g.links)
            linkOf(l, key + " <link>", g.line);
        srdfGroups_.push_back(g);
    }
}

void ompl_manip::RobotModel::checkSrdfSubgroups() const
{
    std::vector<bool> in(joints_.size(), false);
    for (const SrdfGroup &g : srdfGroups_)
    {
        std::vector<std::string> visiting;
        addGroupJoints(g, in, visiting);
    }
}

void ompl_manip::RobotModel::addGroupJoints(const SrdfGroup &group, std::vector<bool> &in,
                                            std::vector<std::string> &visiting) const
{
    const std::string key = "group '" + group.name + "'";
    if (std::find(visiting.begin(), visiting.end(), group.name) != visiting.end())
        throw InputError(group.file, key + " <group>",
                         "groups include each other in a cycle: " + joinNames(visiting) + ", " + group.name,
                         group.line);
    visiting.push_back(group.name);
    auto addUrdfJoint = [&](int j)
    {
        for (int k : jointsOfUrdfJoint(joints_[j].urdfName))
            in[k] = true;
    };
    for (const std::string &j : group.joints)
        addUrdfJoint(findJoint(j));
    for (const std::string &l : group.links)
    {
        const int link = findLink(l);
        if (links_[link].parentJoint >= 0)
            addUrdfJoint(links_[link].parentJoint);
    }
    for (const auto &[base, tip] : group.chains)
        for (int l = findLink(tip), b = findLink(base); l != b; l = joints_[links_[l].parentJoint].parentLink)
            in[links_[l].parentJoint] = true;
    for (const std::string &sub : group.subgroups)
    {
        const SrdfGroup *found = nullptr;
        std::vector<std::string> names;
        for (const SrdfGroup &g : srdfGroups_)
        {
            names.push_back(g.name);
            if (g.name == sub)
                found = &g;
        }
        if (found == nullptr)
            throw InputError(group.file, key + " <group>",
                             "unknown group '" + sub + "' (groups: " + joinNames(names) + ")", group.line);
        addGroupJoints(*found, in, visiting);
    }
    visiting.pop_back();
}

std::vector<int> ompl_manip::RobotModel::srdfGroupJoints(const std::string &name) const
{
    std::vector<std::string> names;
    for (const SrdfGroup &g : srdfGroups_)
    {
        names.push_back(g.name);
        if (g.name != name)
            continue;
        std::vector<bool> in(joints_.size(), false);
        std::vector<std::string> visiting;
        addGroupJoints(g, in, visiting);
        std::vector<int> r;
        for (std::size_t j = 0; j < in.size(); ++j)
            if (in[j])
                r.push_back(static_cast<int>(j));
        return r;
    }
    throw Exception("robot '" + name_ + "' has no SRDF group '" + name +
                    "' (groups: " + (names.empty() ? std::string("none") : joinNames(names)) + ")");
}

int ompl_manip::RobotModel::findLink(const std::string &name) const
{
    for (std::size_t i = 0; i < links_.size(); ++i)
        if (links_[i].name == name)
            return static_cast<int>(i);
    return -1;
}

int ompl_manip::RobotModel::linkIndex(const std::string &name) const
{
    const int i = findLink(name);
    if (i < 0)
        throw Exception("robot '" + name_ + "' has no link '" + name + "' (links: " + listNames(links_) + ")");
    return i;
}

int ompl_manip::RobotModel::findJoint(const std::string &name) const
{
    for (std::size_t i = 0; i < joints_.size(); ++i)
        if (joints_[i].name == name)
            return static_cast<int>(i);
    for (std::size_t i = 0; i < joints_.size(); ++i)
        if (joints_[i].urdfName == name)
            return static_cast<int>(i);
    return -1;
}

int ompl_manip::RobotModel::jointIndex(const std::string &name) const
{
    const int i = findJoint(name);
    if (i < 0)
        throw Exception("robot '" + name_ + "' has no joint '" + name + "' (joints: " + listNames(joints_) + ")");
    return i;
}

std::vector<int> ompl_manip::RobotModel::jointsOfUrdfJoint(const std::string &urdfName) const
{
    std::vector<int> r;
    for (std::size_t i = 0; i < joints_.size(); ++i)
        if (joints_[i].urdfName == urdfName)
            r.push_back(static_cast<int>(i));
    return r;
}

bool ompl_manip::RobotModel::selfCollisionEnabled(int a, int b) const
{
    const int n = static_cast<int>(links_.size());
    if (a < 0 || b < 0 || a >= n || b >= n)
        throw Exception("robot '" + name_ + "': link index out of range in selfCollisionEnabled(" + std::to_string(a) +
                        ", " + std::to_string(b) + ")");
    if (a == b || links_[a].collisions.empty() || links_[b].collisions.empty())
        return false;
    const std::pair<int, int> p(std::min(a, b), std::max(a, b));
    return adjacent_.count(p) == 0 && disabled_.count(p) == 0;
}

void ompl_manip::RobotModel::disableCollision(int a, int b)
{
    const int n = static_cast<int>(links_.size());
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
        throw Exception("robot '" + name_ + "': invalid link pair (" + std::to_string(a) + ", " + std::to_string(b) +
                        ") in disableCollision");
    disabled_.emplace(std::min(a, b), std::max(a, b));
}

Eigen::VectorXd ompl_manip::RobotModel::defaultConfiguration() const
{
    Eigen::VectorXd q(variables_.size());
    for (std::size_t i = 0; i < variables_.size(); ++i)
        q[i] = std::min(std::max(0.0, variables_[i].lower), variables_[i].upper);
    return q;
}

bool ompl_manip::RobotModel::isDescendant(int descendant, int ancestor) const
{
    const int n = static_cast<int>(links_.size());
    if (descendant < 0 || ancestor < 0 || descendant >= n || ancestor >= n)
        return false;
    int l = descendant;
    while (true)
    {
        if (l == ancestor)
            return true;
        if (links_[l].parentJoint < 0)
            return false;
        l = joints_[links_[l].parentJoint].parentLink;
    }
}

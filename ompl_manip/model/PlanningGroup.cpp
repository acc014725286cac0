// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/PlanningGroup.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"

namespace
{
    std::string num(double v)
    {
        return ompl_manip::formatNumber(v, 6);
    }
}  // namespace

ompl_manip::PlanningGroup::PlanningGroup(RobotModel::ConstPtr model, const std::string &baseLink,
                                         const std::string &tipLink, const std::vector<std::string> &extraJoints,
                                         Eigen::VectorXd fixedConfiguration, const Pose &rootPose,
                                         const Pose &tipOffset, const std::vector<std::string> &gripperLinks)
    : model_(std::move(model)), rootPose_(rootPose), tipOffset_(tipOffset)
{
    if (!model_)
        throw Exception("PlanningGroup: no robot model");
    const RobotModel &m = *model_;
    const std::string who = "robot '" + m.name() + "'";
    baseLink_ = m.linkIndex(baseLink);
    tipLink_ = m.linkIndex(tipLink);
    if (!m.isDescendant(tipLink_, baseLink_))
        throw Exception(who + ": base link '" + baseLink + "' is not an ancestor of tip link '" + tipLink + "'");
    if (!rootPose_.matrix().allFinite() || !tipOffset_.matrix().allFinite())
        throw Exception(who + ": planning group root pose or tip offset is not finite");
    addVariables(extraJoints);
    if (variables_.empty())
        throw Exception(who + ": planning group from '" + baseLink + "' to '" + tipLink + "' has no variable");
    const std::size_t n = variables_.size();
    lower_.resize(n);
    upper_.resize(n);
    bounded_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        const Variable &v = m.variables()[variables_[i]];
        lower_[i] = v.lower;
        upper_[i] = v.upper;
        bounded_[i] = v.bounded;
    }
    setFixedConfiguration(std::move(fixedConfiguration));
    setGripperLinks(gripperLinks);
}

void ompl_manip::PlanningGroup::addVariables(const std::vector<std::string> &extraJoints)
{
    const RobotModel &m = *model_;
    const std::string who = "robot '" + m.name() + "'";
    auto addVariable = [&](int joint, const std::string &from)
    {
        const int v = m.joints()[joint].variable;
        if (v < 0)
            return false;
        if (std::find(variables_.begin(), variables_.end(), v) != variables_.end())
            throw Exception(who + ": joint '" + m.joints()[joint].name + "' appears twice in the planning group (" +
                            from + ")");
        variables_.push_back(v);
        return true;
    };
    for (const auto &name : extraJoints)
    {
        std::vector<int> js = m.jointsOfUrdfJoint(name);
        if (js.empty())
            js.push_back(m.jointIndex(name));  // throws, listing the joints, when there is none
        bool any = false;
        for (int j : js)
            any = addVariable(j, "extra joint") || any;
        if (!any)
            throw Exception(who + ": extra joint '" + name + "' has no variable (it is fixed or a mimic joint)");
    }
    std::vector<int> chain;
    for (int l = tipLink_; l != baseLink_; l = m.joints()[m.links()[l].parentJoint].parentLink)
        chain.push_back(m.links()[l].parentJoint);
    std::reverse(chain.begin(), chain.end());
    for (int j : chain)
        addVariable(j, "chain from '" + m.links()[baseLink_].name + "' to '" + m.links()[tipLink_].name + "'");
}

void ompl_manip::PlanningGroup::setFixedConfiguration(Eigen::VectorXd fixedConfiguration)
{
    const RobotModel &m = *model_;
    if (fixedConfiguration.size() == 0)
    {
        fixed_ = m.defaultConfiguration();
        return;
    }
    if (static_cast<std::size_t>(fixedConfiguration.size()) != m.numVariables())
    {
        std::vector<std::string> names;
        for (const auto &v : m.variables())
            names.push_back(v.name);
        throw Exception("fixed configuration has " + std::to_string(fixedConfiguration.size()) + " values, robot '" +
                        m.name() + "' has " + std::to_string(m.numVariables()) + " (" + joinNames(names) + ")");
    }
    for (std::size_t i = 0; i < m.numVariables(); ++i)
    {
        if (std::find(variables_.begin(), variables_.end(), static_cast<int>(i)) != variables_.end())
            continue;
        const Variable &v = m.variables()[i];
        const double x = fixedConfiguration[i];
        if (!std::isfinite(x))
            throw Exception("fixed configuration[" + std::to_string(i) + "] (" + v.name + ") = " + num(x) +
                            " is not finite");
        if (v.bounded && (x < v.lower - 1e-9 || x > v.upper + 1e-9))
            throw Exception("fixed configuration[" + std::to_string(i) + "] (" + v.name + ") = " + num(x) +
                            " is outside [" + num(v.lower) + ", " + num(v.upper) + "]");
    }
    fixed_ = std::move(fixedConfiguration);
}

void ompl_manip::PlanningGroup::setGripperLinks(const std::vector<std::string> &gripperLinks)
{
    const RobotModel &m = *model_;
    isGripper_.assign(m.links().size(), false);
    if (gripperLinks.empty())
    {
        for (std::size_t l = 0; l < m.links().size(); ++l)
            if (m.isDescendant(static_cast<int>(l), tipLink_))
                gripperLinks_.push_back(static_cast<int>(l));
    }
    else
        for (const auto &name : gripperLinks)
        {
            const int l = m.linkIndex(name);
            if (!isGripper_[l])
                gripperLinks_.push_back(l);
            isGripper_[l] = true;
        }
    for (int l : gripperLinks_)
        isGripper_[l] = true;
}

ompl_manip::PlanningGroup::Chain ompl_manip::PlanningGroup::srdfGroupChain(const RobotModel &model,
                                                                           const std::string &group,
                                                                           const std::string &tipLink)
{
    const std::vector<int> joints = model.srdfGroupJoints(group);
    std::vector<bool> in(model.joints().size(), false);
    for (int j : joints)
        in[j] = true;
    Chain c;
    c.tipLink = tipLink;
    if (c.tipLink.empty())
    {
        // The tip of the group's last chain, or of a subgroup's (depth first).
        std::vector<std::string> todo{group};
        while (!todo.empty() && c.tipLink.empty())
        {
            const std::string name = todo.back();
            todo.pop_back();
            for (const SrdfGroup &g : model.srdfGroups())
                if (g.name == name)
                {
                    if (!g.chains.empty())
                        c.tipLink = g.chains.back().second;
                    todo.insert(todo.end(), g.subgroups.rbegin(), g.subgroups.rend());
                }
        }
        if (c.tipLink.empty())
            throw Exception("SRDF group '" + group + "' of robot '" + model.name() +
                            "' has no <chain> (nor a subgroup with one): name the tip link of the planning group");
    }
    // The chain runs up from the tip while the joints on the way are in the group or have no variable.
    int base = model.linkIndex(c.tipLink);
    std::vector<bool> onChain(model.joints().size(), false);
    while (model.links()[base].parentJoint >= 0)
    {
        const int pj = model.links()[base].parentJoint;
        if (model.joints()[pj].variable >= 0 && !in[pj])
            break;
        onChain[pj] = true;
        base = model.joints()[pj].parentLink;
    }
    c.baseLink = model.links()[base].name;
    for (int j : joints)
        if (!onChain[j] && model.joints()[j].variable >= 0)
            c.extraJoints.push_back(model.joints()[j].name);
    return c;
}

std::vector<std::string> ompl_manip::PlanningGroup::variableNames() const
{
    std::vector<std::string> r;
    for (int v : variables_)
        r.push_back(model_->variables()[v].name);
    return r;
}

void ompl_manip::PlanningGroup::toFull(const Eigen::Ref<const Eigen::VectorXd> &q, Eigen::VectorXd &full) const
{
    if (static_cast<std::size_t>(q.size()) != variables_.size())
        throw Exception("PlanningGroup::toFull: got " + std::to_string(q.size()) + " values, group of robot '" +
                        model_->name() + "' has " + std::to_string(variables_.size()));
    full = fixed_;
    for (std::size_t i = 0; i < variables_.size(); ++i)
        full[variables_[i]] = q[i];
}

Eigen::VectorXd ompl_manip::PlanningGroup::fromFull(const Eigen::VectorXd &full) const
{
    if (static_cast<std::size_t>(full.size()) != model_->numVariables())
        throw Exception("PlanningGroup::fromFull: got " + std::to_string(full.size()) + " values, robot '" +
                        model_->name() + "' has " + std::to_string(model_->numVariables()));
    Eigen::VectorXd q(variables_.size());
    for (std::size_t i = 0; i < variables_.size(); ++i)
        q[i] = full[variables_[i]];
    return q;
}

bool ompl_manip::PlanningGroup::isGripperLink(int link) const
{
    return link >= 0 && static_cast<std::size_t>(link) < isGripper_.size() && isGripper_[link];
}

void ompl_manip::PlanningGroup::checkConfiguration(const Eigen::VectorXd &q, const std::string &what,
                                                   double tolerance) const
{
    const std::vector<std::string> names = variableNames();
    if (static_cast<std::size_t>(q.size()) != variables_.size())
        throw Exception(what + " has " + std::to_string(q.size()) + " values, group of robot '" + model_->name() +
                        "' has " + std::to_string(variables_.size()) + " (" + joinNames(names) + ")");
    for (std::size_t i = 0; i < variables_.size(); ++i)
    {
        const std::string at = what + "[" + std::to_string(i) + "] (" + names[i] + ")";
        if (std::isnan(q[i]))
            throw Exception(at + " is NaN");
        if (!std::isfinite(q[i]))
            throw Exception(at + " = " + num(q[i]) + " is not finite");
        if (bounded_[i] && (q[i] < lower_[i] - tolerance || q[i] > upper_[i] + tolerance))
            throw Exception(at + " = " + num(q[i]) + " is outside [" + num(lower_[i]) + ", " + num(upper_[i]) + "]");
    }
}

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace ompl_manip
{
    /** \brief An SRDF <virtual_joint name= type= parent_frame= child_link=/> as MoveIt reads it: a joint of type
        "fixed", "planar" (x, y in the parent frame's x-y plane, theta about its z) or "floating" between a frame
        outside the robot (\e parentFrame, e.g. "world") and the URDF's root link (\e childLink). */
    struct SrdfVirtualJoint
    {
        std::string name;
        std::string type;
        std::string parentFrame;
        std::string childLink;
        /** \brief Line of the element in the SRDF (0 if unknown). */
        int line{0};
    };

    /** \brief An SRDF <group> as written: its <chain base_link= tip_link=/>, <joint name=/>, <link name=/> and
        <group name=/> (subgroup) members, in document order. RobotModel::srdfGroupJoints() resolves it as MoveIt
        does. */
    struct SrdfGroup
    {
        std::string name;
        /** \brief (base_link, tip_link) of each <chain>. */
        std::vector<std::pair<std::string, std::string>> chains;
        std::vector<std::string> joints;
        std::vector<std::string> links;
        std::vector<std::string> subgroups;
        /** \brief The SRDF file and the line of the <group> element (for messages). */
        std::string file;
        int line{0};
    };

    /** \brief A <disable_collisions link1= link2=/> pair as written. */
    struct SrdfDisabledPair
    {
        std::string link1, link2;
        int line{0};
    };

    /** \brief What the project reads from an SRDF: virtual joints, groups and disabled collision pairs (every other
        element, e.g. <group_state>, <end_effector> or HPP's <gripper>, is ignored). */
    struct SrdfInfo
    {
        std::string file;
        std::string robotName;
        std::vector<SrdfVirtualJoint> virtualJoints;
        std::vector<SrdfGroup> groups;
        std::vector<SrdfDisabledPair> disabledPairs;
    };

    /** \brief Reads an SRDF file. Throws InputError naming the file, the element ("group 'arm' <chain>
        tip_link") and the line when it cannot be read, is not well-formed XML, has no <robot> root, or an element it
        reads misses an attribute, has an unknown virtual joint type or a duplicate group name. Link and joint names
        are checked against the robot by RobotModel. */
    SrdfInfo readSrdfFile(const std::string &path);
}  // namespace ompl_manip

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <Eigen/Core>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ompl_manip/model/Geometry.h"
#include "ompl_manip/model/ResourceResolver.h"
#include "ompl_manip/model/Srdf.h"

namespace ompl_manip
{
    /** \brief A link (rigid body) of the kinematic tree. Links created to expand a multi-DOF URDF joint
        (planar, floating) into 1-DOF joints are \e virtual: no geometry, named "JOINT/x", "JOINT/y", ... */
    struct Link
    {
        std::string name;
        /** \brief Index of the joint whose child this link is; -1 for the root link (index 0). */
        int parentJoint{-1};
        /** \brief Indices of the joints whose parent this link is. */
        std::vector<int> childJoints;
        /** \brief Collision geometry, origins in this link's frame. */
        std::vector<CollisionGeometry> collisions;
        bool isVirtual{false};
    };

    /** \brief An elementary joint with at most one degree of freedom. URDF planar joints become
        prismatic, prismatic, revolute; floating joints become 3 prismatic + 3 revolute (z, y, x: yaw, pitch, roll).
        Pose of child link in parent link = origin * motion(value), motion = rotation about / translation along
        \e axis (unit vector in the joint frame).
        Expansion details (loader): planar joint J with normal n: "J/x" prismatic along u (origin = the URDF origin),
        "J/y" prismatic along v, "J/theta" about n (origins identity), where u is the coordinate axis least aligned
        with n projected on the plane and v = n x u (n = z gives u = x, v = y); floating joint J: "J/x", "J/y", "J/z"
        along the joint frame's x, y, z (the first carries the URDF origin), then "J/yaw", "J/pitch", "J/roll" about
        z, y, x, so the rotation is Rz(yaw) Ry(pitch) Rx(roll) as URDF rpy. Their angles have Type::Continuous
        (unbounded, sampled in [-pi, pi]); translations are Prismatic with unbounded variables. */
    struct Joint
    {
        enum class Type
        {
            Fixed,
            Revolute,
            Continuous,
            Prismatic
        };
        /** \brief Name of this elementary joint (the URDF name, or "URDFNAME/x" etc. for expanded joints). */
        std::string name;
        /** \brief Name of the URDF joint it comes from. */
        std::string urdfName;
        Type type{Type::Fixed};
        int parentLink{-1};
        int childLink{-1};
        /** \brief Pose of the joint frame in the parent link frame (URDF <origin>). */
        Pose origin{Pose::Identity()};
        Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
        /** \brief Index into the configuration vector; -1 for fixed joints and mimic joints. */
        int variable{-1};
        /** \brief Mimic joints: value = mimicMultiplier * q[mimicVariable] + mimicOffset; -1 when not a mimic joint. */
        int mimicVariable{-1};
        double mimicMultiplier{1.0};
        double mimicOffset{0.0};
    };

    /** \brief One degree of freedom of the configuration vector (radians or metres). */
    struct Variable
    {
        std::string name;
        int joint{-1};
        double lower{0.0};
        double upper{0.0};
        /** \brief False for continuous joints and unbounded planar/floating parts (then lower/upper are a
            sampling range: [-pi, pi] for angles, [-10, 10] m for translations unless the URDF says otherwise). */
        bool bounded{true};
    };

    /** \brief A tool body fixed to a link of the robot (a suction cup, a parallel gripper made of boxes), for a robot
        whose URDF has none. Its links become robot links (forward kinematics, collision, gripper links). */
    struct AttachedTool
    {
        /** \brief A geometry tool is one link named \e name; a URDF tool keeps the names of its links. Either way the
            tool's (root) link hangs from \e parentLink by a fixed joint named "NAME_mount". */
        std::string name;
        std::string parentLink;
        /** \brief Pose of the tool's (root) link frame in the \e parentLink frame. */
        Pose origin{Pose::Identity()};
        /** \brief The tool's geometry in its link frame (a one-link tool); empty when \e urdf is given. */
        std::vector<CollisionGeometry> geometry;
        /** \brief Or a URDF file: its links and joints join the robot (meshes resolved as for the robot). */
        std::string urdf;
        /** \brief Where the tool was given (e.g. "robot.tools[0]"), the key of error messages. */
        std::string key;
    };

    /** \brief New limits [lower, upper] (rad or m) of a joint's variable, replacing the URDF's (or bounding an
        unbounded one: a continuous joint, a part "J/x" of a planar or floating joint). */
    struct JointLimitsOverride
    {
        /** \brief Name of a joint with one variable (for planar/floating joints the part, e.g. "base/x"). */
        std::string joint;
        double lower{0.0};
        double upper{0.0};
        /** \brief Where it was given (e.g. "robot.joint_limits.base_x"), the key of error messages. */
        std::string key;
    };

    /** \brief What RobotModel::load() applies to a URDF, in this order: the SRDFs' virtual joints, the tools, the
        ignored collision geometry, the joint limits, then the SRDFs' disabled pairs and groups. */
    struct RobotModelOptions
    {
        /** \brief SRDF files, read in order (virtual joints, groups, disabled collision pairs). */
        std::vector<std::string> srdfFiles;
        std::vector<AttachedTool> tools;
        /** \brief Links whose collision geometry is dropped (e.g. safety-zone volumes of a vendor URDF); each pair of
            a link name and the key it was given at. */
        std::vector<std::pair<std::string, std::string>> ignoredCollisionLinks;
        std::vector<JointLimitsOverride> jointLimits;
        /** \brief The file these options come from (e.g. the problem YAML), named in their error messages. */
        std::string sourceFile;
    };

    /** \brief Immutable kinematic tree with collision geometry, loaded from URDF (+ optional SRDF).
        Joints are stored in topological order: a joint's parent link's own parent joint has a smaller index.
        Link 0 is the root. Shared between threads; per-thread buffers live in KinematicsData. */
    class RobotModel
    {
    public:
        using ConstPtr = std::shared_ptr<const RobotModel>;

        /** \brief Builds a model from parts; validates the tree (indices, topological order, unit axes, finite
            values, limits lower <= upper) and throws Exception saying what is wrong. Computes adjacency. */
        RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
                   std::vector<Variable> variables, std::string sourceFile = "");

        /** \brief Loads \e urdfPath; meshes resolved through \e resolver (the URDF's directory is always searched).
            Links are numbered depth-first from the root, children in document order; variables follow the joints.
            Revolute/prismatic bounds come from <limit>; continuous joints are unbounded with range [-pi, pi].
            Mimic joints have no variable: their value is mimicMultiplier * q[mimicVariable] + mimicOffset (chains of
            mimic joints are composed). Only <collision> elements are read (<visual> is ignored).
            If \e srdfPath is not empty, its <disable_collisions link1= link2=/> pairs are read.
            Throws InputError naming the file (and the link/joint) on malformed XML, unknown links in the SRDF,
            missing meshes, NaN values or invalid limits. */
        static ConstPtr loadUrdfFile(const std::string &urdfPath, const ResourceResolver &resolver = ResourceResolver(),
                                     const std::string &srdfPath = "");
        /** \brief Loads \e urdfPath as loadUrdfFile() does and applies \e options (RobotModelOptions). An SRDF
            <virtual_joint> (as MoveIt reads it: \e child_link must be the URDF's root link) adds its parent_frame as
            the new root link and the joint between: planar joints give "NAME/x", "NAME/y" (unbounded, sampled in
            [-10, 10] m) and "NAME/theta" (continuous), floating joints as described at Joint. Errors in an option
            throw InputError naming options.sourceFile and the option's key ("robot.tools[0].parent: robot 'iiwa' has
            no link 'flange' (links: ...)"); errors inside a URDF or SRDF name that file. */
        static ConstPtr load(const std::string &urdfPath, const ResourceResolver &resolver,
                             const RobotModelOptions &options);
        /** \brief Same from a string; \e sourceName is used in messages and \e baseDir to resolve relative URIs. */
        static ConstPtr loadUrdfString(const std::string &xml, const std::string &sourceName,
                                       const std::string &baseDir,
                                       const ResourceResolver &resolver = ResourceResolver(),
                                       const std::string &srdfPath = "");

        const std::string &name() const
        {
            return name_;
        }
        const std::string &sourceFile() const
        {
            return sourceFile_;
        }
        const std::vector<Link> &links() const
        {
            return links_;
        }
        const std::vector<Joint> &joints() const
        {
            return joints_;
        }
        const std::vector<Variable> &variables() const
        {
            return variables_;
        }
        std::size_t numVariables() const
        {
            return variables_.size();
        }

        /** \brief Index of the link, or -1. */
        int findLink(const std::string &name) const;
        /** \brief Index of the link; throws Exception "robot 'ur5' has no link 'X' (links: a, b, ...)". */
        int linkIndex(const std::string &name) const;
        /** \brief Index of the elementary joint, or -1. A URDF planar/floating joint name finds its first part. */
        int findJoint(const std::string &name) const;
        /** \brief Like findJoint, throws Exception naming the robot and listing the joints. */
        int jointIndex(const std::string &name) const;
        /** \brief Indices of the elementary joints made from URDF joint \e urdfName (empty if none). */
        std::vector<int> jointsOfUrdfJoint(const std::string &urdfName) const;

        /** \brief True when links \e a and \e b must be checked against each other for self-collision: false for
            a == b, for adjacent links (connected by one joint, skipping links without geometry in between), for
            SRDF-disabled pairs, and when either has no geometry.
            Adjacency follows MoveIt's rule: two links with geometry are adjacent when the tree path between them
            passes only through links without geometry (virtual links, empty mounts, "world"). So a parent and child
            are adjacent, a link and its grandparent are adjacent when the link in between has no geometry, and two
            arms hanging from one geometry-less mount are adjacent at their first links. Throws Exception for an
            index out of range. */
        bool selfCollisionEnabled(int a, int b) const;
        /** \brief SRDF-disabled pairs (a < b) as read. */
        const std::set<std::pair<int, int>> &disabledPairs() const
        {
            return disabled_;
        }
        /** \brief Adds an SRDF-style disabled pair (used by the loader). */
        void disableCollision(int a, int b);

        /** \brief The SRDF <group>s read, in order. */
        const std::vector<SrdfGroup> &srdfGroups() const
        {
            return srdfGroups_;
        }
        /** \brief Indices of the elementary joints of SRDF group \e name, as MoveIt reads a group: a <joint> member
            (a URDF or virtual joint name) and the parent joint of a <link> member are in it with every elementary
            joint of the same URDF joint; a <chain> adds the joints from its base link down to its tip link; a
            <group> member adds that group's joints. Sorted, without duplicates; fixed joints included. Throws
            Exception "robot 'ur5' has no SRDF group 'X' (groups: ...)". */
        std::vector<int> srdfGroupJoints(const std::string &name) const;
        /** \brief Reads the disabled pairs and the groups of \e srdf (used by the loader); throws InputError naming the
            SRDF file, the element and its line for an unknown link or joint, a chain whose base is not an ancestor of
            its tip, or a duplicate group name. Subgroups are checked by checkSrdfSubgroups(). */
        void applySrdf(const SrdfInfo &srdf);
        /** \brief Throws InputError when a group names an unknown subgroup or groups include each other in a cycle. */
        void checkSrdfSubgroups() const;

        /** \brief All zeros, clamped into bounds. */
        Eigen::VectorXd defaultConfiguration() const;
        /** \brief True if link \e descendant is \e ancestor or lies below it in the tree. */
        bool isDescendant(int descendant, int ancestor) const;

    private:
        void checkLinks() const;
        void checkJoints() const;
        void checkVariables() const;
        void computeAdjacency();
        void addGroupJoints(const SrdfGroup &group, std::vector<bool> &in, std::vector<std::string> &visiting) const;

        std::string name_;
        std::vector<Link> links_;
        std::vector<Joint> joints_;
        std::vector<Variable> variables_;
        std::string sourceFile_;
        std::set<std::pair<int, int>> disabled_;
        std::set<std::pair<int, int>> adjacent_;
        std::vector<SrdfGroup> srdfGroups_;
    };
}  // namespace ompl_manip

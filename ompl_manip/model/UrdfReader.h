// SPDX-License-Identifier: BSD-3-Clause
// Internal to the model module: the URDF reading shared by RobotModel and BodyLoader.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_manip/model/Geometry.h"
#include "ompl_manip/model/ResourceResolver.h"
#include "ompl_manip/util/Pose.h"

namespace tinyxml2
{
    class XMLDocument;
}

namespace ompl_manip
{
    namespace detail
    {
        /** \brief A URDF <joint> as read and validated (values finite, axis non-zero, lower <= upper). */
        struct UrdfJointInfo
        {
            std::string name;
            /** \brief "revolute", "continuous", "prismatic", "fixed", "planar" or "floating". */
            std::string type;
            std::string parent, child;
            /** \brief Pose of the joint frame in the parent link frame. */
            Pose origin{Pose::Identity()};
            /** \brief Unit axis in the joint frame (the normal for planar joints). */
            Eigen::Vector3d axis{Eigen::Vector3d::UnitX()};
            bool hasLimits{false};
            double lower{0.0}, upper{0.0};
            bool hasMimic{false};
            std::string mimicJoint;
            double mimicMultiplier{1.0}, mimicOffset{0.0};
            /** \brief Line of the <joint> element in the source (0 if unknown). */
            int line{0};
        };

        /** \brief A URDF <link>: its collision geometry (meshes loaded) in the link frame. */
        struct UrdfLinkInfo
        {
            std::string name;
            std::vector<CollisionGeometry> collisions;
            int line{0};
        };

        /** \brief A parsed URDF; links and joints in document order. */
        struct UrdfInfo
        {
            std::string robotName;
            std::string rootLink;
            std::vector<UrdfLinkInfo> links;
            std::vector<UrdfJointInfo> joints;
        };

        /** \brief Reads a whole text file; throws InputError naming it when it cannot be read. */
        std::string readTextFile(const std::string &path, const std::string &what);

        /** \brief Parses XML \e text into \e doc; throws InputError(file, "", "malformed XML: ...", line) if not well
         * formed. */
        void parseXml(tinyxml2::XMLDocument &doc, const std::string &text, const std::string &file);

        /** \brief Parses and validates URDF text (tinyxml2 for well-formedness and values with line numbers, then
            urdfdom), resolving and loading collision meshes. \e sourceName names the text in messages; relative
            URIs are resolved from \e baseDir. Throws InputError. */
        UrdfInfo readUrdf(const std::string &xml, const std::string &sourceName, const std::string &baseDir,
                          const ResourceResolver &resolver);

        /** \brief Throws InputError naming \e sourceName unless the joints of \e info form a tree below its root link:
            no link has two parent joints, the root has none, and no links form a cycle apart from the root. */
        void checkTree(const UrdfInfo &info, const std::string &sourceName);
    }  // namespace detail
}  // namespace ompl_manip

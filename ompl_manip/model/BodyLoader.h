// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>

#include "ompl_manip/model/Geometry.h"
#include "ompl_manip/model/ResourceResolver.h"

namespace ompl_manip
{
    /** \brief Loads a rigid body (the movable object, or one static scene body) from a URDF whose joints are all
        fixed: every link's collision geometry is expressed in the frame of the root link (the body frame, metres);
        the body's name is the URDF robot name; labels read "link 'L' collision i". Meshes are resolved through
        \e resolver (the URDF's directory is always searched). Throws InputError naming the file and, for a
        non-fixed joint, the joint; also when the body has no collision geometry at all. */
    RigidBody loadRigidBodyUrdf(const std::string &urdfPath, const ResourceResolver &resolver = ResourceResolver());

    /** \brief Same from URDF text; \e sourceName is used in messages and \e baseDir to resolve relative URIs. */
    RigidBody loadRigidBodyUrdfString(const std::string &xml, const std::string &sourceName, const std::string &baseDir,
                                      const ResourceResolver &resolver = ResourceResolver());
}  // namespace ompl_manip

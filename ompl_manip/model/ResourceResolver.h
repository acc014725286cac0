// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <map>
#include <string>
#include <vector>

namespace ompl_manip
{
    /** \brief Resolves URIs found in URDF files (mesh filenames) to paths on disk.
        - "package://NAME/rest": NAME is looked up in the explicit package map first, then as a directory
          NAME (or a directory with a package.xml whose <name> is NAME) under each search path;
          if NAME is not found, "rest" is tried relative to each search path and to the referring file's directory.
        - "file:///abs/path": the path.
        - a relative path: relative to the directory of the referring file, then to each search path.
        Throws InputError naming the referring file and the URI, listing where it looked, when nothing exists. */
    class ResourceResolver
    {
    public:
        ResourceResolver() = default;
        explicit ResourceResolver(std::vector<std::string> searchPaths);

        /** \brief Adds a directory searched for packages and relative paths. */
        void addSearchPath(const std::string &dir);
        /** \brief Maps package NAME to directory DIR (package://NAME/x -> DIR/x). */
        void addPackage(const std::string &name, const std::string &dir);

        /** \brief Absolute path of \e uri as referenced from \e referringFile; throws InputError if none exists. */
        std::string resolve(const std::string &uri, const std::string &referringFile) const;

        const std::vector<std::string> &searchPaths() const
        {
            return searchPaths_;
        }

    private:
        std::vector<std::string> searchPaths_;
        std::map<std::string, std::string> packages_;
    };
}  // namespace ompl_manip

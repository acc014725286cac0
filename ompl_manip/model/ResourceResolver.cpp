// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/model/ResourceResolver.h"

#include <tinyxml2.h>

#include <filesystem>

#include "ompl_manip/util/Exception.h"

namespace fs = std::filesystem;

namespace
{
    bool fileExists(const fs::path &p)
    {
        std::error_code ec;
        return fs::exists(p, ec) && !fs::is_directory(p, ec);
    }

    std::string absolutePath(const fs::path &p)
    {
        std::error_code ec;
        fs::path a = fs::absolute(p, ec);
        return (ec ? p : a).lexically_normal().string();
    }

    /** \brief Name declared in DIR/package.xml, or "" when there is none. */
    std::string packageXmlName(const fs::path &dir)
    {
        const fs::path xml = dir / "package.xml";
        if (!fileExists(xml))
            return "";
        tinyxml2::XMLDocument doc;
        if (doc.LoadFile(xml.string().c_str()) != tinyxml2::XML_SUCCESS)
            return "";
        const tinyxml2::XMLElement *root = doc.RootElement();
        const tinyxml2::XMLElement *name = root != nullptr ? root->FirstChildElement("name") : nullptr;
        if (name == nullptr || name->GetText() == nullptr)
            return "";
        std::string s = name->GetText();
        const auto b = s.find_first_not_of(" \t\r\n");
        const auto e = s.find_last_not_of(" \t\r\n");
        return b == std::string::npos ? "" : s.substr(b, e - b + 1);
    }
}  // namespace

ompl_manip::ResourceResolver::ResourceResolver(std::vector<std::string> searchPaths)
    : searchPaths_(std::move(searchPaths))
{
}

void ompl_manip::ResourceResolver::addSearchPath(const std::string &dir)
{
    searchPaths_.push_back(dir);
}

void ompl_manip::ResourceResolver::addPackage(const std::string &name, const std::string &dir)
{
    packages_[name] = dir;
}

std::string ompl_manip::ResourceResolver::resolve(const std::string &uri, const std::string &referringFile) const
{
    const fs::path referringDir = fs::path(referringFile).parent_path();
    std::vector<fs::path> tried;
    auto attempt = [&](const fs::path &p)
    {
        tried.push_back(p);
        return fileExists(p);
    };

    const std::string pkgPrefix = "package://";
    const std::string filePrefix = "file://";
    if (uri.empty())
        throw InputError(referringFile, "", "empty resource URI");

    if (uri.compare(0, pkgPrefix.size(), pkgPrefix) == 0)
    {
        const std::string rest = uri.substr(pkgPrefix.size());
        const auto slash = rest.find('/');
        const std::string pkg = rest.substr(0, slash);
        const std::string rel = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
        if (pkg.empty() || rel.empty())
            throw InputError(referringFile, "", "malformed package URI '" + uri + "' (expected package://NAME/path)");
        // 1. explicit package map
        auto it = packages_.find(pkg);
        if (it != packages_.end() && attempt(fs::path(it->second) / rel))
            return absolutePath(tried.back());
        // 2. a directory NAME, or a directory whose package.xml declares NAME, under each search path
        for (const auto &sp : searchPaths_)
        {
            if (attempt(fs::path(sp) / pkg / rel))
                return absolutePath(tried.back());
            if (packageXmlName(sp) == pkg && attempt(fs::path(sp) / rel))
                return absolutePath(tried.back());
            std::error_code ec;
            for (fs::directory_iterator d(sp, ec), end; !ec && d != end; d.increment(ec))
            {
                if (d->is_directory(ec) && d->path().filename() != pkg && packageXmlName(d->path()) == pkg &&
                    attempt(d->path() / rel))
                    return absolutePath(tried.back());
            }
        }
        // 3. package unknown: the rest relative to each search path and to the referring file's directory
        for (const auto &sp : searchPaths_)
            if (attempt(fs::path(sp) / rel))
                return absolutePath(tried.back());
        if (attempt(referringDir / rel))
            return absolutePath(tried.back());
    }
    else if (uri.compare(0, filePrefix.size(), filePrefix) == 0)
    {
        if (attempt(fs::path(uri.substr(filePrefix.size()))))
            return absolutePath(tried.back());
    }
    else if (uri.find("://") != std::string::npos)
    {
        throw InputError(referringFile, "",
                         "unsupported URI scheme in '" + uri + "' (expected package://, file:// or a path)");
    }
    else
    {
        const fs::path p(uri);
        if (p.is_absolute())
        {
            if (attempt(p))
                return absolutePath(p);
        }
        else
        {
            if (attempt(referringDir / p))
                return absolutePath(tried.back());
            for (const auto &sp : searchPaths_)
                if (attempt(fs::path(sp) / p))
                    return absolutePath(tried.back());
        }
    }
    std::string where;
    for (const auto &t : tried)
        where += (where.empty() ? "" : ", ") + t.string();
    throw InputError(referringFile, "",
                     "cannot find resource '" + uri + "' (tried: " + (where.empty() ? "nothing" : where) + ")");
}

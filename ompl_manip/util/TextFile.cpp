// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/util/TextFile.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ompl_manip/util/Exception.h"

std::string ompl_manip::readTextFile(const std::string &file)
{
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        throw InputError(file, "", "cannot open the file for reading: it is a directory");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw InputError(file, "", std::string("cannot open the file for reading: ") + std::strerror(errno));
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

void ompl_manip::writeTextFile(const std::string &file, const std::string &text)
{
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out)
        throw Exception("cannot open '" + file + "' for writing: " + std::strerror(errno));
    out << text;
    out.close();
    if (!out)
        throw Exception("cannot write '" + file + "'");
}

void ompl_manip::checkWritable(const std::string &file, const std::string &source, const std::string &key)
{
    namespace fs = std::filesystem;
    const auto fail = [&](const std::string &reason)
    { throw InputError(source, key, "cannot write '" + file + "': " + reason); };
    if (file.empty())
        fail("no file name");
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (fs::exists(st))
    {
        if (fs::is_directory(st))
            fail("it is a directory");
        if (::access(file.c_str(), W_OK) != 0)
            fail(std::strerror(errno));
        return;
    }
    fs::path dir = fs::path(file).parent_path();
    if (dir.empty())
        dir = ".";
    if (!fs::is_directory(dir, ec))
        fail("directory '" + dir.string() + "' does not exist");
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        fail("directory '" + dir.string() + "': " + std::strerror(errno));
}

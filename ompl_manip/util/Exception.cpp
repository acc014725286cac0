// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/util/Exception.h"

namespace
{
    std::string formatInputError(const std::string &file, const std::string &key, const std::string &message, int line)
    {
        std::string s = file.empty() ? std::string("<input>") : file;
        if (line > 0)
            s += ":" + std::to_string(line);
        s += ": ";
        if (!key.empty())
            s += key + ": ";
        return s + message;
    }
}  // namespace

ompl_manip::InputError::InputError(std::string file, std::string key, const std::string &message, int line)
    : Exception(formatInputError(file, key, message, line))
    , file_(std::move(file))
    , key_(std::move(key))
    , line_(line)
    , message_(message)
{
}

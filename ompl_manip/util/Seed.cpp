// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/util/Seed.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_manip/util/Exception.h"

void ompl_manip::setSeed(unsigned long seed)
{
    if (seed > MAX_SEED)
        throw Exception("setSeed: seed " + std::to_string(seed) + " outside [0, " + std::to_string(MAX_SEED) + "]");
    // OMPL prints an error when a seed is set after some generator exists; the generators created from now on are
    // seeded from it all the same, which is what a run needs.
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed));
    ompl::msg::setLogLevel(level);
}

unsigned long ompl_manip::parseSeed(const std::string &text, const std::string &file, const std::string &key)
{
    const std::string range = "[1, " + std::to_string(MAX_SEED) + "]";
    const std::string shown = text.size() > 40 ? text.substr(0, 37) + "..." : text;
    const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    if (!digits)
        throw InputError(file, key, "expected an integer in " + range + ", got '" + shown + "'");
    // More than 10 digits is above MAX_SEED (10 digits) whatever they are; 10 digits fit in unsigned long long.
    if (text.size() > 10 || std::stoull(text) < 1 || std::stoull(text) > MAX_SEED)
        throw InputError(file, key, "expected an integer in " + range + ", got " + shown);
    return static_cast<unsigned long>(std::stoull(text));
}

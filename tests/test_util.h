// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the tests: where the resources and the shared robot models are.
#pragma once
#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ompl_manip_test
{
    /** \brief tests/resources/<rel>. */
    inline std::string resource(const std::string &rel)
    {
        return std::string(OMPL_MANIP_TEST_RESOURCES) + "/" + rel;
    }
    /** \brief The shared robot data directory (../shared/data), from the environment or the build configuration. */
    inline std::string sharedData()
    {
        const char *env = std::getenv("OMPL_MANIP_SHARED_DATA");
        return env != nullptr && *env != '\0' ? std::string(env) : std::string(OMPL_MANIP_SHARED_DATA);
    }
    inline bool haveSharedData()
    {
        return std::filesystem::is_directory(sharedData() + "/robots");
    }
    /** \brief The time limit a test gives solve() for \e seconds on a release build: \e seconds times
        $OMPL_MANIP_TEST_TIME_SCALE (default 1). A run ends at its first solution, by its work counts, the same for
        a seed however slow the build; only the caller's limit is wall clock. A sanitizer build runs the same work 10
        to 30 times slower, so the sanitizer stage (scripts/ci_sanitizers.sh) scales every limit instead of letting
        runs that would succeed end at it. A malformed or non-positive value is an error, never a silent 1. */
    inline double timeLimit(double seconds)
    {
        const char *env = std::getenv("OMPL_MANIP_TEST_TIME_SCALE");
        if (env == nullptr || *env == '\0')
            return seconds;
        char *end = nullptr;
        const double scale = std::strtod(env, &end);
        if (end == env || *end != '\0' || !(scale > 0.0) || scale > 1000.0)
            throw std::invalid_argument(
                std::string("OMPL_MANIP_TEST_TIME_SCALE: expected a number in (0, 1000], got '") + env + "'");
        return seconds * scale;
    }
    /** \brief Seeds OMPL's RNG for the next run in this process: every RNG a planner uses is made at its first
        solve() after construction or clear(), so seeding, then clear() (or a new planner), then solve() repeats a run.
        OMPL prints an error when it is re-seeded after RNGs exist; that line is silenced here. */
    inline void seedOmpl(std::uint_fast32_t seed)
    {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(level);
    }

    /** Records OMPL's messages (every level) while it exists. */
    class MessageLog : public ompl::msg::OutputHandler
    {
    public:
        MessageLog() : level_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
        }
        ~MessageLog() override
        {
            ompl::msg::restorePreviousOutputHandler();
            ompl::msg::setLogLevel(level_);
        }
        MessageLog(const MessageLog &) = delete;
        MessageLog &operator=(const MessageLog &) = delete;

        void log(const std::string &text, ompl::msg::LogLevel level, const char * /*filename*/, int /*line*/) override
        {
            lines.emplace_back(level, text);
        }
        /** Messages at \e level containing \e part. */
        std::size_t count(ompl::msg::LogLevel level, const std::string &part) const
        {
            return static_cast<std::size_t>(std::count_if(
                lines.begin(), lines.end(),
                [&](const auto &l) { return l.first == level && l.second.find(part) != std::string::npos; }));
        }
        std::string all() const
        {
            std::string out;
            for (const auto &l : lines)
                out += l.second + "\n";
            return out;
        }

        std::vector<std::pair<ompl::msg::LogLevel, std::string>> lines;

    private:
        ompl::msg::LogLevel level_;
    };
}  // namespace ompl_manip_test

/** \brief Skips the current test, with a message, when ../shared/data is absent. */
#define OMPL_MANIP_REQUIRE_SHARED_DATA()                                                       \
    do                                                                                         \
    {                                                                                          \
        if (!ompl_manip_test::haveSharedData())                                                \
            GTEST_SKIP() << "shared robot data not found at " << ompl_manip_test::sharedData() \
                         << " (set OMPL_MANIP_SHARED_DATA); skipping";                         \
    } while (0)

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <stdexcept>
#include <string>

namespace ompl_manip
{
    /** \brief Base class of every exception thrown by ompl_manip (setup mistakes and bad input).
        Planning outcomes are returned as statuses, never thrown. */
    class Exception : public std::runtime_error
    {
    public:
        explicit Exception(const std::string &what) : std::runtime_error(what)
        {
        }
    };

    /** \brief Bad input in a file (URDF, SRDF, mesh, problem YAML, path JSON).
        what() reads "FILE:LINE: KEY: MESSAGE" (line omitted when unknown, key omitted when not applicable),
        e.g. "cage.yaml:12: grasps[0].params[1].interval: expected lower <= upper, got [0.4, 0.1]". */
    class InputError : public Exception
    {
    public:
        /** \brief \e file: the file at fault; \e key: key path inside it ("" if none); \e line: 1-based line or 0. */
        InputError(std::string file, std::string key, const std::string &message, int line = 0);

        const std::string &file() const
        {
            return file_;
        }
        const std::string &key() const
        {
            return key_;
        }
        int line() const
        {
            return line_;
        }
        /** \brief The message without file, line and key. */
        const std::string &message() const
        {
            return message_;
        }

    private:
        std::string file_;
        std::string key_;
        int line_;
        std::string message_;
    };
}  // namespace ompl_manip

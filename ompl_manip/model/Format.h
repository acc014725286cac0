// SPDX-License-Identifier: BSD-3-Clause
// Text helpers for the messages of the model, kinematics, collision and problem modules.
#pragma once
#include <sstream>
#include <string>
#include <vector>

namespace ompl_manip
{
    /** \brief "a, b, c". */
    inline std::string joinNames(const std::vector<std::string> &names)
    {
        std::string s;
        for (const auto &n : names)
            s += (s.empty() ? "" : ", ") + n;
        return s;
    }

    /** \brief \e v with \e precision significant digits ("0.1", "1e+308"). */
    inline std::string formatNumber(double v, int precision = 10)
    {
        std::ostringstream s;
        s.precision(precision);
        s << v;
        return s.str();
    }
}  // namespace ompl_manip

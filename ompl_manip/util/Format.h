// SPDX-License-Identifier: BSD-3-Clause
// Text of numbers, vectors and name lists in messages and reports, written the same way everywhere.
#pragma once
#include <Eigen/Core>
#include <string>

namespace ompl_manip
{
    /** \brief \e v with at most \e precision significant digits in the shortest form (std::setprecision: "0.1",
        "1e+30", "nan", "inf"). */
    std::string formatNumber(double v, int precision = 6);

    /** \brief \e v with exactly \e decimals digits after the point (std::fixed: "0.300"). */
    std::string formatFixed(double v, int decimals = 3);

    /** \brief The values of \e v by formatNumber(v_i, precision), separated by ", " between \e open and \e close:
        "[0, 1.5, -2]". */
    std::string formatVector(const Eigen::Ref<const Eigen::VectorXd> &v, int precision = 6, const char *open = "[",
                             const char *close = "]");

    /** \brief The strings of \e names in their order, separated by ", " ("" for none). Any range of std::string
        (vector, set, ...). */
    template <typename Names>
    std::string joinNames(const Names &names)
    {
        std::string s;
        bool first = true;
        for (const std::string &n : names)
        {
            s += (first ? "" : ", ") + n;
            first = false;
        }
        return s;
    }
}  // namespace ompl_manip

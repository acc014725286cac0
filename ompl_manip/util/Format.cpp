// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/util/Format.h"

#include <iomanip>
#include <sstream>

std::string ompl_manip::formatNumber(double v, int precision)
{
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
}

std::string ompl_manip::formatFixed(double v, int decimals)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(decimals) << v;
    return s.str();
}

std::string ompl_manip::formatVector(const Eigen::Ref<const Eigen::VectorXd> &v, int precision, const char *open,
                                     const char *close)
{
    std::string s = open;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        s += (i > 0 ? ", " : "") + formatNumber(v[i], precision);
    return s + close;
}

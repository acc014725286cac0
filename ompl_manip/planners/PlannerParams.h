// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/GenericParam.h>

#include <cmath>
#include <string>

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    /** \brief ParamSet::declareParam with a range suggestion (Planner::declareParam takes member pointers only);
        shared by the planners of this module. */
    template <typename T, typename S, typename G>
    void declarePlannerParam(ompl::base::ParamSet &ps, const std::string &name, S setter, G getter,
                             const std::string &range = "")
    {
        ps.declareParam<T>(name, setter, getter);
        if (!range.empty())
            ps[name].setRangeSuggestion(range);
    }

    /** \brief A double parameter stored in \e value that must be finite and >= 0; other values throw Exception
        "<prefix><name> must be finite and >= 0, got <v>" and leave \e value unchanged. */
    inline void declareNonNegativeParam(ompl::base::ParamSet &ps, const std::string &name, double *value,
                                        const std::string &range, const std::string &prefix = "")
    {
        declarePlannerParam<double>(
            ps, name,
            [name, value, prefix](double v)
            {
                if (!(v >= 0.0) || !std::isfinite(v))
                    throw Exception(prefix + name + " must be finite and >= 0, got " + std::to_string(v));
                *value = v;
            },
            [value] { return *value; }, range);
    }
}  // namespace ompl_manip

// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_manip/planners/PlannerParams.h"

#include <ompl/util/String.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

namespace ompl_manip
{
    namespace
    {
        /** The first and last value of an OMPL range suggestion "first:last" or "first:step:last" (false if it is not
            one: empty, "0,1", names). */
        bool rangeBounds(const std::string &range, double &lo, double &hi)
        {
            std::vector<std::string> parts;
            std::size_t from = 0;
            for (std::size_t i = 0; i <= range.size(); ++i)
                if (i == range.size() || range[i] == ':')
                {
                    parts.push_back(range.substr(from, i - from));
                    from = i + 1;
                }
            if (parts.size() != 2 && parts.size() != 3)
                return false;
            std::string why;
            return ParamValue<double>::parse(parts.front(), lo, why) &&
                   ParamValue<double>::parse(parts.back(), hi, why);
        }

        /** An integer written as digits with an optional sign ('-' only if \e signedOk), within [lo, hi]. */
        bool parseInteger(const std::string &text, bool signedOk, long long lo, long long hi, long long &value,
                          std::string &why)
        {
            why = signedOk ? "an integer" : "a non-negative integer";
            std::size_t i = 0;
            if (i < text.size() && (text[i] == '+' || (signedOk && text[i] == '-')))
                ++i;
            if (i == text.size())
                return false;
            for (std::size_t j = i; j < text.size(); ++j)
                if (text[j] < '0' || text[j] > '9')
                    return false;
            errno = 0;
            char *end = nullptr;
            const long long v = std::strtoll(text.c_str(), &end, 10);
            if (errno == ERANGE || v < lo || v > hi)
            {
                why += " of this type (" + std::to_string(lo) + " to " + std::to_string(hi) + ")";
                return false;
            }
            value = v;
            return true;
        }

        std::string formatBound(double v, bool integer)
        {
            return integer && std::abs(v) < 1e18 ? std::to_string(static_cast<long long>(v)) : ompl::toString(v);
        }
    }  // namespace

    template <>
    bool ParamValue<int>::parse(const std::string &text, int &value, std::string &why)
    {
        long long v = 0;
        if (!parseInteger(text, true, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), v, why))
            return false;
        value = static_cast<int>(v);
        return true;
    }

    template <>
    bool ParamValue<unsigned int>::parse(const std::string &text, unsigned int &value, std::string &why)
    {
        long long v = 0;
        if (!parseInteger(text, false, 0, std::numeric_limits<unsigned int>::max(), v, why))
            return false;
        value = static_cast<unsigned int>(v);
        return true;
    }

    template <>
    bool ParamValue<double>::parse(const std::string &text, double &value, std::string &why)
    {
        why = "a finite real number";
        if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0)
            return false;
        errno = 0;
        char *end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
            return false;
        value = v;
        return true;
    }

    template <>
    bool ParamValue<bool>::parse(const std::string &text, bool &value, std::string &why)
    {
        why = "a boolean";
        if (text == "1" || text == "true")
            value = true;
        else if (text == "0" || text == "false")
            value = false;
        else
            return false;
        return true;
    }

    template <>
    bool ParamValue<std::string>::parse(const std::string &text, std::string &value, std::string &)
    {
        value = text;
        return true;
    }

    template <>
    std::string ParamValue<int>::format(const int &value)
    {
        return std::to_string(value);
    }
    template <>
    std::string ParamValue<unsigned int>::format(const unsigned int &value)
    {
        return std::to_string(value);
    }
    template <>
    std::string ParamValue<double>::format(const double &value)
    {
        return ompl::toString(value);
    }
    template <>
    std::string ParamValue<bool>::format(const bool &value)
    {
        return value ? "1" : "0";
    }
    template <>
    std::string ParamValue<std::string>::format(const std::string &value)
    {
        return value;
    }

    std::string describeParamRange(const std::string &range, const std::string &kind, bool integer)
    {
        double lo = 0.0, hi = 0.0;
        if (rangeBounds(range, lo, hi))
            return kind + " in [" + formatBound(lo, integer) + ", " + formatBound(hi, integer) + "]";
        if (range == "0,1")
            return "0 or 1";
        return kind;
    }

    std::string paramRangeError(const std::string &name, double value, const std::string &range, bool integer)
    {
        double lo = 0.0, hi = 0.0;
        if (!rangeBounds(range, lo, hi) || (value >= lo && value <= hi))
            return "";
        return name + ": " + formatBound(value, integer) + " is out of range: expected " +
               describeParamRange(range, integer ? "an integer" : "a real number", integer);
    }

    template <>
    std::string CheckedParam<int>::expected() const
    {
        return describeParamRange(rangeSuggestion_, "an integer", true);
    }
    template <>
    std::string CheckedParam<unsigned int>::expected() const
    {
        return describeParamRange(rangeSuggestion_, "a non-negative integer", true);
    }
    template <>
    std::string CheckedParam<double>::expected() const
    {
        return describeParamRange(rangeSuggestion_, "a real number");
    }
    template <>
    std::string CheckedParam<bool>::expected() const
    {
        return describeParamRange(rangeSuggestion_, "0 or 1");
    }

    template <>
    std::string CheckedParam<int>::rangeError(const int &v) const
    {
        return paramRangeError(name_, v, rangeSuggestion_, true);
    }
    template <>
    std::string CheckedParam<unsigned int>::rangeError(const unsigned int &v) const
    {
        return paramRangeError(name_, v, rangeSuggestion_, true);
    }
    template <>
    std::string CheckedParam<double>::rangeError(const double &v) const
    {
        return std::isfinite(v) ? paramRangeError(name_, v, rangeSuggestion_, false)
                                : name_ + ": " + std::to_string(v) + " is not " + expected();
    }
}  // namespace ompl_manip

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>

#include <functional>
#include <memory>
#include <string>

#include "ompl_manip/util/Exception.h"

namespace ompl_manip
{
    /** \brief The values a parameter of type \e T accepts, read from its OMPL range suggestion ("first:last" or
        "first:step:last"): a string that is the whole of a number of that type (an integer for int and unsigned
        int: no sign for unsigned int, no fraction, no exponent; a finite real number for double; 0, 1, true or
        false for bool) and, for int, unsigned int and double, within [first, last]. */
    template <typename T>
    struct ParamValue
    {
        /** \brief Parses \e text into \e value; false (with \e why saying what was expected) if it is not the whole
            of a value of type T. */
        static bool parse(const std::string &text, T &value, std::string &why);
        /** \brief The value as setParam() reads it back ("2.5", "300", "1"). */
        static std::string format(const T &value);
    };

    template <>
    bool ParamValue<int>::parse(const std::string &text, int &value, std::string &why);
    template <>
    std::string ParamValue<int>::format(const int &value);
    template <>
    bool ParamValue<unsigned int>::parse(const std::string &text, unsigned int &value, std::string &why);
    template <>
    std::string ParamValue<unsigned int>::format(const unsigned int &value);
    template <>
    bool ParamValue<double>::parse(const std::string &text, double &value, std::string &why);
    template <>
    std::string ParamValue<double>::format(const double &value);
    template <>
    bool ParamValue<bool>::parse(const std::string &text, bool &value, std::string &why);
    template <>
    std::string ParamValue<bool>::format(const bool &value);
    template <>
    bool ParamValue<std::string>::parse(const std::string &text, std::string &value, std::string &why);
    template <>
    std::string ParamValue<std::string>::format(const std::string &value);

    /** \brief Empty if \e value is inside \e range (an OMPL range suggestion "first:last" or "first:step:last";
        an empty or non-numeric range accepts every value), else "NAME: VALUE is out of range: expected RANGE", the
        range written as "an integer in [1, 64]" or "a real number in [0, 1]". */
    std::string paramRangeError(const std::string &name, double value, const std::string &range, bool integer);

    /** \brief What a parameter of \e range accepts, in words ("an integer in [1, 64]", "0 or 1"), for error
        messages; \e kind names the type ("a real number"); \e integer writes the bounds as integers. */
    std::string describeParamRange(const std::string &range, const std::string &kind, bool integer = false);

    /** \brief A planner parameter whose setParam() refuses what its type and range do not accept, by returning false
        (OMPL's convention: ompl::base::SpecificParam returns false for a value that does not parse) with an
        OMPL_ERROR naming the parameter, the value and the accepted range, and the parameter left unchanged; error()
        keeps that message for the caller (ManipulationSetup::applyParameters puts it in its InputError). The setter
        may refuse a value for another reason by throwing a std::exception: setParam() then also returns false, with
        the exception's message. set() is the typed path (the planners' typed setters): the same checks, but a
        refused value throws Exception with the same message. */
    class CheckedParamBase : public ompl::base::GenericParam
    {
    public:
        using GenericParam::GenericParam;
        /** \brief Why the last setValue() returned false (empty after a value was accepted). */
        const std::string &error() const
        {
            return error_;
        }

    protected:
        std::string error_;
    };

    /** \brief CheckedParamBase for a value of type T (int, unsigned int, double, bool or std::string). */
    template <typename T>
    class CheckedParam : public CheckedParamBase
    {
    public:
        using Setter = std::function<void(T)>;
        using Getter = std::function<T()>;

        CheckedParam(const std::string &name, Setter setter, Getter getter, const std::string &range)
            : CheckedParamBase(name), setter_(std::move(setter)), getter_(std::move(getter))
        {
            setRangeSuggestion(range);
        }

        bool setValue(const std::string &text) override
        {
            T v{};
            std::string why;
            if (!ParamValue<T>::parse(text, v, why))
                return refuse(name_ + ": '" + text + "' is not " + why + " (expected " + expected() + ")");
            try
            {
                set(v);
            }
            catch (const std::exception &e)
            {
                return refuse(e.what());
            }
            error_.clear();
            return true;
        }

        std::string getValue() const override
        {
            return ParamValue<T>::format(getter_());
        }

        /** \brief Sets \e v if its range accepts it, else throws Exception "NAME: VALUE is out of range: expected
            RANGE" (the setter's own Exception for a value it refuses otherwise). */
        void set(const T &v)
        {
            const std::string e = rangeError(v);
            if (!e.empty())
                throw Exception(e);
            setter_(v);
        }

        T get() const
        {
            return getter_();
        }

    private:
        bool refuse(const std::string &message)
        {
            error_ = message;
            OMPL_ERROR("%s", message.c_str());
            return false;
        }
        std::string expected() const;
        std::string rangeError(const T &v) const;

        Setter setter_;
        Getter getter_;
    };

    template <typename T>
    std::string CheckedParam<T>::expected() const
    {
        return describeParamRange(rangeSuggestion_, "a string");
    }
    template <>
    std::string CheckedParam<int>::expected() const;
    template <>
    std::string CheckedParam<unsigned int>::expected() const;
    template <>
    std::string CheckedParam<double>::expected() const;
    template <>
    std::string CheckedParam<bool>::expected() const;

    template <typename T>
    std::string CheckedParam<T>::rangeError(const T &) const
    {
        return "";
    }
    template <>
    std::string CheckedParam<int>::rangeError(const int &v) const;
    template <>
    std::string CheckedParam<unsigned int>::rangeError(const unsigned int &v) const;
    template <>
    std::string CheckedParam<double>::rangeError(const double &v) const;

    /** \brief Declares on \e ps the CheckedParam<T> \e name with \e setter, \e getter and \e range (an OMPL range
        suggestion, the values it accepts); shared by the planners of this module. */
    template <typename T, typename S, typename G>
    void declarePlannerParam(ompl::base::ParamSet &ps, const std::string &name, S setter, G getter,
                             const std::string &range = "")
    {
        ps.add(std::make_shared<CheckedParam<T>>(name, std::move(setter), std::move(getter), range));
    }

    /** \brief Declares the CheckedParam<T> \e name stored in \e value within \e range. */
    template <typename T>
    void declareValueParam(ompl::base::ParamSet &ps, const std::string &name, T *value, const std::string &range)
    {
        declarePlannerParam<T>(
            ps, name, [value](T v) { *value = v; }, [value] { return *value; }, range);
    }

    /** \brief Sets the CheckedParam<T> \e name of \e ps to \e v (the typed setters of the planners): throws Exception
        naming the parameter, the value and its range if the parameter refuses it. */
    template <typename T>
    void setCheckedParam(ompl::base::ParamSet &ps, const std::string &name, const T &v)
    {
        auto *p = dynamic_cast<CheckedParam<T> *>(ps.getParam(name).get());
        if (p == nullptr)
            throw Exception("no planner parameter '" + name + "' of this type");
        p->set(v);
    }
}  // namespace ompl_manip

// SPDX-License-Identifier: BSD-3-Clause
// The parts of the InputError a call throws, for tests of bad input.
#pragma once
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "ompl_manip/util/Exception.h"

namespace ompl_manip_test
{
    /** \brief {file, key, message} of the InputError \e f throws; fails the test (and returns three "") when it
        throws none. */
    inline std::vector<std::string> inputErrorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const ompl_manip::InputError &e)
        {
            return {e.file(), e.key(), e.message()};
        }
        ADD_FAILURE() << "no InputError";
        return {"", "", ""};
    }
}  // namespace ompl_manip_test

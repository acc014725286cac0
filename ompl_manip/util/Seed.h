// SPDX-License-Identifier: BSD-3-Clause
// The one place that seeds OMPL's random numbers for a run, and the range of seeds.
#pragma once
#include <string>

namespace ompl_manip
{
    /** \brief Largest seed: OMPL's generators (std::mt19937) keep 32 bits of a seed, so a larger value would give
        the run of another seed. */
    constexpr unsigned long MAX_SEED = 4294967295UL;

    /** \brief Seeds OMPL's random numbers (ompl::RNG::setSeed) with \e seed in [0, MAX_SEED]; 0 is taken as 1 (a
        problem's planner.seed may be 0, OMPL ignores a seed of 0). Every ompl::RNG created after this call draws
        the same numbers for the same seed; generators created before keep their own sequence, so call it before
        anything creates one (a ManipulationSetup does). OMPL's message about seeding after generators exist is
        silenced. Throws Exception for a seed above MAX_SEED. */
    void setSeed(unsigned long seed);

    /** \brief \e text as a seed: decimal digits only, in [1, MAX_SEED]. Throws InputError(\e file, \e key, "expected
        an integer in [1, 4294967295], got '...'") for anything else (a sign, 0, 2^32 and above, not a number). */
    unsigned long parseSeed(const std::string &text, const std::string &file, const std::string &key);
}  // namespace ompl_manip

// SPDX-License-Identifier: BSD-3-Clause
// The `check` subcommand of the ompl_manip command-line tool (apps/check.cpp, docs/cli.md).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace ompl_manip_cli
{
    /** \brief Adds the `check` subcommand to \e app; the returned function runs it (after parsing, when the
        subcommand was given) and returns its exit code. Errors are thrown as ompl_manip::Exception. */
    std::function<int()> addCheckCommand(CLI::App &app, const char *exitCodesHelp);
}  // namespace ompl_manip_cli

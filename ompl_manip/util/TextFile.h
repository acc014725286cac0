// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing whole text files, with errors that name the file.
#pragma once
#include <string>

namespace ompl_manip
{
    /** \brief The bytes of \e file. Throws InputError(file, "", "cannot open the file for reading: REASON"). */
    std::string readTextFile(const std::string &file);

    /** \brief Writes \e text to \e file (created or truncated). Throws Exception "cannot open 'FILE' for writing:
        REASON" or "cannot write 'FILE'" (e.g. the disk is full). */
    void writeTextFile(const std::string &file, const std::string &text);

    /** \brief Checks, without creating anything, that \e file could be written now: an existing file must be a
        writable regular file, otherwise its directory must exist and be writable. Throws InputError(\e source,
        \e key, "cannot write 'FILE': REASON") otherwise, so that a long computation does not end on an unwritable
        output. */
    void checkWritable(const std::string &file, const std::string &source, const std::string &key);
}  // namespace ompl_manip

// SPDX-License-Identifier: BSD-3-Clause
// util: the seeding place (setSeed, parseSeed), the number and name formatting of messages, whole-file I/O.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <vector>

#include "ompl_manip/util/Exception.h"
#include "ompl_manip/util/Format.h"
#include "ompl_manip/util/Seed.h"
#include "ompl_manip/util/TextFile.h"
#include "util/input_error.h"

using namespace ompl_manip;
using ompl_manip_test::inputErrorOf;
namespace fs = std::filesystem;

namespace
{
    std::vector<double> draws(unsigned long seed)
    {
        setSeed(seed);
        ompl::RNG a, b;  // created after the seed: both follow it
        return {a.uniform01(), a.uniform01(), b.uniform01()};
    }

    fs::path tempDir()
    {
        const fs::path d = fs::temp_directory_path() / ("ompl_manip_test_util_" + std::to_string(getpid()));
        fs::create_directories(d);
        return d;
    }
}  // namespace

TEST(Format, NumbersVectorsAndNames)
{
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(1e30), "1e+30");
    EXPECT_EQ(formatNumber(1.0 / 3.0, 3), "0.333");
    EXPECT_EQ(formatNumber(1.0 / 3.0, 10), "0.3333333333");
    EXPECT_EQ(formatFixed(0.3), "0.300");
    EXPECT_EQ(formatFixed(-2.0, 1), "-2.0");
    EXPECT_EQ(formatVector(Eigen::Vector3d(0.0, 1.5, -2.0)), "[0, 1.5, -2]");
    EXPECT_EQ(formatVector(Eigen::Vector2d(1.0 / 3.0, 2.0), 2, "(", ")"), "(0.33, 2)");
    EXPECT_EQ(formatVector(Eigen::VectorXd()), "[]");
    EXPECT_EQ(joinNames(std::vector<std::string>{"x", "y", "yaw"}), "x, y, yaw");
    EXPECT_EQ(joinNames(std::set<std::string>{"b", "a"}), "a, b");
    EXPECT_EQ(joinNames(std::vector<std::string>{}), "");
    EXPECT_EQ(joinNames(std::vector<std::string>{"", "b"}), ", b");
}

TEST(Seed, ParseSeedAcceptsExactlyOneToTwoToThe32MinusOne)
{
    EXPECT_EQ(parseSeed("1", "command line", "--seed"), 1ul);
    EXPECT_EQ(parseSeed("4294967295", "command line", "--seed"), MAX_SEED);
    EXPECT_EQ(parseSeed("0000000042", "command line", "--seed"), 42ul);
    const std::string expected = "expected an integer in [1, 4294967295], got ";
    for (const std::string bad : {"4294967296", "9223372036854775808", "18446744073709551616", "0"})
        EXPECT_EQ(inputErrorOf([&] { parseSeed(bad, "command line", "--seed"); }),
                  (std::vector<std::string>{"command line", "--seed", expected + bad}));
    for (const std::string bad : {"-1", "+5", " 5", "", "12abc", "1e3", "0x10"})
        EXPECT_EQ(inputErrorOf([&] { parseSeed(bad, "f.yaml", "planner.seed"); }),
                  (std::vector<std::string>{"f.yaml", "planner.seed", expected + "'" + bad + "'"}));
    // A 309-digit number (what -1 became through a double) is not echoed whole: the message stays one short line.
    const std::string huge(309, '9');
    EXPECT_EQ(inputErrorOf([&] { parseSeed(huge, "command line", "--seed"); })[2],
              expected + std::string(37, '9') + "...");
}

TEST(Seed, SetSeedFixesEveryGeneratorCreatedAfterIt)
{
    const std::vector<double> a = draws(7);
    EXPECT_EQ(draws(7), a);
    EXPECT_NE(draws(8), a);
    EXPECT_NE(a[0], a[2]);          // two generators of one seed draw different sequences
    EXPECT_EQ(draws(0), draws(1));  // 0 is taken as 1 (OMPL ignores a seed of 0)
    EXPECT_EQ(draws(MAX_SEED), draws(MAX_SEED));
    EXPECT_NE(draws(MAX_SEED), draws(1));
    EXPECT_THROW(setSeed(MAX_SEED + 1), Exception);
}

TEST(TextFile, ReadWriteAndWritableCheck)
{
    const fs::path d = tempDir();
    const std::string f = (d / "a.txt").string();
    writeTextFile(f, std::string("two\nlines\0with a NUL", 20));
    EXPECT_EQ(readTextFile(f), std::string("two\nlines\0with a NUL", 20));
    const std::string missing = (d / "missing.txt").string();
    EXPECT_EQ(inputErrorOf([&] { readTextFile(missing); }),
              (std::vector<std::string>{missing, "", "cannot open the file for reading: No such file or directory"}));
    EXPECT_EQ(inputErrorOf([&] { readTextFile(d.string()); }),
              (std::vector<std::string>{d.string(), "", "cannot open the file for reading: it is a directory"}));
    EXPECT_THROW(writeTextFile((d / "no_dir" / "x.txt").string(), "x"), Exception);

    EXPECT_NO_THROW(checkWritable(f, "command line", "--out"));                          // exists
    EXPECT_NO_THROW(checkWritable((d / "new.json").string(), "command line", "--out"));  // may be created
    EXPECT_FALSE(fs::exists(d / "new.json"));                                            // and is not
    EXPECT_NO_THROW(checkWritable("relative_name.json", "command line", "--out"));       // in the current dir
    const std::string inMissing = (d / "no_dir" / "x.json").string();
    EXPECT_EQ(inputErrorOf([&] { checkWritable(inMissing, "command line", "--out"); }),
              (std::vector<std::string>{
                  "command line", "--out",
                  "cannot write '" + inMissing + "': directory '" + (d / "no_dir").string() + "' does not exist"}));
    EXPECT_EQ(
        inputErrorOf([&] { checkWritable(d.string(), "command line", "--html"); }),
        (std::vector<std::string>{"command line", "--html", "cannot write '" + d.string() + "': it is a directory"}));
    EXPECT_EQ(inputErrorOf([&] { checkWritable(f + "/x.json", "command line", "--graph"); })[2],
              "cannot write '" + f + "/x.json': directory '" + f + "' does not exist");
    fs::remove_all(d);
}

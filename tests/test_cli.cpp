#include "cli/cli.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "throwkit/core/error.hpp"

using throwkit::Error;
using throwkit::Exit;
using throwkit::Range;
using throwkit::human_bytes;
using throwkit::format_count;
using throwkit::format_printf;
namespace cli = throwkit::cli;

static Exit code_of(void (*f)()) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  return Exit::ok;
}

TEST(Cli, ParsesFiniteDoublesStrictly) {
  EXPECT_DOUBLE_EQ(cli::parse_double("--x", "1.5"), 1.5);
  EXPECT_DOUBLE_EQ(cli::parse_double("--x", "-2e-3"), -2e-3);
  EXPECT_EQ(code_of([] { cli::parse_double("--x", "nan"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_double("--x", "inf"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_double("--x", "1.5m"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_double("--x", ""); }), Exit::usage);
}

TEST(Cli, AnglesAcceptDegSuffix) {
  EXPECT_NEAR(cli::parse_angle("--a", "90deg"), M_PI / 2, 1e-15);
  EXPECT_DOUBLE_EQ(cli::parse_angle("--a", "0.5"), 0.5);
}

TEST(Cli, RadiansBeyondATurnAreRefusedWithADegHint) {
  EXPECT_EQ(code_of([] { cli::parse_angle("--a", "90"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_range("--phi", "-90:15:90", true); }), Exit::usage);
  EXPECT_NEAR(cli::parse_angle("--a", "360deg"), 2 * M_PI, 1e-15);
  EXPECT_DOUBLE_EQ(cli::parse_angle("--a", "-6.28"), -6.28);
  try {
    cli::parse_angle("--a", "90");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("add 'deg'"), std::string::npos) << e.what();
  }
}

TEST(Cli, HugeCountsSaturateAndHugeSizesPrintInFull) {
  Range r{0.2, 1e-300, 1};
  EXPECT_GT(r.points(), 1e299);
  EXPECT_EQ(r.count(), 4000000000000000000L);
  const std::string b = human_bytes(1e300);
  EXPECT_EQ(b.substr(b.size() - 4), " GiB") << b;
  EXPECT_EQ(format_count(1e300), "1e+300");
  EXPECT_EQ(format_count(36), "36");
  EXPECT_EQ(format_printf("%0300d|", 1).size(), 301u);
}

TEST(Cli, InclusiveRanges) {
  auto r = cli::parse_range("--land-vr", "0.2:0.05:1.95");
  EXPECT_EQ(r.count(), 36);
  auto v = r.values();
  EXPECT_DOUBLE_EQ(v.front(), 0.2);
  EXPECT_NEAR(v.back(), 1.95, 1e-12);
  auto z = cli::parse_range("--land-vz", "-5:0.05:-2.05");
  EXPECT_EQ(z.count(), 60);
  auto phi = cli::parse_range("--phi", "-90:15:90deg", true);
  EXPECT_EQ(phi.count(), 13);
  EXPECT_NEAR(phi.values().back(), M_PI / 2, 1e-12);
  auto one = cli::parse_range("--z", "0.3");
  EXPECT_EQ(one.count(), 1);
}

TEST(Cli, RejectsNonsenseRanges) {
  EXPECT_EQ(code_of([] { cli::parse_range("--r", "0:0:1"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_range("--r", "0:-1:1"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_range("--r", "1:0.1:0"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_range("--r", "0:nan:1"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_range("--r", "0:1"); }), Exit::usage);
}

TEST(Cli, ListsAndIntegers) {
  auto v = cli::parse_list("--q", "0,1.5,-2", 3);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[2], -2);
  EXPECT_EQ(code_of([] { cli::parse_list("--q", "0,1", 3); }), Exit::usage);
  EXPECT_EQ(cli::parse_int("--n", "7", 1, 10), 7);
  EXPECT_EQ(code_of([] { cli::parse_int("--n", "11", 1, 10); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_int("--n", "3x", 1, 10); }), Exit::usage);
}

TEST(Cli, DegOnEveryPartIsNotAppliedTwice) {
  auto r = cli::parse_range("--phi", "-90deg:15deg:90deg", true);
  EXPECT_NEAR(r.start, -M_PI / 2, 1e-15);
  EXPECT_NEAR(r.step, M_PI / 12, 1e-15);
  EXPECT_NEAR(r.stop, M_PI / 2, 1e-15);
  auto mixed = cli::parse_range("--phi", "-90:15deg:90deg", true);  // trailing deg covers -90 too
  EXPECT_NEAR(mixed.start, -M_PI / 2, 1e-15);
  auto rad = cli::parse_range("--phi", "0:0.1:1", true);
  EXPECT_DOUBLE_EQ(rad.stop, 1.0);
}

TEST(Cli, Intervals) {
  auto [lo, hi] = cli::parse_interval("--pitch-range", "0:60deg", true);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_NEAR(hi, M_PI / 3, 1e-15);
  auto [a, b] = cli::parse_interval("--dz-range", "-1:2.5");
  EXPECT_DOUBLE_EQ(a, -1.0);
  EXPECT_DOUBLE_EQ(b, 2.5);
  EXPECT_EQ(code_of([] { cli::parse_interval("--dz-range", "2:1"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_interval("--dz-range", "1"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_interval("--dz-range", "1:2:3"); }), Exit::usage);
}

TEST(Cli, Sizes) {
  EXPECT_EQ(cli::parse_size("--max-memory", "4G"), 4ull << 30);
  EXPECT_EQ(cli::parse_size("--max-memory", "512k"), 512ull << 10);
  EXPECT_EQ(cli::parse_size("--max-memory", "1000"), 1000ull);
  EXPECT_EQ(code_of([] { cli::parse_size("--max-memory", "0"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_size("--max-memory", "-1G"); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_size("--max-memory", "4X"); }), Exit::usage);
  EXPECT_EQ(cli::human_bytes(1536.0 * 1024 * 1024), "1.5 GiB");
  EXPECT_EQ(cli::human_bytes(100), "100 B");
  EXPECT_EQ(cli::format_double(0.1), "0.1");  // the shortest text that reads back exactly
}

TEST(Cli, ChoiceTables) {
  enum class Fruit { apple, pear };
  const cli::Choices<Fruit> fruits({{"apple", Fruit::apple}, {"pear", Fruit::pear}});
  EXPECT_EQ(fruits.parse("--fruit", "pear"), Fruit::pear);
  EXPECT_STREQ(fruits.name(Fruit::apple), "apple");
  EXPECT_EQ(fruits.names(), "apple|pear");
  try {
    fruits.parse("--fruit", "plum");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::usage);
    EXPECT_STREQ(e.what(), "--fruit: 'plum' is not one of apple, pear");
  }
}

TEST(Cli, JointListsAndListsWithAngles) {
  EXPECT_EQ(cli::parse_joint_list("--grid", "2,4,6", 7), (std::vector<int>{2, 4, 6}));
  EXPECT_EQ(code_of([] { cli::parse_joint_list("--grid", "0", 7); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_joint_list("--grid", "1.5", 7); }), Exit::usage);
  const auto v = cli::parse_list_with_angles("--state", "1,2,90deg", 3, 2);
  EXPECT_DOUBLE_EQ(v[1], 2.0);
  EXPECT_NEAR(v[2], M_PI / 2, 1e-15);
  EXPECT_EQ(code_of([] { cli::parse_list_with_angles("--state", "1deg,2", 2, 1); }), Exit::usage);
  EXPECT_EQ(code_of([] { cli::parse_list_with_angles("--state", "1,2", 3, 1); }), Exit::usage);
}

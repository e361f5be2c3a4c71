// The pieces several areas share, each written once: the strict number parser, the thread
// pool, number formatting, ballistic flight time, radial distance, the row writer, the output
// pair, ValueError, the bracketed maximum search, UTF-8 and JSON string escapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "throwkit/core/bracket_max.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/parse_number.hpp"
#include "throwkit/core/thread_pool.hpp"
#include "throwkit/core/utf8.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/flight/flight_time.hpp"
#include "throwkit/io/json_text.hpp"
#include "throwkit/io/output_set.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/robot/radial_distance.hpp"

using namespace throwkit;

TEST(ParseNumber, StrictWholeTextFinite) {
  double v = 0;
  EXPECT_TRUE(parse_finite("1.5", v));
  EXPECT_EQ(v, 1.5);
  for (const char* bad : {"", "1.5m", "nan", "inf", "-inf", "1e400", "abc"}) EXPECT_FALSE(parse_finite(bad, v)) << bad;
  EXPECT_EQ(v, 1.5);  // untouched on failure
  long long i = 0;
  EXPECT_TRUE(parse_integer("-42", i));
  EXPECT_EQ(i, -42);
  for (const char* bad : {"", "1.5", "3x", "99999999999999999999"}) EXPECT_FALSE(parse_integer(bad, i)) << bad;
}

TEST(Utf8, WellFormedOnly) {
  EXPECT_EQ(utf8_length("a", 0), 1u);
  EXPECT_EQ(utf8_length("\xc3\xa9", 0), 2u);          // é
  EXPECT_EQ(utf8_length("\xe2\x82\xac", 0), 3u);      // €
  EXPECT_EQ(utf8_length("\xf0\x9f\x98\x80", 0), 4u);  // U+1F600
  EXPECT_EQ(utf8_length("\xf4\x8f\xbf\xbf", 0), 4u);  // U+10FFFF
  for (const char* bad : {"\x80", "\xff", "\xc3", "\xc3(", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80",
                          "\xf0\x8f\xbf\xbf", "\xf4\x90\x80\x80", "\xe2\x82"})
    EXPECT_EQ(utf8_length(bad, 0), 0u) << bad;
}

TEST(JsonString, EscapesControlsAndReplacesStrayBytes) {
  EXPECT_EQ(json_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_string("\x01\x1b\x7f"), "\"\\u0001\\u001b\\u007f\"");
  EXPECT_EQ(json_string("\xff\xc3(\xe2\x82\xac"), "\"\\ufffd\\ufffd(\xe2\x82\xac\"");
}

TEST(ThreadPool, EveryIndexOnceAndErrorsPropagate) {
  for (int threads : {1, 2, 5}) {
    std::vector<int> hits(1000, 0);
    parallel_for(1000, threads, [&](int64_t i, int worker) {
      EXPECT_LT(worker, threads);
      ++hits[static_cast<size_t>(i)];
    });
    for (int h : hits) EXPECT_EQ(h, 1);
  }
  EXPECT_THROW(parallel_for(100, 2, [](int64_t i, int) { if (i == 7) throw ValueError("x", "boom"); }), ValueError);
  EXPECT_GE(thread_count(0), 1);
  EXPECT_EQ(thread_count(3), 3);
}

TEST(FlightTime, DescendingRootWithoutCancellation) {
  const double g = 9.81;
  for (double vz : {-3.0, -0.5, 0.0, 0.5, 3.0})
    for (double dh : {0.0, 0.3, 2.0}) {
      const double t = flight::fall_time(vz, dh, g);
      EXPECT_NEAR(dh + vz * t - 0.5 * g * t * t, 0.0, 1e-12) << vz << " " << dh;
      EXPECT_GE(t, 0.0);
    }
  EXPECT_TRUE(std::isnan(flight::fall_time(1.0, -1.0, g)));  // apex below the landing height
  // A fast downward throw from a tiny height: the stable form keeps full relative precision.
  const double vz = -1e4, dh = 1e-6, t = flight::fall_time(vz, dh, g);
  EXPECT_NEAR(t, dh / -vz, 1e-12 * dh / -vz);
}

TEST(RadialDistance, FromAVerticalAxis) {
  EXPECT_DOUBLE_EQ(radial_distance(Eigen::Vector3d(3, 4, 9)), 5.0);
  EXPECT_DOUBLE_EQ(radial_distance(Eigen::Vector3d(4, 5, 0), Eigen::Vector3d(1, 1, 7)), 5.0);
}

// The shortest text that reads back as the same double: never longer than %.17g, and exact.
TEST(FormatDouble, ShortestExactRoundTrip) {
  EXPECT_EQ(format_double(0.2), "0.2");
  EXPECT_EQ(format_double(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_double(1), "1");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(1e300), "1e+300");
  EXPECT_EQ(format_double(5e-324), "5e-324");
  EXPECT_EQ(format_double(HUGE_VAL), "inf");
  EXPECT_EQ(format_double(-HUGE_VAL), "-inf");
  uint64_t x = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < 200000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    double v;
    std::memcpy(&v, &x, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string s = format_double(v);
    const double back = std::strtod(s.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << s;
    char longest[64];
    std::snprintf(longest, sizeof longest, "%.17g", v);
    ASSERT_LE(s.size(), std::string(longest).size()) << s << " vs " << longest;
  }
}

TEST(RowWriter, CsvAndJsonLines) {
  std::string text;
  ByteSink sink = [&](const uint8_t* p, size_t n) { text.append(reinterpret_cast<const char*>(p), n); };
  {
    TextOut out(sink);
    RowWriter rows(out, {"a", "b", "c", "d"});
    rows.row({0.1, Cell::of_integer(7), Cell::of_text("x"), Cell()});
    rows.numbers({1, 2, 3, 4});
    out.flush();
  }
  EXPECT_EQ(text, "a,b,c,d\n0.1,7,x,\n1,2,3,4\n");
  text.clear();
  {
    TextOut out(sink);
    RowWriter rows(out, {"a", "b", "c", "d"}, RowFormat::jsonl);
    rows.row({0.1, Cell::of_integer(7), Cell::of_text("say \"hi\""), Cell()});
    out.flush();
  }
  EXPECT_EQ(text, "{\"a\":0.1,\"b\":7,\"c\":\"say \\\"hi\\\"\",\"d\":null}\n");
  TextOut out(sink);
  RowWriter rows(out, {"a"});
  EXPECT_THROW(rows.numbers({1, 2}), Error);
}

TEST(OutputSet, CommitsEveryOutputOrNone) {
  const std::string dir = ::testing::TempDir() + "/output_set";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string a = dir + "/a.txt", b = dir + "/b.txt";
  auto put = [](const std::string& path, const char* text) {
    write_file_atomic(path, [&](const ByteSink& s) { s(reinterpret_cast<const uint8_t*>(text), std::strlen(text)); });
  };
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  auto entries = [&] {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  put(a, "old a");
  // the second output fails: the first complete one is not renamed, its temp is gone, the old file stays
  try {
    OutputSet set;
    put(a, "new a");
    EXPECT_EQ(slurp(a), "old a");  // complete, but held until commit()
    write_file_atomic(b, [](const ByteSink&) { throw internal_error("disk full"); });
    set.commit();
    ADD_FAILURE() << "no error";
  } catch (const Error&) {
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(slurp(a), "old a");
  {
    OutputSet set;
    put(a, "new a");
    {
      OutputSet inner;  // joins the outer set: its commit() renames nothing
      put(b, "new b");
      inner.commit();
      EXPECT_FALSE(std::ifstream(b).good());
    }
    EXPECT_EQ(OutputSet::current(), &set);
    set.commit();
  }
  EXPECT_EQ(OutputSet::current(), nullptr);
  EXPECT_EQ(slurp(a), "new a");
  EXPECT_EQ(slurp(b), "new b");
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.txt", "b.txt"}));
  // without a set every write commits at once
  put(b, "b again");
  EXPECT_EQ(slurp(b), "b again");
  std::filesystem::remove_all(dir);
}

TEST(ValueError, CarriesItsFieldAndExit2) {
  try {
    throw ValueError("dt", "time step dt must be > 0 [s], got 0");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::usage);
    EXPECT_EQ(dynamic_cast<const ValueError&>(e).field(), "dt");
  }
}

TEST(BracketMax, SmoothKinkFlatAndStop) {
  int calls = 0;
  // smooth: a few parabolic steps land on the vertex
  const auto smooth = [&](double x) { ++calls; return -(x - 0.3) * (x - 0.3) * (1 + x); };
  Bracket b{-1, 0, 1, smooth(-1), smooth(0), smooth(1)};
  calls = 0;
  narrow_to_max(b, smooth, 1e-9, 60, [](double) { return false; });
  const double vertex = 0.3;  // -(x - 0.3)^2 (1 + x) <= 0 on (-1, 1]
  EXPECT_NEAR(b.xb, vertex, 1e-6);
  EXPECT_LT(calls, 25);
  // a kink: the parabola keeps landing on one side, golden-section steps close in on it
  const auto kink = [&](double x) { ++calls; return -std::abs(x - 0.123) - (x > 0.123 ? 3 * (x - 0.123) : 0); };
  b = {-1, 0, 1, kink(-1), kink(0), kink(1)};
  calls = 0;
  narrow_to_max(b, kink, 1e-6, 100, [](double) { return false; });
  EXPECT_NEAR(b.xb, 0.123, 1e-6);
  EXPECT_LT(calls, 60);
  // flat: nothing to narrow
  calls = 0;
  const auto flat = [&](double) { ++calls; return 2.0; };
  b = {0, 1, 2, 2, 2, 2};
  narrow_to_max(b, flat, 1e-9, 60, [](double) { return false; });
  EXPECT_EQ(calls, 0);
  // the stop predicate ends the search at the first value that meets it
  b = {-1, 0, 1, smooth(-1), smooth(0), smooth(1)};
  narrow_to_max(b, smooth, 1e-12, 60, [](double fb) { return fb > -0.05; });
  EXPECT_GT(b.fb, -0.05);
  EXPECT_GT(std::abs(b.xb - vertex), 1e-9);  // stopped before converging
}

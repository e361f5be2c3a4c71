// An array as rows (tk-dump --long/--wide): key columns from the file's axis arrays in C order,
// a counter axis only when the array has an axis left for it, wide = the array as it is, and a
// key axis whose length does not match the array refused as a file error (exit 3).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "throwkit/core/error.hpp"
#include "throwkit/io/array_rows.hpp"
#include "throwkit/io/tkb.hpp"

using namespace throwkit;
using tkb::ArrayLayout;

namespace {

const std::vector<tkb::AxisSpec> kAxes = {{"d"}, {"z"}, {"phi"}, {"gamma"}, {"k", true}};

// A file with axes z (2 values), phi (3), no d, and the arrays v [2, 3] (keys only),
// v2 [2, 3, 2] (keys + a counter), c [2, 3, 2] with columns a,b.
tkb::File sample(std::vector<double> z = {0.5, 0.75}) {
  tkb::Writer w("HEDGEHOG");
  const std::vector<double> phi = {-1, 0, 1};
  w.add_array<double>("z", z.data(), {static_cast<int64_t>(z.size())});
  w.add_array<double>("phi", phi.data(), {3});
  std::vector<double> v(6), v2(12);
  for (size_t i = 0; i < v.size(); ++i) v[i] = 10.0 + static_cast<double>(i);
  for (size_t i = 0; i < v2.size(); ++i) v2[i] = 100.0 + static_cast<double>(i);
  w.add_array<double>("v", v.data(), {2, 3});
  w.add_array<double>("v2", v2.data(), {2, 3, 2});
  w.add_array<double>("c", v2.data(), {2, 3, 2}, {"a", "b"});
  return tkb::File::from_bytes(w.bytes(), "sample.tkb");
}

std::string text(const tkb::File& f, const tkb::ArrayRows& r, RowFormat format = RowFormat::csv) {
  std::string s;
  ByteSink sink = [&](const uint8_t* p, size_t n) { s.append(reinterpret_cast<const char*>(p), n); };
  TextOut out(sink);
  RowWriter w(out, r.columns(), format);
  tkb::write_rows(f, r, w);
  out.flush();
  return s;
}

}  // namespace

TEST(ArrayRows, LongKeysFromTheAxisArrays) {
  const tkb::File f = sample();
  const tkb::ArrayRows r = tkb::array_rows(f, *f.find("v"), ArrayLayout::long_rows, kAxes);
  EXPECT_EQ(r.columns(), (std::vector<std::string>{"z", "phi", "v"}));
  EXPECT_EQ(text(f, r), "z,phi,v\n0.5,-1,10\n0.5,0,11\n0.5,1,12\n0.75,-1,13\n0.75,0,14\n0.75,1,15\n");
  EXPECT_EQ(text(f, tkb::array_rows(f, *f.find("v"), ArrayLayout::wide, kAxes)), "c0,c1,c2\n10,11,12\n13,14,15\n");
  // Not gridded (no axes declared): long is wide.
  EXPECT_EQ(text(f, tkb::array_rows(f, *f.find("v"), ArrayLayout::long_rows, {})), "c0,c1,c2\n10,11,12\n13,14,15\n");
}

TEST(ArrayRows, CounterAxisOnlyWhenAnAxisIsLeft) {
  const tkb::File f = sample();
  const tkb::ArrayRows r = tkb::array_rows(f, *f.find("v2"), ArrayLayout::long_rows, kAxes);
  EXPECT_EQ(r.columns(), (std::vector<std::string>{"z", "phi", "k", "v2"}));
  EXPECT_EQ(r.rows, 12);
  const std::string jsonl = text(f, r, RowFormat::jsonl);
  EXPECT_EQ(jsonl.substr(0, jsonl.find('\n')), "{\"z\":0.5,\"phi\":-1,\"k\":0,\"v2\":100}");
  // With column names the last axis is the values: no counter.
  const tkb::ArrayRows c = tkb::array_rows(f, *f.find("c"), ArrayLayout::long_rows, kAxes);
  EXPECT_EQ(c.columns(), (std::vector<std::string>{"z", "phi", "a", "b"}));
  EXPECT_EQ(text(f, c).substr(0, 24), "z,phi,a,b\n0.5,-1,100,101");
  // Structured records: keys f64 (counters i64), then the values.
  const tkb::Records rec = tkb::pack_records(f, r);
  ASSERT_EQ(rec.fields.size(), 4u);
  EXPECT_EQ(rec.fields[2].dtype, tkb::DType::i64);
  EXPECT_EQ(rec.bytes.size(), 12u * 32u);
}

TEST(ArrayRows, MismatchedKeyAxisIsAFileError) {
  const tkb::File f = sample({0.5, 0.75, 1.0});  // z has 3 values, v's first axis 2
  try {
    tkb::array_rows(f, *f.find("v"), ArrayLayout::long_rows, kAxes);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::bad_input);
    EXPECT_NE(std::string(e.what()).find("key axis 'z' has 3 values, array 'v' has 2 for it"), std::string::npos) << e.what();
  }
}

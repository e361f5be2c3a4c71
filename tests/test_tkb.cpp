// .tkb reader/writer: round trips, corruption and truncation detection, distinct messages.
// Byte offsets used here are derived from docs/FORMAT.md, not from the implementation.
#include "throwkit/io/tkb.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "throwkit/io/crc32c.hpp"
#include "throwkit/core/error.hpp"

namespace tkb = throwkit::tkb;
using throwkit::Error;
using throwkit::Exit;
using Bytes = std::vector<uint8_t>;

namespace {

uint64_t le(const Bytes& b, size_t at, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= uint64_t(b.at(at + i)) << (8 * i);
  return v;
}
void put_le(Bytes& b, size_t at, uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b.at(at + i) = static_cast<uint8_t>(v >> (8 * i));
}

// Recomputes the trailer checksum (FORMAT.md: trailer = u64 body length, u32 crc32c, u32 0,
// 8-byte end marker), so a deliberate edit reaches the checks behind the checksum.
void reseal(Bytes& b) {
  size_t body = b.size() - 24;
  put_le(b, body + 8, throwkit::crc32c(b.data(), body), 4);
}

// Offset of directory entry 0: preamble (32) + kind (u16 + text) + metadata (u32 + text).
size_t first_entry(const Bytes& b) {
  size_t kind_len = le(b, 32, 2);
  size_t meta_at = 34 + kind_len;
  return meta_at + 4 + le(b, meta_at, 4);
}

// Runs f, expects a throwkit::Error with `code`, returns its message.
template <class F>
std::string error_of(F f, Exit code = Exit::bad_input) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

tkb::File parse(const Bytes& b, const std::string& kind = "") {
  return tkb::File::from_bytes(b, "sample.tkb", kind);
}

Bytes small_file() {
  tkb::Writer w(tkb::kKindBrt);
  w.set_meta("tool", "test");
  w.set_meta("g", 9.81);
  const double t[6] = {1, 2, 3, 4, 5, 6};
  w.add_array("t", t, {2, 3}, {"x", "y", "z"});
  const int32_t v[3] = {-1, 0, 1};
  w.add_array("v", v, {3});
  return w.bytes();
}

template <class T>
std::vector<T> random_values(std::mt19937_64& rng, size_t n) {
  std::vector<T> v(n);
  for (auto& x : v) {
    if constexpr (std::is_floating_point_v<T>)
      x = static_cast<T>(std::uniform_real_distribution<double>(-1e6, 1e6)(rng));
    else
      x = static_cast<T>(rng());
  }
  return v;
}

template <class T>
void round_trip_dtype(std::mt19937_64& rng) {
  const std::vector<std::vector<int64_t>> shapes = {{}, {0}, {1}, {7}, {0, 3}, {3, 0}, {4, 5}, {2, 3, 4}, {1, 1, 1, 1}};
  tkb::Writer w("TEST");
  std::vector<std::vector<T>> data;
  for (size_t s = 0; s < shapes.size(); ++s) {
    int64_t n = 1;
    for (int64_t d : shapes[s]) n *= d;
    data.push_back(random_values<T>(rng, static_cast<size_t>(n)));
    w.add_array("a" + std::to_string(s), data.back().data(), shapes[s]);
  }
  tkb::File f = parse(w.bytes());
  ASSERT_EQ(f.arrays().size(), shapes.size());
  for (size_t s = 0; s < shapes.size(); ++s) {
    const tkb::ArrayInfo& a = f.require("a" + std::to_string(s), tkb::dtype_of<T>(), static_cast<int>(shapes[s].size()));
    EXPECT_EQ(a.shape, shapes[s]);
    EXPECT_EQ(a.nbytes, data[s].size() * sizeof(T));
    EXPECT_EQ(a.offset % 64, 0u);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(f.payload(a)) % 64, 0u);
    if (!data[s].empty()) {
      EXPECT_EQ(std::memcmp(f.payload(a), data[s].data(), a.nbytes), 0) << a.name;
    }
    auto view = f.vector<T>(a.name);
    ASSERT_EQ(static_cast<size_t>(view.size()), data[s].size());
    for (size_t i = 0; i < data[s].size(); ++i) EXPECT_EQ(view[static_cast<Eigen::Index>(i)], data[s][i]);
  }
}

}  // namespace

TEST(Tkb, RoundTripsEveryDtypeAndShape) {
  std::mt19937_64 rng(42);
  round_trip_dtype<double>(rng);
  round_trip_dtype<float>(rng);
  round_trip_dtype<int32_t>(rng);
  round_trip_dtype<int64_t>(rng);
  round_trip_dtype<uint8_t>(rng);
}

TEST(Tkb, RoundTripsMetadataColumnsAndMatrices) {
  Eigen::MatrixXd m(3, 4);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) m(i, j) = i * 10 + j + 0.5;
  tkb::Writer w(tkb::kKindHedgehog);
  w.set_meta("n", 3);                       // int overload
  w.set_meta("big", 1234567890123L);        // long
  w.set_meta("pi", M_PI);                   // shortest exact text
  w.set_meta("text", "a b=c");              // '=' inside a value
  w.set_meta("text", "replaced");           // replaces, keeps position
  w.set_meta("multi", "line1\nline2");      // stored as one line
  w.add_matrix("m", m, {"c0", "c1", "c2", "c3"});
  tkb::File f = parse(w.bytes(), tkb::kKindHedgehog);
  EXPECT_EQ(f.kind(), "HEDGEHOG");
  EXPECT_EQ(f.major(), tkb::kMajor);
  EXPECT_EQ(f.minor(), tkb::kMinor);
  ASSERT_EQ(f.metadata().size(), 5u);
  EXPECT_EQ(f.metadata()[3].first, "text");
  EXPECT_EQ(*f.meta("text"), "replaced");
  EXPECT_EQ(*f.meta("multi"), "line1 line2");
  EXPECT_EQ(f.meta_required("n"), "3");
  EXPECT_EQ(f.meta_required("big"), "1234567890123");
  EXPECT_EQ(f.meta_double("pi"), M_PI);  // bit-exact through the shortest exact text
  EXPECT_FALSE(f.meta("absent"));
  auto view = f.matrix<double>("m");
  EXPECT_EQ(view.rows(), 3);
  EXPECT_EQ(view.cols(), 4);
  EXPECT_TRUE((view.array() == m.array()).all());
  const std::vector<std::string> cols = {"c0", "c1", "c2", "c3"};
  EXPECT_EQ(f.find("m")->columns, cols);
}

TEST(Tkb, PreservesSpecialFloatBitsExactly) {
  const double v[] = {-0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 0.1};
  tkb::Writer w("TEST");
  w.add_array("v", v, {6});
  tkb::File f = parse(w.bytes());
  EXPECT_EQ(std::memcmp(f.payload(*f.find("v")), v, sizeof v), 0);
}

TEST(Tkb, PayloadsAreLittleEndianAtTheDirectoryOffset) {
  tkb::Writer w("TEST");
  const int32_t v[2] = {0x01020304, -2};
  w.add_array("v", v, {2});
  Bytes b = w.bytes();
  size_t e = first_entry(b);
  // entry: u32 len, u16 name len, "v", u8 dtype, u8 rank, i64 dim, u64 offset, u64 nbytes, u32 ncols
  EXPECT_EQ(le(b, e + 4, 2), 1u);
  EXPECT_EQ(b[e + 6], 'v');
  EXPECT_EQ(b[e + 7], 3);  // i32
  EXPECT_EQ(b[e + 8], 1);  // rank
  EXPECT_EQ(le(b, e + 9, 8), 2u);
  size_t off = le(b, e + 17, 8);
  EXPECT_EQ(le(b, e + 25, 8), 8u);
  EXPECT_EQ(le(b, e, 4), 4 + 2 + 1 + 2 + 8 + 8 + 8 + 4u);
  EXPECT_EQ(off % 64, 0u);
  EXPECT_EQ(le(b, off, 4), 0x01020304u);
  EXPECT_EQ(le(b, off + 4, 4), 0xFFFFFFFEu);
  EXPECT_EQ(std::memcmp(b.data(), "THROWKIT", 8), 0);
  EXPECT_EQ(std::memcmp(b.data() + b.size() - 8, "TKB-END\n", 8), 0);
  EXPECT_EQ(le(b, 16, 8), b.size());
}

TEST(Tkb, DetectsEverySingleByteChange) {
  const Bytes good = small_file();
  ASSERT_NO_THROW(parse(good));
  const uint8_t patterns[] = {0x01, 0x80, 0xFF, 0x5A, 0x10};
  size_t checked = 0;
  for (size_t i = 0; i < good.size(); ++i) {
    for (uint8_t p : patterns) {
      Bytes b = good;
      b[i] ^= p;
      std::string msg = error_of([&] { parse(b); });
      EXPECT_EQ(msg.rfind("sample.tkb: ", 0), 0u) << "byte " << i << ": " << msg;
      ++checked;
    }
  }
  EXPECT_EQ(checked, good.size() * 5);
}

TEST(Tkb, ChecksumMismatchSaysCorrupted) {
  Bytes b = small_file();
  b[first_entry(b) + 7] ^= 0x04;  // a directory byte, checksum not recomputed
  EXPECT_NE(error_of([&] { parse(b); }).find("checksum mismatch, file is corrupted"), std::string::npos);
}

TEST(Tkb, DetectsTruncationAtEveryLength) {
  const Bytes good = small_file();
  for (size_t n = 0; n < good.size(); ++n) {
    Bytes b(good.begin(), good.begin() + static_cast<long>(n));
    std::string msg = error_of([&] { parse(b); });
    if (n == 0)
      EXPECT_NE(msg.find("empty file"), std::string::npos) << msg;
    else
      EXPECT_NE(msg.find("truncated"), std::string::npos) << "length " << n << ": " << msg;
  }
}

TEST(Tkb, RejectsTrailingBytes) {
  Bytes b = small_file();
  b.push_back(0);
  EXPECT_NE(error_of([&] { parse(b); }).find("1 unexpected bytes after the end marker"), std::string::npos);
}

TEST(Tkb, RejectsNonThrowkitFiles) {
  Bytes b = {'P', 'K', 3, 4, 0, 0, 0, 0, 0, 0};
  EXPECT_NE(error_of([&] { parse(b); }).find("not a throwkit file"), std::string::npos);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 2000; ++k) {  // random junk, sometimes with a valid magic
    Bytes r(rng() % 300);
    for (auto& x : r) x = static_cast<uint8_t>(rng());
    if (k % 2 && r.size() >= 8) std::memcpy(r.data(), "THROWKIT", 8);
    error_of([&] { parse(r); });
  }
}

TEST(Tkb, WrongKindNewerMajorAndMissingArrayHaveDistinctMessages) {
  const Bytes good = small_file();
  std::string kind = error_of([&] { parse(good, tkb::kKindHedgehog); });
  EXPECT_EQ(kind, "sample.tkb: is a BRT file, need a HEDGEHOG file");

  Bytes newer = good;
  put_le(newer, 8, 2, 2);  // major 2
  reseal(newer);
  std::string version = error_of([&] { parse(newer); });
  EXPECT_NE(version.find("unsupported format version 2.0"), std::string::npos) << version;

  tkb::File f = parse(good);
  std::string missing = error_of([&] { f.require("nope", tkb::DType::f64); });
  EXPECT_NE(missing.find("missing array 'nope'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("has: t, v"), std::string::npos) << missing;

  std::string dtype = error_of([&] { f.require("t", tkb::DType::f32); });
  EXPECT_EQ(dtype, "sample.tkb: array 't' is f64, need f32");
  std::string rank = error_of([&] { f.require("v", tkb::DType::i32, 2); });
  EXPECT_EQ(rank, "sample.tkb: array 'v' has rank 1, need 2");
  std::string meta = error_of([&] { f.meta_required("nope"); });
  EXPECT_EQ(meta, "sample.tkb: missing metadata key 'nope'");
  std::string number = error_of([&] { f.meta_double("tool"); });
  EXPECT_NE(number.find("not a finite number"), std::string::npos);

  std::set<std::string> all = {kind, version, missing, dtype, rank, meta, number};
  EXPECT_EQ(all.size(), 7u);
}

TEST(Tkb, AcceptsNewerMinorAndUnknownMetadataKeys) {
  tkb::Writer w(tkb::kKindBrt);
  w.set_meta("added_in_1_7", "whatever");
  const double x = 1;
  w.add_array("x", &x, {});
  Bytes b = w.bytes();
  put_le(b, 10, 7, 2);   // minor 7
  put_le(b, 28, 1, 4);   // a flag we do not know: a newer minor may set it
  reseal(b);
  tkb::File f = parse(b, tkb::kKindBrt);
  EXPECT_EQ(f.minor(), 7);
  EXPECT_EQ(*f.meta("added_in_1_7"), "whatever");
  // The same unknown flag in a file claiming our own minor is an error.
  put_le(b, 10, tkb::kMinor, 2);
  reseal(b);
  EXPECT_NE(error_of([&] { parse(b); }).find("unknown flags"), std::string::npos);
}

TEST(Tkb, MalformedDirectoryAndOutOfBoundsPayloadAreNamed) {
  tkb::Writer w("TEST");
  const double x[2] = {1, 2};
  w.add_array("x", x, {2});
  const Bytes good = w.bytes();
  const size_t e = first_entry(good);

  Bytes dtype = good;
  dtype[e + 7] = 9;
  reseal(dtype);
  std::string m1 = error_of([&] { parse(dtype); });
  EXPECT_NE(m1.find("malformed directory entry 0"), std::string::npos) << m1;
  EXPECT_NE(m1.find("unknown dtype 9"), std::string::npos) << m1;

  Bytes offset = good;
  put_le(offset, e + 17, uint64_t(1) << 40, 8);
  reseal(offset);
  std::string m2 = error_of([&] { parse(offset); });
  EXPECT_NE(m2.find("payload of array 'x' out of bounds"), std::string::npos) << m2;

  Bytes misaligned = good;
  put_le(misaligned, e + 17, le(good, e + 17, 8) + 8, 8);
  reseal(misaligned);
  EXPECT_NE(error_of([&] { parse(misaligned); }).find("not 64-byte aligned"), std::string::npos);

  Bytes shape = good;
  put_le(shape, e + 9, 3, 8);  // shape says 3 elements, nbytes says 16
  reseal(shape);
  EXPECT_NE(error_of([&] { parse(shape); }).find("needs another size"), std::string::npos);

  Bytes count = good;
  put_le(count, 24, 2, 4);  // two arrays announced, one present
  reseal(count);
  EXPECT_NE(error_of([&] { parse(count); }).find("malformed"), std::string::npos);
}

TEST(Tkb, WriterRejectsInvalidInputAsInternalErrors) {
  EXPECT_THROW(tkb::Writer("brt"), Error);
  EXPECT_THROW(tkb::Writer(""), Error);
  tkb::Writer w("TEST");
  const double x[4] = {};
  EXPECT_NE(error_of([&] { w.add_array("bad name", x, {4}); }, Exit::internal).find("invalid array name"),
            std::string::npos);
  w.add_array("x", x, {4});
  error_of([&] { w.add_array("x", x, {4}); }, Exit::internal);
  error_of([&] { w.add_array("y", x, {2, 2}, {"only-one"}); }, Exit::internal);
  error_of([&] { w.add_array("z", x, {4}, {"a", "b,c", "d", "e"}); }, Exit::internal);
  error_of([&] { w.add_array("n", x, {-1}); }, Exit::internal);
  error_of([&] { w.set_meta("bad key", "v"); }, Exit::internal);
}

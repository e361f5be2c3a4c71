// CRC-32C and SHA-256 against published test vectors and against sha256sum(1).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "throwkit/io/crc32c.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/io/sha256.hpp"

namespace {

const uint8_t* u8(const char* s) { return reinterpret_cast<const uint8_t*>(s); }

// Bit-at-a-time CRC-32C straight from the definition (reflected polynomial 0x82F63B78).
uint32_t crc_bitwise(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
  }
  return ~c;
}

std::string sha256sum_of(const std::string& path) {
  std::string cmd = "sha256sum '" + path + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "popen failed";
  char buf[128] = {};
  size_t n = std::fread(buf, 1, 64, p);
  ::pclose(p);
  return std::string(buf, n);
}

}  // namespace

TEST(Crc32c, MatchesPublishedCheckValue) {
  // CRC-32C check value from the CRC catalogue (RFC 3720 uses the same polynomial).
  EXPECT_EQ(throwkit::crc32c(u8("123456789"), 9), 0xE3069283u);
  EXPECT_EQ(throwkit::crc32c_portable(u8("123456789"), 9), 0xE3069283u);
  EXPECT_EQ(throwkit::crc32c(nullptr, 0), 0u);
  // RFC 3720 B.4: 32 bytes of zeros.
  std::vector<uint8_t> zeros(32, 0);
  EXPECT_EQ(throwkit::crc32c(zeros.data(), 32), 0x8A9136AAu);
}

TEST(Crc32c, FastPathTablesAndDefinitionAgreeAtAllAlignments) {
  std::mt19937_64 rng(3);
  std::vector<uint8_t> buf(5000);
  for (auto& b : buf) b = static_cast<uint8_t>(rng());
  for (size_t start = 0; start < 16; ++start) {
    for (size_t n : {0, 1, 7, 8, 9, 63, 64, 65, 1000, 4000}) {
      const uint8_t* p = buf.data() + start;
      uint32_t ref = crc_bitwise(p, n);
      EXPECT_EQ(throwkit::crc32c(p, n), ref) << start << " " << n;
      EXPECT_EQ(throwkit::crc32c_portable(p, n), ref) << start << " " << n;
      size_t half = n / 3;  // incremental == one shot
      EXPECT_EQ(throwkit::crc32c(p + half, n - half, throwkit::crc32c(p, half)), ref);
    }
  }
}

TEST(Crc32c, ThreeLaneFastPathAgreesOnLongBuffers) {
  // Long buffers take the three-lane path with its shift-and-join; lengths around its threshold
  // (3 x 4096) and odd remainders exercise the tail.
  std::mt19937_64 rng(5);
  std::vector<uint8_t> buf(200000);
  for (auto& b : buf) b = static_cast<uint8_t>(rng());
  for (size_t start : {0, 3}) {
    for (size_t n : {12287, 12288, 12289, 12295, 24577, 100003, 199990}) {
      const uint8_t* p = buf.data() + start;
      const uint32_t ref = throwkit::crc32c_portable(p, n);
      EXPECT_EQ(throwkit::crc32c(p, n), ref) << start << " " << n;
      const size_t h = n / 2 + 1;  // incremental == one shot
      EXPECT_EQ(throwkit::crc32c(p + h, n - h, throwkit::crc32c(p, h)), ref) << start << " " << n;
    }
  }
  EXPECT_EQ(throwkit::crc32c_portable(buf.data(), 100000), crc_bitwise(buf.data(), 100000));
}

TEST(Sha256, MatchesFipsVectors) {
  EXPECT_EQ(throwkit::sha256_hex(u8("abc"), 3),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(throwkit::sha256_hex(nullptr, 0),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const char* m448 = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  EXPECT_EQ(throwkit::sha256_hex(u8(m448), std::strlen(m448)),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  std::string million(1000000, 'a');
  EXPECT_EQ(throwkit::sha256_hex(u8(million.c_str()), million.size()),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalUpdatesEqualOneShot) {
  std::string s(1000, 'x');
  for (size_t i = 0; i < s.size(); ++i) s[i] = static_cast<char>(i * 31 + 7);
  const std::string whole = throwkit::sha256_hex(u8(s.data()), s.size());
  for (size_t step : {1, 3, 63, 64, 65, 200}) {
    throwkit::Sha256 h;
    for (size_t i = 0; i < s.size(); i += step) h.update(u8(s.data()) + i, std::min(step, s.size() - i));
    EXPECT_EQ(h.hex_digest(), whole) << step;
  }
}

TEST(Sha256, FileDigestMatchesSha256sum) {
  char tmpl[] = "/tmp/throwkit-sha-XXXXXX";
  int fd = ::mkstemp(tmpl);
  ASSERT_GE(fd, 0);
  ::close(fd);
  std::mt19937_64 rng(11);
  // Lengths around the 55/56/64-byte padding boundaries and a multi-buffer file.
  for (size_t n : {0, 1, 55, 56, 57, 63, 64, 65, 119, 120, 128, 200000}) {
    std::string data(n, '\0');
    for (auto& c : data) c = static_cast<char>(rng());
    std::ofstream(tmpl, std::ios::binary).write(data.data(), static_cast<std::streamsize>(n));
    EXPECT_EQ(throwkit::sha256_file_hex(tmpl), sha256sum_of(tmpl)) << n;
    EXPECT_EQ(throwkit::sha256_hex(u8(data.data()), n), sha256sum_of(tmpl)) << n;
  }
  ::unlink(tmpl);
}

TEST(Sha256, UnreadableFileIsAnInputError) {
  try {
    throwkit::sha256_file_hex("/nonexistent/robot.urdf");
    FAIL();
  } catch (const throwkit::Error& e) {
    EXPECT_EQ(e.code(), throwkit::Exit::bad_input);
    EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.urdf: cannot open: No such file or directory");
  }
}

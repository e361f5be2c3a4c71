#include "throwkit/io/crc32c.hpp"

#include <array>
#include <cstring>

namespace throwkit {

namespace {

constexpr uint32_t kPoly = 0x82F63B78u;  // reflected Castagnoli polynomial

// tables[k][b]: CRC of byte b followed by k zero bytes (slicing-by-8).
using Tables = std::array<std::array<uint32_t, 256>, 8>;

Tables make_tables() {
  Tables t{};
  for (uint32_t b = 0; b < 256; ++b) {
    uint32_t c = b;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ kPoly : c >> 1;
    t[0][b] = c;
  }
  for (int k = 1; k < 8; ++k)
    for (uint32_t b = 0; b < 256; ++b) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFF];
  return t;
}

const Tables& tables() {
  static const Tables t = make_tables();
  return t;
}

uint32_t portable_raw(const uint8_t* p, size_t n, uint32_t c) {
  const Tables& t = tables();
  while (n >= 8) {
    // Little-endian assembly independent of host order.
    uint32_t lo = c ^ (uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24);
    uint32_t hi = uint32_t(p[4]) | uint32_t(p[5]) << 8 | uint32_t(p[6]) << 16 | uint32_t(p[7]) << 24;
    c = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^
        t[3][hi & 0xFF] ^ t[2][(hi >> 8) & 0xFF] ^ t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
    p += 8;
    n -= 8;
  }
  while (n--) c = (c >> 8) ^ t[0][(c ^ *p++) & 0xFF];
  return c;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define THROWKIT_CRC_HW 1
// Product of a and b modulo the polynomial, both in the reflected order the register uses
// (bit 31 holds the coefficient of x^0).
uint32_t multiply_mod(uint32_t a, uint32_t b) {
  uint32_t p = 0;
  for (int i = 0; i < 32; ++i, a <<= 1) {
    if (a & 0x80000000u) p ^= b;
    b = (b & 1) ? (b >> 1) ^ kPoly : b >> 1;  // b *= x
  }
  return p;
}

// The register after n zero bytes: reg * x^(8n) mod P (the CRC is linear in its input).
uint32_t shift_zeros(uint32_t reg, uint64_t n) {
  uint32_t power = 0x80000000u, base = 0x00800000u;  // x^0 and x^8
  for (; n; n >>= 1, base = multiply_mod(base, base))
    if (n & 1) power = multiply_mod(power, base);
  return multiply_mod(reg, power);
}

// The crc32 instruction takes 3 cycles but can start one per cycle: three lanes over three
// thirds of a long buffer keep it busy, and shift_zeros joins them (x86 is little-endian, so
// the memcpy'd word is the byte order the CRC expects).
__attribute__((target("sse4.2"))) uint32_t hw_raw(const uint8_t* p, size_t n, uint32_t c) {
  while (n && (reinterpret_cast<uintptr_t>(p) & 7)) {
    c = __builtin_ia32_crc32qi(c, *p++);
    --n;
  }
  uint64_t c64 = c;
  constexpr size_t kMinLanes = 3 * 4096;  // below this the join costs more than it saves
  if (n >= kMinLanes) {
    const size_t lane = n / 24 * 8;
    uint64_t b64 = 0, d64 = 0;
    const uint8_t *pb = p + lane, *pd = p + 2 * lane;
    for (size_t i = 0; i < lane; i += 8) {
      uint64_t wa, wb, wd;
      std::memcpy(&wa, p + i, 8);
      std::memcpy(&wb, pb + i, 8);
      std::memcpy(&wd, pd + i, 8);
      c64 = __builtin_ia32_crc32di(c64, wa);
      b64 = __builtin_ia32_crc32di(b64, wb);
      d64 = __builtin_ia32_crc32di(d64, wd);
    }
    c64 = shift_zeros(static_cast<uint32_t>(c64), lane) ^ static_cast<uint32_t>(b64);
    c64 = shift_zeros(static_cast<uint32_t>(c64), lane) ^ static_cast<uint32_t>(d64);
    p += 3 * lane;
    n -= 3 * lane;
  }
  while (n >= 8) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    c64 = __builtin_ia32_crc32di(c64, w);
    p += 8;
    n -= 8;
  }
  c = static_cast<uint32_t>(c64);
  while (n--) c = __builtin_ia32_crc32qi(c, *p++);
  return c;
}

bool have_sse42() {
  static const bool yes = __builtin_cpu_supports("sse4.2");
  return yes;
}
#endif

}  // namespace

uint32_t crc32c_portable(const uint8_t* data, size_t n, uint32_t crc) {
  return ~portable_raw(data, n, ~crc);
}

uint32_t crc32c(const uint8_t* data, size_t n, uint32_t crc) {
#ifdef THROWKIT_CRC_HW
  if (have_sse42()) return ~hw_raw(data, n, ~crc);
#endif
  return crc32c_portable(data, n, crc);
}

}  // namespace throwkit

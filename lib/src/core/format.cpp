#include "throwkit/core/format.hpp"

#include <charconv>
#include <cstdio>
#include <vector>

namespace throwkit {

std::string format_printf(const char* format, ...) {
  va_list ap, ap2;
  va_start(ap, format);
  va_copy(ap2, ap);
  const int n = std::vsnprintf(nullptr, 0, format, ap);
  va_end(ap);
  std::string out;
  if (n > 0) {
    std::vector<char> buf(static_cast<size_t>(n) + 1);
    std::vsnprintf(buf.data(), buf.size(), format, ap2);
    out.assign(buf.data(), static_cast<size_t>(n));
  }
  va_end(ap2);
  return out;
}

std::string format_double(double v) {
  // std::to_chars without a format or precision: the shortest text (fixed or scientific,
  // whichever is shorter) that std::from_chars / strtod read back as exactly v.
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string human_bytes(double bytes) {
  const double kib = 1024.0, mib = kib * 1024, gib = mib * 1024;
  if (bytes >= 1e15 * gib) return format_printf("%.3g GiB", bytes / gib);
  if (bytes >= gib) return format_printf("%.1f GiB", bytes / gib);
  if (bytes >= mib) return format_printf("%.1f MiB", bytes / mib);
  if (bytes >= kib) return format_printf("%.1f KiB", bytes / kib);
  return format_printf("%.0f B", bytes);
}

std::string format_count(double n) { return n < 1e15 ? format_printf("%.0f", n) : format_printf("%.3g", n); }

}  // namespace throwkit

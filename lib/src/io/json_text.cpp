#include "throwkit/io/json_text.hpp"

#include <cmath>

#include "throwkit/core/format.hpp"
#include "throwkit/core/utf8.hpp"

namespace throwkit {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size();) {
    const char ch = s[i];
    const auto u = static_cast<unsigned char>(ch);
    const std::size_t n = utf8_length(s, i);
    if (n == 0) {
      // JSON text is Unicode: a byte that is no character (metadata of a foreign or crafted
      // file) becomes U+FFFD, the replacement character, so the line stays valid UTF-8.
      out += "\\ufffd";
      ++i;
      continue;
    }
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      static const char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out.append(s, i, n);
    }
    i += n;
  }
  return out + '"';
}

std::string json_number(double v) { return std::isfinite(v) ? format_double(v) : "null"; }

}  // namespace throwkit

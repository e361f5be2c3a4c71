// Well-formed UTF-8 (RFC 3629): how text writers tell characters from stray bytes, so that
// what they escape or pass through stays valid UTF-8 (JSON output, a terminal).
#pragma once

#include <cstddef>
#include <string>

namespace throwkit {

//! Length in bytes (1 to 4) of the well-formed UTF-8 character at s[i], or 0 when the bytes
//! there are none: a stray continuation byte, a truncated sequence, an overlong form, a
//! surrogate (U+D800..U+DFFF) or a code point above U+10FFFF. i must be < s.size().
std::size_t utf8_length(const std::string& s, std::size_t i);

}  // namespace throwkit

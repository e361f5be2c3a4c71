// JSON text pieces shared by every JSON writer (JSON Lines rows, tk-info --json): a string
// literal with escapes, and a number (format_double; JSON has no inf or nan, so those are null).
#pragma once

#include <string>

namespace throwkit {

//! `"..."` with quotes, backslashes and control bytes (and DEL) escaped; a byte that is not
//! part of well-formed UTF-8 becomes \ufffd (the replacement character).
std::string json_string(const std::string& s);
//! format_double(v) for a finite v, else `null`.
std::string json_number(double v);

}  // namespace throwkit

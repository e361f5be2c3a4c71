// Number and size formatting shared by metadata, CSV output and messages.
#pragma once

#include <cstdarg>
#include <string>

namespace throwkit {

//! The shortest text that reads back as the same double, bit for bit (std::to_chars): 0.2 is
//! "0.2", not %.17g's "0.20000000000000001". Used for CSV, JSON Lines, metadata and messages.
std::string format_double(double v);
//! "1.5 GiB", "12.0 MiB", "512 B": a byte count for messages.
//! Never cut: a huge count prints in full ("1.2e+300 GiB" style past 1e15 GiB).
std::string human_bytes(double bytes);
//! A count of things: an integer up to 1e15, "%.3g" above, never cut.
std::string format_count(double n);
//! printf into a std::string of whatever length the text needs (no fixed buffer to cut it).
std::string format_printf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace throwkit

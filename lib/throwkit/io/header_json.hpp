// A .tkb file's header as one JSON object on one line (tk-info --json): what tk-info prints as
// text, for scripts that parse rather than grep.
#pragma once

#include <string>

#include "throwkit/io/tkb.hpp"

namespace throwkit::tkb {

//! {"file","kind","version":"1.0","size","checksum":{"algorithm":"crc32c","value":"0x...","ok":true},
//!  "metadata":{KEY:VALUE,...} (values as stored, text), "arrays":[{"name","dtype","shape":[...],
//!  "columns":[...]}]} — keys in that order, metadata and arrays in file order, no newline.
std::string header_json(const File& f);

}  // namespace throwkit::tkb

#include "throwkit/io/header_json.hpp"

#include <cstdio>

#include "throwkit/io/json_text.hpp"

namespace throwkit::tkb {

namespace {

std::string json_list(const std::vector<std::string>& items) {
  std::string s = "[";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? "," : "") + items[i];
  return s + "]";
}

std::string array_json(const ArrayInfo& a) {
  std::vector<std::string> shape, columns;
  for (int64_t n : a.shape) shape.push_back(std::to_string(n));
  for (const std::string& c : a.columns) columns.push_back(json_string(c));
  return "{\"name\":" + json_string(a.name) + ",\"dtype\":" + json_string(dtype_name(a.dtype)) +
         ",\"shape\":" + json_list(shape) + ",\"columns\":" + json_list(columns) + "}";
}

}  // namespace

std::string header_json(const File& f) {
  char checksum[16];
  std::snprintf(checksum, sizeof checksum, "0x%08x", static_cast<unsigned>(f.checksum()));
  std::string meta = "{";
  for (size_t i = 0; i < f.metadata().size(); ++i)
    meta += (i ? "," : "") + json_string(f.metadata()[i].first) + ":" + json_string(f.metadata()[i].second);
  meta += "}";
  std::vector<std::string> arrays;
  for (const ArrayInfo& a : f.arrays()) arrays.push_back(array_json(a));
  return "{\"file\":" + json_string(f.path()) + ",\"kind\":" + json_string(f.kind()) + ",\"version\":\"" +
         std::to_string(f.major()) + "." + std::to_string(f.minor()) + "\",\"size\":" + std::to_string(f.size()) +
         ",\"checksum\":{\"algorithm\":\"crc32c\",\"value\":\"" + checksum + "\",\"ok\":true},\"metadata\":" + meta +
         ",\"arrays\":" + json_list(arrays) + "}";
}

}  // namespace throwkit::tkb

#include "throwkit/io/schema.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"

namespace throwkit::tkb {

namespace {

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && !std::isnan(v);
}

bool is_integer(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

// Splits at `sep`; every part must be a number.
bool numbers(const std::string& s, char sep, size_t want) {
  size_t count = 0, from = 0;
  while (true) {
    const size_t at = s.find(sep, from);
    if (!is_number(s.substr(from, at == std::string::npos ? std::string::npos : at - from))) return false;
    ++count;
    if (at == std::string::npos) break;
    from = at + 1;
  }
  return want == 0 || count == want;
}

bool is_sha256(const std::string& s) {
  return s.size() == 64 &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string join(const std::vector<std::string>& v, const char* sep, const char* last) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? last : sep) + v[i];
  return s;
}

std::string need(const KeySpec& k) {
  std::string what;
  switch (k.type) {
    case MetaType::text: what = "text"; break;
    case MetaType::integer: what = "an integer"; break;
    case MetaType::real: what = "a number"; break;
    case MetaType::boolean: what = "true or false"; break;
    case MetaType::range: what = "START:STEP:STOP"; break;
    case MetaType::interval: what = "MIN:MAX"; break;
    case MetaType::list: what = "comma-separated numbers"; break;
    case MetaType::sha256: what = "a SHA-256 hex digest"; break;
    case MetaType::choice: what = join(k.choices, ", ", " or "); break;
  }
  return k.sentinel.empty() ? what : what + " or " + k.sentinel;
}

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string s;
  for (int64_t d : shape) s += (s.empty() ? "" : "x") + std::to_string(d);
  return "[" + s + "]";
}

std::string names_of(const std::vector<ColumnSpec>& c) {
  std::vector<std::string> n;
  for (const auto& x : c) n.push_back(x.name);
  return join(n, ",", ",");
}

// Empty when the array's dtype, rank and columns match the spec, else what is wrong.
std::string check_array_form(const ArraySpec& a, DType dtype, size_t rank,
                             const std::vector<std::string>& columns) {
  if (dtype != a.dtype) return "is " + std::string(dtype_name(dtype)) + ", need " + dtype_name(a.dtype);
  if (a.rank >= 0 && rank != static_cast<size_t>(a.rank))
    return "has rank " + std::to_string(rank) + ", need " + std::to_string(a.rank);
  if (!a.columns.empty()) {
    bool same = columns.size() == a.columns.size();
    for (size_t i = 0; same && i < columns.size(); ++i) same = columns[i] == a.columns[i].name;
    if (!same) return "has columns " + join(columns, ",", ",") + ", need " + names_of(a.columns);
  }
  return "";
}

}  // namespace

const char* meta_type_name(MetaType t) {
  switch (t) {
    case MetaType::text: return "text";
    case MetaType::integer: return "int";
    case MetaType::real: return "float";
    case MetaType::boolean: return "bool";
    case MetaType::range: return "range";
    case MetaType::interval: return "interval";
    case MetaType::list: return "list";
    case MetaType::sha256: return "sha256";
    case MetaType::choice: return "choice";
  }
  return "?";
}

const char* meta_type_description(MetaType t) {
  switch (t) {
    case MetaType::text: return "any one-line text";
    case MetaType::integer: return "decimal integer, e.g. `-3`";
    case MetaType::real: return "number in its shortest exact text (reads back bit for bit); `inf` and `-inf` allowed, `nan` not";
    case MetaType::boolean: return "`true` or `false` (the only boolean spelling in every kind)";
    case MetaType::range: return "grid `START:STEP:STOP` of numbers, STOP included";
    case MetaType::interval: return "closed interval `MIN:MAX` of numbers";
    case MetaType::list: return "comma-separated numbers, e.g. `0,0.5,1`";
    case MetaType::sha256: return "SHA-256 digest, 64 lowercase hexadecimal digits";
    case MetaType::choice: return "one of the words listed with the key";
  }
  return "";
}

const std::vector<MetaType>& meta_types() {
  static const std::vector<MetaType> all = {MetaType::text,     MetaType::integer, MetaType::real,
                                            MetaType::boolean,  MetaType::range,   MetaType::interval,
                                            MetaType::list,     MetaType::sha256,  MetaType::choice};
  return all;
}

const ArraySpec* Schema::array(const std::string& name) const {
  for (const auto& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

const KeySpec* Schema::key(const std::string& name) const {
  for (const auto& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

std::string check_value(const KeySpec& k, const std::string& v) {
  if (!k.sentinel.empty() && v == k.sentinel) return "";
  bool ok = true;
  switch (k.type) {
    case MetaType::text: break;
    case MetaType::integer: ok = is_integer(v); break;
    case MetaType::real: ok = is_number(v); break;
    case MetaType::boolean: ok = v == "true" || v == "false"; break;
    case MetaType::range: ok = numbers(v, ':', 3); break;
    case MetaType::interval: ok = numbers(v, ':', 2); break;
    case MetaType::list: ok = v.empty() || numbers(v, ',', 0); break;
    case MetaType::sha256: ok = is_sha256(v); break;
    case MetaType::choice: ok = std::find(k.choices.begin(), k.choices.end(), v) != k.choices.end(); break;
  }
  return ok ? "" : "is '" + v + "', need " + need(k);
}

void validate(const File& f, const Schema& s) {
  if (f.kind() != s.kind) throw file_error(f.path(), "is a " + f.kind() + " file, need a " + s.kind + " file");
  for (const KeySpec& k : s.keys) {
    const auto v = f.meta(k.name);
    if (!v) {
      if (k.presence == Presence::required) f.meta_required(k.name);  // throws the shared message
      continue;
    }
    const std::string bad = check_value(k, *v);
    if (!bad.empty()) throw file_error(f.path(), "metadata '" + k.name + "' " + bad);
  }
  for (const ArraySpec& a : s.arrays) {
    const ArrayInfo* info = f.find(a.name);
    if (!info) {
      if (a.presence == Presence::required) f.require(a.name, a.dtype, a.rank);  // throws "missing array"
      continue;
    }
    const std::string bad = check_array_form(a, info->dtype, info->shape.size(), info->columns);
    if (!bad.empty()) throw file_error(f.path(), "array '" + a.name + "' " + bad);
  }
}

File open(const std::string& path, const Schema& schema) {
  File f = File::open(path, schema.kind);
  validate(f, schema);
  return f;
}

SchemaWriter::SchemaWriter(const Schema& schema) : schema_(&schema), writer_(schema.kind) {}

void SchemaWriter::set_meta(const std::string& key, const std::string& value) {
  const KeySpec* k = schema_->key(key);
  if (!k) throw internal_error(schema_->kind + " writer: metadata key '" + key + "' is not in the " + schema_->kind + " schema");
  const std::string bad = check_value(*k, value);
  if (!bad.empty()) throw internal_error(schema_->kind + " writer: metadata '" + key + "' " + bad);
  writer_.set_meta(key, value);
  if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) keys_.push_back(key);
}

void SchemaWriter::set_meta(const std::string& key, double value) { set_meta(key, format_double(value)); }

void SchemaWriter::set_meta(const std::string& key, long value) { set_meta(key, std::to_string(value)); }

void SchemaWriter::check_array(const std::string& name, DType dtype, const std::vector<int64_t>& shape,
                               const std::vector<std::string>& columns) {
  const ArraySpec* a = schema_->array(name);
  if (!a) throw internal_error(schema_->kind + " writer: array '" + name + "' is not in the " + schema_->kind + " schema");
  const std::string bad = check_array_form(*a, dtype, shape.size(), columns);
  if (!bad.empty())
    throw internal_error(schema_->kind + " writer: array '" + name + "' " + shape_text(shape) + " " + bad);
  arrays_.push_back(name);
}

void SchemaWriter::check_complete() const {
  for (const KeySpec& k : schema_->keys)
    if (k.presence == Presence::required && std::find(keys_.begin(), keys_.end(), k.name) == keys_.end())
      throw internal_error(schema_->kind + " writer: required metadata key '" + k.name + "' was not set");
  for (const ArraySpec& a : schema_->arrays)
    if (a.presence == Presence::required && std::find(arrays_.begin(), arrays_.end(), a.name) == arrays_.end())
      throw internal_error(schema_->kind + " writer: required array '" + a.name + "' was not added");
}

std::vector<uint8_t> SchemaWriter::bytes() const {
  check_complete();
  return writer_.bytes();
}

void SchemaWriter::write(const std::string& path) const {
  check_complete();
  writer_.write(path);
}

}  // namespace throwkit::tkb

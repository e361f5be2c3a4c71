#include "throwkit/io/npy.hpp"

#include "throwkit/io/atomic_file.hpp"
#include "throwkit/core/error.hpp"

namespace throwkit::npy {

const char* descr(tkb::DType dtype) {
  switch (dtype) {
    case tkb::DType::f64: return "<f8";
    case tkb::DType::f32: return "<f4";
    case tkb::DType::i32: return "<i4";
    case tkb::DType::i64: return "<i8";
    case tkb::DType::u8: return "|u1";
  }
  throw internal_error("npy: unknown dtype");
}

namespace {

// The header around a descr text (a quoted type string or a list of fields).
std::vector<uint8_t> header_of(const std::string& descr_text, const std::vector<int64_t>& shape) {
  std::string dict = "{'descr': " + descr_text + ", 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < shape.size(); ++i) dict += (i ? ", " : "") + std::to_string(shape[i]);
  if (shape.size() == 1) dict += ",";  // a Python 1-tuple
  dict += "), }";
  // magic (6) + version (2) + header length (2) + dict + spaces + '\n' == multiple of 64
  const size_t fixed = 10;
  size_t total = (fixed + dict.size() + 1 + 63) / 64 * 64;
  dict.append(total - fixed - dict.size() - 1, ' ');
  dict += '\n';
  if (dict.size() > 65535) throw internal_error("npy: header too long for format 1.0");
  std::vector<uint8_t> h = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
  h.push_back(static_cast<uint8_t>(dict.size() & 0xFF));
  h.push_back(static_cast<uint8_t>(dict.size() >> 8));
  h.insert(h.end(), dict.begin(), dict.end());
  return h;
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& h, const uint8_t* data, uint64_t n) {
  write_file_atomic(path, [&](const ByteSink& sink) {
    sink(h.data(), h.size());
    if (n) sink(data, n);
  });
}

}  // namespace

std::vector<uint8_t> header(tkb::DType dtype, const std::vector<int64_t>& shape) {
  return header_of(std::string("'") + descr(dtype) + "'", shape);
}

std::vector<uint8_t> record_header(const std::vector<Field>& fields, int64_t rows) {
  std::string d = "[";
  for (size_t i = 0; i < fields.size(); ++i) {
    for (char ch : fields[i].name)
      if (ch == '\'' || ch == '\\') throw internal_error("npy: field name '" + fields[i].name + "' has a quote");
    d += (i ? ", ('" : "('") + fields[i].name + "', '" + descr(fields[i].dtype) + "')";
  }
  return header_of(d + "]", {rows});
}

void write(const std::string& path, tkb::DType dtype, const std::vector<int64_t>& shape,
           const uint8_t* data) {
  uint64_t n = tkb::dtype_size(dtype);
  for (int64_t d : shape) n *= static_cast<uint64_t>(d);
  write_bytes(path, header(dtype, shape), data, n);
}

void write_records(const std::string& path, const std::vector<Field>& fields, int64_t rows,
                   const std::vector<uint8_t>& bytes) {
  write_bytes(path, record_header(fields, rows), bytes.data(), bytes.size());
}

}  // namespace throwkit::npy

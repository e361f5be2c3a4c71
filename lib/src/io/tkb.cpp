// .tkb v1 reader and writer. The byte layout is specified in docs/FORMAT.md; the constants and
// the order of fields here must match it exactly.
#include "throwkit/io/tkb.hpp"

#include "throwkit/core/format.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <climits>
#include <cstring>
#include <set>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/crc32c.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/parse_number.hpp"

// Payloads are handed out in place (mmap + Eigen::Map), so the host must share the file's order.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "throwkit needs a little-endian host");

namespace throwkit::tkb {

namespace {

constexpr char kMagic[8] = {'T', 'H', 'R', 'O', 'W', 'K', 'I', 'T'};
constexpr char kEndMarker[8] = {'T', 'K', 'B', '-', 'E', 'N', 'D', '\n'};
constexpr size_t kPreamble = 32;  // [bytes] magic, version, lengths, count, flags
constexpr size_t kTrailer = 24;   // [bytes] body length, crc32c, reserved, end marker
constexpr uint64_t kAlign = 64;   // [bytes] payload alignment (cache line, AVX-512)
constexpr size_t kMaxKind = 32;
constexpr size_t kMaxName = 255;
constexpr unsigned kMaxRank = 32;

uint64_t align_up(uint64_t x) { return (x + kAlign - 1) / kAlign * kAlign; }

bool valid_kind(const std::string& k) {
  if (k.empty() || k.size() > kMaxKind) return false;
  for (char c : k)
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > kMaxName) return false;
  for (char c : n)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
          c == '.' || c == '-'))
      return false;
  return true;
}

// Column names end up in CSV header lines, so no separators, quotes or control characters.
bool valid_column(const std::string& n) {
  if (n.empty() || n.size() > kMaxName) return false;
  for (char c : n)
    if (c == ',' || c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

bool valid_dtype(uint8_t t) { return t >= 1 && t <= 5; }

// ---- little-endian encoding -------------------------------------------------------------

void put_u8(std::vector<uint8_t>& out, uint8_t v) { out.push_back(v); }
void put_le(std::vector<uint8_t>& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void put_u16(std::vector<uint8_t>& out, uint64_t v) { put_le(out, v, 2); }
void put_u32(std::vector<uint8_t>& out, uint64_t v) { put_le(out, v, 4); }
void put_u64(std::vector<uint8_t>& out, uint64_t v) { put_le(out, v, 8); }
void put_str16(std::vector<uint8_t>& out, const std::string& s) {
  put_u16(out, s.size());
  out.insert(out.end(), s.begin(), s.end());
}

uint64_t get_le(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= uint64_t(p[i]) << (8 * i);
  return v;
}

// Bounded reader over [pos, end): every read checks the remaining length first.
class Cursor {
 public:
  Cursor(const uint8_t* base, size_t pos, size_t end, const std::string& file, std::string where)
      : base_(base), pos_(pos), end_(end), file_(file), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw file_error(file_, "malformed " + where_ + ": " + what);
  }
  void need(size_t n, const char* what) const {
    if (end_ - pos_ < n) fail(std::string(what) + " runs past its end");
  }
  uint64_t uint(int bytes, const char* what) {
    need(static_cast<size_t>(bytes), what);
    uint64_t v = get_le(base_ + pos_, bytes);
    pos_ += static_cast<size_t>(bytes);
    return v;
  }
  std::string str(size_t n, const char* what) {
    need(n, what);
    std::string s(reinterpret_cast<const char*>(base_ + pos_), n);
    pos_ += n;
    return s;
  }
  size_t pos() const { return pos_; }
  size_t left() const { return end_ - pos_; }
  void skip(size_t n) { pos_ += n; }

 private:
  const uint8_t* base_;
  size_t pos_, end_;
  const std::string& file_;
  std::string where_;
};

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? " x " : "") + std::to_string(shape[i]);
  return s + "]";
}

}  // namespace

// ---- dtypes ----------------------------------------------------------------------------

size_t dtype_size(DType t) {
  switch (t) {
    case DType::f64: return 8;
    case DType::f32: return 4;
    case DType::i32: return 4;
    case DType::i64: return 8;
    case DType::u8: return 1;
  }
  throw internal_error("unknown dtype " + std::to_string(static_cast<int>(t)));
}

const char* dtype_name(DType t) {
  switch (t) {
    case DType::f64: return "f64";
    case DType::f32: return "f32";
    case DType::i32: return "i32";
    case DType::i64: return "i64";
    case DType::u8: return "u8";
  }
  return "?";
}

int64_t ArrayInfo::elements() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

// ---- Writer ----------------------------------------------------------------------------

Writer::Writer(std::string kind) : kind_(std::move(kind)) {
  if (!valid_kind(kind_)) throw internal_error("tkb: invalid file kind '" + kind_ + "'");
}

void Writer::set_meta(const std::string& key, const std::string& value) {
  if (!valid_name(key)) throw internal_error("tkb: invalid metadata key '" + key + "'");
  std::string v = value;
  for (char& c : v)
    if (c == '\n' || c == '\r') c = ' ';
  for (auto& kv : meta_)
    if (kv.first == key) {
      kv.second = v;
      return;
    }
  meta_.emplace_back(key, v);
}

void Writer::set_meta(const std::string& key, double value) { set_meta(key, format_double(value)); }

void Writer::set_meta(const std::string& key, long value) { set_meta(key, std::to_string(value)); }

void Writer::add_raw(const std::string& name, DType dtype, const uint8_t* data,
                     std::vector<int64_t> shape, std::vector<std::string> columns) {
  if (!valid_name(name)) throw internal_error("tkb: invalid array name '" + name + "'");
  for (const auto& e : arrays_)
    if (e.info.name == name) throw internal_error("tkb: array '" + name + "' added twice");
  if (shape.size() > kMaxRank) throw internal_error("tkb: array '" + name + "' has too many axes");
  uint64_t n = 1;
  for (int64_t d : shape) {
    if (d < 0) throw internal_error("tkb: array '" + name + "' has a negative dimension");
    n *= static_cast<uint64_t>(d);
  }
  if (!columns.empty()) {
    if (shape.empty() || static_cast<int64_t>(columns.size()) != shape.back())
      throw internal_error("tkb: array '" + name + "' has " + std::to_string(columns.size()) +
                           " column names for shape " + shape_text(shape));
    for (const auto& c : columns)
      if (!valid_column(c)) throw internal_error("tkb: array '" + name + "': invalid column name '" + c + "'");
  }
  Entry e;
  e.info.name = name;
  e.info.dtype = dtype;
  e.info.shape = std::move(shape);
  e.info.columns = std::move(columns);
  e.info.nbytes = n * dtype_size(dtype);
  if (e.info.nbytes) e.payload.assign(data, data + e.info.nbytes);
  arrays_.push_back(std::move(e));
}

namespace {

// Header bytes (preamble + kind + metadata + directory) for the given entries, whose offsets
// are assigned here; returns the header and the file length.
std::vector<uint8_t> encode_header(const std::string& kind,
                                   const std::vector<std::pair<std::string, std::string>>& meta,
                                   std::vector<ArrayInfo*>& arrays, uint64_t* file_len) {
  std::vector<uint8_t> h(kPreamble, 0);
  put_str16(h, kind);
  std::string text;
  for (const auto& kv : meta) text += kv.first + "=" + kv.second + "\n";
  put_u32(h, text.size());
  h.insert(h.end(), text.begin(), text.end());
  // Entry sizes do not depend on offsets, so encode once with placeholders to learn header_len.
  std::vector<size_t> offset_pos;
  for (ArrayInfo* a : arrays) {
    std::vector<uint8_t> e(4, 0);
    put_str16(e, a->name);
    put_u8(e, static_cast<uint8_t>(a->dtype));
    put_u8(e, static_cast<uint8_t>(a->shape.size()));
    for (int64_t d : a->shape) put_u64(e, static_cast<uint64_t>(d));
    offset_pos.push_back(h.size() + e.size());
    put_u64(e, 0);
    put_u64(e, a->nbytes);
    put_u32(e, a->columns.size());
    for (const auto& c : a->columns) put_str16(e, c);
    for (int i = 0; i < 4; ++i) e[i] = static_cast<uint8_t>(e.size() >> (8 * i));
    h.insert(h.end(), e.begin(), e.end());
  }
  uint64_t end = h.size();
  for (size_t i = 0; i < arrays.size(); ++i) {
    arrays[i]->offset = align_up(end);
    end = arrays[i]->offset + arrays[i]->nbytes;
    for (int b = 0; b < 8; ++b) h[offset_pos[i] + b] = static_cast<uint8_t>(arrays[i]->offset >> (8 * b));
  }
  *file_len = align_up(end) + kTrailer;
  std::memcpy(h.data(), kMagic, 8);
  for (int b = 0; b < 2; ++b) h[8 + b] = static_cast<uint8_t>(kMajor >> (8 * b));
  for (int b = 0; b < 2; ++b) h[10 + b] = static_cast<uint8_t>(kMinor >> (8 * b));
  for (int b = 0; b < 4; ++b) h[12 + b] = static_cast<uint8_t>(h.size() >> (8 * b));
  for (int b = 0; b < 8; ++b) h[16 + b] = static_cast<uint8_t>(*file_len >> (8 * b));
  for (int b = 0; b < 4; ++b) h[24 + b] = static_cast<uint8_t>(arrays.size() >> (8 * b));
  // bytes 28..31: flags, zero in v1.0
  if (h.size() > UINT32_MAX) throw internal_error("tkb: header too large");
  return h;
}

// Streams the file through `sink`, computing the checksum on the way.
void emit(const std::string& kind, const std::vector<std::pair<std::string, std::string>>& meta,
                 const std::vector<std::pair<ArrayInfo, const std::vector<uint8_t>*>>& arrays_in,
                 const ByteSink& sink) {
  std::vector<ArrayInfo> infos;
  for (const auto& a : arrays_in) infos.push_back(a.first);
  std::vector<ArrayInfo*> ptrs;
  for (auto& i : infos) ptrs.push_back(&i);
  uint64_t file_len = 0;
  std::vector<uint8_t> header = encode_header(kind, meta, ptrs, &file_len);
  uint32_t crc = 0;
  uint64_t pos = 0;
  static const uint8_t zeros[kAlign] = {};
  auto out = [&](const uint8_t* p, size_t n) {
    crc = crc32c(p, n, crc);
    sink(p, n);
    pos += n;
  };
  out(header.data(), header.size());
  for (size_t i = 0; i < infos.size(); ++i) {
    out(zeros, infos[i].offset - pos);
    out(arrays_in[i].second->data(), arrays_in[i].second->size());
  }
  out(zeros, align_up(pos) - pos);
  std::vector<uint8_t> trailer;
  put_u64(trailer, pos);
  put_u32(trailer, crc);
  put_u32(trailer, 0);
  trailer.insert(trailer.end(), kEndMarker, kEndMarker + 8);
  sink(trailer.data(), trailer.size());
  if (pos + kTrailer != file_len) throw internal_error("tkb: layout mismatch while writing");
}

}  // namespace

std::vector<uint8_t> Writer::bytes() const {
  std::vector<std::pair<ArrayInfo, const std::vector<uint8_t>*>> arrays;
  for (const auto& e : arrays_) arrays.emplace_back(e.info, &e.payload);
  std::vector<uint8_t> out;
  emit(kind_, meta_, arrays, [&](const uint8_t* p, size_t n) { out.insert(out.end(), p, p + n); });
  return out;
}

void Writer::write(const std::string& path) const {
  std::vector<std::pair<ArrayInfo, const std::vector<uint8_t>*>> arrays;
  for (const auto& e : arrays_) arrays.emplace_back(e.info, &e.payload);
  write_file_atomic(path, [&](const ByteSink& sink) { emit(kind_, meta_, arrays, sink); });
}

// ---- File ------------------------------------------------------------------------------

struct File::Impl {
  std::string path;
  void* map = nullptr;  // mmap'ed file, or
  size_t map_len = 0;
  uint8_t* heap = nullptr;  // 64-byte aligned copy (stdin, pipes, from_bytes)
  const uint8_t* data = nullptr;
  size_t size = 0;
  std::string kind;
  uint16_t major = 0, minor = 0;
  uint32_t crc = 0;
  std::vector<std::pair<std::string, std::string>> meta;
  std::vector<ArrayInfo> arrays;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (map) ::munmap(map, map_len);
    std::free(heap);
  }
  void adopt_copy(const uint8_t* p, size_t n) {
    heap = static_cast<uint8_t*>(std::aligned_alloc(kAlign, align_up(n ? n : 1)));
    if (!heap) throw internal_error(path + ": out of memory reading " + std::to_string(n) + " bytes");
    if (n) std::memcpy(heap, p, n);
    data = heap;
    size = n;
  }
  void validate(const std::string& expected_kind);
  void parse_header(size_t header_len, uint32_t n_arrays, size_t body_len);
  void check_payloads(size_t header_len, size_t body_len);
};

void File::Impl::validate(const std::string& expected_kind) {
  auto bad = [&](const std::string& what) { return file_error(path, what); };
  const size_t n = size;
  if (n == 0) throw bad("empty file, not a throwkit file");
  if (std::memcmp(data, kMagic, std::min<size_t>(n, 8)) != 0)
    throw bad("not a throwkit file (no THROWKIT magic)");
  if (n < kPreamble) throw bad("truncated: " + std::to_string(n) + " bytes, shorter than the header");
  major = static_cast<uint16_t>(get_le(data + 8, 2));
  minor = static_cast<uint16_t>(get_le(data + 10, 2));
  if (major == 0 || major > kMajor)
    throw bad("unsupported format version " + std::to_string(major) + "." + std::to_string(minor) +
              " (this throwkit reads " + std::to_string(kMajor) + ".x; a newer major version needs a "
              "newer throwkit)");
  const bool newer_minor = minor > kMinor;  // tolerate fields a later 1.x may add
  const uint64_t header_len = get_le(data + 12, 4);
  const uint64_t file_len = get_le(data + 16, 8);
  const uint32_t n_arrays = static_cast<uint32_t>(get_le(data + 24, 4));
  const uint32_t flags = static_cast<uint32_t>(get_le(data + 28, 4));

  const bool end_ok = n >= kPreamble + kTrailer && std::memcmp(data + n - 8, kEndMarker, 8) == 0;
  if (!end_ok) {
    if (n < file_len)
      throw bad("truncated: " + std::to_string(n) + " of " + std::to_string(file_len) + " bytes");
    if (n > file_len && file_len >= kPreamble + kTrailer &&
        std::memcmp(data + file_len - 8, kEndMarker, 8) == 0)
      throw bad(std::to_string(n - file_len) + " unexpected bytes after the end marker");
    throw bad("no end marker (truncated or corrupted)");
  }
  if (file_len != n)
    throw bad("corrupted: header says " + std::to_string(file_len) + " bytes, file has " + std::to_string(n));
  const size_t body_len = n - kTrailer;
  const uint8_t* trailer = data + body_len;
  if (get_le(trailer, 8) != body_len) throw bad("corrupted trailer: body length disagrees with the file size");
  const uint32_t stored = static_cast<uint32_t>(get_le(trailer + 8, 4));
  if (get_le(trailer + 12, 4) != 0 && !newer_minor) throw bad("corrupted trailer: reserved field is not zero");
  crc = crc32c(data, body_len);
  if (crc != stored)
    throw bad("checksum mismatch, file is corrupted (stored crc32c " + hex32(stored) + ", computed " +
              hex32(crc) + ")");
  // The content is what the writer wrote; what follows catches writer bugs and crafted files.
  if (flags != 0 && !newer_minor) throw bad("malformed header: unknown flags " + hex32(flags));
  if (header_len < kPreamble || header_len > body_len)
    throw bad("malformed header: header length " + std::to_string(header_len) + " out of range");
  parse_header(static_cast<size_t>(header_len), n_arrays, body_len);
  check_payloads(static_cast<size_t>(header_len), body_len);
  if (!expected_kind.empty() && kind != expected_kind)
    throw bad("is a " + kind + " file, need a " + expected_kind + " file");
}

void File::Impl::parse_header(size_t header_len, uint32_t n_arrays, size_t body_len) {
  const bool newer_minor = minor > kMinor;
  Cursor h(data, kPreamble, header_len, path, "header");
  kind = h.str(h.uint(2, "kind length"), "kind");
  if (!valid_kind(kind)) h.fail("invalid file kind");

  size_t meta_len = h.uint(4, "metadata length");
  std::string text = h.str(meta_len, "metadata");
  if (!text.empty() && text.back() != '\n') h.fail("metadata does not end with a line break");
  std::set<std::string> keys;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = text.find('\n', begin);
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    size_t eq = line.find('=');
    if (eq == std::string::npos) h.fail("metadata line without '='");
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (!valid_name(key)) h.fail("invalid metadata key");
    if (value.find('\0') != std::string::npos || value.find('\r') != std::string::npos)
      h.fail("metadata value of '" + key + "' has control characters");
    if (!keys.insert(key).second) h.fail("duplicate metadata key '" + key + "'");
    meta.emplace_back(std::move(key), std::move(value));
  }

  // Smallest entry: length, name length + 1 char, dtype, rank, offset, nbytes, column count.
  constexpr size_t kMinEntry = 4 + 2 + 1 + 1 + 1 + 8 + 8 + 4;
  if (n_arrays > h.left() / kMinEntry)
    throw file_error(path, "malformed directory: " + std::to_string(n_arrays) +
                               " arrays cannot fit in the header");
  std::set<std::string> names;
  for (uint32_t i = 0; i < n_arrays; ++i) {
    const std::string where = "directory entry " + std::to_string(i);
    size_t start = h.pos();
    size_t entry_len = h.uint(4, (where + " length").c_str());
    if (entry_len < kMinEntry || entry_len - 4 > h.left())
      throw file_error(path, "malformed directory: entry " + std::to_string(i) + " length out of range");
    Cursor e(data, start + 4, start + entry_len, path, where);
    ArrayInfo a;
    a.name = e.str(e.uint(2, "name length"), "name");
    if (!valid_name(a.name)) e.fail("invalid array name");
    if (!names.insert(a.name).second) e.fail("duplicate array '" + a.name + "'");
    uint8_t dt = static_cast<uint8_t>(e.uint(1, "dtype"));
    if (!valid_dtype(dt)) e.fail("array '" + a.name + "' has unknown dtype " + std::to_string(dt));
    a.dtype = static_cast<DType>(dt);
    unsigned rank = static_cast<unsigned>(e.uint(1, "rank"));
    if (rank > kMaxRank) e.fail("array '" + a.name + "' has rank " + std::to_string(rank));
    uint64_t elements = 1;
    bool zero = false;
    for (unsigned k = 0; k < rank; ++k) {
      uint64_t d = e.uint(8, "shape");
      if (d > uint64_t(INT64_MAX)) e.fail("array '" + a.name + "' has a negative dimension");
      a.shape.push_back(static_cast<int64_t>(d));
      // Saturate at body_len + 1 (can never fit), which keeps the product overflow-free.
      if (d == 0)
        zero = true;
      else
        elements = elements > (body_len + 1) / d ? body_len + 1 : std::min<uint64_t>(elements * d, body_len + 1);
    }
    if (zero) elements = 0;
    a.offset = e.uint(8, "offset");
    a.nbytes = e.uint(8, "byte count");
    if (elements > body_len || a.nbytes != elements * dtype_size(a.dtype))
      e.fail("array '" + a.name + "' has " + std::to_string(a.nbytes) + " bytes, shape " +
             shape_text(a.shape) + " of " + dtype_name(a.dtype) + " needs another size");
    uint64_t ncols = e.uint(4, "column count");
    if (ncols != 0 && (rank == 0 || ncols != static_cast<uint64_t>(a.shape.back())))
      e.fail("array '" + a.name + "' has " + std::to_string(ncols) + " column names for shape " +
             shape_text(a.shape));
    for (uint64_t c = 0; c < ncols; ++c) {
      std::string col = e.str(e.uint(2, "column name length"), "column name");
      if (!valid_column(col)) e.fail("array '" + a.name + "' has an invalid column name");
      a.columns.push_back(std::move(col));
    }
    if (e.left() != 0 && !newer_minor) e.fail(std::to_string(e.left()) + " leftover bytes");
    h.skip(entry_len - 4);
    arrays.push_back(std::move(a));
  }
  if (h.left() != 0 && !newer_minor) h.fail(std::to_string(h.left()) + " leftover bytes after the directory");
}

void File::Impl::check_payloads(size_t header_len, size_t body_len) {
  const bool newer_minor = minor > kMinor;
  uint64_t prev_end = header_len;
  std::string prev = "the header";
  auto zero_run = [&](uint64_t from, uint64_t to) {
    for (uint64_t i = from; i < to; ++i)
      if (data[i] != 0) return false;
    return true;
  };
  for (const ArrayInfo& a : arrays) {
    const std::string what = "payload of array '" + a.name + "'";
    if (a.offset % kAlign != 0) throw file_error(path, what + " is not 64-byte aligned");
    if (a.offset < align_up(header_len) || a.offset > body_len || a.nbytes > body_len - a.offset)
      throw file_error(path, what + " out of bounds (bytes " + std::to_string(a.offset) + "+" +
                                 std::to_string(a.nbytes) + ", payload area " +
                                 std::to_string(align_up(header_len)) + ".." + std::to_string(body_len) + ")");
    if (a.offset < prev_end) throw file_error(path, what + " overlaps " + prev);
    if (!newer_minor && (a.offset != align_up(prev_end) || !zero_run(prev_end, a.offset)))
      throw file_error(path, "malformed layout: unexpected bytes before " + what);
    prev_end = a.offset + a.nbytes;
    prev = "array '" + a.name + "'";
  }
  if (!newer_minor && (body_len != align_up(prev_end) || !zero_run(prev_end, body_len)))
    throw file_error(path, "malformed layout: unexpected bytes before the trailer");
}

File::File() : impl_(std::make_unique<Impl>()) {}
File::File(File&&) noexcept = default;
File& File::operator=(File&&) noexcept = default;
File::~File() = default;

File File::from_bytes(std::vector<uint8_t> bytes, const std::string& name, const std::string& expected_kind) {
  File f;
  f.impl_->path = name;
  f.impl_->adopt_copy(bytes.data(), bytes.size());
  f.impl_->validate(expected_kind);
  return f;
}

namespace {

std::vector<uint8_t> read_all(int fd, const std::string& path) {
  std::vector<uint8_t> buf;
  size_t len = 0;
  buf.resize(size_t(1) << 16);
  while (true) {
    if (len == buf.size()) buf.resize(buf.size() * 2);
    ssize_t r = ::read(fd, buf.data() + len, buf.size() - len);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw file_error(path, std::string("cannot read: ") + std::strerror(errno));
    if (r == 0) break;
    len += static_cast<size_t>(r);
  }
  buf.resize(len);
  return buf;
}

}  // namespace

File File::open(const std::string& path, const std::string& expected_kind) {
  File f;
  Impl& im = *f.impl_;
  im.path = path;
  if (path == "-") {
    std::vector<uint8_t> buf = read_all(0, path);
    im.adopt_copy(buf.data(), buf.size());
    im.validate(expected_kind);
    return f;
  }
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw file_error(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0) {
    int e = errno;
    ::close(fd);
    throw file_error(path, std::string("cannot stat: ") + std::strerror(e));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw file_error(path, "is a directory, not a throwkit file");
  }
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    im.map_len = static_cast<size_t>(st.st_size);
    void* m = ::mmap(nullptr, im.map_len, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    int e = errno;
    ::close(fd);
    if (m == MAP_FAILED) throw file_error(path, std::string("cannot map: ") + std::strerror(e));
    im.map = m;
    im.data = static_cast<const uint8_t*>(m);
    im.size = im.map_len;
  } else {
    // Pipes, process substitution, character devices and empty files: read into memory.
    std::vector<uint8_t> buf;
    try {
      buf = read_all(fd, path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
    im.adopt_copy(buf.data(), buf.size());
  }
  im.validate(expected_kind);
  return f;
}

const std::string& File::path() const { return impl_->path; }
const std::string& File::kind() const { return impl_->kind; }
uint64_t File::size() const { return impl_->size; }
uint32_t File::checksum() const { return impl_->crc; }
uint16_t File::major() const { return impl_->major; }
uint16_t File::minor() const { return impl_->minor; }
const std::vector<std::pair<std::string, std::string>>& File::metadata() const { return impl_->meta; }

std::optional<std::string> File::meta(const std::string& key) const {
  for (const auto& kv : impl_->meta)
    if (kv.first == key) return kv.second;
  return std::nullopt;
}

std::string File::meta_required(const std::string& key) const {
  auto v = meta(key);
  if (!v) throw file_error(impl_->path, "missing metadata key '" + key + "'");
  return *v;
}

double File::meta_double(const std::string& key) const {
  std::string text = meta_required(key);
  double v = 0;
  if (!parse_finite(text, v))
    throw file_error(impl_->path, "metadata key '" + key + "': '" + text + "' is not a finite number");
  return v;
}

const std::vector<ArrayInfo>& File::arrays() const { return impl_->arrays; }

const ArrayInfo* File::find(const std::string& name) const {
  for (const auto& a : impl_->arrays)
    if (a.name == name) return &a;
  return nullptr;
}

const ArrayInfo& File::require(const std::string& name, DType dtype, int rank) const {
  const ArrayInfo* a = find(name);
  if (!a) {
    std::string have;
    for (const auto& x : impl_->arrays) have += (have.empty() ? "" : ", ") + x.name;
    throw file_error(impl_->path, "missing array '" + name + "' (" +
                                      (have.empty() ? std::string("file has no arrays") : "has: " + have) + ")");
  }
  if (a->dtype != dtype)
    throw file_error(impl_->path, "array '" + name + "' is " + dtype_name(a->dtype) + ", need " + dtype_name(dtype));
  if (rank >= 0 && static_cast<int>(a->shape.size()) != rank)
    throw file_error(impl_->path, "array '" + name + "' has rank " + std::to_string(a->shape.size()) +
                                      ", need " + std::to_string(rank));
  return *a;
}

const uint8_t* File::payload(const ArrayInfo& a) const { return impl_->data + a.offset; }

}  // namespace throwkit::tkb

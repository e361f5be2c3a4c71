#include "throwkit/io/atomic_file.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <mutex>
#include <random>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include "throwkit/core/error.hpp"
#include "throwkit/core/interrupt.hpp"
#include "throwkit/io/output_set.hpp"

namespace throwkit {

namespace {

constexpr size_t kBuffer = size_t(1) << 20;  // [bytes] batch small sink calls into big writes

std::string folder_of(const std::string& path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

void write_all(int fd, const uint8_t* p, size_t n, const std::string& path) {
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw internal_error(path + ": cannot write: " + std::strerror(errno));
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
}

void write_stdout(const std::function<void(const ByteSink&)>& produce) {
  ByteSink sink = [](const uint8_t* p, size_t n) {
    if (n && std::fwrite(p, 1, n, stdout) != n) {
      if (errno == EPIPE) throw stdout_closed();
      throw internal_error(std::string("-: cannot write to standard output: ") + std::strerror(errno));
    }
  };
  produce(sink);
  if (std::fflush(stdout) != 0) {
    if (errno == EPIPE) throw stdout_closed();
    throw internal_error(std::string("-: cannot write to standard output: ") + std::strerror(errno));
  }
}

// ---- the temp name scheme: NAME.tmp.HOST.PID.RANDOM in the output's folder ----------------

constexpr size_t kRandomDigits = 12;  // characters of the random part (here 48 bits in hexadecimal)
constexpr size_t kHostMax = 32;       // characters of the host's name kept
constexpr time_t kStaleAge = 3600;    // [s] a stale temp is older than this

// This host's name up to its first dot, kept to [A-Za-z0-9_-] so the name parses back.
const std::string& host_label() {
  static const std::string host = [] {
    char buf[256] = {0};
    if (::gethostname(buf, sizeof buf - 1) != 0) buf[0] = 0;
    std::string h;
    for (const char* c = buf; *c && *c != '.' && h.size() < kHostMax; ++c) {
      const unsigned char u = static_cast<unsigned char>(*c);
      h += (std::isalnum(u) || u == '-' || u == '_') && u < 0x80 ? *c : '_';
    }
    return h.empty() ? std::string("host") : h;
  }();
  return host;
}

uint64_t system_random() {
  uint64_t r = 0;
  if (::getrandom(&r, sizeof r, 0) == static_cast<ssize_t>(sizeof r)) return r;
  static std::mutex m;
  static std::random_device dev;
  std::lock_guard<std::mutex> lock(m);
  return (static_cast<uint64_t>(dev()) << 32) ^ dev();
}

std::atomic<uint64_t (*)()> g_random{nullptr};

uint64_t next_random() {
  uint64_t (*source)() = g_random.load();
  return source ? source() : system_random();
}

size_t name_max(const std::string& folder) {
  const long n = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  return n > 0 ? static_cast<size_t>(n) : size_t(NAME_MAX);
}

std::string hex(uint64_t v, size_t digits) {
  std::string s(digits, '0');
  for (size_t i = digits; i-- > 0; v >>= 4) s[i] = "0123456789abcdef"[v & 15];
  return s;
}

// True when NAME ends with ".tmp.HOST.PID.RANDOM" for this host (RANDOM: 12 letters or digits); sets the PID.
bool is_own_host_temp(const std::string& name, pid_t& pid) {
  if (name.size() < kRandomDigits + 3) return false;
  const size_t rnd = name.size() - kRandomDigits;
  if (name[rnd - 1] != '.') return false;
  for (size_t i = rnd; i < name.size(); ++i)  // hexadecimal here, letters and digits from mktemp (scripts)
    if (!std::isalnum(static_cast<unsigned char>(name[i])) || static_cast<unsigned char>(name[i]) >= 0x80) return false;
  const size_t dot = name.rfind('.', rnd - 2);
  if (dot == std::string::npos || dot + 1 >= rnd - 1 || rnd - 1 - (dot + 1) > 10) return false;
  long long p = 0;
  for (size_t i = dot + 1; i < rnd - 1; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
    p = p * 10 + (name[i] - '0');
  }
  const std::string tail = ".tmp." + host_label();
  if (dot < tail.size() || name.compare(dot - tail.size(), tail.size(), tail) != 0) return false;
  if (p <= 0 || p > std::numeric_limits<pid_t>::max()) return false;
  pid = static_cast<pid_t>(p);
  return true;
}

// Owns the temp file until hand_to_set(); the destructor removes it on any failure path before.
class TempFile {
 public:
  explicit TempFile(const std::string& path) : path_(path) {
    interrupt::install_handlers();
    remove_stale_temps(folder_of(path_));
    for (int attempt = 0;; ++attempt) {
      tmp_ = temp_path_for(path_, next_random());
      slot_ = interrupt::register_temp(tmp_);  // before creating it, so no window is uncovered
      // O_EXCL: never an existing file; O_NOFOLLOW: never through a link planted at the name.
      fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (fd_ >= 0) break;
      const int e = errno;
      interrupt::unregister_temp(slot_);
      slot_ = -1;
      if ((e == EEXIST || e == ELOOP) && attempt < 100) continue;  // someone's file: draw another name
      throw internal_error(path_ + ": cannot create " + tmp_ + ": " + std::strerror(e));
    }
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (handed_) return;  // the set renames or removes it
    ::unlink(tmp_.c_str());
    interrupt::unregister_temp(slot_);
  }

  void write(const uint8_t* p, size_t n) { write_all(fd_, p, n, path_); }

  //! Completes the file (fsync, close) and hands it to the open OutputSet, which renames it.
  void hand_to_set() {
    if (::fsync(fd_) != 0) fail("cannot fsync");
    int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot close");
    OutputSet::current()->adopt(tmp_, path_, slot_);
    handed_ = true;
  }

 private:
  [[noreturn]] void fail(const char* what) {
    throw internal_error(path_ + ": " + what + ": " + std::strerror(errno));
  }
  std::string path_, tmp_;
  int fd_ = -1;
  int slot_ = -1;
  bool handed_ = false;
};

// Where the bytes go: a symlink is followed (its target is replaced atomically and the link
// stays); a path that exists and is not a regular file (a device such as /dev/null, a FIFO)
// is written in place, since renaming over it would replace it with a regular file.
struct Destination {
  std::string path;
  bool in_place = false;
};

Destination destination(const std::string& path) {
  Destination d{path, false};
  struct stat st;
  // Follow the chain of links by hand: weakly_canonical would stop at a dangling link, and the
  // rename would then replace the link itself. A link's relative target is relative to its folder.
  for (int hops = 0; hops < 40 && ::lstat(d.path.c_str(), &st) == 0 && S_ISLNK(st.st_mode); ++hops) {
    std::error_code ec;
    const std::filesystem::path link(d.path), target = std::filesystem::read_symlink(link, ec);
    if (ec) break;
    d.path = (target.is_absolute() ? target : link.parent_path() / target).lexically_normal().string();
  }
  if (::stat(d.path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw internal_error(path + ": is a folder, not a file");
    d.in_place = !S_ISREG(st.st_mode);
  }
  return d;
}

void write_in_place(const std::string& path, const std::function<void(const ByteSink&)>& produce) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw internal_error(path + ": cannot open for writing: " + std::strerror(errno));
  ByteSink sink = [&](const uint8_t* p, size_t n) { write_all(fd, p, n, path); };
  try {
    produce(sink);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw internal_error(path + ": cannot close: " + std::strerror(errno));
}

}  // namespace

std::string temp_path_for(const std::string& path, uint64_t random) {
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string suffix =
      ".tmp." + host_label() + "." + std::to_string(::getpid()) + "." + hex(random, kRandomDigits);
  const size_t max = name_max(folder_of(path));
  if (name.size() + suffix.size() > max) {
    size_t keep = max > suffix.size() ? max - suffix.size() : 0;
    // cut at a character boundary: never inside a UTF-8 sequence
    while (keep > 0 && keep < name.size() && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80) --keep;
    name.resize(std::min(keep, name.size()));
  }
  return dir + name + suffix;
}

int remove_stale_temps(const std::string& folder) {
  DIR* d = ::opendir(folder.c_str());
  if (!d) return 0;
  const int fd = ::dirfd(d);
  const time_t now = ::time(nullptr);
  int removed = 0;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    pid_t pid = 0;
    if (!is_own_host_temp(name, pid) || pid == ::getpid()) continue;
    struct stat st;
    if (::fstatat(fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode)) continue;
    if (now - st.st_mtime <= kStaleAge) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to signal): keep
    if (::unlinkat(fd, name.c_str(), 0) == 0) ++removed;
  }
  ::closedir(d);
  return removed;
}

namespace detail {
void set_temp_random_source(uint64_t (*source)()) { g_random.store(source); }
}  // namespace detail

void require_writable_folder(const std::string& path) {
  if (path == "-") return;
  if (path.empty()) throw internal_error("cannot write a file with an empty name");
  const Destination d = destination(path);
  if (d.in_place) {
    if (::access(d.path.c_str(), W_OK) != 0) throw internal_error(path + ": cannot write: " + std::strerror(errno));
    return;
  }
  if (::access(folder_of(d.path).c_str(), W_OK | X_OK) != 0)
    throw internal_error(path + ": cannot create: " + std::strerror(errno));
}

void write_file_atomic(const std::string& path, const std::function<void(const ByteSink&)>& produce) {
  if (path.empty()) throw internal_error("cannot write a file with an empty name");
  if (path == "-") return write_stdout(produce);
  const Destination d = destination(path);
  if (d.in_place) return write_in_place(d.path, produce);
  OutputSet local;  // joins the run's set when one is open: then the rename waits for its commit()
  {
    TempFile tmp(d.path);
    std::vector<uint8_t> buf;
    buf.reserve(kBuffer);
    ByteSink sink = [&](const uint8_t* p, size_t n) {
      if (buf.size() + n > kBuffer) {
        tmp.write(buf.data(), buf.size());
        buf.clear();
        if (n >= kBuffer) return tmp.write(p, n);
      }
      buf.insert(buf.end(), p, p + n);
    };
    produce(sink);
    tmp.write(buf.data(), buf.size());
    tmp.hand_to_set();
  }
  local.commit();
}

}  // namespace throwkit

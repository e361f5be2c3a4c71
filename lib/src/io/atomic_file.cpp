#include "throwkit/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "throwkit/core/error.hpp"
#include "throwkit/core/interrupt.hpp"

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

// Owns the temp file until commit(); the destructor removes it on any failure path.
class TempFile {
 public:
  explicit TempFile(const std::string& path)
      : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())) {
    interrupt::install_handlers();
    slot_ = interrupt::register_temp(tmp_);  // before creating it, so no window is uncovered
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      int e = errno;
      interrupt::unregister_temp(slot_);
      throw internal_error(path_ + ": cannot create " + tmp_ + ": " + std::strerror(e));
    }
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(tmp_.c_str());
    interrupt::unregister_temp(slot_);
  }

  void write(const uint8_t* p, size_t n) { write_all(fd_, p, n, path_); }

  void commit() {
    if (::fsync(fd_) != 0) fail("cannot fsync");
    int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot close");
    if (::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename temp file into place");
    committed_ = true;
    // Make the rename itself durable; file systems that cannot fsync a folder are not an error.
    int dir = ::open(folder_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  }

 private:
  [[noreturn]] void fail(const char* what) {
    throw internal_error(path_ + ": " + what + ": " + std::strerror(errno));
  }
  std::string path_, tmp_;
  int fd_ = -1;
  int slot_ = -1;
  bool committed_ = false;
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
  tmp.commit();
}

}  // namespace throwkit

#include "throwkit/io/output_set.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include "throwkit/core/error.hpp"
#include "throwkit/core/interrupt.hpp"

namespace throwkit {

namespace {

thread_local OutputSet* g_current = nullptr;

std::string folder_of(const std::string& path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// Makes a rename durable; file systems that cannot fsync a folder are not an error.
void fsync_folder(const std::string& folder) {
  int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

OutputSet::OutputSet() {
  if (g_current) {
    joined_ = true;
    return;
  }
  g_current = this;
}

OutputSet::~OutputSet() {
  if (joined_) return;
  for (const Held& h : held_) {
    ::unlink(h.tmp.c_str());
    interrupt::unregister_temp(h.slot);
  }
  g_current = nullptr;
}

OutputSet* OutputSet::current() { return g_current; }

void OutputSet::adopt(const std::string& tmp, const std::string& path, int interrupt_slot) {
  (joined_ ? g_current : this)->held_.push_back(Held{tmp, path, interrupt_slot});
}

void OutputSet::commit() {
  if (joined_) return;
  std::vector<Held> held;
  held.swap(held_);
  for (size_t i = 0; i < held.size(); ++i) {
    if (::rename(held[i].tmp.c_str(), held[i].path.c_str()) != 0) {
      const int e = errno;
      for (size_t k = 0; k < held.size(); ++k) {
        ::unlink((k < i ? held[k].path : held[k].tmp).c_str());
        interrupt::unregister_temp(held[k].slot);
      }
      throw internal_error(held[i].path + ": cannot rename temp file into place: " + std::strerror(e));
    }
    interrupt::unregister_temp(held[i].slot);
  }
  std::string last;
  for (const Held& h : held) {
    const std::string folder = folder_of(h.path);
    if (folder != last) fsync_folder(folder);
    last = folder;
  }
}

}  // namespace throwkit

// Atomic file output shared by every writer (.tkb, .npy, CSV): a reader of PATH sees either
// the old file or the complete new one, never a partial file, even after Ctrl-C.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace throwkit {

//! Receives the next bytes of the file being written.
using ByteSink = std::function<void(const uint8_t* data, size_t n)>;

//! Collects text (CSV lines) and hands it to a ByteSink in large pieces; call flush() at the end.
class TextOut {
 public:
  explicit TextOut(const ByteSink& sink) : sink_(sink) { buf_.reserve(kFlush + 256); }
  void text(const char* s, size_t n) {
    buf_.append(s, n);
    if (buf_.size() >= kFlush) flush();
  }
  void text(const std::string& s) { text(s.data(), s.size()); }
  void flush() {
    sink_(reinterpret_cast<const uint8_t*>(buf_.data()), buf_.size());
    buf_.clear();
  }

 private:
  static constexpr size_t kFlush = size_t(1) << 20;  //!< [bytes]
  const ByteSink& sink_;
  std::string buf_;
};

//! Writes a temp file in PATH's folder, fsyncs it, renames it to PATH and fsyncs the folder.
//! The temp name is NAME.tmp.HOST.PID.RANDOM (temp_path_for), created with O_EXCL|O_NOFOLLOW
//! so a file or link planted at that name is never opened (a new random part is drawn instead).
//! Before creating it, stale temps in the folder are removed (remove_stale_temps).
//! "-" writes to stdout instead. `produce` is called once and emits the content through the sink;
//! if it throws, the temp file is removed and the exception propagates. I/O failures throw
//! internal_error("PATH: what") (exit 4) and leave nothing behind. Installs the interrupt
//! handlers (throwkit/interrupt.hpp) and registers the temp file while it exists.
//! While an OutputSet (io/output_set.hpp) is open on this thread, the complete temp file is
//! handed to it and renamed only at its commit().
void write_file_atomic(const std::string& path, const std::function<void(const ByteSink&)>& produce);

//! For a tool that wants to refuse an output path before doing the work: throws
//! internal_error("PATH: cannot create: reason", exit 4, as write_file_atomic would) when PATH's
//! folder is missing or not writable. "-" (stdout) always passes.
void require_writable_folder(const std::string& path);

//! The temp file name for PATH with the given random part: PATH's folder, then its file name
//! (cut, at a UTF-8 character boundary, so the whole name fits the folder's NAME_MAX), then
//! ".tmp.HOST.PID.RANDOM" (HOST: this host's name up to its first dot, at most 32 characters
//! of [A-Za-z0-9_-]; RANDOM: 12 hexadecimal digits, the low 48 bits of `random`).
std::string temp_path_for(const std::string& path, uint64_t random);

//! Removes the temp files of write_file_atomic in FOLDER that are stale: named by the scheme
//! above (or by the scripts' scripts/temp_file.sh: RANDOM then 12 letters or digits) with this host's name, of a process that no longer exists, regular files last modified
//! over an hour ago. Temps of another host (Slurm shards share folders across nodes), of a live
//! process or younger ones are kept. Returns how many were removed; errors are ignored.
int remove_stale_temps(const std::string& folder);

namespace detail {
//! Tests only: replaces the source of the temp names' random parts (nullptr: the system's).
void set_temp_random_source(uint64_t (*source)());
}  // namespace detail

}  // namespace throwkit

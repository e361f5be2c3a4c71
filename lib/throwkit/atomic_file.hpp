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

//! Writes PATH.tmp.PID in PATH's folder, fsyncs it, renames it to PATH and fsyncs the folder.
//! "-" writes to stdout instead. `produce` is called once and emits the content through the sink;
//! if it throws, the temp file is removed and the exception propagates. I/O failures throw
//! internal_error("PATH: what") (exit 4) and leave nothing behind. Installs the interrupt
//! handlers (throwkit/interrupt.hpp) and registers the temp file while it exists.
void write_file_atomic(const std::string& path, const std::function<void(const ByteSink&)>& produce);

}  // namespace throwkit

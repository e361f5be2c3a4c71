// A run's file outputs committed together (e.g. hedgehog-query's rows and its THROWSET,
// throw-plan's -o, --rows, --samples and --throwset): a reader finds all of the new files or
// none of them, never one without the others, and a failed run leaves no output at its name.
#pragma once

#include <string>
#include <vector>

namespace throwkit {

//! While an OutputSet is open on a thread, every write_file_atomic there (so every .tkb, CSV
//! and .npy writer) completes and fsyncs its temp file but leaves the rename to commit(), which
//! renames them all into place; destroying the set without commit() (an exception, a failed
//! run) removes every temp file it holds, and the old files at the final names stay. Standard
//! output and devices are written in place as they are produced, never held back. A set opened
//! while another is open on the same thread joins the outer one (its commit() does nothing).
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  //! Renames every held temp file to its final name and fsyncs their folders. A rename that
  //! fails throws internal_error("PATH: cannot rename temp file into place: why", exit 4) after
  //! removing the outputs already renamed and the temps not yet renamed (nothing half-committed).
  void commit();

  //! The set open on this thread, or nullptr.
  static OutputSet* current();

  //! Used by write_file_atomic: takes over a complete temp file (registered with the interrupt
  //! handler in `interrupt_slot`) to rename to `path` at commit(); removes it if never committed.
  void adopt(const std::string& tmp, const std::string& path, int interrupt_slot);

 private:
  struct Held {
    std::string tmp, path;
    int slot;
  };
  std::vector<Held> held_;
  bool joined_ = false;  //!< opened inside another set: that one holds and commits the files
};

}  // namespace throwkit

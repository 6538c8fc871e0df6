/// @file
/// Output files that never destroy or corrupt anything: written to an unpredictable
/// temporary in the destination's directory (mkstemp: O_CREAT | O_EXCL), flushed and
/// fsync'ed, then renamed over the destination, and the directory fsync'ed. Before any
/// work the destination is checked: it must be a regular file or not exist (never a
/// device, FIFO, directory or symbolic link), must not be an input of the run, and must
/// differ from every other output of the run. On SIGINT, SIGTERM and SIGHUP the
/// temporaries are removed and the process exits with 128 + the signal number (130, 143,
/// 129); earlier files are left as they were.
#pragma once

#include <cstdio>
#include <string>

#include "rnsim/errors.hpp"

namespace rnsim {

/// An output that cannot be written or would replace something it must not (the CLI's
/// exit code 6). The message names the path and why.
class OutputError : public Error {
 public:
  using Error::Error;
};

/// Registers @p path as an input of this run (plan, URDF, sweep file, shard): no output
/// may replace it (compared by device and inode, so another name for it is caught too).
void protectInput(const std::string& path);

/// A file written atomically to @p path; "-" writes to standard output directly.
class AtomicFile {
 public:
  /// Checks the destination and opens the temporary; throws OutputError.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::FILE* get() { return f_; }
  /// Appends @p text; OutputError at the first failed write (disk full, file too large).
  void write(const std::string& text);
  /// Flushes, fsyncs, closes and renames onto the final path; fsyncs the directory.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  int slot_ = -1;  // in the signal handler's table of temporaries
  bool stdout_ = false;
};

}  // namespace rnsim

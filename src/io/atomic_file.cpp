// Atomic, non-destructive output files (POSIX).
#include "rnsim/io/atomic_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <utility>
#include <vector>

namespace rnsim {

namespace {

// Temporaries the signal handler removes: fixed storage, written before the slot is
// marked used, so the handler only reads complete names (async-signal-safe).
constexpr int kSlots = 32;
char g_temp[kSlots][PATH_MAX];
volatile sig_atomic_t g_used[kSlots];

extern "C" void removeTemporariesAndExit(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i]) ::unlink(g_temp[i]);
  ::_exit(128 + sig);
}

// Installs the handler once, for the signals whose disposition is still the default
// (a host program's own handlers are kept).
void installSignalHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) {
        struct sigaction sa {};
        sa.sa_handler = removeTemporariesAndExit;
        sigemptyset(&sa.sa_mask);
        ::sigaction(sig, &sa, nullptr);
      }
    }
    // past a file-size limit (ulimit -f) a write then fails with EFBIG instead of killing
    // the process with SIGXFSZ, so the error path removes the temporary
    struct sigaction old {};
    if (::sigaction(SIGXFSZ, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) ::signal(SIGXFSZ, SIG_IGN);
  });
}

struct FileId {
  dev_t dev;
  ino_t ino;
};

std::mutex g_mutex;
std::vector<std::pair<FileId, std::string>> g_inputs;  // protected inputs
std::vector<std::string> g_outputs;                    // live outputs, by normalized path
bool g_stdout_taken = false;                           // a live output goes to standard output

std::string normalized(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  const std::filesystem::path dir = std::filesystem::weakly_canonical(p.parent_path(), ec);
  return (dir / p.filename()).string();
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw OutputError(path + ": cannot write output: " + why);
}

// The destination may not exist, or be a regular file that is no input of the run.
void checkDestination(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) refuse(path, std::strerror(errno));
    return;
  }
  if (S_ISDIR(st.st_mode)) refuse(path, "it is a directory (give a file name)");
  if (S_ISLNK(st.st_mode)) refuse(path, "it is a symbolic link (give the real path, or remove the link)");
  if (!S_ISREG(st.st_mode))
    refuse(path, "it is not a regular file (a device, FIFO or socket is never replaced; use -o - for standard output)");
  for (const auto& [id, name] : g_inputs)
    if (id.dev == st.st_dev && id.ino == st.st_ino) refuse(path, "it is an input of this run ('" + name + "')");
}

int takeSlot(const std::string& tmp) {
  if (tmp.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i)
    if (!g_used[i]) {
      std::memcpy(g_temp[i], tmp.c_str(), tmp.size() + 1);
      g_used[i] = 1;
      return i;
    }
  return -1;  // more live outputs than slots: still atomic, only not removed on a signal
}

}  // namespace

void protectInput(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // a missing input fails where it is read
  std::lock_guard<std::mutex> lock(g_mutex);
  g_inputs.push_back({FileId{st.st_dev, st.st_ino}, path});
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    std::lock_guard<std::mutex> lock(g_mutex);  // one output of the run may go to standard output
    if (g_stdout_taken) refuse("-", "another output of this run already goes to standard output");
    g_stdout_taken = stdout_ = true;
    f_ = stdout;
    return;
  }
  if (path_.empty()) refuse(path_, "empty file name");
  std::lock_guard<std::mutex> lock(g_mutex);
  checkDestination(path_);
  const std::string norm = normalized(path_);
  for (const std::string& o : g_outputs)
    if (o == norm) refuse(path_, "another output of this run is written to the same file");
  const std::filesystem::path p(path_);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  std::string tmpl = dir + "/." + p.filename().string() + ".tmp-XXXXXX";
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd < 0) refuse(path_, std::string(std::strerror(errno)) + " (is the directory '" + dir + "' writable?)");
  tmp_ = buf.data();
  f_ = ::fdopen(fd, "wb");
  if (!f_) {
    ::close(fd);
    ::unlink(tmp_.c_str());
    refuse(path_, std::strerror(errno));
  }
  installSignalHandlers();
  slot_ = takeSlot(tmp_);
  g_outputs.push_back(norm);
}

AtomicFile::~AtomicFile() {
  if (stdout_) {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_stdout_taken = false;
    return;
  }
  if (f_) {
    std::fclose(f_);
    ::unlink(tmp_.c_str());
  }
  if (slot_ >= 0) g_used[slot_] = 0;
  std::lock_guard<std::mutex> lock(g_mutex);
  const std::string norm = normalized(path_);
  for (auto it = g_outputs.begin(); it != g_outputs.end(); ++it)
    if (*it == norm) {
      g_outputs.erase(it);
      break;
    }
}

void AtomicFile::write(const std::string& text) {
  if (!f_) throw OutputError(path_ + ": cannot write output: already committed");
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size() || std::ferror(f_))
    throw OutputError(path_ + ": cannot write output: " + std::strerror(errno ? errno : EIO));
}

void AtomicFile::commit() {
  if (!f_) return;
  if (stdout_) {
    if (std::fflush(f_) != 0) throw OutputError("standard output: cannot write: " + std::string(std::strerror(errno)));
    f_ = nullptr;
    return;
  }
  const bool ok = std::fflush(f_) == 0 && !std::ferror(f_) && ::fsync(::fileno(f_)) == 0;
  const int err = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || !closed || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(ok && closed ? errno : err);
    ::unlink(tmp_.c_str());
    if (slot_ >= 0) g_used[slot_] = 0;
    throw OutputError(path_ + ": cannot write output: " + why);
  }
  if (slot_ >= 0) g_used[slot_] = 0;
  const std::filesystem::path p(path_);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {  // the rename survives a crash once the directory is on disk
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace rnsim

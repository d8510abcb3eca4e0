// The output directory of a run, written aside and swapped in whole.
#include "rota/output/output_set.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iterator>
#include <stdexcept>

namespace rota::output {
namespace fs = std::filesystem;
namespace {

// ---- a signal that ends the run removes the new directory first ----------------------------

// The open set's new directory ("" when none), read by the signal handler.
char g_staging[4096];
constexpr int kEndingSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[std::size(kEndingSignals)];
bool g_installed[std::size(kEndingSignals)];

bool is_dot_entry(const char* name) {
  return name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
}

// Removes the files of `path` and then `path`, by system calls only: safe in a signal handler.
// The new directory holds files only (result.json, the tables, the plots).
void remove_flat_directory(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buffer[8192];
    // entries removed while the directory is read may hide others: read it again until clean
    for (int pass = 0; pass < 16; ++pass) {
      bool removed = false;
      ::lseek(fd, 0, SEEK_SET);
      for (ssize_t n; (n = ::getdents64(fd, buffer, sizeof buffer)) > 0;) {
        for (ssize_t at = 0; at < n;) {
          const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + at);
          at += entry->d_reclen;
          if (!is_dot_entry(entry->d_name) && ::unlinkat(fd, entry->d_name, 0) == 0) removed = true;
        }
      }
      if (!removed) break;
    }
    ::close(fd);
  }
  ::rmdir(path);
}

extern "C" void remove_staging_and_end(int signal) {
  if (g_staging[0] != '\0') remove_flat_directory(g_staging);
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  ::sigaction(signal, &fallback, nullptr);
  ::raise(signal);  // delivered on return, with the default action: the run ends as it would have
}

void install_cleanup(const fs::path& staging) {
  const std::string s = staging.string();
  if (s.size() >= sizeof g_staging) return;  // a path this long is not removed on a signal
  std::memcpy(g_staging, s.c_str(), s.size() + 1);
  for (std::size_t i = 0; i < std::size(kEndingSignals); ++i) {
    struct sigaction current {};
    ::sigaction(kEndingSignals[i], nullptr, &current);
    // an ignored signal (nohup) stays ignored, a handler of the command's own stays its own
    g_installed[i] = current.sa_handler == SIG_DFL;
    if (!g_installed[i]) continue;
    struct sigaction action {};
    action.sa_handler = remove_staging_and_end;
    sigemptyset(&action.sa_mask);
    ::sigaction(kEndingSignals[i], &action, &g_previous[i]);
  }
}

void release_cleanup() {
  g_staging[0] = '\0';
  for (std::size_t i = 0; i < std::size(kEndingSignals); ++i) {
    if (!g_installed[i]) continue;
    g_installed[i] = false;
    // a handler the command installed since (optimize's interrupt) stays in place
    struct sigaction current {};
    ::sigaction(kEndingSignals[i], nullptr, &current);
    if (current.sa_handler == remove_staging_and_end) ::sigaction(kEndingSignals[i], &g_previous[i], nullptr);
  }
}

// Blocks the ending signals while alive: the swap of the two directories is not interrupted.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kEndingSignals) sigaddset(&set, s);
    ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t previous_;
};

// ---- the directories --------------------------------------------------------------------

// Empty, or written by a run of rota before: replacing it whole loses no file of the user's.
bool replaceable(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_empty(dir, ec) && !ec) return true;
  return fs::exists(dir / "result.json", ec) || fs::exists(dir / "checkpoint.json", ec);
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

fs::path with_suffix(const fs::path& p, const std::string& suffix) {
  fs::path out = p;
  out += suffix;
  return out;
}

}  // namespace

OutputSet::OutputSet(const fs::path& dir) : target_(dir) {
  std::error_code ec;
  absolute_ = fs::absolute(dir, ec).lexically_normal();
  if (ec) throw std::runtime_error(fmt::format("cannot use the output directory {}: {}", dir.string(), ec.message()));
  if (!absolute_.has_filename()) absolute_ = absolute_.parent_path();  // "out/" is "out"
  if (absolute_ == absolute_.root_path())
    throw std::runtime_error(fmt::format("the output directory {} is the root directory: name a directory of its own",
                                         dir.string()));
  const fs::file_status status = fs::status(absolute_, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status))
      throw std::runtime_error(fmt::format("the output path {} exists and is not a directory", dir.string()));
    if (::access(absolute_.c_str(), W_OK) != 0)
      throw std::runtime_error(
          fmt::format("cannot write into the output directory {}: {}", dir.string(), std::strerror(errno)));
    if (!replaceable(absolute_))
      throw std::runtime_error(fmt::format(
          "the output directory {} holds files of its own (no result.json or checkpoint.json of a rota run): a run "
          "replaces its output directory whole, so name a new or empty directory, or a former output directory",
          dir.string()));
  }
  fs::create_directories(absolute_.parent_path(), ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot create the output directory {}: {}", dir.string(), ec.message()));
  staging_ = with_suffix(absolute_, fmt::format(".tmp-{}", ::getpid()));
  if (fs::exists(staging_, ec)) fs::remove_all(staging_, ec);  // left by an earlier process of this id
  if (::mkdir(staging_.c_str(), 0777) != 0)
    throw std::runtime_error(fmt::format("cannot create the output directory {}: {} (its files are written into {} "
                                         "first)",
                                         dir.string(), std::strerror(errno), staging_.string()));
  install_cleanup(staging_);
}

OutputSet::~OutputSet() {
  if (committed_) return;
  release_cleanup();
  if (!keep_.empty()) {
    spdlog::warn("the run did not finish: its new output directory {} is kept ({}); {} is as it was",
                 staging_.string(), keep_, target_.string());
    return;
  }
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputSet::keep_on_failure(std::string why) {
  keep_ = std::move(why);
  release_cleanup();
}

void OutputSet::commit() {
  sync_directory(staging_);  // the files were synced one by one; now their names
  fs::path old;
  {
    const SignalsHeld held;
    std::error_code ec;
    if (fs::exists(absolute_, ec)) {
      old = with_suffix(absolute_, fmt::format(".old-{}", ::getpid()));
      fs::remove_all(old, ec);
      if (::rename(absolute_.c_str(), old.c_str()) != 0)
        throw std::runtime_error(
            fmt::format("cannot replace the output directory {}: {}", target_.string(), std::strerror(errno)));
    }
    if (::rename(staging_.c_str(), absolute_.c_str()) != 0) {
      const int err = errno;
      if (!old.empty()) ::rename(old.c_str(), absolute_.c_str());
      throw std::runtime_error(
          fmt::format("cannot replace the output directory {}: {}", target_.string(), std::strerror(err)));
    }
    committed_ = true;
    release_cleanup();
  }
  sync_directory(absolute_.parent_path());
  if (!old.empty()) {
    std::error_code ec;
    fs::remove_all(old, ec);
    if (ec) spdlog::warn("the former output directory, renamed {}, could not be removed: {}", old.string(), ec.message());
  }
}

}  // namespace rota::output

#include "femesh/core/atomic_write.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <random>

#include "femesh/core/error.hpp"

namespace femesh {
namespace fs = std::filesystem;

namespace {

fs::path parent_or_cwd(const fs::path& path) {
  fs::path dir = path.parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

fs::path temporary_sibling(const fs::path& path) {
  std::random_device rd;
  const auto tag = std::to_string(::getpid()) + "-" + std::to_string(rd() % 1000000u);
  // Keep the extension last: some writers (VTK) look at it.
  return parent_or_cwd(path) /
         ("." + path.stem().string() + ".tmp-" + tag + path.extension().string());
}

// ---- temporary files removed on SIGINT / SIGTERM / SIGHUP -------------------
//
// An interrupted write used to leave its hidden ".NAME.tmp-PID-N.ext" behind.
// The temporary paths being written live in a fixed table; a handler, put in
// place by the first write where the signal's action is still the default,
// unlinks them (unlink is async-signal-safe), restores the default and
// raises the signal again, so the process ends as it would have.
constexpr int kMaxLiveTemps = 64;
constexpr std::size_t kMaxTempPath = 4096;
char g_live_temps[kMaxLiveTemps][kMaxTempPath];
std::atomic<bool> g_slot_used[kMaxLiveTemps];
std::atomic<bool> g_slot_ready[kMaxLiveTemps];

extern "C" void remove_temps_and_reraise(int signal) {
  for (int i = 0; i < kMaxLiveTemps; ++i) {
    if (g_slot_ready[i].load()) ::unlink(g_live_temps[i]);
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void install_signal_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction current {};
      if (::sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_DFL &&
          (current.sa_flags & SA_SIGINFO) == 0) {
        struct sigaction action {};
        action.sa_handler = remove_temps_and_reraise;
        sigemptyset(&action.sa_mask);
        ::sigaction(s, &action, nullptr);
      }
    }
  });
}

// The table slot holding `temp` for as long as it lives; none if full or too long.
class LiveTemp {
 public:
  explicit LiveTemp(const fs::path& temp) {
    install_signal_cleanup();
    const std::string s = fs::absolute(temp).string();
    if (s.size() >= kMaxTempPath) return;
    for (int i = 0; i < kMaxLiveTemps; ++i) {
      bool expected = false;
      if (g_slot_used[i].compare_exchange_strong(expected, true)) {
        std::memcpy(g_live_temps[i], s.c_str(), s.size() + 1);
        g_slot_ready[i] = true;
        slot_ = i;
        return;
      }
    }
  }
  ~LiveTemp() {
    if (slot_ < 0) return;
    g_slot_ready[slot_] = false;
    g_slot_used[slot_] = false;
  }
  LiveTemp(const LiveTemp&) = delete;
  LiveTemp& operator=(const LiveTemp&) = delete;

 private:
  int slot_ = -1;
};

// Removes temporary siblings of `path` left by a process that no longer runs
// (killed by SIGKILL, or a crash): ".STEM.tmp-PID-N.EXT" whose PID is gone.
void remove_stale_temps(const fs::path& path) {
  const std::string prefix = "." + path.stem().string() + ".tmp-";
  const std::string suffix = path.extension().string();
  std::error_code ec;
  for (fs::directory_iterator it(parent_or_cwd(path), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    const std::string pid_text = rest.substr(0, dash);
    if (pid_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9) {
      continue;
    }
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::error_code remove_ec;
      fs::remove(it->path(), remove_ec);
    }
  }
}

}  // namespace

void check_writable(const fs::path& path) {
  const fs::path dir = parent_or_cwd(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(path.string(), "cannot write: directory " + dir.string() + " does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(path.string(), "cannot write: directory " + dir.string() + " is not writable");
  }
  if (fs::is_directory(path, ec)) {
    throw InputError(path.string(), "cannot write: it is a directory");
  }
}

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  check_writable(path);
  remove_stale_temps(path);
  const fs::path temp = temporary_sibling(path);
  const LiveTemp live(temp);
  try {
    write(temp);
    std::error_code ec;
    if (!fs::exists(temp, ec)) {
      throw InputError(path.string(), "cannot write: the writer produced no file");
    }
    fs::rename(temp, path, ec);
    if (ec) throw InputError(path.string(), "cannot write: " + ec.message());
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  write_atomically(path, [&](const fs::path& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (f == nullptr) {
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    }
    const size_t written = std::fwrite(content.data(), 1, content.size(), f);
    const bool flushed = std::fflush(f) == 0;
    const int saved_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (written != content.size() || !flushed || !closed) {
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(saved_errno));
    }
  });
}

}  // namespace femesh

#include "quadfuzz/trials/trials.hpp"

#include <poll.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>

namespace quadfuzz::trials {
namespace {

bool write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t w = ::write(fd, s.data() + done, s.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    done += static_cast<size_t>(w);
  }
  return true;
}

// A worker: its share of the indices, one line each ({"i", "r"} or {"i", "error"}); never
// returns (no static destructors or atexit handlers of the parent run in it).
[[noreturn]] void work(int fd, size_t n, size_t first, size_t stride, const Trial& fn) {
  int status = 0;
  for (size_t i = first; i < n; i += stride) {
    nlohmann::json line = {{"i", i}};
    try {
      line["r"] = fn(i);
    } catch (const std::exception& e) {
      line["error"] = e.what();
      status = 1;
    }
    if (!write_all(fd, line.dump() + "\n")) _exit(2);
    if (status != 0) break;
  }
  ::close(fd);
  _exit(status);
}

}  // namespace

namespace {

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
};

// Forks k workers, each writing its records to a pipe; on a failure the workers started so
// far stay in `ws` (their pid and fd) and the failure is returned.
std::string start_workers(std::vector<Worker>& ws, size_t n, const Trial& fn) {
  const size_t k = ws.size();
  for (size_t w = 0; w < k; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) return std::string("cannot make a pipe: ") + std::strerror(errno);
    [[maybe_unused]] const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
#ifdef __linux__
      // A worker ends with its parent (a learning run killed mid-batch must not leave
      // workers computing, and holding the run folder's lock, after it).
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) _exit(2);  // the parent died before the line above
#endif
      ::close(fds[0]);
      for (size_t v = 0; v < w; ++v)
        ::close(ws[v].fd);
      work(fds[1], n, w, k, fn);
    }
    ::close(fds[1]);
    if (pid < 0) {
      ::close(fds[0]);
      return std::string("cannot start a worker: ") + std::strerror(errno);
    }
    ws[w].pid = pid;
    ws[w].fd = fds[0];
  }
  return "";
}

// The records as they arrive, by index; errors by index (n: a record without one).
struct Collected {
  explicit Collected(size_t n) : out(n), have(n, false), n(n) {}
  std::vector<nlohmann::json> out;
  std::vector<bool> have;
  std::map<size_t, std::string> errors;
  size_t n;

  void take(const std::string& text) {
    nlohmann::json line = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!line.is_object() || !line.contains("i") || !line["i"].is_number_unsigned()) {
      errors[n] = "a worker sent a malformed record";
      return;
    }
    const size_t i = line["i"].get<size_t>();
    if (i >= n) return;
    if (line.contains("error")) {
      errors[i] = line["error"].is_string() ? line["error"].get<std::string>() : "error";
    } else if (line.contains("r")) {
      out[i] = std::move(line["r"]);
      have[i] = true;
    }
  }
};

// Reads every worker's pipe to its end; a poll failure closes them all and is returned.
std::string read_workers(std::vector<Worker>& ws, Collected& c) {
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<size_t> of;
    for (size_t w = 0; w < ws.size(); ++w)
      if (ws[w].fd >= 0) {
        fds.push_back({ws[w].fd, POLLIN, 0});
        of.push_back(w);
      }
    if (fds.empty()) return "";
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      for (size_t w : of) {
        ::close(ws[w].fd);
        ws[w].fd = -1;
      }
      return std::string("poll: ") + std::strerror(errno);
    }
    for (size_t j = 0; j < fds.size(); ++j) {
      if (fds[j].revents == 0) continue;
      Worker& w = ws[of[j]];
      char chunk[65536];
      const ssize_t got = ::read(w.fd, chunk, sizeof chunk);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        ::close(w.fd);
        w.fd = -1;
        continue;
      }
      w.buffer.append(chunk, static_cast<size_t>(got));
      for (size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
        c.take(w.buffer.substr(0, nl));
        w.buffer.erase(0, nl + 1);
      }
    }
  }
}

// Waits for every worker; the first one that died (killed by a signal, or exited without
// reporting an error), with the trial it was running: its first index without a record.
std::string reap_workers(const std::vector<Worker>& ws, const Collected& c) {
  std::string failure;
  for (size_t w = 0; w < ws.size(); ++w) {
    if (ws[w].pid < 0) continue;
    int status = 0;
    while (::waitpid(ws[w].pid, &status, 0) < 0 && errno == EINTR) {
    }
    const bool died = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 1);
    if (!died || !failure.empty()) continue;
    failure = "worker " + std::to_string(w + 1) +
              (WIFSIGNALED(status) ? " died (signal " + std::to_string(WTERMSIG(status)) + ")"
                                   : " exited with status " + std::to_string(WEXITSTATUS(status)));
    for (size_t i = w; i < c.n; i += ws.size())
      if (!c.have[i]) {
        failure += " running trial " + std::to_string(i) + " (run " + std::to_string(i + 1) + ")";
        break;
      }
  }
  return failure;
}

}  // namespace

int worker_count(int workers) {
  if (workers > 0) return workers;
  const long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  return cores > 0 ? static_cast<int>(cores) : 1;
}

std::vector<nlohmann::json> run_in_workers(size_t n, int workers, const Trial& fn) {
  if (workers <= 1 || n <= 1) {
    std::vector<nlohmann::json> out(n);
    for (size_t i = 0; i < n; ++i)
      out[i] = fn(i);
    return out;
  }
  std::vector<Worker> ws(std::min(static_cast<size_t>(workers), n));
  std::string failure = start_workers(ws, n, fn);
  Collected c(n);
  const std::string read_failure = read_workers(ws, c);
  if (failure.empty()) failure = read_failure;
  const std::string reaped = reap_workers(ws, c);
  if (failure.empty()) failure = reaped;
  if (!c.errors.empty()) {
    const auto& [i, message] = *c.errors.begin();
    throw std::runtime_error(i < n ? message : message + " (index unknown)");
  }
  if (!failure.empty()) throw std::runtime_error(failure);
  for (size_t i = 0; i < n; ++i)
    if (!c.have[i])
      throw std::runtime_error("run " + std::to_string(i + 1) + ": no result from its worker");
  return std::move(c.out);
}

}  // namespace quadfuzz::trials

#include "quadfuzz/learning/run_files.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "quadfuzz/core/text_file.hpp"

namespace quadfuzz::learning {

namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot open " + tmp + " for writing");
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("cannot write");
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("cannot fsync");
  }
  if (::close(fd) != 0) fail("cannot close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename " + tmp);
  const std::string parent = fs::path(path).parent_path().empty()
                                 ? std::string(".")
                                 : fs::path(path).parent_path().string();
  const int dfd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // the rename itself is durable once the folder is
    ::close(dfd);
  }
}

std::string fnv1a_hex(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes)
    h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string checkpoint_checksum(const nlohmann::json& j) {
  nlohmann::json body = j;
  body.erase("checksum");
  return fnv1a_hex(body.dump());
}

nlohmann::json signed_checkpoint(nlohmann::json j) {
  j["checksum"] = checkpoint_checksum(j);
  return j;
}

void write_checkpoint(const std::string& dir, nlohmann::json j, int indent) {
  const std::string path = (fs::path(dir) / "checkpoint.json").string();
  const std::string prev = (fs::path(dir) / "checkpoint.prev.json").string();
  // Killed between the rename and the write, the folder holds only the previous one, which
  // read_checkpoint then uses.
  if (fs::exists(path) && ::rename(path.c_str(), prev.c_str()) != 0)
    throw std::runtime_error(path + ": cannot rename to " + prev + ": " + std::strerror(errno));
  write_file_atomically(path, signed_checkpoint(std::move(j)).dump(indent) + "\n");
}

namespace {

// The checkpoint in `path`, verified; on failure, why, in `why`.
bool read_verified(const std::string& path, nlohmann::json& out, std::string& why) {
  std::string text;
  if (std::string e = core::read_text_file(path, core::kMaxCheckpointBytes, text); !e.empty()) {
    why = e;
    return false;
  }
  try {
    out = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    why = path + ": not a checkpoint (truncated or not JSON: " + e.what() + ")";
    return false;
  }
  if (!out.is_object() || !out.contains("checksum") || !out["checksum"].is_string()) {
    why = path + ": not a checkpoint (no checksum)";
    return false;
  }
  const std::string saved = out["checksum"].get<std::string>();
  if (saved != checkpoint_checksum(out)) {
    why = path + ": checksum " + saved +
          " does not match the content (the file was truncated, corrupted or edited)";
    return false;
  }
  out.erase("checksum");
  return true;
}

}  // namespace

CheckpointFile read_checkpoint(const std::string& dir) {
  const std::string path = (fs::path(dir) / "checkpoint.json").string();
  const std::string prev = (fs::path(dir) / "checkpoint.prev.json").string();
  CheckpointFile out;
  std::string why;
  if (read_verified(path, out.json, why)) {
    out.path = path;
    return out;
  }
  std::string why_prev;
  if (fs::exists(prev) && read_verified(prev, out.json, why_prev)) {
    out.path = prev;
    out.warning = why + "; using the previous checkpoint, " + prev;
    return out;
  }
  throw std::runtime_error(why + (fs::exists(prev) ? "; and " + why_prev : std::string()));
}

bool has_checkpoint(const std::string& dir) {
  return fs::exists(fs::path(dir) / "checkpoint.json") ||
         fs::exists(fs::path(dir) / "checkpoint.prev.json");
}

RunLock::RunLock(const std::string& dir) {
  const std::string path = (fs::path(dir) / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(path + ": cannot open the run's lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder;
    std::ifstream(path) >> holder;
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(dir + ": another run is using this folder (" +
                             (err == EWOULDBLOCK
                                  ? "pid " + (holder.empty() ? "?" : holder) + " holds " + path
                                  : std::string(std::strerror(err))) +
                             ")");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::write(fd_, pid.data(), pid.size());
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

RunLock::RunLock(RunLock&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

}  // namespace quadfuzz::learning

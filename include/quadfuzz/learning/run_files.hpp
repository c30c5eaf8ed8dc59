// The files of a learning run's folder, written so that a crash, a SIGKILL or a second run
// loses nothing (docs/architecture.md §9, docs/reliability.md):
//   - every file is written atomically: the text goes to a temporary file beside the target,
//     is fsync'ed and replaces the target by a rename; the folder is fsync'ed so that the
//     rename itself survives a crash;
//   - a checkpoint carries a checksum of its content, and the one before it is kept as
//     checkpoint.prev.json: a checkpoint truncated, corrupted or edited by hand is detected,
//     named with its path, and the previous good one is used;
//   - a run holds a lock on its folder (an flock on DIR/.lock, released by the kernel when
//     the process ends, however it ends): a second run into the same folder is refused.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace quadfuzz::learning {

/// Writes `text` to `path` atomically. Throws std::runtime_error naming the path and the
/// system's reason.
void write_file_atomically(const std::string& path, const std::string& text);

/// FNV-1a 64 of `bytes` as 16 hex digits: the checksum of a checkpoint, and enough to
/// notice that a run's input file changed between its start and its resumption.
std::string fnv1a_hex(std::string_view bytes);

/// The checksum a checkpoint carries: FNV-1a 64 (16 hex digits) of `j` without its
/// "checksum" key, as nlohmann::json::dump() writes it (which reads back to the same text).
std::string checkpoint_checksum(const nlohmann::json& j);

/// `j` with its "checksum" set: what write_checkpoint writes (tests sign their edits).
nlohmann::json signed_checkpoint(nlohmann::json j);

/// Writes DIR/checkpoint.json (signed, `indent` as json::dump's), after the one before has
/// become DIR/checkpoint.prev.json.
void write_checkpoint(const std::string& dir, nlohmann::json j, int indent = 1);

struct CheckpointFile {
  nlohmann::json json;  // without the checksum key
  std::string path;     // the file it came from
  std::string warning;  // empty, or why checkpoint.json was not used and the previous one was
};

/// The newest good checkpoint of DIR: checkpoint.json if it parses and its checksum holds,
/// else checkpoint.prev.json, with a warning naming checkpoint.json and what is wrong with
/// it. Throws std::runtime_error naming both files if neither is good.
CheckpointFile read_checkpoint(const std::string& dir);

/// Whether DIR holds a checkpoint (either file).
bool has_checkpoint(const std::string& dir);

/// An exclusive lock on a run's folder, held while the object lives. Throws
/// std::runtime_error "DIR: another run is using this folder (...)" if one holds it.
class RunLock {
 public:
  explicit RunLock(const std::string& dir);
  ~RunLock();
  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace quadfuzz::learning

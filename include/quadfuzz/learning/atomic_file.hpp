// Files that are never seen half-written (docs/architecture.md §9: checkpoints are written
// atomically): the text goes to a temporary file beside the target, is fsync'ed, and replaces the
// target by a rename; the folder is fsync'ed so that the rename itself survives a crash.
#pragma once

#include <string>

namespace quadfuzz::learning {

/// Writes `text` to `path` atomically. Throws std::runtime_error naming the path and the
/// system's reason.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace quadfuzz::learning

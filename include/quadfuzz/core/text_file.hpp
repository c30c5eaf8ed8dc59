// Reading a whole text file for a parser, the one way every reader does it: capped (a file
// larger than the cap -- /dev/zero, a log given by mistake -- is refused by name instead of
// filling the memory) and without a UTF-8 byte-order mark (editors on some systems write one;
// every reader accepts it the same way). Host-side set-up code, never the real-time path.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace quadfuzz::core {

/// Caps for the project's files: far above any real one, far below the memory.
inline constexpr size_t kMaxConfigBytes = 1u << 20;        // FLL, TOML: 1 MiB
inline constexpr size_t kMaxDataBytes = 16u << 20;         // a URDF, a starts table: 16 MiB
inline constexpr size_t kMaxCheckpointBytes = 256u << 20;  // a learning checkpoint: 256 MiB

/// Reads `path` into `text` (its BOM removed). Returns "" on success, else the error as
/// "PATH: cannot open for reading" or "PATH: larger than N bytes: ...".
std::string read_text_file(const std::string& path, size_t max_bytes, std::string& text);

/// `text` without a leading UTF-8 byte-order mark (EF BB BF).
inline std::string_view without_bom(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

}  // namespace quadfuzz::core

#include "quadfuzz/core/text_file.hpp"

#include <cstdio>

namespace quadfuzz::core {

std::string read_text_file(const std::string& path, size_t max_bytes, std::string& text) {
  text.clear();
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return path + ": cannot open for reading";
  char buf[1 << 16];
  bool too_large = false;
  for (;;) {
    const size_t n = std::fread(buf, 1, sizeof buf, f);
    if (n == 0) break;
    if (text.size() + n > max_bytes) {
      too_large = true;
      break;
    }
    text.append(buf, n);
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (too_large) {
    text.clear();
    return path + ": larger than " + std::to_string(max_bytes) +
           " bytes: not a file this reader takes";
  }
  if (failed) {
    text.clear();
    return path + ": read error";
  }
  if (without_bom(text).size() != text.size()) text.erase(0, 3);
  return {};
}

}  // namespace quadfuzz::core

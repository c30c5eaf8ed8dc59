#include "data_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace quadfuzz::apps {

std::string data_dir() {
  if (const char* env = std::getenv("QUADFUZZ_DATA_DIR"); env && env[0]) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "share/quadfuzz";  // no /proc: relative to the working directory
  return (exe.parent_path().parent_path() / "share" / "quadfuzz").lexically_normal().string();
}

std::string data_path(const std::string& relative) {
  return data_dir() + "/" + relative;
}

}  // namespace quadfuzz::apps

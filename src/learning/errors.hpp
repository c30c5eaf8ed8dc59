// Inside the learning module: a list of broken conditions as one exception.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace quadfuzz::learning {

/// Throws std::invalid_argument with every error, "; "-separated, unless there is none.
inline void throw_if_any(const std::vector<std::string>& errors) {
  if (errors.empty()) return;
  std::string all;
  for (const std::string& e : errors)
    all += (all.empty() ? "" : "; ") + e;
  throw std::invalid_argument(all);
}

}  // namespace quadfuzz::learning

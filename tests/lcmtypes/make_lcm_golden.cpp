// Writes encoded.hpp's lines (the sample messages' bytes) to stdout:
//   build/default/tests/make_lcm_golden > tests/lcmtypes/data/encoded_golden.txt
#include <cstdio>

#include "encoded.hpp"

int main() {
  std::printf("# sample_messages.hpp encoded (TYPE HEX); written by make_lcm_golden\n");
  for (const auto& [type, hex] : quadfuzz::test::encoded_samples())
    std::printf("%s %s\n", type.c_str(), hex.c_str());
  return 0;
}

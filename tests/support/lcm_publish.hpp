// Encodes and publishes one message on an LCM bus, for the tests.
#pragma once

#include <lcm/lcm.h>

#include <vector>

namespace quadfuzz::test {

/// 0 on success (lcm_publish's answer), < 0 if encoding or publishing failed.
template <class Msg>
int publish(lcm_t* bus, const char* channel, const Msg& m) {
  std::vector<unsigned char> buf(static_cast<size_t>(m.getEncodedSize()));
  const int n = m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return n < 0 ? n : lcm_publish(bus, channel, buf.data(), static_cast<unsigned>(n));
}

}  // namespace quadfuzz::test

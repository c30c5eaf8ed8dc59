// Encodes and publishes one message on an LCM bus, for the tests.
#pragma once

#include <lcm/lcm.h>

#include <quadfuzz/lcmtypes/validate.hpp>

#include <vector>

namespace quadfuzz::test {

/// 0 on success (lcm_publish's answer), < 0 if encoding or publishing failed.
template <class Msg>
int publish(lcm_t* bus, const char* channel, const Msg& m) {
  std::vector<unsigned char> buf;
  const int n = msg::encode(m, buf);
  return n < 0 ? n : lcm_publish(bus, channel, buf.data(), static_cast<unsigned>(n));
}

}  // namespace quadfuzz::test

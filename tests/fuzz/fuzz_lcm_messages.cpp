// Every LCM message decoder (quadfuzz/lcmtypes/validate.hpp: LCM's decode, then the field
// checks). The first byte picks the type; with its high bit clear the type's fingerprint is
// put in front of the rest, so that the fuzzer reaches the fields instead of stopping at the
// fingerprint. A message that decodes is valid: finite, in range -- and encodes back to the
// same bytes.
#include <cstring>
#include <vector>

#include "fuzz_common.hpp"
#include "quadfuzz/lcmtypes/validate.hpp"

namespace {

template <class Msg>
void one(const uint8_t* data, size_t size, bool with_fingerprint) {
  std::vector<uint8_t> buf;
  if (with_fingerprint) {
    const int64_t hash = Msg::getHash();
    for (int i = 7; i >= 0; --i)  // LCM writes the fingerprint big-endian
      buf.push_back(static_cast<uint8_t>(static_cast<uint64_t>(hash) >> (8 * i)));
  }
  buf.insert(buf.end(), data, data + size);
  Msg m;
  const quadfuzz::msg::DecodeResult r =
      quadfuzz::msg::decode(buf.data(), static_cast<int>(buf.size()), m);
  if (!r) return;
  QF_FUZZ_REQUIRE(quadfuzz::msg::validate(m) == nullptr);
  std::vector<uint8_t> again(static_cast<size_t>(m.getEncodedSize()));
  QF_FUZZ_REQUIRE(m.encode(again.data(), 0, static_cast<int>(again.size())) ==
                  static_cast<int>(again.size()));
  QF_FUZZ_REQUIRE(again == buf);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace quadfuzz;
  if (size == 0) return 0;
  const bool fp = (data[0] & 0x80) == 0;
  switch ((data[0] & 0x7f) % 7) {
    case 0:
      one<vision_t>(data + 1, size - 1, fp);
      break;
    case 1:
      one<step_command_t>(data + 1, size - 1, fp);
      break;
    case 2:
      one<joint_targets_t>(data + 1, size - 1, fp);
      break;
    case 3:
      one<joint_state_t>(data + 1, size - 1, fp);
      break;
    case 4:
      one<truth_t>(data + 1, size - 1, fp);
      break;
    case 5:
      one<behavior_t>(data + 1, size - 1, fp);
      break;
    default:
      one<learning_t>(data + 1, size - 1, fp);
      break;
  }
  return 0;
}

// libFuzzer target: the OctoMap reader must answer any bytes with cubes or an InputError,
// whichever encoding they claim. The first byte picks the encoding (odd: .ot, even: .bt; the
// seeds start with "o" or "b"), so one corpus covers both and the mix-ups between them.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tava/core/error.hpp"
#include "tava/map/octomap_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::string format = (data[0] & 1U) != 0 ? "ot" : "bt";
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    tava::parse_octomap(bytes, format, "fuzz." + format);
  } catch (const tava::InputError&) {
  }
  return 0;
}

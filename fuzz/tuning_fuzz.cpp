// libFuzzer target: the tuning reader must answer any bytes with a tuning or an
// InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tava/core/error.hpp"
#include "tava/scenario/tuning.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tava::parse_tuning(text, "fuzz/tuning.yaml");
  } catch (const tava::InputError&) {
  }
  return 0;
}

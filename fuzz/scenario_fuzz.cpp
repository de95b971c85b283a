// libFuzzer target: the scenario reader must answer any bytes with a scenario or an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tava/core/error.hpp"
#include "tava/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tava::parse_scenario(text, "fuzz/scenario.yaml");
  } catch (const tava::InputError&) {
  }
  return 0;
}

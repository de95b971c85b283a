// libFuzzer target: the command-script reader must answer any bytes with a script or an
// InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tava/core/error.hpp"
#include "tava/scenario/command_script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tava::parse_command_script(text, "fuzz/commands.yaml");
  } catch (const tava::InputError&) {
  }
  return 0;
}

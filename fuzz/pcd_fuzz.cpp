// libFuzzer target: the PCD reader must answer any bytes with points or an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tava/core/error.hpp"
#include "tava/map/point_cloud.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    tava::parse_point_cloud(bytes, "pcd", "fuzz.pcd");
  } catch (const tava::InputError&) {
  }
  return 0;
}

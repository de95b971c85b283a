// libFuzzer target: the CSV reader and the study readers on top of it must answer any bytes
// with tables or an InputError. The first byte picks what the rest is read as: a viewpoints
// file, or a trials file against the shipped layout of 30 viewpoints.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "tava/core/error.hpp"
#include "tava/io/csv.hpp"
#include "tava/viewpoint/study_data.hpp"

namespace {

// Five viewpoints with the ids the seed trials use.
const tava::ViewpointTable& known_viewpoints() {
  static const tava::ViewpointTable table = tava::parse_viewpoints(
      tava::parse_csv("id,group,radius_m,elevation_deg,azimuth_deg\n"
                      "v01,front,1.5,11.5,0\nv02,left,1.5,11.5,90\nv03,back,1.5,11.5,180\n"
                      "v04,right,1.5,11.5,-90\nv05,top,1.5,64.2,0\n",
                      "viewpoints.csv"));
  return table;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const tava::CsvTable table = tava::parse_csv(text, "fuzz.csv");
    if (data[0] % 2 == 0) {
      tava::parse_viewpoints(table);
    } else {
      tava::parse_trials(table, known_viewpoints());
    }
  } catch (const tava::InputError&) {
  }
  return 0;
}

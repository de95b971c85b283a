// The viewpoint study's inputs: the viewpoints on the hemisphere around the task and the
// subjects' trials (docs/architecture.md, docs/formats.md "Study data"), read strictly from CSV.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tava {

class CsvTable;

// The viewpoint groups of the study, by where they lie in the task frame (docs/frames.md).
inline constexpr std::string_view kViewpointGroups[] = {"front", "left", "back", "right", "top"};

// One viewpoint, in the task frame: +x along the task heading, z up.
struct Viewpoint {
  std::string id;
  std::string group;       // one of kViewpointGroups
  double radius = 0.0;     // metres from the task point
  double elevation = 0.0;  // radians up from the horizontal plane
  // Radians counter-clockwise from the task heading, exactly as the file gives it (no
  // wrapping): the study clusters angles as numbers, so where the file puts the ±180° seam
  // matters and is the file's choice.
  double azimuth = 0.0;
  int line = 0;  // the file's line, for messages
};

struct ViewpointTable {
  std::string source;  // the file, for messages
  std::vector<Viewpoint> viewpoints;

  // The index of the viewpoint with this id, or nothing.
  std::optional<std::size_t> find(std::string_view id) const;
};

// One trial: a subject doing an affordance's task from one viewpoint.
struct Trial {
  std::string subject;
  std::string affordance;
  std::size_t viewpoint = 0;  // index into ViewpointTable::viewpoints
  double time_s = 0.0;        // completion time, > 0
  int errors = 0;             // error count, >= 0
  int line = 0;               // the file's line, for messages
};

struct TrialTable {
  std::string source;
  std::vector<Trial> trials;  // in file order
};

// Columns `id,group,radius_m,elevation_deg,azimuth_deg` (others are ignored). Throws
// InputError "file:line: column 'x': what" on a missing column, an empty or duplicate id, an
// unknown group, a radius that is not positive, an elevation outside [-90, 90], an azimuth
// outside [-360, 360], or a file without viewpoints.
ViewpointTable parse_viewpoints(const CsvTable& table);
ViewpointTable read_viewpoints(const std::string& path);

// Columns `subject,affordance,viewpoint,time_s,errors` (others are ignored). Throws InputError
// on a missing column, an empty subject or affordance, a viewpoint id not in `viewpoints`, a
// time that is not a positive finite number, an error count that is not a whole number >= 0,
// the same (subject, affordance, viewpoint) twice, or a file without trials.
TrialTable parse_trials(const CsvTable& table, const ViewpointTable& viewpoints);
TrialTable read_trials(const std::string& path, const ViewpointTable& viewpoints);

// The trials as CSV text in the layout parse_trials reads (times with two decimals).
std::string format_trials_csv(const TrialTable& trials, const ViewpointTable& viewpoints);

}  // namespace tava

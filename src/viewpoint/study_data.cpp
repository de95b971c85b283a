#include "tava/viewpoint/study_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <map>
#include <tuple>

#include "tava/core/angles.hpp"
#include "tava/core/error.hpp"
#include "tava/io/csv.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// A name cell: non-empty, without control characters (names end up in reports and pictures).
std::string name_cell(const CsvTable& table, std::size_t row, std::size_t column) {
  const std::string_view text = table.text(row, column);
  if (text.empty()) table.fail(row, column, "must not be empty");
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      table.fail(row, column, "control character in " + quoted(text));
    }
  }
  return std::string(text);
}

// A number cell within [low, high].
double bounded_number(const CsvTable& table, std::size_t row, std::size_t column, double low,
                      double high) {
  const double value = table.number(row, column);
  if (value < low || value > high) {
    table.fail(row, column, fmt::format("must lie in [{}, {}], got {}", low, high, value));
  }
  return value;
}

void require_rows(const CsvTable& table, const char* what) {
  if (table.row_count() == 0) {
    throw InputError(table.source(), table.header_line(),
                     std::string("no ") + what + ": the file has a header but no rows");
  }
}

}  // namespace

std::optional<std::size_t> ViewpointTable::find(std::string_view id) const {
  for (std::size_t index = 0; index < viewpoints.size(); ++index) {
    if (viewpoints[index].id == id) return index;
  }
  return std::nullopt;
}

ViewpointTable parse_viewpoints(const CsvTable& table) {
  const std::size_t id = table.column("id");
  const std::size_t group = table.column("group");
  const std::size_t radius = table.column("radius_m");
  const std::size_t elevation = table.column("elevation_deg");
  const std::size_t azimuth = table.column("azimuth_deg");
  require_rows(table, "viewpoints");

  ViewpointTable result{table.source(), {}};
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    Viewpoint viewpoint;
    viewpoint.line = table.line(row);
    viewpoint.id = name_cell(table, row, id);
    if (const std::optional<std::size_t> earlier = result.find(viewpoint.id)) {
      table.fail(row, id,
                 fmt::format("duplicate viewpoint id {} (first on line {})", quoted(viewpoint.id),
                             result.viewpoints[*earlier].line));
    }
    viewpoint.group = std::string(table.text(row, group));
    if (std::find(std::begin(kViewpointGroups), std::end(kViewpointGroups), viewpoint.group) ==
        std::end(kViewpointGroups)) {
      table.fail(row, group,
                 "unknown group " + quoted(viewpoint.group) +
                     "; the groups are front, left, back, right, top");
    }
    viewpoint.radius = table.number(row, radius);
    if (!(viewpoint.radius > 0.0)) {
      table.fail(row, radius, fmt::format("must be positive, got {}", viewpoint.radius));
    }
    viewpoint.elevation = deg_to_rad(bounded_number(table, row, elevation, -90.0, 90.0));
    viewpoint.azimuth = deg_to_rad(bounded_number(table, row, azimuth, -360.0, 360.0));
    result.viewpoints.push_back(std::move(viewpoint));
  }
  return result;
}

ViewpointTable read_viewpoints(const std::string& path) { return parse_viewpoints(read_csv(path)); }

TrialTable parse_trials(const CsvTable& table, const ViewpointTable& viewpoints) {
  const std::size_t subject = table.column("subject");
  const std::size_t affordance = table.column("affordance");
  const std::size_t viewpoint = table.column("viewpoint");
  const std::size_t time = table.column("time_s");
  const std::size_t errors = table.column("errors");
  require_rows(table, "trials");

  TrialTable result{table.source(), {}};
  result.trials.reserve(table.row_count());
  std::map<std::tuple<std::string, std::string, std::size_t>, int> seen;  // -> line
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    Trial trial;
    trial.line = table.line(row);
    trial.subject = name_cell(table, row, subject);
    trial.affordance = name_cell(table, row, affordance);
    const std::string_view id = table.text(row, viewpoint);
    const std::optional<std::size_t> index = viewpoints.find(id);
    if (!index) {
      table.fail(row, viewpoint,
                 "unknown viewpoint " + quoted(id) + ": not in " + viewpoints.source);
    }
    trial.viewpoint = *index;
    trial.time_s = table.number(row, time);
    if (!(trial.time_s > 0.0)) {
      table.fail(row, time, fmt::format("must be a positive time, got {}", trial.time_s));
    }
    const std::int64_t count = table.integer(row, errors);
    if (count < 0 || count > INT_MAX) {
      table.fail(row, errors, fmt::format("must be a whole number >= 0, got {}", count));
    }
    trial.errors = static_cast<int>(count);
    const auto [where, inserted] =
        seen.try_emplace({trial.subject, trial.affordance, trial.viewpoint}, trial.line);
    if (!inserted) {
      table.fail_row(row, fmt::format("subject {} already has a trial of {} from viewpoint {} "
                                      "(line {})",
                                      quoted(trial.subject), quoted(trial.affordance), quoted(id),
                                      where->second));
    }
    result.trials.push_back(std::move(trial));
  }
  return result;
}

TrialTable read_trials(const std::string& path, const ViewpointTable& viewpoints) {
  return parse_trials(read_csv(path), viewpoints);
}

std::string format_trials_csv(const TrialTable& trials, const ViewpointTable& viewpoints) {
  std::string text = "subject,affordance,viewpoint,time_s,errors\n";
  for (const Trial& trial : trials.trials) {
    text += fmt::format(
        "{},{},{},{:.2f},{}\n", csv_field(trial.subject), csv_field(trial.affordance),
        csv_field(viewpoints.viewpoints.at(trial.viewpoint).id), trial.time_s, trial.errors);
  }
  return text;
}

}  // namespace tava

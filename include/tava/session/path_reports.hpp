// The reports on a waypoint path, composed as every front end composes them: where the tether
// wraps obstacles along it (docs/formats.md, "tava tether contacts") and its formal risk, per
// state and per element ("tava risk eval").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tava/session/checked_path.hpp"
#include "tava/session/loaded_map.hpp"

namespace tava {

struct PathReport {
  nlohmann::json report;
  std::vector<std::string> summary;  // lines for a person
  // Where the contact plan failed ("p.txt:12: waypoint 9: ..."): the report shows how far it
  // got, and the front end then reports the failure (exit 4). None when the plan is whole.
  std::optional<std::string> failure;
};

// The contacts of `path` with at most `max_contacts` at once.
PathReport tether_contacts_of(const LoadedMap& loaded, const CheckedPath& path, int max_contacts);

// The risk of the path in `path_file`: read and checked first (InputError at its line), so a
// malformed file fails before the fields are computed; then its contacts and its risk. The
// risk of a path whose contacts cannot be planned is null; its states up to the failure are
// reported.
PathReport risk_of_path(const LoadedMap& loaded, const std::string& path_file, int max_contacts);

}  // namespace tava

#include "flight_options.hpp"

#include <CLI/CLI.hpp>
#include <map>
#include <string>

namespace tava::cli {

void add_flight_options(CLI::App& command, FlightSettings& options) {
  const std::map<std::string, PrimitiveKind> primitives = {{"position", PrimitiveKind::kPosition},
                                                           {"velocity", PrimitiveKind::kVelocity}};
  command.add_option("--primitive", options.primitive, "motion primitive")
      ->transform(CLI::CheckedTransformer(primitives, CLI::ignore_case));
  command.add_option("--trace", options.trace, "per-tick trace (CSV)");
  command
      .add_option("--localization", options.localization,
                  "localization model: two-ended (catenary through both ends, tension from "
                  "the free-body diagram), catenary (the paper's half-catenary) or straight")
      ->transform(CLI::CheckedTransformer(localization_names(), CLI::ignore_case));
  command
      .add_option("--hover-wander", options.hover_wander,
                  "hover disturbance, per-axis std. dev. in metres")
      ->check(CLI::Range(0.0, 2.0));
  command
      .add_option("--plausibility-margin", options.plausibility_margin,
                  "hold when the estimate leaves the map by more than this, metres")
      ->check(CLI::Range(0.0, 100.0));
  command
      .add_option("--sim-tension", options.sim_tension,
                  "the simulated tether's horizontal tension, newtons")
      ->check(CLI::Range(0.02, 5.0));
  command
      .add_option("--prior-tension", options.prior_tension,
                  "the tension estimate's starting value, newtons")
      ->check(CLI::Range(TensionEstimateConfig{}.min_tension, TensionEstimateConfig{}.max_tension));
  command
      .add_option("--wander-radius", options.wander_radius,
                  "edges the free segment passes this close to, metres, may be wrapped: the "
                  "follower tests them too (0: only the planned contacts)")
      ->check(CLI::Range(0.0, 1.0));
}

}  // namespace tava::cli

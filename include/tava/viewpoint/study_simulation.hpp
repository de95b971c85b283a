// A synthetic viewpoint study (`tava study simulate`): the original trial data are not
// public, so the shipped data are simulated around a latent value per viewpoint shaped after
// the paper's published manifolds (data/viewpoint-study/README.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tava/viewpoint/study_data.hpp"

namespace tava {

// A latent manifold: a value in the paper's units (a subject's standard scores; lower is
// better) over a region of the hemisphere, given by anchor directions. A viewpoint belongs to
// the manifold with the anchor nearest to it by great-circle angle, so the field applies to
// any viewpoint layout.
struct LatentDirection {
  double elevation = 0.0;  // radians, task frame
  double azimuth = 0.0;    // radians
};
struct LatentManifold {
  std::string region;  // where it lies, in words, for documents
  double value = 0.0;
  std::vector<LatentDirection> anchors;
};
struct LatentAffordance {
  std::string affordance;
  std::vector<LatentManifold> manifolds;  // in the paper's rank order
};

// The paper's four affordances and their published manifolds (counts and values exactly as
// published; the regions as the paper describes them, placed on the shipped layout's rows
// and columns — the paper gives no viewpoint coordinates).
std::vector<LatentAffordance> paper_latent_field();

// For each viewpoint, the index of its latent manifold in `affordance.manifolds`.
std::vector<std::size_t> latent_membership(const ViewpointTable& viewpoints,
                                           const LatentAffordance& affordance);

struct StudySimulationConfig {
  double mean_time_s = 45.0;            // a typical subject's time at a viewpoint of value 0
  double speed_spread = 0.25;           // log-normal spread of subjects' speed (own time scale)
  double time_per_unit = 0.15;          // relative time change per unit of performance
  double time_per_unit_spread = 0.2;    // log-normal spread of that across subjects
  double min_time_fraction = 0.25;      // no trial is faster than this share of the subject's time
  double mean_errors = 1.5;             // a typical subject's errors at a viewpoint of value 0
  double error_proneness_spread = 0.3;  // log-normal spread of subjects' error proneness
  double errors_per_unit = 0.5;         // log-rate change of the error count per unit
  double trial_noise = 0.5;             // sd of a trial's performance around the latent value
  double distraction_probability = 0.03;  // chance a trial is distracted (an outlier)
  double distraction_min_factor = 2.0;    // a distracted trial's time is multiplied by a
  double distraction_max_factor = 4.0;    // factor drawn uniformly from [min, max]
};

// Each subject does every affordance's task once from every viewpoint group, from one
// viewpoint of the group (20 trials for 4 affordances and 5 groups, as in the paper), in a
// random order. Viewpoints are block-randomized: each run of as many subjects as the group
// has viewpoints sees every viewpoint of the group once per affordance, so all are valued.
// Subjects are "s01", "s02", ... Deterministic for a seed on every platform: the generator is
// std::mt19937_64 (fully specified) and the distributions are this file's own.
TrialTable simulate_study(const ViewpointTable& viewpoints,
                          const std::vector<LatentAffordance>& latent, int subjects,
                          std::uint64_t seed, const StudySimulationConfig& config = {});

}  // namespace tava

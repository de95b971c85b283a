// The tether's tension from the free-body diagram of the hovering UAV ([Xiao2018loc: the free-body
// diagram for tension]).
//
// Tension is not measured. In hover the thrust F balances the UAV's weight G and the tether's
// pull T, which acts along the tether's tangent at the UAV, back toward the anchor:
//   F n_a = T cos theta,   F n_z = G + T sin theta,
// with theta the sensed elevation, n the thrust axis (the body's up axis), n_a its horizontal
// component away from the anchor and n_z its vertical one. So the horizontal tension is
//   H = T cos theta = G n_a / (n_z - n_a tan theta)   (= G cos beta cos theta / sin(beta - theta)
// for a lean beta above the horizontal in the tether's plane), and the free segment's catenary
// parameter a = H / (rho g) (tava/core/catenary.hpp). The estimate is sensitive to the lean: at
// H = 0.19 N and G = 6 N the thrust leans 1.8 degrees off the vertical, so 0.1 degree of
// attitude error moves H by 5 %. The estimator therefore low-passes H, drops samples it cannot
// trust, and starts from a prior.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>

#include "tava/core/types.hpp"

namespace tava {

// H from one sample: `thrust_axis` in the world frame (need not be unit), the sensed elevation
// and azimuth at the UAV (azimuth: from the anchor toward the UAV), G in newtons. NaN where the
// diagram has no solution: a thrust that does not lean away from the anchor, or one that leans
// less than the tether's tangent (n_z - n_a tan theta <= 0), or non-finite input.
double horizontal_tension_from_lean(const Vec3& thrust_axis, double elevation, double azimuth,
                                    double uav_weight);

struct TensionEstimateConfig {
  double uav_weight =
      6.0;  // N, the UAV's weight G ([Xiao2018loc: the free-body diagram for tension])
  double tether_density = 0.0061;  // kg/m, rho ([Xiao2018loc: the catenary model])
  double prior_tension = 0.19;     // N, H before any sample is trusted (the reel's nominal
                                   // tension; the simulator's default, docs/validation.md)
  double time_constant = 2.0;      // s, of the low-pass on H
  double min_tension = 0.02;       // N: a sample below this is dropped (a lean within the
                                   // attitude noise of the vertical)
  double max_tension = 5.0;        // N: and one above this (an acceleration, not the tether)
  double min_elevation_cos = 0.1;  // a tether within about 6 degrees of the vertical gives no
                                   // sample: its azimuth, and so "away", is noise there
};

class TensionEstimator {
 public:
  // Throws std::invalid_argument unless the weight, density, prior, time constant and bounds
  // are finite and positive with min_tension <= prior_tension <= max_tension.
  explicit TensionEstimator(const TensionEstimateConfig& config = {});

  // One telemetry sample `dt` seconds after the previous one (the first sample's dt only
  // weighs it); returns the estimate of H. Samples that are dropped leave it unchanged.
  double update(const Eigen::Quaterniond& attitude, double elevation, double azimuth, double dt);

  double horizontal_tension() const { return tension_; }  // N
  double catenary_parameter() const;                      // a = H / (rho g), metres
  std::size_t samples_used() const { return samples_used_; }

 private:
  TensionEstimateConfig config_;
  double tension_;
  std::size_t samples_used_ = 0;
};

}  // namespace tava

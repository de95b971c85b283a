#include "tava/tether/tension.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tava/core/catenary.hpp"

namespace tava {

double horizontal_tension_from_lean(const Vec3& thrust_axis, double elevation, double azimuth,
                                    double uav_weight) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!thrust_axis.allFinite() || !std::isfinite(elevation) || !std::isfinite(azimuth) ||
      !std::isfinite(uav_weight)) {
    return kNaN;
  }
  const double away = thrust_axis.x() * std::cos(azimuth) + thrust_axis.y() * std::sin(azimuth);
  const double denominator = thrust_axis.z() - away * std::tan(elevation);
  if (!(away > 0.0) || !(denominator > 0.0)) {
    return kNaN;
  }
  return uav_weight * away / denominator;
}

TensionEstimator::TensionEstimator(const TensionEstimateConfig& config)
    : config_(config), tension_(config.prior_tension) {
  const auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  if (!positive(config.uav_weight) || !positive(config.tether_density) ||
      !positive(config.time_constant) || !positive(config.min_tension) ||
      !positive(config.max_tension) || !positive(config.prior_tension)) {
    throw std::invalid_argument(
        "TensionEstimator: the weight, density, time constant, prior and bounds must be finite "
        "and positive");
  }
  if (!(config.min_tension <= config.prior_tension && config.prior_tension <= config.max_tension)) {
    throw std::invalid_argument(
        "TensionEstimator: the prior tension must lie between min_tension and max_tension");
  }
  if (!(config.min_elevation_cos >= 0.0 && config.min_elevation_cos <= 1.0)) {
    throw std::invalid_argument("TensionEstimator: min_elevation_cos must be in [0, 1]");
  }
}

double TensionEstimator::update(const Eigen::Quaterniond& attitude, double elevation,
                                double azimuth, double dt) {
  if (!std::isfinite(dt) || dt < 0.0 ||
      !(std::abs(std::cos(elevation)) >= config_.min_elevation_cos)) {
    return tension_;
  }
  const Vec3 thrust_axis = attitude.normalized() * Vec3::UnitZ();
  const double sample =
      horizontal_tension_from_lean(thrust_axis, elevation, azimuth, config_.uav_weight);
  if (!(sample >= config_.min_tension && sample <= config_.max_tension)) {
    return tension_;
  }
  // Exponential smoothing; its weight follows the time between samples, so the 20 Hz
  // telemetry and a slower one smooth over the same seconds.
  const double weight = dt / (config_.time_constant + dt);
  tension_ += weight * (sample - tension_);
  ++samples_used_;
  return tension_;
}

double TensionEstimator::catenary_parameter() const {
  return tava::catenary_parameter(tension_, config_.tether_density);
}

}  // namespace tava

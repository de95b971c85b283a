// Functions from a risk element's quantity (metres, radians, a count) to the probability that
// the element causes a failure at a state ([Xiao2020risk: elements to probabilities]). The papers
// name the shapes — proportional for action length, turn, tether length and contacts; a fuzzy
// membership function converted proportionally for distance and visibility — but publish no
// constants, so every parameter here is configuration (config/risk-field.yaml,
// config/risk-paper.yaml).
#pragma once

#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace tava {

// p = clamp(gain · x, 0, cap): a probability that grows linearly with the quantity.
struct ProportionalMapping {
  double gain = 0.0;  // probability per unit of quantity, >= 0 and finite
  double cap = 1.0;   // the largest probability it gives, in [0, 1]

  // The mapping that gives `probability` at quantity `per` ("0.04 per 0.4 m step"), the way the
  // papers quote their magnitudes. `per` must be positive and finite.
  static ProportionalMapping through(double probability, double per, double cap = 1.0);

  bool operator==(const ProportionalMapping&) const = default;
};

// A fuzzy trapezoid membership mu(x) (after Soltani & Fernando 2004, as MATLAB's trapmf with
// corners a <= b <= c <= d): 0 below a, rising linearly to 1 at b, 1 on [b, c], falling linearly
// to 0 at d, 0 above d. It is converted proportionally to a probability:
//   p = base + (peak − base) · mu(x).
// A side may be a shoulder: a = b = −inf keeps mu = 1 for every x <= c (distance: highest risk
// near the obstacle and below), c = d = +inf keeps mu = 1 for every x >= b.
struct TrapezoidMapping {
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  double a = -kInfinity;  // where mu starts rising; both a and b finite, or both −inf
  double b = -kInfinity;  // where mu reaches 1
  double c = kInfinity;   // where mu starts falling; both c and d finite, or both +inf
  double d = kInfinity;   // where mu reaches 0
  double peak = 0.0;      // the probability where mu = 1, in [0, 1]
  double base = 0.0;      // the probability where mu = 0, in [0, 1]

  bool operator==(const TrapezoidMapping&) const = default;
};

// A piecewise-linear table: linear between the points, clamped to the end values outside.
struct TableMapping {
  std::vector<double> x;            // strictly increasing, finite, at least one point
  std::vector<double> probability;  // one per x, each in [0, 1]

  bool operator==(const TableMapping&) const = default;
};

// One of the three shapes, validated when it is made. Evaluating it never allocates.
class ProbabilityMapping {
 public:
  using Shape = std::variant<ProportionalMapping, TrapezoidMapping, TableMapping>;

  ProbabilityMapping();  // always 0: an element that never causes a failure
  // Each throws std::invalid_argument naming the bad field ("trapezoid mapping: peak must be a
  // probability in [0, 1], got 1.5") for probabilities outside [0, 1], NaN, unsorted corners or
  // tables, a negative or non-finite gain.
  ProbabilityMapping(ProportionalMapping shape);  // NOLINT(google-explicit-constructor)
  ProbabilityMapping(TrapezoidMapping shape);     // NOLINT(google-explicit-constructor)
  ProbabilityMapping(TableMapping shape);         // NOLINT(google-explicit-constructor)

  // The probability for `quantity`, in [0, 1]. ±inf is allowed (no obstacle in range gives an
  // infinite distance); NaN throws std::invalid_argument.
  double operator()(double quantity) const;

  const Shape& shape() const { return shape_; }
  // "proportional", "trapezoid" or "table".
  std::string kind() const;

  bool operator==(const ProbabilityMapping&) const = default;

 private:
  Shape shape_;
};

}  // namespace tava

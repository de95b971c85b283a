#include "tava/risk/probability_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tava {
namespace {

std::string number_text(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

[[noreturn]] void reject(const std::string& shape, const std::string& field,
                         const std::string& what, double value) {
  throw std::invalid_argument(shape + " mapping: " + field + " " + what + ", got " +
                              number_text(value));
}

void require_probability(const std::string& shape, const std::string& field, double value) {
  if (!(value >= 0.0 && value <= 1.0)) {  // false for NaN too
    reject(shape, field, "must be a probability in [0, 1]", value);
  }
}

// "field[i]", built by appending (GCC 12 warns falsely on "literal" + std::string&&).
std::string indexed(const char* field, std::size_t index) {
  std::string name(field);
  name += '[';
  name += std::to_string(index);
  name += ']';
  return name;
}

void require_not_nan(const std::string& shape, const std::string& field, double value) {
  if (std::isnan(value)) {
    reject(shape, field, "must be a number", value);
  }
}

void validate(const ProportionalMapping& shape) {
  if (!(shape.gain >= 0.0) || !std::isfinite(shape.gain)) {
    reject("proportional", "gain", "must be finite and >= 0", shape.gain);
  }
  require_probability("proportional", "cap", shape.cap);
}

void validate(const TrapezoidMapping& shape) {
  const std::string name = "trapezoid";
  require_not_nan(name, "a", shape.a);
  require_not_nan(name, "b", shape.b);
  require_not_nan(name, "c", shape.c);
  require_not_nan(name, "d", shape.d);
  if (std::isinf(shape.a) || std::isinf(shape.b)) {
    if (!(shape.a == -TrapezoidMapping::kInfinity && shape.b == -TrapezoidMapping::kInfinity)) {
      reject(name, "a, b", "must both be finite or both -inf (a shoulder)",
             std::isinf(shape.a) ? shape.b : shape.a);
    }
  }
  if (std::isinf(shape.c) || std::isinf(shape.d)) {
    if (!(shape.c == TrapezoidMapping::kInfinity && shape.d == TrapezoidMapping::kInfinity)) {
      reject(name, "c, d", "must both be finite or both +inf (a shoulder)",
             std::isinf(shape.c) ? shape.d : shape.c);
    }
  }
  if (!(shape.a <= shape.b)) {
    reject(name, "b", "must be >= a (" + number_text(shape.a) + ")", shape.b);
  }
  if (!(shape.b <= shape.c)) {
    reject(name, "c", "must be >= b (" + number_text(shape.b) + ")", shape.c);
  }
  if (!(shape.c <= shape.d)) {
    reject(name, "d", "must be >= c (" + number_text(shape.c) + ")", shape.d);
  }
  require_probability(name, "peak", shape.peak);
  require_probability(name, "base", shape.base);
}

void validate(const TableMapping& shape) {
  const std::string name = "table";
  if (shape.x.empty()) {
    throw std::invalid_argument("table mapping: x must hold at least one point");
  }
  if (shape.x.size() != shape.probability.size()) {
    throw std::invalid_argument("table mapping: probability must have one value per x (" +
                                std::to_string(shape.x.size()) + "), got " +
                                std::to_string(shape.probability.size()));
  }
  for (std::size_t i = 0; i < shape.x.size(); ++i) {
    if (!std::isfinite(shape.x[i])) {
      reject(name, indexed("x", i), "must be finite", shape.x[i]);
    }
    if (i > 0 && !(shape.x[i] > shape.x[i - 1])) {
      std::string what = "must be greater than " + indexed("x", i - 1);
      what += " (" + number_text(shape.x[i - 1]) + "); the table must be sorted";
      reject(name, indexed("x", i), what, shape.x[i]);
    }
    require_probability(name, indexed("probability", i), shape.probability[i]);
  }
}

double membership(const TrapezoidMapping& shape, double x) {
  if (x < shape.a || x > shape.d) {
    return 0.0;
  }
  if (x < shape.b) {  // a < x < b, both finite
    return (x - shape.a) / (shape.b - shape.a);
  }
  if (x <= shape.c) {
    return 1.0;
  }
  return (shape.d - x) / (shape.d - shape.c);  // c < x <= d, both finite
}

double evaluate(const ProportionalMapping& shape, double x) {
  if (shape.gain == 0.0 || x <= 0.0) {
    return 0.0;  // also keeps 0 · inf from becoming NaN
  }
  return std::min(shape.cap, shape.gain * x);
}

double evaluate(const TrapezoidMapping& shape, double x) {
  return shape.base + (shape.peak - shape.base) * membership(shape, x);
}

double evaluate(const TableMapping& shape, double x) {
  if (x <= shape.x.front()) {
    return shape.probability.front();
  }
  if (x >= shape.x.back()) {
    return shape.probability.back();
  }
  const auto upper = std::upper_bound(shape.x.begin(), shape.x.end(), x);
  const auto high = static_cast<std::size_t>(upper - shape.x.begin());
  const std::size_t low = high - 1;
  const double t = (x - shape.x[low]) / (shape.x[high] - shape.x[low]);
  return shape.probability[low] + t * (shape.probability[high] - shape.probability[low]);
}

}  // namespace

ProportionalMapping ProportionalMapping::through(double probability, double per, double cap) {
  require_probability("proportional", "probability", probability);
  if (!(per > 0.0) || !std::isfinite(per)) {
    reject("proportional", "per", "must be positive and finite", per);
  }
  return ProportionalMapping{probability / per, cap};
}

ProbabilityMapping::ProbabilityMapping() : shape_(ProportionalMapping{}) {}

ProbabilityMapping::ProbabilityMapping(ProportionalMapping shape) : shape_(shape) {
  validate(shape);
}

ProbabilityMapping::ProbabilityMapping(TrapezoidMapping shape) : shape_(shape) { validate(shape); }

ProbabilityMapping::ProbabilityMapping(TableMapping shape) {
  validate(shape);
  shape_ = std::move(shape);
}

double ProbabilityMapping::operator()(double quantity) const {
  if (std::isnan(quantity)) {
    throw std::invalid_argument(kind() + " mapping: the quantity is NaN");
  }
  const double probability =
      std::visit([quantity](const auto& shape) { return evaluate(shape, quantity); }, shape_);
  // Rounding in the interpolations cannot leave [0, 1] by more than an ulp; clamp it away.
  return std::clamp(probability, 0.0, 1.0);
}

std::string ProbabilityMapping::kind() const {
  switch (shape_.index()) {
    case 0:
      return "proportional";
    case 1:
      return "trapezoid";
    default:
      return "table";
  }
}

}  // namespace tava

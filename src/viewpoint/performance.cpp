#include "tava/viewpoint/performance.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "tava/core/error.hpp"
#include "tava/io/number_text.hpp"

namespace tava {
namespace {

// Mean and sample standard deviation (n - 1) of one subject's times or errors.
struct Spread {
  double mean = 0.0;
  double std = 0.0;
};

template <typename Value>
Spread spread_of(const std::vector<const Trial*>& trials, Value value) {
  double sum = 0.0;
  for (const Trial* trial : trials) sum += value(*trial);
  const double mean = sum / static_cast<double>(trials.size());
  double squares = 0.0;
  for (const Trial* trial : trials) squares += (value(*trial) - mean) * (value(*trial) - mean);
  return {mean, std::sqrt(squares / static_cast<double>(trials.size() - 1))};
}

}  // namespace

std::vector<double> performance_scores(const TrialTable& trials,
                                       const PerformanceWeights& weights) {
  std::map<std::string, std::vector<const Trial*>> by_subject;
  for (const Trial& trial : trials.trials) by_subject[trial.subject].push_back(&trial);

  std::map<std::string, std::pair<Spread, Spread>> spreads;  // subject -> (time, errors)
  for (const auto& [subject, own] : by_subject) {
    const int first_line = own.front()->line;
    if (own.size() < 2) {
      throw InputError(trials.source, first_line,
                       "subject " + quoted(subject) +
                           " has only one trial; scores standardize by each subject's sample "
                           "standard deviation, which needs two");
    }
    const Spread time = spread_of(own, [](const Trial& t) { return t.time_s; });
    const Spread errors =
        spread_of(own, [](const Trial& t) { return static_cast<double>(t.errors); });
    for (const auto& [what, spread] :
         {std::pair{"times", time}, std::pair{"error counts", errors}}) {
      if (!(spread.std > 0.0)) {
        throw InputError(trials.source, first_line,
                         fmt::format("subject {}: all {} {} are equal ({}), so they cannot be "
                                     "standardized; exclude the subject",
                                     quoted(subject), own.size(), what, spread.mean));
      }
    }
    spreads[subject] = {time, errors};
  }

  std::vector<double> scores;
  scores.reserve(trials.trials.size());
  for (const Trial& trial : trials.trials) {
    const auto& [time, errors] = spreads.at(trial.subject);
    scores.push_back(weights.time * (trial.time_s - time.mean) / time.std +
                     weights.errors * (trial.errors - errors.mean) / errors.std);
  }
  return scores;
}

}  // namespace tava

// `tava cluster --samples F.csv`: UPGMA over the numeric columns of any CSV, the inconsistency
// statistics and the flat clusters, in SciPy's conventions (docs/architecture.md).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "cli_common.hpp"
#include "tava/core/error.hpp"
#include "tava/io/csv.hpp"
#include "tava/io/number_text.hpp"
#include "tava/viewpoint/linkage.hpp"

namespace tava::cli {
namespace {

struct ClusterOptions {
  std::string samples;
  double cutoff = 1.15;  // the paper's inconsistency cutoff
  int depth = 2;         // levels of links the inconsistency statistics look at
  std::string metric = "seuclidean";
  std::vector<std::string> columns;  // empty: every all-numeric column
  std::string out;
};

const std::map<std::string, DistanceMetric>& metric_names() {
  static const std::map<std::string, DistanceMetric> kNames = {
      {"seuclidean", DistanceMetric::kStandardizedEuclidean},
      {"euclidean", DistanceMetric::kEuclidean}};
  return kNames;
}

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool all_numbers(const CsvTable& table, std::size_t column) {
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    // nan and inf count as numbers here, so that number() reports them with their line.
    if (!parse_real(table.text(row, column))) return false;
  }
  return true;
}

// The named columns, or else every column whose cells all read as numbers.
std::vector<std::size_t> pick_columns(const CsvTable& table,
                                      const std::vector<std::string>& requested) {
  std::vector<std::size_t> picked;
  if (!requested.empty()) {
    std::set<std::size_t> seen;
    for (const std::string& name : requested) {
      const std::size_t column = table.column(trimmed(name));
      if (!seen.insert(column).second) {
        throw UsageError(fmt::format("--columns names '{}' twice", trimmed(name)));
      }
      picked.push_back(column);
    }
    return picked;
  }
  std::vector<std::string> skipped;
  for (std::size_t column = 0; column < table.column_count(); ++column) {
    if (all_numbers(table, column)) {
      picked.push_back(column);
    } else {
      skipped.push_back(table.header()[column]);
    }
  }
  if (picked.empty()) {
    throw InputError(
        table.source(), table.header_line(),
        fmt::format("no numeric column to cluster (columns: {})", fmt::join(table.header(), ", ")));
  }
  if (!skipped.empty()) {
    spdlog::info("leaving out the columns that are not all numbers: {}", fmt::join(skipped, ", "));
  }
  return picked;
}

Eigen::MatrixXd read_samples(const CsvTable& table, const std::vector<std::size_t>& columns) {
  Eigen::MatrixXd samples(static_cast<Eigen::Index>(table.row_count()),
                          static_cast<Eigen::Index>(columns.size()));
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      samples(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(k)) =
          table.number(row, columns[k]);
    }
  }
  return samples;
}

int run_cluster(const ClusterOptions& options) {
  if (std::isnan(options.cutoff)) throw UsageError("--cutoff must be a number");
  const DistanceMetric metric = metric_names().at(options.metric);

  auto start = std::chrono::steady_clock::now();
  const CsvTable table = read_csv(options.samples);
  if (table.row_count() < 2) {
    // SciPy's linkage refuses fewer than two observations too; a tree needs two leaves.
    throw InputError(table.source(), table.row_count() == 0 ? table.header_line() : table.line(0),
                     fmt::format("{} sample(s): clustering needs at least 2", table.row_count()));
  }
  const std::vector<std::size_t> columns = pick_columns(table, options.columns);
  const Eigen::MatrixXd samples = read_samples(table, columns);
  const double read_ms = milliseconds_since(start);
  const int n = static_cast<int>(samples.rows());

  std::vector<std::string> names;
  names.reserve(columns.size());
  for (const std::size_t column : columns) names.push_back(table.header()[column]);
  const Eigen::VectorXd variances = column_variances(samples);
  if (metric == DistanceMetric::kStandardizedEuclidean) {
    for (Eigen::Index k = 0; k < variances.size(); ++k) {
      if (variances[k] == 0.0) {
        spdlog::info("column '{}' has zero spread; it contributes nothing", names[k]);
      }
    }
  }

  start = std::chrono::steady_clock::now();
  std::vector<double> distances = pairwise_distances(samples, metric);
  const double distances_ms = milliseconds_since(start);
  start = std::chrono::steady_clock::now();
  const Linkage linkage = average_linkage(std::move(distances), n);
  const double linkage_ms = milliseconds_since(start);
  start = std::chrono::steady_clock::now();
  const std::vector<Inconsistency> statistics = inconsistency(linkage, options.depth);
  const double inconsistency_ms = milliseconds_since(start);
  start = std::chrono::steady_clock::now();
  const std::vector<int> labels =
      flat_clusters_by_inconsistency(linkage, options.cutoff, options.depth);
  const double flat_ms = milliseconds_since(start);
  int cluster_count = 0;
  for (const int label : labels) cluster_count = std::max(cluster_count, label);

  nlohmann::json linkage_rows = nlohmann::json::array();
  for (const Merge& merge : linkage) {
    linkage_rows.push_back({merge.first, merge.second, merge.height, merge.size});
  }
  nlohmann::json inconsistency_rows = nlohmann::json::array();
  for (const Inconsistency& row : statistics) {
    inconsistency_rows.push_back({row.mean, row.std, row.count, row.coefficient});
  }
  const nlohmann::json result = {
      {"samples_file", options.samples},
      {"columns", names},
      {"samples", n},
      {"metric", options.metric},
      // The n - 1 variance of each column; seuclidean divides by it and leaves out zeros.
      {"variances", std::vector<double>(variances.begin(), variances.end())},
      {"cutoff", options.cutoff},
      {"depth", options.depth},
      {"linkage", linkage_rows},
      {"inconsistency", inconsistency_rows},
      {"labels", labels},
      {"cluster_count", cluster_count},
      {"timings_ms",
       {{"read_samples", read_ms},
        {"distances", distances_ms},
        {"linkage", linkage_ms},
        {"inconsistency", inconsistency_ms},
        {"flat_clusters", flat_ms}}}};
  write_json(result, options.out);

  spdlog::info("{} samples x {} columns ({}), {}: {} cluster(s) at cutoff {} depth {}", n,
               names.size(), fmt::join(names, ", "), options.metric, cluster_count, options.cutoff,
               options.depth);
  spdlog::info("distances {:.1f} ms, linkage {:.1f} ms, inconsistency {:.1f} ms", distances_ms,
               linkage_ms, inconsistency_ms);
  return 0;
}

}  // namespace

void add_cluster(CLI::App& app, CommandList& commands) {
  auto options = std::make_shared<ClusterOptions>();
  CLI::App* command =
      app.add_subcommand("cluster", "UPGMA, inconsistency and flat clusters of CSV samples");
  command->add_option("--samples", options->samples, "CSV with a header row")->required();
  command->add_option("--cutoff", options->cutoff, "inconsistency cutoff for flat clusters")
      ->capture_default_str();
  command->add_option("--depth", options->depth, "levels of links in the inconsistency")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  command->add_option("--metric", options->metric, "distance between samples")
      ->check(CLI::IsMember({"seuclidean", "euclidean"}))
      ->capture_default_str();
  command
      ->add_option("--columns", options->columns,
                   "comma-separated columns to use (default: every all-numeric column)")
      ->delimiter(',');
  command->add_option("--out", options->out, "JSON result file (default: stdout)");
  commands.push_back({command, [options] { return run_cluster(*options); }});
}

}  // namespace tava::cli

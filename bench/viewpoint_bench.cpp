// Clustering kernels beside their references (docs/architecture.md). Names are those
// scripts/bench_report.py reads.
//
//   BM_AverageLinkage2000           2,000 samples in 4-D (fixed seed): seuclidean distances and
//                                   UPGMA, both inside the timed loop, as SciPy's
//                                   linkage(X, 'average', metric='seuclidean') does both.
//                                   TAVA_BENCH_LINKAGE_SAMPLES=FILE.npy writes the samples
//                                   (2000 x 4, float32, exact: they are drawn as floats), so
//                                   that SciPy can be timed on the very same input.
//   BM_AverageLinkage2000LinkageOnly, BM_PairwiseDistances2000   the two parts alone.
//   BM_FlatClusters2000             inconsistency (depth 2) and fcluster's cut at 1.15.
//   BM_AverageLinkage300, ...Reference300   UPGMA alone (distances made outside the loop) on
//                                   the same 300 samples: nearest-neighbour chain vs the
//                                   O(n^3) textbook algorithm.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdlib>
#include <random>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/io/npy.hpp"
#include "tava/viewpoint/linkage.hpp"
#include "viewpoint/linkage_reference.hpp"

namespace tava {
namespace {

constexpr std::uint64_t kSampleSeed = 4242;
constexpr int kDims = 4;

// n x 4 standard normal samples, each a float so that a float32 NPY file holds them exactly.
const Eigen::MatrixXd& samples(int n) {
  static std::vector<std::pair<int, Eigen::MatrixXd>> made;
  for (const auto& [count, matrix] : made) {
    if (count == n) return matrix;
  }
  Rng rng = make_rng(kSampleSeed);
  std::normal_distribution<float> normal;
  Eigen::MatrixXd matrix(n, kDims);
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < kDims; ++column) matrix(row, column) = normal(rng);
  }
  made.emplace_back(n, std::move(matrix));
  return made.back().second;
}

void export_samples(const Eigen::MatrixXd& matrix) {
  const char* path = std::getenv("TAVA_BENCH_LINKAGE_SAMPLES");
  if (path == nullptr) return;
  std::vector<float> row_major;
  for (Eigen::Index row = 0; row < matrix.rows(); ++row) {
    for (Eigen::Index column = 0; column < matrix.cols(); ++column) {
      row_major.push_back(static_cast<float>(matrix(row, column)));
    }
  }
  write_npy(path, row_major,
            {static_cast<std::size_t>(matrix.rows()), static_cast<std::size_t>(matrix.cols())});
}

void BM_AverageLinkage2000(benchmark::State& state) {
  const Eigen::MatrixXd& x = samples(2000);
  static const bool exported = (export_samples(x), true);
  benchmark::DoNotOptimize(exported);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        average_linkage(pairwise_distances(x, DistanceMetric::kStandardizedEuclidean), 2000));
  }
}
BENCHMARK(BM_AverageLinkage2000)->Unit(benchmark::kMillisecond);

void BM_AverageLinkage2000LinkageOnly(benchmark::State& state) {
  const std::vector<double> distances =
      pairwise_distances(samples(2000), DistanceMetric::kStandardizedEuclidean);
  for (auto _ : state) benchmark::DoNotOptimize(average_linkage(distances, 2000));
}
BENCHMARK(BM_AverageLinkage2000LinkageOnly)->Unit(benchmark::kMillisecond);

void BM_PairwiseDistances2000(benchmark::State& state) {
  const Eigen::MatrixXd& x = samples(2000);
  for (auto _ : state) {
    benchmark::DoNotOptimize(pairwise_distances(x, DistanceMetric::kStandardizedEuclidean));
  }
}
BENCHMARK(BM_PairwiseDistances2000)->Unit(benchmark::kMillisecond);

void BM_FlatClusters2000(benchmark::State& state) {
  const Linkage linkage = average_linkage(
      pairwise_distances(samples(2000), DistanceMetric::kStandardizedEuclidean), 2000);
  for (auto _ : state) {
    benchmark::DoNotOptimize(flat_clusters_by_inconsistency(linkage, 1.15, 2));
  }
}
BENCHMARK(BM_FlatClusters2000)->Unit(benchmark::kMillisecond);

const std::vector<double>& distances300() {
  static const std::vector<double> distances =
      pairwise_distances(samples(300), DistanceMetric::kStandardizedEuclidean);
  return distances;
}

void BM_AverageLinkage300(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(average_linkage(distances300(), 300));
}
BENCHMARK(BM_AverageLinkage300)->Unit(benchmark::kMillisecond);

void BM_AverageLinkageReference300(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(reference::average_linkage(distances300(), 300));
}
BENCHMARK(BM_AverageLinkageReference300)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tava

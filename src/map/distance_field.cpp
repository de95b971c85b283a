#include "tava/map/distance_field.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace tava {

namespace {

// "No obstacle found yet". Finite, so that no pass ever computes INF - INF, and far above
// any real squared distance (at most 3 * (2^31)^2 < 1.4e19).
constexpr float kFar = 1e30f;

// Columns gathered together in the y pass: 16 floats fill one 64-byte cache line.
constexpr int kTileWidth = 16;
// Slab elements one thread sweeps together in the x pass.
constexpr std::size_t kSweepChunk = 2048;
// Below this many voxels, starting threads costs more than it saves.
constexpr std::size_t kParallelFrom = std::size_t{1} << 15;

// Per-thread buffers of the 1-D envelope pass, sized for the longest line.
struct EnvelopeScratch {
  explicit EnvelopeScratch(int longest)
      : line(static_cast<std::size_t>(longest)),
        vertex(static_cast<std::size_t>(longest)),
        height(static_cast<std::size_t>(longest)),
        key(static_cast<std::size_t>(longest)),
        start_numerator(static_cast<std::size_t>(longest) + 1),
        start_denominator(static_cast<std::size_t>(longest) + 1) {}
  std::vector<float> line;     // a copy of the input line
  std::vector<double> vertex;  // the samples whose parabolas form the lower envelope
  std::vector<double> height;  // f at each of them
  std::vector<double> key;     // f(v) + v^2 of each of them
  // Where each parabola starts to be the lowest, as the fraction numerator / denominator
  // (denominator >= 0); one more for the end of the envelope.
  std::vector<double> start_numerator;
  std::vector<double> start_denominator;
};

// The 1-D squared distance transform of Felzenszwalb & Huttenlocher:
// out[q] = min over v of f[v] + (q - v)^2, taken over the samples with f[v] < kFar only, so
// samples beyond the line count as having no obstacle; out is kFar where no sample has one.
// f and out may alias.
//
// The envelope's breakpoints stay fractions and are compared by cross-multiplying, which is
// exact in double for whole-number inputs (all products are below 6 n^3 < 2^53 for lines of
// up to 100,000 voxels) and avoids a division per sample on the critical path.
void lower_envelope(const float* f, float* out, int n, EnvelopeScratch& scratch) {
  double* vertex = scratch.vertex.data();
  double* height = scratch.height.data();
  double* key = scratch.key.data();
  double* start_numerator = scratch.start_numerator.data();
  double* start_denominator = scratch.start_denominator.data();
  // Parabola 0 starts at -1 / 0 = -infinity, and after the last parabola comes one that
  // starts at 1 / 0 = +infinity: no comparison below ever passes either.
  int top = -1;  // the last parabola of the envelope so far
  for (int q = 0; q < n; ++q) {
    if (!(f[q] < kFar)) {
      continue;
    }
    const double position = q;
    const double q_key = f[q] + position * position;
    double numerator = -1.0;
    double denominator = 0.0;
    if (top >= 0) {
      // Drop the parabolas that parabola q is lower than wherever they were the lowest.
      for (;;) {
        numerator = q_key - key[top];
        denominator = 2.0 * (position - vertex[top]);
        if (numerator * start_denominator[top] > start_numerator[top] * denominator) {
          break;
        }
        --top;
      }
    }
    ++top;
    vertex[top] = position;
    height[top] = f[q];
    key[top] = q_key;
    start_numerator[top] = numerator;
    start_denominator[top] = denominator;
  }
  if (top < 0) {
    std::fill(out, out + n, kFar);
    return;
  }
  start_numerator[top + 1] = 1.0;
  start_denominator[top + 1] = 0.0;
  int segment = 0;
  for (int q = 0; q < n; ++q) {
    const double position = q;
    while (start_numerator[segment + 1] < position * start_denominator[segment + 1]) {
      ++segment;
    }
    const double offset = position - vertex[segment];
    out[q] = static_cast<float>(offset * offset + height[segment]);
  }
}

// Pass 1, along x (the largest stride): a binary line needs no envelope, only the distance to
// the nearest obstacle before and after each voxel. Sweeping whole y-z slabs in i order keeps
// every access contiguous; threads split the slab into chunks. `nearer` is scratch for one
// chunk.
void sweep_x(const std::uint8_t* occupied, float* out, int nx, std::size_t slab,
             std::vector<float>& nearer) {
  const std::size_t chunks = (slab + kSweepChunk - 1) / kSweepChunk;
#pragma omp for schedule(static)
  for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
    const std::size_t begin = chunk * kSweepChunk;
    const std::size_t width = std::min(slab, begin + kSweepChunk) - begin;
    // Forward: voxels since the last obstacle (kFar + 1 stays kFar).
    std::fill(nearer.begin(), nearer.end(), kFar);
    for (int i = 0; i < nx; ++i) {
      const std::size_t row = static_cast<std::size_t>(i) * slab + begin;
      for (std::size_t e = 0; e < width; ++e) {
        nearer[e] = occupied[row + e] != 0 ? 0.0f : nearer[e] + 1.0f;
        out[row + e] = nearer[e];
      }
    }
    // Backward: the nearer of both sides, squared.
    std::fill(nearer.begin(), nearer.end(), kFar);
    for (int i = nx - 1; i >= 0; --i) {
      const std::size_t row = static_cast<std::size_t>(i) * slab + begin;
      for (std::size_t e = 0; e < width; ++e) {
        const float distance = std::min(out[row + e], nearer[e] + 1.0f);
        nearer[e] = distance;
        out[row + e] = distance < kFar ? distance * distance : kFar;
      }
    }
  }
}

// Pass 2, along y (stride nz, within one x slab that fits in cache): gathers a tile of
// neighbouring columns so that every read fills a whole cache line.
void pass_y(float* values, int nx, int ny, int nz, EnvelopeScratch& scratch,
            std::vector<float>& tile) {
  const int tiles_per_slab = (nz + kTileWidth - 1) / kTileWidth;
  const std::size_t slab = static_cast<std::size_t>(ny) * nz;
#pragma omp for schedule(static)
  for (int job = 0; job < nx * tiles_per_slab; ++job) {
    float* slab_values = values + static_cast<std::size_t>(job / tiles_per_slab) * slab;
    const int k0 = (job % tiles_per_slab) * kTileWidth;
    const int width = std::min(kTileWidth, nz - k0);
    for (int j = 0; j < ny; ++j) {
      const float* row = slab_values + static_cast<std::size_t>(j) * nz + k0;
      for (int c = 0; c < width; ++c) {
        tile[static_cast<std::size_t>(c) * ny + j] = row[c];
      }
    }
    for (int c = 0; c < width; ++c) {
      float* column = tile.data() + static_cast<std::size_t>(c) * ny;
      lower_envelope(column, column, ny, scratch);
    }
    for (int j = 0; j < ny; ++j) {
      float* row = slab_values + static_cast<std::size_t>(j) * nz + k0;
      for (int c = 0; c < width; ++c) {
        row[c] = tile[static_cast<std::size_t>(c) * ny + j];
      }
    }
  }
}

// Pass 3, along z (contiguous rows); the last pass also turns "no obstacle" into infinity.
void pass_z(float* values, std::size_t rows, int nz, EnvelopeScratch& scratch) {
  constexpr float kNone = std::numeric_limits<float>::infinity();
#pragma omp for schedule(static)
  for (std::size_t r = 0; r < rows; ++r) {
    float* row = values + r * static_cast<std::size_t>(nz);
    std::copy(row, row + nz, scratch.line.begin());
    lower_envelope(scratch.line.data(), row, nz, scratch);
    for (int k = 0; k < nz; ++k) {
      row[k] = row[k] < kFar ? row[k] : kNone;
    }
  }
}

int thread_count(int requested) {
  if (requested < 0) {
    throw std::invalid_argument("threads must be 0 (OpenMP's default) or more");
  }
  return requested == 0 ? omp_get_max_threads() : requested;
}

}  // namespace

std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& occupied,
                                              const Index3& dims,
                                              const DistanceFieldConfig& config) {
  if ((dims.array() < 0).any()) {
    throw std::invalid_argument("squared_distance_transform: negative dimensions");
  }
  const int nx = dims.x();
  const int ny = dims.y();
  const int nz = dims.z();
  const std::size_t slab = static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  const std::size_t count = static_cast<std::size_t>(nx) * slab;
  if (occupied.size() != count) {
    throw std::invalid_argument("squared_distance_transform: occupancy does not match dims");
  }
  std::vector<float> values(count);
  if (count == 0) {
    return values;
  }
  const int threads = thread_count(config.threads);
  const int longest = std::max(ny, nz);
#pragma omp parallel num_threads(threads) if (count >= kParallelFrom)
  {
    EnvelopeScratch scratch(longest);
    std::vector<float> tile(static_cast<std::size_t>(kTileWidth) * static_cast<std::size_t>(ny));
    std::vector<float> nearer(kSweepChunk);
    sweep_x(occupied.data(), values.data(), nx, slab, nearer);
    pass_y(values.data(), nx, ny, nz, scratch, tile);
    pass_z(values.data(), count / static_cast<std::size_t>(nz), nz, scratch);
  }
  return values;
}

ScalarField compute_distance_field(const VoxelMap& map, const DistanceFieldConfig& config) {
  ScalarField field;
  field.geometry = map.geometry();
  field.values = squared_distance_transform(map.occupancy(), field.geometry.dims, config);
  const double resolution = field.geometry.resolution;
  for (float& value : field.values) {
    // In double, so that the metres are the correctly rounded float of the true distance.
    value = static_cast<float>(std::sqrt(static_cast<double>(value)) * resolution);
  }
  return field;
}

}  // namespace tava

// The benchmark executable's entry point; the benchmarks live in the other bench/*.cpp.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();

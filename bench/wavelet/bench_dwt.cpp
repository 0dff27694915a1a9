// The paper's wavelet workload: a float32 tensor (blocks, 16, 16, 64) of
// independent patch tensors, db2, 3 levels over axes 1-3, in place.
// Counters report million elements per second (Melem/s) for the forward and
// inverse fast transform on one thread and on all cores. --blocks=N (default
// 12288, the paper's 805 MB tensor) sets the batch size.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "common/core/parallel.h"
#include "common/wavelet/dwt_fast.h"
#include "common/wavelet/dwt_reference.h"

namespace {

size_t g_blocks = 12288;
const wtex::Shape kBlock = {16, 16, 64};
const std::vector<int> kLevels = {3, 3, 3};

// Allocated once and reused by every benchmark (805 MB at full size).
std::vector<float>& tensor() {
  static std::vector<float> data = [] {
    std::vector<float> d(g_blocks * 16 * 16 * 64);
    std::mt19937 rng(7);
    std::normal_distribution<float> n(0.0f, 1.0f);
    for (float& v : d) v = n(rng);
    return d;
  }();
  return data;
}

void run(benchmark::State& state, bool forward) {
  const int threads = static_cast<int>(state.range(0));
  auto& d = tensor();
  for (auto _ : state) {
    auto st = forward ? wtex::wavelet::forward_blocks(d.data(), g_blocks, kBlock, kLevels, wtex::wavelet::Wavelet::Db2, threads)
                      : wtex::wavelet::inverse_blocks(d.data(), g_blocks, kBlock, kLevels, wtex::wavelet::Wavelet::Db2, threads);
    if (!st.ok()) {
      state.SkipWithError(st.error().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(d.data());
    benchmark::ClobberMemory();
  }
  const double elems = static_cast<double>(d.size()) * static_cast<double>(state.iterations());
  state.counters["Melem_per_s"] = benchmark::Counter(elems / 1e6, benchmark::Counter::kIsRate);
  state.counters["threads"] = threads;
}

void BM_ForwardDb2(benchmark::State& s) { run(s, true); }
void BM_InverseDb2(benchmark::State& s) { run(s, false); }

// The plain reference on 64 blocks, for scale; before timing it, the fast
// path's output on the same blocks is checked against it.
void BM_ReferenceForwardDb2(benchmark::State& state) {
  const size_t blocks = 64, n = blocks * 16 * 16 * 64;
  std::vector<float> x(tensor().begin(), tensor().begin() + static_cast<long>(n)), fast = x, ref = x;
  const wtex::Shape shape = {blocks, 16, 16, 64};
  const std::vector<int> levels = {0, 3, 3, 3};
  if (!wtex::wavelet::forward_fast(fast.data(), shape, levels, wtex::wavelet::Wavelet::Db2, 1).ok() ||
      !wtex::wavelet::forward_reference(ref.data(), shape, levels, wtex::wavelet::Wavelet::Db2).ok()) {
    state.SkipWithError("transform failed");
    return;
  }
  double diff = 0, peak = 0;
  for (size_t i = 0; i < n; ++i) {
    diff = std::max(diff, static_cast<double>(std::fabs(fast[i] - ref[i])));
    peak = std::max(peak, static_cast<double>(std::fabs(ref[i])));
  }
  if (diff > 1e-5 * peak) {
    state.SkipWithError("fast and reference transforms disagree");
    return;
  }
  for (auto _ : state) {
    ref = x;
    auto st = wtex::wavelet::forward_reference(ref.data(), shape, levels, wtex::wavelet::Wavelet::Db2);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(ref.data());
  }
  state.counters["Melem_per_s"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()) / 1e6,
                                                     benchmark::Counter::kIsRate);
  state.counters["max_rel_diff_vs_fast"] = peak > 0 ? diff / peak : diff;  // random data: peak > 0 in practice
}

// The paper's 4-D BRDF experiment (sec. 3.6): one rank-6 tensor
// (32, 16, 32, 16, 16, 16), every axis transformed (3 levels): a single block,
// so the fast path splits each pass over the threads.
void BM_Rank6SingleBlock(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const wtex::Shape shape = {32, 16, 32, 16, 16, 16};
  const std::vector<int> levels(6, 3);
  static std::vector<float> d(wtex::element_count(shape), 0.5f);
  for (auto _ : state) {
    auto st = wtex::wavelet::forward_fast(d.data(), shape, levels, wtex::wavelet::Wavelet::Db2, threads);
    if (st.ok()) st = wtex::wavelet::inverse_fast(d.data(), shape, levels, wtex::wavelet::Wavelet::Db2, threads);
    if (!st.ok()) {
      state.SkipWithError(st.error().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(d.data());
  }
  // Forward + inverse per iteration.
  state.counters["Melem_per_s"] = benchmark::Counter(
      2.0 * static_cast<double>(d.size()) * static_cast<double>(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--blocks=", 9) == 0) g_blocks = std::strtoull(argv[i] + 9, nullptr, 10);
    else rest.push_back(argv[i]);
  }
  const int all = wtex::default_thread_count();
  for (auto* b : {benchmark::RegisterBenchmark("BM_ForwardDb2", BM_ForwardDb2),
                  benchmark::RegisterBenchmark("BM_InverseDb2", BM_InverseDb2)}) {
    b->Arg(1);
    if (all > 1) b->Arg(all);
    b->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  auto* rank6 = benchmark::RegisterBenchmark("BM_Rank6SingleBlock", BM_Rank6SingleBlock);
  rank6->Arg(1);
  if (all > 1) rank6->Arg(all);
  rank6->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_ReferenceForwardDb2", BM_ReferenceForwardDb2)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

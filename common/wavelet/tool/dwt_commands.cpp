#include "common/wavelet/tool/dwt_commands.h"

#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <new>
#include <span>

#include "common/core/atomic_file.h"
#include "common/tensor/npy.h"
#include "common/wavelet/dwt.h"
#include "common/wavelet/dwt_fast.h"
#include "common/wavelet/dwt_reference.h"
#include "common/wavelet/sparse_selection.h"

namespace wtex::wavelet::tool {
namespace {

// Errors about the input's shape get the file name in front.
Error about_file(const std::string& file, const Error& e) { return Error(e.code(), file + ": " + e.detail()); }

struct Plan {
  Wavelet wavelet;
  TransformSpec spec;
  Implementation impl;
};

// pywt-compatible plan: every listed axis gets `levels`, periodization with no
// padding, so each length must be divisible by 2^levels.
Result<Plan> make_plan(const CommonArgs& args, const Shape& shape) {
  auto w = parse_wavelet(args.wavelet);
  if (!w) return w.error();
  std::vector<int> axes;
  if (args.axes.empty()) {
    for (size_t a = 0; a < shape.size(); ++a) axes.push_back(static_cast<int>(a));
  } else {
    auto list = parse_int_list(args.axes, "--axes");
    if (!list) return list.error();
    axes = *list;
  }
  if (args.levels < 1) return make_error(ErrorCode::InvalidArgument, "--levels must be at least 1");
  std::vector<int> periodic;
  Padding padding = Padding::Zero;
  const bool pad = !args.padding.empty();
  if (pad) {
    auto p = parse_padding(args.padding);
    if (!p) return p.error();
    padding = *p;
    if (!args.periodic_axes.empty()) {
      auto list = parse_int_list(args.periodic_axes, "--periodic-axes");
      if (!list) return list.error();
      periodic = *list;
    }
  } else if (!args.periodic_axes.empty()) {
    return make_error(ErrorCode::InvalidArgument, "--periodic-axes only makes sense with --padding");
  }
  auto spec = make_spec(shape, axes, args.levels, pad, periodic, padding);
  if (!spec) return about_file(args.input, spec.error());
  return Plan{*w, *spec, args.reference ? Implementation::Reference : Implementation::Fast};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The input tensor is moved in, so the transform runs in its memory and the
// output is written from it: one buffer the size of the tensor.
template <typename T>
Status transform_typed(const CommonArgs& args, Tensor<T> x, const OutputArgs& out, bool is_forward, double read_s) {
  auto plan = make_plan(args, x.shape());
  if (!plan) return plan.error();
  const auto t0 = std::chrono::steady_clock::now();
  auto y = is_forward ? forward(std::move(x), plan->spec, plan->wavelet, plan->impl, args.threads)
                      : inverse(std::move(x), plan->spec, plan->wavelet, plan->impl, args.threads);
  if (!y) return about_file(args.input, y.error());
  const double transform_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  WTEX_TRY(write_npy(out.path, *y, !out.no_sync));
  if (out.verbose)
    std::fprintf(stderr, "read %.3f s, transform %.3f s, write%s %.3f s\n", read_s, transform_s,
                 out.no_sync ? " (no fsync)" : " + fsync", seconds_since(t1));
  return ok_status();
}

// One anonymous mapping for a whole tensor, asking for huge pages: a 200 MB
// tensor then takes about a hundred page faults instead of fifty thousand
// (what a std::vector costs, zero-filled before the file is read over it).
class TensorBuffer {
 public:
  explicit TensorBuffer(size_t bytes) : bytes_(std::max<size_t>(bytes, 1)) {
    void* p = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();  // guarded_main reports it
    ::madvise(p, bytes_, MADV_HUGEPAGE);          // a hint: without it, plain pages
    data_ = static_cast<float*>(p);
  }
  ~TensorBuffer() { ::munmap(data_, bytes_); }
  TensorBuffer(const TensorBuffer&) = delete;
  TensorBuffer& operator=(const TensorBuffer&) = delete;
  float* data() const { return data_; }

 private:
  size_t bytes_;
  float* data_ = nullptr;
};

// float32 files of rank >= 1 (every file the encoder exchanges): read into
// one buffer, transformed there, written from it.
Status transform_float32_file(const CommonArgs& args, NpySliceReader& reader, const OutputArgs& out, bool is_forward,
                              std::chrono::steady_clock::time_point t0) {
  const Shape shape = reader.header().shape;
  auto plan = make_plan(args, shape);
  if (!plan) return plan.error();
  const size_t count = reader.slices() * reader.slice_elements();
  TensorBuffer buffer(count * sizeof(float));
  WTEX_TRY(reader.read(0, reader.slices(), buffer.data()));
  const double read_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  for (const std::vector<int>& levels : decomposition_passes(plan->spec.levels, plan->spec.decomposition)) {
    Status st = ok_status();
    if (plan->impl == Implementation::Reference)
      st = is_forward ? forward_reference(buffer.data(), shape, levels, plan->wavelet)
                      : inverse_reference(buffer.data(), shape, levels, plan->wavelet);
    else
      st = is_forward ? forward_fast(buffer.data(), shape, levels, plan->wavelet, args.threads)
                      : inverse_fast(buffer.data(), shape, levels, plan->wavelet, args.threads);
    if (!st) return about_file(args.input, st.error());
  }
  const double transform_s = seconds_since(t1);
  const auto t2 = std::chrono::steady_clock::now();
  auto header = encode_npy_header(DType::Float32, shape, 1);
  if (!header) return header.error();
  AtomicFileWriter w(out.path);
  WTEX_TRY(w.open());
  WTEX_TRY(w.write(header->data(), header->size()));
  WTEX_TRY(w.write(buffer.data(), count * sizeof(float)));
  WTEX_TRY(w.commit(!out.no_sync));
  if (out.verbose)
    std::fprintf(stderr, "read %.3f s, transform %.3f s, write%s %.3f s\n", read_s, transform_s,
                 out.no_sync ? " (no fsync)" : " + fsync", seconds_since(t2));
  return ok_status();
}

Status run_transform(const CommonArgs& args, const OutputArgs& out, bool is_forward) {
  const auto t0 = std::chrono::steady_clock::now();
  // The strict pywt mode never pads, so the coefficients fit the input's
  // buffer; float64 and rank-0 files take the general path below.
  auto reader = NpySliceReader::open(args.input);
  if (reader) return transform_float32_file(args, *reader, out, is_forward, t0);
  // Otherwise read_npy below reports a damaged file's error itself.
  auto x = read_npy(args.input);
  if (!x) return x.error();
  const double read_s = seconds_since(t0);
  return std::visit(
      [&](auto& t) { return transform_typed(args, std::move(t), out, is_forward, read_s); }, *x);
}

template <typename T>
double squared_difference(const Tensor<T>& a, const Tensor<T>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    s += d * d;
  }
  return s;
}

template <typename T>
Status roundtrip_typed(const CommonArgs& args, const Tensor<T>& x, const std::vector<double>& keeps) {
  // --quiet: the exit status only.
  auto say = [&](const char* format, auto... values) {
    if (!args.quiet) std::printf(format, values...);
  };
  auto plan = make_plan(args, x.shape());
  if (!plan) return plan.error();
  auto c = forward(x, plan->spec, plan->wavelet, plan->impl, args.threads);
  if (!c) return about_file(args.input, c.error());
  auto back = inverse(*c, plan->spec, plan->wavelet, plan->impl, args.threads);
  if (!back) return about_file(args.input, back.error());
  double max_err = 0, peak = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    max_err = std::max(max_err, std::fabs(static_cast<double>(x[i]) - static_cast<double>((*back)[i])));
    peak = std::max(peak, std::fabs(static_cast<double>(x[i])));
  }
  std::string axes;
  for (size_t a = 0; a < plan->spec.levels.size(); ++a) {
    if (plan->spec.levels[a] == 0) continue;
    if (!axes.empty()) axes += ',';
    axes += std::to_string(a);
  }
  say("input     %s\n", args.input.c_str());
  say("shape     %s %s\n", shape_to_string(x.shape()).c_str(), sizeof(T) == 4 ? "float32" : "float64");
  say("transform %s, %d level(s) on axes %s, periodization, %s implementation\n", wavelet_name(plan->wavelet),
              args.levels, axes.c_str(), args.reference ? "reference" : "fast");
  if (!args.padding.empty()) {
    say("padding   %s: coefficients %s\n", padding_name(plan->spec.padding),
                shape_to_string(c->shape()).c_str());
  }
  say("full round trip: max abs error %.3e (peak %.6g)\n", max_err, peak);
  say("%8s %12s %16s %16s %10s\n", "keep", "kept", "dropped_energy", "squared_error", "psnr_db");
  // Blocks along axis 0 stand in for the encoder's shards.
  const size_t blocks = x.rank() > 0 && x.shape()[0] > 0 ? x.shape()[0] : 1;
  const size_t per_block = c->size() / blocks;  // blocks >= 1 by construction
  for (double keep : keeps) {
    Tensor<T> sparse = *c;
    std::vector<std::span<T>> spans;
    for (size_t b = 0; b < blocks; ++b) spans.emplace_back(sparse.data() + b * per_block, per_block);
    const auto k = static_cast<uint64_t>(std::llround(keep * static_cast<double>(sparse.size())));
    auto sel = keep_largest<T>(spans, k);
    if (!sel) return about_file(args.input, sel.error());
    auto y = inverse(sparse, plan->spec, plan->wavelet, plan->impl, args.threads);
    if (!y) return about_file(args.input, y.error());
    const double err = squared_difference(x, *y);
    say("%8.4f %12llu %16.6e %16.6e %10.2f\n", keep, static_cast<unsigned long long>(sel->stats.kept),
                sel->stats.dropped_energy, err, psnr_db(err, peak, x.size()));
  }
  return ok_status();
}

}  // namespace

Status run_forward(const CommonArgs& args, const OutputArgs& out) { return run_transform(args, out, true); }

Status run_inverse(const CommonArgs& args, const OutputArgs& out) { return run_transform(args, out, false); }

Status run_roundtrip(const CommonArgs& args, const std::vector<double>& keeps) {
  for (double k : keeps) {
    if (!(k > 0 && k <= 1)) {
      return make_error(ErrorCode::InvalidArgument, "--keep fractions must be in (0, 1], got " + std::to_string(k));
    }
  }
  auto x = read_npy(args.input);
  if (!x) return x.error();
  return std::visit([&](const auto& t) { return roundtrip_typed(args, t, keeps); }, *x);
}

}  // namespace wtex::wavelet::tool

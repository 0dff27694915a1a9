#include "common/wavelet/transform_spec.h"

#include <algorithm>
#include <charconv>

namespace wtex::wavelet {

namespace {
// 2^30 is far above any axis this project meets and keeps shifts defined.
constexpr int kMaxLevels = 30;

std::string axis_text(size_t axis, size_t n) {
  return "axis " + std::to_string(axis) + " (length " + std::to_string(n) + ")";
}
}  // namespace

Result<Padding> parse_padding(std::string_view name) {
  if (name == "zero") return Padding::Zero;
  if (name == "smooth") return Padding::Smooth;
  return make_error(ErrorCode::InvalidArgument, "unknown padding '" + std::string(name) + "' (expected zero or smooth)");
}

const char* padding_name(Padding p) { return p == Padding::Zero ? "zero" : "smooth"; }

Result<Decomposition> parse_decomposition(std::string_view name) {
  if (name == "mallat") return Decomposition::Mallat;
  if (name == "separable") return Decomposition::Separable;
  return make_error(ErrorCode::InvalidArgument,
                    "unknown decomposition '" + std::string(name) + "' (expected mallat or separable)");
}

const char* decomposition_name(Decomposition d) { return d == Decomposition::Mallat ? "mallat" : "separable"; }

std::vector<std::vector<int>> decomposition_passes(std::span<const int> levels, Decomposition d) {
  std::vector<int> all(levels.begin(), levels.end());
  if (d == Decomposition::Mallat) return {all};
  // One pass over the patch axes 0-1 together, then one per sampling axis.
  std::vector<std::vector<int>> passes;
  std::vector<int> patch(all.size(), 0);
  for (size_t a = 0; a < all.size() && a < 2; ++a) patch[a] = all[a];
  if (std::any_of(patch.begin(), patch.end(), [](int l) { return l > 0; })) passes.push_back(std::move(patch));
  for (size_t a = 2; a < all.size(); ++a) {
    if (all[a] <= 0) continue;
    std::vector<int> one(all.size(), 0);
    one[a] = all[a];
    passes.push_back(std::move(one));
  }
  return passes;
}

int max_periodic_levels(size_t n) {
  if (n == 0) return 0;
  int l = 0;
  while (n % 2 == 0 && l < kMaxLevels) {
    n /= 2;
    ++l;
  }
  return l;
}

Result<TransformSpec> make_spec(const Shape& shape, std::span<const int> axes, int levels, bool pad_others,
                                std::span<const int> periodic_axes, Padding padding) {
  if (shape.size() > kMaxTensorRank) return make_error(ErrorCode::Unsupported, "rank above 8");
  const int rank = static_cast<int>(shape.size());
  auto resolve = [&](int a, const char* what) -> Result<size_t> {
    int r = a < 0 ? a + rank : a;
    if (r < 0 || r >= rank) {
      return make_error(ErrorCode::OutOfBounds, std::string(what) + " " + std::to_string(a) +
                                                    " is out of range for a rank-" + std::to_string(rank) + " tensor");
    }
    return static_cast<size_t>(r);
  };
  TransformSpec spec;
  spec.shape = shape;
  spec.levels.assign(shape.size(), 0);
  spec.periodic.assign(shape.size(), !pad_others);
  spec.padding = padding;
  for (int a : periodic_axes) {
    auto r = resolve(a, "periodic axis");
    if (!r) return r.error();
    spec.periodic[*r] = true;
  }
  if (levels < 0 || levels > kMaxLevels) {
    return make_error(ErrorCode::InvalidArgument, "levels must be in 0.." + std::to_string(kMaxLevels));
  }
  std::vector<bool> seen(shape.size(), false);
  for (int a : axes) {
    auto r = resolve(a, "axis");
    if (!r) return r.error();
    if (seen[*r]) return make_error(ErrorCode::InvalidArgument, "axis " + std::to_string(a) + " is listed twice");
    seen[*r] = true;
    if (shape[*r] > 1) spec.levels[*r] = levels;  // a length-1 axis has nothing to transform
  }
  WTEX_TRY(validate_spec(spec));
  return spec;
}

Status validate_spec(const TransformSpec& spec) {
  const size_t rank = spec.shape.size();
  if (rank > kMaxTensorRank) return make_error(ErrorCode::Unsupported, "rank above 8");
  if (spec.levels.size() != rank || spec.periodic.size() != rank) {
    return make_error(ErrorCode::InvalidArgument, "spec has per-axis lists whose length differs from the rank");
  }
  for (size_t a = 0; a < rank; ++a) {
    const int l = spec.levels[a];
    const size_t n = spec.shape[a];
    if (l < 0 || l > kMaxLevels) {
      return make_error(ErrorCode::InvalidArgument, axis_text(a, n) + ": levels must be in 0.." + std::to_string(kMaxLevels));
    }
    if (l == 0) continue;
    if (n < 2) return make_error(ErrorCode::InvalidArgument, axis_text(a, n) + " is too short to transform");
    if (spec.periodic[a] && n % (size_t(1) << l) != 0) {
      return make_error(ErrorCode::InvalidArgument,
                        axis_text(a, n) + " is not divisible by 2^" + std::to_string(l) + " = " +
                            std::to_string(size_t(1) << l) + "; it allows at most " +
                            std::to_string(max_periodic_levels(n)) + " level(s)");
    }
  }
  return ok_status();
}

Shape padded_shape(const TransformSpec& spec) {
  Shape out = spec.shape;
  for (size_t a = 0; a < out.size(); ++a) {
    if (spec.levels[a] == 0 || spec.periodic[a]) continue;
    const size_t m = size_t(1) << spec.levels[a];  // >= 2: levels > 0 here
    out[a] = (out[a] + m - 1) / m * m;
  }
  return out;
}

Status check_transform_shape(const Shape& shape, std::span<const int> levels) {
  if (shape.size() > kMaxTensorRank) return make_error(ErrorCode::Unsupported, "rank above 8");
  if (levels.size() != shape.size()) {
    return make_error(ErrorCode::InvalidArgument, "levels list has " + std::to_string(levels.size()) +
                                                      " entries for a rank-" + std::to_string(shape.size()) + " tensor");
  }
  for (size_t a = 0; a < shape.size(); ++a) {
    const int l = levels[a];
    if (l < 0 || l > kMaxLevels) return make_error(ErrorCode::InvalidArgument, axis_text(a, shape[a]) + ": bad level count");
    if (l > 0 && (shape[a] < 2 || shape[a] % (size_t(1) << l) != 0)) {
      return make_error(ErrorCode::InvalidArgument,
                        axis_text(a, shape[a]) + " is not divisible by 2^" + std::to_string(l) + "; it allows at most " +
                            std::to_string(max_periodic_levels(shape[a])) + " level(s)");
    }
  }
  return ok_status();
}

Result<std::vector<int>> parse_int_list(const std::string& text, const std::string& what) {
  std::vector<int> out;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t comma = text.find(',', pos);
    if (comma == std::string::npos) comma = text.size();
    std::string item = text.substr(pos, comma - pos);
    int v = 0;
    auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size()) {
      return make_error(ErrorCode::InvalidArgument, what + ": '" + text + "' is not a comma-separated list of integers");
    }
    out.push_back(v);
    pos = comma + 1;
  }
  return out;
}

}  // namespace wtex::wavelet

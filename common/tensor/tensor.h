// Tensor<T>: a dense, C-ordered (row-major) n-D array that owns its elements.
// It is the exchange type between the .npy reader/writer, the wavelet
// transforms and the encoder. Ranks 0..kMaxTensorRank are supported; a rank-0
// tensor holds one element.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "common/core/result.h"

namespace wtex {

// The .npy files and transforms in this project stop at rank 8 (the paper's
// largest tensor is rank 6: two light angles, two view angles, 16x16 texels).
inline constexpr size_t kMaxTensorRank = 8;

using Shape = std::vector<size_t>;

// Product of the extents; 1 for rank 0. Overflow is the caller's concern:
// use checked_element_count for untrusted shapes.
size_t element_count(const Shape& shape);

// Product of the extents, or LimitExceeded when it exceeds max_elements or
// overflows size_t. `what` names the source (a file) for the message.
Result<size_t> checked_element_count(const Shape& shape, size_t max_elements, const std::string& what);

// Element strides of a C-ordered array of this shape (last axis stride 1).
std::vector<size_t> c_strides(const Shape& shape);

// "(3, 16, 16, 36)"; "()" for rank 0 and "(5,)" for rank 1, as numpy prints.
std::string shape_to_string(const Shape& shape);

template <typename T>
class Tensor {
 public:
  using value_type = T;

  Tensor() : data_(1, T(0)) {}  // rank 0, one zero element
  explicit Tensor(Shape shape) : shape_(std::move(shape)), data_(element_count(shape_), T(0)) { check_rank(); }
  Tensor(Shape shape, std::vector<T> data) : shape_(std::move(shape)), data_(std::move(data)) {
    check_rank();
    if (data_.size() != element_count(shape_)) throw std::invalid_argument("Tensor: data size does not match shape");
  }

  const Shape& shape() const { return shape_; }
  size_t rank() const { return shape_.size(); }
  size_t dim(size_t axis) const { return shape_.at(axis); }
  size_t size() const { return data_.size(); }

  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }
  std::vector<T>& storage() { return data_; }
  const std::vector<T>& storage() const { return data_; }

 private:
  void check_rank() const {
    if (shape_.size() > kMaxTensorRank) throw std::invalid_argument("Tensor: rank above kMaxTensorRank");
  }

  Shape shape_;
  std::vector<T> data_;
};

// What a .npy file may hold: the reader returns one of these.
using AnyTensor = std::variant<Tensor<float>, Tensor<double>>;

}  // namespace wtex

#include "common/tensor/tensor.h"

#include <limits>

namespace wtex {

size_t element_count(const Shape& shape) {
  size_t n = 1;
  for (size_t d : shape) n *= d;
  return n;
}

Result<size_t> checked_element_count(const Shape& shape, size_t max_elements, const std::string& what) {
  size_t n = 1;
  for (size_t d : shape) {
    // Multiplying by zero can never overflow; otherwise the division is safe
    // because d > 0 and tells whether n * d would exceed the cap.
    if (d != 0 && n > max_elements / d) {
      return make_error(ErrorCode::LimitExceeded,
                        what + ": shape " + shape_to_string(shape) + " has more than " +
                            std::to_string(max_elements) + " elements");
    }
    n *= d;
  }
  return n;
}

std::vector<size_t> c_strides(const Shape& shape) {
  std::vector<size_t> s(shape.size(), 1);
  for (size_t i = shape.size(); i-- > 1;) s[i - 1] = s[i] * shape[i];
  return s;
}

std::string shape_to_string(const Shape& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(shape[i]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

}  // namespace wtex

#include "encoder/core/separation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Dense>

namespace wtex::encoder {

namespace {
double deg_to_rad(double d) { return d * std::numbers::pi / 180.0; }
}  // namespace

Result<PolarizerSeparator> PolarizerSeparator::make(const std::vector<double>& angles_deg) {
  PolarizerSeparator s;
  s.angles_ = angles_deg;
  const size_t k = angles_deg.size();
  if (k < 2)
    return make_error(ErrorCode::InvalidArgument,
                      "separation needs at least 2 polarizer angles, got " + std::to_string(k));
  if (k == 2) {
    const double d = std::fmod(std::fabs(angles_deg[0] - angles_deg[1]), 180.0);
    if (std::fabs(d - 90.0) > 1e-6)
      return make_error(ErrorCode::InvalidArgument,
                        "two polarizer angles must be 90 degrees apart (min/max images), got " +
                            std::to_string(angles_deg[0]) + " and " + std::to_string(angles_deg[1]));
    return s;
  }
  Eigen::MatrixXd a(static_cast<Eigen::Index>(k), 3);
  for (size_t i = 0; i < k; ++i) {
    const double t = 2.0 * deg_to_rad(angles_deg[i]);
    a(static_cast<Eigen::Index>(i), 0) = 1.0;
    a(static_cast<Eigen::Index>(i), 1) = std::cos(t);
    a(static_cast<Eigen::Index>(i), 2) = std::sin(t);
  }
  const Eigen::Matrix3d ata = a.transpose() * a;
  // A rank-deficient design (angles equal modulo 180°) cannot separate the
  // constant term from the modulation; refuse rather than return noise.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(ata);
  const double smax = svd.singularValues()(0), smin = svd.singularValues()(2);
  if (!(smin > 1e-9 * smax))
    return make_error(ErrorCode::InvalidArgument,
                      "polarizer angles do not determine the cos 2θ/sin 2θ fit (need 3 distinct angles "
                      "modulo 180 degrees)");
  const Eigen::MatrixXd pinv = ata.inverse() * a.transpose();  // well-conditioned: checked above
  for (int r = 0; r < 3; ++r) {
    s.pinv_[r].resize(k);
    for (size_t i = 0; i < k; ++i) s.pinv_[r][i] = pinv(r, static_cast<Eigen::Index>(i));
  }
  return s;
}

Separated PolarizerSeparator::separate(const float* values) const {
  if (angles_.size() == 2) {
    // Eqs. 6–7 with the roles taken per sample, so a swapped pair of files or
    // a rotated analyzer still gives I_min <= I_max.
    const float lo = std::min(values[0], values[1]), hi = std::max(values[0], values[1]);
    return {2.0f * lo, std::max(hi - lo, 0.0f)};
  }
  double a = 0, b = 0, c = 0;
  for (size_t i = 0; i < angles_.size(); ++i) {
    a += pinv_[0][i] * values[i];
    b += pinv_[1][i] * values[i];
    c += pinv_[2][i] * values[i];
  }
  const double amp = std::sqrt(b * b + c * c);  // sum of squares: never negative
  return {static_cast<float>(2.0 * (a - amp)), static_cast<float>(2.0 * amp)};
}

}  // namespace wtex::encoder

// Every term is finite and non-negative on a dense hemisphere grid that
// includes grazing and back-facing directions, and returns exactly 0 where
// conventions.h says so.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/brdf/lambert.h"
#include "common/brdf/oren_nayar.h"
#include "common/brdf/torrance_sparrow.h"
#include "common/brdf/ward.h"
#include "tests/common/brdf/test_vectors.h"

namespace wtex::brdf {
namespace {
using test::deg;
using test::kN;
using test::kPi;
using test::kX;
using test::kY;
using test::spherical;

using Term = std::function<float(const glm::vec3&, const glm::vec3&)>;

struct NamedTerm {
  std::string name;
  Term f;
};

std::vector<NamedTerm> all_terms() {
  std::vector<NamedTerm> terms;
  terms.push_back({"lambert", [](auto& l, auto& v) { return lambert(kN, l, v, 1.0f); }});
  for (float s : {0.0f, 1e-6f, 0.3f, 1.0f, 10.0f}) {
    const std::string tag = std::to_string(s);
    terms.push_back({"oren_nayar σ=" + tag, [s](auto& l, auto& v) { return oren_nayar(kN, l, v, 1.0f, s); }});
    terms.push_back({"ts_simple σ=" + tag, [s](auto& l, auto& v) { return torrance_sparrow_simple(kN, l, v, 1.0f, s); }});
    terms.push_back({"ts_full σ=" + tag, [s](auto& l, auto& v) { return torrance_sparrow_full(kN, l, v, 1.0f, s, 1.5f); }});
    terms.push_back({"ward α=" + tag, [s](auto& l, auto& v) { return ward_anisotropic(kN, kX, kY, l, v, 1.0f, s, 2 * s); }});
  }
  return terms;
}

// Zenith 0..180° in 2.5° steps (90° exactly included: grazing; beyond: back-facing).
std::vector<glm::vec3> sphere_grid() {
  std::vector<glm::vec3> dirs;
  for (int i = 0; i <= 72; ++i)
    for (int j = 0; j < 24; ++j) dirs.push_back(spherical(deg(2.5f * i), 2 * kPi * j / 24));
  dirs.push_back(kX);  // N·L exactly 0
  dirs.push_back(-kN);
  return dirs;
}

TEST(BrdfRobustness, FiniteAndNonNegativeOnDenseGrid) {
  const auto dirs = sphere_grid();
  for (const auto& term : all_terms()) {
    int bad = 0;
    for (const auto& l : dirs)
      for (size_t k = 0; k < dirs.size(); k += 7) {
        const float val = term.f(l, dirs[k]);
        if (!std::isfinite(val) || val < 0.0f) ++bad;
      }
    EXPECT_EQ(bad, 0) << term.name;
  }
}

TEST(BrdfRobustness, ExactlyZeroAtGrazingBackFacingAndOppositeDirections) {
  const glm::vec3 v = spherical(deg(30), 1.0f);
  for (const auto& term : all_terms()) {
    EXPECT_EQ(term.f(kX, v), 0.0f) << term.name << ": grazing light";
    EXPECT_EQ(term.f(v, kX), 0.0f) << term.name << ": grazing view";
    EXPECT_EQ(term.f(spherical(deg(120), 0.5f), v), 0.0f) << term.name << ": light behind";
    EXPECT_EQ(term.f(v, spherical(deg(91), 0.5f)), 0.0f) << term.name << ": back-facing";
    EXPECT_EQ(term.f(kN, -kN), 0.0f) << term.name << ": L = −V";
  }
}

TEST(BrdfRobustness, HalfVectorAtNormalIsFiniteForAllRoughness) {
  for (const auto& term : all_terms()) {
    const float val = term.f(kN, kN);  // N·H = 1 exactly
    EXPECT_TRUE(std::isfinite(val)) << term.name;
    EXPECT_GT(val, 0.0f) << term.name;
  }
}

TEST(BrdfRobustness, ZeroSpecularReflectanceGivesZero) {
  const glm::vec3 l = spherical(deg(20), 0.0f), v = spherical(deg(20), kPi);
  EXPECT_EQ(torrance_sparrow_simple(kN, l, v, 0.0f, 0.2f), 0.0f);
  EXPECT_EQ(torrance_sparrow_full(kN, l, v, 0.0f, 0.2f, 1.5f), 0.0f);
  EXPECT_EQ(ward_anisotropic(kN, kX, kY, l, v, 0.0f, 0.1f, 0.2f), 0.0f);
}

TEST(BrdfRobustness, TinySigmaIsMirrorLikeAndHugeSigmaIsFlat) {
  const glm::vec3 l = spherical(deg(20), 0.0f);
  const glm::vec3 mirror = spherical(deg(20), kPi), off = spherical(deg(25), kPi);
  EXPECT_FLOAT_EQ(torrance_sparrow_simple(kN, l, mirror, 1.0f, 1e-6f), 1.0f);
  EXPECT_EQ(torrance_sparrow_simple(kN, l, off, 1.0f, 1e-6f), 0.0f);
  EXPECT_GT(torrance_sparrow_simple(kN, l, off, 1.0f, 10.0f), 0.999f);
}

}  // namespace
}  // namespace wtex::brdf

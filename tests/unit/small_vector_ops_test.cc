// The small-vector kernels (integrators/small_vector_ops.h) against the
// SUNDIALS serial vector's own kernels, on lengths 1, 2, 3, 18 and 100 and
// with the output aliasing an input, as CVODE calls them: bit for bit (the
// kernels round as the serial ones, so CVODE's results do not change).
#include "integrators/small_vector_ops.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <random>
#include <vector>

namespace aquasim::integrators {
namespace {

class SmallVectorOps : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    n_ = GetParam();
  }
  void TearDown() override {
    for (N_Vector v : vectors_) N_VDestroy(v);
    SUNContext_Free(&context_);
  }
  // A pair of vectors with equal random contents: one with the serial
  // vector's kernels, one (cloned, as CVODE makes its work vectors) with ours.
  std::pair<N_Vector, N_Vector> Pair() {
    N_Vector reference = N_VNew_Serial(n_, context_);
    N_Vector prototype = N_VNew_Serial(n_, context_);
    N_VEnableFusedOps_Serial(reference, SUNTRUE);
    N_VEnableFusedOps_Serial(prototype, SUNTRUE);
    UseSmallVectorOps(prototype);
    N_Vector small = N_VClone(prototype);
    vectors_.insert(vectors_.end(), {reference, prototype, small});
    std::uniform_real_distribution<double> value(-10.0, 10.0);
    for (int i = 0; i < n_; ++i) {
      NV_Ith_S(reference, i) = NV_Ith_S(small, i) = value(random_);
    }
    return {reference, small};
  }
  void ExpectEqual(N_Vector reference, N_Vector small) {
    for (int i = 0; i < n_; ++i) {
      EXPECT_EQ(NV_Ith_S(small, i), NV_Ith_S(reference, i)) << "component " << i;
    }
  }

  SUNContext context_ = nullptr;
  int n_ = 0;
  std::mt19937 random_{7};
  std::vector<N_Vector> vectors_;
};

TEST_P(SmallVectorOps, LinearSumIncludingInPlace) {
  for (const auto& [a, b] : {std::pair{1.0, 1.0},
                             {1.0, -1.0},
                             {-1.0, 1.0},
                             {-0.5, 2.0},
                             {0.0, 3.0},
                             {0.3, 0.3},
                             {0.3, -0.3},
                             {1.0, 0.7},
                             {-1.0, 0.7}}) {
    auto [rx, sx] = Pair();
    auto [ry, sy] = Pair();
    auto [rz, sz] = Pair();
    N_VLinearSum(a, rx, b, ry, rz);
    N_VLinearSum(a, sx, b, sy, sz);
    ExpectEqual(rz, sz);
    N_VLinearSum(a, rx, b, ry, ry);  // z = y
    N_VLinearSum(a, sx, b, sy, sy);
    ExpectEqual(ry, sy);
    N_VLinearSum(a, rx, b, ry, rx);  // z = x
    N_VLinearSum(a, sx, b, sy, sx);
    ExpectEqual(rx, sx);
  }
}

TEST_P(SmallVectorOps, ScaleAndWrmsNorm) {
  auto [rx, sx] = Pair();
  auto [rw, sw] = Pair();
  N_VScale(-1.7, rx, rx);
  N_VScale(-1.7, sx, sx);
  ExpectEqual(rx, sx);
  EXPECT_EQ(N_VWrmsNorm(sx, sw), N_VWrmsNorm(rx, rw));
}

TEST_P(SmallVectorOps, LinearCombinationIncludingIntoTheFirst) {
  for (const int count : {1, 2, 3, 6, 13}) {
    std::vector<N_Vector> rs, ss;
    std::vector<double> c;
    for (int k = 0; k < count; ++k) {
      auto [r, s] = Pair();
      rs.push_back(r);
      ss.push_back(s);
      c.push_back(k == 0 ? 1.0 : 0.5 + 0.25 * k);
    }
    auto [rz, sz] = Pair();
    ASSERT_EQ(N_VLinearCombination(count, c.data(), rs.data(), rz), 0);
    ASSERT_EQ(N_VLinearCombination(count, c.data(), ss.data(), sz), 0);
    ExpectEqual(rz, sz);
    // z = X[0], as CVODE's Nordsieck updates do, with c_0 = 1 and not.
    ASSERT_EQ(N_VLinearCombination(count, c.data(), rs.data(), rs[0]), 0);
    ASSERT_EQ(N_VLinearCombination(count, c.data(), ss.data(), ss[0]), 0);
    ExpectEqual(rs[0], ss[0]);
    c[0] = 0.7;
    c.back() = c[0];  // two terms: b = a
    ASSERT_EQ(N_VLinearCombination(count, c.data(), rs.data(), rs[0]), 0);
    ASSERT_EQ(N_VLinearCombination(count, c.data(), ss.data(), ss[0]), 0);
    ExpectEqual(rs[0], ss[0]);
  }
}

TEST_P(SmallVectorOps, ScaleAddMultiIncludingInPlace) {
  for (const int count : {1, 4}) {
    auto [rx, sx] = Pair();
    std::vector<N_Vector> ry, sy, rz, sz;
    std::vector<double> a;
    for (int k = 0; k < count; ++k) {
      auto [r, s] = Pair();
      ry.push_back(r);
      sy.push_back(s);
      auto [r2, s2] = Pair();
      rz.push_back(r2);
      sz.push_back(s2);
      a.push_back(k == 0 ? -1.0 : 1.0 - 0.3 * k);
    }
    ASSERT_EQ(N_VScaleAddMulti(count, a.data(), rx, ry.data(), rz.data()), 0);
    ASSERT_EQ(N_VScaleAddMulti(count, a.data(), sx, sy.data(), sz.data()), 0);
    for (int k = 0; k < count; ++k) ExpectEqual(rz[k], sz[k]);
    // Z = Y, as CVODE's step completion does.
    ASSERT_EQ(N_VScaleAddMulti(count, a.data(), rx, ry.data(), ry.data()), 0);
    ASSERT_EQ(N_VScaleAddMulti(count, a.data(), sx, sy.data(), sy.data()), 0);
    for (int k = 0; k < count; ++k) ExpectEqual(ry[k], sy[k]);
  }
}

TEST_P(SmallVectorOps, ClonesCarryTheKernels) {
  auto [reference, small] = Pair();
  N_Vector clone = N_VClone(small);
  vectors_.push_back(clone);
  EXPECT_EQ(clone->ops->nvlinearsum, small->ops->nvlinearsum);
  EXPECT_NE(clone->ops->nvlinearsum, reference->ops->nvlinearsum);
}

INSTANTIATE_TEST_SUITE_P(Lengths, SmallVectorOps, ::testing::Values(1, 2, 3, 18, 100));

}  // namespace
}  // namespace aquasim::integrators

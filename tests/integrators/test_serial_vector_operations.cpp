#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include <nvector/nvector_serial.h>

#include "integrators/serial_vector_operations.hpp"
#include "integrators/sundials_support.hpp"

namespace floatdyn {
namespace {

// Every replaced operation against SUNDIALS' own serial implementation of it (a plain N_VNew_Serial vector, whose
// fused operations are off, so the generic N_V* calls fall back to SUNDIALS' per-vector loops). Length 37: odd, so
// the vectorised loops' tails are exercised. Reductions may sum in another order: compared to 1e-14 relative.
class SerialVectorOperations : public ::testing::Test {
 protected:
  static constexpr sunindextype kLength = 37;
  static constexpr int kCount = 5;

  void SetUp() override {
    context_ = sundials::make_context();
    for (int k = 0; k < kCount; ++k) {
      ours_.push_back(sundials::make_vector(kLength, context_.get()));
      theirs_.emplace_back(N_VNew_Serial(kLength, context_.get()));
      for (sunindextype i = 0; i < kLength; ++i) {
        // Distinct, signed, no zeros, some with |x| below and above 1.
        const double value = std::sin(1.3 * static_cast<double>(i) + 0.7 * k) * (1.0 + 0.25 * k) + 0.05 * (k + 1);
        NV_Ith_S(ours_[static_cast<size_t>(k)].get(), i) = value;
        NV_Ith_S(theirs_[static_cast<size_t>(k)].get(), i) = value;
      }
    }
    for (sunindextype i = 0; i < kLength; ++i) {  // a mask with positive, zero and negative entries
      const double id = static_cast<double>(i % 3) - 1.0;
      NV_Ith_S(ours_[4].get(), i) = id;
      NV_Ith_S(theirs_[4].get(), i) = id;
    }
  }

  N_Vector a(int k) { return ours_[static_cast<size_t>(k)].get(); }
  N_Vector b(int k) { return theirs_[static_cast<size_t>(k)].get(); }

  void expect_equal_vectors(N_Vector x, N_Vector y, const char* what) {
    for (sunindextype i = 0; i < kLength; ++i)
      EXPECT_NEAR(NV_Ith_S(x, i), NV_Ith_S(y, i), 1e-14 * (1.0 + std::abs(NV_Ith_S(y, i)))) << what << " at " << i;
  }
  static void expect_equal_numbers(double x, double y, const char* what) {
    EXPECT_NEAR(x, y, 1e-14 * (1.0 + std::abs(y))) << what;
  }

  sundials::Context context_;
  std::vector<sundials::Vector> ours_, theirs_;
};

TEST_F(SerialVectorOperations, ElementWiseOperationsEqualSundials) {
  const std::vector<std::pair<const char*, std::function<void(std::function<N_Vector(int)>)>>> cases = {
      {"linear sum", [](auto v) { N_VLinearSum(0.3, v(0), -1.7, v(1), v(2)); }},
      {"linear sum in place", [](auto v) { N_VLinearSum(1.0, v(0), 2.5, v(1), v(0)); }},
      {"const", [](auto v) { N_VConst(-4.25, v(2)); }},
      {"prod", [](auto v) { N_VProd(v(0), v(1), v(2)); }},
      {"div", [](auto v) { N_VDiv(v(0), v(1), v(2)); }},
      {"scale", [](auto v) { N_VScale(-0.5, v(0), v(2)); }},
      {"abs", [](auto v) { N_VAbs(v(0), v(2)); }},
      {"inv", [](auto v) { N_VInv(v(1), v(2)); }},
      {"add const", [](auto v) { N_VAddConst(v(0), 0.125, v(2)); }},
      {"compare", [](auto v) { N_VCompare(0.6, v(0), v(2)); }},
  };
  for (const auto& [what, operation] : cases) {
    operation([this](int k) { return a(k); });
    operation([this](int k) { return b(k); });
    for (int k = 0; k < 3; ++k) expect_equal_vectors(a(k), b(k), what);
  }
}

TEST_F(SerialVectorOperations, ReductionsEqualSundials) {
  expect_equal_numbers(N_VDotProd(a(0), a(1)), N_VDotProd(b(0), b(1)), "dot");
  expect_equal_numbers(N_VMaxNorm(a(0)), N_VMaxNorm(b(0)), "max norm");
  expect_equal_numbers(N_VMin(a(0)), N_VMin(b(0)), "min");
  expect_equal_numbers(N_VL1Norm(a(0)), N_VL1Norm(b(0)), "l1 norm");
  expect_equal_numbers(N_VWrmsNorm(a(0), a(1)), N_VWrmsNorm(b(0), b(1)), "wrms norm");
  expect_equal_numbers(N_VWrmsNormMask(a(0), a(1), a(4)), N_VWrmsNormMask(b(0), b(1), b(4)), "wrms norm mask");
  expect_equal_numbers(N_VWL2Norm(a(0), a(1)), N_VWL2Norm(b(0), b(1)), "wl2 norm");
  expect_equal_numbers(N_VWSqrSumLocal(a(0), a(1)), N_VWSqrSumLocal(b(0), b(1)), "weighted square sum");
  expect_equal_numbers(N_VWSqrSumMaskLocal(a(0), a(1), a(4)), N_VWSqrSumMaskLocal(b(0), b(1), b(4)),
                       "weighted square sum mask");
  // The mask's zeros and negatives are left out: the masked sum is smaller than the whole one.
  EXPECT_LT(N_VWSqrSumMaskLocal(a(0), a(1), a(4)), N_VWSqrSumLocal(a(0), a(1)));
}

TEST_F(SerialVectorOperations, FusedOperationsEqualSundialsIncludingInPlace) {
  double c[4] = {0.5, -1.25, 2.0, 0.75};
  // z = sum c_k X_k into a separate vector and into X_0 (SUNDIALS allows z = X_0).
  for (int target : {3, 0}) {
    N_Vector xa[4] = {a(0), a(1), a(2), a(3)}, xb[4] = {b(0), b(1), b(2), b(3)};
    ASSERT_EQ(N_VLinearCombination(target == 3 ? 3 : 4, c, xa, a(target)), 0);
    ASSERT_EQ(N_VLinearCombination(target == 3 ? 3 : 4, c, xb, b(target)), 0);
    for (int k = 0; k < 4; ++k) expect_equal_vectors(a(k), b(k), "linear combination");
  }
  {  // into X_2: ours is element by element, so the sum is that of the inputs (SUNDIALS' fallback is not)
    std::vector<double> expected(kLength);
    for (sunindextype i = 0; i < kLength; ++i)
      expected[static_cast<size_t>(i)] =
          c[0] * NV_Ith_S(a(0), i) + c[1] * NV_Ith_S(a(1), i) + c[2] * NV_Ith_S(a(2), i) + c[3] * NV_Ith_S(a(3), i);
    N_Vector xa[4] = {a(0), a(1), a(2), a(3)};
    ASSERT_EQ(N_VLinearCombination(4, c, xa, a(2)), 0);
    for (sunindextype i = 0; i < kLength; ++i)
      EXPECT_NEAR(NV_Ith_S(a(2), i), expected[static_cast<size_t>(i)], 1e-14) << "linear combination into X_2";
    N_VScale(1.0, a(2), b(2));  // both sides equal again
  }
  {
    N_Vector ya[2] = {a(1), a(2)}, yb[2] = {b(1), b(2)}, za[2] = {a(3), a(2)}, zb[2] = {b(3), b(2)};
    ASSERT_EQ(N_VScaleAddMulti(2, c, a(0), ya, za), 0);
    ASSERT_EQ(N_VScaleAddMulti(2, c, b(0), yb, zb), 0);
    for (int k = 0; k < 4; ++k) expect_equal_vectors(a(k), b(k), "scale add multi");
  }
  {
    N_Vector ya[3] = {a(1), a(2), a(3)}, yb[3] = {b(1), b(2), b(3)};
    double da[3], db[3];
    ASSERT_EQ(N_VDotProdMulti(3, a(0), ya, da), 0);
    ASSERT_EQ(N_VDotProdMulti(3, b(0), yb, db), 0);
    for (int k = 0; k < 3; ++k) expect_equal_numbers(da[k], db[k], "dot multi");
  }
  {
    N_Vector xa[2] = {a(0), a(1)}, xb[2] = {b(0), b(1)}, ya[2] = {a(2), a(3)}, yb[2] = {b(2), b(3)};
    ASSERT_EQ(N_VLinearSumVectorArray(2, 0.5, xa, -2.0, ya, ya), 0);
    ASSERT_EQ(N_VLinearSumVectorArray(2, 0.5, xb, -2.0, yb, yb), 0);
    ASSERT_EQ(N_VScaleVectorArray(2, c, xa, xa), 0);
    ASSERT_EQ(N_VScaleVectorArray(2, c, xb, xb), 0);
    double na[2], nb[2];
    ASSERT_EQ(N_VWrmsNormVectorArray(2, xa, ya, na), 0);
    ASSERT_EQ(N_VWrmsNormVectorArray(2, xb, yb, nb), 0);
    for (int k = 0; k < 2; ++k) expect_equal_numbers(na[k], nb[k], "wrms norm array");
    ASSERT_EQ(N_VWrmsNormMaskVectorArray(2, xa, ya, a(4), na), 0);
    ASSERT_EQ(N_VWrmsNormMaskVectorArray(2, xb, yb, b(4), nb), 0);
    for (int k = 0; k < 2; ++k) expect_equal_numbers(na[k], nb[k], "wrms norm mask array");
    ASSERT_EQ(N_VConstVectorArray(2, 3.5, xa), 0);
    ASSERT_EQ(N_VConstVectorArray(2, 3.5, xb), 0);
    for (int k = 0; k < 4; ++k) expect_equal_vectors(a(k), b(k), "vector arrays");
  }
}

TEST_F(SerialVectorOperations, ClonesCarryTheOperationsAndTheSerialIdentity) {
  N_Vector clone = N_VClone(a(0));
  ASSERT_NE(clone, nullptr);
  EXPECT_EQ(N_VGetVectorID(clone), SUNDIALS_NVEC_SERIAL);
  EXPECT_EQ(clone->ops->nvlinearcombination, a(0)->ops->nvlinearcombination);
  EXPECT_NE(clone->ops->nvlinearsum, b(0)->ops->nvlinearsum);  // ours, not SUNDIALS' own
  N_VScale(2.0, a(0), clone);
  for (sunindextype i = 0; i < kLength; ++i) EXPECT_EQ(NV_Ith_S(clone, i), 2.0 * NV_Ith_S(a(0), i));
  N_VDestroy(clone);
}

}  // namespace
}  // namespace floatdyn

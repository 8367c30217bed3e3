// The compiled serial vector operations (core/src/serial_vector_ops.cpp) against SUNDIALS' own
// serial module, bit for bit: every operation IDA calls, on random vectors with repeated
// entries, zeros of both signs and the coefficients the module treats as special cases (1, -1,
// a = b, a = -b, 0), with z distinct from, or the same vector as, x and y.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "../../core/src/serial_vector_ops.hpp"

namespace {

constexpr sunindextype kN = 37;  // odd, so that vectorised loops have a remainder

class SerialVectorOps : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    ref_template_ = N_VNew_Serial(kN, ctx_);
    N_VEnableFusedOps_Serial(ref_template_, SUNTRUE);
    our_template_ = N_VNew_Serial(kN, ctx_);
    vsim::core::detail::use_compiled_vector_ops(our_template_);
  }
  void TearDown() override {
    for (N_Vector v : made_) N_VDestroy(v);
    N_VDestroy(ref_template_);
    N_VDestroy(our_template_);
    SUNContext_Free(&ctx_);
  }

  // A pair of vectors (SUNDIALS' operations, ours) holding the same random values.
  struct Pair {
    N_Vector ref, our;
  };
  Pair random_pair() {
    Pair p{N_VClone(ref_template_), N_VClone(our_template_)};
    made_.push_back(p.ref);
    made_.push_back(p.our);
    double* r = N_VGetArrayPointer(p.ref);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (sunindextype i = 0; i < kN; ++i) {
      const int kind = static_cast<int>(rng_() % 8);
      r[i] = kind == 0 ? 0.0 : kind == 1 ? -0.0 : kind == 2 ? 1.0 : u(rng_);
    }
    std::memcpy(N_VGetArrayPointer(p.our), r, sizeof(double) * kN);
    return p;
  }
  // Some entries of b equal to the matching entries of a, or to their negatives, so that
  // x - y and x + y give exact zeros (whose sign depends on the kernel).
  static void share_entries(const Pair& a, const Pair& b) {
    double* ar = N_VGetArrayPointer(a.ref);
    for (sunindextype i = 0; i < kN; i += 3) {
      const double v = (i % 2 == 0) ? ar[i] : -ar[i];
      N_VGetArrayPointer(b.ref)[i] = v;
      N_VGetArrayPointer(b.our)[i] = v;
    }
  }
  static bool same(const Pair& p) {
    return std::memcmp(N_VGetArrayPointer(p.ref), N_VGetArrayPointer(p.our), sizeof(double) * kN) ==
           0;
  }
  static bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

  SUNContext ctx_ = nullptr;
  N_Vector ref_template_ = nullptr, our_template_ = nullptr;
  std::vector<N_Vector> made_;
  std::mt19937_64 rng_{20261217};
};

const std::vector<double> kCoefficients = {1.0, -1.0, 0.0, -0.0, 2.5, -2.5, 0.3, 1e-300};

TEST_F(SerialVectorOps, LinearSumEveryCaseAndAliasing) {
  int cases = 0;
  for (double a : kCoefficients)
    for (double b : kCoefficients)
      for (int alias = 0; alias < 3; ++alias) {  // z distinct, z == x, z == y
        Pair x = random_pair(), y = random_pair(), z = random_pair();
        share_entries(x, y);
        const Pair& zz = alias == 0 ? z : alias == 1 ? x : y;
        N_VLinearSum(a, x.ref, b, y.ref, zz.ref);
        N_VLinearSum(a, x.our, b, y.our, zz.our);
        ASSERT_TRUE(same(zz)) << "a " << a << " b " << b << " alias " << alias;
        ++cases;
      }
  EXPECT_EQ(cases, 192);
}

TEST_F(SerialVectorOps, ElementwiseOperations) {
  for (double c : kCoefficients)
    for (int alias = 0; alias < 2; ++alias) {
      Pair x = random_pair(), z = random_pair();
      const Pair& zz = alias == 0 ? z : x;
      N_VScale(c, x.ref, zz.ref);
      N_VScale(c, x.our, zz.our);
      ASSERT_TRUE(same(zz)) << "scale " << c << " alias " << alias;
      N_VConst(c, z.ref);
      N_VConst(c, z.our);
      ASSERT_TRUE(same(z));
      N_VAddConst(x.ref, c, zz.ref);
      N_VAddConst(x.our, c, zz.our);
      ASSERT_TRUE(same(zz));
    }
  using Binary = std::function<void(N_Vector, N_Vector, N_Vector)>;
  for (const Binary& op : {Binary(N_VProd), Binary(N_VDiv)}) {
    Pair x = random_pair(), y = random_pair(), z = random_pair();
    op(x.ref, y.ref, z.ref);
    op(x.our, y.our, z.our);
    ASSERT_TRUE(same(z));
  }
  using Unary = std::function<void(N_Vector, N_Vector)>;
  for (const Unary& op : {Unary(N_VAbs), Unary(N_VInv)}) {
    Pair x = random_pair(), z = random_pair();
    op(x.ref, z.ref);
    op(x.our, z.our);
    ASSERT_TRUE(same(z));
  }
}

TEST_F(SerialVectorOps, ReductionsInTheSameOrder) {
  for (int k = 0; k < 20; ++k) {
    Pair x = random_pair(), w = random_pair(), id = random_pair();
    EXPECT_TRUE(same_bits(N_VDotProd(x.ref, w.ref), N_VDotProd(x.our, w.our)));
    EXPECT_TRUE(same_bits(N_VMaxNorm(x.ref), N_VMaxNorm(x.our)));
    EXPECT_TRUE(same_bits(N_VMin(x.ref), N_VMin(x.our)));
    EXPECT_TRUE(same_bits(N_VWrmsNorm(x.ref, w.ref), N_VWrmsNorm(x.our, w.our)));
    EXPECT_TRUE(
        same_bits(N_VWrmsNormMask(x.ref, w.ref, id.ref), N_VWrmsNormMask(x.our, w.our, id.our)));
    EXPECT_TRUE(same_bits(N_VWSqrSumLocal(x.ref, w.ref), N_VWSqrSumLocal(x.our, w.our)));
    EXPECT_TRUE(same_bits(N_VWSqrSumMaskLocal(x.ref, w.ref, id.ref),
                          N_VWSqrSumMaskLocal(x.our, w.our, id.our)));
  }
  // The norm is the closed form sqrt(sum (x w)^2 / n) on a vector of ones with weights 2.
  Pair x = random_pair(), w = random_pair();
  N_VConst(1.0, x.our);
  N_VConst(2.0, w.our);
  EXPECT_DOUBLE_EQ(N_VWrmsNorm(x.our, w.our), 2.0);
}

TEST_F(SerialVectorOps, FusedOperations) {
  for (int nvec = 1; nvec <= 6; ++nvec)
    for (double c0 : {1.0, 0.7})
      for (int alias = 0; alias < 2; ++alias) {  // z distinct, z == X[0]
        std::vector<Pair> xs;
        for (int i = 0; i < nvec; ++i) xs.push_back(random_pair());
        share_entries(xs[0], xs[nvec - 1]);
        Pair z = random_pair();
        std::vector<double> c = {c0, -1.0, 1.0, 0.25, -3.5, 1e-7};
        c.resize(static_cast<std::size_t>(nvec));
        std::vector<N_Vector> xr, xo;
        for (const Pair& p : xs) {
          xr.push_back(p.ref);
          xo.push_back(p.our);
        }
        const Pair& zz = alias == 0 ? z : xs[0];
        N_VLinearCombination(nvec, c.data(), xr.data(), zz.ref);
        N_VLinearCombination(nvec, c.data(), xo.data(), zz.our);
        ASSERT_TRUE(same(zz)) << "nvec " << nvec << " c0 " << c0 << " alias " << alias;
      }
  for (int nvec = 1; nvec <= 4; ++nvec)
    for (int alias = 0; alias < 2; ++alias) {  // Z distinct from Y, Z == Y
      Pair x = random_pair();
      std::vector<Pair> ys, zs;
      std::vector<N_Vector> yr, yo, zr, zo;
      std::vector<double> a = {1.0, -2.0, 0.5, -1.0};
      for (int i = 0; i < nvec; ++i) {
        ys.push_back(random_pair());
        zs.push_back(random_pair());
        yr.push_back(ys.back().ref);
        yo.push_back(ys.back().our);
        zr.push_back(zs.back().ref);
        zo.push_back(zs.back().our);
      }
      N_VScaleAddMulti(nvec, a.data(), x.ref, yr.data(), alias ? yr.data() : zr.data());
      N_VScaleAddMulti(nvec, a.data(), x.our, yo.data(), alias ? yo.data() : zo.data());
      for (int i = 0; i < nvec; ++i) ASSERT_TRUE(same(alias ? ys[i] : zs[i]));
    }
}

TEST_F(SerialVectorOps, VectorArrayOperations) {
  const int nvec = 3;
  for (double a : kCoefficients)
    for (double b : {1.0, -1.0, 2.5, -2.5, 0.0})
      for (int alias = 0; alias < 3; ++alias) {  // Z distinct, Z == X, Z == Y
        std::vector<Pair> xs, ys, zs;
        std::vector<N_Vector> xr, xo, yr, yo, zr, zo;
        for (int i = 0; i < nvec; ++i) {
          xs.push_back(random_pair());
          ys.push_back(random_pair());
          zs.push_back(random_pair());
          share_entries(xs.back(), ys.back());
          xr.push_back(xs.back().ref);
          xo.push_back(xs.back().our);
          yr.push_back(ys.back().ref);
          yo.push_back(ys.back().our);
          zr.push_back(zs.back().ref);
          zo.push_back(zs.back().our);
        }
        N_Vector* Zr = alias == 0 ? zr.data() : alias == 1 ? xr.data() : yr.data();
        N_Vector* Zo = alias == 0 ? zo.data() : alias == 1 ? xo.data() : yo.data();
        N_VLinearSumVectorArray(nvec, a, xr.data(), b, yr.data(), Zr);
        N_VLinearSumVectorArray(nvec, a, xo.data(), b, yo.data(), Zo);
        const auto& out = alias == 0 ? zs : alias == 1 ? xs : ys;
        for (int i = 0; i < nvec; ++i)
          ASSERT_TRUE(same(out[i])) << "a " << a << " b " << b << " alias " << alias;
      }
  std::vector<Pair> xs, zs;
  std::vector<N_Vector> xr, xo, zr, zo;
  for (int i = 0; i < nvec; ++i) {
    xs.push_back(random_pair());
    zs.push_back(random_pair());
    xr.push_back(xs.back().ref);
    xo.push_back(xs.back().our);
    zr.push_back(zs.back().ref);
    zo.push_back(zs.back().our);
  }
  std::vector<double> c = {1.0, -1.0, 0.3};
  N_VScaleVectorArray(nvec, c.data(), xr.data(), zr.data());
  N_VScaleVectorArray(nvec, c.data(), xo.data(), zo.data());
  for (int i = 0; i < nvec; ++i) ASSERT_TRUE(same(zs[i]));
  N_VScaleVectorArray(nvec, c.data(), xr.data(), xr.data());
  N_VScaleVectorArray(nvec, c.data(), xo.data(), xo.data());
  for (int i = 0; i < nvec; ++i) ASSERT_TRUE(same(xs[i]));
  N_VConstVectorArray(nvec, -0.0, zr.data());
  N_VConstVectorArray(nvec, -0.0, zo.data());
  for (int i = 0; i < nvec; ++i) ASSERT_TRUE(same(zs[i]));
  std::vector<double> nr(nvec), no(nvec);
  Pair id = random_pair();
  N_VWrmsNormVectorArray(nvec, xr.data(), zr.data(), nr.data());
  N_VWrmsNormVectorArray(nvec, xo.data(), zo.data(), no.data());
  for (int i = 0; i < nvec; ++i) EXPECT_TRUE(same_bits(nr[i], no[i]));
  N_VWrmsNormMaskVectorArray(nvec, xr.data(), xr.data(), id.ref, nr.data());
  N_VWrmsNormMaskVectorArray(nvec, xo.data(), xo.data(), id.our, no.data());
  for (int i = 0; i < nvec; ++i) EXPECT_TRUE(same_bits(nr[i], no[i]));
}

TEST_F(SerialVectorOps, ClonesInheritTheCompiledOperations) {
  N_Vector c = N_VClone(our_template_);
  EXPECT_EQ(c->ops->nvlinearcombination, our_template_->ops->nvlinearcombination);
  EXPECT_NE(c->ops->nvlinearcombination, ref_template_->ops->nvlinearcombination);
  EXPECT_EQ(c->ops->nvwrmsnormmask, our_template_->ops->nvwrmsnormmask);
  N_VDestroy(c);
}

TEST_F(SerialVectorOps, DenseMatrixZero) {
  SUNMatrix ref = SUNDenseMatrix(7, 5, ctx_), our = SUNDenseMatrix(7, 5, ctx_);
  vsim::core::detail::use_compiled_matrix_zero(our);
  for (sunindextype k = 0; k < 35; ++k)
    SM_DATA_D(ref)[k] = SM_DATA_D(our)[k] = 1.0 + static_cast<double>(k);
  ASSERT_EQ(SUNMatZero(ref), 0);
  ASSERT_EQ(SUNMatZero(our), 0);
  EXPECT_EQ(std::memcmp(SM_DATA_D(ref), SM_DATA_D(our), 35 * sizeof(double)), 0);
  EXPECT_EQ(SM_DATA_D(our)[34], 0.0);
  SUNMatDestroy(ref);
  SUNMatDestroy(our);
}

}  // namespace

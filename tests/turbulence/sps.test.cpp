// SPDX-License-Identifier: MIT
// SPS (Smagorinsky) stress, paper Eqs. 7-9 in the form of NOTES.md:
//   tau/rho = 2 nu_t S - 2/3 nu_t tr(S) I - 2/3 C_I dl^2 |S|^2 I,
//   nu_t = (C_s dl)^2 |S|, |S| = sqrt(2 S:S), S = (grad u + grad u^T) / 2.
// Expected values are worked out by hand below (C_s = 0.12, C_I = 0.0066, dl = 0.01 m, so
// (C_s dl)^2 = 1.44e-6 m^2 and C_I dl^2 = 6.6e-7 m^2). Tolerance 1e-12 relative in double
// (a dozen roundings); absolute margins are 1e-20 m^2/s^2, far below the 1e-5 values.
#include <catch2/catch.hpp>
#include <random>
#include <silt/core/pair.hpp>
#include <silt/turbulence/none.hpp>
#include <silt/turbulence/sps.hpp>
#include <stdexcept>
#include <string>

#include "support/errors.hpp"

namespace {

constexpr double spacing = 0.01;

template <int Dim>
using Mat = silt::Mat<Dim, double>;

using silt::test::invalid_argument_message;

}  // namespace

TEST_CASE("SPS stress of a pure shear matches the hand value", "[turbulence][sps]") {
  const silt::turbulence::Sps sps{};
  // u = (g y, 0): grad_u(0, 1) = du_x/dy = g = 10 1/s. S = [[0, 5], [5, 0]], S:S = 50,
  // |S| = sqrt(100) = 10, tr S = 0, nu_t = 1.44e-6 * 10 = 1.44e-5 m^2/s.
  // tau/rho = 2 nu_t S - 2/3 C_I dl^2 |S|^2 I: off-diagonal 2 * 1.44e-5 * 5 = 1.44e-4,
  // diagonal -2/3 * 6.6e-7 * 100 = -4.4e-5.
  Mat<2> grad_u = Mat<2>::Zero();
  grad_u(0, 1) = 10.0;
  const Mat<2> tau = sps.stress_over_density(grad_u, spacing);
  CHECK(tau(0, 1) == Approx(1.44e-4).epsilon(1e-12));
  CHECK(tau(1, 0) == Approx(1.44e-4).epsilon(1e-12));
  CHECK(tau(0, 0) == Approx(-4.4e-5).epsilon(1e-12));
  CHECK(tau(1, 1) == Approx(-4.4e-5).epsilon(1e-12));

  // The same shear in 3D (du_x/dz = -10): off-diagonal (0,2) = 2 nu_t S_02 = 2 * 1.44e-5 * (-5)
  // = -1.44e-4 (nu_t uses |S| = 10), diagonal -4.4e-5 on all three axes, the rest zero.
  Mat<3> grad_u3 = Mat<3>::Zero();
  grad_u3(0, 2) = -10.0;
  const Mat<3> tau3 = sps.stress_over_density(grad_u3, spacing);
  CHECK(tau3(0, 2) == Approx(-1.44e-4).epsilon(1e-12));
  CHECK(tau3(2, 0) == Approx(-1.44e-4).epsilon(1e-12));
  for (int d = 0; d < 3; ++d) CHECK(tau3(d, d) == Approx(-4.4e-5).epsilon(1e-12));
  CHECK(tau3(0, 1) == Approx(0.0).margin(1e-20));
  CHECK(tau3(1, 2) == Approx(0.0).margin(1e-20));

  // Float gives the same to float precision (1e-5 relative).
  const silt::Mat<2, float> tau_f =
      sps.stress_over_density(silt::Mat<2, float>(grad_u.cast<float>()), 0.01f);
  CHECK(tau_f(0, 1) == Approx(1.44e-4).epsilon(1e-5));
  CHECK(tau_f(0, 0) == Approx(-4.4e-5).epsilon(1e-5));
}

TEST_CASE("SPS stress of a pure extension matches the hand value", "[turbulence][sps]") {
  const silt::turbulence::Sps sps{};
  // 2D, grad u = diag(2, -1) (compressible: tr S = 1). S:S = 5, |S| = sqrt(10),
  // nu_t = 1.44e-6 sqrt(10) = 4.5536798e-6.
  // xx: 2 nu_t 2 - 2/3 nu_t 1 - 2/3 * 6.6e-7 * 10 = 1.8214719e-5 - 3.0357866e-6 - 4.4e-6
  //     = 1.0778933e-5;  yy: -2 nu_t - 3.0357866e-6 - 4.4e-6 = -1.6543146e-5.
  const Mat<2> grad_u = Eigen::Vector2d(2.0, -1.0).asDiagonal();
  const Mat<2> tau = sps.stress_over_density(grad_u, spacing);
  CHECK(tau(0, 0) == Approx(1.077893276880822e-05).epsilon(1e-12));
  CHECK(tau(1, 1) == Approx(-1.6543146215046575e-05).epsilon(1e-12));
  CHECK(tau(0, 1) == Approx(0.0).margin(1e-20));
  CHECK(tau(1, 0) == Approx(0.0).margin(1e-20));

  // 3D, incompressible grad u = diag(1, 1, -2): S:S = 6, |S| = sqrt(12), tr S = 0,
  // nu_t = 1.44e-6 sqrt(12) = 4.9883063e-6; xx = yy = 2 nu_t - 2/3 * 6.6e-7 * 12
  // = 9.9766126e-6 - 5.28e-6 = 4.6966127e-6, zz = -4 nu_t - 5.28e-6 = -2.5233225e-5.
  const Mat<3> grad_u3 = Eigen::Vector3d(1.0, 1.0, -2.0).asDiagonal();
  const Mat<3> tau3 = sps.stress_over_density(grad_u3, spacing);
  CHECK(tau3(0, 0) == Approx(4.696612651596732e-06).epsilon(1e-12));
  CHECK(tau3(1, 1) == Approx(4.696612651596732e-06).epsilon(1e-12));
  CHECK(tau3(2, 2) == Approx(-2.523322530319346e-05).epsilon(1e-12));
}

TEST_CASE("SPS stress vanishes for zero gradient and rigid rotation", "[turbulence][sps]") {
  const silt::turbulence::Sps sps{};
  CHECK(sps.stress_over_density(Mat<2>(Mat<2>::Zero()), spacing).norm() ==
        Approx(0.0).margin(1e-300));
  CHECK(sps.stress_over_density(Mat<3>(Mat<3>::Zero()), spacing).norm() ==
        Approx(0.0).margin(1e-300));
  // Rigid rotation u = omega x r: grad u antisymmetric, S = 0, so no eddy viscosity at all.
  Mat<2> spin2;
  spin2 << 0.0, -3.0, 3.0, 0.0;
  CHECK(sps.stress_over_density(spin2, spacing).norm() == Approx(0.0).margin(1e-20));
  Mat<3> spin3;  // omega = (1, -2, 0.5)
  spin3 << 0.0, -0.5, -2.0, 0.5, 0.0, -1.0, 2.0, 1.0, 0.0;
  CHECK(sps.stress_over_density(spin3, spacing).norm() == Approx(0.0).margin(1e-20));
}

TEST_CASE("SPS stress is symmetric and depends only on the strain rate", "[turbulence][sps]") {
  const silt::turbulence::Sps sps{};
  std::mt19937 rng(20240611);  // fixed seed
  std::uniform_real_distribution<double> uniform(-5.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    Mat<3> grad_u;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) grad_u(a, b) = uniform(rng);
    const Mat<3> tau = sps.stress_over_density(grad_u, spacing);
    // Magnitude scale: nu_t |S| ~ 1.44e-6 * 100 = 1e-4; 1e-18 is ~1e4 roundings of it.
    CHECK((tau - tau.transpose()).norm() == Approx(0.0).margin(1e-18));
    // Adding a rotation changes nothing (the stress sees only S).
    Mat<3> spin;
    spin << 0.0, -1.0, 2.0, 1.0, 0.0, -0.7, -2.0, 0.7, 0.0;
    CHECK((sps.stress_over_density(Mat<3>(grad_u + spin), spacing) - tau).norm() ==
          Approx(0.0).margin(1e-18));
  }
}

TEST_CASE("SPS pair term of an isotropic stress is the pressure term", "[turbulence][sps]") {
  // tau = -p I gives (1/rho) div tau = -(1/rho) grad p, whose symmetric SPH form is
  // -m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij. The stored field is tau / rho = -(p/rho) I.
  const silt::turbulence::Sps sps{};
  const silt::PairConstants<2, double> k{0.02,   4e-6, 20.0,
                                         1000.0, 0.01, silt::Vec<2, double>::Zero()};
  const silt::Vec<2, double> r(0.012, -0.005), grad_w = -2e6 * r;
  const double rho_i = 1000.0, rho_j = 1010.0, p_i = 150.0, p_j = 230.0, m_j = 0.1;
  const silt::Pair<2, double> pair{
      0,   1,   r, r.squaredNorm(), grad_w, silt::Vec<2, double>::Zero(), rho_i, rho_j, p_i,
      p_j, m_j, k};
  const Mat<2> tau_i = -(p_i / rho_i) * Mat<2>::Identity();
  const Mat<2> tau_j = -(p_j / rho_j) * Mat<2>::Identity();
  const silt::Vec<2, double> a = sps.acceleration(pair, tau_i, tau_j);
  const silt::Vec<2, double> expected =
      -m_j * (p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j)) * grad_w;
  CHECK(a.x() == Approx(expected.x()).epsilon(1e-12));
  CHECK(a.y() == Approx(expected.y()).epsilon(1e-12));
}

TEST_CASE("SPS policy metadata and validation", "[turbulence][sps]") {
  STATIC_REQUIRE(silt::turbulence::Sps::enabled);
  STATIC_REQUIRE_FALSE(silt::turbulence::None::enabled);
  CHECK_NOTHROW(silt::turbulence::Sps{}.validate());
  CHECK_THAT(invalid_argument_message([] {
               silt::turbulence::Sps{-0.1, 0.0066}.validate();
             }),
             Catch::Contains("Sps.smagorinsky_constant"));
  CHECK_THAT(invalid_argument_message([] {
               silt::turbulence::Sps{0.12, 2.0}.validate();
             }),
             Catch::Contains("Sps.blin_constant"));
}

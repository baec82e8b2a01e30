// SPDX-License-Identifier: MIT
// delta-SPH density diffusion (Molteni & Colagrossi 2009) with the first-order hydrostatic
// correction of Fourtakas et al. (2019) as documented in silt/diffusion/delta_sph.hpp:
//   D_i = delta h c0 2 (rho_j - rho_i - rho^H_ji) (-r_ij . grad_i W_ij) / (r^2 + 0.01 h^2) m_j /
//   rho_j, rho^H_ji = p^H_ji / c0^2,  p^H_ji = -rho0 g . r_ij.
// Pairs are built by hand with grad_i W_ij = -2e6 r_ij (a negative gradient factor, as every
// kernel has). Tolerance 1e-12 relative (a dozen double roundings); "zero" means below 1e-9 of
// the uncorrected rate of the same pair (the hydrostatic difference 0.245 is cancelled by a
// subtraction of numbers ~1e3, which leaves ~1e-13 of density, i.e. ~1e-11 relative).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <silt/core/pair.hpp>
#include <silt/diffusion/delta_sph.hpp>
#include <silt/diffusion/none.hpp>
#include <stdexcept>

namespace {

using Vec2 = silt::Vec<2, double>;

// h = 0.02 m, eta^2 = 4e-6 m^2, c0 = 20 m/s, rho0 = 1000 kg/m^3, g = (0, -9.81) m/s^2.
silt::PairConstants<2, double> constants() {
  return {0.02, 4e-6, 20.0, 1000.0, 0.01, Vec2(0.0, -9.81)};
}

silt::Pair<2, double> make_pair(const silt::PairConstants<2, double>& k, const Vec2& r_ij,
                                double rho_i, double rho_j) {
  return {0, 1,   r_ij, r_ij.squaredNorm(), Vec2(-2e6 * r_ij), Vec2::Zero(), rho_i, rho_j, 0,
          0, 0.1, k};
}

}  // namespace

TEST_CASE("delta-SPH is zero for equal densities without the correction", "[diffusion]") {
  const auto k = constants();
  const silt::diffusion::DeltaSph plain{0.1, false};
  for (const Vec2& r : {Vec2(0.0, 0.01), Vec2(0.012, -0.007), Vec2(-0.02, 0.0)})
    CHECK(plain.density_rate(make_pair(k, r, 1003.0, 1003.0)) == Approx(0.0).margin(1e-300));
}

TEST_CASE("delta-SPH matches the hand value and raises rho_i next to a denser neighbour",
          "[diffusion]") {
  const auto k = constants();
  // i 0.01 m above j, rho_j - rho_i = 5: r.gradW = -2e6 * 1e-4 = -200, r^2 + eta^2 = 1.04e-4,
  // D = 0.1 * 0.02 * 20 * 2 * 5 * 200 / 1.04e-4 * 0.1 / 1005 = 76.540375.
  const auto pair = make_pair(k, Vec2(0.0, 0.01), 1000.0, 1005.0);
  const silt::diffusion::DeltaSph plain{0.1, false};
  CHECK(plain.density_rate(pair) == Approx(76.54037504783773).epsilon(1e-12));
  // With the correction the hydrostatic part, 1000 * 9.81 * 0.01 / 400 = 0.24525, is removed:
  // D = ... * (5 - 0.24525) ... = 72.786070.
  const silt::diffusion::DeltaSph corrected{0.1, true};
  CHECK(corrected.density_rate(pair) == Approx(72.78606965174127).epsilon(1e-12));
  // Sign: a denser neighbour raises rho_i, a lighter one lowers it (in any direction).
  for (const Vec2& r : {Vec2(0.0, 0.01), Vec2(0.013, 0.004), Vec2(-0.009, -0.011)}) {
    CHECK(plain.density_rate(make_pair(k, r, 1000.0, 1002.0)) > 0);
    CHECK(plain.density_rate(make_pair(k, r, 1002.0, 1000.0)) < 0);
  }
  // Linear in delta.
  CHECK(silt::diffusion::DeltaSph{0.05, false}.density_rate(pair) ==
        Approx(0.5 * 76.54037504783773).epsilon(1e-12));
}

TEST_CASE("delta-SPH with the hydrostatic correction vanishes in hydrostatic equilibrium",
          "[diffusion]") {
  const auto k = constants();
  const silt::diffusion::DeltaSph corrected{0.1, true};
  const silt::diffusion::DeltaSph plain{0.1, false};
  // Water at rest: j below i by dz is denser by rho0 |g| dz / c0^2 (p_j - p_i = rho0 |g| dz
  // through the linearised equation of state). That is rho_j - rho_i = -rho0 g . r_ij / c0^2.
  for (const Vec2& r : {Vec2(0.0, 0.01), Vec2(0.006, 0.015), Vec2(0.01, -0.012), Vec2(0.03, 0.0)}) {
    const double rho_i = 1001.3;
    const double rho_j = rho_i - 1000.0 * k.gravity.dot(r) / (20.0 * 20.0);
    INFO("r_ij = " << r.transpose());
    const auto pair = make_pair(k, r, rho_i, rho_j);
    const double scale = std::abs(plain.density_rate(pair));
    if (r.y() != 0.0) REQUIRE(scale > 1.0);  // the uncorrected term would diffuse the column
    CHECK(corrected.density_rate(pair) == Approx(0.0).margin(1e-9 * std::max(scale, 1.0)));
  }
  // The correction has the right sign: in a column with *uniform* density the corrected term
  // sees the particle below as too light and lowers rho_i of the particle above.
  CHECK(corrected.density_rate(make_pair(k, Vec2(0.0, 0.01), 1000.0, 1000.0)) < 0);
}

TEST_CASE("delta-SPH first-order correction in a Tait hydrostatic column leaves 3 g r over c0^2",
          "[diffusion]") {
  // Two particles in exact Tait hydrostatic equilibrium (rho_j from the Tait inverse of
  // p_j - p_i = rho0 g r): Fourtakas' exact correction would cancel the term; the documented
  // first-order form p^H / c0^2 leaves the fraction
  //   (rho^H_exact - rho^H_first) / rho^H_exact ~ -(gamma - 1) / (2 gamma) x,  x = gamma g r /
  //   c0^2,
  // i.e. about -3 g r / c0^2 for gamma = 7 (from (1+x)^(1/gamma) - 1 = x/gamma (1 + (1/gamma - 1)
  // x/2
  // + ...)). Case: |r_ij| = 3h vertical, c0 = 10 sqrt(g h): x = 0.21, estimate -0.090 (exact
  // -0.0867). Tolerance 10% of the estimate: the next term of the series is O(x) = 20% of the
  // first-order one times a coefficient 0.2, so about 4%.
  // (The header's comment claims this fraction is below 1e-3 at c0 >= 10 sqrt(g h), |r| < 3h;
  // that is wrong by a factor ~90, see the report.)
  const double h = 0.02, g = 9.81, gamma = 7.0, rho0 = 1000.0;
  const double c0 = 10.0 * std::sqrt(g * h);
  const silt::PairConstants<2, double> k{h, 0.01 * h * h, c0, rho0, h / 2, Vec2(0.0, -g)};
  const Vec2 r(0.0, 3.0 * h);               // i above j
  const double p_hydro = rho0 * g * r.y();  // p_j - p_i
  const double stiffness = c0 * c0 * rho0 / gamma;
  const double rho_i = rho0;
  const double rho_j = rho0 * std::pow(1.0 + p_hydro / stiffness, 1.0 / gamma);  // Tait inverse
  const auto pair = make_pair(k, r, rho_i, rho_j);
  const double uncorrected = silt::diffusion::DeltaSph{0.1, false}.density_rate(pair);
  const double corrected = silt::diffusion::DeltaSph{0.1, true}.density_rate(pair);
  INFO("uncorrected " << uncorrected << ", corrected " << corrected);
  REQUIRE(uncorrected > 0);
  const double x = gamma * g * r.y() / (c0 * c0);
  CHECK(corrected / uncorrected == Approx(-(gamma - 1) / (2 * gamma) * x).epsilon(0.1));
}

TEST_CASE("delta-SPH policy metadata and validation", "[diffusion]") {
  STATIC_REQUIRE(silt::diffusion::DeltaSph::enabled);
  STATIC_REQUIRE_FALSE(silt::diffusion::None::enabled);
  CHECK_NOTHROW(silt::diffusion::DeltaSph{}.validate());
  CHECK_THROWS_WITH(silt::diffusion::DeltaSph{-0.1}.validate(),
                    Catch::Contains("DeltaSph.coefficient"));
  CHECK_THROWS_AS(silt::diffusion::DeltaSph{1.5}.validate(), std::invalid_argument);
}

// SPDX-License-Identifier: MIT
// Rheology policies against hand values: the Papanastasiou regularisation, Newtonian, Bingham,
// Herschel-Bulkley and mu(I) (the paper's Eqs. 12-15 in the form of NOTES.md). The literal
// references were computed with mpmath at 40 digits; the mu(I) ones are also recomputed in the
// test from Eqs. 12-14 (I, then mu(I), then mu(I) p / |gamma_dot|), not from the header's form.
// Tolerances: 1e-12 relative in double (a dozen roundings, expm1, sqrt), 1e-5 in float (float
// epsilon 6e-8 times the same dozen operations, with margin).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <silt/core/family.hpp>
#include <silt/rheology/bingham.hpp>
#include <silt/rheology/concept.hpp>
#include <silt/rheology/herschel_bulkley.hpp>
#include <silt/rheology/mu_i.hpp>
#include <silt/rheology/newtonian.hpp>
#include <silt/rheology/papanastasiou.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/errors.hpp"

namespace {

using silt::rheology::Bingham;
using silt::rheology::HerschelBulkley;
using silt::rheology::MuI;
using silt::rheology::Newtonian;
using silt::rheology::regularised_yield_viscosity;
using silt::test::invalid_argument_message;

template <class Scalar>
silt::rheology::State<Scalar> state(double strain_rate, double pressure) {
  return {static_cast<Scalar>(strain_rate), static_cast<Scalar>(pressure), Scalar(1500)};
}

template <class Scalar>
constexpr double tolerance = sizeof(Scalar) == sizeof(double) ? 1e-12 : 1e-5;

// Extreme states of the brief: every rheology must stay finite and within [0, eta_max] there.
const std::vector<double> extreme_pressures{-1e6, -1, 0, 1e-30, 1, 1e6, 1e12};
const std::vector<double> extreme_strain_rates{0, 1e-300, 1e-12, 1e-6, 1, 1e6, 1e12};

// The points of the grid where viscosity() is not finite or leaves [0, eta_max], as text.
template <class Scalar, class Rheology>
std::string out_of_bounds(const Rheology& rheology) {
  std::ostringstream bad;
  const auto cap = static_cast<Scalar>(rheology.max_viscosity());
  for (const double p : extreme_pressures) {
    for (const double gd : extreme_strain_rates) {
      const Scalar eta = rheology.viscosity(state<Scalar>(gd, p));
      if (!std::isfinite(eta) || !(eta >= Scalar(0)) || !(eta <= cap)) {
        bad << "(p " << p << ", gd " << gd << ") -> " << eta << "; ";
      }
    }
  }
  return bad.str();
}

// Glass beads of the granular dam break (NOTES.md, Lajeunesse et al. 2005).
const double pi = std::acos(-1.0);
const double mu_s = std::tan(20.90 * pi / 180);  // 0.38186286741871881535
const double mu_2 = std::tan(32.76 * pi / 180);  // 0.64346838485846082179
constexpr double i0 = 0.279, diameter = 1.15e-3, rho_s = 2500, alpha_r = 1e-6;

MuI beads(double eta_max, double solid_fraction = 1.0) {
  return {mu_s, mu_2, i0, diameter, rho_s, alpha_r, solid_fraction, eta_max};
}

// Eqs. 12-14 spelled out: eta = mu(I) p / |gamma_dot|, the target for |gamma_dot| >> alpha_r.
double eta_from_eqs_12_to_14(double p, double gd, double solid_fraction = 1.0) {
  const double inertial = gd * diameter / std::sqrt(p / (solid_fraction * rho_s));
  const double friction = mu_s + (mu_2 - mu_s) / (1 + i0 / inertial);
  return friction * p / gd;
}

struct NoCap {  // lacks max_viscosity()
  using family = silt::family::rheology;
  template <class Scalar>
  Scalar viscosity(const silt::rheology::State<Scalar>&) const {
    return Scalar(0);
  }
  void validate() const {}
};
struct WrongFamily : Newtonian {
  using family = silt::family::viscosity;
};

}  // namespace

static_assert(silt::RheologyPolicy<Newtonian, double> && silt::RheologyPolicy<Newtonian, float>);
static_assert(silt::RheologyPolicy<Bingham, double> && silt::RheologyPolicy<Bingham, float>);
static_assert(silt::RheologyPolicy<HerschelBulkley, double> &&
              silt::RheologyPolicy<HerschelBulkley, float>);
static_assert(silt::RheologyPolicy<MuI, double> && silt::RheologyPolicy<MuI, float>);
static_assert(!silt::RheologyPolicy<NoCap, double> && !silt::RheologyPolicy<WrongFamily, double>);

TEMPLATE_TEST_CASE("regularised_yield_viscosity matches Papanastasiou 1987", "[rheology]", float,
                   double) {
  using S = TestType;
  const double eps = tolerance<S>;
  // tau_y = 10 Pa, m = 100 s: tau_y m = 1000 at rest; 10 (1 - e^-1) / 0.01 = 632.12055882855768;
  // 10 (1 - e^-0.1) / 1e-3 = 951.62581964040427; 10 (1 - e^-100) / 1 = 10.
  CHECK(regularised_yield_viscosity(S(10), S(100), S(0)) == Approx(1000).epsilon(eps));
  CHECK(regularised_yield_viscosity(S(10), S(100), S(0.01)) ==
        Approx(632.1205588285576784).epsilon(eps));
  CHECK(regularised_yield_viscosity(S(10), S(100), S(1e-3)) ==
        Approx(951.62581964040426836).epsilon(eps));
  CHECK(regularised_yield_viscosity(S(10), S(100), S(1)) == Approx(10).epsilon(eps));
  // Either side of the series threshold m gd = 1e-8: 2e6 (1 - e^-1e-6) / 1e-6 = 1999999.0000003333
  // (expm1 branch) and 2e6 (1 - e^-1e-9) / 1e-9 = 1999999.9990000000 (series branch; the
  // leading term alone, 2e6, would be 5e-10 off: the tolerance 1e-14 catches it).
  CHECK(regularised_yield_viscosity(S(2), S(1e6), S(1e-12)) ==
        Approx(1999999.0000003333333).epsilon(eps));
  CHECK(regularised_yield_viscosity(2.0, 1e6, 1e-15) ==
        Approx(1999999.9990000000003).epsilon(1e-14));
  CHECK(regularised_yield_viscosity(S(0), S(100), S(0)) == Approx(0).margin(1e-300));
  // Monotone decreasing over 20 decades, through the series threshold (10^0.25 per step).
  S previous = regularised_yield_viscosity(S(3), S(1e3), S(0));
  for (int k = -64; k <= 16; ++k) {
    const S eta =
        regularised_yield_viscosity(S(3), S(1e3), static_cast<S>(std::pow(10.0, k / 4.0)));
    REQUIRE(std::isfinite(eta));
    CHECK(eta <= previous * (1 + 4 * std::numeric_limits<S>::epsilon()));  // rounding: 4 ulp
    previous = eta;
  }
  for (const double gd : extreme_strain_rates) {
    const S eta = regularised_yield_viscosity(S(1e12), S(1e6), static_cast<S>(gd));
    CHECK(std::isfinite(eta));
    CHECK(eta <= S(1e18) * S(1 + 1e-6));
  }
}

TEMPLATE_TEST_CASE("Newtonian viscosity is constant", "[rheology][newtonian]", float, double) {
  using S = TestType;
  const Newtonian water{};
  const Newtonian oil{0.012};
  for (const double p : extreme_pressures) {
    for (const double gd : extreme_strain_rates) {
      CHECK(water.viscosity(state<S>(gd, p)) == Approx(1e-3).epsilon(tolerance<S>));
      CHECK(oil.viscosity(state<S>(gd, p)) == Approx(0.012).epsilon(tolerance<S>));
    }
  }
  CHECK(water.max_viscosity() == Approx(1e-3).epsilon(1e-15));
  CHECK(oil.max_viscosity() == Approx(0.012).epsilon(1e-15));
}

TEMPLATE_TEST_CASE("Bingham matches hand values, its limits and Herschel-Bulkley with n = 1",
                   "[rheology][bingham]", float, double) {
  using S = TestType;
  const double eps = tolerance<S>;
  const Bingham bingham{10.0, 0.1, 100.0, 1e3};  // tau_y, mu_p, m, eta_max
  // mu_p + tau_y (1 - exp(-m gd)) / gd: 0.1 + 632.12055882855768, 0.1 + 951.62581964040427,
  // 0.1 + 10 / 3 (e^-300 is negligible); at rest 0.1 + 1000 is capped at 1000.
  CHECK(bingham.viscosity(state<S>(0.01, 0)) == Approx(632.2205588285576784).epsilon(eps));
  CHECK(bingham.viscosity(state<S>(1e-3, 0)) == Approx(951.72581964040426836).epsilon(eps));
  CHECK(bingham.viscosity(state<S>(3, 0)) == Approx(3.4333333333333333333).epsilon(eps));
  CHECK(bingham.viscosity(state<S>(0, 0)) == Approx(1000).epsilon(eps));
  CHECK(bingham.max_viscosity() == Approx(1000).epsilon(1e-15));
  CHECK(out_of_bounds<S>(bingham).empty());
  // tau_y -> 0: the yield term is at most tau_y m, so |eta - mu_p| <= tau_y m; tau_y = 0 is
  // the Newtonian mu_p exactly.
  for (const double tau_y : {1e-3, 1e-6, 1e-9, 0.0}) {
    const Bingham weak{tau_y, 0.1, 100.0, 1e3};
    for (const double gd : extreme_strain_rates) {
      CHECK(weak.viscosity(state<S>(gd, 0)) == Approx(0.1).margin(tau_y * 100 + 0.1 * eps));
    }
  }
  // Bingham is Herschel-Bulkley with K = mu_p, n = 1.
  const HerschelBulkley hb{0.1, 1.0, 10.0, 100.0, 1e3};
  for (const double gd : extreme_strain_rates) {
    for (const double more : {1.0, 3.7}) {
      CHECK(bingham.viscosity(state<S>(gd * more, 5)) ==
            Approx(hb.viscosity(state<S>(gd * more, 5))).epsilon(eps));
    }
  }
}

TEMPLATE_TEST_CASE("Herschel-Bulkley matches hand values and caps the n < 1 singularity",
                   "[rheology][herschel_bulkley]", float, double) {
  using S = TestType;
  const double eps = tolerance<S>;
  // Shear-thinning K = 2, n = 0.5, tau_y = 5, m = 1000, eta_max = 1e4:
  // 2/sqrt(4) + 5/4 = 2.25; 2/sqrt(0.25) + 5/0.25 = 24; 2/0.1 + 5 (1 - e^-10)/0.01 = 519.97730.
  const HerschelBulkley thinning{2.0, 0.5, 5.0, 1000.0, 1e4};
  CHECK(thinning.viscosity(state<S>(4, 0)) == Approx(2.25).epsilon(eps));
  CHECK(thinning.viscosity(state<S>(0.25, 0)) == Approx(24).epsilon(eps));
  CHECK(thinning.viscosity(state<S>(0.01, 0)) == Approx(519.97730003511875757).epsilon(eps));
  // gd^(n-1) is infinite at rest and 2e6 at 1e-12: the cap.
  CHECK(thinning.viscosity(state<S>(0, 0)) == Approx(1e4).epsilon(eps));
  CHECK(thinning.viscosity(state<S>(1e-12, 0)) == Approx(1e4).epsilon(eps));
  // Shear-thickening K = 0.5, n = 2: 0.5 * 4 + 5/4 = 3.25; at rest 0 + tau_y m = 5000;
  // 0.5 * 1e12 is capped.
  const HerschelBulkley thickening{0.5, 2.0, 5.0, 1000.0, 1e4};
  CHECK(thickening.viscosity(state<S>(4, 0)) == Approx(3.25).epsilon(eps));
  CHECK(thickening.viscosity(state<S>(0, 0)) == Approx(5000).epsilon(eps));
  CHECK(thickening.viscosity(state<S>(1e12, 0)) == Approx(1e4).epsilon(eps));
  // Pure power law at rest: the cap, and with K = 0 no 0 * inf: 0.
  CHECK(HerschelBulkley{2.0, 0.5, 0.0, 1.0, 50.0}.viscosity(state<S>(0, 0)) ==
        Approx(50).epsilon(eps));
  CHECK(HerschelBulkley{0.0, 0.5, 0.0, 1.0, 50.0}.viscosity(state<S>(0, 0)) ==
        Approx(0).margin(1e-30));
  for (const double n : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    INFO("n = " << n);
    CHECK(out_of_bounds<S>(HerschelBulkley{2.0, n, 5.0, 1000.0, 1e4}) == "");
    CHECK(out_of_bounds<S>(HerschelBulkley{0.0, n, 0.0, 1000.0, 1e4}) == "");
  }
}

TEMPLATE_TEST_CASE("mu(I) matches Eqs. 12-14 at hand-computed points", "[rheology][mu_i]", float,
                   double) {
  using S = TestType;
  const double eps = tolerance<S>;
  const MuI uncapped = beads(1e12);
  struct Point {
    double p, gd, inertial, friction, eta;
  };
  // (p Pa, gd 1/s) -> I (Eq. 12), mu(I) (Eq. 13), eta = mu(I) p / gd (Eq. 14); exp(-gd/alpha_r)
  // is below 1e-4000 at all of them.
  for (const Point& at :
       {Point{1000, 10, 0.018183096545968181159, 0.39786915591847206995, 39.786915591847206995},
        Point{50, 0.5, 0.0040658639918226482653, 0.38562048212513606882, 38.562048212513606882},
        Point{1e5, 30, 0.0054549289637904543477, 0.38687961829509787, 1289.5987276503262333},
        Point{10, 200, 3.6366193091936362318, 0.62482818171248164737, 0.031241409085624082368}}) {
    INFO("p = " << at.p << ", gd = " << at.gd);
    const auto s = state<S>(at.gd, at.p);
    CHECK(uncapped.inertial_number(s) == Approx(at.inertial).epsilon(eps));
    CHECK(uncapped.friction_coefficient(uncapped.inertial_number(s)) ==
          Approx(at.friction).epsilon(eps));
    CHECK(uncapped.viscosity(s) == Approx(at.eta).epsilon(eps));
    CHECK(uncapped.viscosity(s) == Approx(eta_from_eqs_12_to_14(at.p, at.gd)).epsilon(eps));
  }
  // Where the regularisation matters (gd = 2 alpha_r, p = 1 Pa), from the NOTES.md form:
  // 0.38186286741871881535 (1 - e^-2) / 2e-6 + 0.26160551743974200644 * 1.15e-3 /
  // (0.279 * 0.02 + 2.3e-9) = 165037.81 + 53.915 = 165091.72796462409031.
  const double regularised =
      mu_s * (1 - std::exp(-2.0)) / 2e-6 +
      (mu_2 - mu_s) * diameter / (i0 * std::sqrt(1 / rho_s) + diameter * 2e-6);
  CHECK(uncapped.viscosity(state<S>(2e-6, 1)) == Approx(165091.72796462409031).epsilon(eps));
  CHECK(uncapped.viscosity(state<S>(2e-6, 1)) == Approx(regularised).epsilon(eps));
  // At rest: mu_s p / alpha_r + (mu_2 - mu_s) D sqrt(p rho_s) / I0 = 381862869.12366447 (p = 1000).
  CHECK(uncapped.viscosity(state<S>(0, 1000)) == Approx(381862869.12366447147).epsilon(eps));
}

TEMPLATE_TEST_CASE("mu(I) tends to its limits and equals mu(I) p / gd for gd >> alpha_r",
                   "[rheology][mu_i]", float, double) {
  using S = TestType;
  const double eps = tolerance<S>;
  const MuI uncapped = beads(1e30);
  // gd >> alpha_r (exp(-gd/alpha_r) < e^-100): eta = mu(I) p / gd with the members' I and mu.
  for (const double p : {1e-30, 1.0, 1e3, 1e6, 1e12}) {
    for (const double gd : {1e-4, 1.0, 1e3, 1e6, 1e12}) {
      INFO("p = " << p << ", gd = " << gd);
      const auto s = state<S>(gd, p);
      const S via_friction =
          uncapped.friction_coefficient(uncapped.inertial_number(s)) * s.pressure / s.strain_rate;
      // Below the smallest normal Scalar (p = 1e-30, gd = 1e12 in float) compare absolutely.
      CHECK(uncapped.viscosity(s) ==
            Approx(via_friction).epsilon(eps).margin(std::numeric_limits<S>::min()));
    }
  }
  // I -> infinity (p = 1 Pa, I = 0.0575 gd): eta gd / (mu_2 p) -> 1, its deficit
  // (mu_2 - mu_s)/mu_2 (I0/I) / (1 + I0/I) below (mu_2 - mu_s)/mu_2 I0/I and shrinking.
  double previous_deficit = 1;
  for (const double gd : {1e3, 1e6, 1e9}) {
    const S inertial = uncapped.inertial_number(state<S>(gd, 1));
    CHECK(inertial == Approx(0.0575 * gd).epsilon(eps));
    const double deficit = 1 - uncapped.viscosity(state<S>(gd, 1)) * gd / mu_2;
    CHECK(deficit >= -eps);
    CHECK(deficit <= (mu_2 - mu_s) / mu_2 * i0 / inertial + eps);
    CHECK(deficit <= previous_deficit);
    previous_deficit = deficit;
  }
  // I -> 0 (gd -> 0 at p = 1000 Pa): eta -> mu_s p (1 - exp(-gd/alpha_r)) / gd; the rest,
  // (mu_2 - mu_s) p D / (I0 sqrt(p/rho_s) + D gd) <= 1.7 Pa s, is 4.5e-9 of it. 1 - exp(-x) is
  // taken as -expm1(-x): 1 - std::exp(-1e-9) would lose 7 digits to cancellation.
  for (const double gd : {1e-9, 1e-12, 1e-15, 0.0}) {
    INFO("gd = " << gd);
    const double branch =
        gd > 0 ? -mu_s * 1000 * std::expm1(-gd / alpha_r) / gd : mu_s * 1000 / alpha_r;
    CHECK(uncapped.viscosity(state<S>(gd, 1000)) == Approx(branch).epsilon(1e-8 + eps));
    CHECK(uncapped.inertial_number(state<S>(gd, 1000)) <= S(1e-10));
    // With a cap of 1e4 Pa s (the branch is 3.8e8 or more): the cap.
    CHECK(beads(1e4).viscosity(state<S>(gd, 1000)) == Approx(1e4).epsilon(eps));
  }
  CHECK(uncapped.friction_coefficient(S(0)) == Approx(mu_s).epsilon(eps));
  CHECK(uncapped.friction_coefficient(S(1e30)) == Approx(mu_2).epsilon(eps));
}

TEMPLATE_TEST_CASE("mu(I) clips p at 0, caps eta and stays finite at extreme states",
                   "[rheology][mu_i]", float, double) {
  using S = TestType;
  const MuI capped = beads(1e4);
  for (const double gd : extreme_strain_rates) {
    for (const double p : {0.0, -1e-30, -1.0, -1e6}) {
      INFO("p = " << p << ", gd = " << gd);
      CHECK(capped.viscosity(state<S>(gd, p)) == Approx(0).margin(1e-300));
      const S inertial = capped.inertial_number(state<S>(gd, p));
      CHECK(std::isfinite(inertial));
      CHECK(std::isfinite(capped.friction_coefficient(inertial)));
    }
  }
  for (const MuI& rheology : {capped, beads(1e-3), beads(1e4, 0.62)}) {
    CHECK(out_of_bounds<S>(rheology) == "");
    for (const double p : extreme_pressures) {
      for (const double gd : extreme_strain_rates) {
        const S inertial = rheology.inertial_number(state<S>(gd, p));
        CHECK((std::isfinite(inertial) && inertial >= S(0)));
        const S friction = rheology.friction_coefficient(inertial);
        CHECK((friction >= S(mu_s) * S(1 - 1e-6) && friction <= S(mu_2) * S(1 + 1e-6)));
      }
    }
  }
  CHECK(capped.max_viscosity() == Approx(1e4).epsilon(1e-15));
}

TEMPLATE_TEST_CASE("mu(I) uses the solid fraction as phi rho_s", "[rheology][mu_i]", float,
                   double) {
  using S = TestType;
  const double eps = tolerance<S>;
  // phi = 0.62: I = 10 * 1.15e-3 / sqrt(1000 / 1550) = 0.014317384537687042,
  // eta = 39.463233485505529548.
  const MuI with_phi = beads(1e12, 0.62);
  CHECK(with_phi.inertial_number(state<S>(10, 1000)) ==
        Approx(0.014317384537687042231).epsilon(eps));
  CHECK(with_phi.viscosity(state<S>(10, 1000)) == Approx(39.463233485505529548).epsilon(eps));
  CHECK(with_phi.viscosity(state<S>(10, 1000)) ==
        Approx(eta_from_eqs_12_to_14(1000, 10, 0.62)).epsilon(eps));
  // Same as phi = 1 with rho_s = 0.62 * 2500 = 1550, at every regime.
  MuI lighter = beads(1e12);
  lighter.grain_density = 1550;
  for (const double gd : {0.0, 1e-6, 1e-2, 10.0, 1e4}) {
    for (const double p : {1e-3, 1.0, 1e5}) {
      const auto s = state<S>(gd, p);
      CHECK(with_phi.viscosity(s) == Approx(lighter.viscosity(s)).epsilon(eps));
      CHECK(with_phi.inertial_number(s) == Approx(lighter.inertial_number(s)).epsilon(eps));
    }
  }
}

TEST_CASE("Rheologies validate their parameters, naming the bad one", "[rheology]") {
  CHECK_NOTHROW(Newtonian{}.validate());
  CHECK_NOTHROW(beads(1e4).validate());
  CHECK_NOTHROW(beads(1e4, 0.62).validate());
  CHECK_NOTHROW(Bingham{0.0, 0.0, 1.0, 1.0}.validate());
  CHECK_NOTHROW(HerschelBulkley{2.0, 0.5, 5.0, 1000.0, 1e4}.validate());
  CHECK_THAT(invalid_argument_message([] { Newtonian{-1e-3}.validate(); }),
             Catch::Contains("Newtonian.dynamic_viscosity = -0.001"));
  // mu(I): one bad parameter at a time.
  const auto mu_i_message = [](auto&& spoil) {
    MuI rheology = beads(1e4);
    spoil(rheology);
    return invalid_argument_message([&] { rheology.validate(); });
  };
  CHECK_THAT(mu_i_message([](MuI& r) { r.mu_s = 0; }), Catch::Contains("MuI.mu_s = 0"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.mu_s = std::nan(""); }), Catch::Contains("MuI.mu_s"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.mu_2 = r.mu_s; }),
             Catch::Contains("MuI.mu_2 = 0.3818628674187") && Catch::Contains("MuI.mu_s"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.mu_2 = 0.3; }),
             Catch::Contains("MuI.mu_2 = 0.3 is invalid") && Catch::Contains("valid range"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.inertial_number_scale = 0; }),
             Catch::Contains("MuI.inertial_number_scale = 0"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.inertial_number_scale = -0.279; }),
             Catch::Contains("MuI.inertial_number_scale = -0.279"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.grain_diameter = 0; }),
             Catch::Contains("MuI.grain_diameter"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.grain_density = -2500; }),
             Catch::Contains("MuI.grain_density"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.regularisation_rate = 0; }),
             Catch::Contains("MuI.regularisation_rate"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.solid_fraction = 0; }),
             Catch::Contains("MuI.solid_fraction = 0") && Catch::Contains("(0, 1]"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.solid_fraction = 1.5; }),
             Catch::Contains("MuI.solid_fraction = 1.5"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.eta_max = 0; }), Catch::Contains("MuI.eta_max = 0"));
  CHECK_THAT(mu_i_message([](MuI& r) { r.eta_max = std::numeric_limits<double>::infinity(); }),
             Catch::Contains("MuI.eta_max"));
  CHECK_THAT(invalid_argument_message([] { MuI{}.validate(); }), Catch::Contains("MuI."));
  // Bingham and Herschel-Bulkley.
  CHECK_THAT(invalid_argument_message([] {
               Bingham{-1.0, 0.1, 100.0, 1e3}.validate();
             }),
             Catch::Contains("Bingham.yield_stress = -1"));
  CHECK_THAT(invalid_argument_message([] {
               Bingham{1.0, -0.1, 100.0, 1e3}.validate();
             }),
             Catch::Contains("Bingham.plastic_viscosity = -0.1"));
  CHECK_THAT(invalid_argument_message([] {
               Bingham{1.0, 0.1, 0.0, 1e3}.validate();
             }),
             Catch::Contains("Bingham.regularisation_exponent = 0"));
  CHECK_THAT(invalid_argument_message([] {
               Bingham{1.0, 0.1, 100.0, 0.0}.validate();
             }),
             Catch::Contains("Bingham.eta_max = 0"));
  CHECK_THAT(invalid_argument_message([] {
               HerschelBulkley{-2.0, 0.5, 5.0, 1e3, 1e4}.validate();
             }),
             Catch::Contains("HerschelBulkley.consistency = -2"));
  CHECK_THAT(invalid_argument_message([] {
               HerschelBulkley{2.0, 0.0, 5.0, 1e3, 1e4}.validate();
             }),
             Catch::Contains("HerschelBulkley.flow_index = 0"));
  CHECK_THAT(invalid_argument_message([] {
               HerschelBulkley{2.0, 0.5, -5.0, 1e3, 1e4}.validate();
             }),
             Catch::Contains("HerschelBulkley.yield_stress = -5"));
  CHECK_THAT(invalid_argument_message([] {
               HerschelBulkley{2.0, 0.5, 5.0, -1.0, 1e4}.validate();
             }),
             Catch::Contains("HerschelBulkley.regularisation_exponent = -1"));
  CHECK_THAT(invalid_argument_message([] {
               HerschelBulkley{2.0, 0.5, 5.0, 1e3, 0.0}.validate();
             }),
             Catch::Contains("HerschelBulkley.eta_max = 0"));
}

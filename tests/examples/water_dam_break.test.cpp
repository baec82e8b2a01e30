// SPDX-License-Identifier: MIT
// Water dam break against the surge-front measurements of Koshizuka & Oka (1996), as
// distributed Froude-scaled to L = 1 m, compared in Martin & Moyce scaling Z = x/L,
// T = t sqrt(2g/L). Tolerance: the 10% relative error in Z for T <= 3, here at the
// coarse resolution dx = L/25 (the example's default is L/50; see docs/validation.md for the
// error there and why the early front runs ahead of the experiment).
#include "water_dam_break/water_dam_break.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "support/skip.hpp"

namespace {

std::vector<std::pair<double, double>> read_front_data() {
  std::ifstream in(std::string(SILT_DATA_DIR) + "/koshizuka_oka1996/front.tsv");
  std::vector<std::pair<double, double>> rows;
  if (!in) return rows;
  std::string header;
  std::getline(in, header);
  double t, front;
  while (in >> t >> front) rows.emplace_back(t, front);
  return rows;
}

}  // namespace

// In double and in float (`water_dam_break --precision float`), which takes the force pass in
// vector lanes on every x86-64 build.
TEMPLATE_TEST_CASE("Water dam break front follows Koshizuka and Oka (1996)", "[examples][physics]",
                   silt::examples::WaterDamBreak::Solver,
                   silt::examples::WaterDamBreak::FloatSolver) {
  const auto data = read_front_data();
  if (data.empty()) SILT_SKIP("koshizuka_oka1996/front.tsv not found under SILT_DATA_DIR");

  constexpr double g = 9.81, data_column_width = 1.0;  // the data's scale
  silt::examples::WaterDamBreak setup;
  setup.column_width = 0.5;  // a different scale: the comparison goes through Z(T)
  setup.dx = setup.column_width / 25;
  auto solver = setup.make_solver<TestType>();
  const double time_scale = std::sqrt(2 * g / setup.column_width);  // T = t * time_scale

  double worst = 0;
  std::size_t compared = 0;
  double previous_t = 0, previous_z = 1;
  for (const auto& [t_data, front_data] : data) {
    const double T = t_data * std::sqrt(2 * g / data_column_width);
    if (T > 3) break;
    const double t_sim = T / time_scale;
    double z = 0;
    while (true) {  // step past t_sim, interpolating Z linearly between steps
      const double t0 = solver.time(), z0 = setup.front(solver) / setup.column_width;
      if (t0 >= t_sim) {
        z = previous_z +
            (z0 - previous_z) * (t_sim - previous_t) / std::max(t0 - previous_t, 1e-300);
        break;
      }
      previous_t = t0;
      previous_z = z0;
      solver.step();
    }
    const double z_data = front_data / data_column_width;
    const double error = std::abs(z - z_data) / z_data;
    INFO("T = " << T << ": Z = " << z << " against " << z_data);
    CHECK(error <= 0.10);
    worst = std::max(worst, error);
    ++compared;
  }
  CHECK(compared >= 10);
  WARN("worst relative front error for T <= 3: " << worst);
}

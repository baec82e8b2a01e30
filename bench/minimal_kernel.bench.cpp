// SPDX-License-Identifier: MIT
// The yardstick of issue 5: the least a WCSPH step of the water dam break can do, written by
// hand without silt. Same scene as BM_WaterDamBreakStep (a column L wide and 2L high in a tank
// 4L x 3L with ceil(2 h / dx) layers of boundary particles) and the core physics of silt's
// Solver<2> on it: Tait pressure (gamma = 7), Monaghan's artificial viscosity (alpha = 0.1),
// continuity, boundary particles that only integrate their density, the Wendland C2 kernel,
// predictor-corrector with two force evaluations per step. What it leaves out is what a library
// adds: policies, the adaptive time step (here dt = 0.2 h / c_0), health checks, particle ids
// and fields beyond the state. Structure of arrays, one fused pair loop over a counting-sorted
// cell grid, templated on the precision.
//
// It is a measuring rod, not a solver: no test covers its physics (the benchmark only checks
// that the front advances). Compare it with BM_WaterDamBreakStep of bench_solver_step built
// alike (issue 5 asks for both with -march=native: configure with
// -DCMAKE_CXX_FLAGS=-march=native) and run on as many threads. items/s = particle-steps/s.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace {

template <class T>
class MinimalDamBreak {
 public:
  /// L / dx = across, h = smoothing_ratio dx.
  MinimalDamBreak(int across, double smoothing_ratio) {
    const double L = 1.0, dx = L / across, g = 9.81, h = smoothing_ratio * dx;
    const int layers = static_cast<int>(std::ceil(2 * smoothing_ratio));
    h_ = T(h);
    support_ = T(2 * h);
    c0_ = T(10 * std::sqrt(2 * g * 2 * L));
    B_ = c0_ * c0_ * rho0_ / T(7);
    mass_ = T(rho0_ * dx * dx);
    dt_ = T(0.2) * h_ / c0_;
    gnorm_ = T(-5 * 7 / (4 * std::numbers::pi) / std::pow(h, 4));  // -5 alpha / h^4
    lower_x_ = T(-layers * dx - support_);
    lower_y_ = T(-layers * dx - support_);
    const double width = 4 * L + 2 * layers * dx + 2 * support_;
    const double height = 3 * L + layers * dx + 2 * support_;
    nx_ = static_cast<int>(width / support_);
    ny_ = static_cast<int>(height / support_);
    inv_cell_x_ = T(nx_ / width);
    inv_cell_y_ = T(ny_ / height);
    // Particles at cell centres (k + 1/2) dx: boundary outside the tank's inner box, fluid in
    // the column, hydrostatic density under its surface at y = 2L.
    for (int i = -layers; i < 4 * across + layers; ++i)
      for (int j = -layers; j < 3 * across; ++j) {
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
        const bool wall = i < 0 || i >= 4 * across || j < 0;
        const bool water = !wall && x < L && y < 2 * L;
        if (!wall && !water) continue;
        const double p = water ? 1000.0 * g * (2 * L - y) : 0.0;
        add(T(x), T(y), wall, T(1000.0 * std::pow(p / double(B_) + 1, 1.0 / 7)));
      }
  }

  [[nodiscard]] std::size_t size() const { return x_.size(); }

  /// One predictor-corrector step, the grid rebuilt first.
  void step() {
    sort_into_cells();
    const auto n = static_cast<std::int64_t>(size());
    const T half = T(0.5) * dt_;
    rates();
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      x0_[i] = x_[i];
      y0_[i] = y_[i];
      u0_[i] = u_[i];
      w0_[i] = w_[i];
      rho0_s_[i] = rho_[i];
      u_[i] += half * ax_[i];
      w_[i] += half * ay_[i];
      rho_[i] += half * drho_[i];
      x_[i] += half * u0_[i];
      y_[i] += half * w0_[i];
    }
    rates();
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      u_[i] = u0_[i] + dt_ * ax_[i];
      w_[i] = w0_[i] + dt_ * ay_[i];
      rho_[i] = rho0_s_[i] + dt_ * drho_[i];
      x_[i] = x0_[i] + half * (u0_[i] + u_[i]);
      y_[i] = y0_[i] + half * (w0_[i] + w_[i]);
    }
  }

  /// The front: the largest x of a fluid particle, m (it must advance: a check that the
  /// benchmark moves the flow).
  [[nodiscard]] T front() const {
    T front = 0;
    for (std::size_t i = 0; i < size(); ++i)
      if (!wall_[i]) front = std::max(front, x_[i]);
    return front;
  }

 private:
  void add(T x, T y, bool wall, T rho) {
    x_.push_back(x);
    y_.push_back(y);
    u_.push_back(0);
    w_.push_back(0);
    rho_.push_back(rho);
    wall_.push_back(wall ? 1 : 0);
  }

  [[nodiscard]] int cell_of(T x, T y) const {
    const int cx = std::clamp(static_cast<int>((x - lower_x_) * inv_cell_x_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((y - lower_y_) * inv_cell_y_), 0, ny_ - 1);
    return cy * nx_ + cx;
  }

  /// Counting sort by cell; the state arrays follow.
  void sort_into_cells() {
    const std::size_t n = size();
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    cell_.resize(n);
    for (std::size_t i = 0; i < n; ++i) ++start_[(cell_[i] = cell_of(x_[i], y_[i])) + 1];
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    order_.resize(n);
    next_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[next_[cell_[i]]++] = static_cast<std::uint32_t>(i);
    for (auto* a : {&x_, &y_, &u_, &w_, &rho_}) gather(*a, scratch_);
    gather(wall_, wall_scratch_);
    for (std::size_t k = 0; k < n; ++k) cell_[k] = cell_of(x_[k], y_[k]);
    for (auto* a : {&x0_, &y0_, &u0_, &w0_, &rho0_s_, &p_, &ax_, &ay_, &drho_}) a->resize(n);
  }

  /// a[k] = a[order_[k]] through `buffer` (kept between steps, so no step allocates).
  template <class V>
  void gather(std::vector<V>& a, std::vector<V>& buffer) {
    buffer.resize(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) buffer[k] = a[order_[k]];
    a.swap(buffer);
  }

  /// Pressure, then accelerations and density rates in one pass over the 3 x 3 cells.
  void rates() {
    const auto n = static_cast<std::int64_t>(size());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      const T r = rho_[i] / rho0_, r2 = r * r;
      p_[i] = B_ * (r2 * r2 * r2 * r - 1) / (rho_[i] * rho_[i]);  // p / rho^2
    }
    const T support_sq = support_ * support_, eta_sq = T(0.01) * h_ * h_;
    const T inv_support = T(1) / support_, alpha_c0 = T(0.1) * c0_;
#pragma omp parallel for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const T xi = x_[i], yi = y_[i], ui = u_[i], wi = w_[i], rhoi = rho_[i], pi = p_[i];
      const bool fluid = !wall_[i];
      T ax = 0, ay = 0, drho = 0;
      const int cx = cell_[i] % nx_, cy = cell_[i] / nx_;
      for (int row = std::max(cy - 1, 0); row <= std::min(cy + 1, ny_ - 1); ++row) {
        const int first = row * nx_ + std::max(cx - 1, 0);
        const int last = row * nx_ + std::min(cx + 1, nx_ - 1);
        for (int j = start_[first]; j < start_[last + 1]; ++j) {
          const T dx = xi - x_[j], dy = yi - y_[j], r_sq = dx * dx + dy * dy;
          if (!(r_sq < support_sq) || j == static_cast<int>(i)) continue;
          const T t = std::max(T(0), T(1) - std::sqrt(r_sq) * inv_support);
          const T f = gnorm_ * t * t * t;  // grad W = f r_ij
          const T du = ui - u_[j], dw = wi - w_[j], v_dot_r = du * dx + dw * dy;
          drho += mass_ * f * v_dot_r;
          if (!fluid) continue;
          T pair = pi + p_[j];
          if (v_dot_r < 0)
            pair -= alpha_c0 * h_ * v_dot_r / ((r_sq + eta_sq) * T(0.5) * (rhoi + rho_[j]));
          ax -= mass_ * pair * f * dx;
          ay -= mass_ * pair * f * dy;
        }
      }
      ax_[i] = fluid ? ax : T(0);
      ay_[i] = fluid ? ay - T(9.81) : T(0);
      drho_[i] = drho;
    }
  }

  T rho0_ = 1000, h_, support_, c0_, B_, mass_, dt_, gnorm_;
  T lower_x_, lower_y_, inv_cell_x_, inv_cell_y_;
  int nx_, ny_;
  std::vector<T> x_, y_, u_, w_, rho_, x0_, y0_, u0_, w0_, rho0_s_, p_, ax_, ay_, drho_, scratch_;
  std::vector<unsigned char> wall_, wall_scratch_;
  std::vector<int> start_, cell_, next_;
  std::vector<std::uint32_t> order_;
};

template <class T>
void BM_MinimalKernelStep(benchmark::State& state) {
  MinimalDamBreak<T> sim(static_cast<int>(state.range(0)),
                         0.1 * static_cast<double>(state.range(1)));
  const T start = sim.front();
  for (int k = 0; k < 20; ++k) sim.step();
  for (auto _ : state) sim.step();
  if (!(sim.front() > start)) state.SkipWithError("the front did not advance");
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.size()));
  state.counters["particles"] = static_cast<double>(sim.size());
}

}  // namespace

// Args: L / dx, then 10 h / dx (20: silt's default and the example's; 13: the usual 1.3).
BENCHMARK_TEMPLATE(BM_MinimalKernelStep, float)
    ->Args({100, 20})
    ->Args({100, 13})
    ->Args({200, 13})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_MinimalKernelStep, double)
    ->Args({100, 20})
    ->Args({100, 13})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

// SPDX-License-Identifier: MIT
/// @file
/// The examples' sampled outputs: profiles.csv (height profiles at requested times, e.g. those
/// of --profile-times) and CSV series sampled every fixed interval of simulated time (front.csv),
/// each written atomically into the output folder. Nothing here knows the phases: the example
/// passes analysis::Profile objects and numbers.
/// ```cpp
/// constexpr double case_times[] = {0.0, 0.25, 0.5};
/// // extra_times: the --profile-times values; a bad one throws UsageError.
/// silt::app::ProfileRecorder profiles(case_times, extra_times, options.t_end);
/// silt::app::SeriesRecorder front("front.csv", {"front_m"}, silt::app::front_interval);
/// silt::app::run(solver, options, [&](const auto& s) {
///   if (front.due(s.time())) front.add(s.time(), {setup.front(s)});
///   profiles.sample(s.time(), s.last_time_step(), [&](double label) {
///     profiles.add(label, setup.free_surface_profile(s), setup.bed_profile(s));
///   });
/// });
/// front.write(options.out);
/// profiles.write(options.out);
/// ```
/// Numbers are written with 9 significant digits.
#pragma once

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <silt/analysis/profiles.hpp>
#include <silt/app/command_line.hpp>
#include <silt/core/validate.hpp>
#include <silt/io/atomic_file.hpp>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace silt::app {

/// Simulated time between rows of the examples' front.csv, s (their issues ask for at least
/// every 0.01 s).
inline constexpr double front_interval = 0.005;

/// Throws UsageError "--profile-times: <t> is outside [0, t-end = <t_end>]" for the first of
/// times outside [0, t_end].
inline void check_profile_times(std::span<const double> times, double t_end) {
  for (const double t : times) {
    if (!(t >= 0 && t <= t_end)) {
      throw UsageError("--profile-times: " + detail::number_text(t) +
                       " is outside [0, t-end = " + detail::number_text(t_end) + "]");
    }
  }
}

/// profiles.csv: columns t,x,free_surface,bed, a row per station of each profile, a height left
/// empty where its profile has no particle (analysis::Profile::has) or where there is no
/// free-surface profile at all (a dry case). Profiles are taken at requested times: at the first
/// sample at or after each time and labelled with it, so that the times line up across runs.
class ProfileRecorder {
 public:
  /// Profiles at the case's own times (those after t_end are left out: the run may stop short
  /// of them) and at extra_times (the --profile-times values), in increasing order, each time
  /// once. Throws UsageError as check_profile_times does for an extra time outside [0, t_end].
  ProfileRecorder(std::span<const double> case_times, std::span<const double> extra_times,
                  double t_end) {
    check_profile_times(extra_times, t_end);
    for (const double t : case_times)
      if (t <= t_end) times_.push_back(t);
    times_.insert(times_.end(), extra_times.begin(), extra_times.end());
    std::sort(times_.begin(), times_.end());
    times_.erase(std::unique(times_.begin(), times_.end()), times_.end());
    csv_.precision(9);
    csv_ << "t,x,free_surface,bed\n";
  }

  /// The requested times, increasing, each once.
  [[nodiscard]] const std::vector<double>& times() const { return times_; }

  /// Whether simulated time t has reached a requested time that no sample has passed yet.
  [[nodiscard]] bool due(double t) const { return next_ < times_.size() && times_[next_] <= t; }

  /// A sample at simulated time t, reached by a step of last_dt: calls record(time) for each
  /// requested time not passed before and <= t, in order, if t lies within last_dt of it (t is
  /// then the first sample at or after it). A time further back is passed without a profile:
  /// the run started after it (a restart). record usually calls add(time, ...).
  template <std::invocable<double> Record>
  void sample(double t, double last_dt, Record&& record) {
    for (; due(t); ++next_) {
      if (t - times_[next_] <= last_dt) record(times_[next_]);
    }
  }

  /// Appends the profile of a dry case labelled t: free_surface left empty.
  void add(double t, const analysis::Profile& bed) { append(t, nullptr, bed); }

  /// Appends the two profiles labelled t; throws std::invalid_argument unless they have as many
  /// stations (the x column is the bed's).
  void add(double t, const analysis::Profile& free_surface, const analysis::Profile& bed) {
    if (free_surface.stations.count != bed.stations.count) {
      throw std::invalid_argument("ProfileRecorder: free_surface and bed differ in stations");
    }
    append(t, &free_surface, bed);
  }

  /// The label of the last profile added; nullopt before the first.
  [[nodiscard]] std::optional<double> last_time() const { return last_time_; }

  /// The CSV text so far.
  [[nodiscard]] std::string text() const { return csv_.str(); }

  /// Writes <folder>/profiles.csv atomically (io::write_file_atomically).
  void write(const std::filesystem::path& folder) const {
    io::write_file_atomically(folder / "profiles.csv", csv_.str());
  }

 private:
  void append(double t, const analysis::Profile* free_surface, const analysis::Profile& bed) {
    for (std::size_t k = 0; k < bed.stations.count; ++k) {
      csv_ << t << ',' << bed.stations.at(k) << ',';
      if (free_surface != nullptr && free_surface->has(k)) csv_ << free_surface->height[k];
      csv_ << ',';
      if (bed.has(k)) csv_ << bed.height[k];
      csv_ << '\n';
    }
    last_time_ = t;
  }

  std::vector<double> times_;
  std::size_t next_ = 0;  ///< first entry of times_ that no sample has passed
  std::optional<double> last_time_;
  std::ostringstream csv_;
};

/// A CSV file of rows (t, values...) sampled every interval of simulated time: a row is due at
/// the first sample at or after t = 0, then at the first sample at least interval after the
/// last due time (front.csv: t,front_m).
class SeriesRecorder {
 public:
  /// The file file_name in the output folder with columns t and columns, a row due every
  /// interval (> 0, s); throws std::invalid_argument for a bad interval or no column.
  SeriesRecorder(std::string file_name, std::vector<std::string> columns, double interval)
      : file_name_(std::move(file_name)), columns_(columns.size()), interval_(interval) {
    require_positive("SeriesRecorder interval", interval);
    if (columns.empty()) throw std::invalid_argument("SeriesRecorder: no column");
    csv_.precision(9);
    csv_ << 't';
    for (const std::string& column : columns) csv_ << ',' << column;
    csv_ << '\n';
  }

  /// Whether a row is due at simulated time t.
  [[nodiscard]] bool due(double t) const { return t >= next_; }

  /// Appends the row (t, values...) and moves the next due time past t (skipping whole
  /// intervals a long step jumped over); throws std::invalid_argument unless there is one value
  /// per column.
  void add(double t, std::initializer_list<double> values) {
    if (values.size() != columns_) {
      throw std::invalid_argument("SeriesRecorder: " + std::to_string(values.size()) +
                                  " values for " + std::to_string(columns_) + " columns");
    }
    csv_ << t;
    for (const double value : values) csv_ << ',' << value;
    csv_ << '\n';
    while (next_ <= t) next_ += interval_;
  }

  /// The CSV text so far.
  [[nodiscard]] std::string text() const { return csv_.str(); }

  /// Writes <folder>/<file_name> atomically (io::write_file_atomically).
  void write(const std::filesystem::path& folder) const {
    io::write_file_atomically(folder / file_name_, csv_.str());
  }

 private:
  std::string file_name_;
  std::size_t columns_;  ///< number of value columns after t
  double interval_;
  double next_ = 0;  ///< simulated time at which the next row is due
  std::ostringstream csv_;
};

}  // namespace silt::app

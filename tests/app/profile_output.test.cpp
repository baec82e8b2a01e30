// SPDX-License-Identifier: MIT
// The examples' sampled outputs: profile times merged from the case's and --profile-times and
// checked against [0, t-end]; a profile labelled with its time at the first sample at or after
// it, or skipped when that sample is more than one step later; series rows every interval; the
// exact CSV text. Times and values are binary fractions (0.25, 0.5, ...) or literals written
// back unchanged, so the text and the times compare exactly.
#include "silt/app/profile_output.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/temp_folder.hpp"

namespace {

using silt::analysis::Profile;
using silt::app::ProfileRecorder;
using silt::app::SeriesRecorder;
using silt::app::UsageError;

constexpr double empty = std::numeric_limits<double>::quiet_NaN();

/// Two stations at x = 0.5 and 1.5 with the given heights.
Profile two_stations(double first, double second) { return {{0.5, 1.0, 2}, {first, second}}; }

/// The labels that samples at the given times, each reached by a step of dt, record.
std::vector<double> labels(ProfileRecorder& profiles, const std::vector<double>& sample_times,
                           double dt) {
  std::vector<double> recorded;
  for (const double t : sample_times)
    profiles.sample(t, dt, [&](double label) { recorded.push_back(label); });
  return recorded;
}

}  // namespace

TEST_CASE("Profile times merge the case's and the extra ones in order and once each",
          "[app][profiles]") {
  const std::vector<double> case_times = {0.0, 0.5, 1.0, 1.5};  // 1.5 is after t-end
  const std::vector<double> extra = {0.75, 0.5, 0.25};
  const ProfileRecorder profiles(case_times, extra, 1.0);
  CHECK(profiles.times() == std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0});
  CHECK(profiles.text() == "t,x,free_surface,bed\n");
}

TEST_CASE("A profile time outside zero to t-end is a usage error naming --profile-times",
          "[app][profiles]") {
  const std::vector<double> case_times = {0.0};
  for (const double bad : {-0.25, 2.5, empty}) {
    const std::vector<double> extra = {0.5, bad};
    CHECK_THROWS_AS(ProfileRecorder(case_times, extra, 2.0), UsageError);
    CHECK_THROWS_AS(silt::app::check_profile_times(extra, 2.0), UsageError);
  }
  const std::vector<double> extra = {0.5, 2.5};
  CHECK_THROWS_WITH(ProfileRecorder(case_times, extra, 2.0),
                    "--profile-times: 2.5 is outside [0, t-end = 2]");
  const std::vector<double> ends = {0.0, 2.0};  // both ends of the range are valid
  CHECK_NOTHROW(silt::app::check_profile_times(ends, 2.0));
}

TEST_CASE("A profile is labelled with its time at the first sample at or after it",
          "[app][profiles]") {
  const std::vector<double> case_times = {0.0, 1.0};
  const std::vector<double> none;
  ProfileRecorder profiles(case_times, none, 2.0);
  CHECK(profiles.due(0.0));
  // Steps of 0.375: 0.75 is short of 1, 1.125 is the first sample past it, within one step.
  CHECK(labels(profiles, {0.0, 0.375, 0.75}, 0.375) == std::vector<double>{0.0});
  CHECK_FALSE(profiles.due(0.75));
  CHECK(profiles.due(1.125));
  CHECK(labels(profiles, {1.125, 1.5}, 0.375) == std::vector<double>{1.0});
  CHECK_FALSE(profiles.due(2.0));  // every time passed
}

TEST_CASE("A profile time more than one step before the first sample is skipped",
          "[app][profiles]") {
  const std::vector<double> case_times = {0.0, 0.5, 1.0};
  const std::vector<double> none;
  ProfileRecorder profiles(case_times, none, 2.0);
  // A run restarted at t = 0.75 with steps of 0.125: 0 and 0.5 are further back than a step.
  CHECK(labels(profiles, {0.75, 0.875, 1.0}, 0.125) == std::vector<double>{1.0});
  // A sample exactly one step (0.25) after 0.5 takes it.
  ProfileRecorder restarted(case_times, none, 2.0);
  CHECK(labels(restarted, {0.75}, 0.25) == std::vector<double>{0.5});
}

TEST_CASE("profiles.csv leaves a height empty where its profile is absent", "[app][profiles]") {
  const std::vector<double> case_times = {0.25};
  const std::vector<double> none;
  ProfileRecorder wet(case_times, none, 1.0);
  CHECK_FALSE(wet.last_time());
  wet.add(0.25, two_stations(empty, 0.3), two_stations(0.1, empty));
  CHECK(wet.last_time() == 0.25);
  CHECK(wet.text() == "t,x,free_surface,bed\n0.25,0.5,,0.1\n0.25,1.5,0.3,\n");
  ProfileRecorder dry(case_times, none, 1.0);
  dry.add(0.25, two_stations(0.1, empty));
  CHECK(dry.text() == "t,x,free_surface,bed\n0.25,0.5,,0.1\n0.25,1.5,,\n");
  const Profile one_station{{0.5, 1.0, 1}, {0.1}};
  CHECK_THROWS_AS(dry.add(0.5, one_station, two_stations(0.1, 0.2)), std::invalid_argument);

  const silt::test::TempFolder folder("profile_output");
  wet.write(folder.path);
  CHECK(silt::test::read_all(folder.path / "profiles.csv") == wet.text());
}

TEST_CASE("Series rows are written at the first sample of each interval", "[app][profiles]") {
  SeriesRecorder front("front.csv", {"front_m", "tip_m"}, 0.25);
  // 0.625 to 1.5 is a long step past the due times 0.75, 1 and 1.25: the next is 1.75.
  for (const double t : {0.0, 0.125, 0.25, 0.375, 0.625, 1.5, 1.625, 1.75}) {
    if (front.due(t)) front.add(t, {2 * t, 1.0});
  }
  CHECK(front.text() == "t,front_m,tip_m\n0,0,1\n0.25,0.5,1\n0.625,1.25,1\n1.5,3,1\n1.75,3.5,1\n");
  CHECK_THROWS_AS(front.add(2.0, {1.0}), std::invalid_argument);
  CHECK_THROWS_AS(SeriesRecorder("front.csv", {"front_m"}, 0.0), std::invalid_argument);

  const silt::test::TempFolder folder("series_output");
  front.write(folder.path);
  CHECK(silt::test::read_all(folder.path / "front.csv") == front.text());
}

// SPDX-License-Identifier: MIT
// Scores a height profile of an example's profiles.csv (t, x, free_surface, bed) with the
// paper's R_x (Eq. 35, analysis::profile_error) against a measured profile, or against the
// profile of another run (a finer resolution or another model) taken as the measurement:
//
//   score_profiles --profiles P.csv --time T --column bed|free_surface --measured M.txt
//   score_profiles --profiles P.csv --time T --column bed|free_surface --reference-profiles R.csv
//
// M.txt: two columns x and height (m), separated by whitespace or a comma, one point a line;
// an optional header line, blank lines and lines starting with '#' are skipped. --x-offset
// (m, default 0) is added to its x, e.g. 3 for data measured from the gate of the movable-bed
// dam break. Prints R_x on stdout. Bad input (flags, unreadable or malformed files, no rows at
// T) is reported on stderr with exit code 2. Flags take "--flag value" or "--flag=value", each
// once (app::CommandLine).
//
// The model profile is every station of P at T, linear between stations. Where the model's
// column is empty: the bed is 0 (eroded to the floor); the free surface is the model's bed
// there (a dry bed's surface), or 0 without one. The measured points of a reference run are
// its non-empty stations of that column at T.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <silt/analysis/profile_error.hpp>
#include <silt/app/command_line.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

using silt::analysis::ProfilePoint;
using silt::app::UsageError;

/// Rows of profiles.csv within this of the requested time are taken, s: the files hold the
/// times with 9 significant digits.
constexpr double time_tolerance = 1e-6;

struct Options {
  std::string profiles, measured, reference, column = "bed";
  double time = 0.0;
  double x_offset = 0.0;
};

/// Parses argv into o; returns false for --help and --version (the caller prints
/// cli.exit_text()). Throws UsageError naming the flag for a bad flag or value.
bool parse(silt::app::CommandLine& cli, int argc, char** argv, Options& o) {
  cli.add_option("--profiles", o.profiles, "the model's profiles.csv (t, x, free_surface, bed)");
  cli.add_option("--time", o.time, "time of the profile to score [s]",
                 silt::app::Range::at_least(0));
  cli.add_choice("--column", o.column, "the height to score", {"bed", "free_surface"});
  cli.add_option("--measured", o.measured,
                 "measured profile: x and height [m] a line (give this or --reference-profiles)");
  cli.add_option("--x-offset", o.x_offset, "added to the measured x [m]", silt::app::Range{});
  cli.add_option("--reference-profiles", o.reference,
                 "another run's profiles.csv taken as the measurement (or give --measured)");
  for (const char* flag : {"--profiles", "--time", "--column"}) cli.require(flag);
  if (!cli.parse(argc, argv)) return false;
  if (cli.given("--measured") == cli.given("--reference-profiles"))
    throw UsageError("give exactly one of --measured and --reference-profiles (see --help)");
  if (cli.given("--x-offset") && !cli.given("--measured"))
    throw UsageError("--x-offset: applies to --measured only (see --help)");
  return true;
}

std::ifstream open(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot read '" + path + "'");
  return in;
}

/// Splits a line into fields: at each comma, keeping empty fields (CSV, keep_empty), or at
/// commas and whitespace, dropping empty ones. Whitespace is never part of a field.
std::vector<std::string> fields(const std::string& line, bool keep_empty) {
  std::vector<std::string> out;
  std::string current;
  bool after_comma = false;  // the last field so far ended at a comma
  for (const char c : line) {
    if (c == ',') {
      if (keep_empty || !current.empty()) out.push_back(current);
      current.clear();
      after_comma = true;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      if (!keep_empty && !current.empty()) out.push_back(current);
      if (!keep_empty) current.clear();
    } else {
      current += c;
      after_comma = false;
    }
  }
  if (!current.empty() || (keep_empty && after_comma)) out.push_back(current);
  return out;
}

/// One profile of a profiles.csv at time t: (x, free_surface, bed), NaN where empty.
struct Rows {
  std::vector<double> x, free_surface, bed;
};

Rows read_profiles(const std::string& path, double t) {
  std::ifstream in = open(path);
  std::string line;
  if (!std::getline(in, line)) throw UsageError("'" + path + "' is empty");
  const auto header = fields(line, true);
  const auto index = [&](std::string_view name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw UsageError("'" + path + "': the header lacks column '" + std::string(name) + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t it = index("t"), ix = index("x"), ifs = index("free_surface"),
                    ib = index("bed");
  Rows rows;
  std::vector<double> times;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const auto f = fields(line, true);
    const auto value = [&](std::size_t k, bool may_be_empty) {
      const std::string where = "'" + path + "' line " + std::to_string(number);
      if (k >= f.size()) throw UsageError(where + ": too few columns");
      if (f[k].empty()) {
        if (!may_be_empty) throw UsageError(where + ": empty " + header[k]);
        return std::numeric_limits<double>::quiet_NaN();
      }
      double v = 0;
      if (!silt::app::detail::parse_number(f[k], v))
        throw UsageError(where + ": '" + f[k] + "' is not a number");
      return v;
    };
    const double row_t = value(it, false);
    if (times.empty() || times.back() != row_t) times.push_back(row_t);
    if (std::abs(row_t - t) > time_tolerance) continue;
    rows.x.push_back(value(ix, false));
    rows.free_surface.push_back(value(ifs, true));
    rows.bed.push_back(value(ib, true));
  }
  if (rows.x.empty()) {
    std::string list;
    for (const double v : times) list += (list.empty() ? "" : ", ") + silt::number_text(v);
    throw UsageError("'" + path + "' has no profile at t = " + silt::number_text(t) +
                     " s (times: " + (list.empty() ? "none" : list) + ")");
  }
  if (!std::is_sorted(rows.x.begin(), rows.x.end()))
    throw UsageError("'" + path + "': x is not sorted at t = " + silt::number_text(t));
  return rows;
}

/// The model profile of `column`, every station, with the fill rule of the file comment.
std::vector<ProfilePoint> model_profile(const Rows& rows, const std::string& column) {
  std::vector<ProfilePoint> out;
  for (std::size_t k = 0; k < rows.x.size(); ++k) {
    const double bed = std::isnan(rows.bed[k]) ? 0.0 : rows.bed[k];
    double h = column == "bed" ? rows.bed[k] : rows.free_surface[k];
    if (std::isnan(h)) h = column == "bed" ? 0.0 : bed;
    out.push_back({rows.x[k], h});
  }
  return out;
}

/// The reference run's non-empty stations of `column`.
std::vector<ProfilePoint> reference_points(const Rows& rows, const std::string& column) {
  std::vector<ProfilePoint> out;
  const auto& h = column == "bed" ? rows.bed : rows.free_surface;
  for (std::size_t k = 0; k < rows.x.size(); ++k)
    if (!std::isnan(h[k])) out.push_back({rows.x[k], h[k]});
  return out;
}

/// A measured profile file: x and height a line (see the file comment).
std::vector<ProfilePoint> read_measured(const std::string& path, double x_offset) {
  std::ifstream in = open(path);
  std::vector<ProfilePoint> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto f = fields(line, false);
    if (f.empty() || f[0].starts_with('#')) continue;
    double x = 0, h = 0;
    const bool numbers = f.size() == 2 && silt::app::detail::parse_number(f[0], x) &&
                         silt::app::detail::parse_number(f[1], h);
    if (!numbers) {
      if (number == 1 && out.empty()) continue;  // a header line
      throw UsageError("'" + path + "' line " + std::to_string(number) +
                       ": expected two numbers, x and height");
    }
    out.push_back({x + x_offset, h});
  }
  if (out.empty()) throw UsageError("'" + path + "' holds no measured points");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  return silt::app::guarded_main("score_profiles", [&] {
    Options o;
    silt::app::CommandLine cli("score_profiles",
                               "Prints the paper's R_x (Eq. 35) of the profile at --time against a "
                               "measured profile or another run's.");
    if (!parse(cli, argc, argv, o)) {
      std::cout << cli.exit_text();
      return 0;
    }
    const Rows rows = read_profiles(o.profiles, o.time);
    const auto measured = o.measured.empty()
                              ? reference_points(read_profiles(o.reference, o.time), o.column)
                              : read_measured(o.measured, o.x_offset);
    if (measured.empty())
      throw UsageError("the reference has no " + o.column + " at t = " + silt::number_text(o.time));
    const double r_x = silt::analysis::profile_error(measured, model_profile(rows, o.column));
    std::printf("%.6g\n", r_x);
    return 0;
  });
}

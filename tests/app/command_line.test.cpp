// SPDX-License-Identifier: MIT
// The examples' shared command line: defaults, both flag syntaxes, every error case, help,
// guarded_main's exit codes; and the progress reporter's final line.
#include "silt/app/command_line.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "silt/app/progress.hpp"

namespace {

using silt::app::CommandLine;
using silt::app::RunOptions;
using silt::app::UsageError;

RunOptions example_defaults() {
  return {.dx = 0.01, .t_end = 2.0, .out = "out/dam_break", .frames_every = 0.05};
}

/// Parses "prog" followed by args.
bool parse(CommandLine& command_line, std::initializer_list<const char*> args) {
  std::vector<const char*> argv = {"prog"};
  argv.insert(argv.end(), args.begin(), args.end());
  return command_line.parse(static_cast<int>(argv.size()), argv.data());
}

/// An example's command line with one option of each kind.
struct Example {
  double cfl = 0.25;
  int layers = 3;
  std::string label = "none";
  std::string pressure = "terzaghi";
  std::vector<double> profile_times = {0.5, 1.0};
  bool no_viscosity = false;
  CommandLine command_line{"dam_break", "A 2D dam break.", example_defaults()};
  Example() {
    command_line.add_option("--cfl", cfl, "Courant number", 0.0, 1.0);
    command_line.add_option("--layers", layers, "sediment layers", 1, 10);
    command_line.add_option("--label", label, "a free label");
    command_line.add_choice("--effective-pressure", pressure, "effective stress model",
                            {"terzaghi", "fourtakas-rogers"});
    command_line.add_list("--profile-times", profile_times, "times of the profiles [s]");
    command_line.add_flag("--no-viscosity", no_viscosity, "switch viscosity off");
  }
};

/// The message of the UsageError that parsing args throws ("" if none is thrown).
std::string usage_error(std::initializer_list<const char*> args) {
  Example example;
  try {
    parse(example.command_line, args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("without flags the example's defaults hold") {
  Example example;
  REQUIRE(parse(example.command_line, {}));
  const RunOptions& run = example.command_line.run();
  CHECK(run.dx == 0.01);
  CHECK(run.t_end == 2.0);
  CHECK(run.out == "out/dam_break");
  CHECK(run.threads == silt::app::default_thread_count());
  CHECK(run.threads >= 1);
  CHECK(run.frames_every == 0.05);
  CHECK_FALSE(run.quiet);
  CHECK(example.cfl == 0.25);
  CHECK(example.pressure == "terzaghi");
  CHECK(example.profile_times == std::vector<double>{0.5, 1.0});
}

TEST_CASE("every flag is read in both syntaxes") {
  for (const bool with_equals : {false, true}) {
    const std::vector<std::pair<std::string, std::string>> flags = {
        {"--dx", "0.002"},
        {"--t-end", "1.5"},
        {"--out", "results/run 1"},
        {"--threads", "3"},
        {"--frames-every", "0"},
        {"--cfl", "1"},
        {"--layers", "+10"},
        {"--label", "-x"},
        {"--effective-pressure", "fourtakas-rogers"},
        {"--profile-times", "0.25,0.5,2e-1"}};
    std::vector<std::string> args;
    for (const auto& [flag, value] : flags) {
      if (with_equals) {
        args.push_back(flag + "=" + value);
      } else {
        args.push_back(flag);
        args.push_back(value);
      }
    }
    args.push_back("--quiet");
    args.push_back("--no-viscosity");
    std::vector<const char*> argv = {"prog"};
    for (const std::string& arg : args) argv.push_back(arg.c_str());
    Example example;
    REQUIRE(example.command_line.parse(static_cast<int>(argv.size()), argv.data()));
    const RunOptions& run = example.command_line.run();
    CHECK(run.dx == 0.002);
    CHECK(run.t_end == 1.5);
    CHECK(run.out == "results/run 1");
    CHECK(run.threads == 3);
    CHECK(run.frames_every == 0.0);
    CHECK(run.quiet);
    CHECK(example.cfl == 1.0);
    CHECK(example.layers == 10);
    CHECK(example.label == "-x");
    CHECK(example.pressure == "fourtakas-rogers");
    CHECK(example.profile_times == std::vector<double>{0.25, 0.5, 0.2});
    CHECK(example.no_viscosity);
  }
  Example example;
  REQUIRE(parse(example.command_line, {"--profile-times=", "--dx=1"}));
  CHECK(example.profile_times.empty());
  CHECK(example.command_line.run().dx == 1.0);
}

TEST_CASE("a flag given twice is refused, naming the flag and both values") {
  using Catch::Matchers::Contains;
  CHECK_THAT(usage_error({"--dx", "0.04", "--dx", "0.05"}),
             Contains("--dx: given twice") && Contains("'0.04' then '0.05'"));
  CHECK_THAT(usage_error({"--dx=0.04", "--t-end", "1", "--dx", "0.04"}),
             Contains("--dx: given twice"));
  CHECK_THAT(usage_error({"--quiet", "--quiet"}), Contains("--quiet: given twice"));
  CHECK_THAT(usage_error({"--profile-times=", "--profile-times", "1"}),
             Contains("--profile-times: given twice"));
}

TEST_CASE("each mistake throws UsageError naming the flag, the value and the range") {
  using Catch::Matchers::Contains;
  CHECK_THAT(usage_error({"--bogus", "1"}), Contains("--bogus") && Contains("unknown"));
  CHECK_THAT(usage_error({"-x"}), Contains("-x"));
  CHECK_THAT(usage_error({"stray"}), Contains("stray"));
  CHECK_THAT(usage_error({"--dx"}), Contains("--dx") && Contains("missing value"));
  CHECK_THAT(usage_error({"--dx", "--t-end", "1"}), Contains("--dx") && Contains("missing value"));
  CHECK_THAT(usage_error({"--dx", "abc"}), Contains("--dx") && Contains("'abc'"));
  CHECK_THAT(usage_error({"--dx=0.01x"}), Contains("--dx") && Contains("'0.01x'"));
  CHECK_THAT(usage_error({"--dx", ""}), Contains("--dx"));
  CHECK_THAT(usage_error({"--dx", "nan"}), Contains("--dx") && Contains("'nan'"));
  CHECK_THAT(usage_error({"--t-end", "inf"}), Contains("--t-end") && Contains("'inf'"));
  CHECK_THAT(usage_error({"--dx", "0"}),
             Contains("--dx") && Contains("0 is out of range") && Contains("> 0"));
  CHECK_THAT(usage_error({"--t-end=-1"}), Contains("--t-end") && Contains("-1") && Contains("> 0"));
  CHECK_THAT(usage_error({"--frames-every", "-0.1"}),
             Contains("--frames-every") && Contains("-0.1") && Contains(">= 0"));
  CHECK_THAT(usage_error({"--threads", "0"}), Contains("--threads") && Contains(">= 1"));
  CHECK_THAT(usage_error({"--threads", "2.5"}), Contains("--threads") && Contains("'2.5'"));
  CHECK_THAT(usage_error({"--threads", "99999999999"}), Contains("--threads") && Contains(">= 1"));
  CHECK_THAT(usage_error({"--out="}), Contains("--out"));
  CHECK_THAT(usage_error({"--quiet=yes"}), Contains("--quiet") && Contains("no value"));
  CHECK_THAT(usage_error({"--cfl", "1.5"}),
             Contains("--cfl") && Contains("1.5") && Contains("in [0, 1]"));
  CHECK_THAT(usage_error({"--layers", "11"}), Contains("--layers") && Contains("in [1, 10]"));
  CHECK_THAT(usage_error({"--effective-pressure", "mohr"}),
             Contains("--effective-pressure") && Contains("'mohr'") &&
                 Contains("terzaghi|fourtakas-rogers"));
  CHECK_THAT(usage_error({"--profile-times", "0.25,,0.5"}),
             Contains("--profile-times") && Contains("0.25,,0.5"));
  CHECK_THAT(usage_error({"--profile-times", "0.25,"}), Contains("--profile-times"));
}

TEST_CASE("help (--help, -h) stops parsing and usage lists every flag") {
  for (const char* help : {"--help", "-h"}) {
    Example example;
    CHECK_FALSE(parse(example.command_line, {"--dx", "0.5", help, "--bogus"}));
    CHECK(example.command_line.exit_text() == example.command_line.usage());
  }
  const Example example;
  const std::string usage = example.command_line.usage();
  CHECK(usage.starts_with("Usage: dam_break [options]\nA 2D dam break.\n"));
  for (const char* flag :
       {"--dx <m>", "--t-end <s>", "--out <dir>", "--threads <n>", "--frames-every <s>", "--quiet",
        "--cfl <x>", "--layers <n>", "--label <text>",
        "--effective-pressure <terzaghi|fourtakas-rogers>", "--profile-times <x,...>",
        "--no-viscosity", "-h, --help", "--version"}) {
    CHECK_THAT(usage, Catch::Matchers::Contains(flag));
  }
  CHECK_THAT(usage, Catch::Matchers::Contains("Courant number (in [0, 1]) [default: 0.25]"));
  CHECK_THAT(usage, Catch::Matchers::Contains("[default: 0.01]"));
  CHECK_THAT(usage, Catch::Matchers::Contains("[default: out/dam_break]"));
  CHECK_THAT(usage, Catch::Matchers::Contains("[default: 0.5,1]"));
}

TEST_CASE("version (--version) stops parsing and names the program and silt's version") {
  Example example;
  CHECK_FALSE(parse(example.command_line, {"--bogus", "--version"}));
  CHECK(example.command_line.exit_text() == "dam_break (silt " SILT_VERSION_STRING ")\n");
  CHECK(example.command_line.version_text() == example.command_line.exit_text());
}

TEST_CASE("a tool's command line has only its own flags, some required") {
  using Catch::Matchers::Contains;
  std::string profiles;
  double time = 0;
  CommandLine tool("score", "Scores a profile.");
  tool.add_option("--profiles", profiles, "profiles.csv");
  tool.add_option("--time", time, "time [s]", silt::app::Range::at_least(0));
  tool.require("--profiles");
  tool.append_help("--time", "a time the file holds");
  const std::string usage = tool.usage();
  CHECK_THAT(usage, Contains("--profiles <text>  profiles.csv [required]"));
  CHECK_THAT(usage, Contains("time [s] (>= 0); a time the file holds [default: 0]"));
  CHECK_THAT(usage, !Contains("--dx") && !Contains("--threads"));
  const auto error = [&](std::initializer_list<const char*> args) -> std::string {
    try {
      parse(tool, args);
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(error({"--time", "1"}), Contains("--profiles is required"));
  CHECK_THAT(error({"--dx", "1"}), Contains("unknown option '--dx'"));
  CommandLine again("score", "");
  again.add_option("--profiles", profiles, "profiles.csv");
  again.add_option("--time", time, "time [s]", silt::app::Range::at_least(0));
  again.require("--profiles");
  CHECK(parse(again, {"--profiles=p.csv", "--time", "0.5"}));
  CHECK(profiles == "p.csv");
  CHECK(time == 0.5);
  CHECK_THROWS_AS(again.require("--bogus"), std::invalid_argument);
}

TEST_CASE("defaults outside their own range are a programming error") {
  RunOptions defaults = example_defaults();
  defaults.dx = 0.0;
  CHECK_THROWS_AS(CommandLine("prog", "", defaults), std::invalid_argument);
  CommandLine command_line("prog", "", example_defaults());
  double negative = -1.0;
  CHECK_THROWS_AS(command_line.add_option("--x", negative, "", 0.0, 1.0), std::invalid_argument);
  std::string choice = "other";
  CHECK_THROWS_AS(command_line.add_choice("--c", choice, "", {"a", "b"}), std::invalid_argument);
  double value = 0.5;
  CHECK_THROWS_AS(command_line.add_option("--dx", value, "", 0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(command_line.add_option("x", value, "", 0.0, 1.0), std::invalid_argument);
}

TEST_CASE("guarded_main turns exceptions into exit codes") {
  using silt::app::guarded_main;
  CHECK(guarded_main("test", [] { return 0; }) == 0);
  CHECK(guarded_main("test", [] { return 3; }) == 3);
  CHECK(guarded_main("test", []() -> int { throw UsageError("--dx: bad"); }) == 2);
  CHECK(guarded_main("test", []() -> int { throw std::invalid_argument("bad scene"); }) == 2);
  CHECK(guarded_main("test", []() -> int { throw std::runtime_error("disk full"); }) == 1);
  CHECK(guarded_main("test", []() -> int { throw 42; }) == 1);
  CHECK_NOTHROW(silt::app::set_thread_count(1));
  CHECK_THROWS_AS(silt::app::set_thread_count(0), std::invalid_argument);
}

TEST_CASE("Progress prints a final line, and nothing when quiet") {
  std::FILE* sink = std::tmpfile();
  REQUIRE(sink != nullptr);
  silt::app::Progress progress(2.0, 1000, false, sink);
  progress.update(0.5, 10);  // within the first second: no report
  progress.finish(2.0, 40);
  silt::app::Progress quiet(2.0, 1000, true, sink);
  quiet.update(1.0, 20);
  quiet.finish(2.0, 40);
  CHECK(progress.wall_seconds() >= 0.0);
  std::rewind(sink);
  char buffer[256] = {};
  const std::size_t length = std::fread(buffer, 1, sizeof buffer - 1, sink);
  std::fclose(sink);
  const std::string text(buffer, length);
  CHECK_THAT(text, Catch::Matchers::StartsWith("done: t = 2 / 2 s, 40 steps"));
  CHECK(text.find('\n') == text.size() - 1);  // one line only
}

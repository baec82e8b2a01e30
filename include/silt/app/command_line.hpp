// SPDX-License-Identifier: MIT
/// @file
/// The command line every example shares: common run flags (--dx, --t-end, --out, --threads,
/// --frames-every, --quiet, ...), per-example options checked at parse time, --help and
/// --version, usage text, and a main() wrapper that turns errors into exit codes.
#pragma once

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <limits>
#include <silt/core/number_text.hpp>
#include <silt/core/parallel.hpp>
#include <silt/io/vtk.hpp>
#include <silt/version.hpp>
#include <silt/viscous_stage/explicit.hpp>
#include <silt/viscous_stage/implicit.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace silt::app {

/// The thread count used when --threads is not given: silt::parallel's team size
/// (SILT_NUM_THREADS, else OMP_NUM_THREADS, else the hardware threads).
inline int default_thread_count() { return parallel::thread_count(); }

/// The flags every example has; an example passes its own defaults to CommandLine.
struct RunOptions {
  std::string program{};              ///< the program's name, for the banner (set by CommandLine)
  double dx = 0.0;                    ///< --dx <m>: initial particle spacing (> 0)
  double t_end = 0.0;                 ///< --t-end <s>: simulated end time (> 0)
  std::filesystem::path out = "out";  ///< --out <dir>: output folder (non-empty)
  int threads = default_thread_count();  ///< --threads <n>: threads (>= 1)
  double frames_every = 0.0;  ///< --frames-every <s>: simulated time between frames (0 = none)
  /// --frame-encoding raw|base64|zlib: how frames store their arrays (zlib with SILT_WITH_ZLIB)
  io::VtkEncoding frame_encoding = io::VtkEncoding::appended_raw;
  bool quiet = false;  ///< --quiet: no banner or done line on stdout, no progress on stderr
  double checkpoint_every = 0.0;    ///< --checkpoint-every <s>: simulated time between checkpoints
  std::filesystem::path restart{};  ///< --restart <file>: resume from this checkpoint (empty: none)
};

/// A mistake on the command line; guarded_main() reports it and returns exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The valid values of a number option; an infinite end is open (values are always finite).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool exclusive_min = false;
  bool exclusive_max = false;

  /// [min, max].
  static Range closed(double min, double max) { return {min, max, false, false}; }
  /// (min, inf): e.g. Range::above(0) for a length.
  static Range above(double min) { return {min, std::numeric_limits<double>::infinity(), true}; }
  /// [min, inf).
  static Range at_least(double min) { return {min, std::numeric_limits<double>::infinity()}; }

  /// Whether value lies in the range.
  [[nodiscard]] bool contains(double value) const {
    return std::isfinite(value) && (exclusive_min ? value > min : value >= min) &&
           (exclusive_max ? value < max : value <= max);
  }
  /// The range in words: "> 0", ">= 1", "<= 2", "in [0, 1]", "any number".
  [[nodiscard]] std::string text() const;
};

namespace detail {

/// Shortest round-trip text of a number ("0.01", "1e-05", "inf").
using silt::number_text;

/// Parses the whole of text as a number of type T (double or int); nullopt-like false on
/// malformed text, trailing garbage, overflow, NaN or infinity. A leading '+' is accepted.
template <class T>
bool parse_number(std::string_view text, T& value) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc{} || result.ptr != text.data() + text.size()) {
    return false;
  }
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(value);
  return true;
}

}  // namespace detail

inline std::string Range::text() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  const auto num = [](double value) { return detail::number_text(value); };
  if (has_min && has_max) {
    return "in " + std::string(exclusive_min ? "(" : "[") + num(min) + ", " + num(max) +
           (exclusive_max ? ")" : "]");
  }
  if (has_min) return (exclusive_min ? "> " : ">= ") + num(min);
  if (has_max) return (exclusive_max ? "< " : "<= ") + num(max);
  return "any number";
}

/// The command line of one example: the RunOptions flags plus the example's own options (or,
/// for a tool, its own options only). Options write into variables the caller owns, which must
/// outlive parse(). Each flag may be given once. Not copyable.
class CommandLine {
 public:
  /// A command line for program with the example's defaults; throws std::invalid_argument if a
  /// default breaks its own range.
  CommandLine(std::string program, std::string description, RunOptions defaults);
  /// A command line with none of the RunOptions flags (a tool such as score_profiles).
  CommandLine(std::string program, std::string description)
      : program_(std::move(program)), description_(std::move(description)) {
    run_.program = program_;
  }
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// A number option in [min, max] (use +-infinity for an open end).
  void add_option(std::string flag, double& target, std::string help, double min, double max) {
    add_option(std::move(flag), target, std::move(help), Range::closed(min, max));
  }
  /// A number option in range (e.g. Range::above(0) for "> 0").
  void add_option(std::string flag, double& target, std::string help, Range range);
  /// An integer option in [min, max].
  void add_option(std::string flag, int& target, std::string help, int min, int max);
  /// A free string option.
  void add_option(std::string flag, std::string& target, std::string help);
  /// A string option that must be one of choices (e.g. terzaghi|fourtakas-rogers).
  void add_choice(std::string flag, std::string& target, std::string help,
                  std::vector<std::string> choices);
  /// A comma-separated list of numbers (e.g. --profile-times 0.25,0.5); empty text, empty list.
  void add_list(std::string flag, std::vector<double>& target, std::string help);
  /// A switch without value that sets target to true.
  void add_flag(std::string flag, bool& target, std::string help);

  /// Marks flag (already added) as one parse() requires.
  void require(std::string_view flag) { find(flag).required = true; }
  /// Adds text to the help of flag (already added), e.g. a rule that depends on other options.
  void append_help(std::string_view flag, const std::string& text) {
    find(flag).help += "; " + text;
  }

  /// Parses argv ("--flag value" and "--flag=value"). Returns false if --help, -h or --version
  /// was given (the caller prints exit_text() to stdout and exits 0). Throws UsageError with a
  /// one-line message naming the flag for an unknown flag, a flag given twice, a missing value,
  /// a malformed number, a value out of range or a required flag left out.
  bool parse(int argc, const char* const* argv);
  /// The common run options after parse().
  [[nodiscard]] const RunOptions& run() const { return run_; }
  /// Every flag with its value, help text, valid range and default.
  [[nodiscard]] std::string usage() const;
  /// "<program> (silt <version>)" and a newline.
  [[nodiscard]] std::string version_text() const {
    return program_ + " (silt " SILT_VERSION_STRING ")\n";
  }
  /// What to print when parse() returned false: version_text() after --version, else usage().
  [[nodiscard]] std::string exit_text() const { return version_asked_ ? version_text() : usage(); }

  /// Whether parse() saw flag (for defaults that depend on other options).
  [[nodiscard]] bool given(std::string_view flag) const {
    return std::any_of(options_.begin(), options_.end(),
                       [&](const Option& o) { return o.flag == flag && o.given; });
  }

 private:
  struct Option {
    std::string flag;
    std::string value_name;  // empty for a switch
    std::string help;        // with the valid values, if restricted
    std::string default_text;
    std::function<void(std::string_view value)> apply;  // throws UsageError
    bool required = false;                              // see require()
    bool given = false;                                 // set by parse()
    std::string given_text{};                           // the value parse() saw
  };
  void add(Option option);
  Option& find(std::string_view flag) {
    const auto option = std::find_if(options_.begin(), options_.end(),
                                     [&](const Option& o) { return o.flag == flag; });
    if (option == options_.end())
      throw std::invalid_argument("CommandLine: no flag " + std::string(flag));
    return *option;
  }
  [[noreturn]] static void fail(const std::string& flag, const std::string& message) {
    throw UsageError(flag + ": " + message);
  }

  std::string program_;
  std::string description_;
  RunOptions run_;
  std::vector<Option> options_;
  bool version_asked_ = false;  // set by parse()
};

inline CommandLine::CommandLine(std::string program, std::string description, RunOptions defaults)
    : program_(std::move(program)),
      description_(std::move(description)),
      run_(std::move(defaults)) {
  run_.program = program_;
  add_option("--dx", run_.dx, "initial particle spacing [m]", Range::above(0));
  add_option("--t-end", run_.t_end, "simulated end time [s]", Range::above(0));
  add({"--out", "<dir>", "output folder", run_.out.string(), [this](std::string_view value) {
         if (value.empty()) fail("--out", "the output folder must not be empty");
         run_.out = std::filesystem::path(value);
       }});
  if (run_.out.empty()) throw std::invalid_argument("CommandLine: default of --out is empty");
  add_option("--threads", run_.threads, "threads", 1, INT_MAX);
  add_option("--frames-every", run_.frames_every,
             "simulated time between ParaView frames [s], 0 for none", Range::at_least(0));
  std::string encodings, encoding_default;
  for (const auto& [name, encoding] : io::vtk_encoding_names) {
    if (!io::vtk_encoding_available(encoding)) continue;
    encodings += (encodings.empty() ? "" : "|") + std::string(name);
    if (encoding == run_.frame_encoding) encoding_default = name;
  }
  if (encoding_default.empty())
    throw std::invalid_argument("CommandLine: default of --frame-encoding is not available");
  add({"--frame-encoding", "<" + encodings + ">",
       "how frames store their arrays: raw (appended binary), base64 (inline text)" +
           std::string(io::vtk_encoding_available(io::VtkEncoding::zlib)
                           ? " or zlib (appended, compressed: smaller, slower to write)"
                           : ""),
       encoding_default, [this, encodings](std::string_view value) {
         for (const auto& [name, encoding] : io::vtk_encoding_names) {
           if (name == value && io::vtk_encoding_available(encoding)) {
             run_.frame_encoding = encoding;
             return;
           }
         }
         fail("--frame-encoding", "'" + std::string(value) + "' is not one of " + encodings);
       }});
  add_flag("--quiet", run_.quiet, "no banner or done line on stdout, no progress on stderr");
  add_option("--checkpoint-every", run_.checkpoint_every,
             "simulated time between checkpoints under <out>/checkpoints/ [s], 0 for none",
             Range::at_least(0));
  add({"--restart", "<file>", "resume from this checkpoint (same scene and flags)", "",
       [this](std::string_view value) {
         if (value.empty()) fail("--restart", "the checkpoint path must not be empty");
         run_.restart = std::filesystem::path(value);
       }});
  options_[0].value_name = "<m>";  // --dx
  options_[1].value_name = "<s>";  // --t-end
  options_[4].value_name = "<s>";  // --frames-every
  options_[7].value_name = "<s>";  // --checkpoint-every
}

inline void CommandLine::add_option(std::string flag, double& target, std::string help,
                                    Range range) {
  if (!range.contains(target)) {
    throw std::invalid_argument("CommandLine: default of " + flag + " is not " + range.text());
  }
  help += " (" + range.text() + ")";
  const std::string shown = detail::number_text(target);
  add({flag, "<x>", std::move(help), shown, [flag, &target, range](std::string_view text) {
         double value = 0.0;
         if (!detail::parse_number(text, value)) {
           fail(flag, "expected a number, got '" + std::string(text) + "'");
         }
         if (!range.contains(value)) {
           fail(flag, std::string(text) + " is out of range (must be " + range.text() + ")");
         }
         target = value;
       }});
}

inline void CommandLine::add_option(std::string flag, int& target, std::string help, int min,
                                    int max) {
  Range range = Range::closed(min, max);
  if (max == INT_MAX) range.max = std::numeric_limits<double>::infinity();
  if (min == INT_MIN) range.min = -std::numeric_limits<double>::infinity();
  if (target < min || target > max) {
    throw std::invalid_argument("CommandLine: default of " + flag + " is not " + range.text());
  }
  help += " (" + range.text() + ")";
  add({flag, "<n>", std::move(help), std::to_string(target),
       [flag, &target, min, max, range](std::string_view text) {
         long long value = 0;
         if (!detail::parse_number(text, value)) {
           fail(flag, "expected an integer, got '" + std::string(text) + "'");
         }
         if (value < min || value > max) {
           fail(flag, std::string(text) + " is out of range (must be " + range.text() + ")");
         }
         target = static_cast<int>(value);
       }});
}

inline void CommandLine::add_option(std::string flag, std::string& target, std::string help) {
  add({std::move(flag), "<text>", std::move(help), target,
       [&target](std::string_view text) { target = std::string(text); }});
}

inline void CommandLine::add_choice(std::string flag, std::string& target, std::string help,
                                    std::vector<std::string> choices) {
  if (std::find(choices.begin(), choices.end(), target) == choices.end()) {
    throw std::invalid_argument("CommandLine: default of " + flag + " is not one of its choices");
  }
  std::string names;
  for (const std::string& choice : choices) {
    if (!names.empty()) names += '|';
    names += choice;
  }
  add({flag, "<" + names + ">", std::move(help), target,
       [flag, &target, choices, names](std::string_view text) {
         if (std::find(choices.begin(), choices.end(), text) == choices.end()) {
           fail(flag, "'" + std::string(text) + "' is not one of " + names);
         }
         target = std::string(text);
       }});
}

inline void CommandLine::add_list(std::string flag, std::vector<double>& target, std::string help) {
  std::string shown;
  for (const double value : target) {
    if (!shown.empty()) shown += ',';
    shown += detail::number_text(value);
  }
  add({flag, "<x,...>", std::move(help), shown, [flag, &target](std::string_view text) {
         std::vector<double> values;
         for (std::size_t start = 0; !text.empty() && start <= text.size();) {
           const std::size_t end = std::min(text.find(',', start), text.size());
           double value = 0.0;
           if (!detail::parse_number(text.substr(start, end - start), value)) {
             fail(flag, "expected comma-separated numbers, got '" + std::string(text) + "'");
           }
           values.push_back(value);
           start = end + 1;
         }
         target = std::move(values);
       }});
}

inline void CommandLine::add_flag(std::string flag, bool& target, std::string help) {
  add({std::move(flag), "", std::move(help), target ? "on" : "off",
       [&target](std::string_view) { target = true; }});
}

inline void CommandLine::add(Option option) {
  if (option.flag.size() < 3 || !option.flag.starts_with("--") || option.flag == "--help" ||
      option.flag == "--version" || option.flag.find('=') != std::string::npos) {
    throw std::invalid_argument("CommandLine: invalid flag name '" + option.flag + "'");
  }
  for (const Option& other : options_) {
    if (other.flag == option.flag) {
      throw std::invalid_argument("CommandLine: flag " + option.flag + " added twice");
    }
  }
  options_.push_back(std::move(option));
}

inline bool CommandLine::parse(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h" || arg == "--version") {
      version_asked_ = arg == "--version";
      return false;
    }
  }
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (!arg.starts_with("--")) {
      if (arg.starts_with("-") && arg.size() > 1) {
        throw UsageError("unknown option '" + std::string(arg) + "' (see --help)");
      }
      throw UsageError("unexpected argument '" + std::string(arg) + "' (see --help)");
    }
    const std::size_t equals = arg.find('=');
    const std::string flag(arg.substr(0, equals));
    const auto option = std::find_if(options_.begin(), options_.end(),
                                     [&](const Option& o) { return o.flag == flag; });
    if (option == options_.end()) throw UsageError("unknown option '" + flag + "' (see --help)");
    std::string_view value;
    if (option->value_name.empty()) {
      if (equals != std::string_view::npos) fail(flag, "takes no value");
    } else if (equals != std::string_view::npos) {
      value = arg.substr(equals + 1);
    } else if (i + 1 < argc && !std::string_view(argv[i + 1]).starts_with("--")) {
      value = argv[++i];
    } else {
      fail(flag, "missing value " + option->value_name);
    }
    if (option->given) {
      fail(flag, option->value_name.empty() ? "given twice (give each flag once)"
                                            : "given twice, '" + option->given_text + "' then '" +
                                                  std::string(value) + "' (give each flag once)");
    }
    option->given = true;
    option->given_text = value;
    option->apply(value);
  }
  for (const Option& option : options_) {
    if (option.required && !option.given)
      throw UsageError(option.flag + " is required (see --help)");
  }
  return true;
}

inline std::string CommandLine::usage() const {
  std::string out = "Usage: " + program_ + " [options]\n";
  if (!description_.empty()) out += description_ + "\n";
  out += "\nOptions:\n";
  constexpr std::size_t max_width = 28;  // a longer flag puts its help on the next line
  std::size_t width = std::string_view("-h, --help").size();
  for (const Option& option : options_) {
    const std::size_t left = option.flag.size() + 1 + option.value_name.size();
    if (left <= max_width) width = std::max(width, left);
  }
  for (const Option& option : options_) {
    std::string left = option.flag + (option.value_name.empty() ? "" : " " + option.value_name);
    if (left.size() > width) left += "\n" + std::string(width + 2, ' ');
    left.resize(std::max(left.size(), width), ' ');
    out += "  " + left + "  " + option.help;
    if (option.required) {
      out += " [required]";
    } else if (!option.value_name.empty()) {
      out += " [default: " + option.default_text + "]";
    }
    out += '\n';
  }
  for (const auto& [flag, help] :
       {std::pair<std::string, std::string_view>{"-h, --help", "show this help and exit"},
        {"--version", "print the version and exit"}}) {
    std::string left = flag;
    left.resize(width, ' ');
    out += "  " + left + "  " + std::string(help) + "\n";
  }
  return out;
}

/// Runs body() and turns errors into exit codes: UsageError and std::invalid_argument print
/// "<program>: <message>" on stderr and return 2; any other exception prints
/// "<program>: error: <message>" and returns 1. Otherwise returns body()'s value.
inline int guarded_main(std::string_view program, const std::function<int()>& body) {
  const auto report = [&](std::string_view prefix, const char* message) {
    std::fprintf(stderr, "%.*s: %.*s%s\n", static_cast<int>(program.size()), program.data(),
                 static_cast<int>(prefix.size()), prefix.data(), message);
  };
  try {
    return body();
  } catch (const UsageError& e) {
    report("", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    report("", e.what());
    return 2;
  } catch (const std::exception& e) {
    report("error: ", e.what());
    return 1;
  } catch (...) {
    report("error: ", "unknown exception");
    return 1;
  }
}

/// Sets silt::parallel's team size (>= 1).
inline void set_thread_count(int threads) {
  if (threads < 1) throw std::invalid_argument("thread count must be >= 1");
  parallel::set_thread_count(threads);
}

/// The viscous-stage flags of the examples: --viscous-stage implicit|explicit into `stage`
/// (default as given) and --viscous-tolerance into implicit.tolerance.
inline void add_viscous_stage_options(CommandLine& cli, std::string& stage,
                                      viscous_stage::Implicit& implicit) {
  cli.add_choice("--viscous-stage", stage,
                 "viscous term solved implicitly (conjugate gradient; no viscous time-step "
                 "bound) or explicitly (time step <= 0.125 h^2 rho / eta_max)",
                 {"implicit", "explicit"});
  cli.add_option("--viscous-tolerance", implicit.tolerance,
                 "relative residual at which the implicit viscous solve stops", 1e-14, 0.1);
  cli.add_option("--viscous-explicit-below", implicit.explicit_below,
                 "implicit stage: pairs whose smaller viscosity is below this [Pa s] are "
                 "explicit, the rest solved (0: every pair solved; e.g. 0.1 leaves the water "
                 "explicit beside a sediment)",
                 Range::at_least(0));
}

/// Returns run(Stage{}) for the viscous stage that --viscous-stage named: "implicit" gives
/// viscous_stage::Implicit, anything else viscous_stage::Explicit (add_viscous_stage_options
/// admits only the two).
template <class Run>
decltype(auto) with_viscous_stage(const std::string& stage, Run&& run) {
  if (stage == "implicit") return run(viscous_stage::Implicit{});
  return run(viscous_stage::Explicit{});
}

}  // namespace silt::app

// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// A small command-line parser for the vservo subcommands: declared options,
// --help, and one-line errors that say what was wrong and what is expected.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <vservo/core/ValidRange.h>

namespace vservo::cli {

/// Thrown for a bad command line; the message is printed as-is on one line.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class CommandLine {
public:
  /// `command` of the program `program` (its usage reads "usage: PROGRAM COMMAND ..."); an
  /// empty `program` makes `command` a program of its own (a benchmark binary).
  CommandLine(std::string command, std::string summary, const std::string &program = "vservo");

  /// An option that takes a value: `--name VALUE`. A default of nullopt makes it required
  /// unless `optional` is set.
  CommandLine &value(const std::string &name, const std::string &value_name, const std::string &help,
                     std::optional<std::string> default_value = std::nullopt, bool optional = false);
  /// An option that may be given several times: `--name A --name B`; required (at least once)
  /// unless `optional` is set.
  CommandLine &repeated(const std::string &name, const std::string &value_name, const std::string &help,
                        bool optional = false);
  /// A switch without value: `--name`.
  CommandLine &flag(const std::string &name, const std::string &help);
  /// Positional arguments (a name for the help text; at least `min_count` of them).
  CommandLine &positionals(const std::string &value_name, const std::string &help, std::size_t min_count);
  /// The valid range of the option declared last: number() and integer() refuse values
  /// outside it, and the help text states it.
  CommandLine &within(const ValidRange &range);
  /// The words the option declared last accepts: parse() refuses any other value, naming the
  /// option and listing them, and the help text lists them.
  CommandLine &one_of(const std::vector<std::string> &choices);
  /// An older spelling of the option declared last's value `value`, still accepted: parse()
  /// reads `old_value` as `value`, and the help lists it as an alias.
  CommandLine &value_alias(const std::string &old_value, const std::string &value);
  /// The option declared last (or the positionals, when declared last) reads a file that "-"
  /// may replace by standard input: parse() refuses "-" for two of them, and an option's help
  /// says so (the positionals' help says what they read there).
  CommandLine &standard_input();
  /// The option declared last writes a file that "-" may replace by standard output.
  CommandLine &standard_output();
  /// An older name of the option declared last, still accepted (`--old VALUE` is `--name
  /// VALUE`) and listed in its help as an alias.
  CommandLine &alias(const std::string &old_name);

  /// Parses argv (without the program and command names). Returns false when --help was
  /// given (the help text has been printed); throws UsageError on a bad command line. After
  /// `--`, every argument is positional, even one that starts with `--` or `-`.
  bool parse(const std::vector<std::string> &args);

  /// The help text, wrapped to `width` columns (help_width(): the terminal's, else 80).
  std::string help(std::size_t width = 80) const;

  bool has(const std::string &name) const;
  bool flag_set(const std::string &name) const;
  /// Whether the option was on the command line (its default does not count).
  bool given(const std::string &name) const { return flag_set(name); }
  std::string text(const std::string &name) const;
  std::vector<std::string> all(const std::string &name) const;
  const std::vector<std::string> &positional_values() const { return positional_values_; }

  /// A decimal number (features/DecimalNumber.h), within the option's range when it has one;
  /// else a UsageError naming the option, what it is for and what was given.
  double number(const std::string &name) const;
  double positive_number(const std::string &name) const;
  /// nullopt when the option's value is `word` (e.g. "auto"), else number(name).
  std::optional<double> number_unless(const std::string &name, const std::string &word) const;
  /// A whole number, within the option's range when it has one.
  long integer(const std::string &name) const;
  /// One of the listed words; the error lists them.
  std::string choice(const std::string &name, const std::vector<std::string> &choices) const;

private:
  enum class Kind { value, repeated, flag };
  struct Option {
    Kind kind;
    std::string value_name;
    std::string help;
    std::optional<std::string> default_value;
    bool optional;
    std::optional<ValidRange> range;
    std::vector<std::string> choices;
    std::vector<std::string> aliases;
    std::vector<std::pair<std::string, std::string>> value_aliases;  ///< old value, value
    std::string standard_stream;  ///< "standard input" or "standard output" when "-" names one
  };

  void declare(const std::string &name);
  const Option &declared(const std::string &name) const;
  void check_range(const std::string &name, double value) const;
  void check_choice(const std::string &name, const std::vector<std::string> &choices, const std::string &value) const;
  bool is_required(const Option &option) const;
  Option &declared_last(const std::string &what);
  void check_standard_input_once() const;

  std::string command_;
  std::string invocation_;  ///< how a user runs it: "vservo detect", "vservo_bench"
  std::string summary_;
  std::vector<std::string> order_;
  std::map<std::string, Option> options_;
  std::map<std::string, std::string> aliases_;  ///< old name -> the option's name
  std::map<std::string, std::vector<std::string>> values_;
  std::string positional_name_;
  std::string positional_help_;
  std::size_t positional_min_ = 0;
  bool takes_positionals_ = false;
  bool positionals_last_ = false;       ///< positionals() was the last declaration
  bool positionals_standard_input_ = false;
  std::vector<std::string> positional_values_;
};

/// Parses a whole string as a decimal number; nullopt for anything else ("1.5x", "0x10", "nan", "").
std::optional<double> parse_finite_double(const std::string &text);

/// `text` as a decimal number within `range`, or a UsageError "WHAT: ..." (`what` names the
/// argument: "fk: Q3", "sensitivity: --values").
double checked_number(const std::string &text, const ValidRange &range, const std::string &what);

/// Splits "1,3" into {"1", "3"}.
std::vector<std::string> split_list(const std::string &text, char separator = ',');

}  // namespace vservo::cli

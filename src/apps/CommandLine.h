#pragma once
// A small command-line parser for the vservo subcommands: declared options,
// --help, and one-line errors that say what was wrong and what is expected.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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

  /// Parses argv (without the program and command names). Returns false when --help was
  /// given (the help text has been printed); throws UsageError on a bad command line.
  bool parse(const std::vector<std::string> &args);

  std::string help() const;

  bool has(const std::string &name) const;
  bool flag_set(const std::string &name) const;
  std::string text(const std::string &name) const;
  std::vector<std::string> all(const std::string &name) const;
  const std::vector<std::string> &positional_values() const { return positional_values_; }

  /// A finite number; `what` tells the user what the number is for.
  double number(const std::string &name) const;
  double positive_number(const std::string &name) const;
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
  };

  const Option &declared(const std::string &name) const;

  std::string command_;
  std::string invocation_;  ///< how a user runs it: "vservo detect", "vservo_bench"
  std::string summary_;
  std::vector<std::string> order_;
  std::map<std::string, Option> options_;
  std::map<std::string, std::vector<std::string>> values_;
  std::string positional_name_;
  std::string positional_help_;
  std::size_t positional_min_ = 0;
  bool takes_positionals_ = false;
  std::vector<std::string> positional_values_;
};

/// Parses a whole string as a finite double; nullopt for anything else ("1.5x", "nan", "").
std::optional<double> parse_finite_double(const std::string &text);

/// Splits "1,3" into {"1", "3"}.
std::vector<std::string> split_list(const std::string &text, char separator = ',');

/// Joins {"color", "texture"} into "color, texture" (for help texts and error messages).
std::string join_list(const std::vector<std::string> &items, const std::string &separator = ", ");

}  // namespace vservo::cli

// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/io/CommandLine.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include <vservo/core/DecimalNumber.h>
#include <vservo/core/TextInput.h>
#include <vservo/core/TextList.h>
#include <vservo/core/TextWrap.h>

namespace vservo::cli {

std::optional<double> parse_finite_double(const std::string &text) { return parse_decimal(text).value; }

double checked_number(const std::string &text, const ValidRange &range, const std::string &what)
{
  const DecimalNumber number = parse_decimal(text);
  if (!number.value)
    throw UsageError(what + ": " + number.problem);
  if (!range.contains(*number.value))
    throw UsageError(what + " must be in " + range.text() + ", got " + quoted_excerpt(text));
  return *number.value;
}

std::vector<std::string> split_list(const std::string &text, char separator)
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator))
    parts.push_back(part);
  return parts;
}

CommandLine::CommandLine(std::string command, std::string summary, const std::string &program)
    : command_(std::move(command)), invocation_(program.empty() ? command_ : program + " " + command_),
      summary_(std::move(summary))
{
}

// Two declarations of one name would silently keep the last one's help and default (the
// illumination --gain and the servo gain once collided so): a programming error.
void CommandLine::declare(const std::string &name)
{
  if (options_.count(name) != 0 || aliases_.count(name) != 0)
    throw std::logic_error(command_ + ": option --" + name + " declared twice");
  order_.push_back(name);
  positionals_last_ = false;
}

CommandLine &CommandLine::value(const std::string &name, const std::string &value_name, const std::string &help,
                                std::optional<std::string> default_value, bool optional)
{
  declare(name);
  options_[name] =
      Option{Kind::value, value_name, help, std::move(default_value), optional, std::nullopt, {}, {}, {}, {}};
  return *this;
}

CommandLine &CommandLine::repeated(const std::string &name, const std::string &value_name, const std::string &help,
                                   bool optional)
{
  declare(name);
  options_[name] = Option{Kind::repeated, value_name, help, std::nullopt, optional, std::nullopt, {}, {}, {}, {}};
  return *this;
}

CommandLine &CommandLine::flag(const std::string &name, const std::string &help)
{
  declare(name);
  options_[name] = Option{Kind::flag, "", help, std::nullopt, true, std::nullopt, {}, {}, {}, {}};
  return *this;
}

CommandLine &CommandLine::within(const ValidRange &range)
{
  declared_last("within").range = range;
  return *this;
}

CommandLine &CommandLine::one_of(const std::vector<std::string> &choices)
{
  declared_last("one_of").choices = choices;
  return *this;
}

CommandLine &CommandLine::value_alias(const std::string &old_value, const std::string &value)
{
  declared_last("value_alias").value_aliases.emplace_back(old_value, value);
  return *this;
}

CommandLine::Option &CommandLine::declared_last(const std::string &what)
{
  if (order_.empty())
    throw std::logic_error(what + "() before any option of " + command_);
  return options_.at(order_.back());
}

CommandLine &CommandLine::standard_input()
{
  if (positionals_last_)
    positionals_standard_input_ = true;
  else
    declared_last("standard_input").standard_stream = "standard input";
  return *this;
}

CommandLine &CommandLine::standard_output()
{
  declared_last("standard_output").standard_stream = "standard output";
  return *this;
}

CommandLine &CommandLine::alias(const std::string &old_name)
{
  Option &option = declared_last("alias");
  if (options_.count(old_name) != 0 || aliases_.count(old_name) != 0)
    throw std::logic_error(command_ + ": alias --" + old_name + " is already a name");
  aliases_[old_name] = order_.back();
  option.aliases.push_back(old_name);
  return *this;
}

CommandLine &CommandLine::positionals(const std::string &value_name, const std::string &help, std::size_t min_count)
{
  takes_positionals_ = true;
  positional_name_ = value_name;
  positional_help_ = help;
  positional_min_ = min_count;
  positionals_last_ = true;
  return *this;
}

const CommandLine::Option &CommandLine::declared(const std::string &name) const
{
  const auto it = options_.find(name);
  if (it == options_.end())
    throw std::logic_error("option --" + name + " was not declared for " + command_);
  return it->second;
}

bool CommandLine::parse(const std::vector<std::string> &args)
{
  bool options_ended = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string &arg = args[i];
    if (!options_ended && arg == "--") {
      options_ended = true;
      continue;
    }
    if (!options_ended && (arg == "--help" || arg == "-h")) {
      std::cout << help(help_width());
      return false;
    }
    // A negative number is a value, not an option (vservo fk takes joint angles).
    const bool looks_like_option = !options_ended && arg.size() > 2 && arg.compare(0, 2, "--") == 0;
    if (!looks_like_option) {
      if (!takes_positionals_)
        throw UsageError(command_ + ": unexpected argument " + quoted_excerpt(arg) + " (see " + invocation_ + " --help)");
      positional_values_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (const auto alias = aliases_.find(name); alias != aliases_.end())
      name = alias->second;
    const auto it = options_.find(name);
    if (it == options_.end())
      throw UsageError(command_ + ": unknown option --" + name + " (see " + invocation_ + " --help)");
    const Option &option = it->second;
    if (option.kind == Kind::flag) {
      if (inline_value)
        throw UsageError(command_ + ": --" + name + " takes no value");
      values_[name].push_back("1");
      continue;
    }
    if (!inline_value) {
      // "--dt --out X" means that --dt's value was forgotten, not that it is "--out".
      const bool next_is_option = i + 1 < args.size() && args[i + 1].size() > 2 && args[i + 1].compare(0, 2, "--") == 0;
      if (i + 1 >= args.size() || next_is_option)
        throw UsageError(command_ + ": --" + name + " needs a value " + option.value_name + " (" + option.help + ")" +
                         (next_is_option ? ", got the option " + args[i + 1] : std::string()));
      inline_value = args[++i];
    }
    if (option.kind == Kind::value && !values_[name].empty())
      throw UsageError(command_ + ": --" + name + " given twice");
    for (const auto &[old_value, value] : option.value_aliases)
      if (*inline_value == old_value)
        inline_value = value;
    if (!option.choices.empty())
      check_choice(name, option.choices, *inline_value);
    values_[name].push_back(*inline_value);
  }
  for (const auto &[name, option] : options_) {
    const bool given = values_.count(name) != 0;
    if (option.kind == Kind::value && !given && !option.default_value && !option.optional)
      throw UsageError(command_ + ": missing --" + name + " " + option.value_name + " (" + option.help + ")");
    if (option.kind == Kind::repeated && !given && !option.optional)
      throw UsageError(command_ + ": missing --" + name + " " + option.value_name + " (" + option.help + ")");
  }
  check_standard_input_once();
  if (positional_values_.size() < positional_min_)
    throw UsageError(command_ + ": expected at least " + std::to_string(positional_min_) + " " + positional_name_ +
                     " argument(s), got " + std::to_string(positional_values_.size()));
  return true;
}

// Standard input can be read once: a second "-" would read nothing.
void CommandLine::check_standard_input_once() const
{
  std::vector<std::string> readers;
  for (const auto &[name, values] : values_)
    if (options_.at(name).standard_stream == "standard input")
      for (const std::string &value : values)
        if (value == "-")
          readers.push_back("--" + name);
  if (positionals_standard_input_)
    for (const std::string &value : positional_values_)
      if (value == "-")
        readers.push_back(positional_name_);
  if (readers.size() > 1)
    throw UsageError(command_ + ": " + join_list(readers) +
                     " name standard input (-), which only one of them can read");
}

bool CommandLine::is_required(const Option &option) const
{
  return option.kind != Kind::flag && !option.default_value && !option.optional;
}

std::string CommandLine::help(std::size_t width) const
{
  // The usage line lists every option as one unbreakable unit, optional ones in brackets.
  const std::string usage = "usage: " + invocation_;
  std::vector<std::string> units;
  for (const std::string &name : order_) {
    const Option &option = options_.at(name);
    std::string unit = "--" + name + (option.kind == Kind::flag ? "" : " " + option.value_name);
    if (!is_required(option))
      unit = "[" + unit + "]";
    units.push_back(unit + (option.kind == Kind::repeated ? "..." : ""));
  }
  if (takes_positionals_)
    units.push_back(positional_min_ > 0 ? positional_name_ + "..." : "[" + positional_name_ + "...]");
  std::size_t longest = 0;
  for (const std::string &unit : units)
    longest = std::max(longest, unit.size());
  const std::size_t indent = usage.size() + 1 + longest <= width ? usage.size() + 1 : 4;
  std::ostringstream out;
  const std::string listed = wrap_words(units, width, usage.size() + 1, indent);
  out << usage << (listed.rfind('\n', 0) == 0 ? "" : " ") << listed << "\n\n"
      << wrap_text(summary_, width) << "\n\noptions:\n";

  constexpr std::size_t kHelpColumn = 28;
  const auto entry = [&](std::string left, const std::string &text) {
    if (left.size() + 1 < kHelpColumn)
      left.resize(kHelpColumn, ' ');
    else
      left += "\n" + std::string(kHelpColumn, ' ');
    out << left << wrap_words(split_words(text), width, kHelpColumn, kHelpColumn) << '\n';
  };
  for (const std::string &name : order_) {
    const Option &option = options_.at(name);
    std::vector<std::string> notes;
    if (is_required(option) || (option.kind == Kind::repeated && !option.optional))
      notes.push_back("required");
    if (!option.choices.empty())
      notes.push_back("one of " + join_list(option.choices));
    for (const std::string &old_name : option.aliases)
      notes.push_back("--" + old_name + ": its older name, still accepted");
    for (const auto &[old_value, value] : option.value_aliases)
      notes.push_back(old_value + ": the older name of " + value + ", still accepted");
    if (option.range)
      notes.push_back(option.range->text());
    if (!option.standard_stream.empty())
      notes.push_back("- = " + option.standard_stream);
    if (option.default_value && !option.default_value->empty())
      notes.push_back("default: " + *option.default_value);
    const std::string text = option.help + (notes.empty() ? "" : " (" + join_list(notes, "; ") + ")");
    entry("  --" + name + (option.kind == Kind::flag ? "" : " " + option.value_name), text);
  }
  if (takes_positionals_)
    entry("  " + positional_name_, positional_help_);
  entry("  --help", "print this help and exit");
  entry("  --", "end of the options: every later argument is a " +
                    (takes_positionals_ ? positional_name_ : std::string("positional argument")) +
                    ", even one that starts with -");
  return out.str();
}

bool CommandLine::has(const std::string &name) const
{
  const Option &option = declared(name);
  return values_.count(name) != 0 || option.default_value.has_value();
}

bool CommandLine::flag_set(const std::string &name) const
{
  declared(name);
  return values_.count(name) != 0;
}

std::string CommandLine::text(const std::string &name) const
{
  const Option &option = declared(name);
  const auto it = values_.find(name);
  if (it != values_.end())
    return it->second.front();
  if (option.default_value)
    return *option.default_value;
  throw UsageError(command_ + ": missing --" + name + " " + option.value_name);
}

std::vector<std::string> CommandLine::all(const std::string &name) const
{
  declared(name);
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

void CommandLine::check_choice(const std::string &name, const std::vector<std::string> &choices,
                               const std::string &value) const
{
  if (std::find(choices.begin(), choices.end(), value) == choices.end())
    throw UsageError(command_ + ": --" + name + " must be one of " + join_list(choices) + ", got " +
                     quoted_excerpt(value));
}

void CommandLine::check_range(const std::string &name, double value) const
{
  const Option &option = declared(name);
  if (option.range && !option.range->contains(value))
    throw UsageError(command_ + ": --" + name + " must be in " + option.range->text() + " (" + option.help +
                     "), got " + quoted_excerpt(text(name)));
}

double CommandLine::number(const std::string &name) const
{
  const DecimalNumber value = parse_decimal(text(name));
  if (!value.value)
    throw UsageError(command_ + ": --" + name + " " + declared(name).value_name + " (" + declared(name).help + "): " +
                     value.problem);
  check_range(name, *value.value);
  return *value.value;
}

double CommandLine::positive_number(const std::string &name) const
{
  const double value = number(name);
  if (!(value > 0))
    throw UsageError(command_ + ": --" + name + " must be > 0 (" + declared(name).help + "), got " +
                     quoted_excerpt(text(name)));
  return value;
}

std::optional<double> CommandLine::number_unless(const std::string &name, const std::string &word) const
{
  if (text(name) == word)
    return std::nullopt;
  const DecimalNumber value = parse_decimal(text(name));
  if (!value.value)
    throw UsageError(command_ + ": --" + name + " " + declared(name).value_name + " (" + declared(name).help +
                     "): expected '" + word + "' or a decimal number, got " + quoted_excerpt(text(name)));
  check_range(name, *value.value);
  return value.value;
}

long CommandLine::integer(const std::string &name) const
{
  const WholeNumber value = parse_whole_number(text(name));
  if (!value.value)
    throw UsageError(command_ + ": --" + name + " " + declared(name).value_name + " (" + declared(name).help + "): " +
                     value.problem);
  check_range(name, static_cast<double>(*value.value));
  return *value.value;
}

std::string CommandLine::choice(const std::string &name, const std::vector<std::string> &choices) const
{
  const std::string raw = text(name);
  check_choice(name, choices, raw);
  return raw;
}

}  // namespace vservo::cli

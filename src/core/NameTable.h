// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The names of an enum's values, as the command line takes them and the CSVs write them: one
// table of {value, name} pairs gives a value's name, a name's value and the list of names.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <vservo/core/TextList.h>

namespace vservo {

template <typename Enum>
struct NamedValue {
  Enum value;
  const char *name;
};

/// An aggregate: `constexpr NameTable<Kind, 2> kKindNames{{{Kind::a, "a"}, {Kind::b, "b"}}};`.
/// The order of the entries is the order names() lists them in.
template <typename Enum, std::size_t N>
struct NameTable {
  NamedValue<Enum> entries[N];

  /// Throws std::logic_error for a value the table leaves out (a table that lacks an enumerator).
  std::string name_of(Enum value) const
  {
    for (const NamedValue<Enum> &entry : entries)
      if (entry.value == value)
        return entry.name;
    throw std::logic_error("a value without a name in its name table");
  }

  /// The value named `text`; else std::invalid_argument "unknown WHAT 'TEXT'; VALID: a, b, c"
  /// (`what` names the kind of value, "robot"; `valid` introduces the list).
  Enum parse(const std::string &text, const std::string &what, const std::string &valid = "valid") const
  {
    for (const NamedValue<Enum> &entry : entries)
      if (text == entry.name)
        return entry.value;
    throw std::invalid_argument("unknown " + what + " '" + text + "'; " + valid + ": " + join_list(names()));
  }

  std::vector<std::string> names() const
  {
    std::vector<std::string> out;
    for (const NamedValue<Enum> &entry : entries)
      out.emplace_back(entry.name);
    return out;
  }
};

}  // namespace vservo

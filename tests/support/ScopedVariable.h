// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// An environment variable set for a test's own process while an object lives.

#include <cstdlib>
#include <optional>
#include <string>

namespace vservo::test {

/// Sets an environment variable for the lifetime of the object, then restores it.
class ScopedVariable {
public:
  ScopedVariable(const char *name, const char *value) : name_(name)
  {
    if (const char *old = std::getenv(name))
      old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedVariable()
  {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedVariable(const ScopedVariable &) = delete;
  ScopedVariable &operator=(const ScopedVariable &) = delete;

private:
  const char *name_;
  std::optional<std::string> old_;
};

}  // namespace vservo::test

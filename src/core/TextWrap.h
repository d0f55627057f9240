// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// Word wrapping for help texts: paragraphs broken at spaces to a width, with a hanging indent,
// so that `--help` reads well in an 80-column terminal and in a pipe.

#include <cstddef>
#include <string>
#include <vector>

namespace vservo {

/// The words of `text`, split at any whitespace.
std::vector<std::string> split_words(const std::string &text);

/// `words` joined by single spaces into lines of at most `width` characters: the first line
/// starts after `first_indent` characters the caller has already written (nothing is written
/// for them), every further line with `indent` spaces; a first word that does not fit after
/// `first_indent` starts the second line. A word longer than the room on a line of its own
/// still gets that line (it is never split). Ends without a newline.
std::string wrap_words(const std::vector<std::string> &words, std::size_t width, std::size_t first_indent,
                       std::size_t indent);

/// `text` reflowed to `width` as by wrap_words: a line break inside a paragraph becomes a space,
/// and a paragraph ends at an empty line or before a line that starts with a space or "- " (a
/// list or an indented block, whose leading spaces indent its continuation lines).
std::string wrap_text(const std::string &text, std::size_t width);

/// The width help is wrapped to: the terminal's columns when standard output is a terminal
/// (40 at least), else 80.
std::size_t help_width();

}  // namespace vservo

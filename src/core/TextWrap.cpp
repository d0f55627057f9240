// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/core/TextWrap.h>

#include <algorithm>
#include <sstream>

#include <sys/ioctl.h>
#include <unistd.h>

namespace vservo {

std::vector<std::string> split_words(const std::string &text)
{
  std::vector<std::string> words;
  std::istringstream stream(text);
  for (std::string word; stream >> word;)
    words.push_back(word);
  return words;
}

std::string wrap_words(const std::vector<std::string> &words, std::size_t width, std::size_t first_indent,
                       std::size_t indent)
{
  std::string out;
  std::size_t column = first_indent;
  bool line_empty = true;
  for (const std::string &word : words) {
    if (word.empty())
      continue;
    const bool first_word_fits_below = out.empty() && column > indent && column + word.size() > width;
    if ((!line_empty && column + 1 + word.size() > width) || first_word_fits_below) {
      out += '\n' + std::string(indent, ' ');
      column = indent;
      line_empty = true;
    }
    if (!line_empty) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
    line_empty = false;
  }
  return out;
}

namespace {

std::vector<std::string> lines_of(const std::string &text)
{
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find('\n', begin);
    lines.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos)
      return lines;
    begin = end + 1;
  }
}

bool starts_block(const std::string &line)
{
  return line.empty() || line[0] == ' ' || line.rfind("- ", 0) == 0;
}

}  // namespace

std::string wrap_text(const std::string &text, std::size_t width)
{
  const std::vector<std::string> lines = lines_of(text);
  std::string out;
  for (std::size_t i = 0; i < lines.size();) {
    const std::size_t indent = std::min(lines[i].find_first_not_of(' '), lines[i].size());
    std::vector<std::string> words;
    std::size_t j = i;
    do {
      const std::vector<std::string> line_words = split_words(lines[j]);
      words.insert(words.end(), line_words.begin(), line_words.end());
      ++j;
    } while (j < lines.size() && !lines[j - 1].empty() && !starts_block(lines[j]));
    const std::size_t hanging = lines[i].rfind("- ", indent) == indent ? indent + 2 : indent;
    out += std::string(indent, ' ') + wrap_words(words, width, indent, hanging);
    if (j < lines.size())
      out += '\n';
    i = j;
  }
  return out;
}

std::size_t help_width()
{
  winsize size{};
  if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
    return size.ws_col < 40 ? 40 : size.ws_col;
  return 80;
}

}  // namespace vservo

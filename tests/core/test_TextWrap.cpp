// SPDX-License-Identifier: GPL-2.0-or-later
// Word wrapping of help texts (src/core/TextWrap): every line within the width, every word
// kept in order, indents as declared; checked against the words themselves.

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vservo/core/TextWrap.h>

namespace vservo {
namespace {

std::vector<std::string> lines_of(const std::string &text)
{
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    lines.push_back(line);
  return lines;
}

std::vector<std::string> words_of(const std::string &text)
{
  std::vector<std::string> words;
  std::istringstream stream(text);
  for (std::string word; stream >> word;)
    words.push_back(word);
  return words;
}

TEST(TextWrap, LinesFitTheWidthAndKeepEveryWordInOrder)
{
  std::vector<std::string> words;
  for (int i = 0; i < 200; ++i)
    words.push_back(std::string(1 + (i * 7) % 13, static_cast<char>('a' + i % 26)));
  for (const std::size_t width : {20u, 41u, 80u, 133u}) {
    const std::string text = std::string(10, '#') + wrap_words(words, width, 10, 6);
    const std::vector<std::string> lines = lines_of(text);
    ASSERT_GT(lines.size(), 1u);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      EXPECT_LE(lines[i].size(), width) << "width " << width << ", line " << i;
      if (i > 0) {
        EXPECT_EQ(lines[i].find_first_not_of(' '), 6u) << lines[i];
      }
    }
    std::vector<std::string> got = words_of(text.substr(10));
    EXPECT_EQ(got, words) << "width " << width;
  }
}

TEST(TextWrap, AWordLongerThanTheLineIsNeverSplit)
{
  const std::string word(50, 'x');
  EXPECT_EQ(wrap_words({"a", word, "b"}, 20, 0, 2), "a\n  " + word + "\n  b");
  // A first word that does not fit after the caller's text moves to the next line.
  EXPECT_EQ(wrap_words({std::string(15, 'y')}, 20, 10, 4), "\n    " + std::string(15, 'y'));
}

TEST(TextWrap, ParagraphsReflowAndListsKeepTheirLines)
{
  const std::string text = "one two\nthree four five\n\n- item one is long enough to wrap here\n  indented block";
  EXPECT_EQ(wrap_text(text, 16), "one two three\nfour five\n\n- item one is\n  long enough to\n  wrap here\n"
                                 "  indented block");
  EXPECT_EQ(wrap_text("ends with a newline\n", 80), "ends with a newline\n");
}

}  // namespace
}  // namespace vservo

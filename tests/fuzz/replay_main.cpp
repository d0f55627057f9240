// SPDX-License-Identifier: GPL-2.0-or-later
// A deterministic stand-in for libFuzzer, so `make test` runs every fuzz target with any
// compiler: each corpus file once, then a bounded number of mutations of them.
//
// usage: replay_<target> --runs N [--seed S] [--max-len BYTES] CORPUS_FILE_OR_DIR...

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "FuzzTarget.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes read_file(const std::filesystem::path &path)
{
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The few mutations that find most parser bugs: flip, overwrite with a special byte,
// insert, erase, truncate, duplicate a chunk.
Bytes mutate(Bytes input, std::mt19937 &rng, std::size_t max_len)
{
  static const std::uint8_t special[] = {0, 0xff, '\n', '\r', ',', ' ', '-', '.', 'e', 'n', 'a', 'i', '9', '0'};
  const int edits = 1 + static_cast<int>(rng() % 8);
  for (int e = 0; e < edits; ++e) {
    const std::size_t n = input.size();
    const std::size_t at = n ? rng() % n : 0;
    switch (rng() % 6) {
    case 0:
      if (n) input[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      break;
    case 1:
      if (n) input[at] = special[rng() % sizeof special];
      break;
    case 2:
      input.insert(input.begin() + static_cast<long>(at), special[rng() % sizeof special]);
      break;
    case 3:
      if (n) input.erase(input.begin() + static_cast<long>(at), input.begin() + static_cast<long>(std::min(n, at + 1 + rng() % 16)));
      break;
    case 4:
      input.resize(at);
      break;
    default:
      if (n) {
        const std::size_t length = std::min<std::size_t>(n - at, 1 + rng() % 64);
        const Bytes chunk(input.begin() + static_cast<long>(at), input.begin() + static_cast<long>(at + length));
        input.insert(input.begin() + static_cast<long>(rng() % (n + 1)), chunk.begin(), chunk.end());
      }
    }
  }
  if (input.size() > max_len)
    input.resize(max_len);
  return input;
}

}  // namespace

int main(int argc, char **argv)
{
  long runs = 1000;
  unsigned seed = 1;
  std::size_t max_len = 1 << 16;
  std::vector<Bytes> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::stol(argv[++i]);
    } else if (arg == "--seed" && i + 1 < argc) {
      seed = static_cast<unsigned>(std::stoul(argv[++i]));
    } else if (arg == "--max-len" && i + 1 < argc) {
      max_len = std::stoul(argv[++i]);
    } else if (std::filesystem::is_directory(arg)) {
      for (const auto &entry : std::filesystem::directory_iterator(arg))
        corpus.push_back(read_file(entry.path()));
    } else if (std::filesystem::is_regular_file(arg)) {
      corpus.push_back(read_file(arg));
    } else {
      std::cerr << argv[0] << ": not an option, file or directory: " << arg << '\n';
      return 2;
    }
  }
  if (corpus.empty())
    corpus.push_back({});
  for (const Bytes &input : corpus)
    LLVMFuzzerTestOneInput(input.data(), input.size());
  std::mt19937 rng(seed);
  for (long run = 0; run < runs; ++run) {
    const Bytes input = mutate(corpus[static_cast<std::size_t>(run) % corpus.size()], rng, max_len);
    LLVMFuzzerTestOneInput(input.data(), input.size());
  }
  std::cout << std::filesystem::path(argv[0]).filename().string() << ": " << corpus.size() << " corpus inputs and "
            << runs << " mutations, no failure\n";
  return 0;
}

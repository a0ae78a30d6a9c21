// A seeded mutation fuzzer for GoogleTest, the reusable part of every fuzz target of the
// project: it loads a committed corpus, tries each entry as it is, then mutations of
// them (bit flips, inserted, deleted and overwritten bytes, splices of two entries,
// "interesting" values such as varint extremes, NaN, 1e-300), and checks a property of
// each input. It is deterministic (the same seed gives the same inputs on every
// machine: the generator is std::mt19937_64, no std:: distribution) and bounded by a
// number of inputs and by wall time, so that it stays cheap under the sanitizers.
//
//   const auto corpus = augur::testing::LoadCorpus(AUGUR_FUZZ_CORPUS "/telemetry");
//   const auto outcome = augur::testing::SeededFuzz({.name = "telemetry", .seed = 7}).Run(
//       corpus, [&](const augur::testing::FuzzInput& input) -> std::optional<std::string> {
//         ... return "what went wrong" for an input that breaks the property, nullopt otherwise;
//       });
//   EXPECT_FALSE(outcome.failure) << *outcome.failure;
//
// Reproduction: before each input is tried it is written to the folder of
// $AUGUR_FUZZ_FAILURES (default: the system's temporary folder) as
// augur-fuzz-NAME-current.EXT, so an input that crashes or hangs the test is left
// there; an input that breaks the property is kept as augur-fuzz-NAME-failure.EXT. With
// $AUGUR_FUZZ_INPUT=FILE the fuzzer tries that one file only. Mutated inputs keep the
// name (and so the extension, which may say the format) of the entry they come from.
//
// Thread safety: one test thread.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace augur::testing {

struct FuzzInput {
  std::string name;  // the corpus file's, e.g. "b747.binpb"
  std::string bytes;
};

// Every regular file of `folder`, by name (an order of their own, not the file system's).
inline std::vector<FuzzInput> LoadCorpus(const std::string& folder) {
  std::vector<FuzzInput> corpus;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    corpus.push_back({entry.path().filename().string(), std::string(std::istreambuf_iterator<char>(in), {})});
  }
  std::sort(corpus.begin(), corpus.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return corpus;
}

// The one file $AUGUR_FUZZ_INPUT names, if any: what Run tries instead of the corpus.
inline const char* OneFuzzInput() {
  const char* one = std::getenv("AUGUR_FUZZ_INPUT");
  return one && *one ? one : nullptr;
}

struct FuzzLimits {
  std::string name;  // the target's, for the files it leaves
  std::uint64_t seed = 1;
  int max_inputs = 2000;             // the corpus entries included
  double max_seconds = 3;            // wall time; the inputs stop when it is spent
  double max_seconds_per_input = 1;  // an input that takes longer breaks the property
};

struct FuzzOutcome {
  int inputs = 0;                      // tried
  std::optional<std::string> failure;  // the first input that broke the property: why, and where it is kept
};

// Byte mutations of corpus entries.
class ByteMutator {
 public:
  explicit ByteMutator(std::uint64_t seed) : random_(seed) {}

  // One to four mutations of `bytes`; `corpus` gives the other half of a splice.
  std::string Mutate(std::string bytes, const std::vector<FuzzInput>& corpus) {
    for (std::uint64_t n = 1 + Below(4); n > 0; --n) MutateOnce(bytes, corpus);
    return bytes;
  }

 private:
  std::uint64_t Below(std::uint64_t n) { return n == 0 ? 0 : random_() % n; }
  std::size_t Position(const std::string& bytes) { return static_cast<std::size_t>(Below(bytes.size() + 1)); }

  void MutateOnce(std::string& bytes, const std::vector<FuzzInput>& corpus) {
    // Values that often find the edges: zero, sign and top bits, varint extremes,
    // numbers a text parser takes that a validator must not, broken UTF-8.
    static const std::vector<std::string_view> kInteresting = {std::string_view("\x00", 1),
                                                               "\x01",
                                                               "\x7f",
                                                               "\x80",
                                                               "\xff",
                                                               "\xff\xff\xff\xff\xff\xff\xff\xff\xff\x01",
                                                               "\x80\x80\x80\x80\x10",
                                                               "-1",
                                                               "0",
                                                               "1e-300",
                                                               "1e308",
                                                               "nan",
                                                               "inf",
                                                               "-0",
                                                               "4294967295",
                                                               "18446744073709551615",
                                                               "\"\"",
                                                               "{",
                                                               "}",
                                                               "\\",
                                                               "\xc3\x28"};
    switch (Below(bytes.empty() ? 2 : 6)) {
      case 0: {  // insert random bytes
        std::string inserted(static_cast<std::size_t>(1 + Below(8)), '\0');
        for (char& c : inserted) c = static_cast<char>(Below(256));
        bytes.insert(Position(bytes), inserted);
        break;
      }
      case 1: {  // insert or overwrite with an interesting value
        const auto value = kInteresting[Below(kInteresting.size())];
        const std::size_t at = Position(bytes);
        if (Below(2) == 0 || at == bytes.size())
          bytes.insert(at, value);
        else
          bytes.replace(at, std::min(value.size(), bytes.size() - at), value);
        break;
      }
      case 2: {  // flip a bit (drawn before the byte, the order of the stream of draws)
        const auto bit = 1u << Below(8);
        char& byte = bytes[Below(bytes.size())];
        byte = static_cast<char>(byte ^ bit);
        break;
      }
      case 3:  // a random byte
        bytes[Below(bytes.size())] = static_cast<char>(Below(256));
        break;
      case 4: {  // delete a range, mostly short
        const std::size_t at = static_cast<std::size_t>(Below(bytes.size()));
        bytes.erase(at, static_cast<std::size_t>(1 + Below(Below(4) == 0 ? bytes.size() - at : 16)));
        break;
      }
      default: {  // splice: this entry's head, another entry's tail
        const std::string& other = corpus[Below(corpus.size())].bytes;
        const std::size_t from = static_cast<std::size_t>(Below(other.size() + 1));
        bytes = bytes.substr(0, Position(bytes)) + other.substr(from);
        break;
      }
    }
  }

  std::mt19937_64 random_;
};

class SeededFuzz {
 public:
  using Property = std::function<std::optional<std::string>(const FuzzInput&)>;

  explicit SeededFuzz(FuzzLimits limits) : limits_(std::move(limits)) {}

  FuzzOutcome Run(std::vector<FuzzInput> corpus, const Property& property) {
    FuzzOutcome outcome;
    bool mutate = true;
    if (const char* one = OneFuzzInput()) {
      std::ifstream in(one, std::ios::binary);
      corpus = {{std::filesystem::path(one).filename().string(), std::string(std::istreambuf_iterator<char>(in), {})}};
      mutate = false;
    }
    if (corpus.empty()) {
      outcome.failure = "the corpus is empty";
      return outcome;
    }
    ByteMutator mutator(limits_.seed);
    const auto start = std::chrono::steady_clock::now();
    const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    const int inputs = mutate ? std::max(limits_.max_inputs, static_cast<int>(corpus.size())) : 1;
    for (int i = 0; i < inputs && (i < static_cast<int>(corpus.size()) || seconds_since(start) < limits_.max_seconds);
         ++i) {
      const FuzzInput& origin = corpus[static_cast<std::size_t>(i) % corpus.size()];
      // Every entry as it is first, then mutations of the entries in turn.
      const FuzzInput input{origin.name,
                            i < static_cast<int>(corpus.size()) ? origin.bytes : mutator.Mutate(origin.bytes, corpus)};
      Keep(input, "current");
      const auto began = std::chrono::steady_clock::now();
      std::optional<std::string> broken = property(input);
      if (!broken && seconds_since(began) > limits_.max_seconds_per_input)
        broken = "took " + std::to_string(seconds_since(began)) + " s";
      ++outcome.inputs;
      if (broken) {
        const std::string kept = Keep(input, "failure");
        outcome.failure = "input " + std::to_string(i) + " (from " + origin.name + "): " + *broken + "; kept as " +
                          kept + " (AUGUR_FUZZ_INPUT=" + kept + " tries it alone)";
        break;
      }
    }
    for (const auto& entry : corpus) std::filesystem::remove(KeptPath(entry, "current"));  // only a crash leaves it
    return outcome;
  }

 private:
  std::string KeptPath(const FuzzInput& input, const std::string& what) const {
    const char* folder = std::getenv("AUGUR_FUZZ_FAILURES");
    const std::filesystem::path dir = folder && *folder ? folder : std::filesystem::temp_directory_path();
    return (dir / ("augur-fuzz-" + limits_.name + "-" + what + std::filesystem::path(input.name).extension().string()))
        .string();
  }
  std::string Keep(const FuzzInput& input, const std::string& what) const {
    std::string path = KeptPath(input, what);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << input.bytes;
    return path;
  }

  FuzzLimits limits_;
};

}  // namespace augur::testing

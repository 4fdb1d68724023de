// Runs the structure-aware glTF target without libFuzzer, in every build: each
// seed as is, then chains of one to four structure mutations of it
// (gltf_json_mutator.h), 120 chains a seed, all from fixed seeds, so every run
// replays the same inputs. Usage: <binary> SEED_DIR_OR_FILE...
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "tests/fuzz/gltf_json_mutator.h"
#include "tests/fuzz/seed_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

constexpr std::uint32_t kChainsPerSeed = 120;

// The runs made from one seed; `mutated` counts those the mutator could change.
int replay(const std::vector<std::uint8_t>& seed, int& mutated) {
  int runs = 1;
  LLVMFuzzerTestOneInput(seed.data(), seed.size());
  for (std::uint32_t chain = 0; chain < kChainsPerSeed; ++chain) {
    std::vector<std::uint8_t> input = seed;
    const std::uint32_t length = 1 + chain % 4;
    for (std::uint32_t step = 0; step < length; ++step) {
      std::optional<std::vector<std::uint8_t>> next = facet::fuzz::mutate_gltf(input, chain * 7919u + step);
      if (!next) break;
      input = std::move(*next);
      LLVMFuzzerTestOneInput(input.data(), input.size());
      ++runs;
      ++mutated;
    }
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 0, runs = 0, mutated = 0;
  for (int i = 1; i < argc; ++i)
    for (const std::filesystem::path& file : facet::fuzz::files_of(argv[i])) {
      runs += replay(facet::fuzz::read_file(file), mutated);
      ++seeds;
    }
  std::printf("replayed %d seeds in %d runs, %d of them structure mutations\n", seeds, runs, mutated);
  // No seed, or a mutator that changed none of them, would test nothing.
  return seeds > 0 && mutated > 0 ? 0 : 1;
}

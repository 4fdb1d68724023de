// Runs a fuzz target without libFuzzer, so every build (GCC, cross under qemu,
// ASan) exercises it: each seed file as is, cut at many lengths, and with seeded
// byte flips. Usage: <binary> SEED_DIR_OR_FILE...
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "runtime/core/random.h"
#include "tests/fuzz/seed_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// The seed, every prefix at a stride, and 200 copies with 1 to 8 random bytes changed.
int replay(const std::vector<std::uint8_t>& seed, facet::Random& rng) {
  int runs = 0;
  LLVMFuzzerTestOneInput(seed.data(), seed.size());
  ++runs;
  const std::size_t stride = seed.size() / 64 + 1;
  for (std::size_t n = 0; n < seed.size(); n += stride, ++runs) LLVMFuzzerTestOneInput(seed.data(), n);
  for (int i = 0; i < 200; ++i, ++runs) {
    std::vector<std::uint8_t> mutated = seed;
    const std::uint32_t flips = 1 + rng.next_below(8);
    for (std::uint32_t f = 0; f < flips && !mutated.empty(); ++f)
      mutated[rng.next_below(std::uint32_t(mutated.size()))] = std::uint8_t(rng.next_u32());
    LLVMFuzzerTestOneInput(mutated.data(), mutated.size());
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  facet::Random rng(1234);
  int seeds = 0, runs = 0;
  for (int i = 1; i < argc; ++i)
    for (const std::filesystem::path& file : facet::fuzz::files_of(argv[i])) {
      runs += replay(facet::fuzz::read_file(file), rng);
      ++seeds;
    }
  std::printf("replayed %d seeds in %d runs\n", seeds, runs);
  return seeds > 0 ? 0 : 1;
}

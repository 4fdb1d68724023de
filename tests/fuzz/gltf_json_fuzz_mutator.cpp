// libFuzzer's hook for the structure-aware glTF target (gltf_json_fuzz): most
// mutations go through the JSON (gltf_json_mutator.h); one in eight, and every
// input whose JSON does not parse or grows past max_size, through libFuzzer's own
// byte mutations, so the target still explores what a parse would refuse.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "tests/fuzz/gltf_json_mutator.h"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  if (seed % 8 != 0) {
    const std::optional<std::vector<std::uint8_t>> mutated =
        facet::fuzz::mutate_gltf(std::vector<std::uint8_t>(data, data + size), seed);
    if (mutated && mutated->size() <= max_size) {
      std::memcpy(data, mutated->data(), mutated->size());
      return mutated->size();
    }
  }
  return LLVMFuzzerMutate(data, size, max_size);
}

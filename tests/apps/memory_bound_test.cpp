// A device-sized footprint: DamagedHelmet, five 2048^2 maps of which
// only the base colour is sampled, rendered by facet-render with the tools'
// defaults (apps/common/texture_budget.h) peaks at 48 MiB of resident memory or
// less, and facet-info's peak load estimate for the same defaults is within 20 %
// of that peak. The peak is the child's, as the kernel counts it
// (getrusage(RUSAGE_CHILDREN).ru_maxrss, what /usr/bin/time -v prints).
// Skipped without the glTF corpus and under AddressSanitizer, whose shadow
// memory and quarantine make every process larger.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

extern char** environ;

namespace {

const std::string helmet =
    facet::test::gltf_corpus_dir() + "/sample-assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
const std::string facet_render = facet::test::build_dir() + "/apps/facet-render/facet-render";
const std::string facet_info = facet::test::build_dir() + "/apps/facet-info/facet-info";
constexpr long bound_kib = 48 * 1024;

// Runs `args` (the program first) to its end; its exit status, or -1.
int run(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

long children_peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_maxrss;
}

// facet-info's "peak load estimate: N bytes", or 0.
unsigned long long peak_load_estimate(const std::string& path) {
  const std::string command = facet_info + " '" + path + "' 2>/dev/null";
  FILE* out = popen(command.c_str(), "r");
  if (!out) return 0;
  unsigned long long bytes = 0;
  char line[4096];
  while (std::fgets(line, sizeof line, out))
    if (std::sscanf(line, "peak load estimate: %llu bytes", &bytes) == 1) break;
  while (std::fgets(line, sizeof line, out)) {
  }
  pclose(out);
  return bytes;
}

TEST(MemoryBound, DamagedHelmetRendersIn48MiBAndFacetInfoEstimatesThePeak) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer build: resident memory is the sanitizer's";
#endif
  if (!std::filesystem::exists(helmet)) GTEST_SKIP() << helmet << " not found (the glTF corpus)";
  const std::string out = (std::filesystem::temp_directory_path() / "facet_memory_bound_helmet.png").string();
  // Before any other child: RUSAGE_CHILDREN is the largest of all waited for.
  ASSERT_EQ(run({facet_render, helmet, "--out", out}), 0);
  const long peak_kib = children_peak_rss_kib();
  std::filesystem::remove(out);
  EXPECT_LE(peak_kib, bound_kib) << "facet-render's peak RSS, KiB";
  const unsigned long long estimate = peak_load_estimate(helmet);
  ASSERT_GT(estimate, 0u) << "facet-info printed no peak load estimate";
  const double measured = double(peak_kib) * 1024.0;
  EXPECT_GE(double(estimate), 0.8 * measured) << "estimate " << estimate << " bytes, measured " << measured;
  EXPECT_LE(double(estimate), 1.2 * measured) << "estimate " << estimate << " bytes, measured " << measured;
}

}  // namespace

// facet-image-diff: compares two PNG pictures of one scene (image_diff.h) and
// prints one key=value line:
//
//   facet-image-diff A.png B.png [--threshold 24] [--max-off-percent P]
//   facet-image-diff a=A.png b=B.png pixels=384000 threshold=24 off=1234 off_pct=0.321
//     mean_abs=0.41,0.39,0.52 max_diff=61
//
// Exit status: 0, or 6 when --max-off-percent P is given and P % or more of the
// pixels are off (the bar is "under P %"); otherwise apps/common/exit_status.h's (2 command line, 3 a file that
// cannot be read or images of different sizes).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

#include "apps/common/exit_status.h"
#include "backends/display/png/png_io.h"
#include "bench/mesa_reference/image_diff.h"

namespace facet::mesa_reference {
namespace {

constexpr int over_the_bar = 6;

int fail(apps::ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-image-diff: %s\n", message.c_str());
  return apps::exit_code(status);
}

int run(int argc, char** argv) {
  CLI::App app{"Compares two PNG pictures: share of pixels off by more than a threshold, mean and max difference.",
               "facet-image-diff"};
  std::string a_path, b_path;
  int threshold = 24;
  std::optional<double> max_off_percent;
  app.add_option("a", a_path, "first PNG")->required();
  app.add_option("b", b_path, "second PNG")->required();
  app.add_option("--threshold", threshold, "levels (of 255) a channel may differ by")
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  app.add_option("--max-off-percent", max_off_percent, "exit 6 unless fewer than this percent of the pixels are off");
  app.footer("Exit status: 0 success, 2 bad command line, 3 unreadable file or sizes differ, 6 over the bar.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int cli_status = app.exit(e);
    return cli_status == 0 ? 0 : apps::exit_code(apps::ExitStatus::bad_command_line);
  }
  const Result<Image> a = read_png(a_path);
  if (!a) return fail(apps::ExitStatus::unrenderable_input, a.error().message);
  const Result<Image> b = read_png(b_path);
  if (!b) return fail(apps::ExitStatus::unrenderable_input, b.error().message);
  const Result<ImageDiff> diff = diff_images(*a, *b, threshold);
  if (!diff) return fail(apps::ExitStatus::unrenderable_input, a_path + ", " + b_path + ": " + diff.error().message);
  std::printf(
      "facet-image-diff a=%s b=%s pixels=%llu threshold=%d off=%llu off_pct=%.3f mean_abs=%.3f,%.3f,%.3f "
      "max_diff=%d\n",
      a_path.c_str(), b_path.c_str(), static_cast<unsigned long long>(diff->pixels), threshold,
      static_cast<unsigned long long>(diff->pixels_off), diff->off_percent(), diff->mean_abs[0], diff->mean_abs[1],
      diff->mean_abs[2], diff->max_diff);
  if (max_off_percent && diff->off_percent() >= *max_off_percent) return over_the_bar;
  return 0;
}

}  // namespace
}  // namespace facet::mesa_reference

int main(int argc, char** argv) { return facet::mesa_reference::run(argc, argv); }

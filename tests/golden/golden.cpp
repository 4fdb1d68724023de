#include "tests/golden/golden.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "backends/display/png/png_io.h"
#include "runtime/backend/image.h"
#include "runtime/core/check.h"
#include "tests/support/test_paths.h"

namespace facet {
namespace {

namespace fs = std::filesystem;

std::atomic<int> g_comparisons{0};

// Prints the count when the process ends, for the cross-CPU comparison of runs.
// Silent with no comparisons, so `--gtest_list_tests` output stays clean.
struct ComparisonCountReport {
  ~ComparisonCountReport() {
    if (const int n = g_comparisons.load(); n > 0) std::printf("facet-golden: %d comparisons\n", n);
  }
} g_comparison_count_report;

bool update_requested() {
  const char* value = std::getenv("FACET_UPDATE_GOLDENS");
  return value && std::strcmp(value, "1") == 0;
}

bool valid_name(const std::string& name) {
  const fs::path path(name);
  if (name.empty() || path.is_absolute()) return false;
  for (const fs::path& part : path)
    if (part == "..") return false;
  return true;
}

struct GoldenFiles {
  fs::path reference, actual, diff;
};

GoldenFiles files_for(const std::string& reference_dir, const std::string& name) {
  const fs::path base = fs::path(reference_dir) / name;
  return {base.string() + ".png", base.string() + ".actual.png", base.string() + ".diff.png"};
}

// Writes a PNG, creating the directories on its way; returns "" or why not.
std::string write_with_directories(const fs::path& path, const ColorSurface& surface) {
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  const Status written = write_png(path.string(), surface);
  return written ? "" : written.message();
}

std::string hex_bytes(const std::uint8_t* p, int count) {
  std::string text;
  char byte[4];
  for (int i = 0; i < count; ++i) {
    std::snprintf(byte, sizeof byte, i ? " %02x" : "%02x", p[i]);
    text += byte;
  }
  return text;
}

std::string describe_pixel(PixelFormat format, const std::uint8_t* p) {
  const Rgba8 c = decode_pixel(format, p);
  std::ostringstream text;
  text << "bytes " << hex_bytes(p, bytes_per_pixel(format)) << " = RGBA(" << int(c.r) << ", " << int(c.g) << ", "
       << int(c.b) << ", " << int(c.a) << ")";
  return text.str();
}

int channel_difference(Rgba8 a, Rgba8 b) {
  const int dr = std::abs(a.r - b.r), dg = std::abs(a.g - b.g), db = std::abs(a.b - b.b), da = std::abs(a.a - b.a);
  return std::max(std::max(dr, dg), std::max(db, da));
}

struct Comparison {
  std::int64_t differing = 0;  // pixels beyond the tolerance
  int largest_difference = 0;
  std::int32_t first_x = -1, first_y = -1;
  Image diff;
};

// expected is the reference already encoded in the surface's format.
Comparison compare(const ColorSurface& actual, const Image& expected, int tolerance) {
  constexpr Rgba8 equal = {0, 0, 0, 0xFF}, beyond = {0xFF, 0, 0xFF, 0xFF}, within = {0, 0, 0x80, 0xFF};
  Comparison result;
  result.diff = Image::create(actual.width, actual.height, PixelFormat::abgr8888).value();
  const int bpp = bytes_per_pixel(actual.format);
  for (std::int32_t y = 0; y < actual.height; ++y) {
    const std::uint8_t* a = surface_row(actual, y);
    const std::uint8_t* e = expected.row(y);
    for (std::int32_t x = 0; x < actual.width; ++x, a += bpp, e += bpp) {
      if (std::memcmp(a, e, std::size_t(bpp)) == 0) {
        result.diff.set_pixel(x, y, equal);
        continue;
      }
      const int difference = channel_difference(decode_pixel(actual.format, a), decode_pixel(actual.format, e));
      result.largest_difference = std::max(result.largest_difference, difference);
      if (difference <= tolerance) {
        result.diff.set_pixel(x, y, within);
        continue;
      }
      result.diff.set_pixel(x, y, beyond);
      if (result.differing++ == 0) result.first_x = x, result.first_y = y;
    }
  }
  return result;
}

std::string size_text(std::int32_t width, std::int32_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

::testing::AssertionResult update_reference(const GoldenFiles& files, const ColorSurface& actual) {
  const std::string failure = write_with_directories(files.reference, actual);
  if (!failure.empty()) return ::testing::AssertionFailure() << "FACET_UPDATE_GOLDENS: " << failure;
  std::printf("facet-golden: wrote reference %s\n", files.reference.string().c_str());
  return ::testing::AssertionSuccess() << "wrote reference " << files.reference.string();
}

// Leaves the actual image beside the reference and says where, or why it could not.
std::string keep_actual(const GoldenFiles& files, const ColorSurface& actual) {
  const std::string failure = write_with_directories(files.actual, actual);
  return failure.empty() ? "wrote " + files.actual.string() : "could not keep the actual image: " + failure;
}

}  // namespace

std::string golden_reference_dir() { return facet::test::source_dir() + "/tests/golden/reference"; }

int golden_comparisons_run() { return g_comparisons.load(); }

::testing::AssertionResult matches_golden(const ColorSurface& actual, const std::string& name, int tolerance) {
  return matches_golden(golden_reference_dir(), actual, name, tolerance);
}

::testing::AssertionResult matches_golden(const std::string& reference_dir, const ColorSurface& actual,
                                          const std::string& name, int tolerance) {
  FACET_CHECK(actual.pixels != nullptr && bytes_per_pixel(actual.format) != 0 && actual.width > 0 &&
                  actual.height > 0 && actual.width <= max_image_size && actual.height <= max_image_size,
              "matches_golden: the surface needs pixels, a known format and a size up to max_image_size");
  ++g_comparisons;
  if (!valid_name(name))
    return ::testing::AssertionFailure() << "golden name '" << name << "' is not a relative path without '..'";
  const GoldenFiles files = files_for(reference_dir, name);
  if (update_requested()) return update_reference(files, actual);

  const std::string what =
      "golden '" + name + "' (" + pixel_format_name(actual.format) + " " + size_text(actual.width, actual.height) + ")";
  Result<Image> reference = read_png(files.reference.string());
  if (reference.code() == ErrorCode::file_not_found)
    return ::testing::AssertionFailure()
           << what << ": no reference image " << files.reference.string()
           << ". Run the test with FACET_UPDATE_GOLDENS=1 to write it from this output, look at it, and commit it; "
           << keep_actual(files, actual);
  if (!reference) return ::testing::AssertionFailure() << what << ": " << reference.error().message;
  if (reference->width != actual.width || reference->height != actual.height)
    return ::testing::AssertionFailure() << what << ": the reference " << files.reference.string() << " is "
                                         << size_text(reference->width, reference->height) << "; "
                                         << keep_actual(files, actual);

  const Result<Image> converted = convert(reference->surface(), actual.format);
  if (!converted) return ::testing::AssertionFailure() << what << ": " << converted.error().message;
  const Image& expected = *converted;
  Comparison comparison = compare(actual, expected, tolerance);
  if (comparison.differing == 0) {
    std::error_code ignored;  // a passing check removes what an earlier failure left
    fs::remove(files.actual, ignored);
    fs::remove(files.diff, ignored);
    return ::testing::AssertionSuccess();
  }
  const int bpp = bytes_per_pixel(actual.format);
  const std::int32_t x = comparison.first_x, y = comparison.first_y;
  const std::string diff_failure = write_with_directories(files.diff, comparison.diff.surface());
  return ::testing::AssertionFailure() << what << ": " << comparison.differing << " of "
                                       << std::int64_t(actual.width) * actual.height << " pixels differ by more than "
                                       << tolerance << " (largest channel difference " << comparison.largest_difference
                                       << "); first at (" << x << ", " << y << "): actual "
                                       << describe_pixel(actual.format, surface_row(actual, y) + x * bpp)
                                       << ", reference " << describe_pixel(actual.format, expected.row(y) + x * bpp)
                                       << "; " << keep_actual(files, actual)
                                       << (diff_failure.empty() ? " and " + files.diff.string()
                                                                : "; could not write the diff: " + diff_failure);
}

}  // namespace facet

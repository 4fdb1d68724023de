// The golden-image harness against references in a scratch directory: identical
// images pass in any format, a changed pixel fails and leaves .actual/.diff files,
// tolerance, missing references, and FACET_UPDATE_GOLDENS.
#include "tests/golden/golden.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "backends/display/png/png_io.h"
#include "runtime/backend/image.h"
#include "tests/render/test_printers.h"
#include "tests/support/test_paths.h"

namespace facet {
namespace {

namespace fs = std::filesystem;

Rgba8 pattern(int x, int y) {
  return {std::uint8_t(x * 19 + y), std::uint8_t(y * 37 + 3), std::uint8_t((x * y * 7 + x) & 0xFF),
          std::uint8_t(255 - x * 11 - y * 2)};
}

Image pattern_image(PixelFormat format) {
  Image image = Image::create(13, 7, format).value();
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 13; ++x) image.set_pixel(x, y, pattern(x, y));
  return image;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Sets or clears an environment variable for one test and puts it back after.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~ScopedEnvironment() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class GoldenHarness : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("facet-golden-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The reference "pattern": the pattern as 8-bit RGBA.
  void write_reference() {
    Image reference = pattern_image(PixelFormat::abgr8888);
    ASSERT_TRUE(write_png((dir_ / "pattern.png").string(), reference.surface()).ok());
  }

  fs::path dir_;
  ScopedEnvironment no_update_{"FACET_UPDATE_GOLDENS", nullptr};
};

TEST_F(GoldenHarness, IdenticalImagesPassInEveryFormat) {
  write_reference();
  for (PixelFormat format : {PixelFormat::abgr8888, PixelFormat::argb8888, PixelFormat::xrgb8888, PixelFormat::rgb565,
                             PixelFormat::bgr565, PixelFormat::rgb565_be}) {
    // The reference is re-encoded into the surface's format, so one PNG serves them all.
    Image actual = pattern_image(format);
    EXPECT_TRUE(matches_golden(dir_.string(), actual.surface(), "pattern")) << pixel_format_name(format);
  }
  EXPECT_FALSE(fs::exists(dir_ / "pattern.actual.png"));
  EXPECT_FALSE(fs::exists(dir_ / "pattern.diff.png"));
}

TEST_F(GoldenHarness, OneChangedPixelFailsAndLeavesActualAndDiff) {
  write_reference();
  Image actual = pattern_image(PixelFormat::xrgb8888);
  actual.set_pixel(4, 2, {0x12, 0x34, 0x56, 0xFF});
  const ::testing::AssertionResult result = matches_golden(dir_.string(), actual.surface(), "pattern");
  ASSERT_FALSE(result);
  const std::string message = result.message();
  EXPECT_TRUE(contains(message, "golden 'pattern' (XRGB8888 13x7): 1 of 91 pixels differ by more than 0")) << message;
  EXPECT_TRUE(contains(message, "first at (4, 2): actual bytes 56 34 12 ff = RGBA(18, 52, 86, 255)")) << message;
  const Rgba8 expected = pattern(4, 2);  // XRGB8888: bytes B, G, R, FF
  char expected_bytes[16];
  std::snprintf(expected_bytes, sizeof expected_bytes, "%02x %02x %02x ff", expected.b, expected.g, expected.r);
  EXPECT_TRUE(contains(message, std::string("reference bytes ") + expected_bytes)) << message;
  EXPECT_TRUE(contains(message, (dir_ / "pattern.actual.png").string())) << message;

  const Result<Image> kept = read_png((dir_ / "pattern.actual.png").string());
  ASSERT_TRUE(kept.ok()) << kept.error().message;
  EXPECT_EQ(kept->pixel(4, 2), (Rgba8{0x12, 0x34, 0x56, 0xFF}));
  EXPECT_EQ(kept->pixel(5, 2), actual.pixel(5, 2));

  const Result<Image> diff = read_png((dir_ / "pattern.diff.png").string());
  ASSERT_TRUE(diff.ok()) << diff.error().message;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 13; ++x) {
      const Rgba8 expected_diff = x == 4 && y == 2 ? Rgba8{0xFF, 0, 0xFF, 0xFF} : Rgba8{0, 0, 0, 0xFF};
      ASSERT_EQ(diff->pixel(x, y), expected_diff) << x << "," << y;
    }
}

TEST_F(GoldenHarness, APassingCheckRemovesFilesOfAnEarlierFailure) {
  write_reference();
  Image actual = pattern_image(PixelFormat::rgb565);
  actual.set_pixel(0, 0, {0xFF, 0xFF, 0xFF, 0xFF});
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), "pattern"));
  ASSERT_TRUE(fs::exists(dir_ / "pattern.diff.png"));
  actual = pattern_image(PixelFormat::rgb565);
  EXPECT_TRUE(matches_golden(dir_.string(), actual.surface(), "pattern"));
  EXPECT_FALSE(fs::exists(dir_ / "pattern.actual.png"));
  EXPECT_FALSE(fs::exists(dir_ / "pattern.diff.png"));
}

TEST_F(GoldenHarness, ToleranceIsPerDecodedChannel) {
  write_reference();
  Image actual = pattern_image(PixelFormat::abgr8888);
  Rgba8 c = pattern(7, 3);
  c.g = std::uint8_t(c.g + 3);
  actual.set_pixel(7, 3, c);
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), "pattern"));
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), "pattern", 2));
  EXPECT_TRUE(matches_golden(dir_.string(), actual.surface(), "pattern", 3));
}

TEST_F(GoldenHarness, AMissingReferenceFailsAndSaysHowToCreateIt) {
  Image actual = pattern_image(PixelFormat::abgr8888);
  const ::testing::AssertionResult result = matches_golden(dir_.string(), actual.surface(), "absent");
  ASSERT_FALSE(result);
  EXPECT_TRUE(contains(result.message(), "no reference image " + (dir_ / "absent.png").string())) << result.message();
  EXPECT_TRUE(contains(result.message(), "FACET_UPDATE_GOLDENS=1")) << result.message();
  EXPECT_TRUE(fs::exists(dir_ / "absent.actual.png"));
  EXPECT_FALSE(fs::exists(dir_ / "absent.png"));
}

TEST_F(GoldenHarness, ASizeMismatchFails) {
  write_reference();
  Image actual = Image::create(12, 7, PixelFormat::abgr8888).value();
  const ::testing::AssertionResult result = matches_golden(dir_.string(), actual.surface(), "pattern");
  ASSERT_FALSE(result);
  EXPECT_TRUE(contains(result.message(), "(ABGR8888 12x7)")) << result.message();
  EXPECT_TRUE(contains(result.message(), "is 13x7")) << result.message();
}

TEST_F(GoldenHarness, NamesMustStayInsideTheReferenceDirectory) {
  Image actual = pattern_image(PixelFormat::abgr8888);
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), "../escape"));
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), "/tmp/escape"));
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), ""));
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "escape.actual.png"));
}

TEST_F(GoldenHarness, UpdateWritesTheReferenceAndPasses) {
  Image actual = pattern_image(PixelFormat::rgb565_be);
  {
    ScopedEnvironment update("FACET_UPDATE_GOLDENS", "1");
    const ::testing::AssertionResult result = matches_golden(dir_.string(), actual.surface(), "nested/new");
    EXPECT_TRUE(result);
    EXPECT_TRUE(contains(result.message(), "wrote reference")) << result.message();
  }
  ASSERT_TRUE(fs::exists(dir_ / "nested" / "new.png"));
  EXPECT_TRUE(matches_golden(dir_.string(), actual.surface(), "nested/new"));
  actual.set_pixel(12, 6, {0, 0, 0, 0xFF});
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), "nested/new"));
}

TEST_F(GoldenHarness, CountsEveryComparison) {
  write_reference();
  Image actual = pattern_image(PixelFormat::abgr8888);
  const int before = golden_comparisons_run();
  EXPECT_TRUE(matches_golden(dir_.string(), actual.surface(), "pattern"));
  EXPECT_FALSE(matches_golden(dir_.string(), actual.surface(), "absent"));
  EXPECT_EQ(golden_comparisons_run(), before + 2);
}

TEST(GoldenReferenceDir, IsInTheSourceTree) {
  EXPECT_EQ(golden_reference_dir(), facet::test::source_dir() + "/tests/golden/reference");
}

}  // namespace
}  // namespace facet

// Option parsing shared by the facet-* tools, the backends they make, and the
// exit status table.
#include "apps/common/tool_options.h"

#include <gtest/gtest.h>

#include "apps/common/exit_status.h"
#include "apps/common/tool_backend.h"

namespace facet::apps {
namespace {

TEST(ParseSize, AcceptsWidthByHeight) {
  const std::optional<Size> size = parse_size("320x240");
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->width, 320);
  EXPECT_EQ(size->height, 240);
  EXPECT_EQ(parse_size("1X8192")->height, 8192);
  EXPECT_EQ(parse_size("8192x1")->width, 8192);
}

TEST(ParseSize, RefusesMalformedAndOutOfRange) {
  for (const char* text : {"", "x", "320", "320x", "x240", "0x240", "320x0", "8193x1", "-1x5", "32 x24", "32x24x",
                           "axb", "320x240 ", "99999999999x1"})
    EXPECT_FALSE(parse_size(text).has_value()) << "'" << text << "'";
}

TEST(RenderFormats, NamesParseBackCaseInsensitively) {
  ASSERT_FALSE(render_formats().empty());
  EXPECT_EQ(render_formats()[0], PixelFormat::xrgb8888);  // the tools' default comes first
  for (PixelFormat format : render_formats()) {
    const std::string name = pixel_format_name(format);
    EXPECT_EQ(parse_render_format(name), format) << name;
    std::string lower = name;
    for (char& c : lower) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    EXPECT_EQ(parse_render_format(lower), format) << lower;
    EXPECT_NE(render_format_names().find(name), std::string::npos) << name;
  }
  EXPECT_FALSE(parse_render_format("RGB888").has_value());
  EXPECT_FALSE(parse_render_format("").has_value());
}

TEST(ParseVisibility, ModesAndBandHeightsReadBack) {
  const std::optional<VisibilityOption> full = parse_visibility("full");
  ASSERT_TRUE(full.has_value());
  EXPECT_EQ(full->mode, soft::Visibility::full);
  const std::optional<VisibilityOption> band = parse_visibility("band:24");
  ASSERT_TRUE(band.has_value());
  EXPECT_EQ(band->mode, soft::Visibility::band);
  EXPECT_EQ(band->band_lines, 24u);
  EXPECT_EQ(parse_visibility("scanline")->band_lines, 1u);
  EXPECT_EQ(parse_visibility("scanline:8")->mode, soft::Visibility::scanline);
  EXPECT_EQ(parse_visibility("scanline:8")->band_lines, 8u);
  for (const char* name : {"full", "band:1", "band:8192", "scanline", "scanline:3"})
    EXPECT_EQ(visibility_name(*parse_visibility(name)), name);
  for (const char* text : {"", "Full", "band", "band:", "band:0", "band:8193", "band:-1", "band:16 ", "scan",
                           "scanline:", "scanline:0", "tile:4"})
    EXPECT_FALSE(parse_visibility(text).has_value()) << "'" << text << "'";
}

TEST(ParseOutputOptions, AntiAliasingDepthAndRotation) {
  EXPECT_EQ(parse_anti_aliasing("none"), AntiAliasing::none);
  EXPECT_EQ(parse_anti_aliasing("2x2"), AntiAliasing::grid2x2);
  EXPECT_EQ(parse_anti_aliasing("4x4"), AntiAliasing::grid4x4);
  for (const AntiAliasing aa : {AntiAliasing::none, AntiAliasing::grid2x2, AntiAliasing::grid4x4})
    EXPECT_EQ(parse_anti_aliasing(anti_aliasing_name(aa)), aa);
  EXPECT_FALSE(parse_anti_aliasing("3x3").has_value());
  EXPECT_FALSE(parse_anti_aliasing("").has_value());
  EXPECT_EQ(parse_depth_format("d32"), DepthFormat::d32);
  EXPECT_EQ(parse_depth_format("d16"), DepthFormat::d16);
  EXPECT_FALSE(parse_depth_format("d24").has_value());
  EXPECT_EQ(parse_rotation("0"), Rotation::none);
  EXPECT_EQ(parse_rotation("90"), Rotation::cw90);
  EXPECT_EQ(parse_rotation("270"), Rotation::cw270);
  for (const char* text : {"", "45", "-90", "360", "90 ", "ninety"})
    EXPECT_FALSE(parse_rotation(text).has_value()) << "'" << text << "'";
}

TEST(CreateBackend, SoftExistsOthersAreUnknown) {
  Result<std::unique_ptr<Backend>> soft = create_backend("soft");
  ASSERT_TRUE(soft.ok());
  EXPECT_STREQ((*soft)->name(), "soft");
  EXPECT_TRUE(backend_built("soft"));
  EXPECT_FALSE(backend_built("vulkan"));
  EXPECT_EQ(create_backend("vulkan").code(), ErrorCode::invalid_argument);
  EXPECT_NE(create_backend("vulkan").error().message.find("vulkan"), std::string::npos);
  const std::span<const char* const> names = backend_names();
  ASSERT_EQ(names.size(), 2u);
  EXPECT_STREQ(names[0], "soft");
  EXPECT_STREQ(names[1], "gles2");
}

// Made only where the build lacks it: where it has it, creating it starts EGL,
// which the tool tests (tests/apps/CMakeLists.txt) do with the environment set.
TEST(CreateBackend, Gles2OutsideItsBuildIsUnavailableAndSaysWhy) {
  if (backend_built("gles2")) GTEST_SKIP() << "this build has gles2";
  const Result<std::unique_ptr<Backend>> gles2 = create_backend("gles2");
  EXPECT_EQ(gles2.code(), ErrorCode::backend_unavailable);
  EXPECT_NE(gles2.error().message.find("libegl-dev libgles-dev"), std::string::npos) << gles2.error().message;
}

TEST(BackendMemory, SoftIsItsSoftMemoryAndHasNoGles2Fields) {
  Result<std::unique_ptr<Backend>> backend = create_backend("soft");
  ASSERT_TRUE(backend.ok());
  const auto& soft = dynamic_cast<const soft::SoftBackend&>(**backend);
  EXPECT_EQ(backend_memory_bytes(soft), soft.memory().total());
  EXPECT_EQ(gles2_info_fields(soft), "");
}

TEST(ExitStatus, TableValues) {
  EXPECT_EQ(exit_code(ExitStatus::success), 0);
  EXPECT_EQ(exit_code(ExitStatus::bad_command_line), 2);
  EXPECT_EQ(exit_code(ExitStatus::unrenderable_input), 3);
  EXPECT_EQ(exit_code(ExitStatus::output_unwritable), 4);
  EXPECT_EQ(exit_code(ExitStatus::backend_unavailable), 5);
}

TEST(ExitStatus, ErrorCodesMapToTheTable) {
  EXPECT_EQ(exit_status_for(ErrorCode::ok), ExitStatus::success);
  EXPECT_EQ(exit_status_for(ErrorCode::file_unwritable), ExitStatus::output_unwritable);
  EXPECT_EQ(exit_status_for(ErrorCode::backend_unavailable), ExitStatus::backend_unavailable);
  EXPECT_EQ(exit_status_for(ErrorCode::device_unavailable), ExitStatus::backend_unavailable);
  EXPECT_EQ(exit_status_for(ErrorCode::file_not_found), ExitStatus::unrenderable_input);
  EXPECT_EQ(exit_status_for(ErrorCode::bad_format), ExitStatus::unrenderable_input);
  EXPECT_EQ(exit_status_for(ErrorCode::budget_exceeded), ExitStatus::unrenderable_input);
}

}  // namespace
}  // namespace facet::apps

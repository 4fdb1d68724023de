// The tools' --display: a spec laid over the configuration's display section,
// the headless driver's own keys, the part facet::config takes, and opening
// what it names.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "apps/common/display_option.h"
#include "backends/display/headless/headless_display.h"
#include "runtime/config/config_sources.h"

namespace facet::apps {
namespace {

TEST(DisplayOption, HeadlessWithItsOwnKeysAndTheConfigurationsKeys) {
  const Result<DisplayOption> option =
      parse_display_option("headless:png=out/f_%04d.png:refresh=59.94:size=320x240:rotation=90:buffers=3");
  ASSERT_TRUE(option.ok()) << option.error().message;
  EXPECT_EQ(option->display.driver, config::DisplayDriver::headless);
  EXPECT_EQ(option->display.rotation, Rotation::cw90);
  EXPECT_EQ(option->display.buffers, 3);
  EXPECT_EQ(option->headless.png_pattern, "out/f_%04d.png");
  EXPECT_EQ(option->headless.refresh_mhz, 59940u);
  EXPECT_EQ(option->headless.width, 320);
  EXPECT_EQ(option->headless.height, 240);
}

TEST(DisplayOption, TheSpecIsLaidOverTheConfiguration) {
  config::DisplayConfig base;
  base.driver = config::DisplayDriver::drm;
  base.connector = "HDMI-A-1";
  base.present = config::PresentMode::mailbox;
  const Result<DisplayOption> option = parse_display_option("drm:device=/dev/dri/by-path/platform-gpu:1.0-card", base);
  ASSERT_TRUE(option.ok()) << option.error().message;
  EXPECT_EQ(option->display.device, "/dev/dri/by-path/platform-gpu:1.0-card");  // a path keeps its colons
  EXPECT_EQ(option->display.connector, "HDMI-A-1");
  EXPECT_EQ(option->display.present, config::PresentMode::mailbox);
  const display::DisplayDesc desc = display_desc_from(option->display);
  EXPECT_EQ(desc.device, option->display.device);
  EXPECT_EQ(desc.present, display::PresentMode::mailbox);
}

TEST(DisplayOption, SplitsOffTheHeadlessKeysForTheConfiguration) {
  const Result<DisplaySpecParts> parts = split_display_spec("headless:png=a_%d.png:mode=800x480@60:connector=x\\:y");
  ASSERT_TRUE(parts.ok()) << parts.error().message;
  EXPECT_EQ(parts->headless.png_pattern, "a_%d.png");
  config::ResolvedConfig resolved;
  ASSERT_TRUE(config::apply_section_spec(resolved, "display", parts->config_spec, {}).ok()) << parts->config_spec;
  EXPECT_EQ(resolved.config.display.driver, config::DisplayDriver::headless);
  EXPECT_EQ(resolved.config.display.mode.width, 800);
  EXPECT_EQ(resolved.config.display.mode.refresh_hz, 60);
  EXPECT_EQ(resolved.config.display.connector, "x:y");
}

TEST(DisplayOption, TheDrmDriversAtomicKeyIsItsOwn) {
  EXPECT_EQ(parse_display_option("drm").value().drm.atomic, DrmAtomic::automatic);
  EXPECT_EQ(parse_display_option("drm:atomic=auto").value().drm.atomic, DrmAtomic::automatic);
  EXPECT_EQ(parse_display_option("drm:atomic=on").value().drm.atomic, DrmAtomic::on);
  const Result<DisplaySpecParts> parts = split_display_spec("drm:atomic=off:mode=current");
  ASSERT_TRUE(parts.ok()) << parts.error().message;
  EXPECT_EQ(parts->drm.atomic, DrmAtomic::off);
  EXPECT_EQ(parts->config_spec.find("atomic"), std::string::npos) << parts->config_spec;
  const Result<DisplayOption> bad = parse_display_option("drm:atomic=yes");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.code(), ErrorCode::invalid_argument);
  EXPECT_NE(bad.error().message.find("atomic=yes: expected auto, on or off"), std::string::npos) << bad.error().message;
}

TEST(DisplayOption, RefusesBadValuesNamingTheKey) {
  for (const char* spec :
       {"headless:refresh=0", "headless:refresh=2000", "headless:refresh=60.1234", "headless:size=320",
        "headless:size=320x240@60", "headless:png=", "headless:bogus=1", "headless:buffers=5", "hedless"}) {
    const Result<DisplayOption> option = parse_display_option(spec);
    ASSERT_FALSE(option.ok()) << spec;
    // facet::config answers out_of_range for a number beyond a key's range.
    EXPECT_TRUE(option.code() == ErrorCode::invalid_argument || option.code() == ErrorCode::out_of_range) << spec;
    EXPECT_NE(option.error().message.find("--display"), std::string::npos) << option.error().message;
  }
  EXPECT_NE(parse_display_option("headless:refresh=0").error().message.find("refresh=0"), std::string::npos);
}

TEST(DisplayOption, AnUnknownKeyIsNamedWithTheNearestKeyHeadlessOnesToo) {
  const Result<DisplaySpecParts> misspelt = split_display_spec("headless:pgn=out/f_%d.png");
  ASSERT_FALSE(misspelt.ok());
  EXPECT_EQ(misspelt.code(), ErrorCode::invalid_argument);
  EXPECT_NE(misspelt.error().message.find("unknown key \"pgn\" (did you mean \"png\"?)"), std::string::npos)
      << misspelt.error().message;
  const Result<DisplaySpecParts> section_key = split_display_spec("drm:conector=HDMI-A-1");
  ASSERT_FALSE(section_key.ok());
  EXPECT_NE(section_key.error().message.find("did you mean \"connector\""), std::string::npos)
      << section_key.error().message;
}

TEST(DisplayOption, OpensTheHeadlessDisplayAtTheToolsSize) {
  loop::FakeClock clock;
  const DisplayOption option = *parse_display_option("headless:refresh=50");
  Result<std::unique_ptr<display::Display>> display = open_display(option, clock, 200, 100);
  ASSERT_TRUE(display.ok()) << display.error().message;
  const display::DisplayInfo& info = (*display)->info();
  EXPECT_EQ(info.driver, "headless");
  EXPECT_EQ(info.width, 200);
  EXPECT_EQ(info.height, 100);
  EXPECT_EQ(info.format, PixelFormat::xrgb8888);
  EXPECT_EQ(info.refresh_mhz, 50000u);
  const std::string line = describe_display(info);
  EXPECT_NE(line.find("200x100 XRGB8888"), std::string::npos) << line;
  EXPECT_NE(line.find("2 buffers x 80000 bytes + shadow 0 bytes = 160000 bytes"), std::string::npos) << line;
}

TEST(DisplayOption, AutomaticFallsBackToHeadlessWhenNoDrmDisplayOpens) {
  loop::FakeClock clock;
  DisplayOption option = *parse_display_option("auto:device=/nonexistent/facet-card");
  std::vector<std::string> lines;
  const DisplayLog log{
      [](void* user, std::string_view line) { static_cast<std::vector<std::string>*>(user)->emplace_back(line); },
      &lines};
  Result<std::unique_ptr<display::Display>> display = open_display(option, clock, 64, 32, log);
  ASSERT_TRUE(display.ok()) << display.error().message;
  EXPECT_EQ((*display)->info().driver, "headless");
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("drawing headless"), std::string::npos) << lines.back();
}

TEST(DisplayOption, TheWindowsScaleKey) {
  const Result<DisplayOption> option = parse_display_option("window:scale=3:size=320x240:rotation=90");
  ASSERT_TRUE(option.ok()) << option.error().message;
  EXPECT_EQ(option->display.driver, config::DisplayDriver::window);
  EXPECT_EQ(option->window.scale, 3);
  EXPECT_EQ(option->headless.width, 320);
  EXPECT_EQ(option->display.rotation, Rotation::cw90);
  EXPECT_EQ(parse_display_option("window").value().window.scale, 1);
  EXPECT_FALSE(parse_display_option("window").value().window.software);
  EXPECT_TRUE(parse_display_option("window:renderer=software").value().window.software);
  EXPECT_FALSE(parse_display_option("window:renderer=opengl").ok());
  EXPECT_TRUE(parse_display_option("window:hold=on").value().window.hold);
  EXPECT_FALSE(parse_display_option("window:hold=off").value().window.hold);
  EXPECT_FALSE(parse_display_option("window:hold=yes").ok());
  for (const char* spec : {"window:scale=0", "window:scale=9", "window:scale=2x", "window:scale="}) {
    const Result<DisplayOption> bad = parse_display_option(spec);
    ASSERT_FALSE(bad.ok()) << spec;
    EXPECT_NE(bad.error().message.find("scale="), std::string::npos) << bad.error().message;
  }
  const Result<DisplaySpecParts> misspelt = split_display_spec("window:scael=2");
  ASSERT_FALSE(misspelt.ok());
  EXPECT_NE(misspelt.error().message.find("scale"), std::string::npos) << misspelt.error().message;
}

TEST(DisplayOption, TheWindowWithoutAnXDisplayNamesDisplay) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  ::unsetenv("SDL_VIDEODRIVER");
  loop::FakeClock clock;
  const Result<std::unique_ptr<display::Display>> window =
      open_display(*parse_display_option("window:scale=2"), clock, 64, 32);
  ASSERT_FALSE(window.ok());
  if (FACET_HAVE_WINDOW) {
    EXPECT_EQ(window.code(), ErrorCode::device_unavailable);
    EXPECT_NE(window.error().message.find("DISPLAY"), std::string::npos) << window.error().message;
    EXPECT_NE(window.error().message.find("--display headless"), std::string::npos) << window.error().message;
  } else {
    EXPECT_EQ(window.code(), ErrorCode::unsupported);
  }
}

TEST(DisplayOption, ADriverThisBuildLacksIsUnsupported) {
  loop::FakeClock clock;
  if (!FACET_HAVE_WINDOW) {
    EXPECT_EQ(open_display(*parse_display_option("window"), clock, 64, 32).code(), ErrorCode::unsupported);
  }
  const Result<std::unique_ptr<display::Display>> drm =
      open_display(*parse_display_option("drm:device=/nonexistent/facet-card"), clock, 64, 32,
                   {[](void*, std::string_view) {}, nullptr});
  ASSERT_FALSE(drm.ok());
  if (!FACET_HAVE_DRM) {
    EXPECT_EQ(drm.code(), ErrorCode::unsupported);
  }
}

TEST(DisplayOption, APathAfterTheHeadIsTheDevice) {
  EXPECT_EQ(parse_display_option("fbdev:/dev/fb1").value().display.device, "/dev/fb1");
  EXPECT_EQ(parse_display_option("drm:/dev/dri/card1:mode=current").value().display.device, "/dev/dri/card1");
  EXPECT_FALSE(parse_display_option("fbdev:rotation=90:/dev/fb1")) << "only right after the head";
}

TEST(DisplayOption, FbdevOpensTheNodeNamedAndSaysWhyNot) {
  loop::FakeClock clock;
  const Result<std::unique_ptr<display::Display>> fb =
      open_display(*parse_display_option("fbdev:/nonexistent/fb7"), clock, 64, 32);
  ASSERT_FALSE(fb.ok());
  if (FACET_HAVE_FBDEV) {
    EXPECT_EQ(fb.code(), ErrorCode::device_unavailable);
    EXPECT_NE(fb.error().message.find("/nonexistent/fb7"), std::string::npos) << fb.error().message;
  } else {
    EXPECT_EQ(fb.code(), ErrorCode::unsupported);
  }
}

}  // namespace
}  // namespace facet::apps

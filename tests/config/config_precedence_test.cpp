// One precedence for the three sources: flags over environment over file over
// defaults, key by key, each value keeping the origin of the source that won.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "runtime/config/config_sources.h"

namespace facet::config {
namespace {

class ConfigPrecedence : public ::testing::Test {
 protected:
  void SetUp() override {
    // A file of each test's own: ctest runs the tests of this fixture as
    // processes side by side, and one's TearDown must not remove another's file.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    file_ = (std::filesystem::temp_directory_path() / ("facet_config_precedence_" + test + ".json")).string();
    std::ofstream(file_) << R"({"display": {"driver": "fbdev", "connector": "DSI-1", "rotation": 90, "buffers": 3},
                               "renderer": {"threads": 2}})";
  }
  void TearDown() override { std::filesystem::remove(file_); }
  std::string file_;
};

TEST_F(ConfigPrecedence, FlagsOverEnvironmentOverFileOverDefault) {
  const Environment environment = {
      {"FACET_CONFIG", file_}, {"FACET_DISPLAY", "drm:connector=HDMI-A-1"}, {"FACET_DISPLAY_ROTATION", "180"}};
  CommandLineConfig command_line;
  command_line.section_specs = {{"display", "rotation=270"}};
  command_line.assignments = {"renderer.threads=4", "display.connector=HDMI-A-2"};
  Result<ResolvedConfig> resolved = resolve_config(environment, command_line);
  ASSERT_TRUE(resolved.ok()) << resolved.error().message;
  const DeviceConfig& c = resolved->config;
  EXPECT_EQ(c.display.driver, DisplayDriver::drm);   // environment over file
  EXPECT_EQ(c.display.connector, "HDMI-A-2");        // --set over environment over file
  EXPECT_EQ(c.display.rotation, Rotation::cw270);    // --display over FACET_DISPLAY_ROTATION over file
  EXPECT_EQ(c.display.buffers, 3);                   // the file alone
  EXPECT_EQ(c.renderer.threads, 4);                  // --set over file
  EXPECT_EQ(c.display.present, PresentMode::vsync);  // the default
  EXPECT_EQ(resolved->origin_of("display.driver"), (ValueOrigin{OriginKind::environment, "FACET_DISPLAY", "driver"}));
  EXPECT_EQ(resolved->origin_of("display.connector"), (ValueOrigin{OriginKind::command_line, "--set", {}}));
  EXPECT_EQ(resolved->origin_of("display.rotation"), (ValueOrigin{OriginKind::command_line, "--display", "rotation"}));
  EXPECT_EQ(resolved->origin_of("display.buffers"), (ValueOrigin{OriginKind::file, file_, "/display/buffers"}));
  EXPECT_EQ(resolved->origin_of("display.present").kind, OriginKind::default_value);
}

TEST_F(ConfigPrecedence, ConfigFlagWinsOverTheVariable) {
  CommandLineConfig command_line;
  command_line.config_file = file_;
  Result<ResolvedConfig> resolved = resolve_config({{"FACET_CONFIG", "/nonexistent.json"}}, command_line);
  ASSERT_TRUE(resolved.ok()) << resolved.error().message;
  EXPECT_EQ(resolved->config.display.connector, "DSI-1");
}

TEST_F(ConfigPrecedence, ErrorsNameTheirSource) {
  EXPECT_EQ(resolve_config({{"FACET_CONFIG", "/nonexistent.json"}}, {}).error().message,
            "/nonexistent.json: cannot open: No such file or directory");
  CommandLineConfig set;
  set.assignments = {"display.rotaton=90"};
  EXPECT_EQ(resolve_config({}, set).error().message,
            "--set: unknown key \"display.rotaton\" (did you mean \"display.rotation\"?)");
  CommandLineConfig bare;
  bare.assignments = {"display.rotation"};
  EXPECT_EQ(resolve_config({}, bare).error().message, "--set: expected section.key=value, got \"display.rotation\"");
  CommandLineConfig spec;
  spec.section_specs = {{"display", "drm:buffers=1"}};
  EXPECT_EQ(resolve_config({}, spec).error().message, "--display: display.buffers: 1 is outside 2..3");
  CommandLineConfig section;
  section.section_specs = {{"dispaly", "drm"}};
  EXPECT_EQ(resolve_config({}, section).error().message,
            "--dispaly: unknown section \"dispaly\" (did you mean \"display\"?)");
}

}  // namespace
}  // namespace facet::config

// The sysfs backlight on a fake tree of plain files: the first device or one
// by name or path, dimming to a share, bl_power, the brightness found put
// back on close, and the messages for what is missing, malformed or not
// writable.
#include "backends/display/backlight/backlight.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace facet::backlight {
namespace {

namespace fs = std::filesystem;

class BacklightTree : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) /
            ("fake-sys-backlight-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    add("panel0", 1000, 800);
    add("acpi_video0", 15, 7);
  }
  void TearDown() override { fs::remove_all(root_); }

  void add(const std::string& name, int max, int level, bool power = true) {
    const fs::path folder = root_ / "class/backlight" / name;
    fs::create_directories(folder);
    write(folder / "max_brightness", std::to_string(max));
    write(folder / "brightness", std::to_string(level));
    write(folder / "actual_brightness", std::to_string(level));
    if (power) write(folder / "bl_power", "0");
  }
  static void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text << "\n"; }
  std::string read(const std::string& name, const std::string& attribute) const {
    std::ifstream file(root_ / "class/backlight" / name / attribute);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }
  BacklightDesc desc(const std::string& name = "") const {
    BacklightDesc d;
    d.name = name;
    d.sys_root = root_.string();
    return d;
  }

  fs::path root_;
};

TEST_F(BacklightTree, TheFirstByNameWhenNoneIsNamed) {
  auto light = Backlight::open(desc());
  ASSERT_TRUE(light) << light.error().message;
  EXPECT_EQ((*light)->name(), "acpi_video0");
  EXPECT_EQ((*light)->max_brightness(), 15u);
  EXPECT_EQ((*light)->found_brightness(), 7u);
  EXPECT_EQ(backlight_names(root_.string()), (std::vector<std::string>{"acpi_video0", "panel0"}));
}

TEST_F(BacklightTree, DimsToAShareAndPutsTheBrightnessFoundBackOnClose) {
  {
    auto light = Backlight::open(desc("panel0"));
    ASSERT_TRUE(light) << light.error().message;
    ASSERT_TRUE((*light)->dim_to_percent(30));
    EXPECT_EQ(read("panel0", "brightness"), "300\n");
    ASSERT_TRUE((*light)->dim_to_percent(0));
    EXPECT_EQ(read("panel0", "brightness"), "0\n");
    ASSERT_TRUE((*light)->set_brightness(1000));
    EXPECT_EQ(read("panel0", "brightness"), "1000\n");
  }
  EXPECT_EQ(read("panel0", "brightness"), "800\n");
}

TEST_F(BacklightTree, ASmallShareOfFewLevelsIsNeverOff) {
  auto light = Backlight::open(desc("acpi_video0"));
  ASSERT_TRUE(light);
  ASSERT_TRUE((*light)->dim_to_percent(1));
  EXPECT_EQ(read("acpi_video0", "brightness"), "1\n");
  ASSERT_TRUE((*light)->dim_to_percent(50));
  EXPECT_EQ(read("acpi_video0", "brightness"), "8\n");  // 7.5 rounded
}

TEST_F(BacklightTree, ADeviceByItsFolder) {
  auto light = Backlight::open(desc((root_ / "class/backlight/panel0").string()));
  ASSERT_TRUE(light) << light.error().message;
  EXPECT_EQ((*light)->name(), "panel0");
  EXPECT_EQ((*light)->brightness().value(), 800u);
}

TEST_F(BacklightTree, ReadsActualBrightnessWhereThereIsOne) {
  write(root_ / "class/backlight/panel0/actual_brightness", "640");
  auto light = Backlight::open(desc("panel0"));
  ASSERT_TRUE(light);
  EXPECT_EQ((*light)->brightness().value(), 640u);
  fs::remove(root_ / "class/backlight/panel0/actual_brightness");
  EXPECT_EQ((*light)->brightness().value(), 800u);
}

TEST_F(BacklightTree, PowerOffAndOnThroughBlPowerAndBackOnClose) {
  {
    auto light = Backlight::open(desc("panel0"));
    ASSERT_TRUE(light);
    ASSERT_TRUE((*light)->set_power(false));
    EXPECT_EQ(read("panel0", "bl_power"), "4\n");
    ASSERT_TRUE((*light)->set_power(true));
    EXPECT_EQ(read("panel0", "bl_power"), "0\n");
    ASSERT_TRUE((*light)->set_power(false));
  }
  EXPECT_EQ(read("panel0", "bl_power"), "0\n");
}

TEST_F(BacklightTree, WithoutBlPowerPowerIsUnsupported) {
  add("plain", 100, 50, false);
  auto light = Backlight::open(desc("plain"));
  ASSERT_TRUE(light);
  EXPECT_EQ((*light)->set_power(false).code(), ErrorCode::unsupported);
}

TEST_F(BacklightTree, LeavesTheBrightnessAloneWhenNothingChangedOrRestoreIsOff) {
  {
    BacklightDesc d = desc("panel0");
    d.restore_on_close = false;
    auto light = Backlight::open(d);
    ASSERT_TRUE(light);
    ASSERT_TRUE((*light)->dim_to_percent(10));
  }
  EXPECT_EQ(read("panel0", "brightness"), "100\n");
}

TEST_F(BacklightTree, RefusesLevelsOutOfRange) {
  auto light = Backlight::open(desc("panel0"));
  ASSERT_TRUE(light);
  Status above = (*light)->set_brightness(1001);
  EXPECT_EQ(above.code(), ErrorCode::invalid_argument);
  EXPECT_NE(above.message().find("max_brightness 1000"), std::string::npos);
  EXPECT_EQ((*light)->dim_to_percent(101).code(), ErrorCode::invalid_argument);
  EXPECT_EQ((*light)->dim_to_percent(-1).code(), ErrorCode::invalid_argument);
  EXPECT_EQ(read("panel0", "brightness"), "800\n");
}

TEST_F(BacklightTree, ANameThatIsNotThereListsWhatIs) {
  auto light = Backlight::open(desc("rpi_backlight"));
  ASSERT_FALSE(light);
  EXPECT_EQ(light.code(), ErrorCode::device_unavailable);
  EXPECT_NE(light.error().message.find("there: acpi_video0, panel0"), std::string::npos) << light.error().message;
  fs::remove_all(root_ / "class/backlight");
  light = Backlight::open(desc());
  ASSERT_FALSE(light);
  EXPECT_NE(light.error().message.find("lists no backlight"), std::string::npos);
}

TEST_F(BacklightTree, AMalformedAttributeIsNamed) {
  write(root_ / "class/backlight/panel0/max_brightness", "bright");
  auto light = Backlight::open(desc("panel0"));
  ASSERT_FALSE(light);
  EXPECT_EQ(light.code(), ErrorCode::bad_format);
  EXPECT_NE(light.error().message.find("panel0/max_brightness"), std::string::npos);
  write(root_ / "class/backlight/panel0/max_brightness", "0");
  EXPECT_EQ(Backlight::open(desc("panel0")).code(), ErrorCode::bad_format);
  write(root_ / "class/backlight/panel0/max_brightness", "99999999999");
  EXPECT_EQ(Backlight::open(desc("panel0")).code(), ErrorCode::bad_format);
}

TEST_F(BacklightTree, AnAttributeThatCannotBeWrittenIsNamed) {
  auto light = Backlight::open(desc("panel0"));
  ASSERT_TRUE(light);
  fs::remove(root_ / "class/backlight/panel0/brightness");
  fs::create_directory(root_ / "class/backlight/panel0/brightness");  // a folder: open for writing fails, as root too
  Status set = (*light)->set_brightness(10);
  EXPECT_EQ(set.code(), ErrorCode::file_unwritable);
  EXPECT_NE(set.message().find("panel0/brightness"), std::string::npos) << set.message();
}

TEST(BacklightMessages, PermissionDeniedSaysRunAsRootOrAddAUdevRule) {
  const std::string message = write_failure("/sys/class/backlight/panel0/brightness", EACCES);
  EXPECT_NE(message.find("/sys/class/backlight/panel0/brightness"), std::string::npos);
  EXPECT_NE(message.find("run as root"), std::string::npos);
  EXPECT_NE(message.find("udev rule"), std::string::npos);
  EXPECT_EQ(write_failure("/x", EIO).find("udev"), std::string::npos);
}

}  // namespace
}  // namespace facet::backlight

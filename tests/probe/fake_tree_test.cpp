// The probe on a fake machine (fake_tree.h): device nodes that are plain files,
// so every ioctl fails, and the sysfs attributes, by-path links and udev
// database a machine has. What the report says must then come from sysfs,
// with each device saying why its ioctls could not be used.
#include <linux/input.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "backends/probe/probe_report.h"
#include "backends/probe/report_json.h"
#include "backends/probe/report_text.h"
#include "backends/probe/starter_config.h"
#include "backends/probe/sysfs_bitmap.h"
#include "tests/probe/edid_bytes.h"
#include "tests/probe/fake_tree.h"

namespace facet::probe {
namespace {

// A device ioctl on a plain file: the kernel answers ENOTTY; qemu-user, which
// runs the ARM builds' tests, answers ENOSYS for an ioctl it does not translate.
::testing::Matcher<const std::string&> refused_ioctl(const std::string& ioctl) {
  return ::testing::AnyOf(ioctl + ": " + std::strerror(ENOTTY), ioctl + ": " + std::strerror(ENOSYS));
}

using testing::FakeTree;
using testing::sysfs_bitmap_text;

// A board with an HDMI monitor, a disconnected DSI panel, a framebuffer, a
// touch screen with udev's calibration, a key device, a camera and a GPIO chip.
class FakeMachine : public ::testing::Test {
 protected:
  void SetUp() override {
    add_display();
    add_input();
    tree_.file("dev/fb0", "");
    tree_.file("sys/class/graphics/fb0/name", "simple\n");
    tree_.file("sys/class/graphics/fb0/virtual_size", "800,480\n");
    tree_.file("sys/class/graphics/fb0/bits_per_pixel", "16\n");
    tree_.file("sys/class/graphics/fb0/stride", "1600\n");
    tree_.file("dev/video0", "");
    tree_.file("sys/class/video4linux/video0/name", "USB Camera\n");
    tree_.file("dev/gpiochip0", "");
  }

  void add_display() {
    tree_.file("dev/dri/card0", "");
    tree_.file("dev/dri/renderD128", "");
    tree_.link("dev/dri/by-path/platform-gpu-card", "../card0");
    tree_.link("sys/class/drm/card0/device/driver", "../../../bus/platform/drivers/vc4");
    tree_.file("sys/class/drm/card0-HDMI-A-1/status", "connected\n");
    tree_.file("sys/class/drm/card0-HDMI-A-1/modes", "1920x1080\n1280x720\n720x480i\n");
    const auto edid = testing::edid_block("FACET HDMI", 52, 29);
    tree_.file("sys/class/drm/card0-HDMI-A-1/edid", std::string(edid.begin(), edid.end()));
    tree_.file("sys/class/drm/card0-DSI-1/status", "disconnected\n");
    tree_.file("sys/class/drm/card0-DSI-1/modes", "");
  }

  void input_device(int number, const std::string& name, const std::vector<unsigned int>& properties,
                    const std::vector<unsigned int>& keys, const std::vector<unsigned int>& abs,
                    const std::vector<unsigned int>& rel) {
    const std::string event = "event" + std::to_string(number);
    const std::string folder = "sys/class/input/" + event;
    const unsigned int bits = kernel_long_bits();
    tree_.file("dev/input/" + event, "");
    tree_.file(folder + "/dev", "13:" + std::to_string(64 + number) + "\n");
    tree_.file(folder + "/device/name", name + "\n");
    tree_.file(folder + "/device/properties", sysfs_bitmap_text(properties, bits) + "\n");
    tree_.file(folder + "/device/capabilities/key", sysfs_bitmap_text(keys, bits) + "\n");
    tree_.file(folder + "/device/capabilities/abs", sysfs_bitmap_text(abs, bits) + "\n");
    tree_.file(folder + "/device/capabilities/rel", sysfs_bitmap_text(rel, bits) + "\n");
  }

  void add_input() {
    input_device(0, "Goodix Capacitive TouchScreen", {INPUT_PROP_DIRECT}, {BTN_TOUCH},
                 {ABS_X, ABS_Y, ABS_MT_SLOT, ABS_MT_POSITION_X, ABS_MT_POSITION_Y, ABS_MT_TRACKING_ID}, {});
    tree_.link("dev/input/by-path/platform-3f205000.i2c-event", "../event0");
    tree_.file("run/udev/data/c13:64", "I:123\nE:ID_INPUT_TOUCHSCREEN=1\nE:LIBINPUT_CALIBRATION_MATRIX=0 -1 1 1 0 0\n");
    input_device(3, "gpio-keys", {}, {KEY_ENTER, KEY_POWER}, {}, {});
    input_device(10, "rotary@0", {}, {}, {}, {REL_DIAL});
    input_device(2, "Touchpad", {INPUT_PROP_POINTER}, {BTN_LEFT, BTN_TOUCH}, {ABS_X, ABS_Y}, {});
  }

  FakeTree tree_;
};

TEST_F(FakeMachine, DrmConnectorsComeFromSysfs) {
  const auto report = probe_machine(tree_.roots());
  ASSERT_TRUE(report) << report.error().message;
  ASSERT_EQ(report->drm_cards.size(), 1u) << "renderD128 is a render node, not a card";
  const DrmCard& card = report->drm_cards[0];
  EXPECT_EQ(card.path, tree_.path("dev/dri/card0"));
  EXPECT_EQ(card.by_path, tree_.path("dev/dri/by-path/platform-gpu-card"));
  EXPECT_EQ(card.driver, "vc4");
  EXPECT_EQ(card.source, source_sysfs);
  EXPECT_THAT(card.error, refused_ioctl("DRM_IOCTL_MODE_GETRESOURCES"));
  ASSERT_EQ(card.connectors.size(), 2u);
  const DrmConnector& dsi = card.connectors[0];
  EXPECT_EQ(dsi.name, "DSI-1");
  EXPECT_EQ(dsi.status, "disconnected");
  EXPECT_TRUE(dsi.modes.empty());
  const DrmConnector& hdmi = card.connectors[1];
  EXPECT_EQ(hdmi.name, "HDMI-A-1");
  EXPECT_EQ(hdmi.status, "connected");
  ASSERT_EQ(hdmi.modes.size(), 3u);
  EXPECT_EQ(hdmi.modes[0].width, 1920u);
  EXPECT_EQ(hdmi.modes[0].height, 1080u);
  EXPECT_TRUE(hdmi.modes[0].preferred);
  EXPECT_FALSE(hdmi.modes[1].preferred);
  EXPECT_EQ(hdmi.modes[2].name, "720x480i");
  EXPECT_EQ(hdmi.monitor_name, "FACET HDMI");
  EXPECT_EQ(hdmi.width_mm, 520u);
  EXPECT_EQ(hdmi.height_mm, 290u);
}

TEST_F(FakeMachine, InputDevicesAreClassifiedFromTheirBitmaps) {
  const auto report = probe_machine(tree_.roots());
  ASSERT_TRUE(report);
  ASSERT_EQ(report->input.size(), 4u);
  EXPECT_EQ(report->input[0].path, tree_.path("dev/input/event0"));
  EXPECT_EQ(report->input[3].path, tree_.path("dev/input/event10")) << "numeric order, not the names'";

  const InputDevice& touch = report->input[0];
  EXPECT_EQ(touch.name, "Goodix Capacitive TouchScreen");
  EXPECT_EQ(touch.kind, "touchscreen");
  EXPECT_TRUE(touch.direct);
  EXPECT_FALSE(touch.pointer);
  EXPECT_TRUE(touch.multitouch);
  EXPECT_FALSE(touch.mt_slots) << "sysfs gives no slot count";
  EXPECT_EQ(touch.keys, std::vector<std::string>{"BTN_TOUCH"});
  EXPECT_EQ(touch.by_path, tree_.path("dev/input/by-path/platform-3f205000.i2c-event"));
  EXPECT_TRUE(touch.can_open) << "a plain file opens";
  EXPECT_EQ(touch.source, source_sysfs);
  EXPECT_EQ(touch.calibration, (std::vector<double>{0, -1, 1, 1, 0, 0}));

  const InputDevice& touchpad = report->input[1];
  EXPECT_EQ(touchpad.kind, "touchpad");
  EXPECT_TRUE(touchpad.pointer);
  EXPECT_TRUE(touchpad.calibration.empty()) << "no udev entry for 13:66";

  const InputDevice& keys = report->input[2];
  EXPECT_EQ(keys.kind, "keys");
  EXPECT_EQ(keys.keys, (std::vector<std::string>{"KEY_ENTER", "KEY_POWER"}));
  EXPECT_FALSE(keys.multitouch);

  EXPECT_EQ(report->input[3].kind, "rotary");
  EXPECT_EQ(report->input[3].rel_axes, std::vector<std::string>{"REL_DIAL"});
}

TEST_F(FakeMachine, ANodeThisUserCannotOpenSaysSo) {
  if (::geteuid() == 0) GTEST_SKIP() << "root opens a mode-000 file";
  ASSERT_EQ(::chmod(tree_.path("dev/input/event3").c_str(), 0), 0);
  const auto report = probe_machine(tree_.roots());
  ASSERT_TRUE(report);
  const InputDevice& keys = report->input[2];
  EXPECT_FALSE(keys.can_open);
  EXPECT_EQ(keys.error, "cannot open: Permission denied");
  EXPECT_EQ(keys.kind, "keys") << "probing went on from sysfs";
}

// Root opens anything, but not a node that is not there: a link left by a
// device that went away.
TEST(BrokenNode, ANodeThatCannotBeOpenedIsListedFromSysfs) {
  const FakeTree tree;
  tree.link("dev/input/event4", "gone");
  tree.file("sys/class/input/event4/device/name", "gpio-keys\n");
  tree.file("sys/class/input/event4/device/capabilities/key", sysfs_bitmap_text({KEY_POWER}, kernel_long_bits()));
  const auto report = probe_machine(tree.roots());
  ASSERT_TRUE(report);
  ASSERT_EQ(report->input.size(), 1u);
  const InputDevice& device = report->input[0];
  EXPECT_FALSE(device.can_open);
  EXPECT_EQ(device.error, "cannot open: No such file or directory");
  EXPECT_EQ(device.name, "gpio-keys");
  EXPECT_EQ(device.kind, "keys");
  EXPECT_EQ(device.keys, std::vector<std::string>{"KEY_POWER"});
  EXPECT_NE(report_text(*report).find(", cannot open, from sysfs (cannot open: No such file or directory)"),
            std::string::npos)
      << report_text(*report);
}

// A resistive panel's driver (ads7846) sets no input property: absolute X/Y
// and BTN_TOUCH without a mouse button is a touch screen, as udev has it; a
// finger tool without the pointer property is a touchpad; an absolute device
// with a mouse button (QEMU's USB tablet) a mouse.
TEST(PropertylessDevices, AreClassifiedAsUdevDoes) {
  const FakeTree tree;
  const unsigned int bits = kernel_long_bits();
  const struct {
    const char* event;
    std::vector<unsigned int> keys;
  } devices[] = {{"event0", {BTN_TOUCH}}, {"event1", {BTN_TOUCH, BTN_TOOL_FINGER}}, {"event2", {BTN_LEFT, BTN_TOUCH}}};
  for (const auto& device : devices) {
    tree.file(std::string("dev/input/") + device.event, "");
    const std::string folder = std::string("sys/class/input/") + device.event + "/device";
    tree.file(folder + "/capabilities/key", sysfs_bitmap_text(device.keys, bits));
    tree.file(folder + "/capabilities/abs", sysfs_bitmap_text({ABS_X, ABS_Y}, bits));
  }
  const auto report = probe_machine(tree.roots());
  ASSERT_TRUE(report);
  ASSERT_EQ(report->input.size(), 3u);
  EXPECT_EQ(report->input[0].kind, "touchscreen");
  EXPECT_FALSE(report->input[0].direct);
  EXPECT_EQ(report->input[1].kind, "touchpad");
  EXPECT_EQ(report->input[2].kind, "mouse");
}

TEST_F(FakeMachine, FramebufferCameraAndGpioChip) {
  const auto report = probe_machine(tree_.roots());
  ASSERT_TRUE(report);
  ASSERT_EQ(report->fbdev.size(), 1u);
  const FbDevice& fb = report->fbdev[0];
  EXPECT_EQ(fb.name, "simple");
  EXPECT_EQ(fb.width, 800u);
  EXPECT_EQ(fb.height, 480u);
  EXPECT_EQ(fb.bits_per_pixel, 16u);
  EXPECT_EQ(fb.line_length, 1600u);
  EXPECT_EQ(fb.virtual_height, 480u) << "sysfs's virtual_size";
  EXPECT_EQ(fb.layout, "") << "the bit fields come from the ioctl only";
  EXPECT_EQ(fb.source, source_sysfs);
  EXPECT_THAT(fb.error, refused_ioctl("FBIOGET_FSCREENINFO"));

  ASSERT_EQ(report->video.size(), 1u);
  EXPECT_EQ(report->video[0].name, "USB Camera");
  EXPECT_THAT(report->video[0].error, refused_ioctl("VIDIOC_QUERYCAP"));
  EXPECT_TRUE(report->video[0].formats.empty());

  ASSERT_EQ(report->gpio_chips.size(), 1u);
  const GpioChip& chip = report->gpio_chips[0];
  EXPECT_EQ(chip.name, "gpiochip0");
  EXPECT_EQ(chip.error.rfind("cannot open: ", 0), 0u) << chip.error;
  EXPECT_TRUE(chip.lines.empty());
}

TEST_F(FakeMachine, TextAndJsonSayWhatWasFound) {
  const auto report = probe_machine(tree_.roots());
  ASSERT_TRUE(report);
  const std::string text = report_text(*report);
  EXPECT_NE(text.find("connector HDMI-A-1: connected, 520x290 mm, panel orientation none, monitor \"FACET HDMI\""),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("modes: 1920x1080 (preferred) 1280x720 720x480i\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"gpio-keys\", keys, 2 keys (KEY_ENTER KEY_POWER)"), std::string::npos) << text;
  EXPECT_NE(text.find("udev calibration 0 -1 1 1 0 0"), std::string::npos) << text;
  EXPECT_EQ(text.find("no DRM cards"), std::string::npos);

  const nlohmann::json json = report_json(*report);
  EXPECT_EQ(json["drm_cards"][0]["connectors"][1]["monitor_name"], "FACET HDMI");
  EXPECT_EQ(json["input"][0]["kind"], "touchscreen");
  EXPECT_TRUE(json["input"][0]["mt_slots"].is_null());
  EXPECT_EQ(json["fbdev"][0]["bits_per_pixel"], 16);
  EXPECT_EQ(json["video"][0]["source"], "sysfs");
}

TEST_F(FakeMachine, TheStarterConfigNamesTheConnectedDisplayAndTheTouchScreen) {
  const auto report = probe_machine(tree_.roots());
  ASSERT_TRUE(report);
  const config::DeviceConfig config = starter_config(*report);
  EXPECT_EQ(config.display.driver, config::DisplayDriver::drm);
  EXPECT_EQ(config.display.device, tree_.path("dev/dri/by-path/platform-gpu-card"));
  EXPECT_EQ(config.display.connector, "HDMI-A-1");
  EXPECT_EQ(config.display.mode.kind, config::DisplayMode::Kind::preferred);
  EXPECT_EQ(config.input.devices, std::vector<std::string>{tree_.path("dev/input/by-path/platform-3f205000.i2c-event")})
      << "the touch screen only, by its stable name";
  EXPECT_EQ(config.input.calibration, (std::array<double, 6>{0, -1, 1, 1, 0, 0}));
  EXPECT_TRUE(config.gpio.lines.empty()) << "the chip's lines could not be read";
  EXPECT_EQ(config.camera, config::CameraConfig{}) << "the camera's formats could not be read";
}

TEST(EmptyMachine, SaysThereIsNothing) {
  const FakeTree tree;
  const auto report = probe_machine(tree.roots());
  ASSERT_TRUE(report);
  EXPECT_EQ(report_text(*report), "no DRM cards\nno fbdev devices\nno input devices\nno GPIO chips\nno V4L2 devices\n");
  const nlohmann::json json = report_json(*report);
  for (const char* key : {"drm_cards", "fbdev", "input", "gpio_chips", "video"}) {
    EXPECT_TRUE(json[key].is_array() && json[key].empty()) << key;
  }
  EXPECT_EQ(starter_config(*report), config::DeviceConfig{});
}

TEST(EmptyMachine, ARootThatIsNotAFolderIsAnError) {
  const FakeTree tree;
  ProbeRoots roots = tree.roots();
  roots.dev = tree.path("missing");
  const auto report = probe_machine(roots);
  ASSERT_FALSE(report);
  EXPECT_EQ(report.code(), ErrorCode::file_not_found);
  EXPECT_EQ(report.error().message, roots.dev + ": not a folder");
}

}  // namespace
}  // namespace facet::probe

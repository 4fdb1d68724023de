// The uevent parser on recorded kernel messages: a DRM card's hotplug (with
// and without the connector's id), a synthetic change, other subsystems, and
// garbage, truncated and libudev messages refused with the reason.
#include "backends/display/drm/drm_uevent.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace facet::drm {
namespace {

// A message as the kernel sends it: the fields NUL-separated, NUL-terminated.
std::vector<char> message(std::initializer_list<std::string_view> fields) {
  std::vector<char> bytes;
  for (const std::string_view field : fields) {
    bytes.insert(bytes.end(), field.begin(), field.end());
    bytes.push_back('\0');
  }
  return bytes;
}

// Recorded from Linux 6.1 (drm_sysfs_hotplug_event on a vkms card).
const std::vector<char> card_hotplug = message(
    {"change@/devices/platform/vkms/drm/card0", "ACTION=change", "DEVPATH=/devices/platform/vkms/drm/card0",
     "SUBSYSTEM=drm", "HOTPLUG=1", "DEVNAME=dri/card0", "DEVTYPE=drm_minor", "SEQNUM=2411", "MAJOR=226", "MINOR=0"});

TEST(DrmUevent, ACardHotplugIsParsedAndMatchesItsNode) {
  const Result<Uevent> event = parse_uevent(card_hotplug);
  ASSERT_TRUE(event.ok()) << event.error().message;
  EXPECT_EQ(event->action, "change");
  EXPECT_EQ(event->devpath, "/devices/platform/vkms/drm/card0");
  EXPECT_EQ(event->subsystem, "drm");
  EXPECT_EQ(event->devname, "dri/card0");
  EXPECT_TRUE(event->hotplug);
  EXPECT_FALSE(event->synthetic);
  EXPECT_FALSE(event->connector.has_value());
  EXPECT_TRUE(is_card_hotplug(*event, "/dev/dri/card0"));
  EXPECT_FALSE(is_card_hotplug(*event, "/dev/dri/card1")) << "another card's event";
  EXPECT_FALSE(is_card_hotplug(*event, "/dev/dri/card00"));
}

TEST(DrmUevent, AConnectorHotplugNamesTheConnector) {
  const auto bytes = message({"change@/devices/pci0000:00/0000:00:02.0/drm/card1", "ACTION=change",
                              "DEVPATH=/devices/pci0000:00/0000:00:02.0/drm/card1", "SUBSYSTEM=drm", "HOTPLUG=1",
                              "CONNECTOR=95", "PROPERTY=20", "DEVNAME=dri/card1", "SEQNUM=5"});
  const Result<Uevent> event = parse_uevent(bytes);
  ASSERT_TRUE(event.ok()) << event.error().message;
  EXPECT_EQ(event->connector, 95u);
  EXPECT_TRUE(is_card_hotplug(*event, "/dev/dri/card1"));
}

TEST(DrmUevent, ASyntheticChangeCountsAsAHotplug) {
  // echo change > /sys/class/drm/card0/uevent (kobject_synth_uevent): no HOTPLUG=1.
  const auto bytes = message({"change@/devices/platform/vkms/drm/card0", "ACTION=change",
                              "DEVPATH=/devices/platform/vkms/drm/card0", "SUBSYSTEM=drm", "SYNTH_UUID=0",
                              "DEVNAME=dri/card0", "DEVTYPE=drm_minor", "SEQNUM=2412", "MAJOR=226", "MINOR=0"});
  const Result<Uevent> event = parse_uevent(bytes);
  ASSERT_TRUE(event.ok()) << event.error().message;
  EXPECT_TRUE(event->synthetic);
  EXPECT_TRUE(is_card_hotplug(*event, "/dev/dri/card0"));
}

TEST(DrmUevent, OtherSubsystemsAndActionsAreNotHotplugs) {
  const auto input =
      message({"add@/devices/virtual/input/input7/event3", "ACTION=add", "DEVPATH=/devices/virtual/input/input7/event3",
               "SUBSYSTEM=input", "DEVNAME=input/event3", "SEQNUM=9", "MAJOR=13", "MINOR=67"});
  const Result<Uevent> event = parse_uevent(input);
  ASSERT_TRUE(event.ok()) << event.error().message;
  EXPECT_EQ(event->subsystem, "input");
  EXPECT_FALSE(is_card_hotplug(*event, "/dev/dri/card0"));
  // The card's own add at boot: no hotplug.
  const auto add = message({"add@/devices/platform/vkms/drm/card0", "ACTION=add",
                            "DEVPATH=/devices/platform/vkms/drm/card0", "SUBSYSTEM=drm", "DEVNAME=dri/card0"});
  const Result<Uevent> added = parse_uevent(add);
  ASSERT_TRUE(added.ok()) << added.error().message;
  EXPECT_FALSE(is_card_hotplug(*added, "/dev/dri/card0"));
  // A change without HOTPLUG=1 that is not synthetic (a property of the device).
  const auto quiet =
      message({"change@/devices/platform/vkms/drm/card0", "ACTION=change", "SUBSYSTEM=drm", "DEVNAME=dri/card0"});
  const Result<Uevent> changed = parse_uevent(quiet);
  ASSERT_TRUE(changed.ok()) << changed.error().message;
  EXPECT_FALSE(is_card_hotplug(*changed, "/dev/dri/card0"));
}

void expect_refused(std::span<const char> bytes, const std::string& why) {
  const Result<Uevent> event = parse_uevent(bytes);
  ASSERT_FALSE(event.ok()) << "accepted: " << why;
  EXPECT_EQ(event.code(), ErrorCode::bad_format);
  EXPECT_NE(event.error().message.find(why), std::string::npos) << event.error().message;
}

TEST(DrmUevent, GarbageTruncatedAndForeignMessagesAreRefusedWithTheReason) {
  expect_refused({}, "empty message");
  const std::vector<char> truncated(card_hotplug.begin(), card_hotplug.begin() + 50);
  expect_refused(truncated, "truncated");
  expect_refused(message({"libudev", "\xfe\xed\xca\xfe"}), "libudev");
  expect_refused(message({"no header here", "ACTION=change"}), "is not ACTION@DEVPATH");
  expect_refused(message({"@/devices/x"}), "is not ACTION@DEVPATH");
  expect_refused(message({"change@"}), "is not ACTION@DEVPATH");
  expect_refused(message({"change@/devices/x", "SUBSYSTEM"}), "is not KEY=VALUE");
  expect_refused(message({"change@/devices/x", "=drm"}), "is not KEY=VALUE");
  expect_refused(message({"change@/devices/x", "ACTION=remove"}), "differs from the header's");
  expect_refused(message({"change@/devices/x", "CONNECTOR=9x"}), "is not a number");
  expect_refused(message({"change@/devices/x", "CONNECTOR=99999999999"}), "is not a number");
  const std::vector<char> huge(max_uevent_bytes + 1, 'a');
  expect_refused(huge, "more than");
  const std::vector<char> binary = {'\x01', '\xff', '@', '\0', '\0'};
  const Result<Uevent> odd = parse_uevent(binary);
  EXPECT_FALSE(odd.ok()) << "a binary header with an empty field";
}

}  // namespace
}  // namespace facet::drm

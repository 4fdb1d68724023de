// Input conformance through uinput and evdev: a multitouch screen speaking MT
// protocol B (slots and tracking ids) and a key device, created through
// /dev/uinput, written to, and read back from their /dev/input/eventN nodes
// with libevdev.
#include "tests/board/uinput_device.h"

#include <linux/input.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace facet::board {
namespace {

constexpr int kTimeoutMs = 1000;

void write_event(libevdev_uinput& device, unsigned int type, unsigned int code, int value) {
  ASSERT_EQ(libevdev_uinput_write_event(&device, type, code, value), 0)
      << "write to " << libevdev_uinput_get_devnode(&device) << " failed";
}

// One finger in a slot: the slot, its tracking id and position.
void touch(libevdev_uinput& device, int slot, int tracking_id, int x, int y) {
  ASSERT_TRUE(write_touch(device, slot, tracking_id, x, y)) << "write to " << libevdev_uinput_get_devnode(&device);
}

// Reads events up to and including the next SYN_REPORT.
std::vector<input_event> read_frame(EvdevReader& reader) {
  std::vector<input_event> events;
  input_event event{};
  while (next_event(reader, event, kTimeoutMs)) {
    events.push_back(event);
    if (event.type == EV_SYN && event.code == SYN_REPORT) {
      break;
    }
  }
  return events;
}

struct Opened {
  Uinput uinput;
  EvdevReader reader;
};

TEST(Uinput, MultitouchProtocolBReadsBackSlotBySlot) {
  std::string error;
  const Evdev description = touchscreen_description();
  Opened screen{create_uinput(*description, error), {}};
  FACET_REQUIRE_DEVICE(screen.uinput != nullptr, error);
  screen.reader = open_reader(*screen.uinput, error);
  ASSERT_TRUE(screen.reader.device) << error;
  libevdev* evdev = screen.reader.device.get();
  EXPECT_STREQ(libevdev_get_name(evdev), "facet board touchscreen");
  EXPECT_TRUE(libevdev_has_property(evdev, INPUT_PROP_DIRECT));
  EXPECT_EQ(libevdev_get_num_slots(evdev), kTouchscreenSlots);

  // Two fingers down in one frame.
  touch(*screen.uinput, 0, 100, 120, 200);
  touch(*screen.uinput, 1, 101, 300, 400);
  write_event(*screen.uinput, EV_KEY, BTN_TOUCH, 1);
  write_event(*screen.uinput, EV_SYN, SYN_REPORT, 0);
  const auto down = read_frame(screen.reader);
  ASSERT_FALSE(down.empty()) << "no events read back from " << libevdev_uinput_get_devnode(screen.uinput.get());
  EXPECT_EQ(down.back().type, EV_SYN);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 0, ABS_MT_TRACKING_ID), 100);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 0, ABS_MT_POSITION_X), 120);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 0, ABS_MT_POSITION_Y), 200);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 1, ABS_MT_TRACKING_ID), 101);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 1, ABS_MT_POSITION_X), 300);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 1, ABS_MT_POSITION_Y), 400);
  EXPECT_EQ(libevdev_get_event_value(evdev, EV_KEY, BTN_TOUCH), 1);

  // The second finger moves: protocol B sends only what changed, in its slot.
  write_event(*screen.uinput, EV_ABS, ABS_MT_SLOT, 1);
  write_event(*screen.uinput, EV_ABS, ABS_MT_POSITION_X, 310);
  write_event(*screen.uinput, EV_SYN, SYN_REPORT, 0);
  ASSERT_FALSE(read_frame(screen.reader).empty());
  EXPECT_EQ(libevdev_get_slot_value(evdev, 1, ABS_MT_POSITION_X), 310);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 0, ABS_MT_POSITION_X), 120);

  // Both fingers up: tracking id -1 ends each contact.
  touch(*screen.uinput, 0, -1, 0, 0);
  touch(*screen.uinput, 1, -1, 0, 0);
  write_event(*screen.uinput, EV_KEY, BTN_TOUCH, 0);
  write_event(*screen.uinput, EV_SYN, SYN_REPORT, 0);
  ASSERT_FALSE(read_frame(screen.reader).empty());
  EXPECT_EQ(libevdev_get_slot_value(evdev, 0, ABS_MT_TRACKING_ID), -1);
  EXPECT_EQ(libevdev_get_slot_value(evdev, 1, ABS_MT_TRACKING_ID), -1);
  EXPECT_EQ(libevdev_get_event_value(evdev, EV_KEY, BTN_TOUCH), 0);
}

TEST(Uinput, KeyPressesReadBackInOrder) {
  std::string error;
  const Evdev description = keys_description();
  Opened keys{create_uinput(*description, error), {}};
  FACET_REQUIRE_DEVICE(keys.uinput != nullptr, error);
  keys.reader = open_reader(*keys.uinput, error);
  ASSERT_TRUE(keys.reader.device) << error;
  EXPECT_TRUE(libevdev_has_event_code(keys.reader.device.get(), EV_KEY, KEY_POWER));
  EXPECT_FALSE(libevdev_has_event_code(keys.reader.device.get(), EV_ABS, ABS_X));

  const unsigned int sent[] = {KEY_VOLUMEUP, KEY_ENTER, KEY_POWER};
  for (const unsigned int key : sent) {
    write_event(*keys.uinput, EV_KEY, key, 1);
    write_event(*keys.uinput, EV_SYN, SYN_REPORT, 0);
    write_event(*keys.uinput, EV_KEY, key, 0);
    write_event(*keys.uinput, EV_SYN, SYN_REPORT, 0);
  }
  for (const unsigned int key : sent) {
    for (const int value : {1, 0}) {
      const auto frame = read_frame(keys.reader);
      ASSERT_EQ(frame.size(), 2u) << "key " << libevdev_event_code_get_name(EV_KEY, key);
      EXPECT_EQ(frame[0].type, EV_KEY);
      EXPECT_EQ(frame[0].code, key) << libevdev_event_code_get_name(EV_KEY, frame[0].code);
      EXPECT_EQ(frame[0].value, value);
    }
  }
}

}  // namespace
}  // namespace facet::board

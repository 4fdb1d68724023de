// Fuzz target for the evdev event pipeline (backends/input): raw input_event
// streams, as libevdev would hand them over, through the seam's read loop
// (pump_events over a ScriptedReader: SYN_DROPPED and its resync, removal)
// into the device's EvdevTranslator and a small InputQueue that the "frame"
// drains at the input's own pace. Besides no crash and no sanitizer report,
// what comes out of the queue must make sense to a consumer: a slot goes down
// before it moves or ends and never twice, coordinates lie in the logical
// image, keys are 0, 1 or 2; and once the device is removed and the queue
// drained, no touch is left down.
//
// Input: 4 bytes of set-up (device flags, slot count, queue capacity, read
// budget), then 8-byte records: type selector, code (2 bytes, little
// endian), value (4 bytes), and how many events the frame pops after the
// read that reaches it.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "backends/input/evdev_reader.h"
#include "backends/input/evdev_translator.h"
#include "backends/input/scripted_reader.h"

namespace {

using facet::input::EventKind;
using facet::input::InputEvent;

constexpr std::int32_t width = 320, height = 240;

// A broken rule is a crash the fuzzer keeps, named on stderr.
void require(bool holds, const char* rule) {
  if (holds) return;
  std::fprintf(stderr, "evdev_fuzz: %s\n", rule);
  std::abort();
}

// The codes that reach the interesting paths, chosen by a code's high bit.
unsigned int pick_code(unsigned int type, std::uint16_t raw) {
  static const unsigned int abs_codes[] = {
      ABS_X, ABS_Y, ABS_MT_SLOT, ABS_MT_TRACKING_ID, ABS_MT_POSITION_X, ABS_MT_POSITION_Y, ABS_PRESSURE};
  static const unsigned int key_codes[] = {BTN_TOUCH, KEY_ENTER, BTN_TOOL_FINGER, KEY_POWER, 0x3ff};
  static const unsigned int syn_codes[] = {SYN_REPORT, SYN_DROPPED, SYN_MT_REPORT};
  static const unsigned int rel_codes[] = {REL_WHEEL, REL_DIAL, REL_X, REL_WHEEL_HI_RES};
  if ((raw & 0x8000) != 0) return raw & 0x7fff;
  switch (type) {
    case EV_ABS: return abs_codes[raw % 7];
    case EV_KEY: return key_codes[raw % 5];
    case EV_SYN: return syn_codes[raw % 3];
    case EV_REL: return rel_codes[raw % 4];
    default: return raw;
  }
}

unsigned int pick_type(std::uint8_t selector) {
  static const unsigned int types[] = {EV_SYN, EV_ABS, EV_ABS, EV_KEY, EV_REL, EV_SYN, EV_MSC};
  return selector < 224 ? types[selector % 7] : selector;
}

// What a consumer of the queue knows: which slots are down.
struct Consumer {
  std::int32_t logical_width = width, logical_height = height;
  bool down[facet::input::max_touch_slots] = {};
  void take(const InputEvent& event) {
    switch (event.kind) {
      case EventKind::touch_down:
      case EventKind::touch_move:
      case EventKind::touch_up:
      case EventKind::touch_cancel: {
        require(event.slot >= 0 && event.slot < facet::input::max_touch_slots, "a touch slot in range");
        require(event.x >= 0 && event.x < logical_width * facet::input::touch_subpixels, "x in the logical image");
        require(event.y >= 0 && event.y < logical_height * facet::input::touch_subpixels, "y in the logical image");
        bool& slot = down[event.slot];
        require(event.kind == EventKind::touch_down ? !slot : slot, "a slot goes down once, then moves and ends");
        slot = event.kind == EventKind::touch_down || event.kind == EventKind::touch_move;
        break;
      }
      case EventKind::key:
        require(event.value >= 0 && event.value <= 2 && event.code <= KEY_MAX, "a key is 0, 1 or 2");
        break;
      case EventKind::rotary: require(event.value != 0, "a rotary turns"); break;
    }
  }
  void drain(facet::input::InputQueue& queue, std::size_t count) {
    InputEvent event;
    for (std::size_t i = 0; i < count && queue.pop(event); ++i) take(event);
  }
  bool any_down() const {
    for (bool slot : down)
      if (slot) return true;
    return false;
  }
};

facet::evdev::TranslatorDesc device_of(const std::uint8_t* setup) {
  facet::evdev::TranslatorDesc desc;
  desc.touch = (setup[0] & 1) != 0;
  desc.multitouch = (setup[0] & 2) != 0;
  desc.slots = std::int32_t(std::int8_t(setup[1]));
  desc.first_slot = setup[0] >> 5;
  if (desc.touch) {
    facet::input::TouchTransformDesc transform;
    transform.x = {-100, 4000};
    transform.y = {0, 3000};
    transform.rotation = facet::Rotation((setup[0] >> 2) & 3);
    transform.follows_rotation = (setup[0] & 16) != 0;
    const bool turned = transform.follows_rotation &&
                        (transform.rotation == facet::Rotation::cw90 || transform.rotation == facet::Rotation::cw270);
    transform.logical_width = turned ? height : width;
    transform.logical_height = turned ? width : height;
    transform.calibration = {1.25, 0.1, -0.1, -0.05, 0.9, 0.05};
    desc.transform = *facet::input::TouchTransform::make(transform);
  }
  return desc;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const facet::evdev::TranslatorDesc desc = device_of(data);
  facet::input::InputQueue queue(1 + data[2] % 32);
  const std::size_t budget = 1 + data[3] % 64;
  std::vector<input_event> events;
  std::vector<std::uint8_t> pops;
  for (std::size_t at = 4; at + 8 <= size; at += 8) {
    const std::uint8_t* record = data + at;
    std::uint16_t code = 0;
    std::int32_t value = 0;
    std::memcpy(&code, record + 1, 2);
    std::memcpy(&value, record + 3, 4);
    const unsigned int type = pick_type(record[0]);
    events.push_back(facet::evdev::make_event(std::int64_t(at), type, pick_code(type, code), value));
    pops.push_back(record[7]);
  }
  const std::size_t count = events.size();
  facet::evdev::ScriptedReader reader(std::move(events));
  facet::evdev::EvdevTranslator translator(desc, queue);
  Consumer consumer;
  if (desc.touch) {
    consumer.logical_width = desc.transform->desc().logical_width;
    consumer.logical_height = desc.transform->desc().logical_height;
  }
  // The frames: a read of at most `budget` events, then the frame takes some.
  for (std::size_t frame = 0; !reader.finished() && frame <= count; ++frame) {
    facet::evdev::pump_events(reader, translator, budget);
    consumer.drain(queue, pops.empty() ? 0 : pops[frame % pops.size()] % 8);
    translator.flush_pending();
  }
  reader.end_with_removal();
  while (!facet::evdev::pump_events(reader, translator, budget).ended) {
  }
  // The device is gone: a few frames that take everything leave nothing down.
  for (int frame = 0; frame < facet::input::max_touch_slots + 2; ++frame) {
    consumer.drain(queue, queue.capacity());
    translator.flush_pending();
  }
  consumer.drain(queue, queue.capacity());
  require(!translator.touching(), "the translator has no contact left");
  require(!consumer.any_down(), "the consumer has no touch left down");
  return 0;
}

// The desktop window's input without a window: SDL scancodes to evdev codes,
// window pixels to logical Q24.8 through the scale and the panel's turn, the
// Ctrl-held second finger mirrored about the centre, and SDL events (built by
// hand, as SDL fills them) into the InputQueue with their actions.
#include <gtest/gtest.h>
#include <linux/input-event-codes.h>

#include "backends/display/window/window_input.h"
#include "backends/display/window/window_keys.h"
#include "backends/display/window/window_pointer.h"

namespace facet::window {
namespace {

using input::EventKind;
using input::InputEvent;

constexpr std::int32_t q = input::touch_subpixels;

TEST(WindowKeys, TheDpadAndButtonsAreTheBoardsCodes) {
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_UP), KEY_UP);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_DOWN), KEY_DOWN);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_LEFT), KEY_LEFT);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_RIGHT), KEY_RIGHT);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_RETURN), KEY_ENTER);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_ESCAPE), KEY_ESC);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_SPACE), KEY_SPACE);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_A), KEY_A);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_Q), KEY_Q);  // by place: the same key on AZERTY gives KEY_Q too
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_0), KEY_0);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_F12), KEY_F12);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_LCTRL), KEY_LEFTCTRL);
}

TEST(WindowKeys, UnmappedScancodesGiveZero) {
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_UNKNOWN), 0);
  EXPECT_EQ(evdev_key_for(SDL_SCANCODE_KP_HEXADECIMAL), 0);
  EXPECT_EQ(evdev_key_for(SDL_Scancode(SDL_NUM_SCANCODES + 5)), 0);
}

TEST(WindowPointer, AWindowPixelIsItsCentreInLogicalPixels) {
  const WindowPointer one({Rotation::none, 320, 240, 1});
  EXPECT_EQ(one.touch_at(10, 20).x, 10 * q + q / 2);
  EXPECT_EQ(one.touch_at(10, 20).y, 20 * q + q / 2);
  // x2: window pixels 20 and 21 are the two halves of logical pixel 10.
  const WindowPointer two({Rotation::none, 320, 240, 2});
  EXPECT_EQ(two.touch_at(20, 40).x, 10 * q + q / 4);
  EXPECT_EQ(two.touch_at(21, 41).x, 10 * q + 3 * q / 4);
  EXPECT_EQ(two.touch_at(21, 41).y, 20 * q + 3 * q / 4);
  // Outside the image (a window resized bigger): clamped to its last pixel.
  EXPECT_EQ(two.touch_at(5000, -3).x, 320 * q - 1);
  EXPECT_EQ(two.touch_at(5000, -3).y, 0);
}

TEST(WindowPointer, ATurnedPanelsWindowPixelLandsWhereItsColourCameFrom) {
  // A 320x240 logical image on a portrait panel turned 90: the window is
  // 240x320. copy_rotated puts logical (x, y) at (height - 1 - y, x).
  const WindowPointer turned({Rotation::cw90, 320, 240, 1});
  const InputEvent touch = turned.touch_at(240 - 1 - 7, 30);  // shows logical pixel (30, 7)
  EXPECT_EQ(touch.x, 30 * q + q / 2);
  EXPECT_EQ(touch.y, 7 * q + q / 2);
  const WindowPointer half({Rotation::cw180, 320, 240, 3});
  const InputEvent far = half.touch_at(3 * 0 + 1, 3 * 0 + 1);  // window pixel (1, 1): panel pixel (0, 0)
  EXPECT_EQ(far.x, 319 * q + q / 2);
  EXPECT_EQ(far.y, 239 * q + q / 2);
}

TEST(WindowPointer, DownMoveUpIsOneFingerInSlotZero) {
  WindowPointer pointer({Rotation::none, 100, 80, 1});
  PointerEvents down = pointer.press(10, 10, false);
  ASSERT_EQ(down.count, 1);
  EXPECT_EQ(down.events[0].kind, EventKind::touch_down);
  EXPECT_EQ(down.events[0].slot, 0);
  EXPECT_EQ(pointer.press(11, 11, false).count, 0);  // a second press while down is no new contact
  PointerEvents move = pointer.move(20, 15);
  ASSERT_EQ(move.count, 1);
  EXPECT_EQ(move.events[0].kind, EventKind::touch_move);
  EXPECT_EQ(move.events[0].x, 20 * q + q / 2);
  EXPECT_EQ(pointer.move(20, 15).count, 0);  // no change, no event
  PointerEvents up = pointer.release(21, 15);
  ASSERT_EQ(up.count, 1);
  EXPECT_EQ(up.events[0].kind, EventKind::touch_up);
  EXPECT_EQ(up.events[0].x, 21 * q + q / 2);
  EXPECT_EQ(pointer.move(30, 30).count, 0);  // hovering is no touch
  EXPECT_FALSE(pointer.down());
}

TEST(WindowPointer, CtrlAddsAFingerMirroredAboutTheCentre) {
  WindowPointer pointer({Rotation::none, 100, 80, 1});
  PointerEvents down = pointer.press(10, 20, true);
  ASSERT_EQ(down.count, 2);
  EXPECT_EQ(down.events[1].kind, EventKind::touch_down);
  EXPECT_EQ(down.events[1].slot, 1);
  // Pixel (10, 20)'s centre mirrored is pixel (89, 59)'s.
  EXPECT_EQ(down.events[1].x, 89 * q + q / 2);
  EXPECT_EQ(down.events[1].y, 59 * q + q / 2);
  PointerEvents move = pointer.move(30, 40);  // towards the centre: a pinch
  ASSERT_EQ(move.count, 2);
  EXPECT_EQ(move.events[1].kind, EventKind::touch_move);
  EXPECT_EQ(move.events[1].x, 69 * q + q / 2);
  EXPECT_EQ(move.events[1].y, 39 * q + q / 2);
  PointerEvents lifted = pointer.ctrl_changed(false);  // Ctrl let go mid-drag
  ASSERT_EQ(lifted.count, 1);
  EXPECT_EQ(lifted.events[0].kind, EventKind::touch_up);
  EXPECT_EQ(lifted.events[0].slot, 1);
  EXPECT_EQ(pointer.move(31, 40).count, 1);
  PointerEvents again = pointer.ctrl_changed(true);
  ASSERT_EQ(again.count, 1);
  EXPECT_EQ(again.events[0].kind, EventKind::touch_down);
  EXPECT_EQ(again.events[0].x, 68 * q + q / 2);
  PointerEvents up = pointer.release(31, 40);
  ASSERT_EQ(up.count, 2);
  EXPECT_EQ(up.events[0].slot, 0);
  EXPECT_EQ(up.events[1].slot, 1);
  EXPECT_EQ(up.events[1].kind, EventKind::touch_up);
  EXPECT_EQ(pointer.ctrl_changed(true).count, 0);  // no finger down: Ctrl alone touches nothing
}

TEST(WindowPointer, LosingFocusCancelsBothFingers) {
  WindowPointer pointer({Rotation::none, 100, 80, 1});
  (void)pointer.press(10, 20, true);
  PointerEvents cancel = pointer.cancel();
  ASSERT_EQ(cancel.count, 2);
  EXPECT_EQ(cancel.events[0].kind, EventKind::touch_cancel);
  EXPECT_EQ(cancel.events[1].kind, EventKind::touch_cancel);
  EXPECT_FALSE(pointer.down());
  EXPECT_EQ(pointer.cancel().count, 0);
}

SDL_Event button(std::uint32_t type, std::int32_t x, std::int32_t y, std::uint32_t window_id = 7) {
  SDL_Event event{};
  event.button.type = type;
  event.button.windowID = window_id;
  event.button.button = SDL_BUTTON_LEFT;
  event.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED;
  event.button.x = x;
  event.button.y = y;
  return event;
}

SDL_Event key(std::uint32_t type, SDL_Scancode scancode, bool repeat = false) {
  SDL_Event event{};
  event.key.type = type;
  event.key.windowID = 7;
  event.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
  event.key.repeat = repeat ? 1 : 0;
  event.key.keysym.scancode = scancode;
  return event;
}

std::vector<InputEvent> drain(input::InputQueue& queue) {
  std::vector<InputEvent> events;
  InputEvent event;
  while (queue.pop(event)) events.push_back(event);
  return events;
}

TEST(WindowInput, KeysBecomeEvdevCodesWithTheirActions) {
  input::ActionMap actions;
  const std::int16_t select = *actions.intern("select");
  ASSERT_TRUE(actions.bind_key(KEY_ENTER, select).ok());
  input::InputQueue queue(16);
  WindowInput window({{Rotation::none, 100, 80, 1}, &queue, &actions, 7});
  EXPECT_EQ(window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_RETURN), 1000), WindowEventResult::handled);
  window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_RETURN, true), 2000);
  window.handle(key(SDL_KEYUP, SDL_SCANCODE_RETURN), 3000);
  window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_UP), 4000);
  window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_KP_HEXADECIMAL), 5000);  // unmapped: nothing
  const std::vector<InputEvent> events = drain(queue);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].kind, EventKind::key);
  EXPECT_EQ(events[0].source, input::SourceKind::window);
  EXPECT_EQ(events[0].code, KEY_ENTER);
  EXPECT_EQ(events[0].value, 1);
  EXPECT_EQ(events[0].action, select);
  EXPECT_EQ(events[0].time_ns, 1000);
  EXPECT_EQ(events[1].value, 2);
  EXPECT_EQ(events[2].value, 0);
  EXPECT_EQ(events[3].code, KEY_UP);
  EXPECT_EQ(events[3].action, input::no_action);
}

TEST(WindowInput, CtrlHeldMakesTwoFingersFromTheMouse) {
  input::InputQueue queue(16);
  WindowInput window({{Rotation::none, 100, 80, 1}, &queue, nullptr, 7});
  window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_LCTRL), 1);
  window.handle(button(SDL_MOUSEBUTTONDOWN, 10, 20), 2);
  window.handle(button(SDL_MOUSEBUTTONUP, 10, 20), 3);
  const std::vector<InputEvent> events = drain(queue);
  ASSERT_EQ(events.size(), 5u);  // the Ctrl key itself, two downs, two ups
  EXPECT_EQ(events[0].code, KEY_LEFTCTRL);
  EXPECT_EQ(events[1].kind, EventKind::touch_down);
  EXPECT_EQ(events[2].kind, EventKind::touch_down);
  EXPECT_EQ(events[2].slot, 1);
  EXPECT_EQ(events[4].kind, EventKind::touch_up);
  EXPECT_EQ(events[4].slot, 1);
}

TEST(WindowInput, OtherWindowsAndButtonsAreNotTouches) {
  input::InputQueue queue(16);
  WindowInput window({{Rotation::none, 100, 80, 1}, &queue, nullptr, 7});
  window.handle(button(SDL_MOUSEBUTTONDOWN, 10, 20, 8), 1);
  SDL_Event right = button(SDL_MOUSEBUTTONDOWN, 10, 20);
  right.button.button = SDL_BUTTON_RIGHT;
  window.handle(right, 2);
  EXPECT_TRUE(queue.empty());
}

TEST(WindowInput, CloseAndQuitAreReported) {
  WindowInput window({{Rotation::none, 100, 80, 1}, nullptr, nullptr, 7});
  SDL_Event close{};
  close.window.type = SDL_WINDOWEVENT;
  close.window.windowID = 7;
  close.window.event = SDL_WINDOWEVENT_CLOSE;
  EXPECT_EQ(window.handle(close, 1), WindowEventResult::close);
  SDL_Event quit{};
  quit.type = SDL_QUIT;
  EXPECT_EQ(window.handle(quit, 2), WindowEventResult::close);
  EXPECT_EQ(window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_UP), 3), WindowEventResult::handled);
}

TEST(WindowInput, ARefusedTouchUpIsPushedOnceThereIsRoom) {
  input::InputQueue queue(2);
  WindowInput window({{Rotation::none, 100, 80, 1}, &queue, nullptr, 7});
  window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_UP), 1);
  window.handle(button(SDL_MOUSEBUTTONDOWN, 10, 20), 2);  // the queue is full now
  window.handle(button(SDL_MOUSEBUTTONUP, 12, 20), 3);    // refused: held back
  EXPECT_EQ(window.held_back(), 1);
  InputEvent event;
  ASSERT_TRUE(queue.pop(event));
  ASSERT_TRUE(queue.pop(event));
  EXPECT_EQ(event.kind, EventKind::touch_down);
  window.handle(key(SDL_KEYDOWN, SDL_SCANCODE_DOWN), 4);  // the up goes first
  EXPECT_EQ(window.held_back(), 0);
  const std::vector<InputEvent> events = drain(queue);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, EventKind::touch_up);
  EXPECT_EQ(events[0].x, 12 * q + q / 2);
  EXPECT_EQ(events[1].code, KEY_DOWN);
}

}  // namespace
}  // namespace facet::window

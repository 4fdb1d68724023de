// DRM/KMS conformance on vkms: the card found by its connected connector, its
// modes, a dumb-buffer modeset, 60 page flips whose events arrive, and what the
// CRTC scanned out checked by vkms's CRC against one computed from the bytes drawn.
#include "tests/board/drm_card.h"
#include "tests/board/drm_crc_capture.h"
#include "tests/board/vkms_crc.h"

#include <poll.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace facet::board {
namespace {

constexpr int kFlips = 60;
constexpr int kEventTimeoutMs = 2000;

// A picture that differs in every channel from row to row and column to column,
// so a wrong pitch, offset or channel order changes the CRC. `seed` varies it.
void draw_pattern(DumbBuffer& buffer, std::uint32_t seed) {
  auto pixels = buffer.pixels();
  for (std::uint32_t y = 0; y < buffer.height(); ++y) {
    for (std::uint32_t x = 0; x < buffer.width(); ++x) {
      const std::uint32_t r = (x * 3 + seed) & 0xffu, g = (y * 5 + seed * 7) & 0xffu, b = (x ^ y ^ seed) & 0xffu;
      pixels[y * buffer.pitch_pixels() + x] = 0xff000000u | (r << 16) | (g << 8) | b;
    }
  }
}

// A CRC as debugfs prints it, so that a mismatch reads like crc/data.
std::string hex(std::uint32_t crc) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", crc);
  return text;
}

std::uint32_t expected_crc(DumbBuffer& buffer) {
  return vkms_frame_crc_xrgb8888(buffer.pixels(), buffer.width(), buffer.height(), buffer.pitch_pixels());
}

struct FlipEvents {
  int count = 0;
  unsigned int last_sequence = 0;
  bool sequence_increased = true;
};

void on_page_flip(int /*fd*/, unsigned int sequence, unsigned int /*sec*/, unsigned int /*usec*/, void* data) {
  auto* events = static_cast<FlipEvents*>(data);
  if (events->count > 0 && sequence <= events->last_sequence) {
    events->sequence_increased = false;
  }
  events->last_sequence = sequence;
  ++events->count;
}

class DrmVkms : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    card_ = open_connected_card("vkms", error);
    FACET_REQUIRE_DEVICE(card_ != nullptr, error);
  }

  // A buffer of the mode's size with the pattern of `seed` drawn in it.
  std::unique_ptr<DumbBuffer> drawn_buffer(const drmModeModeInfo& mode, std::uint32_t seed) {
    std::string error;
    auto buffer = DumbBuffer::create(card_->fd.get(), mode.hdisplay, mode.vdisplay, error);
    EXPECT_NE(buffer, nullptr) << card_->path << ": " << error;
    if (buffer) {
      draw_pattern(*buffer, seed);
    }
    return buffer;
  }

  ::testing::AssertionResult set_crtc(const DumbBuffer& buffer, drmModeModeInfo mode) {
    if (drmModeSetCrtc(card_->fd.get(), card_->crtc_id, buffer.framebuffer(), 0, 0, &card_->connector_id, 1, &mode) !=
        0) {
      return ::testing::AssertionFailure() << errno_message(card_->path + ": drmModeSetCrtc " + mode.name);
    }
    return ::testing::AssertionSuccess();
  }

  // Waits for the page-flip event of one flip and hands it to on_page_flip.
  ::testing::AssertionResult wait_flip_event(FlipEvents& events) {
    const int before = events.count;
    drmEventContext context{};
    context.version = 2;
    context.page_flip_handler = on_page_flip;
    pollfd ready{card_->fd.get(), POLLIN, 0};
    while (events.count == before) {
      if (::poll(&ready, 1, kEventTimeoutMs) != 1) {
        return ::testing::AssertionFailure()
               << card_->path << ": no page-flip event within " << kEventTimeoutMs << " ms after flip " << before + 1;
      }
      if (drmHandleEvent(card_->fd.get(), &context) != 0) {
        return ::testing::AssertionFailure() << errno_message(card_->path + ": drmHandleEvent");
      }
    }
    return ::testing::AssertionSuccess();
  }

  ::testing::AssertionResult flip_to(const DumbBuffer& buffer, FlipEvents& events) {
    if (drmModePageFlip(card_->fd.get(), card_->crtc_id, buffer.framebuffer(), DRM_MODE_PAGE_FLIP_EVENT, &events) !=
        0) {
      return ::testing::AssertionFailure() << errno_message(card_->path + ": drmModePageFlip");
    }
    return wait_flip_event(events);
  }

  std::unique_ptr<DrmCard> card_;
};

TEST_F(DrmVkms, ListsModesWithTheVkmsDefaultPreferred) {
  ASSERT_FALSE(card_->modes.empty());
  for (const drmModeModeInfo& mode : card_->modes) {
    EXPECT_GT(mode.hdisplay, 0) << mode.name;
    EXPECT_GT(mode.vdisplay, 0) << mode.name;
    EXPECT_GT(mode.vrefresh, 0u) << mode.name;
  }
  // vkms_output.c: the modes without EDID, 1024x768 preferred (XRES_DEF, YRES_DEF).
  EXPECT_EQ(card_->preferred.hdisplay, 1024);
  EXPECT_EQ(card_->preferred.vdisplay, 768);
}

TEST_F(DrmVkms, ModesetsADumbBuffer) {
  const drmModeModeInfo mode = card_->preferred;
  auto buffer = drawn_buffer(mode, 1);
  ASSERT_NE(buffer, nullptr);
  ASSERT_TRUE(set_crtc(*buffer, mode));
  drmModeCrtc* crtc = drmModeGetCrtc(card_->fd.get(), card_->crtc_id);
  ASSERT_NE(crtc, nullptr) << errno_message(card_->path + ": drmModeGetCrtc");
  EXPECT_EQ(crtc->buffer_id, buffer->framebuffer());
  EXPECT_TRUE(crtc->mode_valid);
  EXPECT_EQ(crtc->mode.hdisplay, mode.hdisplay);
  EXPECT_EQ(crtc->mode.vdisplay, mode.vdisplay);
  drmModeFreeCrtc(crtc);
}

TEST_F(DrmVkms, PresentsSixtyPageFlipsWithTheirEvents) {
  const drmModeModeInfo mode = card_->preferred;
  auto front = drawn_buffer(mode, 2);
  auto back = drawn_buffer(mode, 3);
  ASSERT_TRUE(front && back);
  ASSERT_TRUE(set_crtc(*front, mode));
  FlipEvents events;
  for (int flip = 0; flip < kFlips; ++flip) {
    ASSERT_TRUE(flip_to(flip % 2 == 0 ? *back : *front, events));
  }
  EXPECT_EQ(events.count, kFlips);
  EXPECT_TRUE(events.sequence_increased) << "the vblank sequence of the flip events went back";
}

TEST_F(DrmVkms, ScanoutCrcMatchesTheBytesDrawn) {
  // A small mode keeps vkms's composition, done in software per frame, short.
  const drmModeModeInfo mode = mode_or_preferred(*card_, 640, 480);
  auto first = drawn_buffer(mode, 4);
  auto second = drawn_buffer(mode, 5);
  ASSERT_TRUE(first && second);
  ASSERT_TRUE(set_crtc(*first, mode));
  CrcCapture capture(card_->minor, card_->crtc_index, "auto");
  ASSERT_TRUE(capture.error().empty()) << capture.error();
  const std::uint32_t first_crc = expected_crc(*first);
  for (int i = 0; i < 3; ++i) {
    const auto entry = capture.next(kEventTimeoutMs);
    ASSERT_TRUE(entry) << capture.error();
    EXPECT_EQ(hex(entry->crc), hex(first_crc))
        << "frame " << entry->frame << " of " << mode.name << " on " << card_->path;
  }
  // After a flip the CRC turns to the second picture's and stays. The entries
  // vkms queued before it still show the first: on a loaded machine the guest
  // reads them late, so the turn may come dozens of entries on.
  FlipEvents events;
  ASSERT_TRUE(flip_to(*second, events));
  const std::uint32_t second_crc = expected_crc(*second);
  int matching = 0;
  for (int i = 0; i < 120 && matching < 3; ++i) {
    const auto entry = capture.next(kEventTimeoutMs);
    ASSERT_TRUE(entry) << capture.error();
    if (entry->crc == second_crc) {
      ++matching;
    } else {
      EXPECT_EQ(matching, 0) << "frame " << entry->frame << " went back from the second picture";
      EXPECT_EQ(hex(entry->crc), hex(first_crc)) << "frame " << entry->frame << " is neither picture";
    }
  }
  EXPECT_EQ(matching, 3) << "the CRC of the flipped-to picture never came three times";
}

}  // namespace
}  // namespace facet::board

// QuadratureDecoder: a rotary encoder's two lines (A, B) to detents.
// Platform-free and pure, so that bounces and missed edges are tested from
// synthetic sequences. The lines' logical levels (after active-low) step
// through the Gray code 00 -> 10 -> 11 -> 01 -> 00 (A leading) when turned
// clockwise, the reverse anticlockwise. A change of one level is a quarter
// step forward or back; a detent is counted when the encoder comes to rest with
// more than half of a detent's quarter steps one way. Bounce on one contact
// steps back and forth and nets nothing. A change of both levels at once is an
// invalid transition (an edge was missed, or two were read out of order): the
// state follows the lines and nothing is counted, so a missed edge may lose a
// detent but never counts one the wrong way.
#pragma once

#include <cstdint>

namespace facet::gpio {

enum class EncoderStep : std::uint8_t {
  full = 0,  // one detent a full Gray cycle: the encoder rests at 00 only
  half,      // one detent a half cycle: the encoder rests at 00 and at 11
};

class QuadratureDecoder {
 public:
  explicit QuadratureDecoder(EncoderStep step = EncoderStep::full) : step_(step) {}

  // The lines' levels now (after a request, or a resync); clears the quarter steps counted.
  void reset(bool a, bool b);
  // Both lines' levels now: the detents completed, +1 clockwise, -1
  // anticlockwise, 0 for none. The same state again counts nothing.
  std::int32_t sample(bool a, bool b);
  // Line A (0) or B (1) changed to `level`, the other one as it was: sample()
  // with that. A level a line already has (its opposite edge was missed) is
  // counted as invalid and changes nothing.
  std::int32_t edge(int line, bool level);

  std::uint8_t state() const { return state_; }       // A << 1 | B
  std::uint32_t invalid() const { return invalid_; }  // transitions dropped since construction

 private:
  bool at_rest() const;
  std::int32_t detent_at_rest();

  EncoderStep step_;
  std::uint8_t state_ = 0;
  std::int32_t quarters_ = 0;  // quarter steps since the last rest position
  std::uint32_t invalid_ = 0;
};

}  // namespace facet::gpio

// Quadrature decoding by Gray-code position (quadrature_decoder.h).
#include "backends/gpio/quadrature_decoder.h"

#include <array>
#include <cstdlib>

namespace facet::gpio {
namespace {

// The position of a state (A << 1 | B) along the clockwise cycle 00, 10, 11, 01.
constexpr std::array<std::int32_t, 4> cycle_position = {0, 3, 1, 2};

constexpr std::uint8_t state_of(bool a, bool b) { return static_cast<std::uint8_t>((a ? 2 : 0) | (b ? 1 : 0)); }

}  // namespace

void QuadratureDecoder::reset(bool a, bool b) {
  state_ = state_of(a, b);
  quarters_ = 0;
}

bool QuadratureDecoder::at_rest() const { return state_ == 0 || (step_ == EncoderStep::half && state_ == 3); }

std::int32_t QuadratureDecoder::detent_at_rest() {
  const std::int32_t quarters_per_detent = step_ == EncoderStep::full ? 4 : 2;
  std::int32_t detents = 0;
  if (2 * std::abs(quarters_) > quarters_per_detent) detents = quarters_ > 0 ? 1 : -1;
  quarters_ = 0;
  return detents;
}

std::int32_t QuadratureDecoder::sample(bool a, bool b) {
  const std::uint8_t next = state_of(a, b);
  if (next == state_) return 0;
  const std::int32_t delta = (cycle_position[next] - cycle_position[state_] + 4) % 4;
  state_ = next;
  if (delta == 2) {
    ++invalid_;
    return 0;
  }
  quarters_ += delta == 1 ? 1 : -1;
  return at_rest() ? detent_at_rest() : 0;
}

std::int32_t QuadratureDecoder::edge(int line, bool level) {
  const bool a = (state_ & 2) != 0, b = (state_ & 1) != 0;
  if ((line == 0 ? a : b) == level) {
    ++invalid_;
    return 0;
  }
  return line == 0 ? sample(level, b) : sample(a, level);
}

}  // namespace facet::gpio

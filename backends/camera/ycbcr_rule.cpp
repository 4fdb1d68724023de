// The fixed-point factors of the Y'CbCr rule (ycbcr_rule.h), made at compile time.
#include "backends/camera/ycbcr_rule.h"

namespace facet::camera {
namespace {

// round(v * 65536), half away from zero; evaluated by the compiler only.
constexpr std::int32_t fixed16(double v) {
  return v >= 0 ? std::int32_t(v * 65536.0 + 0.5) : -std::int32_t(-v * 65536.0 + 0.5);
}

constexpr YcbcrRule make_rule(double kr, double kb, bool full) {
  const double kg = 1.0 - kr - kb;
  const double y_scale = full ? 1.0 : 255.0 / 219.0, c_scale = full ? 1.0 : 255.0 / 224.0;
  YcbcrRule k;
  k.y_scale = fixed16(y_scale);
  k.y_offset = full ? 0 : 16;
  k.r_cr = fixed16(c_scale * 2.0 * (1.0 - kr));
  k.g_cb = fixed16(c_scale * 2.0 * kb * (1.0 - kb) / kg);
  k.g_cr = fixed16(c_scale * 2.0 * kr * (1.0 - kr) / kg);
  k.b_cb = fixed16(c_scale * 2.0 * (1.0 - kb));
  return k;
}

constexpr YcbcrRule rules[2][2] = {
    {make_rule(0.299, 0.114, false), make_rule(0.299, 0.114, true)},
    {make_rule(0.2126, 0.0722, false), make_rule(0.2126, 0.0722, true)},
};

}  // namespace

YcbcrRule ycbcr_rule(YcbcrEncoding encoding, Quantization quantization) {
  return rules[encoding == YcbcrEncoding::bt709][quantization == Quantization::full];
}

}  // namespace facet::camera

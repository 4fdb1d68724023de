#include "backends/soft/span_interpolation.h"

#include <bit>

namespace facet::soft {
namespace {

// (n / d) 2^16 rounded towards zero, for d > 0, |n| < 2^57, with the quotient
// limited to +-2^33: a depth slope that steep (more than the whole depth range
// per pixel) lets no row cover two pixels, so it is never stepped.
std::int64_t slope_q16(std::int64_t n, std::int64_t d) {
  constexpr std::int64_t limit = std::int64_t(1) << 33;
  const std::int64_t whole = std::clamp<std::int64_t>(n / d, -limit, limit);
  return whole * (std::int64_t(1) << 16) + ((n % d) * (std::int64_t(1) << 16)) / d;  // |n % d| < d < 2^40
}

// The differences of one group's varyings [First, Last); whether any is nonzero.
template <int First, int Last>
bool set_group(const TriangleSetup& t, TriangleInterpolants& ip) {
  std::int64_t differences = 0;
#pragma GCC unroll 8
  for (int i = First; i < Last; ++i) {
    ip.base[i] = t.v[0].screen.varyings[i];
    ip.d1[i] = std::int64_t(t.v[1].screen.varyings[i]) - ip.base[i];
    ip.d2[i] = std::int64_t(t.v[2].screen.varyings[i]) - ip.base[i];
    differences |= ip.d1[i] | ip.d2[i];
  }
  return differences != 0;
}

}  // namespace

TriangleInterpolants setup_interpolants(const TriangleSetup& t, std::uint32_t groups) {
  TriangleInterpolants ip;
  std::int64_t q_max = 0;
  for (int i = 0; i < 3; ++i) {
    ip.q[i] = t.v[i].q;
    q_max = std::max(q_max, ip.q[i]);
  }
  const std::int64_t a1 = t.edge[1].a * subpixel_one, a2 = t.edge[2].a * subpixel_one;
  const std::int64_t a0 = t.edge[0].a * subpixel_one;
  ip.m_step[0] = a1 * ip.q[1];
  ip.m_step[1] = a2 * ip.q[2];
  ip.m_step[2] = a0 * ip.q[0] + ip.m_step[0] + ip.m_step[1];
  // S <= area2 q_max over the triangle.
  ip.shift = std::max(0, int(std::bit_width(std::uint64_t(t.area2 * q_max))) - 31);

  ip.z0 = t.v[0].screen.z;
  ip.dz1 = std::int64_t(t.v[1].screen.z) - ip.z0;
  ip.dz2 = std::int64_t(t.v[2].screen.z) - ip.z0;
  ip.z_step = slope_q16(a1 * ip.dz1 + a2 * ip.dz2, t.area2);  // |a_i| < 2^24, |dz| < 2^32

  // Only the draw's groups; a group varies when any of its differences is nonzero.
  ip.groups = groups;
  ip.varying_groups = 0;
  if ((groups & varyings_color) && set_group<varying_r, varying_b + 1>(t, ip)) ip.varying_groups |= varyings_color;
  if ((groups & varyings_alpha) && set_group<varying_a, varying_a + 1>(t, ip)) ip.varying_groups |= varyings_alpha;
  if ((groups & varyings_texcoord) && set_group<varying_u, varying_v + 1>(t, ip))
    ip.varying_groups |= varyings_texcoord;
  if ((groups & varyings_lighting) && set_group<varying_nx, varying_pz + 1>(t, ip))
    ip.varying_groups |= varyings_lighting;
  return ip;
}

void start_varyings(const TriangleInterpolants& ip, std::int64_t out[max_varyings]) {
  std::fill(out, out + max_varyings, 0);
  for (std::uint32_t rest = ip.groups; rest != 0; rest &= rest - 1) {
    const VaryingRange& range = varying_group_ranges[std::countr_zero(rest)];
    std::copy(ip.base + range.first, ip.base + range.last, out + range.first);
  }
}

}  // namespace facet::soft

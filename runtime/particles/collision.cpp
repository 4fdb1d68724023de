// Collision with a plane (affectors.h): particles are points, so a collision is
// the sign of their distance to the plane (book 6.7: collisions with objects,
// never between particles). Acts after the step's integration.
#include "runtime/particles/affectors.h"

namespace facet {

// A particle found below the plane is put back above it, mirrored by the
// restitution (as if it had bounced at the crossing), its normal velocity
// reversed and scaled by the restitution and its tangential velocity by
// 1 - friction.
void apply(const PlaneCollisionAffector& a, AffectorStep& step) {
  const rvec3 n = to_real(a.normal);
  const real offset = to_real(a.offset);
  const real e = to_real(a.restitution);
  const real keep = real(1) - to_real(a.friction);
  const real zero = real(0);
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) {
    const real depth = dot(n, p.position[i]) - offset;
    if (depth >= zero) continue;
    if (a.kill) {
      p.dead[i] = 1;
      continue;
    }
    p.position[i] -= n * (depth * (real(1) + e));
    const real vn = dot(n, p.velocity[i]);
    if (vn < zero) {
      const rvec3 tangential = p.velocity[i] - n * vn;
      p.velocity[i] = tangential * keep - n * (vn * e);
    }
  }
}

}  // namespace facet

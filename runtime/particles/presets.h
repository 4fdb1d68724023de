// Ready-made particle systems (book 6.7's examples and their usual
// companions), as plain ParticleSystemDesc data: a glTF emitter names one with
// FACET_particle_emitter's "preset" and overrides what it needs
// (docs/PARTICLES.md), and code may start from one the same way.
//
// Every value is SI (metres, seconds, radians, m/s, m/s^2) in the emitter's
// frame, +Y up; seeds are fixed, so a preset runs the same everywhere. All six
// are world-space systems: their affectors' vectors (gravity, wind, the ground
// plane y = 0) are then world vectors, meant for an emitter node that is not
// rotated. The ground plane of fountain and sparks is world y = 0, as is
// snow's, whose node sits where the snow starts (a few metres up).
//
//   fireworks  a burst of 28 particles in random radial directions every 3.5 s,
//              6-9 m/s, life 2-3 s, gravity against strong drag (a shell of
//              3-4.5 m that sinks), fading from bright to a darker colour and
//              alpha 0; additive; capacity 32. Meant for a node high up (the
//              sample's is at 12 m).
//   flame      continuous (100/s) from a small disc, slowly upward, life 1-2 s,
//              white-yellow to orange to transparent red, shrinking, slight
//              turbulence; additive; capacity 256.
//   fountain   continuous (350/s), fast up a narrow cone, gravity, bouncing off
//              the ground (restitution 0.4); alpha-blended light blue;
//              capacity 1024.
//   smoke      slow rising (buoyancy against the wind's drag), growing, fading
//              in then out, grey, wind and turbulence; alpha blend; capacity 256.
//   snow       a 8 m x 8 m box, slow fall (gravity against strong drag),
//              slight turbulence, white, killed at the ground; alpha blend;
//              capacity 1024.
//   sparks     a burst of 40 every 1.5 s plus 30/s, fast, gravity, bouncing with
//              friction, stretched along their velocity; additive orange;
//              capacity 256.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "runtime/scene/particle_desc.h"

namespace facet {

// The preset called `name` (one of particle_preset_names()), or nullopt. Its
// label is the preset's name (a string with static storage).
std::optional<ParticleSystemDesc> particle_preset(std::string_view name);

// "fireworks", "flame", "fountain", "smoke", "snow", "sparks", in that order.
std::span<const std::string_view> particle_preset_names();

}  // namespace facet

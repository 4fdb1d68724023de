// The living particles of one system, structure of arrays (one array a
// property), fixed capacity, allocated once. Particles stay in birth order,
// oldest first: a step compacts the survivors in place, keeping their order
// (book 3.3 deletes by moving the last entry into the hole; keeping order
// instead makes "the oldest" the front and draw order stable), so replacing
// the oldest is dropping the front.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/math/real.h"

namespace facet {

struct ParticlePool {
  std::uint32_t capacity = 0;
  std::uint32_t count = 0;  // living: indices [0, count)

  std::vector<rvec3> position;
  std::vector<rvec3> velocity;
  std::vector<rvec3> acceleration;   // a step's scratch: the force affectors' sum
  std::vector<std::int32_t> age;     // ticks lived
  std::vector<std::int32_t> life;    // ticks it lives, > 0
  std::vector<real> size;            // half width now
  std::vector<real> base_size;       // half width at birth (SizeOverLife scales it)
  std::vector<real> rotation;        // radians
  std::vector<real> spin;            // radians a second
  std::vector<rvec4> color;          // linear rgba now
  std::vector<rvec4> base_color;     // at birth (ColorOverLife multiplies it)
  std::vector<std::uint16_t> frame;  // flipbook frame
  std::vector<std::uint8_t> dead;    // set by an affector during a step; removed at its end

  void allocate(std::uint32_t capacity);
  // Drops the first n (the oldest), keeping the order of the rest.
  void drop_front(std::uint32_t n);
  // Removes the particles marked dead, keeping the order of the rest.
  void remove_dead();
  // The bytes the arrays hold.
  std::size_t bytes() const;

 private:
  void move(std::uint32_t from, std::uint32_t to);
};

}  // namespace facet

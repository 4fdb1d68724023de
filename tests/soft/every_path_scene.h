// A scene that takes every path of the software backend, for the tests that
// must see all of them: the allocation test, and the visibility modes' test of
// identical images. It clips, culls, tests depth, lights by ambient,
// directional, point and spot lights on an emissive material, draws lines
// (clipped by the near plane) and textured points beside the triangles, a quad
// sampled trilinearly from a mipmapped LA88 texture, the quad again
// alpha-blended and additively blended over it (reading the target back), the
// lines redrawn alpha-tested, and a closed sphere drawn double-sided (its back
// faces after its front faces, against a coarse depth buffer).
#pragma once

#include "runtime/backend/backend.h"

namespace facet::test {

class EveryPathScene {
 public:
  // The parts of a frame, in the order draw() draws them.
  enum class Part { ground, lines_and_points, quad, blended, ball };

  // Creates the scene's resources in `backend`, which must outlive it.
  explicit EveryPathScene(Backend& backend);

  // 90-degree camera, four lights.
  const FrameDesc& frame() const { return frame_; }

  // Frame f's draws (the ground moves, flat on odd frames), between the
  // caller's begin_frame and end_frame; after(Part) is called after each part.
  // With opaque_first, the opaque triangles (ground, the quad, the sphere)
  // come first, as a front end orders them; else lines and blending come
  // between them.
  template <class After>
  void draw(int f, After&& after, bool opaque_first = false) {
    DrawDesc d;
    d.mesh = plane;
    d.material = (f % 2) ? flat : gouraud;
    d.model[3][0] = 0.1f * float(f);
    backend_.draw(d);
    after(Part::ground);
    if (opaque_first) draw_opaque_quad_and_ball(d);
    if (lines_and_points_) {
      d.mesh = lines;
      backend_.draw(d);
      d.mesh = points;
      d.material = dot_material;
      backend_.draw(d);
    }
    after(Part::lines_and_points);
    d.mesh = quad;
    if (!opaque_first) {
      d.material = quad_material;
      backend_.draw(d);
      after(Part::quad);
    }
    d.material = alpha_material;
    backend_.draw(d);
    d.material = additive_material;
    backend_.draw(d);
    d.mesh = lines_and_points_ ? lines : quad;  // alpha-tested
    d.material = masked_material;
    backend_.draw(d);
    after(Part::blended);
    if (opaque_first) return;
    d.mesh = ball;
    d.material = ball_material;
    backend_.draw(d);
    after(Part::ball);
  }
  // Without lines and points (the alpha-tested lines become the quad, alpha-tested).
  void leave_out_lines_and_points() { lines_and_points_ = false; }

  void draw(int f, bool opaque_first = false) {
    draw(
        f, [](Part) {}, opaque_first);
  }

 private:
  void draw_opaque_quad_and_ball(DrawDesc d) {
    d.mesh = quad;
    d.material = quad_material;
    backend_.draw(d);
    d.mesh = ball;
    d.material = ball_material;
    backend_.draw(d);
  }

  Backend& backend_;
  FrameDesc frame_;
  bool lines_and_points_ = true;
  MeshHandle plane, lines, points, quad, ball;
  MaterialHandle gouraud, flat, dot_material, quad_material, alpha_material, additive_material, masked_material,
      ball_material;
};

}  // namespace facet::test

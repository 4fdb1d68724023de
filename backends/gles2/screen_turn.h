// How a frame drawn on a screen (a context's default framebuffer, gl_context.h)
// is turned: the default framebuffer's rows go bottom-up (window coordinates,
// ES 2.0 2.12), the logical image's top-down, and a panel may be turned by the
// display's rotation (runtime/backend/rotation.h: logical pixel (x, y) shows
// at (height - 1 - y, x) for 90 degrees clockwise). The turn is made by the
// projection: the clip positions' x and y are mixed before GL sees them, and
// viewport and scissor are the logical rectangles' turned places. So the
// picture is the logical image turned, as copy_rotated turns the software
// backend's.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "runtime/backend/rotation.h"
#include "runtime/backend/target.h"

namespace facet::gles2 {

// The matrix the vertex shaders' clip positions are multiplied by, for a
// shader that then negates y (shader_source.cpp, on_pixel_grid): the identity
// for the offscreen framebuffer, whose row 0 is the image's top row; on a
// screen the turn with y negated first, so that the negation undoes it.
glm::mat4 clip_turn(bool on_screen, Rotation rotation);

// The screen's size for a logical width x height image: swapped for 90 and 270.
std::int32_t screen_width(Rotation rotation, std::int32_t width, std::int32_t height);
std::int32_t screen_height(Rotation rotation, std::int32_t width, std::int32_t height);

// Where logical rectangle r (y down) of a width x height image lies on the
// turned screen, y down.
Rect turned_rect(Rotation rotation, std::int32_t width, std::int32_t height, const Rect& r);
// The same in GL window coordinates (y up), for glViewport and glScissor.
Rect window_rect(Rotation rotation, std::int32_t width, std::int32_t height, const Rect& r);

}  // namespace facet::gles2

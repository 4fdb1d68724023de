// The contract's enums (runtime/backend) as the GL ES 2.0 enums they stand for:
// one table each, so that the draw code names no GL constant for a contract value.
#pragma once

#include <GLES2/gl2.h>

#include "runtime/backend/backend.h"

namespace facet::gles2 {

// The depth test's function (glDepthFunc).
GLenum gl_compare(CompareFunc f);
// The primitive mode of glDrawArrays and glDrawElements.
GLenum gl_mode(PrimitiveTopology t);

}  // namespace facet::gles2

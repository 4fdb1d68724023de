# facet::backend_api: the backend contract, what every renderer implements and
# the front end calls: the types (backend_types.h, handles.h), the Backend
# interface (backend.h), the checks every backend runs (validate.h), pixel
# formats, render targets, owned images, the shared mipmap rule, output
# rotation.
facet_runtime_library(backend NAME backend_api
  SOURCES backend.cpp image.cpp mipmaps.cpp pixel_format.cpp rotation.cpp validate.cpp
  USES facet_math facet_core)
# pixel_format.cpp is per-pixel code: tests/cross checks its object alone.
facet_unity_build(facet_backend_api SKIP pixel_format.cpp)

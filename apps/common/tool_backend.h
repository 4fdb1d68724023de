// The backend a tool's --backend names, and what the tools print about it.
//
// A library of its own (facet_tool_backend), apart from facet_demo, because it
// links facet::gles2 (libEGL, libGLESv2) where the build has it
// (FACET_HAVE_GLES2) and facet_demo must not: tests link facet_demo with
// facet::gles2_osmesa, whose desktop-GL symbols must never meet libGLESv2's in
// one binary (backends/gles2/osmesa_context.h). Only facet-render and
// facet-bench link this.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "backends/soft/soft_backend.h"
#include "runtime/backend/backend.h"
#include "runtime/core/error.h"

namespace facet::apps {

// Whether this build has the backend: "soft" always, "gles2" where it was built
// against EGL and GLESv2.
bool backend_built(std::string_view name);

// The backend by name (tool_options.h's backend_names()). invalid_argument for a
// name that is no backend; backend_unavailable for "gles2" in a build without
// it; device_unavailable, naming the EGL or GL call that failed, where this
// machine has no OpenGL ES 2.0 to give (no EGL display, no driver). `soft`
// configures the software backend (visibility, threads, the band flush); the
// GLES2 backend takes its defaults, on a headless EGL context of its own.
Result<std::unique_ptr<Backend>> create_backend(std::string_view name, const soft::SoftBackendDesc& soft = {});

// The tools' memory_bytes: what the backend holds to render, in bytes.
//   soft:  SoftMemory::total(): its buffers and scratch, not the scene's
//          resources (the target is the caller's).
//   gles2: Gles2Info::gpu_bytes + resource_copy_bytes: the framebuffer, buffers
//          and textures in GL, and the CPU copies kept to upload them again
//          after a lost context. The scene's resources are counted: in GL they
//          are the backend's, held twice.
std::size_t backend_memory_bytes(const Backend& backend);

// The GLES2 backend's Gles2Info as key=value fields (strings quoted) for
// facet-render --stats:
//   context="EGL surfaceless" renderer="llvmpipe (...)" version="OpenGL ES 2.0 Mesa .."
//   extensions="OES_element_index_uint ..." strict=0 max_vertex_attributes=..
//   max_vertex_uniform_vectors=.. max_fragment_uniform_vectors=.. max_varying_vectors=..
//   max_texture_size=.. max_renderbuffer_size=.. programs_built=.. phong_fallbacks=..
//   index_batches_split=.. textures_resized=.. contexts_restored=..
//   state_changes_made=.. state_changes_skipped=.. gpu_bytes=.. resource_copy_bytes=..
// "" for any other backend.
std::string gles2_info_fields(const Backend& backend);

}  // namespace facet::apps

#include "apps/common/tool_backend.h"

#include <cstdio>
#include <string>

#if FACET_HAVE_GLES2
#include "backends/gles2/gles2_backend.h"
#endif

namespace facet::apps {
namespace {

#if FACET_HAVE_GLES2

Result<std::unique_ptr<Backend>> create_gles2() {
  Result<std::unique_ptr<gles2::Gles2Backend>> backend = gles2::Gles2Backend::create();
  if (!backend) return make_error(backend.code(), "backend 'gles2': " + backend.error().message);
  return std::unique_ptr<Backend>(std::move(*backend));
}

const gles2::Gles2Info* gles2_info(const Backend& backend) {
  const auto* gles2 = dynamic_cast<const gles2::Gles2Backend*>(&backend);
  return gles2 ? &gles2->info() : nullptr;
}

// key="value", with the value's own quotes and backslashes escaped.
std::string quoted(const char* key, const std::string& value) {
  std::string text = std::string(key) + "=\"";
  for (char c : value) {
    if (c == '"' || c == '\\') text += '\\';
    text += c;
  }
  return text + '"';
}

std::string limit_fields(const gles2::Gles2Limits& l) {
  char text[256];
  std::snprintf(text, sizeof text,
                "max_vertex_attributes=%u max_vertex_uniform_vectors=%u max_fragment_uniform_vectors=%u "
                "max_varying_vectors=%u max_texture_size=%u max_renderbuffer_size=%u",
                l.vertex_attributes, l.vertex_uniform_vectors, l.fragment_uniform_vectors, l.varying_vectors,
                l.texture_size, l.renderbuffer_size);
  return text;
}

std::string counter_fields(const gles2::Gles2Info& info) {
  using ull = unsigned long long;
  char text[768];
  std::snprintf(text, sizeof text,
                "programs_built=%u phong_fallbacks=%u index_batches_split=%u textures_resized=%u "
                "contexts_restored=%u state_changes_made=%llu state_changes_skipped=%llu gpu_bytes=%zu "
                "resource_copy_bytes=%zu palette_joints=%u joint_batches_split=%u skinned_batches_drawn=%llu "
                "gpu_morphed_draws=%llu cpu_morphed_draws=%llu cpu_deformed_flat_draws=%llu "
                "deformation_scratch_bytes=%zu",
                info.programs_built, info.phong_fallbacks, info.index_batches_split, info.textures_resized,
                info.contexts_restored, ull(info.state_changes_made), ull(info.state_changes_skipped), info.gpu_bytes,
                info.resource_copy_bytes, info.palette_joints, info.joint_batches_split,
                ull(info.skinned_batches_drawn), ull(info.gpu_morphed_draws), ull(info.cpu_morphed_draws),
                ull(info.cpu_deformed_flat_draws), info.deformation_scratch_bytes);
  return text;
}

#else

Result<std::unique_ptr<Backend>> create_gles2() {
  return make_error(ErrorCode::backend_unavailable,
                    "backend 'gles2' is not in this build: it needs EGL and GLESv2 when facet is configured "
                    "(Debian: libegl-dev libgles-dev; FACET_WITH_GLES2)");
}

#endif

}  // namespace

bool backend_built(std::string_view name) { return name == "soft" || (name == "gles2" && FACET_HAVE_GLES2); }

Result<std::unique_ptr<Backend>> create_backend(std::string_view name, const soft::SoftBackendDesc& soft) {
  if (name == "soft") return std::unique_ptr<Backend>(std::make_unique<soft::SoftBackend>(soft));
  if (name == "gles2") return create_gles2();
  return make_error(ErrorCode::invalid_argument, "unknown backend '" + std::string(name) + "' (known: soft, gles2)");
}

std::size_t backend_memory_bytes(const Backend& backend) {
  if (const auto* soft = dynamic_cast<const soft::SoftBackend*>(&backend)) return soft->memory().total();
#if FACET_HAVE_GLES2
  if (const gles2::Gles2Info* info = gles2_info(backend)) return info->gpu_bytes + info->resource_copy_bytes;
#endif
  return 0;
}

std::string gles2_info_fields([[maybe_unused]] const Backend& backend) {
#if FACET_HAVE_GLES2
  const gles2::Gles2Info* info = gles2_info(backend);
  if (!info) return "";
  return quoted("context", info->context) + ' ' + quoted("renderer", info->renderer) + ' ' +
         quoted("version", info->version) + ' ' + quoted("extensions", gles2::extension_names(info->extensions)) +
         " strict=" + (info->strict ? "1 " : "0 ") + limit_fields(info->limits) + ' ' + counter_fields(*info);
#else
  return "";
#endif
}

}  // namespace facet::apps

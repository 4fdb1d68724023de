// Gles2Backend's resources: meshes, textures and materials created, updated
// and destroyed, each uploaded once and kept with its CPU copy, from which a
// lost context's restore uploads it again.
#include <GLES2/gl2.h>

#include <string>
#include <vector>

#include "backends/gles2/backend_state.h"

namespace facet::gles2 {

Status Gles2Backend::State::upload(Gles2Mesh& mesh) {
  UploadOptions options;
  options.uint_indices = caps.has(extension_element_index_uint);
  options.palette_joints = info.palette_joints;
  options.dynamic = mesh.data.dynamic;
  Result<GpuMesh> gpu = upload_mesh(mesh.data, options);
  if (!gpu) return gpu.error();
  mesh.gpu = std::move(*gpu);
  const auto batches = static_cast<std::uint32_t>(mesh.gpu.batches.size());
  if (mesh.gpu.joint_split) info.joint_batches_split += batches;
  else if (batches > 1) info.index_batches_split += batches;
  // The CPU's morphing writes here, sized now so that draws allocate nothing.
  if (mesh.data.morph.mode == MorphMode::cpu)
    mesh.morphed.resize(std::size_t(mesh.gpu.vertex_count) * morphed_floats(mesh.data));
  mesh.morphed_current = false;
  return {};
}

Status Gles2Backend::State::upload_flat(Gles2Mesh& mesh) {
  if (!mesh.has_copy)
    return make_error(
        ErrorCode::unsupported,
        "gles2: mesh '" + mesh.data.label + "' is drawn flat, which needs its copy (Gles2BackendDesc::keep_copies)");
  InterleavedMesh flat = flat_variant(mesh.data);
  UploadOptions options;
  options.uint_indices = true;  // not indexed
  options.dynamic = mesh.deformed_mesh() || mesh.data.dynamic;
  Result<GpuMesh> gpu = upload_mesh(flat, options);
  if (!gpu) return gpu.error();
  mesh.flat = std::move(*gpu);
  mesh.flat_ready = true;
  // A deformed mesh's flat faces are placed again by each draw (deform_flat),
  // a dynamic mesh's by each update (refresh_flat).
  if (options.dynamic) mesh.flat_vertices = std::move(flat.vertices);
  if (mesh.deformed_mesh()) mesh.deformed.resize(std::size_t(mesh.data.vertex_count) * 6);
  return {};
}

Status Gles2Backend::State::upload(Gles2Texture& texture) {
  Result<GpuTexture> gpu = upload_texture(texture.data, caps, desc.max_anisotropy);
  if (!gpu) return gpu.error();
  texture.gpu = *gpu;
  if (texture.gpu.resized) ++info.textures_resized;
  return {};
}

// A lost context took every GL object: upload again what has a copy; what has
// none stays lost (its draws fail, naming it).
Status Gles2Backend::State::restore() {
  shaders.clear(false);
  offscreen.release(false);
  screen_resolve.release(false);
  gl.reset();
  query();
  FirstFailure first;
  meshes.for_each([&](Gles2Mesh& m) {
    m.gpu = GpuMesh{};
    m.flat = GpuMesh{};
    m.flat_ready = false;
    if (m.has_copy) first.keep(upload(m));
  });
  textures.for_each([&](Gles2Texture& t) {
    t.gpu = GpuTexture{};
    if (t.has_copy) first.keep(upload(t));
  });
  generation = context->generation();
  ++info.contexts_restored;
  return first.take();
}

void Gles2Backend::State::update_memory() {
  std::size_t copies = 0, gpu = offscreen.gpu_bytes(), scratch = 0;
  meshes.for_each([&](const Gles2Mesh& m) {
    copies += m.data.vertices.capacity() * sizeof(float) + m.data.indices.capacity() * sizeof(std::uint32_t) +
              m.data.morph.deltas.capacity() * sizeof(float);
    scratch += (m.morphed.capacity() + m.deformed.capacity() + m.flat_vertices.capacity()) * sizeof(float);
    gpu += m.gpu.bytes + m.flat.bytes;
  });
  info.deformation_scratch_bytes = scratch;
  textures.for_each([&](const Gles2Texture& t) {
    copies += t.data.pixels.capacity();
    gpu += t.gpu.bytes;
  });
  info.resource_copy_bytes = copies;
  info.gpu_bytes = gpu;
}

Result<MeshHandle> Gles2Backend::do_create_mesh(const MeshDesc& desc) {
  State& st = *state_;
  Result<InterleavedMesh> data = copy_mesh(desc, st.morph_attributes);
  if (!data) return data.error();
  if (Status s = st.make_current(); !s) return s.error();
  Gles2Mesh mesh;
  mesh.data = std::move(*data);
  mesh.facts = mesh_facts_of(desc);
  mesh.has_normals = desc.normals != nullptr;
  if (Status s = st.upload(mesh); !s) return s.error();
  // Without normals a lit face is always flat: its variant is needed anyway.
  if (!mesh.has_normals && mesh.data.topology == PrimitiveTopology::triangles)
    if (Status s = st.upload_flat(mesh); !s) return s.error();
  // A deformed mesh's CPU paths read its copy; a dynamic mesh's updates write it.
  if (!st.desc.keep_copies && !mesh.deformed_mesh() && !mesh.data.dynamic) {
    std::vector<float>().swap(mesh.data.vertices);  // = {} would keep the capacity
    std::vector<std::uint32_t>().swap(mesh.data.indices);
    mesh.has_copy = false;
  }
  st.gl.reset();  // uploads bound buffers behind the cache
  Result<std::uint32_t> id = st.meshes.insert(std::move(mesh));
  if (!id) return id.error();
  st.update_memory();
  return MeshHandle{*id};
}

void Gles2Backend::do_destroy_mesh(MeshHandle handle) {
  State& st = *state_;
  Gles2Mesh* mesh = st.meshes.get(handle.id);
  if (st.make_current() && st.generation == st.context->generation()) {
    release(mesh->gpu);
    release(mesh->flat);
    st.gl.reset();
  }
  st.meshes.erase(handle.id);
  st.update_memory();
}

// The copy first, then GL: a context lost meanwhile (make_current recreates
// it) has no buffers to send to, and begin_frame uploads the copy again.
Status Gles2Backend::do_update_mesh(MeshHandle handle, const MeshUpdateDesc& update) {
  State& st = *state_;
  Gles2Mesh* mesh = st.meshes.get(handle.id);
  const std::uint32_t n = update.vertex_count;
  if (n == 0 || !(update.positions || update.colors || update.texcoords)) return {};
  if (Status s = st.make_current(); !s) return s;
  write_update(mesh->data, update);
  const FlatRange flat = mesh->flat_ready ? refresh_flat(mesh->data, n, mesh->flat_vertices.data()) : FlatRange{};
  if (st.generation == st.context->generation()) st.upload_update(*mesh, n, flat);
  return {};
}

void Gles2Backend::State::upload_update(Gles2Mesh& mesh, std::uint32_t vertices, const FlatRange& flat) {
  if (!mesh.gpu.vertices) return;  // a restore that failed: its draws say so
  gl.bind_array_buffer(mesh.gpu.vertices);
  info.dynamic_bytes_uploaded += upload_vertices(mesh.data, mesh.gpu, vertices);
  if (flat.end == flat.first) return;
  const std::size_t stride = std::size_t(flat_vertex_layout.stride);
  gl.bind_array_buffer(mesh.flat.vertices);
  const std::size_t bytes = std::size_t(flat.end - flat.first) * stride * sizeof(float);
  glBufferSubData(GL_ARRAY_BUFFER, GLintptr(std::size_t(flat.first) * stride * sizeof(float)), GLsizeiptr(bytes),
                  mesh.flat_vertices.data() + std::size_t(flat.first) * stride);
  info.dynamic_bytes_uploaded += bytes;
}

Result<TextureHandle> Gles2Backend::do_create_texture(const TextureDesc& desc) {
  State& st = *state_;
  Result<TextureData> data = copy_texture(desc);
  if (!data) return data.error();
  if (Status s = st.make_current(); !s) return s.error();
  Gles2Texture texture;
  texture.facts = texture_facts_of(desc);
  texture.data = std::move(*data);
  if (Status s = st.upload(texture); !s) return s.error();
  if (!st.desc.keep_copies) {
    std::vector<std::uint8_t>().swap(texture.data.pixels);
    texture.has_copy = false;
  }
  st.gl.reset();
  Result<std::uint32_t> id = st.textures.insert(std::move(texture));
  if (!id) return id.error();
  st.update_memory();
  return TextureHandle{*id};
}

void Gles2Backend::do_destroy_texture(TextureHandle handle) {
  State& st = *state_;
  Gles2Texture* texture = st.textures.get(handle.id);
  if (st.make_current() && st.generation == st.context->generation()) {
    release(texture->gpu);
    st.gl.reset();
  }
  st.textures.erase(handle.id);
  st.update_memory();
}

Status Gles2Backend::do_update_texture(TextureHandle handle, const TextureUpdateDesc& update) {
  State& st = *state_;
  if (Status s = st.make_current(); !s) return s;
  Gles2Texture& texture = *st.textures.get(handle.id);
  const bool live = st.generation == st.context->generation();
  Status s = update_texels(texture.data, live ? texture.gpu : GpuTexture{}, update);
  st.gl.reset();
  return s;
}

Result<MaterialHandle> Gles2Backend::do_create_material(const MaterialDesc& desc) {
  Result<std::uint32_t> id = state_->materials.insert(desc);
  if (!id) return id.error();
  return MaterialHandle{*id};
}

void Gles2Backend::do_destroy_material(MaterialHandle material) { state_->materials.erase(material.id); }

}  // namespace facet::gles2

#include "backends/gles2/gles2_mesh.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "backends/gles2/shader_source.h"
#include "runtime/backend/validate.h"

namespace facet::gles2 {
namespace {

constexpr std::uint32_t max_short_vertices = 65536;
// Joints one primitive can reference: 3 vertices of 4 influences.
constexpr std::uint32_t max_primitive_joints = 12;

MorphData morph_of(const MeshDesc& d, std::uint32_t morph_attributes) {
  MorphData m;
  for (std::uint32_t t = 0; t < d.morph_target_count; ++t) {
    m.positions = m.positions || d.morph_targets[t].positions;
    m.normals = m.normals || (d.morph_targets[t].normals && d.normals);
  }
  if (!m.positions && !m.normals) return MorphData{};
  m.targets = d.morph_target_count;
  m.slots = m.targets * (std::uint32_t(m.positions) + std::uint32_t(m.normals));
  m.mode = m.slots <= morph_attributes ? MorphMode::gpu : MorphMode::cpu;
  return m;
}

VertexLayout layout_of(const MeshDesc& d, const MorphData& morph) {
  VertexLayout l;
  std::int32_t next = 3;
  if (d.normals) l.normal = std::exchange(next, next + 3);
  // A dynamic mesh's updates may give colours and texcoords it was created without.
  if (d.colors || d.dynamic) l.color = std::exchange(next, next + 4);
  if (d.texcoords || d.dynamic) l.texcoord = std::exchange(next, next + 2);
  if (d.joints) {
    l.joints = std::exchange(next, next + 4);
    l.weights = std::exchange(next, next + 4);
  }
  if (morph.mode == MorphMode::gpu) {
    l.morph = next;
    l.morph_slots = std::int32_t(morph.slots);
    next += 3 * l.morph_slots;
  }
  l.stride = next;
  return l;
}

void put(float* to, const float* from, std::uint32_t v, int n) {
  if (from) std::copy_n(from + std::size_t(v) * n, n, to);
}

// A weight-0 influence's joint may be anything (validate.h): made 0, so that
// the shader reads a palette entry that exists and adds 0 x it.
void put_skin(const MeshDesc& d, std::uint32_t v, float* joints, float* weights) {
  for (std::uint32_t i = 0; i < 4; ++i) {
    const float w = d.weights[4 * std::size_t(v) + i];
    weights[i] = w;
    joints[i] = w > 0.0f ? float(d.joints[4 * std::size_t(v) + i]) : 0.0f;
  }
}

// Vertex v's displacements, in morph_slot order; a target lacking one displaces by 0.
void put_morph(const MeshDesc& d, const MorphData& m, std::uint32_t v, float* out) {
  for (std::uint32_t t = 0; t < m.targets; ++t)
    for (const bool normal : {false, true}) {
      if (normal ? !m.normals : !m.positions) continue;
      const float* from = normal ? d.morph_targets[t].normals : d.morph_targets[t].positions;
      float* to = out + 3 * morph_slot(t, normal, m.positions, m.normals);
      if (from) put(to, from, v, 3);
      else std::fill_n(to, 3, 0.0f);
    }
}

const float* vertex_of(const InterleavedMesh& d, std::uint32_t v) {
  return &d.vertices[std::size_t(v) * d.layout.stride];
}

std::uint32_t index_at(const InterleavedMesh& d, std::uint32_t i) { return d.indices.empty() ? i : d.indices[i]; }

std::uint32_t index_count_of(const InterleavedMesh& d) {
  return d.indices.empty() ? d.vertex_count : static_cast<std::uint32_t>(d.indices.size());
}

// The shader's palette for batches of at most `most` joints: a power of two
// (at least 4), so that meshes of about the same size share programs, within
// the palette's limit.
std::uint32_t palette_size_for(std::uint32_t most, std::uint32_t limit) {
  std::uint32_t size = 4;
  while (size < most) size *= 2;
  return std::min(size, std::max(limit, most));
}

// Batches of whole primitives, each addressing at most 65536 vertices of its
// own and, where split for its joints, referencing at most max_joints joints:
// `remap` takes a mesh vertex to its place in the batch, `joint_remap` a mesh
// joint to its place in the batch's palette.
struct Splitter {
  const InterleavedMesh& data;
  std::uint32_t per_primitive;
  std::uint32_t max_joints;  // 0: not split for joints
  bool keep_sources;         // record GpuMesh::source_vertices
  std::vector<std::int32_t> remap;
  std::vector<std::uint32_t> batch_vertices;  // mesh vertices of the batch, in batch order
  std::vector<std::int32_t> joint_remap;
  std::vector<std::uint16_t> batch_joints;  // mesh joints of the batch's palette, in palette order
};

// The joints of the primitive at index i that the batch lacks, each once.
std::uint32_t fresh_joints(const Splitter& s, std::uint32_t i, std::uint16_t* fresh) {
  const VertexLayout& l = s.data.layout;
  std::uint32_t n = 0;
  for (std::uint32_t k = 0; k < s.per_primitive; ++k) {
    const float* vertex = vertex_of(s.data, index_at(s.data, i + k));
    for (std::int32_t j = 0; j < 4; ++j) {
      if (!(vertex[l.weights + j] > 0.0f)) continue;
      const auto joint = static_cast<std::uint16_t>(vertex[l.joints + j]);
      if (s.joint_remap[joint] < 0 && std::find(fresh, fresh + n, joint) == fresh + n) fresh[n++] = joint;
    }
  }
  return n;
}

// Whether the primitive at index i fits the batch; if so, it joins it.
bool add_primitive(Splitter& s, std::uint32_t i, std::vector<std::uint16_t>& indices) {
  std::uint32_t fresh = 0;
  for (std::uint32_t k = 0; k < s.per_primitive; ++k) fresh += s.remap[index_at(s.data, i + k)] < 0 ? 1u : 0u;
  std::uint16_t joints[max_primitive_joints];
  const std::uint32_t new_joints = s.max_joints ? fresh_joints(s, i, joints) : 0;
  if (s.batch_vertices.size() + fresh > max_short_vertices) return false;
  if (s.max_joints && s.batch_joints.size() + new_joints > s.max_joints) return false;
  for (std::uint32_t k = 0; k < s.per_primitive; ++k) {
    const std::uint32_t v = index_at(s.data, i + k);
    if (s.remap[v] < 0) {
      s.remap[v] = static_cast<std::int32_t>(s.batch_vertices.size());
      s.batch_vertices.push_back(v);
    }
    indices.push_back(static_cast<std::uint16_t>(s.remap[v]));
  }
  for (std::uint32_t j = 0; j < new_joints; ++j) {
    s.joint_remap[joints[j]] = static_cast<std::int32_t>(s.batch_joints.size());
    s.batch_joints.push_back(joints[j]);
  }
  return true;
}

// Copies the batch's vertices, their joints renumbered into its palette, and
// closes the batch.
void close_batch(Splitter& s, IndexBatch& batch, std::vector<float>& vertices, GpuMesh& gpu) {
  const VertexLayout& l = s.data.layout;
  const std::size_t stride = std::size_t(l.stride);
  for (std::uint32_t v : s.batch_vertices) {
    const std::size_t at = vertices.size();
    vertices.insert(vertices.end(), s.data.vertices.begin() + std::ptrdiff_t(v * stride),
                    s.data.vertices.begin() + std::ptrdiff_t((v + 1) * stride));
    for (std::int32_t j = 0; s.max_joints && j < 4; ++j) {
      float& joint = vertices[at + std::size_t(l.joints + j)];
      const bool weighted = vertices[at + std::size_t(l.weights + j)] > 0.0f;
      joint = weighted ? float(s.joint_remap[static_cast<std::uint16_t>(joint)]) : 0.0f;
    }
    if (s.keep_sources) gpu.source_vertices.push_back(v);
    s.remap[v] = -1;
  }
  s.batch_vertices.clear();
  if (s.max_joints) {
    if (s.batch_joints.empty()) s.batch_joints.push_back(0);  // weights all 0: any joint, times 0
    batch.palette_first = static_cast<std::uint32_t>(gpu.palette.size());
    batch.palette_count = static_cast<std::uint32_t>(s.batch_joints.size());
    gpu.palette.insert(gpu.palette.end(), s.batch_joints.begin(), s.batch_joints.end());
    for (std::uint16_t joint : s.batch_joints) s.joint_remap[joint] = -1;
    s.batch_joints.clear();
  }
}

// Appends the batch starting at index `first`, growing as long as it fits;
// its vertices to `vertices`, its 16-bit indices to `indices`.
IndexBatch split_batch(Splitter& s, std::uint32_t first, std::vector<float>& vertices,
                       std::vector<std::uint16_t>& indices, GpuMesh& gpu) {
  IndexBatch batch;
  batch.first = first;
  batch.vertex_base = static_cast<std::uint32_t>(vertices.size() / std::size_t(s.data.layout.stride));
  batch.index_offset_bytes = static_cast<std::uint32_t>(indices.size() * sizeof(std::uint16_t));
  std::uint32_t i = first;
  const std::uint32_t end = index_count_of(s.data);
  while (i < end && add_primitive(s, i, indices)) i += s.per_primitive;
  batch.count = i - first;
  close_batch(s, batch, vertices, gpu);
  return batch;
}

GLuint make_buffer(GLenum target, const void* bytes, std::size_t size, GLenum usage = GL_STATIC_DRAW) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(size), bytes, usage);
  return buffer;
}

Status check_upload(const InterleavedMesh& data) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return {};
  return make_error(error == GL_OUT_OF_MEMORY ? ErrorCode::out_of_memory : ErrorCode::device_unavailable,
                    "gles2: uploading mesh '" + data.label + "' failed (GL error " + std::to_string(error) + ")");
}

// One vertex buffer as the copy holds it; indices as they are, or narrowed.
void upload_whole(const InterleavedMesh& data, GLenum usage, GpuMesh& gpu) {
  const auto index_count = static_cast<std::uint32_t>(data.indices.size());
  gpu.vertices = make_buffer(GL_ARRAY_BUFFER, data.vertices.data(), data.vertices.size() * sizeof(float), usage);
  gpu.bytes = data.vertices.size() * sizeof(float);
  gpu.vertex_count = data.vertex_count;
  if (data.indices.empty()) return;
  gpu.batches.push_back({0, index_count, 0, 0, 0, data.joint_count});
  if (data.vertex_count > max_short_vertices) {
    gpu.index_type = GL_UNSIGNED_INT;
    gpu.indices = make_buffer(GL_ELEMENT_ARRAY_BUFFER, data.indices.data(), index_count * sizeof(std::uint32_t));
    gpu.bytes += index_count * sizeof(std::uint32_t);
  } else {
    const std::vector<std::uint16_t> narrow(data.indices.begin(), data.indices.end());
    gpu.index_type = GL_UNSIGNED_SHORT;
    gpu.indices = make_buffer(GL_ELEMENT_ARRAY_BUFFER, narrow.data(), index_count * sizeof(std::uint16_t));
    gpu.bytes += index_count * sizeof(std::uint16_t);
  }
}

// Batches of their own vertices and 16-bit indices (see Splitter).
void upload_split(const InterleavedMesh& data, std::uint32_t max_joints, GLenum usage, GpuMesh& gpu) {
  Splitter s{data,
             indices_per_primitive(data.topology),
             max_joints,
             data.morph.mode == MorphMode::cpu || data.dynamic,
             std::vector<std::int32_t>(data.vertex_count, -1),
             {},
             std::vector<std::int32_t>(max_joints ? data.joint_count : 0, -1),
             {}};
  std::vector<float> vertices;
  std::vector<std::uint16_t> indices;
  for (std::uint32_t first = 0, end = index_count_of(data); first < end;) {
    gpu.batches.push_back(split_batch(s, first, vertices, indices, gpu));
    if (!max_joints) gpu.batches.back().palette_count = data.joint_count;  // the whole palette
    first += gpu.batches.back().count;
  }
  gpu.joint_split = max_joints > 0;
  gpu.index_type = GL_UNSIGNED_SHORT;
  gpu.vertex_count = static_cast<std::uint32_t>(vertices.size() / std::size_t(data.layout.stride));
  gpu.vertices = make_buffer(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(float), usage);
  gpu.indices = make_buffer(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * sizeof(std::uint16_t));
  gpu.bytes = vertices.size() * sizeof(float) + indices.size() * sizeof(std::uint16_t);
}

// The palette of a mesh not split for its joints: all of them, in order.
void whole_palette(const InterleavedMesh& data, GpuMesh& gpu) {
  gpu.palette.resize(data.joint_count);
  for (std::uint32_t j = 0; j < data.joint_count; ++j) gpu.palette[j] = static_cast<std::uint16_t>(j);
}

}  // namespace

Result<InterleavedMesh> copy_mesh(const MeshDesc& d, std::uint32_t morph_attributes) {
  InterleavedMesh m;
  m.morph = morph_of(d, morph_attributes);
  m.layout = layout_of(d, m.morph);
  m.vertex_count = d.vertex_count;
  m.topology = d.topology;
  m.label = d.label ? d.label : "(unnamed)";
  m.joint_count = d.joints ? d.joint_count : 0;
  m.dynamic = d.dynamic;
  const VertexLayout& l = m.layout;
  try {
    m.vertices.resize(std::size_t(d.vertex_count) * std::size_t(l.stride));
    if (m.morph.mode == MorphMode::cpu) m.morph.deltas.resize(std::size_t(d.vertex_count) * m.morph.slots * 3);
    for (std::uint32_t v = 0; v < d.vertex_count; ++v) {
      float* out = &m.vertices[std::size_t(v) * std::size_t(l.stride)];
      put(out, d.positions, v, 3);
      if (d.normals) put(out + l.normal, d.normals, v, 3);
      if (d.colors) put(out + l.color, d.colors, v, 4);
      else if (l.color >= 0) std::fill_n(out + l.color, 4, 1.0f);  // a dynamic mesh's colours start white
      if (d.texcoords) put(out + l.texcoord, d.texcoords, v, 2);
      if (d.joints) put_skin(d, v, out + l.joints, out + l.weights);
      if (m.morph.mode == MorphMode::gpu) put_morph(d, m.morph, v, out + l.morph);
      if (m.morph.mode == MorphMode::cpu) put_morph(d, m.morph, v, &m.morph.deltas[std::size_t(v) * m.morph.slots * 3]);
    }
    if (d.indices16) m.indices.assign(d.indices16, d.indices16 + d.index_count);
    if (d.indices32) m.indices.assign(d.indices32, d.indices32 + d.index_count);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::out_of_memory, "gles2: no memory to copy mesh '" + m.label + "'");
  }
  return m;
}

Result<GpuMesh> upload_mesh(const InterleavedMesh& data, const UploadOptions& options) {
  const bool joint_split = data.joint_count > options.palette_joints;
  if (joint_split && options.palette_joints < max_primitive_joints)
    return make_error(ErrorCode::unsupported,
                      "gles2: mesh '" + data.label + "' has " + std::to_string(data.joint_count) +
                          " joints and the vertex uniforms hold " + std::to_string(options.palette_joints) +
                          ", too few for a primitive's " + std::to_string(max_primitive_joints));
  GpuMesh gpu;
  const GLenum usage = options.dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW;
  const bool whole = data.indices.empty() || options.uint_indices || data.vertex_count <= max_short_vertices;
  if (!joint_split && whole) upload_whole(data, usage, gpu);
  else upload_split(data, joint_split ? options.palette_joints : 0, usage, gpu);
  if (data.joint_count > 0) {
    if (!joint_split) whole_palette(data, gpu);
    std::uint32_t most = joint_split ? 0 : data.joint_count;
    for (const IndexBatch& b : gpu.batches) most = std::max(most, b.palette_count);
    gpu.palette_size = palette_size_for(most, options.palette_joints);
  }
  if (data.morph.mode == MorphMode::cpu) {
    const std::size_t bytes = std::size_t(gpu.vertex_count) * morphed_floats(data) * sizeof(float);
    gpu.morphed = make_buffer(GL_ARRAY_BUFFER, nullptr, bytes, GL_DYNAMIC_DRAW);
    gpu.bytes += bytes;
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  if (Status s = check_upload(data); !s) {
    release(gpu);
    return s.error();
  }
  return gpu;
}

std::uint32_t morphed_floats(const InterleavedMesh& data) { return data.layout.normal >= 0 ? 6u : 3u; }

const float* morph_delta(const InterleavedMesh& data, std::uint32_t v, std::uint32_t t, bool normal) {
  const MorphData& m = data.morph;
  if (m.mode == MorphMode::none || (normal ? !m.normals : !m.positions)) return nullptr;
  const std::uint32_t slot = morph_slot(t, normal, m.positions, m.normals);
  if (m.mode == MorphMode::gpu) return vertex_of(data, v) + data.layout.morph + 3 * slot;
  return &m.deltas[(std::size_t(v) * m.slots + slot) * 3];
}

namespace {

// The face normal of triangle (a, b, c), unit or zero, in object space.
void face_normal(const float* a, const float* b, const float* c, float* n) {
  const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const float w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const float x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
  const float length = std::sqrt(x * x + y * y + z * z);
  const float s = length > 0.0f ? 1.0f / length : 0.0f;
  n[0] = x * s;
  n[1] = y * s;
  n[2] = z * s;
}

// Primitive `first` (of `per` indices) placed from xyz positions and normals
// (null: none) `stride` floats apart: each vertex's position, the primitive's
// normal (triangles: the face normal) and its first vertex's position as the
// light position.
void place_primitive(const InterleavedMesh& d, std::uint32_t first, std::uint32_t per, const float* positions,
                     const float* normals, std::size_t stride, float* flat_vertices) {
  const auto position = [&](std::uint32_t i) { return positions + std::size_t(index_at(d, i)) * stride; };
  float normal[3] = {0, 0, 0};
  if (d.topology == PrimitiveTopology::triangles)
    face_normal(position(first), position(first + 1), position(first + 2), normal);
  else if (normals) std::copy_n(normals + std::size_t(index_at(d, first)) * stride, 3, normal);
  for (std::uint32_t k = 0; k < per; ++k) {
    float* out = flat_vertices + std::size_t(first + k) * std::size_t(flat_vertex_layout.stride);
    std::copy_n(position(first + k), 3, out);
    std::copy_n(normal, 3, out + 3);
    std::copy_n(position(first), 3, out + 12);
  }
}

// Primitive `first`'s colours, its first vertex's (white without), and each
// vertex's own texcoords.
void colour_primitive(const InterleavedMesh& d, std::uint32_t first, std::uint32_t per, float* flat_vertices) {
  const float* provoking = vertex_of(d, index_at(d, first));
  for (std::uint32_t k = 0; k < per; ++k) {
    const float* v = vertex_of(d, index_at(d, first + k));
    float* out = flat_vertices + std::size_t(first + k) * std::size_t(flat_vertex_layout.stride);
    if (d.layout.color >= 0) std::copy_n(provoking + d.layout.color, 4, out + 6);
    else std::fill_n(out + 6, 4, 1.0f);
    if (d.layout.texcoord >= 0) std::copy_n(v + d.layout.texcoord, 2, out + 10);
  }
}

const float* normals_of(const InterleavedMesh& d) {
  return d.layout.normal >= 0 ? d.vertices.data() + d.layout.normal : nullptr;
}

}  // namespace

void place_flat(const InterleavedMesh& d, const float* positions, const float* normals, std::size_t stride,
                float* flat_vertices) {
  const std::uint32_t count = index_count_of(d);
  const std::uint32_t per = indices_per_primitive(d.topology);
  for (std::uint32_t first = 0; first + per <= count; first += per)
    place_primitive(d, first, per, positions, normals, stride, flat_vertices);
}

InterleavedMesh flat_variant(const InterleavedMesh& d) {
  InterleavedMesh f;
  f.label = d.label;
  f.topology = d.topology;
  f.layout = flat_vertex_layout;
  const std::uint32_t count = index_count_of(d);
  const std::uint32_t per = indices_per_primitive(d.topology);
  f.vertex_count = count;
  f.vertices.assign(std::size_t(count) * std::size_t(flat_vertex_layout.stride), 0.0f);
  for (std::uint32_t first = 0; first + per <= count; first += per) colour_primitive(d, first, per, f.vertices.data());
  place_flat(d, d.vertices.data(), normals_of(d), std::size_t(d.layout.stride), f.vertices.data());
  return f;
}

void write_update(InterleavedMesh& data, const MeshUpdateDesc& u) {
  const VertexLayout& l = data.layout;
  for (std::uint32_t v = 0; v < u.vertex_count; ++v) {
    float* out = &data.vertices[std::size_t(v) * std::size_t(l.stride)];
    put(out + l.position, u.positions, v, 3);
    put(out + l.color, u.colors, v, 4);
    put(out + l.texcoord, u.texcoords, v, 2);
  }
}

std::size_t upload_vertices(const InterleavedMesh& data, const GpuMesh& gpu, std::uint32_t vertices) {
  const std::size_t vertex_bytes = std::size_t(data.layout.stride) * sizeof(float);
  const auto send = [&](std::uint32_t to, std::uint32_t from, std::uint32_t n) {
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(to * vertex_bytes), GLsizeiptr(n * vertex_bytes), vertex_of(data, from));
    return n * vertex_bytes;
  };
  if (gpu.source_vertices.empty()) return vertices ? send(0, 0, vertices) : 0;
  const std::vector<std::uint32_t>& source = gpu.source_vertices;
  std::size_t sent = 0;
  for (std::uint32_t i = 0; i < source.size();) {
    if (source[i] >= vertices) {
      ++i;
      continue;
    }
    std::uint32_t end = i + 1;
    while (end < source.size() && source[end] == source[end - 1] + 1 && source[end] < vertices) ++end;
    sent += send(i, source[i], end - i);
    i = end;
  }
  return sent;
}

FlatRange refresh_flat(const InterleavedMesh& d, std::uint32_t vertices, float* flat_vertices) {
  const std::uint32_t count = index_count_of(d);
  const std::uint32_t per = indices_per_primitive(d.topology);
  FlatRange range{count, 0};
  for (std::uint32_t first = 0; first + per <= count; first += per) {
    bool uses = false;
    for (std::uint32_t k = 0; k < per; ++k) uses = uses || index_at(d, first + k) < vertices;
    if (!uses) continue;
    colour_primitive(d, first, per, flat_vertices);
    place_primitive(d, first, per, d.vertices.data(), normals_of(d), std::size_t(d.layout.stride), flat_vertices);
    range.first = std::min(range.first, first);
    range.end = first + per;
  }
  return range.end > range.first ? range : FlatRange{};
}

void release(GpuMesh& mesh) {
  if (mesh.vertices) glDeleteBuffers(1, &mesh.vertices);
  if (mesh.indices) glDeleteBuffers(1, &mesh.indices);
  if (mesh.morphed) glDeleteBuffers(1, &mesh.morphed);
  mesh = GpuMesh{};
}

}  // namespace facet::gles2

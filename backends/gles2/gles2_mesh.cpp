#include "backends/gles2/gles2_mesh.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "runtime/render/validate.h"

namespace facet::gles2 {
namespace {

constexpr std::uint32_t max_short_vertices = 65536;

VertexLayout layout_of(const MeshDesc& d) {
  VertexLayout l;
  std::int32_t next = 3;
  if (d.normals) l.normal = std::exchange(next, next + 3);
  if (d.colors) l.color = std::exchange(next, next + 4);
  if (d.texcoords) l.texcoord = std::exchange(next, next + 2);
  l.stride = next;
  return l;
}

void put(float* to, const float* from, std::uint32_t v, int n) {
  if (from) std::copy_n(from + std::size_t(v) * n, n, to);
}

// Batches of whole primitives, each addressing at most 65536 vertices of its
// own: `remap` takes a mesh vertex to its place in the batch.
struct Splitter {
  const MeshData& data;
  std::uint32_t per_primitive;
  std::vector<std::int32_t> remap;
  std::vector<std::uint32_t> batch_vertices;  // mesh vertices of the batch, in batch order
};

// Appends the batch starting at index `first`, growing as long as its vertices
// fit; its vertices to `vertices`, its 16-bit indices to `indices`.
IndexBatch split_batch(Splitter& s, std::uint32_t first, std::vector<float>& vertices,
                       std::vector<std::uint16_t>& indices) {
  IndexBatch batch;
  batch.first = first;
  batch.vertex_base = static_cast<std::uint32_t>(vertices.size() / std::size_t(s.data.layout.stride));
  batch.index_offset_bytes = static_cast<std::uint32_t>(indices.size() * sizeof(std::uint16_t));
  std::uint32_t i = first;
  const std::uint32_t end = static_cast<std::uint32_t>(s.data.indices.size());
  while (i < end) {
    std::uint32_t fresh = 0;
    for (std::uint32_t k = 0; k < s.per_primitive; ++k) fresh += s.remap[s.data.indices[i + k]] < 0 ? 1u : 0u;
    if (s.batch_vertices.size() + fresh > max_short_vertices) break;
    for (std::uint32_t k = 0; k < s.per_primitive; ++k) {
      const std::uint32_t v = s.data.indices[i + k];
      if (s.remap[v] < 0) {
        s.remap[v] = static_cast<std::int32_t>(s.batch_vertices.size());
        s.batch_vertices.push_back(v);
      }
      indices.push_back(static_cast<std::uint16_t>(s.remap[v]));
    }
    i += s.per_primitive;
  }
  batch.count = i - first;
  const std::size_t stride = std::size_t(s.data.layout.stride);
  for (std::uint32_t v : s.batch_vertices) {
    vertices.insert(vertices.end(), s.data.vertices.begin() + std::ptrdiff_t(v * stride),
                    s.data.vertices.begin() + std::ptrdiff_t((v + 1) * stride));
    s.remap[v] = -1;
  }
  s.batch_vertices.clear();
  return batch;
}

GLuint make_buffer(GLenum target, const void* bytes, std::size_t size) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(size), bytes, GL_STATIC_DRAW);
  return buffer;
}

Status check_upload(const MeshData& data) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return {};
  return make_error(error == GL_OUT_OF_MEMORY ? ErrorCode::out_of_memory : ErrorCode::device_unavailable,
                    "gles2: uploading mesh '" + data.label + "' failed (GL error " + std::to_string(error) + ")");
}

}  // namespace

Result<MeshData> copy_mesh(const MeshDesc& d) {
  if (Status s = validate_mesh_desc(d); !s) return s.error();
  MeshData m;
  m.layout = layout_of(d);
  m.vertex_count = d.vertex_count;
  m.topology = d.topology;
  m.label = d.label ? d.label : "(unnamed)";
  try {
    m.vertices.resize(std::size_t(d.vertex_count) * std::size_t(m.layout.stride));
    for (std::uint32_t v = 0; v < d.vertex_count; ++v) {
      float* out = &m.vertices[std::size_t(v) * std::size_t(m.layout.stride)];
      put(out, d.positions, v, 3);
      if (d.normals) put(out + m.layout.normal, d.normals, v, 3);
      if (d.colors) put(out + m.layout.color, d.colors, v, 4);
      if (d.texcoords) put(out + m.layout.texcoord, d.texcoords, v, 2);
    }
    if (d.indices16) m.indices.assign(d.indices16, d.indices16 + d.index_count);
    if (d.indices32) m.indices.assign(d.indices32, d.indices32 + d.index_count);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::out_of_memory, "gles2: no memory to copy mesh '" + m.label + "'");
  }
  return m;
}

Result<GpuMesh> upload_mesh(const MeshData& data, bool uint_indices) {
  GpuMesh gpu;
  const auto index_count = static_cast<std::uint32_t>(data.indices.size());
  if (data.indices.empty() || uint_indices || data.vertex_count <= max_short_vertices) {
    gpu.vertices = make_buffer(GL_ARRAY_BUFFER, data.vertices.data(), data.vertices.size() * sizeof(float));
    gpu.bytes = data.vertices.size() * sizeof(float);
    if (!data.indices.empty()) {
      gpu.batches.push_back({0, index_count, 0, 0});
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
  } else {
    Splitter s{data, indices_per_primitive(data.topology), std::vector<std::int32_t>(data.vertex_count, -1), {}};
    std::vector<float> vertices;
    std::vector<std::uint16_t> indices;
    for (std::uint32_t first = 0; first < index_count;) {
      gpu.batches.push_back(split_batch(s, first, vertices, indices));
      first += gpu.batches.back().count;
    }
    gpu.index_type = GL_UNSIGNED_SHORT;
    gpu.vertices = make_buffer(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(float));
    gpu.indices = make_buffer(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * sizeof(std::uint16_t));
    gpu.bytes = vertices.size() * sizeof(float) + indices.size() * sizeof(std::uint16_t);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  if (Status s = check_upload(data); !s) {
    release(gpu);
    return s.error();
  }
  return gpu;
}

namespace {

const float* vertex_of(const MeshData& d, std::uint32_t v) { return &d.vertices[std::size_t(v) * d.layout.stride]; }

std::uint32_t index_at(const MeshData& d, std::uint32_t i) { return d.indices.empty() ? i : d.indices[i]; }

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

}  // namespace

MeshData flat_variant(const MeshData& d) {
  MeshData f;
  f.label = d.label;
  f.topology = d.topology;
  f.layout = flat_vertex_layout;
  const std::uint32_t count = d.indices.empty() ? d.vertex_count : static_cast<std::uint32_t>(d.indices.size());
  const std::uint32_t per = indices_per_primitive(d.topology);
  f.vertex_count = count;
  const std::size_t stride = std::size_t(flat_vertex_layout.stride);
  f.vertices.assign(std::size_t(count) * stride, 0.0f);
  for (std::uint32_t first = 0; first + per <= count; first += per) {
    const float* provoking = vertex_of(d, index_at(d, first));
    float normal[3] = {0, 0, 0};
    if (d.topology == PrimitiveTopology::triangles)
      face_normal(provoking, vertex_of(d, index_at(d, first + 1)), vertex_of(d, index_at(d, first + 2)), normal);
    else if (d.layout.normal >= 0)
      std::copy_n(provoking + d.layout.normal, 3, normal);
    for (std::uint32_t k = 0; k < per; ++k) {
      const float* v = vertex_of(d, index_at(d, first + k));
      float* out = &f.vertices[std::size_t(first + k) * stride];
      std::copy_n(v, 3, out);
      std::copy_n(normal, 3, out + 3);
      if (d.layout.color >= 0)
        std::copy_n(provoking + d.layout.color, 4, out + 6);
      else
        std::fill_n(out + 6, 4, 1.0f);
      if (d.layout.texcoord >= 0) std::copy_n(v + d.layout.texcoord, 2, out + 10);
      std::copy_n(provoking, 3, out + 12);
    }
  }
  return f;
}

void release(GpuMesh& mesh) {
  if (mesh.vertices) glDeleteBuffers(1, &mesh.vertices);
  if (mesh.indices) glDeleteBuffers(1, &mesh.indices);
  mesh = GpuMesh{};
}

}  // namespace facet::gles2

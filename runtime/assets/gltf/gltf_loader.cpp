// The glTF import, step by step: read the file (gltf_files.cpp), check a GLB
// container (gltf_glb.cpp), let tinygltf parse it with facet's file and image
// callbacks, then check and convert the document object by object (gltf_*.cpp)
// and finish the scene (hierarchy, world transforms, validation, memory).
#include "runtime/assets/gltf/gltf_loader.h"

#include <new>
#include <sstream>
#include <string>
#include <string_view>

#include "runtime/assets/gltf/gltf_document.h"
#include "runtime/assets/gltf/gltf_files.h"
#include "runtime/assets/gltf/gltf_glb.h"
#include "runtime/assets/gltf/gltf_images.h"
#include "runtime/assets/gltf/gltf_import.h"
#include "runtime/assets/gltf/gltf_json_depth.h"
#include "runtime/assets/validate_scene.h"
#include "runtime/scene/hierarchy.h"

namespace facet {
namespace {

using namespace gltf;

// What parsing costs beyond the text: the JSON document tinygltf builds and
// throws away, and the buffers it decodes from data URIs. Estimated, not measured
// per file.
constexpr std::uint64_t json_document_factor = 4;

// The directory part of `path`, without trailing slashes ("/" for the root).
std::string directory_of(const std::string& path) {
  std::size_t end = path.find_last_of('/');
  if (end == std::string::npos) return ".";
  while (end > 0 && path[end - 1] == '/') --end;
  return end == 0 ? "/" : path.substr(0, end);
}

// tinygltf calls image 3 "image[3]": "/images/3", the JSON pointer facet's own
// messages use.
std::string with_pointers(const std::string& text) {
  static constexpr std::string_view named = "image[";
  std::string out;
  std::size_t at = 0;
  for (std::size_t found; (found = text.find(named, at)) != std::string::npos;) {
    std::size_t end = found + named.size();
    while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
    const bool index = end > found + named.size() && end < text.size() && text[end] == ']';
    out += text.substr(at, found - at);
    out += index ? "/images/" + text.substr(found + named.size(), end - found - named.size())
                 : text.substr(found, end - found);
    at = index ? end + 1 : end;
  }
  return out + text.substr(at);
}

// tinygltf's lines, each naming the file. Its "File not found" and "Failed to
// load external 'uri'" are left out: every external file goes through
// check_external first, whose refusal (also among the warnings) says why the
// file was not read, which may be another reason, and the image step says which
// image has a placeholder.
bool is_redundant(const std::string& line) {
  return line.rfind("File not found", 0) == 0 || line.rfind("Failed to load external 'uri'", 0) == 0;
}

void add_lines(std::vector<std::string>& to, const std::string& file, const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && !is_redundant(line)) to.push_back(file + ": " + with_pointers(line));
}

// The JSON text: the whole file, or a GLB's first chunk (check_glb_container has
// made sure it is there).
std::pair<const std::uint8_t*, std::size_t> json_text(const std::uint8_t* data, std::size_t size) {
  if (!is_glb(data, size)) return {data, size};
  const std::size_t length =
      std::size_t(data[12]) | std::size_t(data[13]) << 8 | std::size_t(data[14]) << 16 | std::size_t(data[15]) << 24;
  return {data + 20, length};
}

// tinygltf's parse, with facet's callbacks, as a Status.
Status parse(tinygltf::Model& model, const std::uint8_t* data, std::size_t size, const std::string& file,
             FileAccess& access, ImageDecoder& images, std::vector<std::string>& warnings) {
  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks(file_callbacks(access));
  parser.SetImageLoader(&decode_image, &images);
  images.model = &model;
  std::string err, warn;
  bool ok = false;
  try {
    ok = is_glb(data, size)
             ? parser.LoadBinaryFromMemory(&model, &err, &warn, data, static_cast<unsigned int>(size), access.base_dir)
             : parser.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                          static_cast<unsigned int>(size), access.base_dir);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::out_of_memory, file + ": out of memory while parsing");
  } catch (const std::exception& e) {
    return make_error(ErrorCode::bad_format, file + ": " + e.what());
  }
  if (images.over_budget) return images.budget_error;
  if (!ok) {
    if (access.refused) return access.refusal;
    std::string why = err.empty() ? warn : err;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    return make_error(ErrorCode::bad_format, file + ": " + (why.empty() ? "not a glTF 2.0 file" : with_pointers(why)));
  }
  add_lines(warnings, file, warn);
  add_lines(warnings, file, err);  // tinygltf may report errors it recovered from
  for (const std::string& refusal : access.refusals) warnings.push_back(refusal);
  return {};
}

// After check_buffer_views, which load() runs before the images are trusted.
Status convert(ImportContext& ctx) {
  using Step = Status (*)(ImportContext&);
  const Step steps[] = {
      [](ImportContext& c) { return check_accessors(c); },
      &import_samplers_textures,
      &import_materials,
      &import_meshes,
      &import_cameras_lights,
      &import_nodes_scenes,
      &import_skins,
      &import_animations,
      &import_particle_emitters,
  };
  for (Step step : steps)
    if (Status s = step(ctx); !s) return s;
  return {};
}

std::uint64_t vertex_bytes_of(const MeshData& d) {
  std::uint64_t floats =
      d.positions.size() + d.normals.size() + d.colors.size() + d.texcoords.size() + d.weights.size();
  for (const MorphTargetData& t : d.morph_targets) floats += t.positions.size() + t.normals.size();
  return floats * sizeof(float) + d.joints.size() * sizeof(std::uint16_t);
}

std::uint64_t animation_bytes_of(const Scene& scene) {
  std::uint64_t bytes = 0;
  for (const AnimationClip& clip : scene.animations)
    for (const AnimationSampler& s : clip.samplers)
      bytes += s.times.size() * sizeof(Ticks) + s.values.size() * sizeof(float);
  for (const SceneSkin& skin : scene.skins) bytes += skin.inverse_bind_matrices.size() * sizeof(glm::mat4);
  return bytes;
}

SceneMemory memory_of(const Scene& scene) {
  SceneMemory m;
  for (const SceneMesh& mesh : scene.meshes)
    for (const ScenePrimitive& p : mesh.primitives) {
      m.vertex_bytes += vertex_bytes_of(p.data);
      m.index_bytes += p.data.indices16.size() * 2 + p.data.indices32.size() * 4;
    }
  for (const SceneImage& image : scene.images) m.texture_bytes += image.pixels.size();
  m.animation_bytes = animation_bytes_of(scene);
  return m;
}

Status finish_scene(const std::string& file, LoadedScene& out) {
  auto prefixed = [&](const Status& s) { return make_error(s.code(), file + ": " + s.message()); };
  if (Status s = link_node_hierarchy(out.scene); !s) return prefixed(s);
  if (Status s = validate_scene(out.scene); !s) return prefixed(s);
  update_world_transforms(out.scene);
  out.memory = memory_of(out.scene);
  return {};
}

Status check_options(const GltfLoadOptions& options) {
  if (options.textures.max_size < 1 || options.textures.max_size > 8192)
    return make_error(ErrorCode::invalid_argument, "texture policy: max_size must be in 1..8192");
  if (options.textures.storage != TextureFormat::rgba8 && options.textures.storage != TextureFormat::rgb565)
    return make_error(ErrorCode::invalid_argument, "texture policy: storage must be rgba8 or rgb565");
  return {};
}

Result<LoadedScene> load(const std::uint8_t* data, std::size_t size, const std::string& file,
                         const std::string& base_dir, const GltfLoadOptions& options, MemoryBudget& budget) {
  if (Status s = check_options(options); !s) return s.error();
  if (size > 0xFFFFFFFFu) return make_error(ErrorCode::budget_exceeded, file + ": larger than 4 GiB");
  if (is_glb(data, size))
    if (Status s = check_glb_container(data, size, file); !s) return s.error();
  const auto [json, json_size] = json_text(data, size);
  if (Status s = check_json_depth(json, json_size, file); !s) return s.error();
  if (Status s = budget.charge(json_size * json_document_factor, file + " (parsing)"); !s) return s.error();
  if (is_glb(data, size))
    if (Status s = budget.charge(size, file + " (BIN chunk)"); !s) return s.error();

  LoadedScene out;
  const BinChunk bin{is_glb(data, size), is_glb(data, size) ? glb_bin_chunk_size(data, size) : 0};
  Result<DocumentFixups> fixups = check_document(json, json_size, bin, file, out.warnings);
  if (!fixups) return fixups.error();
  if (!fixups->rewritten_json.empty()) {
    data = fixups->rewritten_json.data();
    size = fixups->rewritten_json.size();
  }
  tinygltf::Model model;
  FileAccess access{base_dir, file, &budget, {}, false, {}};
  ImageDecoder images;
  images.file = file;
  images.policy = options.textures;
  images.budget = &budget;
  if (!options.decode_unsampled_images) images.sampled = std::move(fixups->sampled_images);
  if (Status s = parse(model, data, size, file, access, images, out.warnings); !s) return s.error();
  for (const auto& zeros : fixups->zero_buffers)
    if (Status s = budget.charge(zeros.byte_length, file + ": /buffers/" + std::to_string(zeros.buffer)); !s)
      return s.error();
  restore_fixups(*fixups, model);

  ImportContext ctx{model,
                    file,
                    options,
                    budget,
                    out,
                    {},
                    std::vector<bool>(model.buffers.size(), false),
                    std::move(fixups->kept_channels),
                    json,
                    json_size};
  for (const auto& zeros : fixups->zero_buffers) ctx.zero_filled[zeros.buffer] = true;
  if (Status s = check_buffer_views(ctx); !s) return s.error();  // before the images' buffer views are trusted
  out.scene.images = finish_images(images, model.images.size());
  out.warnings.insert(out.warnings.end(), images.warnings.begin(), images.warnings.end());
  if (Status s = convert(ctx); !s) return s.error();
  if (Status s = finish_scene(file, out); !s) return s.error();
  out.peak_load_bytes = budget.peak();
  return out;
}

}  // namespace

const std::vector<std::string>& supported_gltf_extensions() {
  static const std::vector<std::string> names = {"KHR_materials_unlit", "KHR_texture_transform",
                                                 "KHR_mesh_quantization", "KHR_lights_punctual",
                                                 "FACET_particle_emitter"};
  return names;
}

Result<LoadedScene> load_gltf(const std::string& path, const GltfLoadOptions& options) {
  MemoryBudget budget(options.memory_budget_bytes);
  Result<std::vector<std::uint8_t>> bytes = read_regular_file(path, budget);
  if (!bytes) return bytes.error();
  // Messages name the file as the caller did; URIs resolve beside it.
  return load(bytes->data(), bytes->size(), path, directory_of(path), options, budget);
}

Result<LoadedScene> load_gltf_from_memory(const std::uint8_t* data, std::size_t size, const std::string& name,
                                          const std::string& base_dir, const GltfLoadOptions& options) {
  MemoryBudget budget(options.memory_budget_bytes);
  if (Status s = budget.charge(size, name); !s) return s.error();
  return load(data, size, name, base_dir, options, budget);
}

}  // namespace facet

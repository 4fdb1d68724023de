// The render front end on the null backend, which records every DrawDesc: shared
// meshes uploaded once, frustum culling of world-space bounds, the documented draw
// order, and resources released.
#include "runtime/render/front_end.h"

#include <gtest/gtest.h>

#include <vector>

#include "backends/null/null_backend.h"
#include "runtime/math/transform.h"
#include "runtime/scene/hierarchy.h"
#include "tests/scene/scene_builders.h"

namespace facet {
namespace {

using test::add_material;
using test::add_mesh;
using test::add_node;

// A camera at the origin looking down -Z, 90 degrees, square: at distance d the
// view spans [-d, d] in x and y.
FrameDesc frame_at_origin() {
  FrameDesc frame;
  frame.camera.projection = math::perspective(1.5707963f, 1.0f, 0.1f, 100.0f);
  return frame;
}

class FrontEndTest : public ::testing::Test {
 protected:
  FrontEndTest() : pixels(8 * 8) { target.color = {pixels.data(), 0, 8, 8, PixelFormat::argb8888}; }

  // Links and updates the scene, uploads scene 0 and renders one frame.
  void render(Scene& scene) {
    ASSERT_TRUE(link_node_hierarchy(scene).ok());
    update_world_transforms(scene);
    ASSERT_TRUE(front.upload(scene, 0).ok());
    ASSERT_TRUE(front.render(target, frame_at_origin()).ok());
  }

  // The translation of each recorded draw, in draw order.
  std::vector<glm::vec3> drawn_positions() const {
    std::vector<glm::vec3> positions;
    for (const DrawDesc& d : backend.recorded_draws()) positions.push_back(glm::vec3(d.model[3]));
    return positions;
  }

  null::NullBackend backend;
  RenderFrontEnd front{backend};
  std::vector<std::uint32_t> pixels;
  RenderTarget target;
};

TEST_F(FrontEndTest, AMeshSharedByTwoNodesIsUploadedOnceAndDrawnTwice) {
  Scene scene;
  const std::uint32_t mesh = add_mesh(scene, {scene_no_index});
  scene.scenes.push_back({"", {add_node(scene, {-1, 0, -5}, mesh), add_node(scene, {1, 0, -5}, mesh)}});
  render(scene);
  EXPECT_EQ(backend.live_meshes(), 1u);
  ASSERT_EQ(backend.recorded_draws().size(), 2u);
  for (const DrawDesc& d : backend.recorded_draws()) {
    EXPECT_EQ(d.mesh, front.primitive_mesh(mesh, 0));
    EXPECT_EQ(d.material, front.material(scene_no_index));
    EXPECT_EQ(d.first_index, 0u);
    EXPECT_EQ(d.index_count, 0u);
  }
  EXPECT_EQ(drawn_positions(), (std::vector<glm::vec3>{{-1, 0, -5}, {1, 0, -5}}));
}

TEST_F(FrontEndTest, ChildrenAreDrawnWithTheirWorldMatrix) {
  Scene scene;
  const std::uint32_t mesh = add_mesh(scene, {scene_no_index});
  const std::uint32_t parent = add_node(scene, {0, 0, -5});
  scene.nodes[parent].rotation = glm::quat(0, 0, 0, 1);          // half a turn about Z
  const std::uint32_t child = add_node(scene, {2, 1, 0}, mesh);  // grows scene.nodes: before indexing it
  scene.nodes[parent].children = {child};
  scene.scenes.push_back({"", {parent}});
  render(scene);
  ASSERT_EQ(backend.recorded_draws().size(), 1u);
  EXPECT_EQ(backend.recorded_draws()[0].model,
            glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, -1, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(-2, -1, -5, 1)));
}

TEST_F(FrontEndTest, PrimitivesOutsideTheFrustumAreCulledAndStraddlingOnesDrawn) {
  Scene scene;
  const std::uint32_t mesh = add_mesh(scene, {scene_no_index});
  scene.scenes.push_back({"",
                          {
                              add_node(scene, {0, 0, -5}, mesh),     // in view
                              add_node(scene, {0, 0, 5}, mesh),      // behind the camera
                              add_node(scene, {20, 0, -5}, mesh),    // right of the view
                              add_node(scene, {0, -20, -5}, mesh),   // below it
                              add_node(scene, {5, 0, -5}, mesh),     // centred on the right plane
                              add_node(scene, {0, 0, -0.1f}, mesh),  // across the near plane
                          }});
  render(scene);
  EXPECT_EQ(drawn_positions(), (std::vector<glm::vec3>{{0, 0, -0.1f}, {0, 0, -5}, {5, 0, -5}}));
  EXPECT_EQ(front.stats().candidates, 6u);
  EXPECT_EQ(front.stats().culled, 3u);
  EXPECT_EQ(front.stats().drawn, 3u);
}

TEST_F(FrontEndTest, CullingUsesWorldBoundsAfterTheParentsTransform) {
  Scene scene;
  const std::uint32_t mesh = add_mesh(scene, {scene_no_index});
  const std::uint32_t parent = add_node(scene, {0, 0, 0});
  scene.nodes[parent].rotation = glm::quat(0, 0, 1, 0);           // half a turn about Y: local +Z is world -Z
  const std::uint32_t behind = add_node(scene, {0, 0, 5}, mesh);  // grows scene.nodes: before indexing it
  const std::uint32_t ahead = add_node(scene, {0, 0, -5}, mesh);
  scene.nodes[parent].children = {behind, ahead};
  scene.scenes.push_back({"", {parent}});
  render(scene);
  EXPECT_EQ(drawn_positions(), (std::vector<glm::vec3>{{0, 0, -5}}));
}

TEST_F(FrontEndTest, OpaqueAndMaskNearToFarThenBlendFarToNear) {
  Scene scene;
  const std::uint32_t opaque = add_mesh(scene, {add_material(scene, AlphaMode::opaque)});
  const std::uint32_t mask = add_mesh(scene, {add_material(scene, AlphaMode::mask)});
  const std::uint32_t blend = add_mesh(scene, {add_material(scene, AlphaMode::blend)});
  scene.scenes.push_back({"",
                          {
                              add_node(scene, {0, 0, -4}, blend),
                              add_node(scene, {0, 0, -9}, opaque),
                              add_node(scene, {0, 0, -2}, blend),
                              add_node(scene, {0, 0, -3}, opaque),
                              add_node(scene, {0, 0, -8}, blend),
                              add_node(scene, {0, 0, -6}, mask),
                          }});
  render(scene);
  EXPECT_EQ(drawn_positions(), (std::vector<glm::vec3>{
                                   {0, 0, -3},
                                   {0, 0, -6},
                                   {0, 0, -9},  // opaque and mask, near to far
                                   {0, 0, -8},
                                   {0, 0, -4},
                                   {0, 0, -2},  // blend, far to near
                               }));
  const std::vector<DrawDesc>& draws = backend.recorded_draws();
  EXPECT_EQ(draws[1].material, front.material(1));
  EXPECT_EQ(draws[3].material, front.material(2));
}

TEST_F(FrontEndTest, EqualDepthsKeepDepthFirstNodeOrderThenPrimitiveOrder) {
  Scene scene;
  const std::uint32_t opaque = add_material(scene, AlphaMode::opaque);
  const std::uint32_t blend = add_material(scene, AlphaMode::blend);
  const std::uint32_t single = add_mesh(scene, {opaque});
  const std::uint32_t pair = add_mesh(scene, {opaque, opaque});
  const std::uint32_t mixed = add_mesh(scene, {blend, opaque, blend});
  // Every box's centre is at view depth 5. Tree: 0 { 1 { 3 }, 2 }, then root 4.
  const std::uint32_t n0 = add_node(scene, {0, 0, -5}, single);
  const std::uint32_t n1 = add_node(scene, {1, 0, 0}, pair);
  const std::uint32_t n2 = add_node(scene, {2, 0, 0}, mixed);
  const std::uint32_t n3 = add_node(scene, {0.5f, 0, 0}, single);
  const std::uint32_t n4 = add_node(scene, {-1, 0, -5}, mixed);
  scene.nodes[n0].children = {n1, n2};
  scene.nodes[n1].children = {n3};
  scene.scenes.push_back({"", {n0, n4}});
  render(scene);

  std::vector<std::pair<float, MeshHandle>> expected = {
      {0.0f, front.primitive_mesh(single, 0)}, {1.0f, front.primitive_mesh(pair, 0)},
      {1.0f, front.primitive_mesh(pair, 1)},   {1.5f, front.primitive_mesh(single, 0)},
      {2.0f, front.primitive_mesh(mixed, 1)},  {-1.0f, front.primitive_mesh(mixed, 1)},  // opaque
      {2.0f, front.primitive_mesh(mixed, 0)},  {2.0f, front.primitive_mesh(mixed, 2)},
      {-1.0f, front.primitive_mesh(mixed, 0)}, {-1.0f, front.primitive_mesh(mixed, 2)},  // blend
  };
  std::vector<std::pair<float, MeshHandle>> drawn;
  for (const DrawDesc& d : backend.recorded_draws()) drawn.push_back({d.model[3].x, d.mesh});
  EXPECT_EQ(drawn, expected);
}

TEST_F(FrontEndTest, OnlyTheChosenScenesNodesAreDrawn) {
  Scene scene;
  const std::uint32_t mesh = add_mesh(scene, {scene_no_index});
  scene.scenes.push_back({"first", {add_node(scene, {0, 0, -5}, mesh)}});
  scene.scenes.push_back({"second", {add_node(scene, {1, 0, -5}, mesh), add_node(scene, {2, 0, -5}, mesh)}});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  ASSERT_TRUE(front.upload(scene, 1).ok());
  EXPECT_EQ(front.draw_capacity(), 2u);
  ASSERT_TRUE(front.render(target, frame_at_origin()).ok());
  EXPECT_EQ(drawn_positions(), (std::vector<glm::vec3>{{1, 0, -5}, {2, 0, -5}}));
}

TEST_F(FrontEndTest, AlphaModesBecomeTheAlphaTestAndBlending) {
  Scene scene;
  const std::uint32_t opaque = add_material(scene, AlphaMode::opaque);
  const std::uint32_t mask = add_material(scene, AlphaMode::mask);
  const std::uint32_t blend = add_material(scene, AlphaMode::blend);
  scene.materials[mask].alpha_cutoff = 0.25f;
  scene.materials[opaque].alpha_cutoff = 0.75f;  // ignored outside MASK
  scene.scenes.push_back({"", {add_node(scene, {0, 0, -5}, add_mesh(scene, {opaque}))}});
  render(scene);
  const MaterialDesc* o = backend.material_desc(front.material(opaque));
  const MaterialDesc* m = backend.material_desc(front.material(mask));
  const MaterialDesc* b = backend.material_desc(front.material(blend));
  ASSERT_TRUE(o && m && b);
  EXPECT_EQ(o->blend, BlendMode::opaque);
  EXPECT_EQ(o->alpha_cutoff, 0.0f);
  EXPECT_TRUE(o->depth_write);
  EXPECT_EQ(m->blend, BlendMode::opaque);
  EXPECT_EQ(m->alpha_cutoff, 0.25f);
  EXPECT_TRUE(m->depth_write);
  EXPECT_EQ(b->blend, BlendMode::alpha);
  EXPECT_EQ(b->alpha_cutoff, 0.0f);
  EXPECT_FALSE(b->depth_write);
}

// front_end.cpp's mapping: diffuse stays the base colour, specular is
// mix(0.04, base, metallic) x (1 - roughness)^2, shininess 2 / roughness^4 - 2.
TEST_F(FrontEndTest, MetallicRoughnessBecomesABlinnPhongHighlight) {
  Scene scene;
  const std::uint32_t fallback = add_material(scene, AlphaMode::opaque);  // glTF defaults: metallic 1, roughness 1
  const std::uint32_t metal = add_material(scene, AlphaMode::opaque);
  const std::uint32_t plastic = add_material(scene, AlphaMode::opaque);
  scene.materials[metal].base_color = {0.8f, 0.4f, 0.2f, 1};
  scene.materials[metal].roughness = 0.5f;  // (1 - 0.5)^2 = 1/4; alpha^2 = 1/16: shininess 30
  scene.materials[metal].double_sided = true;
  scene.materials[plastic].base_color = {0.5f, 0.5f, 0.5f, 1};
  scene.materials[plastic].metallic = 0.0f;
  scene.materials[plastic].roughness = 0.0f;  // F0 0.04 in full, as sharp as the backend allows
  scene.scenes.push_back({"", {add_node(scene, {0, 0, -5}, add_mesh(scene, {fallback}))}});
  render(scene);
  const MaterialDesc* f = backend.material_desc(front.material(fallback));
  const MaterialDesc* m = backend.material_desc(front.material(metal));
  const MaterialDesc* p = backend.material_desc(front.material(plastic));
  ASSERT_TRUE(f && m && p);
  EXPECT_EQ(f->specular, glm::vec3(0.0f)) << "rough by default: today's pictures";
  EXPECT_EQ(f->base_color, glm::vec4(1.0f)) << "a metal is not darkened";
  EXPECT_FALSE(f->two_sided_lighting);
  EXPECT_EQ(m->base_color, glm::vec4(0.8f, 0.4f, 0.2f, 1.0f));
  EXPECT_FLOAT_EQ(m->specular.r, 0.2f);
  EXPECT_FLOAT_EQ(m->specular.g, 0.1f);
  EXPECT_FLOAT_EQ(m->specular.b, 0.05f);
  EXPECT_FLOAT_EQ(m->shininess, 30.0f);
  EXPECT_TRUE(m->two_sided_lighting);
  EXPECT_EQ(m->cull, CullMode::none);
  EXPECT_FLOAT_EQ(p->specular.r, 0.04f);
  EXPECT_FLOAT_EQ(p->specular.b, 0.04f);
  EXPECT_GE(p->shininess, 2048.0f);
}

TEST_F(FrontEndTest, MaterialsAndImagesAreUploadedAndReleased) {
  Scene scene;
  scene.images.push_back({"checker", 2, 1, TextureFormat::rgba8, {255, 0, 0, 255, 0, 255, 0, 255}});
  scene.textures.push_back({0, scene_no_index});
  const std::uint32_t textured = add_material(scene, AlphaMode::opaque);
  scene.materials[textured].base_color_texture = 0;
  scene.scenes.push_back({"", {add_node(scene, {0, 0, -5}, add_mesh(scene, {textured, scene_no_index}))}});
  render(scene);
  EXPECT_EQ(backend.live_meshes(), 2u);
  EXPECT_EQ(backend.live_textures(), 1u);
  EXPECT_EQ(backend.live_materials(), 2u);  // the scene's and the default
  front.release();
  EXPECT_EQ(backend.live_meshes(), 0u);
  EXPECT_EQ(backend.live_textures(), 0u);
  EXPECT_EQ(backend.live_materials(), 0u);
}

TEST_F(FrontEndTest, TheDestructorReleasesEverything) {
  Scene scene;
  scene.scenes.push_back({"", {add_node(scene, {0, 0, -5}, add_mesh(scene, {scene_no_index}))}});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  {
    RenderFrontEnd scoped(backend);
    ASSERT_TRUE(scoped.upload(scene, 0).ok());
    EXPECT_EQ(backend.live_meshes(), 1u);
  }
  EXPECT_EQ(backend.live_meshes(), 0u);
  EXPECT_EQ(backend.live_materials(), 0u);
}

TEST_F(FrontEndTest, UploadRefusesAMissingSceneAndAnInvalidOne) {
  Scene scene;
  scene.scenes.push_back({"", {add_node(scene, {0, 0, -5}, 4)}});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  const Status missing = front.upload(scene, 1);
  EXPECT_EQ(missing.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(missing.message(), "front end: scene 1 is not one of the 1 scenes");
  const Status invalid = front.upload(scene, 0);
  EXPECT_EQ(invalid.code(), ErrorCode::bad_format);
  EXPECT_EQ(invalid.message(), "node 0: mesh 4 is not a mesh");
  EXPECT_EQ(backend.live_materials(), 0u);
}

TEST_F(FrontEndTest, ABackendFailureReleasesWhatWasUploaded) {
  null::NullBackend small({.max_meshes = 1});
  RenderFrontEnd limited(small);
  Scene scene;
  scene.scenes.push_back({"", {add_node(scene, {0, 0, -5}, add_mesh(scene, {scene_no_index, scene_no_index}))}});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  const Status s = limited.upload(scene, 0);
  EXPECT_EQ(s.code(), ErrorCode::pool_full);
  EXPECT_EQ(s.message(), "mesh 0 primitive 1: handle pool is full");
  EXPECT_EQ(small.live_meshes(), 0u);
  EXPECT_EQ(small.live_materials(), 0u);
}

}  // namespace
}  // namespace facet

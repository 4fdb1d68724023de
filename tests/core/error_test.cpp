// Errors, contract checks, handle pools and the null backend's contract.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "backends/null/null_backend.h"
#include "runtime/core/check.h"
#include "runtime/core/error.h"
#include "runtime/core/handle_pool.h"

namespace facet {
namespace {

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void throwing_handler(const char*, const char* message, const char*, int) { throw CheckFailure(message); }

class ThrowingChecks : public ::testing::Test {
 protected:
  void SetUp() override { previous_ = set_check_handler(throwing_handler); }
  void TearDown() override { set_check_handler(previous_); }
  CheckHandler previous_ = nullptr;
};

TEST(Error, StatusCarriesCodeAndMessage) {
  Status ok;
  EXPECT_TRUE(ok.ok());
  Status bad = make_error(ErrorCode::file_not_found, "cannot open 'x.gltf'");
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.code(), ErrorCode::file_not_found);
  EXPECT_EQ(bad.message(), "cannot open 'x.gltf'");
  EXPECT_STREQ(error_code_name(bad.code()), "file_not_found");
}

TEST(Error, ResultHoldsValueOrError) {
  Result<int> value = 42;
  ASSERT_TRUE(value.ok());
  EXPECT_EQ(*value, 42);
  Result<int> error = make_error(ErrorCode::out_of_range, "too big");
  EXPECT_FALSE(error.ok());
  EXPECT_EQ(error.code(), ErrorCode::out_of_range);
  EXPECT_EQ(error.status().message(), "too big");
}

// Reading what a Result does not hold is the caller's bug: FACET_CHECK, not an exception of its own.
TEST_F(ThrowingChecks, TheValueOfAnErrorIsACheckedBug) {
  Result<int> error = make_error(ErrorCode::out_of_range, "too big");
  EXPECT_THROW((void)error.value(), CheckFailure);
  EXPECT_THROW((void)*error, CheckFailure);
  const Result<int> value = 42;
  EXPECT_THROW((void)value.error(), CheckFailure);
  EXPECT_EQ(value.value(), 42);
}

TEST(Error, FirstFailureKeepsTheFirstFailedStatus) {
  FirstFailure first;
  first.keep({});
  EXPECT_FALSE(first.failed());
  first.keep(make_error(ErrorCode::device_unavailable, "context lost"));
  first.keep({});
  first.keep(make_error(ErrorCode::out_of_memory, "later"));
  EXPECT_TRUE(first.failed());
  const Status taken = first.take();
  EXPECT_EQ(taken.code(), ErrorCode::device_unavailable);
  EXPECT_EQ(taken.message(), "context lost");
  EXPECT_FALSE(first.failed()) << "take() starts again";
  EXPECT_TRUE(first.take().ok());
}

TEST(HandlePool, StaleHandlesAreRejected) {
  HandlePool<int> pool(2);
  const std::uint32_t a = *pool.insert(1);
  const std::uint32_t b = *pool.insert(2);
  EXPECT_NE(a, 0u);
  EXPECT_NE(a, b);
  EXPECT_EQ(pool.insert(3).code(), ErrorCode::pool_full);
  EXPECT_TRUE(pool.erase(a));
  EXPECT_FALSE(pool.erase(a));
  EXPECT_EQ(pool.get(a), nullptr);
  const std::uint32_t c = *pool.insert(4);  // reuses a's slot with a new generation
  EXPECT_NE(c, a);
  EXPECT_EQ(pool.get(a), nullptr);
  ASSERT_NE(pool.get(c), nullptr);
  EXPECT_EQ(*pool.get(c), 4);
  EXPECT_EQ(pool.get(0), nullptr);
  EXPECT_EQ(pool.get(0xFFFF), nullptr);
}

const float kTriangle[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};

TEST(NullBackend, RecordsDrawsAndFrames) {
  null::NullBackend backend;
  MeshDesc mesh_desc;
  mesh_desc.positions = kTriangle;
  mesh_desc.vertex_count = 3;
  Result<MeshHandle> mesh = backend.create_mesh(mesh_desc);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  Result<MaterialHandle> material = backend.create_material({});
  ASSERT_TRUE(material.ok());
  std::uint32_t pixel = 0;
  RenderTarget target;
  target.color = {&pixel, 4, 1, 1, PixelFormat::xrgb8888};
  ASSERT_TRUE(backend.begin_frame(target, {}).ok());
  DrawDesc draw;
  draw.mesh = *mesh;
  draw.material = *material;
  backend.draw(draw);
  backend.draw(draw);
  ASSERT_TRUE(backend.end_frame().ok());
  EXPECT_EQ(backend.recorded_draws().size(), 2u);
  EXPECT_EQ(backend.stats().triangles_submitted, 2u);
  EXPECT_EQ(backend.frames_ended(), 1u);
  EXPECT_EQ(pixel, 0u) << "the null backend draws nothing";
  backend.destroy_mesh(*mesh);
  EXPECT_EQ(backend.live_meshes(), 0u);
}

TEST(NullBackend, RefusesBadDescriptorsWithIds) {
  null::NullBackend backend;
  MeshDesc no_positions;
  no_positions.vertex_count = 3;
  EXPECT_EQ(backend.create_mesh(no_positions).code(), ErrorCode::invalid_argument);
  const std::uint16_t bad_indices[] = {0, 1, 7};
  MeshDesc out_of_range;
  out_of_range.positions = kTriangle;
  out_of_range.vertex_count = 3;
  out_of_range.indices16 = bad_indices;
  out_of_range.index_count = 3;
  out_of_range.label = "wing";
  Result<MeshHandle> r = backend.create_mesh(out_of_range);
  EXPECT_EQ(r.code(), ErrorCode::out_of_range);
  EXPECT_NE(r.error().message.find("mesh 'wing'"), std::string::npos) << r.error().message;
  RenderTarget no_pixels;
  EXPECT_EQ(backend.begin_frame(no_pixels, {}).code(), ErrorCode::invalid_argument);
}

TEST_F(ThrowingChecks, DestroyedHandleIsAContractViolation) {
  null::NullBackend backend;
  Result<MaterialHandle> material = backend.create_material({});
  ASSERT_TRUE(material.ok());
  backend.destroy_material(*material);
  EXPECT_THROW(backend.destroy_material(*material), CheckFailure);
}

TEST_F(ThrowingChecks, DrawOutsideAFrameIsAContractViolation) {
  null::NullBackend backend;
  EXPECT_THROW(backend.draw({}), CheckFailure);
}

}  // namespace
}  // namespace facet

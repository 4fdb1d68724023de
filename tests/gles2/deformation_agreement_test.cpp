// Deformation agrees with the software backend: the tube of 200 joints and 4
// morph targets (tube_model.h), posed and morphed, drawn by both backends in
// this process, held to the agreement bar of agreement_test.cpp (at most 1 %
// of pixels with a channel off by more than 24 levels, a PSNR of at least
// 35 dB), Gouraud, flat and Phong, as is and strict: under strict mode the
// GLES2 backend splits the tube into palettes and morphs it on the CPU. Each
// case prints one line
//   deformation agreement <name>: off>24 X.XX % max M psnr P dB
// With FACET_KEEP_AGREEMENT_IMAGES=1 both pictures are written to the working
// directory.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "backends/display/png/png_io.h"
#include "backends/soft/soft_backend.h"
#include "bench/mesa_reference/image_diff.h"
#include "tests/gles2/gles2_fixture.h"
#include "tests/gles2/tube_scene.h"

namespace facet::gles2::test {
namespace {

constexpr int threshold = 24;
constexpr double max_off_percent = 1.0;
constexpr double min_psnr_db = 35.0;

Image must(Result<Image> image) {
  if (!image) throw std::runtime_error(std::string(error_code_name(image.code())) + ": " + image.error().message);
  return std::move(*image);
}

struct AgreementCase {
  const char* name;
  TubeFrame frame;
};

void PrintTo(const AgreementCase& c, std::ostream* out) { *out << c.name; }

class DeformationAgreement : public ::testing::TestWithParam<AgreementCase> {};

TEST_P(DeformationAgreement, AgreesWithTheSoftwareBackend) {
  const AgreementCase& c = GetParam();
  std::unique_ptr<Gles2Backend> gles2 = create_backend_or_skip();
  if (!gles2) return;
  TubeModel tube = make_tube();
  soft::SoftBackend soft;
  const Image expected = must(render_tube(soft, tube, c.frame));
  const Image actual = must(render_tube(*gles2, tube, c.frame));
  const Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(actual, expected, threshold);
  ASSERT_TRUE(diff.ok());
  char line[256];
  std::snprintf(line, sizeof line, "deformation agreement %s%s: off>%d %.2f %% max %d psnr %.2f dB",
                strict_run() ? "strict." : "", c.name, threshold, diff->off_percent(), diff->max_diff, diff->psnr_db);
  std::printf("%s (%u joints a palette, %u batches split, %llu draws morphed on the cpu)\n", line,
              gles2->info().palette_joints, gles2->info().joint_batches_split,
              static_cast<unsigned long long>(gles2->info().cpu_morphed_draws));
  ::testing::Test::RecordProperty("agreement", line);
  EXPECT_LE(diff->off_percent(), max_off_percent) << line;
  EXPECT_GE(diff->psnr_db, min_psnr_db) << line;
  if (env_is_one("FACET_KEEP_AGREEMENT_IMAGES")) {
    const std::string stem = std::string(strict_run() ? "strict." : "") + c.name;
    Image a = actual, e = expected;
    (void)write_png(stem + ".gles2.png", a.surface());
    (void)write_png(stem + ".soft.png", e.surface());
  }
}

const AgreementCase cases[] = {
    {"tube_gouraud", {.shading = Shading::gouraud}},
    {"tube_flat", {.shading = Shading::flat}},
    {"tube_phong", {.shading = Shading::phong}},
    {"tube_unmorphed", {.morphed = false}},
    {"tube_other_pose", {.phase = 2.0f}},
};

INSTANTIATE_TEST_SUITE_P(Gles2, DeformationAgreement, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<AgreementCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace facet::gles2::test

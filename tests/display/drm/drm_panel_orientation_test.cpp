// The panel orientation seam: the connector's "panel orientation" values
// turned into the rotation the DRM display draws with, combined with the
// configured display.rotation, read from a fake property source (vkms lists no
// such property, so the board cannot show one).
#include "backends/display/drm/drm_panel_orientation.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace facet::drm {
namespace {

// A connector's enum properties as a table: what a card would list.
struct FakeProperties {
  std::map<std::string, std::string> values;
  std::uint32_t asked_connector = 0;
  int reads = 0;
};

std::optional<std::string> fake_enum_value(void* user, std::uint32_t connector, const char* name) {
  auto& fake = *static_cast<FakeProperties*>(user);
  fake.asked_connector = connector;
  ++fake.reads;
  const auto found = fake.values.find(name);
  if (found == fake.values.end()) return std::nullopt;
  return found->second;
}

TEST(DrmPanelOrientation, EachKernelValueTurnsTheContentAgainstThePanel) {
  EXPECT_EQ(panel_orientation_rotation("Normal").value(), Rotation::none);
  EXPECT_EQ(panel_orientation_rotation("Upside Down").value(), Rotation::cw180);
  EXPECT_EQ(panel_orientation_rotation("Right Side Up").value(), Rotation::cw90);
  EXPECT_EQ(panel_orientation_rotation("Left Side Up").value(), Rotation::cw270);
  const Result<Rotation> unknown = panel_orientation_rotation("Sideways");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.code(), ErrorCode::unsupported);
  EXPECT_NE(unknown.error().message.find("\"Sideways\""), std::string::npos) << unknown.error().message;
}

TEST(DrmPanelOrientation, RotationsAddModuloAFullTurn) {
  EXPECT_EQ(combine_rotations(Rotation::none, Rotation::cw90), Rotation::cw90);
  EXPECT_EQ(combine_rotations(Rotation::cw90, Rotation::cw180), Rotation::cw270);
  EXPECT_EQ(combine_rotations(Rotation::cw270, Rotation::cw90), Rotation::none);
  EXPECT_EQ(combine_rotations(Rotation::cw270, Rotation::cw270), Rotation::cw180);
}

TEST(DrmPanelOrientation, ThePropertyReadThroughTheSeamCombinesWithTheConfiguredRotation) {
  FakeProperties fake;
  fake.values["panel orientation"] = "Left Side Up";
  const ConnectorProperties properties{fake_enum_value, &fake};
  std::string note;
  const OutputRotation rotation = output_rotation(properties, 31, Rotation::cw180, true, note);
  EXPECT_EQ(fake.asked_connector, 31u);
  EXPECT_EQ(rotation.rotation, Rotation::cw90) << "270 of the panel, then 180 configured";
  EXPECT_EQ(rotation.panel, "Left Side Up");
  EXPECT_TRUE(note.empty()) << note;
}

TEST(DrmPanelOrientation, AConnectorWithoutThePropertyKeepsTheConfiguredRotation) {
  FakeProperties fake;
  fake.values["DPMS"] = "On";
  std::string note;
  const OutputRotation rotation = output_rotation({fake_enum_value, &fake}, 31, Rotation::cw270, true, note);
  EXPECT_EQ(fake.reads, 1);
  EXPECT_EQ(rotation.rotation, Rotation::cw270);
  EXPECT_TRUE(rotation.panel.empty());
}

TEST(DrmPanelOrientation, NotHonouredThePropertyIsNotRead) {
  FakeProperties fake;
  fake.values["panel orientation"] = "Upside Down";
  std::string note;
  const OutputRotation rotation = output_rotation({fake_enum_value, &fake}, 31, Rotation::cw90, false, note);
  EXPECT_EQ(fake.reads, 0);
  EXPECT_EQ(rotation.rotation, Rotation::cw90);
  EXPECT_TRUE(rotation.panel.empty());
}

TEST(DrmPanelOrientation, AnUnknownValueIsIgnoredWithANote) {
  FakeProperties fake;
  fake.values["panel orientation"] = "Diagonal";
  std::string note;
  const OutputRotation rotation = output_rotation({fake_enum_value, &fake}, 31, Rotation::cw90, true, note);
  EXPECT_EQ(rotation.rotation, Rotation::cw90);
  EXPECT_TRUE(rotation.panel.empty());
  EXPECT_NE(note.find("\"Diagonal\""), std::string::npos) << note;
  EXPECT_NE(note.find("ignored"), std::string::npos) << note;
}

}  // namespace
}  // namespace facet::drm

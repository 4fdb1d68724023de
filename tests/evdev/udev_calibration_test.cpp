// LIBINPUT_CALIBRATION_MATRIX from a udev database file
// (backends/input/udev_calibration.h), in a temporary folder.
#include "backends/input/udev_calibration.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace facet::evdev {
namespace {

TEST(UdevCalibration, ParsesSixNumbers) {
  const auto matrix = parse_calibration_matrix("0 -1 1 1 0 0");
  ASSERT_TRUE(matrix);
  EXPECT_EQ(*matrix, (CalibrationMatrix{0, -1, 1, 1, 0, 0}));
  EXPECT_TRUE(parse_calibration_matrix("  1.5 0 -0.25 0 1 0 "));
  EXPECT_FALSE(parse_calibration_matrix("1 0 0 0 1"));
  EXPECT_FALSE(parse_calibration_matrix("1 0 0 0 1 0 0"));
  EXPECT_FALSE(parse_calibration_matrix("1 0 0 0 1 x"));
  EXPECT_FALSE(parse_calibration_matrix("1 0 0 0 1 nan"));
  EXPECT_FALSE(parse_calibration_matrix(""));
}

class UdevDatabase : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("facet-udev-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string write(unsigned int major, unsigned int minor, const std::string& text) {
    const std::string path = udev_database_path(folder_.string(), major, minor);
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path folder_;
};

TEST_F(UdevDatabase, ReadsThePropertyAmongTheOthers) {
  const std::string path = write(13, 66,
                                 "I:123456\nE:ID_INPUT=1\nE:ID_INPUT_TOUCHSCREEN=1\n"
                                 "E:LIBINPUT_CALIBRATION_MATRIX=-1 0 1 0 1 0\nG:seat\n");
  EXPECT_EQ(path, folder_.string() + "/c13:66");
  const auto matrix = udev_calibration(path);
  ASSERT_TRUE(matrix);
  EXPECT_EQ(*matrix, (CalibrationMatrix{-1, 0, 1, 0, 1, 0}));
}

TEST_F(UdevDatabase, NoFileNoPropertyOrABadOneGiveNone) {
  EXPECT_FALSE(udev_calibration(folder_.string() + "/c13:99"));
  EXPECT_FALSE(udev_calibration(write(13, 67, "E:ID_INPUT=1\n")));
  EXPECT_FALSE(udev_calibration(write(13, 68, "E:LIBINPUT_CALIBRATION_MATRIX=1 0 0\n")));
  EXPECT_FALSE(udev_calibration(write(13, 69, std::string(70000, 'x'))));
}

}  // namespace
}  // namespace facet::evdev

// LIBINPUT_CALIBRATION_MATRIX from udev's database (udev_calibration.h).
#include "backends/input/udev_calibration.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace facet::evdev {
namespace {

constexpr std::size_t max_database_bytes = 65536;
constexpr std::string_view property_prefix = "E:LIBINPUT_CALIBRATION_MATRIX=";

std::optional<std::string> read_small_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text(max_database_bytes + 1, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  const std::size_t got = std::size_t(in.gcount());
  if (got > max_database_bytes) return std::nullopt;
  text.resize(got);
  return text;
}

}  // namespace

std::optional<CalibrationMatrix> parse_calibration_matrix(std::string_view text) {
  std::istringstream in{std::string(text)};
  CalibrationMatrix matrix{};
  std::size_t count = 0;
  for (std::string word; in >> word;) {
    if (count == matrix.size()) return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(value)) return std::nullopt;
    matrix[count++] = value;
  }
  if (count != matrix.size()) return std::nullopt;
  return matrix;
}

std::string udev_database_path(const std::string& data_dir, unsigned int major, unsigned int minor) {
  return data_dir + "/c" + std::to_string(major) + ":" + std::to_string(minor);
}

std::optional<CalibrationMatrix> udev_calibration(const std::string& database_path) {
  const auto text = read_small_file(database_path);
  if (!text) return std::nullopt;
  std::istringstream database(*text);
  for (std::string line; std::getline(database, line);) {
    if (line.compare(0, property_prefix.size(), property_prefix) == 0)
      return parse_calibration_matrix(std::string_view(line).substr(property_prefix.size()));
  }
  return std::nullopt;
}

}  // namespace facet::evdev

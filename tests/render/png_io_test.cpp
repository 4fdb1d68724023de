// PNG files: a write/read round trip for every pixel format, each PNG colour type
// read_png accepts, and clear errors for missing, unwritable, truncated, corrupt
// and non-PNG files.
#include "backends/display/png/png_io.h"

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "tests/render/test_printers.h"

namespace facet {
namespace {

namespace fs = std::filesystem;

constexpr std::array<PixelFormat, 6> all_formats = {PixelFormat::argb8888, PixelFormat::xrgb8888,
                                                    PixelFormat::abgr8888, PixelFormat::rgb565,
                                                    PixelFormat::bgr565,   PixelFormat::rgb565_be};

// No symmetry, every channel different, so a flip, a transpose or a swap of R and B shows.
Rgba8 pattern(int x, int y) {
  return {std::uint8_t(x * 19 + y), std::uint8_t(y * 37 + 3), std::uint8_t((x * y * 7 + x) & 0xFF),
          std::uint8_t(255 - x * 11 - y * 2)};
}

Image pattern_image(PixelFormat format, int width, int height) {
  Image image = Image::create(width, height, format).value();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.set_pixel(x, y, pattern(x, y));
  return image;
}

std::string quoted(const std::string& path) { return std::string(1, '\'').append(path).append(1, '\''); }

std::vector<char> file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// The colour type libpng's simplified reader reports for a file.
png_uint_32 png_format_flags(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_file(&image, path.c_str()), 0) << image.message;
  const png_uint_32 flags = image.format;
  png_image_free(&image);
  return flags;
}

struct RawPng {
  int width = 0, height = 0, bit_depth = 8, color_type = PNG_COLOR_TYPE_RGB;
  int interlace = PNG_INTERLACE_NONE;
  std::vector<std::vector<png_byte>> rows = {};
  std::vector<png_color> palette = {};
  std::vector<png_byte> palette_alpha = {};  // tRNS
};

// Writes any PNG libpng can, for the colour types write_png never produces.
bool write_raw_png(const fs::path& path, const RawPng& raw, std::vector<png_bytep>& row_pointers) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  bool written = false;
  if (!setjmp(png_jmpbuf(png))) {
    png_init_io(png, file);
    png_set_IHDR(png, info, png_uint_32(raw.width), png_uint_32(raw.height), raw.bit_depth, raw.color_type,
                 raw.interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!raw.palette.empty()) png_set_PLTE(png, info, raw.palette.data(), int(raw.palette.size()));
    if (!raw.palette_alpha.empty())
      png_set_tRNS(png, info, raw.palette_alpha.data(), int(raw.palette_alpha.size()), nullptr);
    png_write_info(png, info);
    png_write_image(png, row_pointers.data());
    png_write_end(png, nullptr);
    written = true;
  }
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  return written;
}

class PngIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("facet-png-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string write_raw(const std::string& name, RawPng raw) {
    std::vector<png_bytep> pointers;
    for (auto& row : raw.rows) pointers.push_back(row.data());
    EXPECT_TRUE(write_raw_png(path(name), raw, pointers));
    return path(name);
  }

  // A valid 13x7 RGBA file to damage.
  std::string valid_png() {
    Image image = pattern_image(PixelFormat::abgr8888, 13, 7);
    EXPECT_TRUE(write_png(path("valid.png"), image.surface()).ok());
    return path("valid.png");
  }

  fs::path dir_;
};

TEST_F(PngIo, EveryFormatRoundTripsAtAnOddSize) {
  for (PixelFormat format : all_formats) {
    SCOPED_TRACE(pixel_format_name(format));
    Image original = pattern_image(format, 13, 7);
    const std::string file = path(std::string(pixel_format_name(format)) + ".png");
    const Status written = write_png(file, original.surface());
    ASSERT_TRUE(written.ok()) << written.message();
    EXPECT_EQ((png_format_flags(file) & PNG_FORMAT_FLAG_ALPHA) != 0, has_alpha(format));

    Result<Image> read = read_png(file);
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_EQ(read->format, PixelFormat::abgr8888);
    ASSERT_EQ(read->width, 13);
    ASSERT_EQ(read->height, 7);
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 13; ++x) ASSERT_EQ(read->pixel(x, y), original.pixel(x, y)) << x << "," << y;
  }
}

TEST_F(PngIo, ReadGivesRgbaBytesInFileOrder) {
  Image original = pattern_image(PixelFormat::argb8888, 13, 7);
  ASSERT_TRUE(write_png(path("a.png"), original.surface()).ok());
  const Image read = read_png(path("a.png")).value();
  const Rgba8 last = pattern(12, 6);
  const std::uint8_t* p = read.row(6) + 12 * 4;
  EXPECT_EQ((std::array<std::uint8_t, 4>{p[0], p[1], p[2], p[3]}),
            (std::array<std::uint8_t, 4>{last.r, last.g, last.b, last.a}));
}

TEST_F(PngIo, WriteHonoursTheSurfaceStride) {
  std::vector<std::uint8_t> bytes(3 * 8, 0xEE);  // 2 pixels of RGB565 and 4 bytes of padding per row
  const ColorSurface surface{bytes.data(), 8, 2, 3, PixelFormat::rgb565};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 2; ++x) encode_pixel(surface.format, pattern(x * 5, y * 3), bytes.data() + y * 8 + x * 2);
  ASSERT_TRUE(write_png(path("strided.png"), surface).ok());
  const Image read = read_png(path("strided.png")).value();
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 2; ++x)
      EXPECT_EQ(read.pixel(x, y), decode_pixel(surface.format, bytes.data() + y * 8 + x * 2)) << x << "," << y;
}

TEST_F(PngIo, ReadsGrayGrayAlphaAndPalette) {
  RawPng gray{.width = 3, .height = 1, .color_type = PNG_COLOR_TYPE_GRAY, .rows = {{0x00, 0x80, 0xFF}}};
  Image image = read_png(write_raw("gray.png", gray)).value();
  EXPECT_EQ(image.pixel(1, 0), (Rgba8{0x80, 0x80, 0x80, 0xFF}));
  EXPECT_EQ(image.pixel(2, 0), (Rgba8{0xFF, 0xFF, 0xFF, 0xFF}));

  RawPng gray_alpha{
      .width = 2, .height = 1, .color_type = PNG_COLOR_TYPE_GRAY_ALPHA, .rows = {{0x40, 0x10, 0xC0, 0xF0}}};
  image = read_png(write_raw("gray_alpha.png", gray_alpha)).value();
  EXPECT_EQ(image.pixel(0, 0), (Rgba8{0x40, 0x40, 0x40, 0x10}));
  EXPECT_EQ(image.pixel(1, 0), (Rgba8{0xC0, 0xC0, 0xC0, 0xF0}));

  RawPng palette{.width = 3, .height = 2, .color_type = PNG_COLOR_TYPE_PALETTE, .rows = {{0, 1, 2}, {2, 2, 0}}};
  palette.palette = {{0xFF, 0x00, 0x00}, {0x00, 0x80, 0x00}, {0x01, 0x02, 0x03}};
  palette.palette_alpha = {0x7F};  // entry 0 translucent, the rest opaque
  image = read_png(write_raw("palette.png", palette)).value();
  EXPECT_EQ(image.pixel(0, 0), (Rgba8{0xFF, 0x00, 0x00, 0x7F}));
  EXPECT_EQ(image.pixel(1, 0), (Rgba8{0x00, 0x80, 0x00, 0xFF}));
  EXPECT_EQ(image.pixel(0, 1), (Rgba8{0x01, 0x02, 0x03, 0xFF}));
  EXPECT_EQ(image.pixel(2, 1), (Rgba8{0xFF, 0x00, 0x00, 0x7F}));
}

TEST_F(PngIo, ReadsLowAndHighBitDepthsAndInterlacedFiles) {
  RawPng one_bit{.width = 3, .height = 1, .bit_depth = 1, .color_type = PNG_COLOR_TYPE_GRAY, .rows = {{0b10100000}}};
  Image image = read_png(write_raw("one_bit.png", one_bit)).value();
  EXPECT_EQ(image.pixel(0, 0), (Rgba8{0xFF, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(image.pixel(1, 0), (Rgba8{0x00, 0x00, 0x00, 0xFF}));
  EXPECT_EQ(image.pixel(2, 0), (Rgba8{0xFF, 0xFF, 0xFF, 0xFF}));

  RawPng sixteen{.width = 1, .height = 1, .bit_depth = 16, .rows = {{0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC}}};
  image = read_png(write_raw("sixteen.png", sixteen)).value();
  EXPECT_EQ(image.pixel(0, 0), (Rgba8{0x12, 0x56, 0x9A, 0xFF}));

  RawPng interlaced{.width = 13, .height = 7, .color_type = PNG_COLOR_TYPE_RGB_ALPHA, .interlace = PNG_INTERLACE_ADAM7};
  for (int y = 0; y < 7; ++y) {
    std::vector<png_byte> row;
    for (int x = 0; x < 13; ++x) {
      const Rgba8 c = pattern(x, y);
      row.insert(row.end(), {c.r, c.g, c.b, c.a});
    }
    interlaced.rows.push_back(row);
  }
  image = read_png(write_raw("interlaced.png", interlaced)).value();
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 13; ++x) ASSERT_EQ(image.pixel(x, y), pattern(x, y)) << x << "," << y;
}

TEST_F(PngIo, WritingIntoAMissingDirectoryNamesThePath) {
  Image image = pattern_image(PixelFormat::xrgb8888, 2, 2);
  const std::string file = path("no-such-dir/x.png");
  const Status written = write_png(file, image.surface());
  EXPECT_EQ(written.code(), ErrorCode::file_unwritable);
  EXPECT_EQ(written.message(), "cannot open " + quoted(file) + " for writing: No such file or directory");
}

TEST_F(PngIo, WriteErrorsAreReportedWhenBufferedOrNot) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  Image small = pattern_image(PixelFormat::abgr8888, 2, 2);  // all bytes still buffered at fclose
  Status written = write_png("/dev/full", small.surface());
  EXPECT_EQ(written.code(), ErrorCode::file_unwritable);
  EXPECT_NE(written.message().find("'/dev/full'"), std::string::npos) << written.message();
  // Noise does not compress, so libpng's own fwrite fails, long before fclose.
  Image large = Image::create(256, 256, PixelFormat::abgr8888).value();
  std::uint32_t noise = 1;
  for (std::uint8_t& byte : large.pixels) byte = std::uint8_t((noise = noise * 1664525u + 1013904223u) >> 24);
  written = write_png("/dev/full", large.surface());
  EXPECT_EQ(written.code(), ErrorCode::file_unwritable);
  EXPECT_NE(written.message().find("'/dev/full'"), std::string::npos) << written.message();
  EXPECT_NE(written.message().find("Write Error"), std::string::npos) << written.message();
  EXPECT_TRUE(fs::exists("/dev/full"));
}

TEST_F(PngIo, ReadingAMissingFileIsFileNotFound) {
  const Result<Image> read = read_png(path("absent.png"));
  EXPECT_EQ(read.code(), ErrorCode::file_not_found);
  EXPECT_NE(read.error().message.find(path("absent.png")), std::string::npos) << read.error().message;
}

TEST_F(PngIo, ReadingADirectoryIsFileUnreadable) {
  const Result<Image> read = read_png(dir_.string());
  EXPECT_EQ(read.code(), ErrorCode::file_unreadable);
  EXPECT_NE(read.error().message.find(dir_.string()), std::string::npos) << read.error().message;
}

TEST_F(PngIo, NonPngFilesAreBadFormat) {
  write_bytes(path("text.png"), {'n', 'o', 't', ' ', 'a', ' ', 'p', 'n', 'g', '\n'});
  write_bytes(path("empty.png"), {});
  for (const std::string& file : {path("text.png"), path("empty.png")}) {
    const Result<Image> read = read_png(file);
    EXPECT_EQ(read.code(), ErrorCode::bad_format) << file;
    EXPECT_EQ(read.error().message, quoted(file) + " is not a PNG file (no PNG signature)");
  }
}

TEST_F(PngIo, TruncatedFilesAreBadFormat) {
  const std::vector<char> whole = file_bytes(valid_png());
  ASSERT_GT(whole.size(), 60u);
  // Signature only, inside IHDR, inside IDAT, and without the final IEND chunk.
  const std::string cut = path("cut.png");
  const std::string expected = quoted(cut) + " is a truncated PNG file";
  for (std::size_t size : {std::size_t(8), std::size_t(20), whole.size() / 2, whole.size() - 12}) {
    write_bytes(cut, std::vector<char>(whole.begin(), whole.begin() + std::ptrdiff_t(size)));
    const Result<Image> read = read_png(cut);
    EXPECT_EQ(read.code(), ErrorCode::bad_format) << size;
    EXPECT_NE(read.error().message.find(expected), std::string::npos) << size << ": " << read.error().message;
  }
}

TEST_F(PngIo, CorruptImageDataIsBadFormat) {
  std::vector<char> bytes = file_bytes(valid_png());
  bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x5A);  // inside IDAT: its CRC no longer matches
  write_bytes(path("corrupt.png"), bytes);
  const Result<Image> read = read_png(path("corrupt.png"));
  EXPECT_EQ(read.code(), ErrorCode::bad_format);
  EXPECT_NE(read.error().message.find("is not a valid PNG file"), std::string::npos) << read.error().message;
}

TEST_F(PngIo, DecodesFromMemoryLikeFromAFile) {
  Image original = pattern_image(PixelFormat::abgr8888, 13, 7);
  const std::string file = path("memory.png");
  ASSERT_TRUE(write_png(file, original.surface()).ok());
  const std::vector<char> bytes = file_bytes(file);
  const Result<Image> decoded = decode_png(bytes.data(), bytes.size(), "embedded image 3");
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 13; ++x) ASSERT_EQ(decoded->pixel(x, y), original.pixel(x, y)) << x << "," << y;
  const Result<Image> cut = decode_png(bytes.data(), bytes.size() / 2, "embedded image 3");
  EXPECT_EQ(cut.code(), ErrorCode::bad_format);
  EXPECT_NE(cut.error().message.find("'embedded image 3' is a truncated PNG file"), std::string::npos)
      << cut.error().message;
  EXPECT_EQ(decode_png(bytes.data(), 0, "empty").code(), ErrorCode::bad_format);
}

TEST_F(PngIo, APixelBudgetIsCheckedFromTheHeader) {
  Image original = pattern_image(PixelFormat::abgr8888, 13, 7);
  const std::string file = path("budget.png");
  ASSERT_TRUE(write_png(file, original.surface()).ok());
  EXPECT_TRUE(read_png(file, 13 * 7).ok());
  const Result<Image> over = read_png(file, 13 * 7 - 1);
  EXPECT_EQ(over.code(), ErrorCode::budget_exceeded);
  EXPECT_NE(over.error().message.find("13x7"), std::string::npos) << over.error().message;
}

}  // namespace
}  // namespace facet

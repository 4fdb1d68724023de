#include "backends/display/png/png_io.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/core/check.h"

namespace facet {
namespace {

// libpng reports an error by calling an error function that must not return: it
// longjmps back to the setjmp of the function that called into libpng. The
// message is copied here first, since the jump loses it. Every function below
// that calls setjmp holds only trivially destructible objects, because a longjmp
// past a destructor is undefined behaviour; vectors, strings and the FILE live
// in the callers.
struct PngErrorSink {
  char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

// Warnings (a damaged ancillary chunk, say) do not stop a read or a write, and
// libpng's default would print them to stderr.
void on_png_warning(png_structp, png_const_charp) {}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

static_assert(sizeof(Rgba8) == 4, "a row of Rgba8 is a row of 8-bit RGBA for libpng");

bool write_rows(png_structp png, png_infop info, const ColorSurface& surface, Rgba8* row) {
  if (setjmp(png_jmpbuf(png))) return false;
  const bool alpha = has_alpha(surface.format);
  png_set_IHDR(png, info, png_uint_32(surface.width), png_uint_32(surface.height), 8,
               alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  // Rows are always handed over as RGBA; for an RGB file libpng drops the A byte.
  if (!alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);
  for (std::int32_t y = 0; y < surface.height; ++y) {
    decode_row(surface.format, surface_row(surface, y), surface.width, row);
    png_write_row(png, reinterpret_cast<png_const_bytep>(row));
  }
  png_write_end(png, nullptr);
  return true;
}

// A failed write leaves no half file behind; only a regular file is removed, so
// writing to a device such as /dev/full leaves the device alone.
void remove_partial_file(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_regular_file(path, ignored)) std::filesystem::remove(path, ignored);
}

enum class HeaderRead { ok, failed, too_large };

struct PngHeader {
  png_uint_32 width = 0, height = 0;
};

// Reads the header and asks libpng to hand every colour type over as 8-bit RGBA.
HeaderRead read_header(png_structp png, png_infop info, PngHeader* header) {
  if (setjmp(png_jmpbuf(png))) return HeaderRead::failed;
  png_read_info(png, info);
  header->width = png_get_image_width(png, info);
  header->height = png_get_image_height(png, info);
  if (header->width > png_uint_32(max_image_size) || header->height > png_uint_32(max_image_size))
    return HeaderRead::too_large;
  png_set_expand(png);    // palette -> RGB, gray below 8 bits -> 8 bits, tRNS -> alpha
  png_set_strip_16(png);  // 16-bit channels keep their high byte
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);  // only where there is no alpha yet
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != std::size_t(header->width) * 4) png_error(png, "unexpected row layout");
  return HeaderRead::ok;
}

bool read_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

// Owns a libpng read struct and its info struct.
class PngReader {
 public:
  explicit PngReader(PngErrorSink* sink)
      : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, sink, on_png_error, on_png_warning)),
        info_(png_ ? png_create_info_struct(png_) : nullptr) {}
  ~PngReader() { png_destroy_read_struct(&png_, &info_, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;

  bool created() const { return info_ != nullptr; }
  png_structp png() { return png_; }
  png_infop info() { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using InputFile = std::unique_ptr<std::FILE, FileCloser>;

Error read_failure(std::FILE* file, const std::string& path, const PngErrorSink& sink) {
  if (std::ferror(file))
    return make_error(ErrorCode::file_unreadable, "cannot read " + quoted(path) + ": " + sink.message);
  if (std::feof(file))
    return make_error(ErrorCode::bad_format, quoted(path) + " is a truncated PNG file (" + sink.message + ")");
  return make_error(ErrorCode::bad_format, quoted(path) + " is not a valid PNG file: " + sink.message);
}

Result<Image> decode_png(std::FILE* file, const std::string& path, std::uint64_t max_pixels) {
  PngErrorSink sink;
  PngReader reader(&sink);
  if (!reader.created())
    return make_error(ErrorCode::out_of_memory, "cannot read " + quoted(path) + ": no memory for libpng");
  png_init_io(reader.png(), file);
  png_set_sig_bytes(reader.png(), 8);
  PngHeader header;
  switch (read_header(reader.png(), reader.info(), &header)) {
    case HeaderRead::ok: break;
    case HeaderRead::failed: return read_failure(file, path, sink);
    case HeaderRead::too_large:
      return make_error(ErrorCode::out_of_range, quoted(path) + " is " + std::to_string(header.width) + "x" +
                                                     std::to_string(header.height) + ", larger than " +
                                                     std::to_string(max_image_size) + " pixels on a side");
  }
  if (std::uint64_t(header.width) * header.height > max_pixels)
    return make_error(ErrorCode::budget_exceeded, quoted(path) + " is " + std::to_string(header.width) + "x" +
                                                      std::to_string(header.height) + ", more than the " +
                                                      std::to_string(max_pixels) + " pixels allowed");
  Result<Image> image = Image::create(std::int32_t(header.width), std::int32_t(header.height), PixelFormat::abgr8888);
  if (!image) return make_error(image.code(), quoted(path) + ": " + image.error().message);
  std::vector<png_bytep> rows(header.height);
  for (png_uint_32 y = 0; y < header.height; ++y) rows[y] = image->row(std::int32_t(y));
  if (!read_rows(reader.png(), reader.info(), rows.data())) return read_failure(file, path, sink);
  return image;
}

}  // namespace

Status write_png(const std::string& path, const ColorSurface& surface) {
  FACET_CHECK(
      surface.pixels != nullptr && bytes_per_pixel(surface.format) != 0 && surface.width > 0 && surface.height > 0,
      "write_png: the surface needs pixels, a known format and a size");
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
    return make_error(ErrorCode::file_unwritable,
                      "cannot open " + quoted(path) + " for writing: " + std::strerror(errno));
  std::vector<Rgba8> row(std::size_t(surface.width));
  PngErrorSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  bool written = false;
  if (info) {
    png_init_io(png, file);
    written = write_rows(png, info, surface, row.data());
  } else {
    std::snprintf(sink.message, sizeof sink.message, "no memory for libpng");
  }
  png_destroy_write_struct(&png, &info);
  // Buffered bytes reach the file at fclose, so a full disk may show only here.
  const bool closed = std::fclose(file) == 0;
  if (written && closed) return {};
  const std::string reason = written ? std::strerror(errno) : sink.message;
  remove_partial_file(path);
  return make_error(ErrorCode::file_unwritable, "cannot write " + quoted(path) + ": " + reason);
}

namespace {

// Checks the signature, then decodes the rest of the stream.
Result<Image> read_png_stream(std::FILE* file, const std::string& path, std::uint64_t max_pixels) {
  png_byte signature[8] = {};
  const std::size_t got = std::fread(signature, 1, sizeof signature, file);
  if (std::ferror(file))
    return make_error(ErrorCode::file_unreadable, "cannot read " + quoted(path) + ": " + std::strerror(errno));
  if (got != sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0)
    return make_error(ErrorCode::bad_format, quoted(path) + " is not a PNG file (no PNG signature)");
  return decode_png(file, path, max_pixels);
}

}  // namespace

Result<Image> read_png(const std::string& path, std::uint64_t max_pixels) {
  InputFile file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    const int error = errno;
    return make_error(error == ENOENT ? ErrorCode::file_not_found : ErrorCode::file_unreadable,
                      "cannot open " + quoted(path) + " for reading: " + std::strerror(error));
  }
  return read_png_stream(file.get(), path, max_pixels);
}

Result<Image> decode_png(const void* data, std::size_t size, const std::string& name, std::uint64_t max_pixels) {
  if (size == 0) return make_error(ErrorCode::bad_format, quoted(name) + " is not a PNG file (no PNG signature)");
  // fmemopen gives libpng's stdio reader a stream over the bytes, so memory and
  // files share one decoder and one set of error messages.
  InputFile file(fmemopen(const_cast<void*>(data), size, "rb"));
  if (!file) return make_error(ErrorCode::out_of_memory, "cannot read " + quoted(name) + ": " + std::strerror(errno));
  return read_png_stream(file.get(), name, max_pixels);
}

}  // namespace facet

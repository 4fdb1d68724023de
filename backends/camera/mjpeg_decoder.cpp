// MJPEG to Y'CbCr 4:4:4 with libjpeg-turbo (mjpeg_decoder.h). libjpeg reports
// a fatal error through error_exit, which must not return: it longjmps back to
// decode(), whose frame holds no object with a destructor between the setjmp
// and the calls that may jump.
#include "backends/camera/mjpeg_decoder.h"

#include <csetjmp>
#include <cstdio>
#include <string>

#include <jpeglib.h>

namespace facet::camera {
namespace {

struct ErrorManager {
  jpeg_error_mgr base;  // first: libjpeg holds a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void error_exit(j_common_ptr info) {
  auto* errors = reinterpret_cast<ErrorManager*>(info->err);
  errors->base.format_message(info, errors->message);
  std::longjmp(errors->jump, 1);
}

// Warnings (a corrupt segment libjpeg recovers from) are not printed to stderr.
void no_output(j_common_ptr) {}

}  // namespace

struct MjpegDecoder::State {
  jpeg_decompress_struct info{};
  ErrorManager errors{};
};

MjpegDecoder::MjpegDecoder() : state_(std::make_unique<State>()) {
  state_->info.err = jpeg_std_error(&state_->errors.base);
  state_->errors.base.error_exit = error_exit;
  state_->errors.base.output_message = no_output;
  jpeg_create_decompress(&state_->info);
}

MjpegDecoder::~MjpegDecoder() { jpeg_destroy_decompress(&state_->info); }

namespace {

// Reads and checks the header and sets the output up; null, or why not.
const char* start(jpeg_decompress_struct& info, std::uint32_t width, std::uint32_t height) {
  if (jpeg_read_header(&info, TRUE) != JPEG_HEADER_OK) return "no JPEG image";
  if (info.num_components != 3 || info.jpeg_color_space != JCS_YCbCr) return "not a 3-component Y'CbCr JPEG";
  if (info.image_width != width || info.image_height != height) return "a JPEG of another size";
  info.out_color_space = JCS_YCbCr;
  info.dct_method = JDCT_ISLOW;
  jpeg_start_decompress(&info);
  return nullptr;
}

}  // namespace

Status MjpegDecoder::decode(const std::uint8_t* data, std::size_t size, std::uint32_t width, std::uint32_t height,
                            std::uint8_t* ycbcr) {
  jpeg_decompress_struct& info = state_->info;
  const char* why = nullptr;
  state_->errors.base.num_warnings = 0;
  if (setjmp(state_->errors.jump) == 0) {
    jpeg_mem_src(&info, data, static_cast<unsigned long>(size));
    why = start(info, width, height);
    if (!why) {
      while (info.output_scanline < info.output_height) {
        JSAMPROW row = ycbcr + std::size_t(info.output_scanline) * width * 3;
        jpeg_read_scanlines(&info, &row, 1);
      }
      jpeg_finish_decompress(&info);
      // A warning is data libjpeg made up (a truncated frame, a corrupt segment).
      if (state_->errors.base.num_warnings == 0) return {};
      state_->errors.base.format_message(reinterpret_cast<j_common_ptr>(&info), state_->errors.message);
      why = state_->errors.message;
    }
  } else {
    why = state_->errors.message;
  }
  jpeg_abort_decompress(&info);
  return make_error(ErrorCode::bad_format, std::string("MJPEG frame: ") + why);
}

}  // namespace facet::camera

// Capture, conversion and the texture update, with the placeholder and the
// retry (camera_texture.h).
#include "backends/camera/camera_texture.h"

#include <cstdio>
#include <cstring>

#include "runtime/backend/pixel_codec.h"
#if FACET_CAMERA_HAS_JPEG
#include "backends/camera/mjpeg_decoder.h"
#endif

namespace facet::camera {

// An MJPEG camera's decoder and the Y'CbCr frame it decodes into, made when
// such a camera opens, not per frame.
struct CameraTexture::Decoder {
#if FACET_CAMERA_HAS_JPEG
  MjpegDecoder jpeg;
#endif
  std::vector<std::uint8_t> ycbcr;
};

namespace {

// 16-texel squares of magenta and dark grey: plainly not a picture.
std::vector<std::uint8_t> placeholder_texels(std::uint32_t width, std::uint32_t height, TextureFormat format) {
  const std::size_t texel = texel_bytes(format);
  std::vector<std::uint8_t> out(std::size_t(width) * height * texel);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const Rgb8 c = (x / 16 + y / 16) % 2 == 0 ? Rgb8{255, 0, 255} : Rgb8{64, 64, 64};
      std::uint8_t* p = &out[(std::size_t(y) * width + x) * texel];
      if (format == TextureFormat::rgb565) {
        const std::uint16_t v = pixel_codec::pack565(c.r, c.g, c.b);
        std::memcpy(p, &v, 2);
      } else {
        const std::uint8_t rgba[4] = {c.r, c.g, c.b, 255};
        std::memcpy(p, rgba, 4);
      }
    }
  return out;
}

void write_log(const CameraLog& log, const std::string& line) {
  if (log.write) {
    log.write(log.user, line);
  } else {
    std::fprintf(stderr, "facet camera: %s\n", line.c_str());
  }
}

std::string device_name(const V4l2CameraDesc& d) { return d.device.empty() ? std::string("(no device)") : d.device; }

// A camera of another size, or MJPEG without the decoder, is a format this
// texture cannot show.
std::string unusable(const CameraFormat& f, const V4l2CameraDesc& asked) {
  if (f.width != asked.width || f.height != asked.height)
    return f.path + " gives " + std::to_string(f.width) + "x" + std::to_string(f.height) + ", not the " +
           std::to_string(asked.width) + "x" + std::to_string(asked.height) + " asked";
#if !FACET_CAMERA_HAS_JPEG
  if (f.mjpeg) return f.path + " gives MJPEG, and this build has no JPEG decoder (FACET_WITH_JPEG)";
#endif
  return {};
}

}  // namespace

CameraTexture::CameraTexture(Backend& backend, const CameraTextureDesc& desc) : backend_(backend), desc_(desc) {}

Result<std::unique_ptr<CameraTexture>> CameraTexture::create(Backend& backend, const CameraTextureDesc& desc,
                                                             std::int64_t now_ns) {
  const std::string what = "camera '" + device_name(desc.camera) + "'";
  if (desc.camera.width == 0 || desc.camera.height == 0 || desc.camera.width > 8192 || desc.camera.height > 8192)
    return make_error(ErrorCode::out_of_range, what + ": size not in 1..8192");
  if (desc.format != TextureFormat::rgba8 && desc.format != TextureFormat::rgb565)
    return make_error(ErrorCode::invalid_argument, what + ": the texture is rgba8 or rgb565");
  std::unique_ptr<CameraTexture> t(new CameraTexture(backend, desc));
  t->placeholder_ = placeholder_texels(desc.camera.width, desc.camera.height, desc.format);
  t->texels_.resize(t->placeholder_.size());
  t->decoder_ = std::make_unique<Decoder>();
  TextureDesc td;
  td.pixels = t->placeholder_.data();
  td.width = desc.camera.width;
  td.height = desc.camera.height;
  td.format = desc.format;
  td.wrap_s = td.wrap_t = TextureWrapMode::clamp_to_edge;
  td.mag_filter = td.min_filter = TextureFilter::linear;
  td.dynamic = true;
  td.label = "camera";
  Result<TextureHandle> texture = backend.create_texture(td);
  if (!texture) return texture.error();
  t->texture_ = *texture;
  t->fault_ = "not opened yet";
  t->try_open(now_ns);
  return t;
}

CameraTexture::~CameraTexture() {
  close_camera();
  backend_.destroy_texture(texture_);
}

void CameraTexture::on_ready(int, std::uint32_t ready, void* user) {
  if (ready & loop::fd_hangup) static_cast<CameraTexture*>(user)->hung_up_ = true;
}

void CameraTexture::close_camera() {
  if (watch_ >= 0 && desc_.events) desc_.events->remove_fd(watch_);
  watch_ = -1;
  camera_.reset();
  hung_up_ = false;
}

void CameraTexture::try_open(std::int64_t now_ns) {
  retry_at_ns_ = now_ns + desc_.retry_ns;
  Result<std::unique_ptr<V4l2Camera>> opened = V4l2Camera::open(desc_.camera);
  std::string why = opened ? unusable((*opened)->format(), desc_.camera) : opened.error().message;
  if (!why.empty()) {
    if (why != fault_)
      write_log(desc_.log, "camera '" + device_name(desc_.camera) + "': " + why + "; showing a placeholder");
    fault_ = why;
    return;
  }
  camera_ = std::move(*opened);
  const CameraFormat& f = camera_->format();
  if (f.mjpeg) decoder_->ycbcr.resize(std::size_t(f.width) * f.height * 3);
  if (desc_.events) {
    Result<std::int32_t> id = desc_.events->add_fd(camera_->fd(), loop::fd_readable, on_ready, this);
    watch_ = id ? *id : -1;
  }
  if (ever_live_) ++reconnects_;
  write_log(desc_.log, "camera '" + device_name(desc_.camera) + "': " + f.path + " (" + f.driver + ", " + f.card +
                           ") streaming " + std::to_string(f.width) + "x" + std::to_string(f.height));
  fault_.clear();
}

Status CameraTexture::show_placeholder(const std::string& why, std::int64_t now_ns) {
  write_log(desc_.log, "camera '" + device_name(desc_.camera) + "': " + why + "; showing a placeholder");
  fault_ = why;
  close_camera();
  state_ = CameraState::placeholder;
  retry_at_ns_ = now_ns + desc_.retry_ns;
  return backend_.update_texture(texture_, {placeholder_.data(), 0, 0, desc_.camera.width, desc_.camera.height});
}

Status CameraTexture::show_frame() {
  const CameraFormat& f = camera_->format();
  const CameraFrame& frame = camera_->frame();
  FrameView view{frame.bytes, frame.size, f.width, f.height, f.bytes_per_line, f.layout};
#if FACET_CAMERA_HAS_JPEG
  if (f.mjpeg) {
    if (Status s = decoder_->jpeg.decode(frame.bytes, frame.size, f.width, f.height, decoder_->ycbcr.data()); !s)
      return s;
    view.bytes = decoder_->ycbcr.data();
    view.size = decoder_->ycbcr.size();
  }
#endif
  if (Status s = convert_frame(view, ycbcr_rule(f.encoding, f.quantization), desc_.format, texels_.data()); !s)
    return s;
  return backend_.update_texture(texture_, {texels_.data(), 0, 0, f.width, f.height});
}

Status CameraTexture::update(std::int64_t now_ns) {
  if (!camera_) {
    if (now_ns < retry_at_ns_) return {};
    try_open(now_ns);
    if (!camera_) return {};
  }
  if (hung_up_) return show_placeholder(camera_->format().path + " hung up (POLLERR)", now_ns);
  Result<bool> taken = camera_->take_latest();
  if (!taken) return show_placeholder(taken.error().message, now_ns);
  if (!*taken) return {};
  // A frame that does not convert (a corrupt MJPEG frame, a short buffer) is
  // skipped: the texture keeps the frame before it.
  if (Status s = show_frame(); !s) {
    if (s.code() != ErrorCode::invalid_argument && s.code() != ErrorCode::bad_format) return s;
    if (frames_skipped_++ == 0)
      write_log(desc_.log, "camera '" + device_name(desc_.camera) + "': frame " +
                               std::to_string(camera_->frame().sequence) + " skipped: " + s.message() +
                               " (warned once; frames_skipped() counts them)");
    return {};
  }
  state_ = CameraState::live;
  ever_live_ = true;
  last_sequence_ = camera_->frame().sequence;
  ++frames_shown_;
  return {};
}

}  // namespace facet::camera

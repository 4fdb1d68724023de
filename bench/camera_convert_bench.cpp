// facet-camera-bench: CPU milliseconds per converted 640x480 camera frame on
// each path of backends/camera: YUYV and NV12 by facet's Y'CbCr rule, and MJPEG
// decoded by libjpeg-turbo to Y'CbCr and then converted, each to RGBA8 and
// RGB565. A tool to run by hand (docs/CAMERA.md has the figures), not a test:
//   facet-camera-bench [FRAMES] [MJPEG_FILE]
// FRAMES defaults to 100; MJPEG_FILE to tests/data/camera/noisy_bars_640x480_422.jpg
// of the current directory. The process CPU clock (CLOCK_PROCESS_CPUTIME_ID)
// times the frames, so a loaded machine's waits do not count.
#include <time.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "backends/camera/frame_convert.h"
#if FACET_CAMERA_HAS_JPEG
#include "backends/camera/mjpeg_decoder.h"
#endif

namespace {

using namespace facet;
using namespace facet::camera;

constexpr std::uint32_t width = 640, height = 480;

double cpu_ms() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

// ms a frame of `step`, run `frames` times.
template <class Step>
double per_frame(int frames, Step step) {
  const double start = cpu_ms();
  for (int i = 0; i < frames; ++i) {
    if (!step()) return -1.0;
  }
  return (cpu_ms() - start) / frames;
}

void report(const char* path, const char* format, double ms) {
  if (ms < 0) {
    std::printf("%-6s -> %-6s  failed\n", path, format);
  } else {
    std::printf("%-6s -> %-6s  %7.3f ms/frame\n", path, format, ms);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 100;
  if (frames <= 0) {
    std::fprintf(stderr, "facet-camera-bench: FRAMES must be a positive number\n");
    return 2;
  }
  const YcbcrRule limited = ycbcr_rule(YcbcrEncoding::bt601, Quantization::limited);
  std::vector<std::uint8_t> yuyv(width * height * 2), nv12(width * height * 3 / 2), out(width * height * 4);
  for (std::size_t i = 0; i < yuyv.size(); ++i) yuyv[i] = std::uint8_t(16 + (i * 7919) % 224);
  for (std::size_t i = 0; i < nv12.size(); ++i) nv12[i] = std::uint8_t(16 + (i * 7919) % 224);
  const FrameView yuyv_frame{yuyv.data(), yuyv.size(), width, height, width * 2, FrameLayout::yuyv};
  const FrameView nv12_frame{nv12.data(), nv12.size(), width, height, width, FrameLayout::nv12};
  for (TextureFormat format : {TextureFormat::rgba8, TextureFormat::rgb565}) {
    const char* name = format == TextureFormat::rgba8 ? "rgba8" : "rgb565";
    report("YUYV", name,
           per_frame(frames, [&] { return convert_frame(yuyv_frame, limited, format, out.data()).ok(); }));
    report("NV12", name,
           per_frame(frames, [&] { return convert_frame(nv12_frame, limited, format, out.data()).ok(); }));
  }
#if FACET_CAMERA_HAS_JPEG
  const std::string file = argc > 2 ? argv[2] : "tests/data/camera/noisy_bars_640x480_422.jpg";
  std::ifstream in(file, std::ios::binary);
  const std::vector<std::uint8_t> jpeg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (jpeg.empty()) {
    std::fprintf(stderr, "facet-camera-bench: cannot read %s\n", file.c_str());
    return 1;
  }
  MjpegDecoder decoder;
  std::vector<std::uint8_t> ycbcr(width * height * 3);
  const FrameView decoded{ycbcr.data(), ycbcr.size(), width, height, width * 3, FrameLayout::ycbcr444};
  const YcbcrRule full = ycbcr_rule(YcbcrEncoding::bt601, Quantization::full);
  report("MJPEG", "ycbcr",
         per_frame(frames, [&] { return decoder.decode(jpeg.data(), jpeg.size(), width, height, ycbcr.data()).ok(); }));
  for (TextureFormat format : {TextureFormat::rgba8, TextureFormat::rgb565}) {
    report("MJPEG", format == TextureFormat::rgba8 ? "rgba8" : "rgb565", per_frame(frames, [&] {
             return decoder.decode(jpeg.data(), jpeg.size(), width, height, ycbcr.data()).ok() &&
                    convert_frame(decoded, full, format, out.data()).ok();
           }));
  }
#endif
  return 0;
}

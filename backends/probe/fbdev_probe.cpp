// Framebuffer devices (fbdev_probe.h), <linux/fb.h>.
#include "backends/probe/fbdev_probe.h"

#include <fcntl.h>
#include <linux/fb.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "backends/probe/probe_files.h"

namespace facet::probe {

namespace {

// Offset/length of each channel, as the fbdev display names a layout it refuses.
std::string layout_text(const fb_var_screeninfo& v) {
  const auto field = [](const char* name, const fb_bitfield& f) {
    return std::string(name) + " " + std::to_string(f.offset) + "/" + std::to_string(f.length);
  };
  return field("red", v.red) + ", " + field("green", v.green) + ", " + field("blue", v.blue) + ", " +
         field("transp", v.transp);
}

bool probe_by_ioctl(FbDevice& device) {
  const DeviceFd fd(device.path, O_RDONLY);
  if (!fd.valid()) {
    device.error = fd.error();
    return false;
  }
  fb_fix_screeninfo fixed{};
  fb_var_screeninfo variable{};
  if (ioctl(fd.get(), FBIOGET_FSCREENINFO, &fixed) != 0) {
    device.error = errno_text("FBIOGET_FSCREENINFO", errno);
    return false;
  }
  if (ioctl(fd.get(), FBIOGET_VSCREENINFO, &variable) != 0) {
    device.error = errno_text("FBIOGET_VSCREENINFO", errno);
    return false;
  }
  device.name = std::string(fixed.id, strnlen(fixed.id, sizeof fixed.id));
  device.width = variable.xres;
  device.height = variable.yres;
  device.bits_per_pixel = variable.bits_per_pixel;
  device.line_length = fixed.line_length;
  device.virtual_height = variable.yres_virtual;
  device.pan_step = fixed.ypanstep;
  device.layout = layout_text(variable);
  return true;
}

std::uint32_t number_attribute(const std::string& path) {
  unsigned int value = 0;
  const auto text = read_attribute(path);
  return text && std::sscanf(text->c_str(), "%u", &value) == 1 ? value : 0;
}

// fbmem's sysfs attributes (drivers/video/fbdev/core/fbsysfs.c): virtual_size
// is "W,H" (the virtual resolution, usually the visible one).
void probe_by_sysfs(const ProbeRoots& roots, FbDevice& device) {
  device.source = source_sysfs;
  const std::string folder = roots.sys + "/class/graphics/" + base_name(device.path);
  device.name = read_attribute(folder + "/name").value_or("");
  unsigned int width = 0, height = 0;
  const auto size = read_attribute(folder + "/virtual_size");
  if (size && std::sscanf(size->c_str(), "%u,%u", &width, &height) == 2) {
    device.width = width;
    device.height = height;
    device.virtual_height = height;
  }
  device.bits_per_pixel = number_attribute(folder + "/bits_per_pixel");
  device.line_length = number_attribute(folder + "/stride");
}

}  // namespace

std::vector<FbDevice> probe_fbdev(const ProbeRoots& roots) {
  std::vector<FbDevice> devices;
  for (const std::string& path : numbered_entries(roots.dev, "fb")) {
    FbDevice device;
    device.path = path;
    if (!probe_by_ioctl(device)) probe_by_sysfs(roots, device);
    devices.push_back(std::move(device));
  }
  return devices;
}

}  // namespace facet::probe

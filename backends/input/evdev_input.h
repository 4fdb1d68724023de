// facet::evdev_input: every evdev input device of the machine, or those the
// configuration lists, read into the frame thread's InputQueue. Devices are
// chosen by capabilities (device_class.h: touch screens, keys, rotary knobs;
// several of each), kept in a fixed pool of max_devices, and each one's fd
// sits in the frame loop's poll set (loop::EventSource::add_fd), read without
// blocking, at most max_events_per_wake events a wake, on the frame thread.
// No reader threads.
//
// Hotplug (input.hotplug): inotify on the input folder and a retry timer, two
// fds more in the poll set (hotplug_watch.h). A removed device (ENODEV on
// read, or its node deleted) ends its contacts with touch_cancel and frees
// its place. A node that does not open is named in the log with the reason
// (for EACCES the group to join, node_access.h) and the program goes on
// without it; with hotplug it is retried on IN_ATTRIB and with a backoff, so
// a node udev has not yet given its group opens a moment later.
//
// The frame's input stage pops the queue, calls flush_pending() and pops
// again, so that ends a full queue refused get in at once (InputQueue's rule
// for touch_up); nothing else needs calling between wakes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "backends/input/device_class.h"
#include "backends/input/evdev_device.h"
#include "backends/input/hotplug_watch.h"
#include "runtime/core/error.h"
#include "runtime/input/action_map.h"
#include "runtime/input/input_queue.h"
#include "runtime/loop/event_source.h"

namespace facet::evdev {

// One line for the program to print ("input: /dev/input/event2: ..."); called
// on the frame thread only.
struct EvdevLog {
  void (*write)(void* user, std::string_view line) = nullptr;  // nullptr: stderr
  void* user = nullptr;
};

struct EvdevInputDesc {
  // The nodes to read (input.devices: /dev/input/eventN or a by-path link);
  // empty: every eventN in input_dir that is a kind facet reads.
  std::vector<std::string> devices;
  bool hotplug = true;  // input.hotplug
  bool grab = false;    // input.grab: EVIOCGRAB
  TouchTarget touch;    // the display's logical size and rotation; input.calibration, input.touch_follows_rotation
  const input::ActionMap* actions = nullptr;  // input.keys, bound by bind_key_names (key_names.h)
  std::string input_dir = "/dev/input";
  std::string udev_data_dir = "/run/udev/data";
  EvdevLog log;
};

struct EvdevDeviceInfo {
  std::string path, name;
  DeviceKind kind = DeviceKind::other;
  std::uint8_t index = 0;  // InputEvent::device
};

class EvdevInput {
 public:
  static constexpr std::size_t max_devices = 8;
  static constexpr std::size_t max_events_per_wake = 256;

  // Opens what is there now and watches for more. A device that does not
  // open is logged, never an error; invalid_argument for a logical size that
  // is not positive. `loop` and `queue` outlive the EvdevInput.
  static Result<std::unique_ptr<EvdevInput>> create(const EvdevInputDesc& desc, loop::EventSource& loop,
                                                    input::InputQueue& queue);
  ~EvdevInput();
  EvdevInput(const EvdevInput&) = delete;
  EvdevInput& operator=(const EvdevInput&) = delete;

  // Pushes the touch ends a full queue refused; frees removed devices' places
  // once theirs are in.
  void flush_pending();
  // The display turned or changed size: every touch screen maps to the new image.
  Status set_touch_target(const TouchTarget& target);
  std::vector<EvdevDeviceInfo> devices() const;
  std::size_t open_count() const;
  bool hotplug_active() const { return hotplug_watch_id_ >= 0; }

 private:
  struct Place {
    EvdevInput* owner = nullptr;
    std::unique_ptr<EvdevDevice> device;  // nullptr: free
    std::int32_t watch = -1;              // the loop's id for its fd; -1 once closed
  };
  EvdevInput(const EvdevInputDesc& desc, loop::EventSource& loop, input::InputQueue& queue);

  static void on_device_ready(int fd, std::uint32_t ready, void* user);
  static void on_hotplug_ready(int fd, std::uint32_t ready, void* user);
  static void on_retry_ready(int fd, std::uint32_t ready, void* user);
  static void on_node_change(NodeChange change, const char* name, void* user);

  void open_present_devices();
  void start_hotplug();
  enum class Attempt : unsigned char { first, retry, last_retry };
  void try_open(const std::string& path, Attempt attempt);
  bool is_open(const std::string& path) const;
  Place* free_place();
  void read_device(Place& place);
  void end_device(Place& place, const std::string& why);
  void release_if_done(Place& place);
  void node_changed(NodeChange change, const std::string& name);
  void try_listed_devices(Attempt attempt);
  void run_due_retries();
  void arm_retry_timer();
  void log(const std::string& line) const;

  EvdevInputDesc desc_;
  loop::EventSource& loop_;
  input::InputQueue& queue_;
  std::array<Place, max_devices> places_{};
  std::optional<HotplugWatch> hotplug_;
  std::optional<RetryTimer> retry_timer_;
  RetryBackoff backoff_;
  std::int32_t hotplug_watch_id_ = -1, retry_watch_id_ = -1;
};

}  // namespace facet::evdev

// The console around a full-screen program (vt_session.h). The ioctls are
// the console's (include/uapi/linux/kd.h, vt.h; drivers/tty/vt/vt_ioctl.c).
#include "backends/display/vt/vt_session.h"

#include <fcntl.h>
#include <linux/kd.h>
#include <linux/vt.h>
#include <sys/ioctl.h>
#include <sys/signalfd.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace facet::vt {

namespace {

constexpr int release_signal = SIGUSR1;
constexpr int acquire_signal = SIGUSR2;
constexpr char hide_cursor[] = "\033[?25l";  // DECTCEM off
constexpr char show_cursor[] = "\033[?25h";

std::string errno_text() { return std::strerror(errno); }

// The VT number of an open fd, 0 when it is not a VT.
int vt_number(int fd) {
  struct stat info {};
  if (fstat(fd, &info) != 0 || !S_ISCHR(info.st_mode)) return 0;
  const std::uint32_t device_major = major(info.st_rdev), device_minor = minor(info.st_rdev);
  return is_vt_device(device_major, device_minor) ? static_cast<int>(device_minor) : 0;
}

void write_all(int fd, const char* text, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, text, size);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return;
    text += written;
    size -= static_cast<std::size_t>(written);
  }
}

}  // namespace

Result<std::unique_ptr<VtSession>> VtSession::open(const VtSessionDesc& desc) {
  std::unique_ptr<VtSession> session(new VtSession(desc));
  if (desc.use == VtUse::off) {
    session->log("display.vt off: the console is left as it is");
    return session;
  }
  if (Status found = session->find_vt(); !found) return found.error();
  if (session->owner_ == VtOwner::none) return session;
  if (Status entered = session->enter_graphics(); !entered) return entered.error();
  if (session->owner_ == VtOwner::own && desc.events != nullptr) {
    if (Status taken = session->take_switching(); !taken) return taken.error();
  }
  return session;
}

Status VtSession::find_vt() {
  if (!desc_.tty.empty()) {
    fd_ = ::open(desc_.tty.c_str(), O_RDWR | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) return make_error(ErrorCode::device_unavailable, desc_.tty + ": cannot be opened: " + errno_text());
    close_fd_ = true;
    if (vt_number(fd_) == 0) {
      return make_error(ErrorCode::invalid_argument, desc_.tty + ": not a virtual terminal (/dev/tty1../dev/tty63)");
    }
    owner_ = VtOwner::own;
    path_ = desc_.tty;
    return Status::success();
  }
  if (const int own = vt_number(STDIN_FILENO); own != 0) {
    fd_ = STDIN_FILENO;
    owner_ = VtOwner::own;
    path_ = vt_path(own);
    return Status::success();
  }
  const int front = ::open("/dev/tty0", O_RDWR | O_CLOEXEC | O_NOCTTY);
  vt_stat state{};
  const bool known = front >= 0 && ioctl(front, VT_GETSTATE, &state) == 0;
  const std::string why = front < 0 ? "/dev/tty0: " + errno_text() : "VT_GETSTATE on /dev/tty0: " + errno_text();
  if (front >= 0) ::close(front);
  if (!known) {
    log("no virtual terminal (stdin is not one; " + why + "): the console is left as it is");
    return Status::success();
  }
  path_ = vt_path(state.v_active);
  fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) {
    log(path_ + " (the VT in front) cannot be opened: " + errno_text() + ": the console is left as it is");
    path_.clear();
    return Status::success();
  }
  close_fd_ = true;
  owner_ = VtOwner::foreground;
  return Status::success();
}

// KDSETMODE needs the tty's owner or CAP_SYS_TTY_CONFIG (vt_ioctl.c): where
// it is refused, the console is left alone, said once.
Status VtSession::enter_graphics() {
  int mode = KD_TEXT;
  if (ioctl(fd_, KDGETMODE, &mode) != 0 || ioctl(fd_, KDGKBMODE, &saved_kb_mode_) != 0) {
    log(path_ + ": KDGETMODE/KDGKBMODE: " + errno_text() + ": the console is left as it is");
    owner_ = VtOwner::none;
    return Status::success();
  }
  saved_kd_mode_ = mode;
  if (ioctl(fd_, KDSETMODE, KD_GRAPHICS) != 0) {
    log(path_ + ": KDSETMODE KD_GRAPHICS: " + errno_text() + ": the console is left as it is");
    owner_ = VtOwner::none;
    return Status::success();
  }
  graphics_ = true;
  if (ioctl(fd_, KDSKBMODE, K_OFF) != 0) log(path_ + ": KDSKBMODE K_OFF: " + errno_text() + ": keys reach it");
  write_all(fd_, hide_cursor, sizeof hide_cursor - 1);
  log(path_ + ": KD_GRAPHICS, keyboard off" +
      std::string(owner_ == VtOwner::own ? "" : " (the VT in front: switching is the kernel's)"));
  return Status::success();
}

Status VtSession::take_switching() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, release_signal);
  sigaddset(&signals, acquire_signal);
  if (pthread_sigmask(SIG_BLOCK, &signals, &old_mask_) != 0) {
    return make_error(ErrorCode::device_unavailable, path_ + ": blocking SIGUSR1 and SIGUSR2 failed");
  }
  restore_mask_ = true;
  signal_fd_ = signalfd(-1, &signals, SFD_NONBLOCK | SFD_CLOEXEC);
  if (signal_fd_ < 0) return make_error(ErrorCode::device_unavailable, path_ + ": signalfd: " + errno_text());
  Result<std::int32_t> watch = desc_.events->add_fd(signal_fd_, loop::fd_readable, &VtSession::on_signal, this);
  if (!watch) return make_error(watch.code(), path_ + ": the VT's signals: " + watch.error().message);
  signal_watch_ = *watch;
  vt_mode mode{};
  mode.mode = VT_PROCESS;
  mode.relsig = release_signal;
  mode.acqsig = acquire_signal;
  if (ioctl(fd_, VT_SETMODE, &mode) != 0) {
    return make_error(ErrorCode::device_unavailable, path_ + ": VT_SETMODE VT_PROCESS: " + errno_text());
  }
  process_mode_ = true;
  log(path_ + ": VT switching by this process (VT_PROCESS, SIGUSR1 release, SIGUSR2 acquire)");
  return Status::success();
}

void VtSession::on_signal(int fd, std::uint32_t, void* user) {
  signalfd_siginfo info{};
  while (::read(fd, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
    static_cast<VtSession*>(user)->handle_signal(static_cast<int>(info.ssi_signo));
  }
}

void VtSession::handle_signal(int signal) {
  if (signal == release_signal && in_front_) {
    if (desc_.release != nullptr) desc_.release(desc_.user);
    in_front_ = false;
    if (ioctl(fd_, VT_RELDISP, 1) != 0) log(path_ + ": VT_RELDISP 1: " + errno_text());
    log(path_ + ": released to another VT");
  } else if (signal == acquire_signal && !in_front_) {
    if (ioctl(fd_, VT_RELDISP, VT_ACKACQ) != 0) log(path_ + ": VT_RELDISP VT_ACKACQ: " + errno_text());
    in_front_ = true;
    log(path_ + ": in front again");
    if (desc_.acquire != nullptr) desc_.acquire(desc_.user);
  }
}

void VtSession::restore() {
  if (process_mode_) {
    vt_mode automatic{};
    automatic.mode = VT_AUTO;
    if (ioctl(fd_, VT_SETMODE, &automatic) != 0) log(path_ + ": VT_SETMODE VT_AUTO: " + errno_text());
  }
  if (signal_watch_ >= 0) desc_.events->remove_fd(signal_watch_);
  if (signal_fd_ >= 0) ::close(signal_fd_);
  if (restore_mask_) pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  if (graphics_) {
    write_all(fd_, show_cursor, sizeof show_cursor - 1);
    if (ioctl(fd_, KDSKBMODE, saved_kb_mode_) != 0) log(path_ + ": KDSKBMODE back: " + errno_text());
    if (ioctl(fd_, KDSETMODE, saved_kd_mode_) != 0) log(path_ + ": KDSETMODE back: " + errno_text());
  }
  if (close_fd_) ::close(fd_);
}

VtSession::~VtSession() { restore(); }

void VtSession::log(const std::string& line) const {
  if (desc_.log.write != nullptr) {
    desc_.log.write(desc_.log.user, line);
  } else {
    std::fprintf(stderr, "facet vt: %s\n", line.c_str());
  }
}

}  // namespace facet::vt

#!/usr/bin/env bash
# Boots the emulated ARM board once and runs test programs in it (docs/BOARD.md).
# Usage: toolchains/board/run.sh --results DIR [--timeout S] NAME=PROGRAM...
#   DIR       a writable folder on the host; it is emptied, then gets the plan,
#             each program's GoogleTest XML (NAME.xml), log and exit status,
#             the guest's kernel log (dmesg.txt) and the serial console
#             (console.log)
#   S         the most seconds one program may take in the guest (default 120),
#             after which the guest kills it; the whole boot is bounded by the
#             sum plus 120 s (FACET_BOARD_BOOT_TIMEOUT=seconds overrides that)
#   PROGRAM   an aarch64 or armhf program built for Debian multiarch; the guest
#             runs it chrooted into the host's root, shared read only over 9p
# Exits 0 when the guest ran every program and powered off, whatever the tests
# said: the host's ctest entries read the XML (tests/board/check_result.py).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cache=${FACET_BOARD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/facet-board}

die() { echo "board: $*" >&2; exit 1; }

# check_libraries <program>: every shared library it needs is in the host's
# multiarch folders, which the guest sees through the shared root: a missing
# one is named here rather than failing in the guest.
check_libraries() {
  local program=$1 machine triplet lib
  machine=$(readelf -h "$program" | sed -n 's/^ *Machine: *//p')
  case $machine in
    AArch64) triplet=aarch64-linux-gnu ;;
    ARM) triplet=arm-linux-gnueabihf ;;
    *) die "$program is for '$machine'; the board runs aarch64 and armhf programs" ;;
  esac
  for lib in $(readelf -d "$program" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    [[ -e /lib/$triplet/$lib || -e /usr/lib/$triplet/$lib ]] ||
      die "$program needs $lib, which is not in /usr/lib/$triplet (install its :${triplet%%-*} package)"
  done
}

# write_plan <dir> NAME=PROGRAM...: what the guest's /init runs, one per line.
write_plan() {
  local dir=$1 entry
  shift
  : >"$dir/plan"
  for entry in "$@"; do
    local name=${entry%%=*} program=${entry#*=}
    [[ $name != "$entry" && -n $name ]] || die "'$entry' is not NAME=PROGRAM"
    [[ -x $program ]] || die "$program (for $name) is not an executable"
    program=$(realpath "$program")
    check_libraries "$program"
    echo "$name $program" >>"$dir/plan"
  done
}

# boot <board> <dir> <timeout>: qemu under timeout; the console goes to the results.
boot() {
  local board=$1 dir=$2 program_timeout=$3 count
  count=$(wc -l <"$dir/plan")
  # TCG (no KVM here); -nic none: no NIC, so no iPXE ROM is needed.
  timeout --kill-after=10 "${FACET_BOARD_BOOT_TIMEOUT:-$((count * program_timeout + 120))}" \
    qemu-system-aarch64 -M virt -cpu cortex-a53 -smp 1 -m 1024 -nographic -no-reboot -nic none \
    -kernel "$board/vmlinuz" -initrd "$board/initrd.cpio.gz" \
    -append "console=ttyAMA0 rdinit=/init panic=-1 loglevel=5 facet.results=$dir facet.timeout=$program_timeout" \
    -fsdev "local,id=hostroot,path=/,security_model=none,readonly=on,multidevs=remap" \
    -device virtio-9p-device,fsdev=hostroot,mount_tag=hostroot \
    -fsdev "local,id=results,path=$dir,security_model=none" \
    -device virtio-9p-device,fsdev=results,mount_tag=results \
    </dev/null >"$dir/console.log" 2>&1
}

main() {
  local dir="" program_timeout=120
  while (($#)); do
    case $1 in
      --results) dir=${2:?--results needs a folder}; shift 2 ;;
      --timeout) program_timeout=${2:?--timeout needs seconds}; shift 2 ;;
      *) break ;;
    esac
  done
  [[ -n $dir ]] || die "usage: run.sh --results DIR [--timeout S] NAME=PROGRAM..."
  (($#)) || die "no program to run"
  mkdir -p "$dir"
  dir=$(realpath "$dir")
  find "$dir" -mindepth 1 -delete
  write_plan "$dir" "$@"
  local board start status=0
  board=$("$here/prepare.sh") || die "the board could not be prepared"
  start=$SECONDS
  boot "$board" "$dir" "$program_timeout" || status=$?
  echo "board: $(grep -c '^facet-board: exit ' "$dir/console.log" || true) of $(wc -l <"$dir/plan") programs ran," \
    "$((SECONDS - start)) s of qemu ($(cat "$board/set"))"
  if ! grep -q '^facet-board: done' "$dir/console.log"; then
    tail -n 40 "$dir/console.log"
    ((status == 124 || status == 137)) && die "the guest did not power off in time (console: $dir/console.log)"
    die "the guest stopped before the end, qemu exit $status (console: $dir/console.log)"
  fi
  # A boot that loaded every module is what makes this set the one to fall back to.
  grep -q '^facet-board: modules loaded: [0-9]*, failed: 0' "$dir/console.log" && cat "$board/set" >"$cache/last-good"
  grep '^facet-board: ' "$dir/console.log"
}

main "$@"

#!/usr/bin/env python3
"""Writes the evdev fuzz target's seeds (evdev_fuzz.cpp's input format) into
evdev/ from the host tests' recorded streams (tests/evdev/streams/*.events):
a set-up for the kind of device each stream is from, then one 8-byte record
an event with its exact code. Run once; the files are committed."""
import struct
from pathlib import Path

here = Path(__file__).parent
streams = here.parent.parent / "evdev" / "streams"
selector = {0x00: 0, 0x03: 1, 0x01: 3, 0x02: 4, 0x04: 6}  # EV_SYN, EV_ABS, EV_KEY, EV_REL, EV_MSC
# flags (bit 0 touch, bit 1 multitouch, bits 2-3 rotation, bit 4 follows rotation), slots, queue, budget
setups = {
    "mt_two_fingers": bytes([0x17, 10, 8, 16]),
    "resync_lost_contact": bytes([0x13, 10, 4, 5]),
    "single_touch": bytes([0x19, 1, 2, 3]),
    "keys": bytes([0x00, 0, 3, 4]),
    "rotary": bytes([0x00, 0, 16, 64]),
}
for name, setup in setups.items():
    out = bytearray(setup)
    for line in (streams / (name + ".events")).read_text().splitlines():
        if not line.startswith("E:"):
            continue
        _, _, kind, code, value = line.split()
        out += struct.pack("<BHiB", selector[int(kind, 16)], 0x8000 | int(code, 16), int(value), 3)
    here.joinpath("evdev", name + ".bin").write_bytes(bytes(out))

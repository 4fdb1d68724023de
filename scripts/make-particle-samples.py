#!/usr/bin/env python3
"""Writes the particle sample scenes apps/samples/particles/<preset>.gltf, one
for each preset of runtime/particles/presets.h, and the glTF fuzz seed
tests/fuzz/corpus/gltf/particle_emitters.gltf, which names every emitter shape,
affector and render field of FACET_particle_emitter (docs/PARTICLES.md).

Each sample holds a ground plane (positions, normals and indices in an embedded
base64 data: URI buffer) with a material, a camera node looking at the effect,
a directional light (KHR_lights_punctual) and the emitter node, which uses the
preset: sparks.gltf also overrides some of its fields, and flame.gltf's node
moves back and forth in a 4 s looping translation animation. The files are
committed; rerun this after changing it. Python 3 standard library only.

  scripts/make-particle-samples.py           write the files
  scripts/make-particle-samples.py --check   exit 1, naming them, if any file
                                             differs from what it would write
"""
import argparse
import base64
import json
import math
import struct
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "apps" / "samples" / "particles"
FUZZ_SEED = ROOT / "tests" / "fuzz" / "corpus" / "gltf" / "particle_emitters.gltf"

FLOAT, UNSIGNED_SHORT = 5126, 5123
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def normalize(v):
    length = math.sqrt(sum(c * c for c in v))
    return [c / length for c in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def look_rotation(eye, target):
    """The unit quaternion [x, y, z, w] turning a node's -Z towards target, +Y up."""
    forward = normalize([t - e for t, e in zip(target, eye)])
    z = [-c for c in forward]
    x = normalize(cross([0.0, 1.0, 0.0], z))
    y = cross(z, x)
    # Rotation matrix with columns x, y, z (m[row][column]) to a quaternion.
    m = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = math.sqrt(trace + 1.0) * 2
        q = [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2
        q = [0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2
        q = [(m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    else:
        s = math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2
        q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s, (m[1][0] - m[0][1]) / s]
    q = normalize(q)
    return [round(c, 7) + 0.0 for c in q]  # + 0.0: no "-0.0" in the file


class Document:
    """A glTF document with one buffer, embedded as a data URI."""

    def __init__(self, generator_note):
        self.doc = {
            "asset": {"version": "2.0", "generator": "facet scripts/make-particle-samples.py" + generator_note},
        }
        self.data = bytearray()

    def list(self, key):
        return self.doc.setdefault(key, [])

    def add(self, key, value):
        self.list(key).append(value)
        return len(self.doc[key]) - 1

    def view(self, payload, target=None):
        while len(self.data) % 4:
            self.data.append(0)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if target is not None:
            view["target"] = target
        self.data += payload
        return self.add("bufferViews", view)

    def floats(self, values, kind, target=None, with_bounds=False):
        n = {"SCALAR": 1, "VEC3": 3}[kind]
        accessor = {"bufferView": self.view(struct.pack("<%df" % len(values), *values), target),
                    "componentType": FLOAT, "count": len(values) // n, "type": kind}
        if with_bounds:
            accessor["min"] = [min(values[c::n]) for c in range(n)]
            accessor["max"] = [max(values[c::n]) for c in range(n)]
        return self.add("accessors", accessor)

    def indices(self, values):
        view = self.view(struct.pack("<%dH" % len(values), *values), ELEMENT_ARRAY_BUFFER)
        return self.add("accessors", {"bufferView": view, "componentType": UNSIGNED_SHORT, "count": len(values),
                                      "type": "SCALAR"})

    def ground(self, half):
        """Mesh 0: a square of 2 half x 2 half metres at y = 0, facing +Y; node 0."""
        positions = [-half, 0, -half, -half, 0, half, half, 0, half, half, 0, -half]
        position = self.floats([float(v) for v in positions], "VEC3", ARRAY_BUFFER, with_bounds=True)
        normal = self.floats([0.0, 1.0, 0.0] * 4, "VEC3", ARRAY_BUFFER)
        material = self.add("materials", {"name": "ground", "pbrMetallicRoughness": {
            "baseColorFactor": [0.32, 0.34, 0.36, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.9}})
        mesh = self.add("meshes", {"name": "ground", "primitives": [{
            "attributes": {"POSITION": position, "NORMAL": normal}, "indices": self.indices([0, 1, 2, 0, 2, 3]),
            "material": material}]})
        return self.add("nodes", {"name": "ground", "mesh": mesh})

    def camera(self, eye, target):
        camera = self.add("cameras", {"name": "view", "type": "perspective",
                                      "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 200.0}})
        return self.add("nodes", {"name": "camera", "camera": camera, "translation": eye,
                                  "rotation": look_rotation(eye, target)})

    def sun(self):
        lights = self.doc.setdefault("extensions", {}).setdefault("KHR_lights_punctual", {"lights": []})["lights"]
        lights.append({"name": "sun", "type": "directional", "color": [1.0, 0.97, 0.9], "intensity": 2.0})
        return self.add("nodes", {"name": "sun", "rotation": look_rotation([0, 0, 0], [-0.4, -1.0, -0.3]),
                                  "extensions": {"KHR_lights_punctual": {"light": len(lights) - 1}}})

    def finish(self):
        used = ["KHR_lights_punctual"] if "extensions" in self.doc else []
        self.doc["extensionsUsed"] = used + ["FACET_particle_emitter"]
        self.doc["scenes"] = [{"name": "particles", "nodes": list(range(len(self.doc["nodes"])))}]
        self.doc["scene"] = 0
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode("ascii")
        self.doc["buffers"] = [{"byteLength": len(self.data), "uri": uri}]
        first = ["asset", "extensionsUsed", "scene", "scenes", "nodes", "cameras", "meshes", "materials"]
        ordered = {k: self.doc[k] for k in first if k in self.doc}
        ordered.update({k: v for k, v in self.doc.items() if k not in ordered})
        return dump(ordered) + "\n"


def dump(value, indent=0):
    """JSON with objects one member a line and arrays of numbers on one line."""
    pad, inner = "  " * indent, "  " * (indent + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        members = [inner + json.dumps(k) + ": " + dump(v, indent + 1) for k, v in value.items()]
        return "{\n" + ",\n".join(members) + "\n" + pad + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (dict, list)) for v in value):
            return "[" + ", ".join(json.dumps(v) for v in value) + "]"
        return "[\n" + ",\n".join(inner + dump(v, indent + 1) for v in value) + "\n" + pad + "]"
    return json.dumps(value)


# Per preset: where the emitter's node is, where the camera stands and looks.
SAMPLES_SPEC = {
    "fireworks": {"at": [0, 12, 0], "eye": [0, 4, 20], "target": [0, 9, 0]},
    "flame": {"at": [-1, 1, 0], "eye": [0, 1.6, 5], "target": [0, 1.2, 0]},
    "fountain": {"at": [0, 0, 0], "eye": [0, 2, 7], "target": [0, 1.2, 0]},
    "smoke": {"at": [0, 0, 0], "eye": [1, 2.5, 9], "target": [1, 2.5, 0]},
    "snow": {"at": [0, 5, 0], "eye": [0, 2, 9], "target": [0, 2, 0]},
    "sparks": {"at": [0, 1, 0], "eye": [0, 1.2, 4], "target": [0, 0.6, 0]},
}

# sparks.gltf: what a file can change of a preset (the rest stays the preset's).
SPARKS_OVERRIDES = {
    "capacity": 512,
    "emitter": {"rate": 60, "speed": [4, 9], "bursts": [{"time": 0, "count": 80, "cycles": 0, "interval": 2}]},
    "affectors": [
        {"type": "gravity"},
        {"type": "plane_collision", "restitution": 0.35, "friction": 0.5},
        {"type": "drag", "coefficient": 0.2},
        {"type": "color_over_life", "stops": [{"at": 0, "color": [1, 1, 1, 1]},
                                              {"at": 1, "color": [0.9, 0.2, 0.05, 0]}]},
    ],
    "render": {"stretch": 0.06},
}


def sample(preset):
    spec = SAMPLES_SPEC[preset]
    d = Document("")
    d.ground(6.0)
    d.camera(spec["eye"], spec["target"])
    emitter = {"preset": preset}
    if preset == "sparks":
        emitter.update(SPARKS_OVERRIDES)
    node = d.add("nodes", {"name": preset, "translation": spec["at"],
                           "extensions": {"FACET_particle_emitter": emitter}})
    if preset == "flame":
        # Back and forth along x, 4 s a loop: the first and last keys agree.
        times = d.floats([0.0, 2.0, 4.0], "SCALAR", with_bounds=True)
        moves = d.floats([-1.0, 1.0, 0.0, 1.0, 1.0, 0.0, -1.0, 1.0, 0.0], "VEC3")
        d.add("animations", {"name": "carry", "samplers": [{"input": times, "output": moves,
                                                           "interpolation": "LINEAR"}],
                             "channels": [{"sampler": 0, "target": {"node": node, "path": "translation"}}]})
    d.sun()
    return d.finish()


def png_1x1(rgba):
    """A 1x1 RGBA PNG, its zlib stream one stored block (the same bytes on any zlib)."""
    def chunk(kind, data):
        crc = 0xFFFFFFFF
        for byte in kind + data:
            crc ^= byte
            for _ in range(8):
                crc = (crc >> 1) ^ (0xEDB88320 if crc & 1 else 0)
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc ^ 0xFFFFFFFF)
    raw = b"\x00" + bytes(rgba)
    a, b = 1, 0
    for byte in raw:
        a = (a + byte) % 65521
        b = (b + a) % 65521
    stream = b"\x78\x01\x01" + struct.pack("<HH", len(raw), len(raw) ^ 0xFFFF) + raw + struct.pack(">I", (b << 16) | a)
    header = struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", stream) + chunk(b"IEND", b"")


def fuzz_seed():
    """Every shape, affector and render field, on small emitters: a seed that
    the fuzz target's mutations reach the whole extension reader from."""
    d = Document(" (fuzz seed)")
    d.ground(1.0)
    uri = "data:image/png;base64," + base64.b64encode(png_1x1([255, 255, 255, 255])).decode("ascii")
    d.add("images", {"uri": uri})
    d.add("textures", {"source": 0})
    c = [1, 0.5, 0.25, 1]
    emitters = [
        {"preset": "fireworks"},
        {"capacity": 16, "seed": 7, "step": 0.0125, "integrator": "verlet", "space": "local", "overflow": "cap",
         "emitter": {"shape": {"type": "box", "half_extents": [1, 0.5, 2]}, "rate": 10, "start": 0.5,
                     "duration": 2, "spread": 0.3, "axis_blend": 0.5, "speed": 2, "life": [1, 2], "size": 0.1,
                     "rotation": [0, 3], "spin": [-1, 1], "color": {"min": c, "max": [0, 0, 1, 0.5]},
                     "inherit_velocity": 0.25,
                     "bursts": [{"time": 0, "count": 4}, {"time": 1, "count": 2, "cycles": 3, "interval": 0.5}]},
         "affectors": [{"type": "gravity", "acceleration": [0, -1, 0]}, {"type": "drag", "coefficient": 0.1},
                       {"type": "wind", "velocity": [1, 0, 0], "coefficient": 0.5},
                       {"type": "turbulence", "strength": 1, "frequency": 2, "scroll": 0.5, "octaves": 3}],
         "render": {"mode": "points", "blend": "additive", "sprite": "solid"}},
        {"capacity": 8, "emitter": {"shape": {"type": "sphere", "radius": 0.5, "surface_only": True}, "rate": 4},
         "affectors": [{"type": "attractor", "position": [0, 1, 0], "strength": 2, "radius": 3, "min_distance": 0.2,
                        "kill_distance": 0.05},
                       {"type": "color_over_life", "stops": [{"at": 0, "color": c}, {"at": 1, "color": [1, 1, 1, 0]}]},
                       {"type": "size_over_life", "stops": [{"at": 0, "scale": 1}, {"at": 0.5, "scale": 2}]},
                       {"type": "rotation", "damping": 0.5}]},
        {"capacity": 8, "emitter": {"shape": {"type": "cone", "angle": 0.5, "radius": 0.1}, "rate": 4},
         "affectors": [{"type": "flipbook", "columns": 2, "rows": 2, "frames": 3, "cycles": 2, "fps": 0}],
         "render": {"mode": "billboard", "blend": "alpha", "sprite": "soft_dot", "texture": 0, "atlas": [2, 2]}},
        {"capacity": 8, "emitter": {"shape": {"type": "ring", "radius": 1, "thickness": 0.1}, "rate": 4},
         "affectors": [{"type": "plane_collision", "normal": [0, 1, 0], "offset": -1, "kill": False,
                        "restitution": 0.5, "friction": 0.1}],
         "render": {"mode": "stretched", "stretch": 0.2}},
        {"capacity": 8, "emitter": {"shape": {"type": "mesh", "mesh": 0}, "rate": 4}, "affectors": []},
        {"capacity": 4, "emitter": {"shape": {"type": "point"}}},
    ]
    for i, emitter in enumerate(emitters):
        d.add("nodes", {"name": "emitter_%d" % i, "translation": [i, 0, 0],
                        "extensions": {"FACET_particle_emitter": emitter}})
    return d.finish()


def outputs():
    files = {SAMPLES / (preset + ".gltf"): sample(preset) for preset in SAMPLES_SPEC}
    files[FUZZ_SEED] = fuzz_seed()
    return files


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="compare with the files instead of writing them")
    args = parser.parse_args()
    stale = []
    for path, text in outputs().items():
        if args.check:
            if not path.is_file() or path.read_text(encoding="utf-8") != text:
                stale.append(path)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        print("wrote", path.relative_to(ROOT))
    if stale:
        for path in stale:
            print("make-particle-samples: %s differs from what the script writes; rerun "
                  "scripts/make-particle-samples.py" % path.relative_to(ROOT), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

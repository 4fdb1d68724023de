#!/usr/bin/env python3
"""Checks docs/schema/FACET_particle_emitter.schema.json (JSON Schema draft
2020-12) against the files that use the extension: every FACET_particle_emitter
of apps/samples/particles/*.gltf and tests/fuzz/corpus/gltf/*.gltf must pass,
and each of a few extensions the loader refuses (tests/gltf/
particle_loader_test.cpp) must fail, so that the schema is neither broken nor
empty. Usage: check_particle_schema.py SOURCE_DIR. Exit 77 (a skip to ctest)
where the jsonschema module is missing (Debian: python3-jsonschema)."""
import json
import sys
from pathlib import Path

try:
    import jsonschema
except ImportError:
    print("check_particle_schema: no jsonschema module (apt-get install python3-jsonschema); skipped")
    sys.exit(77)

# What the loader refuses and a schema can say.
REFUSED = [
    {"capacty": 5},
    {"capacity": 0},
    {"capacity": 2.5},
    {"seed": -1},
    {"preset": "embers"},
    {"integrator": "rk4"},
    {"emitter": {"sped": 1}},
    {"emitter": {"rate": -1}},
    {"emitter": {"life": 0}},
    {"emitter": {"speed": [1, 2, 3]}},
    {"emitter": {"color": [1, 1, 1, 2]}},
    {"emitter": {"color": {"min": [1, 1, 1, 1]}}},
    {"emitter": {"shape": {"type": "box", "radius": 1}}},
    {"emitter": {"shape": {"type": "torus"}}},
    {"emitter": {"shape": {"type": "mesh"}}},
    {"emitter": {"shape": {}}},
    {"emitter": {"rotation": 1e39}},
    {"affectors": [{"type": "plane_collision", "restitution": 1.5}]},
    {"affectors": [{"type": "magnet"}]},
    {"affectors": [{"type": "turbulence", "octaves": 5}]},
    {"affectors": [{"type": "attractor", "min_distance": 0}]},
    {"affectors": [{"type": "color_over_life"}]},
    {"affectors": [{"type": "color_over_life", "stops": []}]},
    {"affectors": [{"type": "drag", "k": 1}]},
    {"render": {"blend": "addative"}},
    {"render": {"texture": -1}},
    {"render": {"atlas": [0, 1]}},
    {"extensions": [1]},
]


def emitters(path):
    doc = json.loads(path.read_text(encoding="utf-8"))
    for i, node in enumerate(doc.get("nodes", [])):
        ext = node.get("extensions", {}).get("FACET_particle_emitter")
        if ext is not None:
            yield "%s: /nodes/%d/extensions/FACET_particle_emitter" % (path.name, i), ext


def main():
    root = Path(sys.argv[1])
    schema = json.loads((root / "docs/schema/FACET_particle_emitter.schema.json").read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    files = sorted((root / "apps/samples/particles").glob("*.gltf")) + sorted((root / "tests/fuzz/corpus/gltf").glob("*.gltf"))
    failures, checked = 0, 0
    for path in files:
        for where, ext in emitters(path):
            checked += 1
            for error in validator.iter_errors(ext):
                failures += 1
                print("%s%s: %s" % (where, "".join("/" + str(p) for p in error.absolute_path), error.message))
    for ext in REFUSED:
        checked += 1
        if validator.is_valid(ext):
            failures += 1
            print("the schema accepts %s, which the loader refuses" % json.dumps(ext))
    if checked < 7 + len(REFUSED):
        print("check_particle_schema: only %d checks; are the samples there?" % checked)
        return 1
    print("check_particle_schema: %d checks, %d failures" % (checked, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

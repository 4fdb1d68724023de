#!/usr/bin/env bash
# Runs the Khronos glTF validator on every glTF file the loader tests write
# (tests/gltf/gltf_builder.h): scripts/validate-test-gltf.sh [build dir] (default
# build/debug, which must have built gltf_tests). The tests run with
# FACET_DUMP_GLTF_DIR set, which copies each file into valid/ (meant to be valid
# glTF 2.0) or invalid/ (broken on purpose); then every valid/ file must have no
# validator error, and the invalid/ ones are listed with what the validator
# says of them. Needs Node.js and the gltf-validator npm package, installed into
# GLTF_VALIDATOR_DIR (default /tmp/gv, outside the repository) when missing.
# A developer's check: CI does not run it (no npm there).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/debug}
validator_dir=${GLTF_VALIDATOR_DIR:-/tmp/gv}
tests="$build/tests/gltf/gltf_tests"
[ -x "$tests" ] || { echo "validate-test-gltf: $tests not built" >&2; exit 2; }
command -v node > /dev/null || { echo "validate-test-gltf: node not found" >&2; exit 2; }
if [ ! -d "$validator_dir/node_modules/gltf-validator" ]; then
  mkdir -p "$validator_dir"
  npm install --prefix "$validator_dir" --no-audit --no-fund gltf-validator > /dev/null
fi

dump=$(mktemp -d /tmp/facet-gltf-dump.XXXXXX)
trap 'rm -rf "$dump"' EXIT
# Only the synthetic tests write files; their own pass or fail is not the question here.
FACET_DUMP_GLTF_DIR="$dump" "$tests" --gtest_filter='-Corpus*:Validator*' > "$dump/tests.log" 2>&1 || true

NODE_PATH="$validator_dir/node_modules" node - "$dump" <<'JS'
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');
const root = process.argv[2];

function files(dir) {
  if (!fs.existsSync(dir)) return [];
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    return e.isDirectory() ? files(p) : (p.endsWith('.gltf') ? [p] : []);
  });
}

async function validate(file) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
        err ? reject(err.toString()) : resolve(new Uint8Array(data)));
    }),
  });
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  return errors.map((m) => `${m.code} ${m.pointer || ''}`.trim());
}

(async () => {
  let bad = 0;
  const valid = files(path.join(root, 'valid'));
  for (const file of valid) {
    const errors = await validate(file);
    if (errors.length > 0) {
      bad++;
      console.log(`INVALID ${path.relative(root, file)}: ${errors.join(', ')}`);
    }
  }
  const invalid = files(path.join(root, 'invalid'));
  let flagged = 0;
  for (const file of invalid) {
    const errors = await validate(file);
    if (errors.length > 0) flagged++;
    console.log(`broken on purpose: ${path.relative(root, file)}: ${errors.length ? errors.slice(0, 3).join(', ') : 'no validator error'}`);
  }
  console.log(`validate-test-gltf: ${valid.length - bad} of ${valid.length} files meant to be valid are valid; ` +
              `${flagged} of ${invalid.length} broken on purpose have validator errors`);
  process.exit(bad === 0 && valid.length > 0 ? 0 : 1);
})();
JS

#!/usr/bin/env bash
# Renders facet's built-in demo scenes on the software backend to PNG files in
# out/: scripts/demo.sh. Installs missing Debian packages and builds facet-render
# (release preset) first.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target facet-render

render=build/release/apps/facet-render/facet-render
mkdir -p out
for scene in cube icosphere triangles sphere10k; do
  "$render" --scene "$scene" --size 640x480 --format XRGB8888 --out "out/$scene.png"
  echo "demo: wrote out/$scene.png"
done
# What a 320x240 SPI panel would get: RGB565 with ordered dither.
"$render" --scene cube --size 320x240 --format RGB565 --dither --out out/cube-rgb565.png
echo "demo: wrote out/cube-rgb565.png"

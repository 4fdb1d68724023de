#!/usr/bin/env bash
# Renders facet's built-in demo scenes, particle systems, and glTF sample models where
# the corpus is beside the checkout (../shared, or FACET_GLTF_CORPUS), on the software
# backend to PNG files in out/: scripts/demo.sh. Installs missing Debian packages and builds
# facet-render (release preset) first.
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
for scene in cube handheld; do
  "$render" --scene "$scene" --size 320x240 --format RGB565 --dither --out "out/$scene-rgb565.png"
  echo "demo: wrote out/$scene-rgb565.png"
done

# Animation (docs/ANIMATION.md), from the models in tests/data/animation: contact
# sheets of a keyframed box, a skinned mesh and morph targets, and a numbered
# sequence of the skinned one.
animated=tests/data/animation/sample-assets
for model in BoxAnimated RiggedSimple AnimatedMorphCube; do
  "$render" "$animated/$model/$model.gltf" --sheet 4x2 --fps 2 --size 200x150 --background 404040 \
    --out "out/anim-$model-sheet.png"
  echo "demo: wrote out/anim-$model-sheet.png"
done
mkdir -p out/rigged-simple
"$render" "$animated/RiggedSimple/RiggedSimple.gltf" --frames 24 --fps 12 --size 320x240 --background 404040 \
  --out 'out/rigged-simple/frame_%04d.png'
echo "demo: wrote out/rigged-simple/frame_0000.png .. frame_0023.png"

# Particles (runtime/particles): the presets side by side, and the glTF samples
# of apps/samples/particles (FACET_particle_emitter) 2 s in; contact sheets of
# the flame carried across by its node's animation, 1/4 s a tile, and of the
# fireworks bursting, fading and bursting again, 1/2 s a tile.
"$render" --scene particles --size 640x480 --out out/particles.png
echo "demo: wrote out/particles.png"
for sample in apps/samples/particles/*.gltf; do
  name=$(basename "${sample%.gltf}")
  "$render" "$sample" --time 2 --size 320x240 --out "out/particles-$name.png"
  echo "demo: wrote out/particles-$name.png"
done
"$render" apps/samples/particles/flame.gltf --time 0.5 --sheet 4x2 --fps 4 --size 200x150 \
  --out out/particles-flame-sheet.png
echo "demo: wrote out/particles-flame-sheet.png"
"$render" apps/samples/particles/fireworks.gltf --time 0.25 --sheet 4x2 --fps 2 --size 200x150 \
  --out out/particles-fireworks-sheet.png
echo "demo: wrote out/particles-fireworks-sheet.png"

corpus=${FACET_GLTF_CORPUS:-../shared/gltf}
if [[ ! -d $corpus/sample-assets ]]; then
  echo "demo: no glTF corpus at $corpus (set FACET_GLTF_CORPUS); skipping the glTF models"
  exit 0
fi
models=(Duck/glTF-Binary/Duck.glb BoxTextured/glTF/BoxTextured.gltf OrientationTest/glTF/OrientationTest.gltf
        MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf)
for model in "${models[@]}"; do
  name=$(basename "${model%.*}")
  "$render" "$corpus/sample-assets/$model" --size 640x480 --background 404040 --out "out/gltf-$name.png"
  echo "demo: wrote out/gltf-$name.png"
done
bench=$corpus/../bench/sphere10k-textured.gltf
if [[ -f $bench ]]; then
  "$render" "$bench" --size 800x480 --out out/gltf-sphere10k-textured.png
  echo "demo: wrote out/gltf-sphere10k-textured.png"
fi

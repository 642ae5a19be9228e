#!/bin/sh
# Renders every picture docs/ shows into docs/images/, with the project's own binary, so the
# docs never carry pasted pictures:
#     docs/render_docs_images.sh [path/to/brougham]      (default: build/brougham)
# The brougham given must sit in its build folder: the shader page's program is built against
# that build, installed into a scratch prefix.
# Needs oiiotool (openimageio-tools) for the close-ups and contact sheets. Pictures are small
# (320 px wide) to keep the repository light; rerun after a change that alters them.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
brougham=${1:-"$root/build/brougham"}
out="$here/images"
scenes="$root/scenes"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
small="--width 320 --height 180"

# docs/views.md: every --view of the showcase.
for view in shaded depth normals uv barycentric overdraw overdraw-heat wireframe tiles; do
    "$brougham" render "$scenes/showcase.toml" $small --view "$view" -o "$out/view_$view.png"
done

# docs/pipeline.md
# (The vertex, depth and shading stages use the view_* pictures above.)
# Setup / snap / top-left rule: the showcase at 64 × 36, its overdraw heat blown up 5× without
# filtering: every pixel inside a closed silhouette is hit exactly as often as surfaces cover it.
"$brougham" render "$scenes/showcase.toml" --width 64 --height 36 --view overdraw-heat \
    -o "$tmp/heat_small.png"
oiiotool "$tmp/heat_small.png" --resample 320x260 -o "$out/stage_raster_heat.png"
"$brougham" render "$scenes/showcase.toml" --width 64 --height 36 -o "$tmp/shaded_small.png"
oiiotool "$tmp/shaded_small.png" --resample 320x180 -o "$out/stage_raster_pixels.png"
# Binning: triangles per 64 × 64 tile.
"$brougham" render "$scenes/showcase.toml" --view tiles -o "$out/stage_binning.png"
# Resolve: 1× vs 4× MSAA, a crop of the cube's edge blown up 4×.
for s in 1 4; do
    "$brougham" render "$scenes/showcase.toml" --set image.samples=$s -o "$tmp/msaa$s.png"
    oiiotool "$tmp/msaa$s.png" --cut 80x60+430+110 --resample 320x240 -o "$out/stage_resolve_${s}x.png"
done
# Shadow mapping: the shadows scene without and with its shadows, then a crop of the cow's
# shadow blown up 4x, with the default 1024² map and with a coarse 256² one (the 3 × 3
# filter's ninths become visible steps).
"$brougham" render "$scenes/shadows.toml" $small --set light.0.shadows=false \
    -o "$out/shadows_off.png"
"$brougham" render "$scenes/shadows.toml" $small -o "$out/shadows_on.png"
for size in 1024 256; do
    "$brougham" render "$scenes/shadows.toml" --set light.0.shadow_map_size=$size \
        -o "$tmp/shadow_$size.png"
    oiiotool "$tmp/shadow_$size.png" --cut 80x60+290+190 --resample 320x240 \
        -o "$out/shadows_pcf_$size.png"
done

# docs/animation.md: the gimbal-lock sequence as a contact sheet (every 8th frame, both cows).
"$brougham" render "$scenes/gimbal_lock.toml" --frames 0:48 -o "$tmp/gimbal_%04d.png"
set --
for f in 0000 0008 0016 0024 0032 0040 0048; do
    oiiotool "$tmp/gimbal_$f.png" --resize 240x120 -o "$tmp/sheet_$f.png"
    set -- "$@" "$tmp/sheet_$f.png"
done
oiiotool "$@" --mosaic:pad=2 1x7 -o "$out/gimbal_contact_sheet.png"

# docs/write-your-own-shader.md: the page's program, followed as the page says (and as
# tests/install/run_doc_example.cmake does): brougham installed into a prefix, the page's files
# and a mesh in an empty folder, built against the package, run on the page's scene.
build=$(dirname "$brougham")
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
mkdir "$tmp/my_toon"
cp "$here"/examples/toon/* "$scenes/meshes/torus.obj" "$tmp/my_toon/"
cmake -S "$tmp/my_toon" -B "$tmp/my_toon/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >/dev/null
cmake --build "$tmp/my_toon/build" >/dev/null
"$tmp/my_toon/build/my_toon" "$tmp/my_toon/toon.toml" "$out/toon.png"

echo "wrote $(ls "$out" | wc -l) images to $out"

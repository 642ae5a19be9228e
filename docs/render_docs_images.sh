#!/bin/sh
# Renders every picture docs/ shows into docs/images/, with the project's own binary, so the
# docs never carry pasted pictures:
#     docs/render_docs_images.sh [path/to/brougham]      (default: build/brougham)
# The brougham given must sit in its build folder: examples/custom_shader is built against that
# build, installed into a scratch prefix.
# Needs oiiotool (openimageio-tools) for the close-ups and contact sheets, and the DejaVu
# fonts (fonts-dejavu-core) for the contact sheet's labels. Pictures are small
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
for view in shaded depth normals uv overdraw overdraw-heat wireframe tiles; do
    "$brougham" render "$scenes/showcase.toml" $small --view "$view" -o "$out/view_$view.png"
done
# The barycentric view on large triangles (a cube and a floor), where each triangle's red,
# green and blue corners are seen: on the showcase's small triangles they blur into noise.
cat > "$tmp/barycentric.toml" <<TOML
[image]
width = 320
height = 180
[camera]
position = [3.0, 2.2, 4.2]
look_at = [0.0, 0.0, 0.0]
fov_y = 40
[[object]]
mesh = "$scenes/meshes/cube.obj"
orientation = { axis = [0, 1, 0], angle = 25 }
[[object]]
mesh = "$scenes/meshes/checker_floor.obj"
position = [0.0, -0.5, 0.0]
scale = 2.0
TOML
"$brougham" render "$tmp/barycentric.toml" --view barycentric -o "$out/view_barycentric.png"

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

# docs/animation.md: the gimbal-lock sequence as a contact sheet, every 8th frame at the scene's
# full 480 × 240 so the roll shows, each labelled with its frame, the two methods, and on frame
# 24 the lock itself.
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf # fonts-dejavu-core
set --
for f in 0 8 16 24 32 40 48; do
    "$brougham" render "$scenes/gimbal_lock.toml" --frames $f:$f -o "$tmp/gimbal_$f.png"
    note=" "
    [ $f = 24 ] && note="y = 90: x and z turn about one axis (gimbal lock)"
    oiiotool "$tmp/gimbal_$f.png" \
        --text:font=$font:x=8:y=20:size=16:color=1,1,1 "frame $f" \
        --text:font=$font:x=8:y=232:size=14:color=1,0.8,0.4 "Euler XYZ, each angle interpolated" \
        --text:font=$font:x=330:y=232:size=14:color=0.6,0.85,1 "quaternion slerp" \
        --text:font=$font:x=90:y=20:size=14:color=1,0.5,0.5 "$note" \
        -o "$tmp/sheet_$f.png"
    set -- "$@" "$tmp/sheet_$f.png"
done
oiiotool "$@" --mosaic:pad=4 1x7 -o "$out/gimbal_contact_sheet.png"

# docs/write-your-own-shader.md: the picture of examples/custom_shader, drawn by the example's own
# program, built as the page says (and as tests/install/run_custom_shader.cmake does): against
# brougham installed into a prefix. It is the example's golden image, pixel for pixel.
build=$(dirname "$brougham")
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$root/examples/custom_shader" -B "$tmp/custom_shader" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >/dev/null
cmake --build "$tmp/custom_shader" >/dev/null
"$tmp/custom_shader/my_brougham" render "$root/examples/custom_shader/scenes/toon_torus.toml" \
    -o "$out/toon.png"

echo "wrote $(ls "$out" | wc -l) images to $out"

#pragma once
// The bodies of the fuzz targets (tests/fuzz/fuzz_*.cpp), callable from ordinary code so the
// regression inputs under tests/fuzz/regressions/ replay through the very same path in the
// normal and sanitizer test suites (tests/robustness_fuzz_regressions_test.cpp).
//
// Contract of every harness: any input at all returns normally. Bad input is allowed to be
// rejected with brougham::Error (what the command line prints as `brougham: error: ...`);
// anything else (a crash, a sanitizer report, another exception type escaping, a hang) is a
// finding. Input layouts, chosen so seeds stay readable text:
//
//   scene          TOML text, then optionally a line "%%SET%%" followed by one `--set`
//                  override per line
//   overrides      one `--set` override per line, applied to a fixed valid scene
//   obj            OBJ text, then optionally a line "%%MTL%%" followed by the MTL text; the
//                  OBJ is written as fuzz.obj and the MTL as fuzz.mtl in a private folder
//                  (so seeds say `mtllib fuzz.mtl`)
//   image_compare  byte 0 picks the extension of both files (png, ppm, tga, bmp, hdr, exr),
//                  bytes 1-2 the length of the first file (little endian, modulo what is
//                  left); the rest is the second file
//   png_texture    a texture file's bytes, given to the PNG texture decoder
//                  (src/image/png_texture_decoder.hpp) under a 64 MiB pixel budget

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace brougham::fuzz {

void run_scene_input(const std::uint8_t* data, std::size_t size);
void run_overrides_input(const std::uint8_t* data, std::size_t size);
void run_obj_input(const std::uint8_t* data, std::size_t size);
void run_image_compare_input(const std::uint8_t* data, std::size_t size);
void run_png_texture_input(const std::uint8_t* data, std::size_t size);

// Splits `text` at the first line equal to `marker`: (before, after); after is empty when
// the marker is absent.
std::pair<std::string_view, std::string_view> split_at_marker(std::string_view text,
                                                              std::string_view marker);

// The lines of `text` (without their '\n'; a trailing '\r' kept, it is input too).
std::vector<std::string> lines_of(std::string_view text);

} // namespace brougham::fuzz

// The module's one exported symbol: the table of its functions (image/oiio_plugin.hpp). Everything
// else in the module is hidden, so its copies of brougham's helpers never meet the program's.

#include "image/oiio_plugin.hpp"

extern "C" __attribute__((visibility("default"))) const brougham::oiio_plugin::Functions*
brougham_oiio_plugin_v1() {
    namespace formats = brougham::formats;
    static const brougham::oiio_plugin::Functions table{formats::write_exr,
                                                        formats::write_oiio_rgb,
                                                        formats::write_oiio_float_image,
                                                        brougham::oiio_plugin::read_image_bytes,
                                                        brougham::oiio_plugin::read_texture_pixels,
                                                        brougham::oiio_plugin::compare,
                                                        brougham::oiio_plugin::color_map,
                                                        formats::read_oiio_metadata};
    return &table;
}

// tinyobjloader compiled from its header, for the fuzz and sanitizer builds only
// (BROUGHAM_VENDORED_PARSERS, see src/CMakeLists.txt): Debian's libtinyobjloader.so is not
// instrumented, so neither libFuzzer's coverage nor ASan/UBSan would see inside it. The normal
// build links the shared library, and this unit compiles to nothing.

#if BROUGHAM_VENDORED_PARSERS
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
#endif

#pragma once
// What tinyobjloader's number reader cannot take. tinyobjloader 2.0.0rc10 reads every number of
// an OBJ or MTL statement with its own tryParseDouble, which accumulates the exponent digit by
// digit in an int: an exponent of 2^31 or more ("1e2147483648") overflows it, which is undefined
// behaviour (found by fuzz_obj; the input is in tests/fuzz/regressions/obj/). No float has such
// an exponent — past e±50 a value is already inf or 0 — so a number written with one is an Error
// at its line and column, found before tinyobjloader reads the text.
//
// A number here is what tryParseDouble would read as one: a digit or '.' then 'e' or 'E', an
// optional sign and the exponent's digits. Lines are split as tinyobjloader splits them (at
// "\n", "\r" or "\r\n"); a comment line (first non-blank '#') is never read as numbers and is
// not checked. The scan looks only at the text's 'e' and 'E' bytes (memchr), so it costs little
// beside the parse.

#include <string>
#include <string_view>

namespace brougham {

// Throws Error at file:line:col of the first such number in `text` (a whole OBJ or MTL file,
// without its byte order mark).
void check_number_exponents(std::string_view text, const std::string& file);

} // namespace brougham

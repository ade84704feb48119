// A PNG writer for figures of few colours (plan.png): one byte a pixel, an
// index into a palette, instead of three. Figures are flat colours, lines
// and text, so they hold far fewer than 256 colours once the anti-aliased
// text's greys are rounded (plan_png.cpp); a third of the bytes to filter
// and deflate is most of what writing plan.png costs (docs/performance.md,
// "Writes"). The chunks are written here, not through libpng; zlib only
// for their CRCs.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace climbcover::io {

// `height` rows of `width` pixels, 3 bytes each in B, G, R order (an OpenCV
// CV_8UC3 Mat's layout), rows `stride` bytes apart, as an 8-bit palette PNG:
// palette in order of first appearance (row by row), every row filtered
// `up`, deflated as runs (deflate_rle.hpp). The same pixels give the same
// bytes. None when the image holds more than 256 colours (the caller then
// writes RGB).
std::optional<std::string> encodePngIndexed(const std::uint8_t* bgr, std::size_t stride, int width, int height);

}  // namespace climbcover::io

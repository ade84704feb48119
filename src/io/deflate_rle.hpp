// A zlib stream (RFC 1950) of one fixed-Huffman deflate block (RFC 1951,
// 3.2.6) whose only matches are runs: distance 1, lengths 3 to 258.
//
// Why not zlib: plan.png's filtered rows are 1.9 MB of which nearly all are
// runs (rows equal to the one above filter to zeros, flat colours to
// constant bytes). zlib's deflate looks at every byte (47 M instructions
// of the demo's 600 M `plan -q`, at level 1 or with Z_RLE alike) and so
// does its adler32; here a run costs one compare per 8 bytes, a code per
// 258 bytes and O(1) of checksum, so the writer's cost follows the figure's
// detail, not its pixel count. The price is the fixed code: literal-heavy
// data (noise) grows by about 1/8 instead of being Huffman-coded; figures
// are not that. Any inflater reads it (tests/io/deflate_rle_test.cpp
// inflates it with zlib).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace climbcover::io {

class RleDeflater {
 public:
  RleDeflater();
  // Appends bytes; runs within them (and continuing the last byte) become matches.
  void bytes(const std::uint8_t* data, std::size_t n);
  // Appends `n` copies of `value`: the same stream as bytes() of them.
  void run(std::uint8_t value, std::size_t n);
  // Ends the block and the stream (adler32); the writer is then spent.
  std::vector<std::uint8_t> finish();

 private:
  void literal(std::uint8_t v);
  void matches(std::size_t n);  // n copies of the last byte, n >= 0
  void put(std::uint64_t code, int bits) {
    acc_ |= code << nbits_;
    nbits_ += bits;
    if (nbits_ >= 32) flush32();
  }
  void flush32();
  void adlerRun(std::uint8_t v, std::size_t n);

  std::vector<std::uint8_t> out_;
  std::uint64_t acc_ = 0;
  int nbits_ = 0;
  int last_ = -1;  // the last byte written, -1 before the first
  std::uint32_t a_ = 1, b_ = 0;
};

}  // namespace climbcover::io

// SHA-256 against the FIPS 180-4 / NIST example vectors, including the
// padding edge cases (55, 56 and 64 bytes) and input fed in odd pieces.
#include <gtest/gtest.h>

#include "io_test_util.hpp"

using namespace climbcover;
using climbcover::iotest::TempDir;

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(io::sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(io::sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(io::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(io::sha256Hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(io::sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // 55 bytes fit the length in the same block, 56 need a second one.
  EXPECT_EQ(io::sha256Hex(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(io::sha256Hex(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
  EXPECT_EQ(io::sha256Hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(Sha256, FileMatchesBytesAndNamesMissingFiles) {
  TempDir t;
  std::string bytes;
  for (int k = 0; k < 200000; ++k) bytes += char(k * 7 + 3);  // crosses the 64 KiB read chunks
  io::writeFile(t / "f.bin", bytes);
  EXPECT_EQ(io::sha256FileHex(t / "f.bin"), io::sha256Hex(bytes));
  iotest::expectInputError([&] { io::sha256FileHex(t / "none.ac"); }, {"none.ac"});
}

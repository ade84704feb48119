// Fuzz entry points (issue 7). Each takes arbitrary bytes, feeds them to one
// reader of user files, and checks the contract every reader promises: the
// input is either accepted, with the result's invariants holding, or refused
// with an InputError. Any other exception, a violated invariant, a crash or a
// sanitizer report is a finding.
//
// The same functions are linked into libFuzzer executables (fuzz_entry.cpp,
// build-fuzz with clang) and into a GoogleTest that replays the committed
// seed corpora and regression inputs in every ordinary build
// (tests/fuzz/replay_test.cpp), so that a fixed finding stays fixed.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace climbcover::fuzz {

// Thrown when an accepted input breaks an invariant of the result.
struct InvariantBroken : std::logic_error {
  using std::logic_error::logic_error;
};

// grid.json text through parseGridJson.
int gridJson(const std::uint8_t* data, std::size_t size);
// A label image through decodeLabelsPng (labels.png) and decodeLabelImage
// (the editor's import, with and without --snap) against a small grid.
int labelImage(const std::uint8_t* data, std::size_t size);
// A rules file through Rules::parse, then classify on a few part names.
int rules(const std::uint8_t* data, std::size_t size);
// A mesh file through importMesh. The first byte picks the extension
// (obj, ply, stl, gltf, glb, ac, off), the rest is the file's content.
int meshImport(const std::uint8_t* data, std::size_t size);

}  // namespace climbcover::fuzz

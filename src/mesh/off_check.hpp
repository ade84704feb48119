// Internal: a structural check of OFF files before assimp reads them.
//
// assimp 5.2's OFF reader reads out of bounds (a segfault, found by
// fuzz_mesh_import) on face lines that claim more indices than they hold,
// and silently drops faces with more than 9 corners. So importMesh first
// checks the file line by line, the way that reader consumes it: an
// optional [ST][C][N]OFF header, the vertex and face counts, one vertex per
// line (at least 3 numbers), one face per line (a corner count from 1 to 9,
// then that many indices below the vertex count, then optional colour
// numbers). Linear in the file size; nothing proportional to the counts is
// allocated.
#pragma once
#include <string>

namespace climbcover::detail {

// True when assimp would read `bytes` (from a file with extension `ext`,
// lower case with the dot) with its OFF reader.
bool looksLikeOff(const std::string& bytes, const std::string& ext);

// Throws InputError(source, ...) naming the line that is malformed.
void checkOff(const std::string& bytes, const std::string& source);

}  // namespace climbcover::detail

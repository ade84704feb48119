// Internal: a structural check of PLY files before assimp reads them.
//
// assimp 5.2's PLY reader loops forever on a file whose header stops before
// `end_header`, and on a body cut inside the face list it builds meshes
// that trip one of its own assertions (an abort). So importMesh first walks
// the whole file here: a complete header, a known format, and every record
// every element declares, with its list counts, present in the body (ASCII:
// enough numbers; binary: enough bytes). The walk is linear in the file's
// size and allocates nothing proportional to the declared counts.
#pragma once
#include <string>

namespace climbcover::detail {

// True when assimp would hand the file to its PLY reader: a .ply extension
// (`ext`, lower case), or content that starts with "ply" in any case,
// whatever follows ("ply(" makes that reader loop for ever).
bool looksLikePly(const std::string& bytes, const std::string& ext);

// Throws InputError(source, ...) naming the element, record or header line
// that is missing or malformed.
void checkPly(const std::string& bytes, const std::string& source);

}  // namespace climbcover::detail

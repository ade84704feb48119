// Internal: the part of mesh import that runs assimp, file -> parts and their
// polygon soups, in this process or in a child process that is allowed to
// crash (assimp_isolated.cpp).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "climbcover/mesh/labelled_mesh.hpp"
#include "soup_repair.hpp"

namespace climbcover::detail {

// What assimp read, before rules and repair: parts[k] (name and material
// only) owns soups[k].
struct RawScene {
  std::vector<MeshPart> parts;
  std::vector<Soup> soups;
  std::size_t triangles = 0;  // triangles in the soups
  double max_abs = 0;         // largest |coordinate| read
};

// Runs assimp on `file` in this process. Throws InputError naming `file`
// when assimp refuses it, it declares more than `max_triangles` faces or a
// vertex is not finite.
RawScene readWithAssimp(const std::string& file, std::size_t max_triangles);

// The same in a forked child: a crash (signal, sanitizer report, abort) or a
// read that outlasts `timeout_s` seconds becomes an InputError naming `file`
// instead of taking the caller down or hanging it.
RawScene readWithAssimpIsolated(const std::string& file, std::size_t max_triangles, double timeout_s);

}  // namespace climbcover::detail

// `climbcover render ASSETS_DIR|PLAN_DIR -o DIR [--only a,b] [--assets DIR]`:
// the paper's figures as PNGs (issue 5). Also used by `demo`, which renders
// its outputs into DIR/render.
#pragma once
#include <filesystem>
#include <vector>

#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/render/figure_set.hpp"
#include "commands.hpp"

namespace climbcover::cli {

void addRender(CLI::App& app, Output& out);

// <figure>.png for every figure: what writeFigures may replace.
const io::FolderKind& figuresFolderKind();

// Writes each figure as dir/<name>.png through an AtomicDir (an existing
// dir is replaced only when every file is written) and returns the paths.
std::vector<std::filesystem::path> writeFigures(const std::filesystem::path& dir,
                                                const std::vector<render::RenderedFile>& files);

}  // namespace climbcover::cli

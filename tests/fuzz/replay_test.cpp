// Replays every committed fuzz input (seed corpora in tests/fuzz/<target>/,
// findings in tests/fuzz/regressions/<target>/ and what searches learnt in
// tests/fuzz/corpus/<target>/, `tools/fuzz --merge`) through the same harness
// the libFuzzer executables run, in the ordinary build and under the
// sanitizer build: a finding, once fixed, stays fixed. The harness throws
// only when a reader breaks its contract (anything but InputError, or an
// accepted input whose result breaks an invariant).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "harness.hpp"

namespace fs = std::filesystem;

namespace {

using Harness = int (*)(const std::uint8_t*, std::size_t);

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path base = fs::path(CLIMBCOVER_SOURCE_DIR) / "tests" / "fuzz";
  for (const fs::path& dir : {base / target, base / "regressions" / target, base / "corpus" / target}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const std::string& target, Harness h, std::size_t min_seeds) {
  const std::vector<fs::path> files = inputs(target);
  EXPECT_GE(files.size(), min_seeds) << "seed corpus of " << target << " missing";
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    try {
      EXPECT_EQ(h(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0) << f;
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

}  // namespace

TEST(FuzzReplay, GridJson) { replay("grid_json", climbcover::fuzz::gridJson, 5); }
TEST(FuzzReplay, LabelImage) { replay("label_image", climbcover::fuzz::labelImage, 5); }
TEST(FuzzReplay, Rules) { replay("rules", climbcover::fuzz::rules, 3); }
TEST(FuzzReplay, MeshImport) { replay("mesh_import", climbcover::fuzz::meshImport, 7); }

#include "climbcover/render/figure_set.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "render_fixture.hpp"
#include "support/error_of.hpp"

using namespace climbcover;
using namespace climbcover::render;
using climbcover::test::errorOf;

namespace {
std::vector<std::string> names(const std::vector<RenderedFile>& files) {
  std::vector<std::string> out;
  for (const RenderedFile& f : files) out.push_back(f.name);
  return out;
}
}  // namespace

TEST(FigureSet, AnAssetsFolderGivesTheGridFigures) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  RenderInput in;
  in.assets = &a;
  in.areas_plan = &p;
  const std::vector<RenderedFile> files = renderFigures(in);
  EXPECT_EQ(names(files), (std::vector<std::string>{"radius", "labels", "areas", "normals", "normals3d", "view3d"}));
  for (const RenderedFile& f : files) {
    const cv::Mat img = cv::imdecode(std::vector<uchar>(f.png.begin(), f.png.end()), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(img.empty()) << f.name;
    EXPECT_EQ(img.type(), CV_8UC3) << f.name;
    EXPECT_EQ(img.cols, f.width) << f.name;
    EXPECT_EQ(img.rows, f.height) << f.name;
    EXPECT_GE(img.cols, 1200) << f.name;
  }
}

TEST(FigureSet, APlanFolderAddsPlanBaselineAndTrack) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a), none = climbcover::testing::renderPlan(a, PlanOrder::none);
  Track t;
  t.samples = {{0, 0.1, 1.0, {}}, {1, 0.12, 1.2, {}}};
  RenderInput in;
  in.assets = &a;
  in.plan = &p;
  in.plan_none = &none;
  in.track = &t;
  EXPECT_EQ(availableFigures(in), figureNames());
  EXPECT_EQ(names(renderFigures(in, {"track", "labels"})), (std::vector<std::string>{"labels", "track"}));
}

TEST(FigureSet, OnlyRefusesUnknownAndUnavailableNames) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  RenderInput in;
  in.assets = &a;
  in.areas_plan = &p;
  const std::string unknown = errorOf([&] { renderFigures(in, {"labels", "fig6"}); });
  EXPECT_NE(unknown.find("--only: unknown figure 'fig6'"), std::string::npos) << unknown;
  const std::string missing = errorOf([&] { renderFigures(in, {"plan"}); });
  EXPECT_NE(missing.find("--only: figure 'plan' needs a plan folder"), std::string::npos) << missing;
}

TEST(FigureSet, TheSameInputGivesTheSameBytes) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  RenderInput in;
  in.assets = &a;
  in.plan = &p;
  const std::vector<RenderedFile> first = renderFigures(in), second = renderFigures(in);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t n = 0; n < first.size(); ++n) EXPECT_TRUE(first[n].png == second[n].png) << first[n].name;
}

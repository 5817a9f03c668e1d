// The label over time (issue 13): a run's frames cut into consecutive
// windows, each labelled alone, and the report's figure and table of them.

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "db/database.hpp"
#include "regime_frames.hpp"
#include "study/input/yaml_input.hpp"
#include "study/run/classify_frames.hpp"

namespace {

using namespace pneumap::test;
using pneumap::Database;

// A horizontal pipe with gas from 0.5 s: the label over time starts there.
const char* scene_text =
    "pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: periodic}\n"
    "particles: {count: 10, diameter: 2.8e-3, init: random}\n"
    "gas: {start: 0.5}\n"
    "time: {duration: 1.0}\n";

// Frames of `frames` renumbered in time from t0, 0.01 s apart.
void append(std::string& csv, std::vector<pneumap::Frame> frames, double t0) {
  for (std::size_t k = 0; k < frames.size(); ++k)
    for (const pneumap::ParticleRecord& p : frames[k].particles)
      csv += fmt::format("{:.6f},{},{:.9g},{:.9g},{:.6g},{:.6g},0\n", t0 + 0.01 * static_cast<double>(k), p.id, p.x,
                         p.y, p.vx, p.vy);
}

// Settling frames before the gas (a slug's), then 0.2 s of a slug from the
// gas start, then 0.3 s of a homogeneous suspension.
std::string slug_then_suspension() {
  const pneumap::PipeGeometry pipe = paper_pipe(true);
  std::string csv = "t,id,x,y,vx,vy,omega\n";
  append(csv, plug(pipe, 3, false, 5), 0.4);
  append(csv, plug(pipe, 4, false, 20), 0.5);
  append(csv, uniform_suspension(pipe, 5, 30), 0.7);
  return csv;
}

TEST(LabelOverTime, EachWindowIsLabelledAloneFromTheStartOn) {
  TempDir dir;
  const std::string frames = dir.write("frames.csv", slug_then_suspension());
  const auto w = pneumap::labels_over_time(frames, paper_pipe(true), 0.5, 0.1);
  ASSERT_EQ(w.size(), 5u);  // 0.5-0.59, ..., 0.9-0.99; the frames before 0.5 are not read
  const char* expected[] = {"slug", "slug", "homogeneous", "homogeneous", "homogeneous"};
  for (std::size_t k = 0; k < w.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(w[k].regime, expected[k]) << w[k].reason;
    EXPECT_EQ(w[k].frames, 10);
    EXPECT_NEAR(w[k].window_start, 0.5 + 0.1 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(w[k].window_end, 0.59 + 0.1 * static_cast<double>(k), 1e-9);
  }
  EXPECT_THROW(pneumap::labels_over_time(frames, paper_pipe(true), 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(pneumap::labels_over_time(frames, paper_pipe(true), 2.0, 0.1), pneumap::SceneInputError);
}

// The report finds each run's frames in its folder (relative to the
// database's), draws a row per run and tabulates the labels' sequence.
TEST(LabelOverTime, TheReportDrawsARowPerRunAndSaysWhenTheLabelSettled) {
  TempDir dir;
  const std::string db_path = (dir / "lot.sqlite").string();
  dir.write("lot/case-a/frames.csv", slug_then_suspension());
  // The second run's frames hold a particle outside its pipe: left out, and said.
  dir.write("lot/case-b/frames.csv", "t,id,x,y,vx,vy,omega\n0.600000,0,0.5,0.07,0,0,0\n");
  {
    Database db(db_path, Database::Mode::read_write);
    const auto study = db.ensure_study("lot", "study: lot\nclassify: {from: 0.8}\n");
    db.add_pending_runs(study, {{"gas.velocity=30;particles.loading=0.08;seed=1", "horizontal", 30.0, 0.08, 500, 2e-6,
                                 1, scene_text},
                                {"gas.velocity=30;particles.loading=0.16;seed=1", "horizontal", 30.0, 0.16, 1000, 2e-6,
                                 1, scene_text}});
    while (const auto c = db.claim_next(study)) {
      pneumap::RunResult result;
      result.status = "done";
      result.wall_seconds = 1;
      result.output_dir = contains(c->case_key, "0.08") ? "lot/case-a" : "lot/case-b";
      result.labels.push_back({"concentration", "2", "homogeneous", 0.9});
      db.finish(c->id, result);
    }
  }
  const Result r = dir.run("report --db " + shell_quote(db_path) + " --out rep");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path out = dir / "rep" / "lot";
  ASSERT_TRUE(fs::exists(out / "label-over-time-horizontal.png"));
  ASSERT_TRUE(fs::exists(out / "label-over-time-horizontal.svg"));
  const std::string data = read_text(out / "label-over-time-horizontal.dat");
  EXPECT_EQ(lines_of(data).size(), 1u + 5u) << data;  // a header, one line per window of the one run read
  EXPECT_TRUE(contains(read_text(out / "label-over-time-horizontal.gp"), "classify.from"));
  const std::string index = read_text(dir / "rep" / "index.html");
  EXPECT_TRUE(contains(index, "slug 0.5-0.69, homogeneous 0.7-0.99")) << index;
  EXPECT_TRUE(contains(index, "0.7 (0.2 after the gas)")) << index;
  EXPECT_TRUE(contains(index, "Left out, their frames.csv unreadable against their stored scene: "
                              "gas.velocity=30;particles.loading=0.16;seed=1.")) << index;
}

}  // namespace

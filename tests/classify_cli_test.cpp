// `pneumap classify` on frames written by hand or by the frame generator,
// and the labels a study run stores.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "classifiers/regime.hpp"
#include "cli_support.hpp"
#include "db/database.hpp"
#include "regime_frames.hpp"

namespace {

using namespace pneumap::test;

// The paper's horizontal pipe as a scene (periodic ends: conveying).
const char* paper_pipe_scene =
    "pipe: {orientation: horizontal, length: 1.0, diameter: 0.04, ends: periodic}\n"
    "particles: {count: 10, diameter: 2.8e-3, init: random}\n"
    "time: {duration: 0.1}\n";

std::string frames_csv(const std::vector<pneumap::Frame>& frames) {
  std::string out = "t,id,x,y,vx,vy,omega\n";
  for (const pneumap::Frame& f : frames)
    for (const pneumap::ParticleRecord& p : f.particles)
      out += fmt::format("{:.6f},{},{:.9g},{:.9g},{:.6g},{:.6g},0\n", f.t, p.id, p.x, p.y, p.vx, p.vy);
  return out;
}

TEST(ClassifyCli, PlainOutputEndsWithTheRegimeAlone) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", paper_pipe_scene);
  const std::string frames = dir.write("frames.csv", frames_csv(plug(paper_pipe(true), 11, true, 4)));
  const Result r = dir.run("classify " + shell_quote(frames) + " --scene " + shell_quote(scene));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "slug") << r.out;
  EXPECT_TRUE(contains(r.out, "largest_spanning_share: ")) << r.out;
  EXPECT_TRUE(contains(r.out, "frames: 4 (t = 0 to 0.03 s)")) << r.out;
  // Statistics read as they mean: counts whole, the rest to 3 significant digits (--json keeps all).
  const std::regex figure(R"(^[A-Za-z_0-9]+: (-?[0-9]+|-?[0-9]*\.?[0-9]+(e[-+][0-9]+)?|nan|inf)$)");
  int statistics = 0;
  for (const std::string& l : lines) {
    if (l.starts_with("classifier:") || l.starts_with("frames:") || l.starts_with("reason:") || l == lines.back()) continue;
    ++statistics;
    ASSERT_TRUE(std::regex_match(l, figure)) << l;
    const std::string value = l.substr(l.find(": ") + 2);
    std::size_t digits = 0;
    bool leading = true;
    for (char c : value.substr(0, value.find('e'))) {
      if (!std::isdigit(static_cast<unsigned char>(c))) continue;
      if (leading && c == '0') continue;
      leading = false;
      ++digits;
    }
    if (value.find('.') != std::string::npos) EXPECT_LE(digits, 3u) << l;
  }
  EXPECT_GT(statistics, 20);
}

TEST(ClassifyCli, JsonHasTheLabelConfidenceAndEveryStatistic) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", paper_pipe_scene);
  const std::string frames = dir.write("frames.csv", frames_csv(dunes(paper_pipe(true), 5, 5)));
  const Result r = dir.run("classify " + shell_quote(frames) + " --scene " + shell_quote(scene) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  dir.write("out.json", r.out);
  const Json j = read_json(dir / "out.json");
  ASSERT_TRUE(j.get("regime"));
  EXPECT_EQ(j.get("regime")->string, "dunes");
  EXPECT_DOUBLE_EQ(number_of(j, "confidence"), 1.0);
  EXPECT_EQ(j.get("classifier")->string, "concentration");
  const Json* stats = j.get("statistics");
  ASSERT_TRUE(stats);
  for (const char* name : {"suspended_share", "heap_share", "heap_cover", "layer_share", "axial_cv_excess",
                           "dense_regions", "persistence", "centroid_height", "largest_spanning_share"})
    EXPECT_TRUE(stats->get(name)) << name;
  EXPECT_GE(number_of(*stats, "heap_share"), 0.2);
  // The mean axial profile sums to the particle count.
  const Json* axial = j.get("axial_profile");
  ASSERT_TRUE(axial);
  double sum = 0;
  for (const Json& v : axial->items) sum += v.number;
  EXPECT_NEAR(sum, number_of(*stats, "particles_classified"), 1e-6);
}

// --from picks the window; a window that holds no frame is bad input.
TEST(ClassifyCli, WindowWithNoFrameIsBadInput) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", paper_pipe_scene);
  const std::string frames = dir.write("frames.csv", frames_csv(uniform_suspension(paper_pipe(true), 3, 3)));
  const Result late = dir.run("classify " + shell_quote(frames) + " --scene " + shell_quote(scene) + " --from 0.5");
  EXPECT_EQ(late.code, 2);
  EXPECT_TRUE(contains(late.err, "frames.csv")) << late.err;
  EXPECT_TRUE(contains(late.err, "--from")) << late.err;
  EXPECT_TRUE(contains(late.err, "from t = 0 to 0.02 s")) << late.err;
  const Result last = dir.run("classify " + shell_quote(frames) + " --scene " + shell_quote(scene) + " --from 0.02");
  EXPECT_EQ(last.code, 0) << last.err;
  EXPECT_TRUE(contains(last.out, "frames: 1 (t = 0.02 to 0.02 s)")) << last.out;
}

TEST(ClassifyCli, ParticleOutsideThePipeNamesFileAndLine) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", paper_pipe_scene);
  const std::string frames =
      dir.write("frames.csv", "t,id,x,y,vx,vy,omega\n0,0,0.5,0.02,1,0,0\n0,1,0.5,0.045,1,0,0\n0,2,0.6,0.01,1,0,0\n");
  const Result r = dir.run("classify " + shell_quote(frames) + " --scene " + shell_quote(scene));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(names(r.err, "frames.csv", 3, "")) << r.err;
  EXPECT_TRUE(contains(r.err, "particle 1")) << r.err;
  EXPECT_TRUE(contains(r.err, "outside the pipe")) << r.err;
}

TEST(ClassifyCli, OneParticleIsUnclassified) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", paper_pipe_scene);
  const std::string frames = dir.write("frames.csv", "t,id,x,y,vx,vy,omega\n0,0,0.5,0.02,1,0,0\n");
  const Result r = dir.run("classify " + shell_quote(frames) + " --scene " + shell_quote(scene));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines_of(r.out).back(), "unclassified");
}

TEST(ClassifyCli, BadFramesFilesAreBadInput) {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", paper_pipe_scene);
  const Result missing = dir.run("classify nowhere.csv --scene " + shell_quote(scene));
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.err, "nowhere.csv")) << missing.err;
  const std::string bad = dir.write("bad.csv", "t,id,x,y,vx,vy,omega\n0,0,0.5,0.02,1,0,0\n0,1,0.5,oops,1,0,0\n");
  const Result r = dir.run("classify " + shell_quote(bad) + " --scene " + shell_quote(scene));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(names(r.err, "bad.csv", 3, "")) << r.err;
  const std::string backwards =
      dir.write("back.csv", "t,id,x,y,vx,vy,omega\n0.1,0,0.5,0.02,1,0,0\n0.0,0,0.5,0.02,1,0,0\n");
  const Result b = dir.run("classify " + shell_quote(backwards) + " --scene " + shell_quote(scene));
  EXPECT_EQ(b.code, 2);
  EXPECT_TRUE(names(b.err, "back.csv", 3, "")) << b.err;
  const Result no_scene = dir.run("classify " + shell_quote(bad) + " --scene missing.yaml");
  EXPECT_EQ(no_scene.code, 2);
}

// A study run labels every case: the label (classifier and version) in
// labels, the statistics in metrics, the per-frame statistics in series,
// the regime in summary.json; and `pneumap classify` on the case's frames
// and scene.yaml gives the same label.
TEST(ClassifyCli, StudyRunStoresLabelsMetricsAndSeries) {
  TempDir dir;
  dir.write("base.yaml",
            "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04, ends: periodic}\n"
            "particles: {count: 60, init: random, seed: 2}\n"
            "time: {duration: 0.06}\noutput: {every: 0.01}\n");
  const std::string study = dir.write("study.yaml", "study: labelled\nscene: base.yaml\n"
                                                    "sweep: {particles.count: [60, 200]}\nclassify: {from: 0.03}\n");
  const Result r = dir.run("run " + shell_quote(study) + " -j 2");
  ASSERT_EQ(r.code, 0) << r.err;
  pneumap::Database db((dir / "results/labelled.sqlite").string(), pneumap::Database::Mode::read_only);
  const auto labels = db.query(
      "SELECT r.case_key, l.classifier, l.classifier_version, l.regime, l.confidence FROM labels l "
      "JOIN runs r ON r.id = l.run_id ORDER BY r.case_key");
  ASSERT_EQ(labels.rows.size(), 2u);
  for (const auto& row : labels.rows) {
    EXPECT_EQ(*row[1], "concentration");
    EXPECT_EQ(*row[2], pneumap::classifier_version);
    const std::string folder = (dir / "results/labelled" / *row[0]).string();
    const Result again = dir.run("classify " + shell_quote(folder + "/frames.csv") + " --scene " +
                                 shell_quote(folder + "/scene.yaml") + " --from 0.03");
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(lines_of(again.out).back(), *row[3]) << *row[0];
    const Json summary = read_json(fs::path(folder) / "summary.json");
    ASSERT_TRUE(summary.get("regime")) << folder;
    EXPECT_EQ(summary.get("regime")->string, *row[3]);
  }
  // Frames at 0.03, 0.04, 0.05, 0.06 s: four classified.
  EXPECT_EQ(*db.query("SELECT MIN(value) || ',' || MAX(value) FROM metrics WHERE name = 'classified_frames'")
                 .rows.at(0)
                 .at(0),
            "4.0,4.0");
  EXPECT_EQ(*db.query("SELECT COUNT(DISTINCT name) >= 8 FROM metrics WHERE name IN ('suspended_share', "
                      "'dense_share', 'heap_share', 'layer_share', 'axial_cv', 'axial_cv_excess', "
                      "'centroid_height', 'dense_regions', 'confidence')")
                 .rows.at(0)
                 .at(0),
            "1");
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM series WHERE name = 'suspended_share'").rows.at(0).at(0), "8");
  // Every recorded frame's mean solids velocity (0 to 0.06 s: 7 frames per
  // run), the last frame kept as the snapshot, the folder in the row.
  EXPECT_EQ(*db.query("SELECT COUNT(*) FROM series WHERE name = 'mean_solids_velocity'").rows.at(0).at(0), "14");
  EXPECT_EQ(*db.query("SELECT COUNT(*) || ',' || MIN(t) FROM snapshots").rows.at(0).at(0), "260,0.06");
  for (const auto& row : db.query("SELECT output_dir FROM runs").rows)
    EXPECT_TRUE(fs::exists(dir / "results" / *row[0] / "frames.csv")) << *row[0];
  // The overview shows the regime.
  const Result overview = dir.run("query --db results/labelled.sqlite");
  EXPECT_TRUE(contains(overview.out, "," + *labels.rows[0][3] + ",")) << overview.out;
}

// classify.from at or after the end of a case is refused before anything runs.
TEST(ClassifyCli, StudyWindowAfterTheEndIsBadInput) {
  TempDir dir;
  dir.write("base.yaml", "pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                         "particles: {count: 20, init: random}\ntime: {duration: 0.05}\n");
  const std::string study =
      dir.write("study.yaml", "study: late\nscene: base.yaml\nsweep: {particles.count: [20]}\nclassify:\n  from: 0.1\n");
  const Result r = dir.run("run " + shell_quote(study));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(names(r.err, "study.yaml", 5, "classify.from")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "results/late.sqlite"));
}


// `pneumap sim --classify-from`: the label on stdout and in summary.json;
// a window after the end is bad input before anything runs.
TEST(ClassifyCli, SimClassifiesItsOwnFrames) {
  TempDir dir;
  const std::string scene = dir.write("s.yaml", "pipe: {orientation: vertical, length: 0.2, diameter: 0.04, ends: periodic}\n"
                                                "particles: {count: 40, init: random, seed: 4}\n"
                                                "time: {duration: 0.03}\noutput: {every: 0.01}\n");
  const Result r = dir.run("sim " + shell_quote(scene) + " --out out --quiet --classify-from 0.01");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json summary = read_json(dir / "out/summary.json");
  ASSERT_TRUE(summary.get("regime"));
  EXPECT_EQ(lines_of(r.out).back(), summary.get("regime")->string);
  const Json* c = summary.get("classification");
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(number_of(*c, "frames"), 3);  // 0.01, 0.02, 0.03
  EXPECT_EQ(c->get("classifier")->string, "concentration");

  const Result late = dir.run("sim " + shell_quote(scene) + " --out late --quiet --classify-from 0.5");
  EXPECT_EQ(late.code, 2);
  EXPECT_TRUE(contains(late.err, "--classify-from")) << late.err;
  EXPECT_FALSE(fs::exists(dir / "late/summary.json"));
  // Without the flag there is no label.
  const Result plain = dir.run("sim " + shell_quote(scene) + " --out plain --quiet");
  EXPECT_EQ(plain.code, 0);
  EXPECT_FALSE(read_json(dir / "plain/summary.json").get("regime"));
}


// The pressure-drop series holds means over the fluid steps between
// frames, so they compose: recorded every 0.01 s or every 0.05 s, the same
// run's mean over 0.1-0.4 s is the same (a single step's drop swings by
// tens of per cent, so instantaneous values would not agree). And it is
// the bed's weight over the cross-section, roughly: the bed is still
// settling into suspension in its first 0.4 s (the fluidised-bed tests
// check the balance to 1 % over longer runs).
TEST(ClassifyCli, PressureDropSeriesIsTheMeanBetweenFrames) {
  TempDir dir;
  dir.write("study.yaml", "study: fb\nscene:\n"
                          "  pipe: {orientation: vertical, length: 0.2, diameter: 0.04, ends: periodic}\n"
                          "  particles: {count: 200, init: random, seed: 5}\n"
                          "  gas: {velocity: 3.0, start: 0.0, cell: 4.0e-3}\n"
                          "  time: {duration: 0.4, fluid_dt: 1.0e-4}\n"
                          "sweep: {output.every: [0.01, 0.05]}\n");
  const Result r = dir.run("run study.yaml -j 2");
  ASSERT_EQ(r.code, 0) << r.err;
  pneumap::Database db((dir / "results/fb.sqlite").string(), pneumap::Database::Mode::read_only);
  const auto means = db.query("SELECT r.case_key, AVG(s.value), COUNT(*) FROM series s JOIN runs r ON r.id = s.run_id "
                              "WHERE s.name = 'pressure_drop' AND s.t > 0.1 + 1e-9 GROUP BY r.id ORDER BY r.case_key");
  ASSERT_EQ(means.rows.size(), 2u);
  EXPECT_EQ(*means.rows[0][2], "30");  // every 0.01 s: 0.11 ... 0.40
  EXPECT_EQ(*means.rows[1][2], "6");   // every 0.05 s: 0.15 ... 0.40
  const double fine = std::stod(*means.rows[0][1]), coarse = std::stod(*means.rows[1][1]);
  EXPECT_NEAR(fine / coarse, 1.0, 1e-9);
  const double weight_over_area = 200 * 1123 * std::numbers::pi / 6 * std::pow(2.8e-3, 3) * 9.81 / (0.04 * 2.8e-3);
  EXPECT_NEAR(fine / weight_over_area, 1.0, 0.25);
}


// An unstable case of a sweep is recorded as unstable with its reason and
// diagnostics, and nothing that reads as a result: no label, no series, no
// snapshot. Its stable neighbour has all three.
TEST(ClassifyCli, UnstableCaseStoresNoResult) {
  TempDir dir;
  dir.write("study.yaml", "study: mixed\nscene:\n"
                          "  pipe: {orientation: horizontal, length: 0.2, diameter: 0.04}\n"
                          "  particles: {count: 50, init: random, seed: 3}\n"
                          "  gas: {velocity: 20.0, start: 0.0}\n"
                          "  time: {duration: 0.02}\n  output: {every: 0.005}\n"
                          "sweep: {time.fluid_dt: [1.0e-4, 5.0e-4]}\n");
  const Result r = dir.run("run study.yaml -j 2");
  EXPECT_EQ(r.code, 3) << r.err;
  pneumap::Database db((dir / "results/mixed.sqlite").string(), pneumap::Database::Mode::read_only);
  const auto rows = db.query(
      "SELECT r.status, (SELECT COUNT(*) FROM labels l WHERE l.run_id = r.id), "
      "(SELECT COUNT(*) FROM series s WHERE s.run_id = r.id), (SELECT COUNT(*) FROM snapshots s WHERE s.run_id = r.id), "
      "r.message FROM runs r ORDER BY r.case_key");
  ASSERT_EQ(rows.rows.size(), 2u);
  EXPECT_EQ(*rows.rows[0][0], "done");
  EXPECT_EQ(*rows.rows[0][1], "1");
  EXPECT_NE(*rows.rows[0][2], "0");
  EXPECT_EQ(*rows.rows[0][3], "50");
  EXPECT_EQ(*rows.rows[1][0], "unstable");
  EXPECT_EQ(*rows.rows[1][1], "0");
  EXPECT_EQ(*rows.rows[1][2], "0");
  EXPECT_EQ(*rows.rows[1][3], "0");
  EXPECT_TRUE(contains(*rows.rows[1][4], "CFL")) << *rows.rows[1][4];
}

}  // namespace

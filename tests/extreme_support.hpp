#pragma once
// What the stiff-and-extreme command-line tests share: a small scene in
// parts, and the checks every outcome must pass. A case either runs clean
// (status ok, every number finite, the deepest overlap under 10 % of d) or
// stops as unstable (exit 3, a reason, no result written as if it were
// one); a refused one (exit 2) names the file, the line and the key.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli_support.hpp"

namespace pneumap::test {

// "Clean" leaves room for Table 1's soft spring but not for particles
// sinking into each other: the engine itself stops only at 0.5 d.
inline constexpr double clean_overlap_ratio = 0.1;

// A settling bed of 200 particles in a 0.1 m horizontal pipe (Table 1
// otherwise), 0.01 s, a frame every 0.005 s. Each block is its lines,
// indented, without the block's own name; an empty block is left out.
struct Scene {
  double length = 0.1;
  std::string particles = "  count: 200\n  init: block\n";
  std::string contact, wall, gas;
  std::string time = "  duration: 0.01\n";
  std::string yaml() const {
    std::string y = fmt::format("name: extreme\npipe:\n  orientation: horizontal\n  length: {}\n  diameter: 0.04\n",
                                length);
    y += "particles:\n" + particles;
    if (!contact.empty()) y += "contact:\n" + contact;
    if (!wall.empty()) y += "wall:\n" + wall;
    if (!gas.empty()) y += "gas:\n" + gas;
    y += "time:\n" + time + "output:\n  every: 0.005\n";
    return y;
  }
};

// The 1-based line of the first line of `yaml` that starts with `start`.
inline int line_starting(const std::string& yaml, const std::string& start) {
  const std::vector<std::string> ls = lines_of(yaml);
  for (std::size_t i = 0; i < ls.size(); ++i)
    if (ls[i].rfind(start, 0) == 0) return static_cast<int>(i) + 1;
  ADD_FAILURE() << "no line starts with '" << start << "' in:\n" << yaml;
  return 0;
}

// Nulls in summary.json: JSON has no NaN, so the writer puts null for a
// non-finite number; only these fields may be null by design.
inline void collect_nulls(const Json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.kind == Json::Kind::null) out.push_back(path);
  for (const auto& [k, v] : j.members) collect_nulls(v, path.empty() ? k : path + "." + k, out);
  for (const Json& v : j.items) collect_nulls(v, path + "[]", out);
}

inline void expect_no_hidden_non_finite(const Json& summary) {
  // (gas.pressure_noise_ratio: null when the mean drop is 0, docs/cli.md.)
  static const std::set<std::string> may_be_null = {"stability.max_cfl", "stability.energy_drift",
                                                    "gas.pressure_noise_ratio"};
  std::vector<std::string> nulls;
  collect_nulls(summary, "", nulls);
  for (const std::string& n : nulls)
    EXPECT_TRUE(may_be_null.count(n)) << "summary.json: " << n << " is null (a non-finite number written as null)";
}

// Every field of every row of a CSV file is a finite number; returns the
// first column of the last row (the time of the last frame), or -1.
inline double expect_finite_csv(const fs::path& file, const std::string& header) {
  const std::vector<std::string> rows = lines_of(read_text(file));
  EXPECT_FALSE(rows.empty()) << file << " is missing or empty";
  if (rows.empty()) return -1;
  EXPECT_EQ(rows[0], header) << file;
  double last_t = -1;
  int bad = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::stringstream ss(rows[r]);
    std::string f;
    for (int col = 0; std::getline(ss, f, ','); ++col) {
      char* end = nullptr;
      const double v = std::strtod(f.c_str(), &end);
      const bool ok = !f.empty() && *end == '\0' && std::isfinite(v);
      if (!ok && bad++ < 5) ADD_FAILURE() << file.filename() << " row " << r << ": '" << f << "' in: " << rows[r];
      if (col == 0) last_t = v;
    }
  }
  return last_t;
}

struct Outcome {
  Result cli;
  Json summary;
  std::string scene_path;
};

// Runs `pneumap sim` on the scene in `dir` and checks the files whatever
// the outcome: summary.json parses with no hidden non-finite number,
// frames.csv and gas.csv (when the scene has gas) hold finite numbers.
inline Outcome run_sim(const TempDir& dir, const std::string& yaml) {
  Outcome o;
  o.scene_path = dir.write("scene.yaml", yaml);
  o.cli = dir.run("sim " + shell_quote(o.scene_path) + " --out out --quiet");
  if (o.cli.code != 0 && o.cli.code != 3) return o;
  EXPECT_NO_THROW(o.summary = read_json(dir / "out/summary.json")) << "summary.json does not parse";
  expect_no_hidden_non_finite(o.summary);
  const double last_frame = expect_finite_csv(dir / "out/frames.csv", "t,id,x,y,vx,vy,omega");
  if (yaml.find("\ngas:") != std::string::npos) expect_finite_csv(dir / "out/gas.csv", "t,i,j,x,y,u,v,p,eps");
  // An unstable run's frames end before the step it was stopped at: none
  // is recorded from the state that broke.
  if (o.cli.code == 3 && o.summary.get("unstable_time")) {
    EXPECT_LE(last_frame, number_of(o.summary, "unstable_time") + 1e-6);
  }
  return o;
}

inline std::string status_of(const Json& j) {
  const Json* s = j.get("status");
  return s && s->kind == Json::Kind::string ? s->string : "(none)";
}

inline double stability_number(const Json& j, const char* key) {
  const Json* st = j.get("stability");
  if (!st) {
    ADD_FAILURE() << "summary.json has no \"stability\"";
    return 0;
  }
  return number_of(*st, key);
}

// Clean: exit 0, status ok, no reason, the deepest overlap under 10 % of d.
inline void expect_clean(const Outcome& o) {
  ASSERT_EQ(o.cli.code, 0) << "stderr:\n" << o.cli.err;
  EXPECT_EQ(status_of(o.summary), "ok");
  EXPECT_FALSE(o.summary.get("reason"));
  EXPECT_LT(stability_number(o.summary, "max_overlap_ratio"), clean_overlap_ratio);
  EXPECT_TRUE(std::isfinite(number_of(o.summary, "kinetic_energy")));
}

// Unstable: exit 3, status unstable with a reason that says `why`, stopped
// before the end, and no label (a stopped run is no result).
inline void expect_unstable(const Outcome& o, double duration, const std::string& why) {
  ASSERT_EQ(o.cli.code, 3) << "stderr:\n" << o.cli.err;
  EXPECT_TRUE(contains(o.cli.err, "unstable")) << o.cli.err;
  EXPECT_EQ(status_of(o.summary), "unstable");
  const Json* reason = o.summary.get("reason");
  ASSERT_TRUE(reason && reason->kind == Json::Kind::string);
  EXPECT_TRUE(contains(reason->string, why)) << reason->string;
  EXPECT_LT(number_of(o.summary, "simulated_seconds"), duration);
  EXPECT_FALSE(o.summary.get("regime"));
}

// Refused: exit 2 before any work, naming the file, `line` and `key`, and
// saying `words`; nothing is written.
inline void expect_refused(const TempDir& dir, const Outcome& o, int line, const std::string& key,
                           const std::vector<std::string>& words) {
  EXPECT_EQ(o.cli.code, 2) << "stderr:\n" << o.cli.err;
  EXPECT_TRUE(names(o.cli.err, o.scene_path, line, key)) << "no line names " << o.scene_path << ":" << line << " "
                                                         << key << "; stderr:\n" << o.cli.err;
  for (const std::string& w : words) EXPECT_TRUE(contains(o.cli.err, w)) << "stderr lacks '" << w << "':\n" << o.cli.err;
  EXPECT_FALSE(fs::exists(dir / "out/summary.json"));
}

}  // namespace pneumap::test

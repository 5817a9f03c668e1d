#include "reports/report.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <map>

#include "db/database.hpp"
#include "reports/error_vs_runtime.hpp"
#include "reports/figure.hpp"
#include "reports/gnuplot.hpp"
#include "reports/label_over_time.hpp"
#include "reports/phase_diagram.hpp"
#include "reports/report_data.hpp"
#include "reports/sensitivity.hpp"
#include "reports/snapshots.hpp"
#include "reports/stability_map.hpp"
#include "reports/time_series.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

std::string html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// A run's warnings (the warnings table), each on a line of its own under
// its status.
std::string warnings_html(const StudyRun& r) {
  std::string out;
  for (const std::string& w : r.warnings) out += "<br><small class=\"warning\">warning: " + html(w) + "</small>";
  return out;
}

// A figure's links: the SVG shown, the PNG, script and data beside it.
std::string figure_html(const std::string& study_dir, const Figure& f, bool thumbnail) {
  const std::string base = study_dir + "/" + (f.folder.empty() ? "" : f.folder + "/") + f.stem;
  std::string links = fmt::format("<a href=\"{0}.svg\">svg</a> · <a href=\"{0}.png\">png</a> · <a href=\"{0}.gp\">gnuplot "
                                  "script</a>",
                                  html(base));
  if (!f.data.empty())
    links += fmt::format(" · <a href=\"{}/{}{}\">data</a>", html(study_dir), f.folder.empty() ? "" : html(f.folder) + "/",
                         html(f.data));
  if (thumbnail)
    return fmt::format("<figure class=\"thumb\"><a href=\"{0}.svg\"><img src=\"{0}.png\" alt=\"{1}\"></a>"
                       "<figcaption>{1}<br>{2}</figcaption></figure>\n",
                       html(base), html(f.title), links);
  std::string table;
  for (std::size_t r = 0; r < f.table.size(); ++r) {
    table += "<tr>";
    for (const std::string& cell : f.table[r]) table += (r == 0 ? "<th>" : "<td>") + html(cell) + (r == 0 ? "</th>" : "</td>");
    table += "</tr>\n";
  }
  if (!table.empty()) table = "<table>\n" + table + "</table>\n";
  return fmt::format("<figure><h3>{}</h3><img src=\"{}.svg\" alt=\"{}\"><figcaption>{} {}</figcaption>{}</figure>\n",
                     html(f.title), html(base), html(f.title), html(f.caption), links, table);
}

// A sweep in progress: what is finished, what is not, and that the figures
// show the finished runs only. Nothing for a finished sweep.
std::string progress_html(const std::vector<StudyRun>& runs) {
  std::map<std::string, std::vector<std::string>> waiting;  // status -> case keys
  for (const StudyRun& r : runs)
    if (still_to_run(r)) waiting[r.status].push_back(r.case_key.empty() ? "base" : r.case_key);
  if (waiting.empty()) return {};
  std::size_t open = 0;
  std::string lists;
  const std::pair<const char*, const char*> said[] = {
      {"running", "running now"},
      {"stopped", "stopped, to go on from its checkpoint at the next <code>pneumap run</code>"},
      {"pending", "pending"}};
  for (const auto& [status, words] : said) {
    const auto it = waiting.find(status);
    if (it == waiting.end()) continue;
    open += it->second.size();
    // A long sweep's list is cut short: the table below names every run.
    constexpr std::size_t named = 8;
    std::string keys;
    for (std::size_t k = 0; k < std::min(named, it->second.size()); ++k)
      keys += (keys.empty() ? "" : ", ") + fmt::format("<code>{}</code>", html(it->second[k]));
    if (it->second.size() > named) keys += fmt::format(" and {} more", it->second.size() - named);
    lists += fmt::format("<li>{} {}: {}</li>\n", it->second.size(), words, keys);
  }
  return fmt::format("<div class=\"progress\"><p><b>Sweep in progress: {} of {} runs finished, {} still to run.</b> "
                     "The figures show the finished runs (the phase diagram marks the others \"still to run\"); "
                     "run <code>pneumap report</code> again to bring them up to date.</p>\n<ul>\n{}</ul></div>\n",
                     runs.size() - open, runs.size(), open, lists);
}

const char* style_sheet =
    "body{font-family:sans-serif;margin:2em;max-width:1600px;color:#222}"
    "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:3px 7px;text-align:left}"
    "th{background:#f0f0f0}td.num{text-align:right}tr.differs td{background:#fde8e8}tr.agrees td{background:#e8f6e8}"
    "figure{margin:1em 0}figure img{max-width:100%;border:1px solid #eee}"
    "figure.thumb{display:inline-block;width:300px;vertical-align:top;margin:0.5em}figure.thumb img{width:300px}"
    "figcaption{font-size:85%;color:#555}pre{background:#f7f7f7;padding:1em;overflow:auto}"
    "div.progress{background:#fff6dd;border:1px solid #e0c060;padding:0 1em;margin:1em 0}"
    "span.swatch{display:inline-block;width:0.8em;height:0.8em;margin-right:0.4em;vertical-align:-0.05em}"
    "span.label{white-space:nowrap}table.runs td code{word-break:break-all}div.wide{overflow-x:auto}";

}  // namespace

ReportSummary write_report(const ReportOptions& opt) {
  const std::optional<std::string> gnuplot = find_gnuplot();
  if (!gnuplot)
    throw GnuplotMissing("gnuplot is not installed (not found on PATH): install the Debian package gnuplot-nox "
                         "(apt-get install gnuplot-nox), or gnuplot");
  if (!fs::exists(opt.db_path)) throw ReportInputError(opt.db_path + ": no such database");
  Database db(opt.db_path, Database::Mode::read_only);
  if (const int v = db.schema_version(); v < Database::schema_version_snapshots)
    throw ReportInputError(fmt::format("{}: schema version {}, older than {} (it lacks the runs' last frames): "
                                       "`pneumap run` on it upgrades it in place",
                                       opt.db_path, v, Database::schema_version_snapshots));

  const std::vector<PeerPoint> peers = opt.peers.empty() ? std::vector<PeerPoint>{} : read_peers(opt.peers);
  std::vector<StudyRecord> studies = db.studies();
  if (studies.empty()) throw ReportInputError(opt.db_path + ": the database holds no study (run one with pneumap run)");
  if (!opt.study.empty()) {
    const auto it = std::find_if(studies.begin(), studies.end(), [&](const StudyRecord& s) { return s.name == opt.study; });
    if (it == studies.end()) {
      std::string names;
      for (const StudyRecord& s : studies) names += (names.empty() ? "" : ", ") + s.name;
      throw ReportInputError(fmt::format("{}: --study {}: no such study (the database holds: {})", opt.db_path,
                                         opt.study, names));
    }
    studies = {*it};
  }

  ReportSummary summary;
  const std::string db_dir = fs::path(opt.db_path).parent_path().string();  // where the runs' output_dir start
  fs::create_directories(opt.out_dir);
  std::string body;
  std::string contents;
  for (const StudyRecord& rec : studies) {
    ReportStudy study;
    study.id = rec.id;
    study.name = rec.name;
    study.runs = db.study_runs(rec.id);
    if (study.runs.empty()) {
      // A study recorded with no cases: named alone it is an error, among others it is said and skipped.
      if (studies.size() == 1) throw ReportInputError(fmt::format("{}: study {} has no runs", opt.db_path, rec.name));
      body += fmt::format("<h2 id=\"{0}\">Study {0}</h2>\n<p>No runs recorded.</p>\n", html(rec.name));
      contents += fmt::format("<li><a href=\"#{0}\">{0}</a> (no runs)</li>\n", html(rec.name));
      continue;
    }
    for (const StudyRun& r : study.runs) study.pipes.push_back(pipe_of_scene(r.scene));
    const std::string study_dir = file_stem(rec.name);
    const std::string dir = (fs::path(opt.out_dir) / study_dir).string();
    ++summary.studies;
    summary.runs += static_cast<int>(study.runs.size());
    summary.still_to_run += static_cast<int>(std::count_if(study.runs.begin(), study.runs.end(), still_to_run));

    // The figures: drawn as they are written.
    std::vector<Figure> main_figures, series_figures;
    auto draw = [&](const Figure& f, std::vector<Figure>& into) {
      run_gnuplot(*gnuplot, f.folder.empty() ? dir : dir + "/" + f.folder, f.stem + ".gp");
      into.push_back(f);
      ++summary.figures;
    };
    for (bool horizontal : {true, false})
      if (auto f = phase_diagram(study, horizontal, dir)) draw(*f, main_figures);
    for (bool horizontal : {true, false})
      if (auto f = sensitivity_panels(db, study, horizontal, dir)) draw(*f, main_figures);
    for (bool horizontal : {true, false})
      if (auto f = label_over_time(study, rec.spec, db_dir, horizontal, dir)) draw(*f, main_figures);
    if (auto f = stability_map(study, dir)) draw(*f, main_figures);
    const std::optional<Figure> error_plot = error_vs_runtime(db, study, rec.spec, dir, peers);
    if (error_plot) draw(*error_plot, main_figures);
    for (bool horizontal : {true, false})
      if (auto f = snapshot_panels(db, study, horizontal, dir,
                                   opt.snapshot_colour == "speed" ? SnapshotColour::speed : SnapshotColour::regime))
        draw(*f, main_figures);
    std::map<std::int64_t, std::string> series_of;
    for (const StudyRun& r : study.runs)
      if (auto f = time_series(db, r, dir)) {
        draw(*f, series_figures);
        series_of[r.id] = study_dir + "/series/" + f->stem;
      }

    // Agreement with the expected labels.
    // A run still to run of a sweep in progress is not yet compared.
    int expected = 0, agree = 0, expected_waiting = 0;
    std::map<std::string, int> status_count;
    for (const StudyRun& r : study.runs) {
      ++status_count[r.status];
      if (r.expected.empty()) continue;
      if (still_to_run(r)) {
        ++expected_waiting;
        continue;
      }
      ++expected;
      agree += r.regime == r.expected;
    }
    std::string statuses;
    for (const auto& [status, n] : status_count) statuses += fmt::format("{}{} {}", statuses.empty() ? "" : ", ", n, status);

    contents += fmt::format("<li><a href=\"#{0}\">{0}</a></li>\n", html(rec.name));
    body += fmt::format("<h2 id=\"{0}\">Study {0}</h2>\n<p>{1} runs: {2}. Database <code>{3}</code>, study recorded {4}.</p>\n",
                        html(rec.name), study.runs.size(), statuses, html(opt.db_path), html(rec.created));
    body += progress_html(study.runs);
    const std::string waiting =
        expected_waiting > 0 ? fmt::format("; {} more with an expected label still to run", expected_waiting) : "";
    body += expected + expected_waiting > 0
                ? fmt::format("<p><b>Agreement with the expected labels: {} of {} {}runs</b>{} "
                              "(a run without a label, unstable or failed, does not agree).</p>\n",
                              agree, expected, expected_waiting > 0 ? "finished " : "", waiting)
                : std::string("<p>The study has no expected labels.</p>\n");

    body += "<div class=\"wide\"><table class=\"runs\">\n<tr><th>case</th><th>pipe</th><th>U (m/s)</th><th>loading</th><th>particles</th><th>regime</th>"
            "<th>confidence</th><th>expected</th><th>agrees</th><th>wall s</th><th>status</th><th>run folder</th>"
            "<th>series</th></tr>\n";
    for (const StudyRun& r : study.runs) {
      const bool has_expected = !r.expected.empty();
      const bool compared = has_expected && !still_to_run(r);
      const bool agrees = compared && r.regime == r.expected;
      const auto series = series_of.find(r.id);
      body += fmt::format(
          "<tr class=\"{}\"><td>{}</td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
          "<td class=\"num\">{}</td><td>{}</td><td class=\"num\">{}</td><td>{}</td><td>{}</td>"
          "<td class=\"num\">{}</td><td>{}</td><td><code>{}</code></td><td>{}</td></tr>\n",
          compared ? (agrees ? "agrees" : "differs") : "", html(r.case_key), html(r.orientation),
          shown(r.gas_velocity), shown(r.loading), r.particles,
          r.regime.empty() ? std::string("-")
                           : fmt::format("<span class=\"label\"><span class=\"swatch\" style=\"background:{}\"></span>{}</span>",
                                         style_of(r).colour, html(r.regime)),
          r.regime.empty() ? "-" : fmt::format("{:.2f}", r.confidence),
          has_expected ? fmt::format("{}<br><small>{}</small>", html(r.expected), html(r.expected_source)) : "-",
          compared ? (agrees ? "yes" : "no") : "-",
          still_to_run(r) ? "-" : fmt::format("{:.1f}", r.wall_seconds),
          html(r.status + (r.message.empty() ? "" : ": " + r.message)) + warnings_html(r),
          html(r.output_dir.empty() ? "-" : r.output_dir),
          series == series_of.end() ? "-" : fmt::format("<a href=\"{}.svg\">plot</a>", html(series->second)));
    }
    body += "</table></div>\n";
    for (const Figure& f : main_figures) body += figure_html(study_dir, f, false);
    if (!error_plot)
      body += "<h3>Error against run time</h3>\n<p>This study is not a convergence study (runs of one case at several "
              "time steps or cell sizes with their errors), so it has no error-against-run-time plot.</p>\n";
    if (!series_figures.empty()) {
      body += "<h3>Time series per run</h3>\n";
      for (const Figure& f : series_figures) body += figure_html(study_dir, f, true);
    }
    body += fmt::format("<details><summary>Study file</summary><pre>{}</pre></details>\n", html(rec.spec));
  }

  const std::string page = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>pneumap report: {}</title>\n"
      "<style>{}</style>\n</head>\n<body>\n<h1>pneumap report</h1>\n<p>From <code>{}</code>. Every figure's gnuplot "
      "script and data lie beside it: edit the script and run <code>gnuplot NAME.gp</code> in its folder to redraw "
      "it.</p>\n<ul>\n{}</ul>\n{}</body>\n</html>\n",
      html(opt.study.empty() ? opt.db_path : opt.study), style_sheet, html(opt.db_path), contents, body);
  write_file(opt.out_dir, "index.html", page);
  summary.index = (fs::path(opt.out_dir) / "index.html").string();
  return summary;
}

}  // namespace pneumap

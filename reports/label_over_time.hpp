#pragma once
// The label over time (issue 13): when after the gas starts does a run
// look as the paper's figures show it? Each run's frames (its case
// folder's frames.csv) from the gas start on, cut into consecutive windows
// of a tenth of a second, each labelled alone by the same classifier that
// labels the run's one window (study/run/classify_frames.hpp); drawn as
// one row of coloured windows per run, with the classification window's
// start marked, and tabulated: the sequence of labels and when the last
// change came.

#include <optional>
#include <string>

#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

inline constexpr double label_window_s = 0.1;  // 10 frames at the paper studies' output.every

// `spec`: the study file's text (for classify.from); `db_dir`: the
// database's folder, where the runs' output_dir start. nullopt when no
// run of that orientation has its frames.csv where its row says.
std::optional<Figure> label_over_time(const ReportStudy& study, const std::string& spec, const std::string& db_dir,
                                      bool horizontal, const std::string& dir);

}  // namespace pneumap

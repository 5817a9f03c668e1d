#pragma once
// Phase diagram of one orientation: gas velocity against solids loading,
// one marker shape and colour per regime. Where the study has expected
// labels (the paper's), an open marker of the expected regime stands to
// the right of the project's filled one, ringed green where they agree and
// red where they differ. With at least 3 x 3 distinct values the regimes'
// regions are shaded, each case's cell reaching half-way to its
// neighbours.

#include <optional>
#include <string>

#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

// Writes DIR/phase-ORIENTATION.{dat,gp}; nullopt when the study has no run
// of that orientation. The caller draws it.
std::optional<Figure> phase_diagram(const ReportStudy& study, bool horizontal, const std::string& dir);

}  // namespace pneumap

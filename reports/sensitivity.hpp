#pragma once
// A sensitivity study (issue 13, studies/sensitivity/): a study whose
// sweep varies something besides gas velocity and loading (a model choice
// or a coefficient: the variant). For each orientation, one phase diagram
// per variant side by side, every seed's label at its case (one marker per
// seed, stacked), with the expected labels; and a table of what each
// variant moves: per case and variant, the labels over the seeds, the
// seeds' mean suspended, heap and spanning shares, and their change from
// the first variant (the study's base) in standard errors of the
// difference of the two means.

#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "reports/figure.hpp"
#include "reports/report_data.hpp"

namespace pneumap {

// The variant part of a case key: its axes other than gas.velocity,
// particles.loading, seed and pipe.orientation, in the key's order
// ("contact.damping=0.6"); "" for a case without one.
std::string variant_of(const std::string& case_key);

// nullopt when the runs of that orientation have fewer than two variants.
std::optional<Figure> sensitivity_panels(Database& db, const ReportStudy& study, bool horizontal,
                                         const std::string& dir);

}  // namespace pneumap

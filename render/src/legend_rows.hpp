// The legend's words and the results text: a row per method (drawn, axis
// only, not converged or failed), the notes on coinciding averages and on the
// confidence regions, and the rows on the samples left out, thinned and
// crossed. Text and colours only, from the results and the sample flags, so
// each row can be tested without drawing. Internal to rotavg::render.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "figure_keys.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"
#include "world_parts.hpp"

namespace rotavg::render::detail {

// What the figure shows of the methods that have a result: the averages
// drawn (not the failed ones), a legend entry and a line of the results text each.
struct MethodRows {
  std::vector<Average> drawn;
  std::vector<LegendEntry> legend;
  std::string results;
};

// The rows of `methods` (SceneOptions::methods, in order) found in `results`,
// then the notes: coinciding averages, confidence regions and, for a mask
// `included` (set_included; empty: all), "K of N samples averaged".
MethodRows method_rows(const std::vector<std::string>& methods,
                       const std::vector<MethodResult>& results, const std::vector<bool>& included);

// Lines and markers that lie on one another: dashes in turn (each drawn
// average's slot and share), and a legend note naming them.
void share_coinciding(MethodRows& rows);

// The legend's word on the regions drawn: their level and kind, and which
// average has none; empty when no drawn average has a region.
std::string confidence_note(const MethodRows& rows, const std::vector<MethodResult>& results);

// A thinned cloud (SceneOptions::max_points): every `every`-th of the `of`
// samples, `drawn` in all.
LegendEntry thinning_note(std::size_t every, std::size_t of, std::size_t drawn);

// The crosses' swatch ("7 outliers, crossed", "12000 outliers, 1000 crossed" when
// thinned) and a note on the test that flagged them (outlier_test).
std::vector<LegendEntry> outlier_rows(std::size_t count, std::size_t crossed,
                                      const std::string& test);
std::string outlier_test(const OutlierFlags& flags);

}  // namespace rotavg::render::detail

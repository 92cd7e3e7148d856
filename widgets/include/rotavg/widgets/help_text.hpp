// Help > Methods: what each method computes and when to trust it, after the
// paper's conclusions (Section 5).
#pragma once

#include <QString>

namespace rotavg::widgets {

QString methods_help_html();

}  // namespace rotavg::widgets

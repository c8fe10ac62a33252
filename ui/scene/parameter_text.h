// Parameters as text for captions, summaries and tooltips, listed from the parameter table: only
// the rows that act in the model, with their rich-text symbols and units.
#pragma once

#include "core/parameters.h"

#include <QString>

#include <functional>

namespace stickslip::ui {

// "Stiction + viscous: F<sub>s</sub> = 4 N, F<sub>k</sub> = 2 N, b = 0 N·s/m · PID: m = 1 kg,
// K<sub>p</sub> = 10 N/m, … · Karnopp band α = 0.001 m/s". `number` formats a value.
QString parameterSummaryHtml(const Parameters& p, const std::function<QString(double)>& number);

}  // namespace stickslip::ui

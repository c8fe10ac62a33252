#include "ui/scene/compare.h"

#include "core/parameter_table.h"

#include <QLocale>
#include <QStringList>

#include <cmath>

namespace stickslip::ui {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

const QString minus = QStringLiteral("\u2212");

QString number(double v, int digits = 4) {
    if (!std::isfinite(v)) return v > 0 ? QStringLiteral("\u221E") : minus + QStringLiteral("\u221E");
    if (v == 0.0) return QStringLiteral("0");
    QString s = QLocale::c().toString(v, 'g', digits);
    s.replace(QLatin1Char('-'), minus);
    return s;
}

QString signedNumber(double v, int digits = 3) {
    const QString s = number(v, digits);
    return v > 0 ? QStringLiteral("+") + s : s;
}

const FixedPoint* stableFixedPoint(const Scene& s) {
    if (!s.map || s.mapStatus != MapStatus::Ready) return nullptr;
    for (const FixedPoint& f : s.map->fixedPoints)
        if (f.stable) return &f;
    return nullptr;
}

const CycleReport* limitCycleOf(const Scene& s) {
    return s.cycle && s.cycle->verdict == CycleVerdict::LimitCycle ? &*s.cycle : nullptr;
}

// A numeric line: both values present gives the difference (absolute and relative).
Difference numeric(const QString& quantity, std::optional<double> now, std::optional<double> ref,
                   const QString& unit, const QString& none) {
    Difference d;
    d.quantity = quantity;
    const QString u = unit.isEmpty() ? QString() : QStringLiteral(" ") + unit;
    d.now = now ? number(*now) + u : none;
    d.reference = ref ? number(*ref) + u : none;
    if (now && ref) {
        d.comparable = true;
        d.deltaValue = *now - *ref;
        d.delta = signedNumber(d.deltaValue) + u;
        if (*ref != 0.0)
            d.delta += QStringLiteral(" (%1 %)").arg(signedNumber(100.0 * d.deltaValue / std::abs(*ref), 2));
    }
    return d;
}

}  // namespace

ScenePtr asReference(const ScenePtr& scene) {
    if (!scene) return nullptr;
    auto copy = std::make_shared<Scene>(*scene);
    copy->reference.reset();
    copy->referenceSummary.clear();
    copy->originUpdate = false;
    return copy;
}

std::string referenceSummary(const Parameters& p) {
    std::string s = std::string(title(p.law));
    const auto n = [](double v) { return QLocale::c().toString(v, 'g', 4).toStdString(); };
    if (p.formulation == Formulation::KarnoppBand) s += " \u00B7 Karnopp \u03B1 = " + n(p.alpha) + " m/s";
    else s += " \u00B7 ideal";
    s += " \u00B7 b = " + n(p.b);
    if (p.law == SlipLaw::Exponential) s += " \u00B7 v\u2080 = " + n(p.v0);
    if (p.control == Control::PD) s += " \u00B7 PD";
    else if (p.Ki != Parameters{}.Ki) s += " \u00B7 K_i = " + n(p.Ki);
    return s;
}

QString referenceLegendText(const Scene& now) {
    if (!now.reference) return {};
    const Scene& ref = *now.reference;
    QStringList parts;
    for (const ChoiceRow& row : choiceRows()) {
        const Choice* a = row.current(now.parameters, now.simulation);
        const Choice* b = row.current(ref.parameters, ref.simulation);
        if (a && b && a != b) parts << qs(b->title);
    }
    for (const ParameterRow& row : parameterRows()) {
        const double b = row.value(ref.parameters, ref.simulation);
        if (row.value(now.parameters, now.simulation) != b)
            parts << QStringLiteral("%1 = %2 %3").arg(qs(row.symbol), number(b), qs(row.unit)).trimmed();
    }
    if (now.initialState != ref.initialState) parts << QStringLiteral("another start");
    if (parts.isEmpty()) return QString::fromStdString(now.referenceSummary);
    return parts.join(QStringLiteral(", "));
}

std::vector<Difference> differences(const Scene& now, const Scene& ref) {
    std::vector<Difference> out;
    // What was changed between the two runs: the choices, then the numbers.
    for (const ChoiceRow& row : choiceRows()) {
        const Choice* a = row.current(now.parameters, now.simulation);
        const Choice* b = row.current(ref.parameters, ref.simulation);
        if (a && b && a != b) {
            Difference d;
            d.quantity = qs(row.label);
            d.now = qs(a->title);
            d.reference = qs(b->title);
            out.push_back(d);
        }
    }
    for (const ParameterRow& row : parameterRows()) {
        const double a = row.value(now.parameters, now.simulation);
        const double b = row.value(ref.parameters, ref.simulation);
        if (a != b) out.push_back(numeric(qs(row.symbol), a, b, qs(row.unit), QString()));
    }
    if (now.initialState != ref.initialState) {
        Difference d;
        d.quantity = QStringLiteral("start (y, x, v)");
        auto state = [](const State& z) {
            return QStringLiteral("(%1, %2, %3)").arg(number(z[0], 3), number(z[1], 3), number(z[2], 3));
        };
        d.now = state(now.initialState);
        d.reference = state(ref.initialState);
        out.push_back(d);
    }

    // The answers.
    {
        Difference d;
        d.quantity = QStringLiteral("verdict");
        d.now = now.cycle ? qs(name(now.cycle->verdict)) : QStringLiteral("\u2014");
        d.reference = ref.cycle ? qs(name(ref.cycle->verdict)) : QStringLiteral("\u2014");
        d.delta = d.now == d.reference ? QStringLiteral("same") : QStringLiteral("changed");
        out.push_back(d);
    }
    const CycleReport* a = limitCycleOf(now);
    const CycleReport* b = limitCycleOf(ref);
    auto value = [](const CycleReport* r, double CycleReport::*field) {
        return r ? std::optional<double>(r->*field) : std::nullopt;
    };
    const QString none = QStringLiteral("no cycle");
    out.push_back(numeric(QStringLiteral("amplitude x* (stick entry in S\u2081)"),
                          value(a, &CycleReport::amplitude), value(b, &CycleReport::amplitude),
                          QStringLiteral("m"), none));
    out.push_back(numeric(QStringLiteral("period"), value(a, &CycleReport::period),
                          value(b, &CycleReport::period), QStringLiteral("s"), none));
    out.push_back(numeric(QStringLiteral("peak |v|"), value(a, &CycleReport::peakV),
                          value(b, &CycleReport::peakV), QStringLiteral("m/s"), none));
    const FixedPoint* fa = stableFixedPoint(now);
    const FixedPoint* fb = stableFixedPoint(ref);
    if (fa || fb || (now.map && ref.map)) {
        auto x = [](const FixedPoint* f) { return f ? std::optional<double>(f->x) : std::nullopt; };
        const QString noneMap = QStringLiteral("none");
        const QString notComputed = QStringLiteral("not computed");
        Difference d = numeric(QStringLiteral("map's stable fixed point"), x(fa), x(fb), QStringLiteral("m"),
                               noneMap);
        if (!fa && !(now.map && now.mapStatus == MapStatus::Ready)) d.now = notComputed;
        if (!fb && !(ref.map && ref.mapStatus == MapStatus::Ready)) d.reference = notComputed;
        out.push_back(d);
    }
    return out;
}

std::optional<PairTarget> pairTarget(const Parameters& p, const SimulationOptions& o, ComparePair pair,
                                     SlipLaw otherLaw) {
    PairTarget t{p, o};
    switch (pair) {
    case ComparePair::BandAgainstIdeal:
        t.parameters.formulation = p.formulation == Formulation::KarnoppBand ? Formulation::Ideal
                                                                             : Formulation::KarnoppBand;
        break;
    case ComparePair::OtherLaw:
        if (otherLaw == p.law) return std::nullopt;
        t.parameters.law = otherLaw;
        break;
    case ComparePair::AlphaTenth:
        if (p.formulation != Formulation::KarnoppBand) return std::nullopt;
        t.parameters.alpha = p.alpha / 10.0;
        break;
    }
    if (validate(t.parameters)) return std::nullopt;  // e.g. alpha/10 below the smallest band
    // The integrator chosen for the one may not fit the other (exact needs a piecewise-linear law,
    // RK4 the band): then the one that fits.
    if (validate(t.parameters, t.simulation)) t.simulation.integrator = Integrator::Automatic;
    if (validate(t.parameters, t.simulation)) return std::nullopt;
    return t;
}

}  // namespace stickslip::ui

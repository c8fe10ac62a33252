#include "ui/scene/parameter_text.h"

#include "core/parameter_table.h"

#include <QStringList>

namespace stickslip::ui {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

}  // namespace

QString parameterSummaryHtml(const Parameters& p, const std::function<QString(double)>& number) {
    auto item = [&number](const SummaryItem& i) {
        QString text = qs(i.row->richSymbol) + QStringLiteral(" = ") + number(i.value);
        if (!i.row->unit.empty()) text += QLatin1Char(' ') + qs(i.row->unit);
        return text;
    };
    QStringList friction, controller;
    QString band;
    for (const SummaryItem& i : parameterSummary(p)) {
        if (i.row->key == "alpha") band = item(i);  // named with the formulation
        else if (i.row->group == "friction") friction << item(i);
        else controller << item(i);
    }
    const QString sep = QStringLiteral(" &nbsp;·&nbsp; ");
    const QString formulation = p.formulation == Formulation::KarnoppBand
                                    ? qs(title(p.formulation)) + QLatin1Char(' ') + band
                                    : QStringLiteral("ideal stick-slip (α → 0)");
    return qs(title(p.law)) + QStringLiteral(": ") + friction.join(QStringLiteral(", ")) + sep +
           (p.control == Control::PID ? QStringLiteral("PID: ") : QStringLiteral("PD: ")) +
           controller.join(QStringLiteral(", ")) + sep + formulation;
}

}  // namespace stickslip::ui

#include "ui/views/analysis/atlas_view.h"

#include "ui/style/style.h"
#include "ui/views/items/plot_items.h"

#include <qwt_color_map.h>
#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_item.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {
enum TextBoxId { CancelledNote = 1 };

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }
QString rich(const ParameterRow& row) { return row.richSymbol.empty() ? qs(row.symbol) : qs(row.richSymbol); }
QString unitSuffix(const ParameterRow& row) {
    return row.unit.empty() ? QString() : QStringLiteral(" ") + qs(row.unit);
}

// The cell edges of an axis in its own coordinates: cell i spans [edges[i], edges[i + 1]] around
// its value (halfway to the neighbours, geometrically on a logarithmic axis).
std::vector<double> cellEdges(const AtlasAxis& a) {
    const int n = a.cells;
    std::vector<double> e(static_cast<std::size_t>(n + 1));
    if (n <= 1) {
        if (a.logarithmic) {
            e = {a.from / 1.25, a.from * 1.25};
        } else {
            const double half = std::max(std::abs(a.from) * 0.1, 0.5);
            e = {a.from - half, a.from + half};
        }
        return e;
    }
    for (int i = 0; i <= n; ++i) {
        const double f = (i - 0.5) / (n - 1);
        e[static_cast<std::size_t>(i)] = a.logarithmic ? a.from * std::pow(a.to / a.from, f) : a.from + f * (a.to - a.from);
    }
    return e;
}

int cellIndex(const std::vector<double>& edges, double v) {
    if (edges.size() < 2 || !(v >= edges.front() && v <= edges.back())) return -1;
    const auto it = std::upper_bound(edges.begin(), edges.end(), v);
    return std::clamp(int(it - edges.begin()) - 1, 0, int(edges.size()) - 2);
}

QColor kindColour(const AtlasCell* c, const AtlasView::AmplitudeScale& scale);

// A cell's motion from the initial state cycles (a limit cycle, or a multistable cell whose
// motion is one).
bool motionCycles(const AtlasCell* c) {
    return c && (c->kind == CellKind::LimitCycle || (c->kind == CellKind::Multistable && c->motion == CellKind::LimitCycle));
}
// Hatched: the motion's cycle is the band's (the ideal model has no stable cycle here).
bool bandCell(const AtlasCell* c) { return motionCycles(c) && c->bandArtefact; }
bool multistableCell(const AtlasCell* c) { return c && c->kind == CellKind::Multistable; }

// The multistable cells' pattern: dots on a fixed grid of the canvas (so that neighbouring runs
// line up), dark on light cells and light on dark ones; the cells' colour shows between them.
constexpr int kDotPitch = 7;   // px between dots
constexpr double kDotRadius = 1.6;
QColor dotInk(const QColor& under) {
    return style::luminance(under) < 0.3 ? QColor(255, 255, 255, 230) : QColor(0, 0, 0, 210);
}
void paintDots(QPainter* painter, const QRectF& r, const QColor& under) {
    painter->save();
    painter->setClipRect(r, Qt::IntersectClip);
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(Qt::NoPen);
    painter->setBrush(dotInk(under));
    const int x0 = int(std::floor(r.left() / kDotPitch)) * kDotPitch;
    const int y0 = int(std::floor(r.top() / kDotPitch)) * kDotPitch;
    for (int y = y0; y <= r.bottom() + kDotPitch; y += kDotPitch)
        for (int x = x0 + ((y / kDotPitch) % 2 ? kDotPitch / 2 : 0); x <= r.right() + kDotPitch; x += kDotPitch)
            painter->drawEllipse(QPointF(x + 0.5, y + 0.5), kDotRadius, kDotRadius);
    painter->restore();
}

// The colour of a verdict of the motion (the multistable cell's own motion).
QColor kindColour(CellKind motion, const AtlasView::AmplitudeScale& scale) {
    AtlasCell c;
    c.kind = motion == CellKind::Multistable ? CellKind::Undecided : motion;
    return kindColour(&c, scale);
}

QColor kindColour(const AtlasCell* c, const AtlasView::AmplitudeScale& scale) {
    if (!c) return style::analysis::pendingCell();
    switch (c->kind) {
    case CellKind::Settles: return style::analysis::settles();
    case CellKind::Unstable: return style::analysis::unstable();
    case CellKind::Undecided: return style::analysis::undecided();
    case CellKind::Invalid: return Qt::white;
    case CellKind::Pending: return style::analysis::pendingCell();
    case CellKind::LimitCycle: return style::analysis::amplitude(scale.fraction(c->amplitude));
    case CellKind::Multistable:
        return c->motion == CellKind::LimitCycle ? style::analysis::amplitude(scale.fraction(c->amplitude))
                                                 : kindColour(c->motion, scale);
    }
    return style::analysis::pendingCell();
}

// The colour bar's map: the cells' colours for the values of the bar.
class AmplitudeColorMap : public QwtColorMap {
public:
    explicit AmplitudeColorMap(const AtlasView::AmplitudeScale& scale) : scale_(scale) {}
    QRgb rgb(const QwtInterval&, double value) const override {
        return style::analysis::amplitude(scale_.fraction(value)).rgb();
    }
    uint colorIndex(int numColors, const QwtInterval&, double value) const override {
        return uint(std::lround(scale_.fraction(value) * (numColors - 1)));
    }

private:
    AtlasView::AmplitudeScale scale_;
};

}  // namespace

// The cells, each pending one drawn from its covering coarser cell; the band's cells hatched.
class AtlasCellsItem : public QwtPlotItem {
public:
    AtlasCellsItem() {
        setZ(5);
        setItemAttribute(QwtPlotItem::AutoScale, false);
        setItemAttribute(QwtPlotItem::Legend, false);
    }
    AtlasResultPtr atlas;
    AtlasView::AmplitudeScale scale;

    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF&) const override {
        if (!atlas || atlas->cells.empty()) return;
        const AtlasAxis& ax = atlas->options.x;
        const AtlasAxis& ay = atlas->options.y;
        const std::vector<double> ex = cellEdges(ax), ey = cellEdges(ay);
        std::vector<double> px(ex.size()), py(ey.size());
        for (std::size_t i = 0; i < ex.size(); ++i) px[i] = std::round(xMap.transform(ex[i]));
        for (std::size_t i = 0; i < ey.size(); ++i) py[i] = std::round(yMap.transform(ey[i]));
        painter->save();
        painter->setRenderHint(QPainter::Antialiasing, false);
        painter->setPen(Qt::NoPen);
        const QBrush invalid(style::analysis::undecided(), Qt::DiagCrossPattern);
        for (int iy = 0; iy < ay.cells; ++iy) {
            const double top = std::min(py[std::size_t(iy)], py[std::size_t(iy + 1)]);
            const double bottom = std::max(py[std::size_t(iy)], py[std::size_t(iy + 1)]);
            int ix = 0;
            while (ix < ax.cells) {
                // Runs of one colour and marking: one rectangle each.
                const AtlasCell* c = coveringCell(*atlas, ix, iy);
                const QColor colour = kindColour(c, scale);
                const bool band = bandCell(c);
                const bool multi = multistableCell(c);
                const bool bad = c && c->kind == CellKind::Invalid;
                int end = ix + 1;
                while (end < ax.cells) {
                    const AtlasCell* d = coveringCell(*atlas, end, iy);
                    if (kindColour(d, scale) != colour || bandCell(d) != band || multistableCell(d) != multi ||
                        (d && d->kind == CellKind::Invalid) != bad)
                        break;
                    ++end;
                }
                const double left = std::min(px[std::size_t(ix)], px[std::size_t(end)]);
                const double right = std::max(px[std::size_t(ix)], px[std::size_t(end)]);
                const QRectF r(QPointF(left, top), QPointF(right, bottom));
                painter->fillRect(r, colour);
                if (band) {
                    // Dark on light cells, light on dark ones (the small cycles are dark purple).
                    QColor ink = style::analysis::bandArtefactHatch();
                    if (style::luminance(colour) < 0.25) ink = QColor(255, 255, 255, 190);
                    painter->fillRect(r, QBrush(ink, Qt::BDiagPattern));
                }
                if (multi) paintDots(painter, r, colour);
                if (bad) painter->fillRect(r, invalid);
                ix = end;
            }
        }
        painter->restore();
    }
};

// The model's current parameters: a cross-hair over the whole canvas and a ring, dark on a white
// halo so that it reads over every cell colour.
class CrossHairItem : public QwtPlotItem {
public:
    CrossHairItem() {
        setZ(70);
        setItemAttribute(QwtPlotItem::AutoScale, false);
        setItemAttribute(QwtPlotItem::Legend, false);
    }
    QPointF at;
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF& canvas) const override {
        const double x = xMap.transform(at.x()), y = yMap.transform(at.y());
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        painter->save();
        painter->setRenderHint(QPainter::Antialiasing, true);
        const QColor ink = style::analysis::currentValue();
        QColor halo(Qt::white);
        halo.setAlpha(210);
        for (const auto& [colour, width] : {std::pair{halo, 4.5}, std::pair{ink, 1.5}}) {
            painter->setPen(QPen(colour, width, width > 2 ? Qt::SolidLine : Qt::DashLine));
            if (x >= canvas.left() && x <= canvas.right()) painter->drawLine(QPointF(x, canvas.top()), QPointF(x, canvas.bottom()));
            if (y >= canvas.top() && y <= canvas.bottom()) painter->drawLine(QPointF(canvas.left(), y), QPointF(canvas.right(), y));
        }
        if (canvas.contains(QPointF(x, y))) {
            painter->setBrush(Qt::NoBrush);
            painter->setPen(QPen(halo, 6.0));
            painter->drawEllipse(QPointF(x, y), 9.0, 9.0);
            painter->setPen(QPen(ink, 2.5));
            painter->drawEllipse(QPointF(x, y), 9.0, 9.0);
        }
        painter->restore();
    }
};

// The fold lines (AtlasResult::folds): cell edges where the section map's number of fixed points
// changes, so that a stable and an unstable cycle are born or meet there (hunting starts or
// stops). A solid magenta line on a white halo: neither the Routh–Hurwitz boundary's black dashes
// nor any cell colour.
QColor foldInk() { return QColor(0xC2, 0x00, 0x78); }
QPen foldPen() { return QPen(foldInk(), 2.5, Qt::SolidLine, Qt::RoundCap); }
QPen foldHalo() { return QPen(QColor(255, 255, 255, 210), 5.5, Qt::SolidLine, Qt::RoundCap); }

class FoldLinesItem : public QwtPlotItem {
public:
    FoldLinesItem() {
        setZ(55);  // over the cells, under the Routh–Hurwitz line and the cross-hair
        setItemAttribute(QwtPlotItem::AutoScale, false);
        setItemAttribute(QwtPlotItem::Legend, false);
    }
    AtlasResultPtr atlas;
    void draw(QPainter* painter, const QwtScaleMap& xMap, const QwtScaleMap& yMap, const QRectF&) const override {
        if (!atlas || atlas->folds.empty()) return;
        std::vector<QLineF> lines;
        lines.reserve(atlas->folds.size());
        for (const auto& [a, b] : atlas->folds)
            lines.emplace_back(QPointF(xMap.transform(a.x), yMap.transform(a.y)),
                               QPointF(xMap.transform(b.x), yMap.transform(b.y)));
        painter->save();
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setPen(foldHalo());
        painter->drawLines(lines.data(), int(lines.size()));
        painter->setPen(foldPen());
        painter->drawLines(lines.data(), int(lines.size()));
        painter->restore();
    }
};

AtlasView::AtlasView(QWidget* parent) : AnalysisPlotView(parent) {
    addAxisControls(QStringLiteral("x"), xc_);
    addAxisControls(QStringLiteral("y"), yc_);
    addRunControls();

    cells_ = new AtlasCellsItem();
    cells_->attach(plot());
    crossHair_ = new CrossHairItem();
    crossHair_->attach(plot());
    crossHair_->hide();

    auto swatch = [this](const QString& title, const QColor& fill, Qt::BrushStyle pattern = Qt::SolidPattern) {
        QwtPlotCurve* c = addCurve(plot(), title, QPen(Qt::NoPen), 0);
        c->setStyle(QwtPlotCurve::NoCurve);
        auto* symbol = new QwtSymbol(QwtSymbol::Rect, QBrush(fill, pattern), QPen(QColor(0x55, 0x55, 0x55), 1.0), QSize(14, 14));
        c->setSymbol(symbol);
        swatches_.push_back(c);
        return c;
    };
    swatch(tr("settles"), style::analysis::settles());
    swatch(tr("unstable"), style::analysis::unstable());
    swatch(tr("undecided"), style::analysis::undecided());
    swatch(tr("the band's cycle"), style::analysis::bandArtefactHatch(), Qt::BDiagPattern);
    swatch(tr("invalid"), style::analysis::undecided(), Qt::DiagCrossPattern);
    {
        // Multistable: the dots over a cell colour (here a mid one of the amplitude map).
        QwtPlotCurve* c = addCurve(plot(), tr("multistable (dots: more than one attractor)"), QPen(Qt::NoPen), 0);
        c->setStyle(QwtPlotCurve::NoCurve);
        QPixmap dots(14, 14);
        dots.fill(style::analysis::settles());
        {
            QPainter painter(&dots);
            paintDots(&painter, QRectF(0, 0, 14, 14), style::analysis::settles());
        }
        auto* symbol = new QwtSymbol(QwtSymbol::Pixmap);
        symbol->setPixmap(dots);
        symbol->setSize(14, 14);
        c->setSymbol(symbol);
        swatches_.push_back(c);
    }
    folds_ = new FoldLinesItem();
    folds_->attach(plot());
    foldLegend_ = addCurve(plot(), tr("fold: hunting starts or stops"), foldPen(), 0);
    foldLegend_->setItemAttribute(QwtPlotItem::Legend, true);
    // The state every cell's motion starts from (the colours; the dots hold whatever the start).
    startLegend_ = addCurve(plot(), QString(), QPen(Qt::NoPen), 0);
    startLegend_->setStyle(QwtPlotCurve::NoCurve);
    startLegend_->setItemAttribute(QwtPlotItem::Legend, true);

    boundaryLegend_ = addCurve(plot(), QString(), QPen(style::analysis::routhHurwitz(), 2.5, Qt::DashLine), 0);
    boundaryLegend_->setTitle(QwtText(tr("K<sub>d</sub>K<sub>p</sub> = m K<sub>i</sub>"), QwtText::RichText));
    boundaryLegend_->setItemAttribute(QwtPlotItem::Legend, true);

    veil_ = addVeil();
    // The legend in a corner of the canvas (a legend below the plot folds away in a dock): the
    // upper left, where a K_p × K_i atlas is unstable (above the Routh–Hurwitz line).
    setCanvasLegend(Qt::AlignTop | Qt::AlignLeft);

    // The colour bar on the right: the wheel and the panners leave its scale alone.
    QwtScaleWidget* bar = plot()->axisWidget(QwtAxis::YRight);
    bar->setColorBarEnabled(true);
    bar->setColorBarWidth(16);
    for (auto* m : plot()->canvas()->findChildren<QwtPlotMagnifier*>()) m->setAxisEnabled(QwtAxis::YRight, false);
    for (auto* p : plot()->canvas()->findChildren<QwtPlotPanner*>()) p->setAxisEnabled(QwtAxis::YRight, false);

    const Parameters table2;
    settings_.x = defaultAxis(findSweepRow("Kp"), table2);
    settings_.y = defaultAxis(findSweepRow("Ki"), table2);
    settingsToControls();
    updateAxes();
    setTrackerFormat([this](QPointF p) { return describeAt(p); });
    redraw();
}

AtlasView::~AtlasView() = default;

void AtlasView::addAxisControls(const QString& which, AxisControls& c) {
    QHBoxLayout* row = addControlRow();
    addLabel(row, which);
    c.row = addParameterChooser(row, which + QStringLiteral("Parameter"),
                                tr("The parameter along the %1 axis").arg(which));
    c.from = addNumberField(row, which + QStringLiteral("From"), tr("First value on the %1 axis").arg(which));
    addLabel(row, QStringLiteral("–"));
    c.to = addNumberField(row, which + QStringLiteral("To"), tr("Last value on the %1 axis").arg(which));
    addLabel(row, QStringLiteral("×"));
    c.cells = addNumberField(row, which + QStringLiteral("Cells"),
                             tr("Cells along the %1 axis, 1 to %2").arg(which).arg(maxCellsPerAxis), 3);
    c.log = addCheck(row, which + QStringLiteral("Log"), tr("log"),
                     tr("Values spaced geometrically along the %1 axis (from > 0)").arg(which));
    row->addStretch(1);
}

AtlasAxis AtlasView::defaultAxis(const ParameterRow* row, const Parameters& p) {
    AtlasAxis a;
    a.row = row;
    a.cells = defaultCells;
    a.logarithmic = false;
    if (!row) return a;
    const AtlasOptions core = defaultAtlasOptions(p);
    if (row == core.x.row || row == core.y.row) {
        // Core's ranges, within the row's (a click must be able to load every cell).
        const AtlasAxis& d = row == core.x.row ? core.x : core.y;
        a.from = std::max(d.from, row->min);
        a.to = std::min(d.to, row->max);
        return a;
    }
    SimulationOptions unused;
    const double v = row->value(p, unused);
    if (v > 0) {
        a.from = std::max(0.25 * v, row->min);
        a.to = std::min(4.0 * v, row->max);
    } else {
        a.from = row->min;
        a.to = row->max;
    }
    return a;
}

void AtlasView::settingsToControls(const Settings& s) {
    for (auto [axis, c] : {std::pair{&s.x, &xc_}, std::pair{&s.y, &yc_}}) {
        chooseRow(c->row, axis->row);
        setFieldValue(c->from, axis->from);
        setFieldValue(c->to, axis->to);
        c->cells->setText(QString::number(axis->cells));
        c->cells->setModified(false);
        c->log->setChecked(axis->logarithmic);
        for (QLineEdit* f : {c->from, c->to, c->cells}) markField(f, false);
    }
}

std::optional<AtlasView::Settings> AtlasView::settingsFromControls(QString* why, QWidget** field) const {
    Settings s = settings_;
    for (auto [axis, c] : {std::pair{&s.x, &xc_}, std::pair{&s.y, &yc_}}) {
        const QString which = c == &xc_ ? QStringLiteral("x") : QStringLiteral("y");
        axis->row = chosenRow(c->row);
        axis->from = fieldValue(c->from);
        axis->to = fieldValue(c->to);
        bool ok = false;
        axis->cells = c->cells->text().trimmed().toInt(&ok);
        axis->logarithmic = c->log->isChecked();
        if (!std::isfinite(axis->from)) {
            *why = tr("%1 from: \"%2\" is not a number").arg(which, c->from->text());
            *field = c->from;
            return std::nullopt;
        }
        if (!std::isfinite(axis->to)) {
            *why = tr("%1 to: \"%2\" is not a number").arg(which, c->to->text());
            *field = c->to;
            return std::nullopt;
        }
        if (!ok || axis->cells < 1 || axis->cells > maxCellsPerAxis) {
            *why = tr("%1 cells: \"%2\" is not a whole number from 1 to %3")
                       .arg(which, c->cells->text())
                       .arg(maxCellsPerAxis);
            *field = c->cells;
            return std::nullopt;
        }
    }
    return s;
}

void AtlasView::settingEdited(QWidget* which) {
    if (which == xc_.row || which == yc_.row) {
        // A new parameter on that axis: its default range (the other settings kept).
        AxisControls& c = which == xc_.row ? xc_ : yc_;
        const AtlasAxis d = defaultAxis(chosenRow(c.row), scene() ? scene()->parameters : Parameters{});
        setFieldValue(c.from, d.from);
        setFieldValue(c.to, d.to);
        c.log->setChecked(d.logarithmic);
    }
    QString why;
    QWidget* field = which;
    const std::optional<Settings> s = settingsFromControls(&why, &field);
    if (!s) {
        settingsToControls();
        if (auto* f = qobject_cast<QLineEdit*>(field ? field : which)) markField(f, true);
        setStatus(tr("Refused: %1").arg(why), true);
        return;
    }
    edited_ = which;
    emit settingsEdited(*s);
}

void AtlasView::acceptEdit(const Settings& s) {
    settings_ = s;
    settingsToControls();
    setStatus(QString());
    updateAxes();
}

void AtlasView::refuseEdit(const QString& why, const QString& parameter) {
    (void)parameter;  // core names an axis or the cells: the control edited is the one to mark
    refuseInForm(why, edited_, [this] { settingsToControls(); });
}

QString AtlasView::formRefusal(const Settings& s) {
    return formRefusalOf([this, &s] { settingsToControls(s); },
                         [this] {
                             QString why;
                             QWidget* field = nullptr;
                             return settingsFromControls(&why, &field) ? QString() : why;
                         },
                         [this] { settingsToControls(); });
}

void AtlasView::refuseSettings(const QString& why) { refuseInForm(why, nullptr, [this] { settingsToControls(); }); }

void AtlasView::showSettings(const Settings& s) {
    settings_ = s;
    settingsToControls();
    settingsInitialised_ = true;
    updateAxes();
}

std::optional<AtlasInputs> AtlasView::currentInputs() const {
    if (!scene()) return std::nullopt;
    AtlasInputs in;
    in.parameters = scene()->parameters;
    in.options = defaultAtlasOptions(in.parameters);
    in.options.x = settings_.x;
    in.options.y = settings_.y;
    in.options.initialState = scene()->initialState;
    in.options.cycle.simulation.integrator = scene()->simulation.integrator;
    in.options.cycle.simulation.step = scene()->simulation.step;
    return in;
}

bool AtlasView::resultCurrent() const {
    const std::optional<AtlasInputs> in = currentInputs();
    return result_ && resultInputs_ && in && !result_->cancelled && sameAtlasInputs(*resultInputs_, *in);
}

void AtlasView::showResult(const AtlasResultPtr& result, const AtlasInputs& inputs) {
    result_ = result;
    resultInputs_ = inputs;
    showAtlas(result_);
}

void AtlasView::showPartial(const AtlasResultPtr& partial, const AtlasInputs& inputs) {
    shown_ = partial;
    shownInputs_ = inputs;
    ++partialsShown_;
    const QRectF before = bounds_;
    redraw();
    // The first cells of new axes: the picture fitted to them.
    if (bounds_ != before && !userNavigated()) resetZoom();
    else plot()->replot();
}

void AtlasView::showAtlas(const AtlasResultPtr& atlas) {
    shown_ = atlas;
    shownInputs_ = resultInputs_;
    ++resultsShown_;
    refresh();
    emit resultShown();
}

void AtlasView::sceneArrived(const Scene& scene) {
    if (!settingsInitialised_) {
        settingsInitialised_ = true;
        // The axes' defaults for the model's values (K_p and K_i keep core's ranges).
        if (settings_.x.row != findSweepRow("Kp")) settings_.x = defaultAxis(settings_.x.row, scene.parameters);
        if (settings_.y.row != findSweepRow("Ki")) settings_.y = defaultAxis(settings_.y.row, scene.parameters);
        settingsToControls();
        updateAxes();
    }
}

void AtlasView::updateAxes() {
    const Settings& s = settings_;
    auto engine = [this](QwtAxisId axis, bool log, bool& current) {
        if (log == current) return;
        current = log;
        if (log) plot()->setAxisScaleEngine(axis, readableLogScale());
        else plot()->setAxisScaleEngine(axis, new QwtLinearScaleEngine());
    };
    const AtlasAxis& ax = shown_ ? shown_->options.x : s.x;
    const AtlasAxis& ay = shown_ ? shown_->options.y : s.y;
    engine(QwtAxis::XBottom, ax.logarithmic, logX_);
    engine(QwtAxis::YLeft, ay.logarithmic, logY_);
    if (!ax.row || !ay.row) return;
    auto title = [](const ParameterRow& r) {
        return r.unit.empty() ? rich(r) : QStringLiteral("%1 (%2)").arg(rich(r), qs(r.unit));
    };
    const QString bottom = title(*ax.row), left = title(*ay.row);
    if (bottom != axisTitleX_ || left != axisTitleY_) {
        axisTitleX_ = bottom;
        axisTitleY_ = left;
        setAxisTitles(bottom, left);
    }
    const std::vector<double> ex = cellEdges(ax), ey = cellEdges(ay);
    bounds_ = QRectF(QPointF(ex.front(), ey.front()), QPointF(ex.back(), ey.back()));
}

AtlasView::AmplitudeScale AtlasView::amplitudeScaleFor(const AtlasResult& atlas) {
    AmplitudeScale scale;
    bool any = false;
    for (const AtlasCell& c : atlas.cells)
        if (motionCycles(&c) && std::isfinite(c.amplitude) && c.amplitude > 0) {
            scale.lo = any ? std::min(scale.lo, c.amplitude) : c.amplitude;
            scale.hi = any ? std::max(scale.hi, c.amplitude) : c.amplitude;
            any = true;
        }
    if (!any) return AmplitudeScale{};
    scale.valid = true;
    if (scale.hi > logAbove * scale.lo) {
        scale.logarithmic = true;
    } else {
        if (scale.lo < 0.25 * scale.hi) scale.lo = 0.0;
        if (!(scale.hi > scale.lo)) scale.lo = 0.0;
    }
    return scale;
}

double AtlasView::AmplitudeScale::fraction(double a) const {
    if (!valid || !std::isfinite(a)) return 1.0;
    if (logarithmic) return a > 0 ? std::clamp(std::log(a / lo) / std::log(hi / lo), 0.0, 1.0) : 0.0;
    return hi > lo ? std::clamp((a - lo) / (hi - lo), 0.0, 1.0) : 1.0;
}

void AtlasView::updateColourBar() {
    const AmplitudeScale scale = shown_ ? amplitudeScaleFor(*shown_) : AmplitudeScale{};
    cells_->scale = scale;
    if (scale.valid != colourBar_) {
        colourBar_ = scale.valid;
        plot()->setAxisVisible(QwtAxis::YRight, scale.valid);
        if (scale.valid) {
            QwtText t(tr("cycle amplitude (m)"), QwtText::PlainText);
            QFont f = font();
            f.setPointSize(style::axisTitlePointSize);
            t.setFont(f);
            plot()->setAxisTitle(QwtAxis::YRight, t);
        }
    }
    if (scale.valid && (scale.lo != barScale_.lo || scale.hi != barScale_.hi || scale.logarithmic != barScale_.logarithmic)) {
        if (scale.logarithmic != barScale_.logarithmic || !barScale_.valid) {
            if (scale.logarithmic) plot()->setAxisScaleEngine(QwtAxis::YRight, readableLogScale());
            else plot()->setAxisScaleEngine(QwtAxis::YRight, new QwtLinearScaleEngine());
        }
        barScale_ = scale;
        plot()->axisWidget(QwtAxis::YRight)->setColorMap(QwtInterval(scale.lo, scale.hi), new AmplitudeColorMap(scale));
        plot()->setAxisScale(QwtAxis::YRight, scale.lo, scale.hi);
    }
}

void AtlasView::updateCrossHair(const Scene& scene) {
    const AtlasAxis& ax = shown_ ? shown_->options.x : settings_.x;
    const AtlasAxis& ay = shown_ ? shown_->options.y : settings_.y;
    if (!ax.row || !ay.row) return;
    SimulationOptions unused;
    crossHair_->at = QPointF(ax.row->value(scene.parameters, unused), ay.row->value(scene.parameters, unused));
    crossHair_->show();
}

void AtlasView::redraw() {
    // While a job of other inputs runs and nothing of it arrived yet, the previous atlas stays.
    const bool shownCurrent = shown_ && shownInputs_ && currentInputs() && sameAtlasInputs(*shownInputs_, *currentInputs());
    cells_->atlas = shown_;
    updateAxes();
    updateColourBar();
    if (scene()) updateCrossHair(*scene());

    // The Routh–Hurwitz boundary of the atlas shown (its axes), halo under a dashed line.
    std::size_t used = 0;
    if (shown_)
        for (const auto& line : shown_->routhHurwitz) {
            std::vector<QPointF> pts;
            for (const PlanePoint& q : line) pts.emplace_back(q.x, q.y);
            for (int layer = 0; layer < 2; ++layer) {
                if (used == boundary_.size()) {
                    QwtPlotCurve* c = addCurve(plot(), QString(), QPen(), 60 + (boundary_.size() % 2));
                    boundary_.push_back(c);
                }
                QwtPlotCurve* c = boundary_[used++];
                c->setPen(layer == 0 ? QPen(QColor(255, 255, 255, 200), 6.0)
                                     : QPen(style::analysis::routhHurwitz(), 2.5, Qt::DashLine));
                c->setZ(60 + layer);
                setPoints(c, pts);
                c->show();
            }
        }
    for (std::size_t k = used; k < boundary_.size(); ++k) boundary_[k]->hide();
    setItemShown(boundaryLegend_, used > 0);

    // Legend entries for the kinds present.
    bool present[6] = {false, false, false, false, false, false};
    if (shown_)
        for (const AtlasCell& c : shown_->cells) {
            if (c.kind == CellKind::Settles || (c.kind == CellKind::Multistable && c.motion == CellKind::Settles))
                present[0] = true;
            if (c.kind == CellKind::Unstable || (c.kind == CellKind::Multistable && c.motion == CellKind::Unstable))
                present[1] = true;
            if (c.kind == CellKind::Undecided || (c.kind == CellKind::Multistable && c.motion == CellKind::Undecided))
                present[2] = true;
            if (bandCell(&c)) present[3] = true;
            if (c.kind == CellKind::Invalid) present[4] = true;
            if (c.kind == CellKind::Multistable) present[5] = true;
        }
    for (int i = 0; i < 6; ++i) setItemShown(swatches_[std::size_t(i)], present[i]);
    folds_->atlas = shown_;
    setItemShown(foldLegend_, shown_ && !shown_->folds.empty());
    const State z0 = shown_ ? shown_->options.initialState : scene() ? scene()->initialState : State(0.0, 0.2, 0.0);
    startLegend_->setTitle(QwtText(tr("colours: the motion from (y, x, v) = %1").arg(stateText(z0)), QwtText::PlainText));
    setItemShown(startLegend_, bool(shown_));

    veil_->setVisible(shown_ && !shownCurrent);
    const int total = shown_ ? int(shown_->cells.size()) : 0;
    if (!reason_.isEmpty()) {
        veil_->setVisible(bool(shown_));
        setMessage(tr("No atlas for these settings<br><small>%1</small>").arg(reason_.toHtmlEscaped()));
    } else if (jobRunning() && !shownCurrent) {
        setMessage(shown_ ? tr("updating…<br><small>shown: the previous atlas</small>") : tr("computing the atlas…"));
    } else if (!shown_) {
        setMessage(tr("no atlas yet: press Run"));
    } else if (shown_->cancelled) {
        setMessage(QString());
        const QString note = tr("Cancelled: %1 of %2 cells computed (the rest drawn from coarser cells)")
                                 .arg(shown_->computed)
                                 .arg(total);
        setStatus(note);
    } else if (!shownCurrent) {
        setMessage(autoRun() ? tr("updating…") : tr("the model changed: press Run"));
    } else {
        setMessage(QString());
    }
    if (shown_ && !shown_->cancelled && statusText().startsWith(tr("Cancelled"))) setStatus(QString());
    // A cancelled atlas says so on the picture too (exports have no status line).
    const bool cancelled = shown_ && shown_->cancelled && reason_.isEmpty();
    setTextBox(CancelledNote, Qt::AlignTop | Qt::AlignRight,
               cancelled ? tr("<b>cancelled</b>: %1 of %2 cells computed,<br>the rest drawn from coarser cells")
                               .arg(shown_->computed)
                               .arg(total)
                         : QString(),
               {cancelled ? tr("<b>cancelled</b> at %1 of %2 cells").arg(shown_->computed).arg(total) : QString()},
               {}, {Qt::AlignBottom | Qt::AlignRight});
}

QString AtlasView::plotTitle(const Scene& scene) const {
    const AtlasAxis& ax = settings_.x;
    const AtlasAxis& ay = settings_.y;
    if (!ax.row || !ay.row) return viewTitle();
    return tr("Gain atlas %1 × %2 · %3").arg(rich(*ax.row), rich(*ay.row), qs(title(scene.parameters.law)));
}

QString AtlasView::plotDetails(const Scene&) const {
    const AtlasResult* r = result_.get();
    if (!r) return {};
    return countsText(*r);
}

QString AtlasView::stateText(const State& z) {
    return QStringLiteral("(%1, %2, %3)").arg(num(z[0]), num(z[1]), num(z[2]));
}

QString AtlasView::countsText(const AtlasResult& r) {
    int counts[7] = {0, 0, 0, 0, 0, 0, 0};
    int band = 0;
    for (const AtlasCell& c : r.cells) {
        ++counts[int(c.kind)];
        if (bandCell(&c)) ++band;
    }
    QString s = tr("Each cell: the motion from (y, x, v) = %1: %2 settle, %3 cycle (%4 the band's), "
                   "%5 unstable, %6 undecided; %7 multistable")
                    .arg(stateText(r.options.initialState))
                    .arg(counts[int(CellKind::Settles)])
                    .arg(counts[int(CellKind::LimitCycle)])
                    .arg(band)
                    .arg(counts[int(CellKind::Unstable)])
                    .arg(counts[int(CellKind::Undecided)])
                    .arg(counts[int(CellKind::Multistable)]);
    if (counts[int(CellKind::Invalid)]) s += tr(", %1 invalid").arg(counts[int(CellKind::Invalid)]);
    if (!r.folds.empty()) s += tr("; folds on %1 edges").arg(r.folds.size());
    if (r.cancelled) s += tr("; cancelled after %1 cells").arg(r.computed);
    return s + QStringLiteral(".");
}

QString AtlasView::cellText(const AtlasCell& c, const State& z0) {
    QString s;
    auto motion = [&](CellKind k) {
        QString m = qs(name(k));
        if (k == CellKind::LimitCycle) m += tr(", amplitude %1 m, period %2 s").arg(num(c.amplitude), num(c.period));
        if (k == CellKind::LimitCycle && c.bandArtefact) m += tr(" (the band's: the ideal model has no stable cycle)");
        return m;
    };
    if (c.kind == CellKind::Multistable) {
        s = tr("multistable: %1 attractors").arg(int(c.attractors));
        if (c.largestCycle > 0) {
            if (c.smallestCycle > 0 && c.smallestCycle < c.largestCycle)
                s += tr(", cycles %1–%2 m").arg(num(c.smallestCycle), num(c.largestCycle));
            else
                s += tr(", a cycle of %1 m").arg(num(c.largestCycle));
        }
        s += tr("; from (y, x, v) = %1 the motion: %2").arg(stateText(z0), motion(c.motion));
    } else {
        s = motion(c.kind);
    }
    return s;
}

bool AtlasView::cellAt(QPointF p, int* ix, int* iy) const {
    const AtlasAxis& ax = shown_ ? shown_->options.x : settings_.x;
    const AtlasAxis& ay = shown_ ? shown_->options.y : settings_.y;
    const int i = cellIndex(cellEdges(ax), p.x()), j = cellIndex(cellEdges(ay), p.y());
    if (i < 0 || j < 0) return false;
    *ix = i;
    *iy = j;
    return true;
}

QString AtlasView::describeAt(QPointF p) const {
    int ix = 0, iy = 0;
    if (!cellAt(p, &ix, &iy)) return {};
    const AtlasAxis& ax = shown_ ? shown_->options.x : settings_.x;
    const AtlasAxis& ay = shown_ ? shown_->options.y : settings_.y;
    if (!ax.row || !ay.row) return {};
    QString s = QStringLiteral("%1 = %2%3, %4 = %5%6")
                    .arg(rich(*ax.row), num(ax.value(ix)), unitSuffix(*ax.row), rich(*ay.row), num(ay.value(iy)),
                         unitSuffix(*ay.row));
    if (shown_ && int(shown_->cells.size()) == ax.cells * ay.cells) {
        const AtlasCell& own = shown_->cell(ix, iy);
        const AtlasCell* c = own.kind == CellKind::Pending ? coveringCell(*shown_, ix, iy) : &own;
        if (!c) {
            s += tr(": pending");
        } else {
            s += QStringLiteral(": ") + cellText(*c, shown_->options.initialState);
            if (own.kind == CellKind::Pending) s += tr(" <i>(pending: its coarser cell's)</i>");
        }
    }
    return s + tr("<br><small>click: load these values</small>");
}

void AtlasView::clicked(QPointF p) {
    int ix = 0, iy = 0;
    if (!scene() || !cellAt(p, &ix, &iy)) return;
    const AtlasAxis& ax = shown_ ? shown_->options.x : settings_.x;
    const AtlasAxis& ay = shown_ ? shown_->options.y : settings_.y;
    if (!ax.row || !ay.row) return;
    const double vx = ax.value(ix), vy = ay.value(iy);
    for (auto [row, v] : {std::pair{ax.row, vx}, std::pair{ay.row, vy}}) {
        const QString refused = outsideRange(*row, v);
        if (!refused.isEmpty()) {
            setStatus(refused, true);
            return;
        }
    }
    setStatus(tr("Loaded %1 = %2, %3 = %4 (Edit ▸ Undo puts them back)")
                  .arg(qs(ax.row->symbol), QLocale::c().toString(vx, 'g', 4), qs(ay.row->symbol),
                       QLocale::c().toString(vy, 'g', 4)));
    emit valuesRequested({qs(ax.row->key), qs(ay.row->key)}, {vx, vy});
}

}  // namespace stickslip::ui

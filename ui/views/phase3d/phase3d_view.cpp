#include "ui/views/phase3d/phase3d_view.h"

#include "ui/views/phase3d/phase3d_geometry.h"

#include "core/playback.h"
#include "core/parameters.h"
#include "core/trajectory.h"
#include "ui/style/style.h"
#include "ui/views/frame/plot_view.h"
#include "ui/views/items/cycle_overlay.h"
#include "ui/render/polyline_raster.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QImage>
#include <QKeyEvent>
#include <QLocale>
#include <QMouseEvent>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_set>
#include <vector>

namespace stickslip::ui {

namespace {

using Eigen::Vector3d;
using phase3d::AxisScale;
using phase3d::fittedProjector;
using phase3d::clipHalfPlane;

// ---------------------------------------------------------------------------------------------
// Look: every number that shapes the picture, in one place. Lengths are in pixels at 96 dpi.
// ---------------------------------------------------------------------------------------------
namespace look {
constexpr double referenceDpi = 96.0;
constexpr int depthBins = 4;                // depth cueing: 0 = nearest
constexpr std::array<double, depthBins> depthWhiten{0.0, 0.12, 0.24, 0.36};
constexpr std::array<double, depthBins> depthWidth{1.0, 0.92, 0.84, 0.76};
constexpr double mainWidth = 1.25;          // x style::trajectoryPenWidth: depth cueing thins it
constexpr double launchedWidth = 0.6;       // launched orbits: thinner than the main one
constexpr double decimationTolerancePx = 1.5;
constexpr double stickMarkerRadius = 3.6;
constexpr double startMarkerRadius = 6.0;
constexpr double tickLength = 6.0;
constexpr double labelGap = 5.0;
constexpr int maxStickMarkers = 4000;       // beyond this the markers are thinned
// Colours of the current theme (ui/style/style.h): the figure's background and ink, the planes and
// edges as mixtures of the two, the band's colours.
inline QColor background() { return style::background(); }
inline QColor backPlaneFill() { return style::blockFill(); }
inline QColor gridLine() { return style::mix(style::background(), style::ink(), 0.15); }
inline QColor backEdge() { return style::mix(style::background(), style::ink(), 0.5); }
inline QColor frontEdge() { return style::mix(style::background(), style::ink(), 0.25); }
inline QColor planeOutline() { return style::stickingBandBorder(); }
inline QColor planeTint() {   // the whole v = 0 plane, fainter than the strip
    QColor c = style::stickingBandFill();
    c.setAlpha(22);
    return c;
}
inline QColor text() { return style::ink(); }
inline QColor subtleText() { return style::subtleInk(); }
inline QColor bandLabel() { return style::stickingBandInk(); }
inline QColor noteFill() { return style::mix(style::background(), QColor(0xFF, 0xF0, 0x80), 0.3); }
inline QColor noteBorder() { return style::stickingBandBorder(); }
inline QColor warning() { return style::warning(); }
}  // namespace look

QString formatTick(double value, const AxisScale& s) {
    if (std::abs(value) < 1e-9 * s.step) return QStringLiteral("0");
    QString t = QString::number(value, 'f', s.decimals);
    if (t.startsWith(QLatin1Char('-'))) t.replace(0, 1, QChar(0x2212));
    return t;
}


// ---------------------------------------------------------------------------------------------
// Text with subscripts, in the markup of every view's labels (Qt's rich text, as the Qwt views'
// legends and boxes): "E<sub>PID</sub>" draws PID as a subscript. Of that markup the 3-D view's
// labels use only <sub>; everything else is drawn as it is written.
// ---------------------------------------------------------------------------------------------
struct TextRun {
    QString text;
    bool sub = false;
};

std::vector<TextRun> parseRuns(const QString& s) {
    static const QString open = QStringLiteral("<sub>"), close = QStringLiteral("</sub>");
    std::vector<TextRun> runs;
    int from = 0;
    while (from < s.size()) {
        const int start = s.indexOf(open, from);
        const int end = start < 0 ? -1 : s.indexOf(close, start + open.size());
        if (end < 0) break;
        if (start > from) runs.push_back({s.mid(from, start - from), false});
        runs.push_back({s.mid(start + open.size(), end - start - open.size()), true});
        from = end + close.size();
    }
    if (from < s.size()) runs.push_back({s.mid(from), false});
    return runs;
}

QFont subFont(const QFont& f) {
    QFont s = f;
    s.setPixelSize(std::max(1, qRound(f.pixelSize() * 0.72)));
    return s;
}

// Width and height (ascent + descent of the main font) of a label.
QSizeF measure(const QString& label, const QFont& font, QPaintDevice* device) {
    const QFontMetricsF fm(font, device), fs(subFont(font), device);
    double w = 0.0;
    for (const TextRun& r : parseRuns(label))
        w += r.sub ? fs.horizontalAdvance(r.text) : fm.horizontalAdvance(r.text);
    return QSizeF(w, fm.ascent() + fm.descent());
}

// Draws a label whose bounding box is centred at `centre`.
void drawLabelCentred(QPainter* p, const QPointF& centre, const QString& label, const QFont& font) {
    const QFontMetricsF fm(font, p->device()), fs(subFont(font), p->device());
    const QSizeF sz = measure(label, font, p->device());
    double x = centre.x() - sz.width() / 2;
    const double baseline = centre.y() - sz.height() / 2 + fm.ascent();
    for (const TextRun& r : parseRuns(label)) {
        p->setFont(r.sub ? subFont(font) : font);
        const double y = r.sub ? baseline + 0.28 * fm.ascent() : baseline;
        p->drawText(QPointF(x, y), r.text);
        x += r.sub ? fs.horizontalAdvance(r.text) : fm.horizontalAdvance(r.text);
    }
}

QRectF centredRect(const QPointF& c, const QSizeF& s) {
    return QRectF(c.x() - s.width() / 2, c.y() - s.height() / 2, s.width(), s.height());
}

// A label on a translucent white box, so that it stays legible over orbits and the strip.
void drawLabelBoxed(QPainter* p, const QPointF& centre, const QString& label, const QFont& font,
                    const QColor& colour, double u) {
    const QRectF r = centredRect(centre, measure(label, font, p->device())).adjusted(-3 * u, 0, 3 * u, 0);
    p->setPen(Qt::NoPen);
    p->setBrush(style::panel(170));
    p->drawRoundedRect(r, 3 * u, 3 * u);
    p->setBrush(Qt::NoBrush);
    p->setPen(colour);
    drawLabelCentred(p, centre, label, font);
}

// How far a box of size s extends from its centre along the unit direction d.
double extentAlong(const QSizeF& s, const QPointF& d) {
    return 0.5 * (std::abs(d.x()) * s.width() + std::abs(d.y()) * s.height());
}

QPointF unit(const QPointF& d) {
    const double n = std::hypot(d.x(), d.y());
    return n > 1e-12 ? d / n : QPointF(0, 1);
}

// Towards the background (depth cueing: far things fade into it).
QColor whiten(const QColor& c, double amount) {
    const QColor b = style::background();
    return QColor::fromRgbF(static_cast<float>(c.redF() + (b.redF() - c.redF()) * amount),
                            static_cast<float>(c.greenF() + (b.greenF() - c.greenF()) * amount),
                            static_cast<float>(c.blueF() + (b.blueF() - c.blueF()) * amount), c.alphaF());
}

QFont makeFont(double pointSize, double dpi, bool bold = false) {
    QFont f = QApplication::font();
    f.setPixelSize(std::max(1, qRound(pointSize * dpi / 72.0)));
    f.setBold(bold);
    return f;
}


// ---------------------------------------------------------------------------------------------
// Layout of the view: title, the area the cube is fitted to, the legend.
// ---------------------------------------------------------------------------------------------
struct Fonts {
    QFont title, subtitle, axisTitle, tick, legend, band;
    explicit Fonts(double dpi)
        : title(makeFont(style::titlePointSize, dpi, true)),
          subtitle(makeFont(style::axisLabelPointSize - 1, dpi)),
          axisTitle(makeFont(style::axisTitlePointSize, dpi)),
          tick(makeFont(style::axisLabelPointSize, dpi)),
          legend(makeFont(style::legendPointSize, dpi)),
          band(makeFont(style::axisTitlePointSize + 2, dpi, true)) {}
};

struct LegendEntry {
    enum Kind { Line, Dot, Ring, Swatch, ThickLine, Dashed } kind;
    QColor color;
    QString label;
};

}  // namespace


namespace {


// The frame around the cube, as the 2-D views (PlotView) lay theirs out: the title centred on
// top (a warning in red under it), the legend in compact rows centred at the bottom, above it the
// model in one line when the view is at least PlotView::footerMinHeight high, and the PD note
// above those on the left.
struct Layout {
    QRectF title;                        // title (and warning) lines
    QRectF cube;                         // what the cube is fitted to
    QRectF footer;                       // the model line (empty when not shown)
    QRectF note;                         // PD note (empty when none)
    struct Placed {
        QRectF icon;
        QPointF labelCentre;
        std::size_t entry;
    };
    std::vector<Placed> legend;          // legend entries, placed
};

std::vector<LegendEntry> legendEntries(const Phase3DView::Geometry* g) {
    std::vector<LegendEntry> e{
        {LegendEntry::Line, style::modeColor(Mode::Stick), style::modeLabel(Mode::Stick)},
        {LegendEntry::Line, style::modeColor(Mode::SlipPositive), style::modeLabel(Mode::SlipPositive)},
        {LegendEntry::Line, style::modeColor(Mode::SlipNegative), style::modeLabel(Mode::SlipNegative)},
        {LegendEntry::Dot, style::stickMarker(), QStringLiteral("stick entry")},
        {LegendEntry::Ring, style::ink(), QStringLiteral("start")},
    };
    if (!g) return e;
    if (!g->cycle.empty())
        e.push_back({LegendEntry::ThickLine, overlay::cycleHighlightColor(),
                     QStringLiteral("limit cycle (period %1 s)").arg(QLocale::c().toString(g->cyclePeriod, 'g', 3))});
    if (g->hasReference) e.push_back({LegendEntry::Dashed, overlay::referenceColor(Mode::SlipPositive), g->referenceLabel});
    if (g->orbits.size() > 1)
        e.push_back({LegendEntry::Ring, style::launchedAccent(), QStringLiteral("launched")});
    if (g->pid) {
        e.push_back({LegendEntry::Swatch, style::stickingBandFill(), QStringLiteral("sticking band S")});
        if (g->hasEquilibrium)
            e.push_back({LegendEntry::ThickLine, style::equilibriumSet(), QStringLiteral("E<sub>PID</sub> (x = v = 0)")});
    } else {
        e.push_back({LegendEntry::Swatch, style::stickingBandFill(),
                     QStringLiteral("E<sub>PD</sub>: |x| \u2264 F<sub>s</sub>/K<sub>p</sub>, v = 0")});
    }
    return e;
}


QString pdNote() { return QStringLiteral("PD: the phase space is the (x, v) plane; see phase-xv"); }

Layout computeLayout(const QRectF& rect, double u, const Fonts& f, const Phase3DView::Geometry* g,
                     bool showLegend, QPaintDevice* device) {
    Layout l;
    // The plots' contents margins and spacings.
    const QMargins m = PlotView::contentsMargins;
    const QRectF inner = rect.adjusted(m.left() * u, m.top() * u, -m.right() * u, -m.bottom() * u);
    const QFontMetricsF ft(f.title, device), fs(f.subtitle, device), fl(f.legend, device);
    const bool warning = g && !g->warning.isEmpty();
    l.title = QRectF(inner.left(), inner.top(), inner.width(), ft.height() + (warning ? fs.height() : 0.0));
    double bottom = inner.bottom();

    // Legend: entries flowed into centred rows, as QwtLegend does below the plots.
    if (showLegend) {
        const auto entries = legendEntries(g);
        const double iconW = 22 * u, iconH = 12 * u, gap = 5 * u, itemGap = 10 * u;
        const double rowH = std::max(fl.height(), iconH) + 3 * u;
        std::vector<std::vector<std::pair<std::size_t, double>>> rows(1);
        double rowW = 0.0;
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const double w = iconW + gap + measure(entries[i].label, f.legend, device).width();
            if (!rows.back().empty() && rowW + itemGap + w > inner.width()) {
                rows.emplace_back();
                rowW = 0.0;
            }
            rowW += (rows.back().empty() ? 0.0 : itemGap) + w;
            rows.back().emplace_back(i, w);
        }
        bottom -= rowH * rows.size();
        for (std::size_t r = 0; r < rows.size(); ++r) {
            double width = 0.0;
            for (const auto& [i, w] : rows[r]) width += w;
            width += itemGap * (rows[r].size() - 1);
            double x = inner.center().x() - width / 2;
            const double cy = bottom + (r + 0.5) * rowH;
            for (const auto& [i, w] : rows[r]) {
                Layout::Placed p;
                p.entry = i;
                p.icon = QRectF(x, cy - iconH / 2, iconW, iconH);
                const double labelW = w - iconW - gap;
                p.labelCentre = QPointF(x + iconW + gap + labelW / 2, cy);
                l.legend.push_back(p);
                x += w + itemGap;
            }
        }
        bottom -= 2 * u;
    }
    // The footer where a plot of this size has one (PlotView::footerFor): the model line.
    if (g && !g->subtitle.isEmpty() && PlotView::footerFor(rect.size() / u) != PlotView::Footer::None) {
        l.footer = QRectF(inner.left(), bottom - fs.height(), inner.width(), fs.height());
        bottom = l.footer.top() - 2 * u;
    }
    QRectF area(inner.left(), l.title.bottom() + 6 * u, inner.width(), bottom - (l.title.bottom() + 6 * u));
    if (g && !g->pid) {
        const QSizeF ns = measure(pdNote(), f.legend, device);
        l.note = QRectF(area.left(), area.bottom() - ns.height() - 10 * u, ns.width() + 20 * u,
                        ns.height() + 10 * u);
        area.setBottom(l.note.top() - 4 * u);
    }

    // The whole area, less room for the tick labels and axis titles around the cube (the axis
    // titles below it): the projection is fitted to it (fittedProjector), so the box fills a
    // wide dock as well as a square one.
    const double cubeW = std::min(area.width(), area.height() * 2.0);
    l.cube = QRectF(area.left() + (area.width() - cubeW) / 2, area.top(), cubeW, area.height());
    const double labelRoom = 2.8 * QFontMetricsF(f.tick, device).height();
    l.cube = l.cube.adjusted(labelRoom, labelRoom * 0.6, -labelRoom, -1.25 * labelRoom);
    if (l.cube.width() < 10 || l.cube.height() < 10) l.cube = area;
    return l;
}

Vector3d corner(int sx, int sy, int sz) { return Vector3d(sx, sy, sz); }

// Sign of the back face perpendicular to `axis` (the one seen from inside).
int backSign(const Projector& pr, int axis) {
    if (pr.faceFront(axis, +1)) return -1;
    if (pr.faceFront(axis, -1)) return +1;
    return pr.camera().eye()[axis] >= 0 ? -1 : +1;
}

// A point on the edge parallel to `axis` at the other two coordinates (sb, sc).
Vector3d edgePoint(int axis, double t, int sb, int sc) {
    Vector3d q;
    q[axis] = t;
    q[(axis + 1) % 3] = sb;
    q[(axis + 2) % 3] = sc;
    return q;
}

// ---------------------------------------------------------------------------------------------
// The painting, in layers from back to front.
// ---------------------------------------------------------------------------------------------
class Painter {
public:
    Painter(QPainter* p, const Projector& pr, const Phase3DView::Geometry* g, const Fonts& f, double u)
        : p_(p), pr_(pr), g_(g), f_(f), u_(u) {
        double dmin = std::numeric_limits<double>::infinity(), dmax = -dmin;
        for (int sx : {-1, 1})
            for (int sy : {-1, 1})
                for (int sz : {-1, 1}) {
                    const double d = pr.depth(corner(sx, sy, sz));
                    dmin = std::min(dmin, d), dmax = std::max(dmax, d);
                }
        dmin_ = dmin;
        dspan_ = std::max(dmax - dmin, 1e-9);
        for (int k = 0; k < 3; ++k) back_[k] = backSign(pr, k);
        const double planeZ = g ? g->planeZ : 0.0;
        eyeAbove_ = pr.camera().perspective ? pr.camera().eye()[2] > planeZ : pr.camera().pitchDeg > 0;
    }

    QPointF at(const Vector3d& q) const { return pr_.project(q); }

    void backPlanes() {
        for (int k = 0; k < 3; ++k) {
            const int i = (k + 1) % 3, j = (k + 2) % 3;
            auto pt = [&](double a, double b) {
                Vector3d q;
                q[k] = back_[k];
                q[i] = a;
                q[j] = b;
                return at(q);
            };
            QPolygonF face{pt(-1, -1), pt(1, -1), pt(1, 1), pt(-1, 1)};
            p_->setPen(Qt::NoPen);
            p_->setBrush(look::backPlaneFill());
            p_->drawPolygon(face);
            if (!g_) continue;
            p_->setPen(QPen(look::gridLine(), 1.0 * u_));
            for (double tv : g_->axis[i].ticks) {
                const double t = g_->axis[i].toUnit(tv);
                if (std::abs(std::abs(t) - 1.0) < 1e-9) continue;
                p_->drawLine(pt(t, -1), pt(t, 1));
            }
            for (double tv : g_->axis[j].ticks) {
                const double t = g_->axis[j].toUnit(tv);
                if (std::abs(std::abs(t) - 1.0) < 1e-9) continue;
                p_->drawLine(pt(-1, t), pt(1, t));
            }
        }
        p_->setBrush(Qt::NoBrush);
    }

    void boxEdges() {
        for (int a = 0; a < 3; ++a)
            for (int sb : {-1, 1})
                for (int sc : {-1, 1}) {
                    const int b = (a + 1) % 3, c = (a + 2) % 3;
                    const bool onBack = sb == back_[b] || sc == back_[c];
                    p_->setPen(onBack ? QPen(look::backEdge(), 1.2 * u_) : QPen(look::frontEdge(), 1.0 * u_));
                    p_->drawLine(at(edgePoint(a, -1, sb, sc)), at(edgePoint(a, 1, sb, sc)));
                }
    }

    // The v = 0 plane: a dashed outline through the box, with the sticking strip and E_PID in it.
    void plane() {
        if (!g_) return;
        const double z = g_->planeZ;
        const bool inside = z > -1.0 + 1e-9 && z < 1.0 - 1e-9;
        if (inside) {
            QPen pen(look::planeOutline(), 1.1 * u_, Qt::DashLine);
            pen.setDashPattern({6, 4});
            p_->setPen(pen);
            p_->setBrush(look::planeTint());
            p_->drawPolygon(QPolygonF{at({-1, -1, z}), at({1, -1, z}), at({1, 1, z}), at({-1, 1, z})});
        }
        if (g_->band.size() >= 3) {
            QPolygonF poly;
            for (const auto& q : g_->band) poly << at(q);
            p_->setPen(Qt::NoPen);
            p_->setBrush(style::stickingBandFill());
            p_->drawPolygon(poly);
            p_->setPen(QPen(style::stickingBandBorder(), 1.6 * u_));
            for (const auto& [a, b] : g_->bandBorders) p_->drawLine(at(a), at(b));
        }
        p_->setBrush(Qt::NoBrush);
        if (inside) {
            // "v = 0" at the corner of the plane that is farthest right on screen.
            QPointF best = at({-1, -1, z});
            for (int sx : {-1, 1})
                for (int sy : {-1, 1}) {
                    const QPointF q = at({double(sx), double(sy), z});
                    if (q.x() > best.x()) best = q;
                }
            p_->setPen(look::bandLabel());
            const QSizeF s = measure(QStringLiteral("v = 0"), f_.tick, p_->device());
            drawLabelCentred(p_, best + QPointF(s.width() / 2 + 6 * u_, 0), QStringLiteral("v = 0"), f_.tick);
        }
    }

    void planeLabels() {
        if (!g_) return;
        if (equilibriumLabel_) {
            // Not over S1 or S2 (a small view brings them together; the legend names E_PID too).
            const QString e = QStringLiteral("E<sub>PID</sub>"), s1 = QStringLiteral("S<sub>1</sub>"), s2 = QStringLiteral("S<sub>2</sub>");
            const QRectF re = centredRect(*equilibriumLabel_, measure(e, f_.band, p_->device()));
            bool clear = true;
            if (g_->pid && g_->hasS1)
                clear = clear && !re.intersects(centredRect(at(g_->s1Centre), measure(s1, f_.band, p_->device())));
            if (g_->pid && g_->hasS2)
                clear = clear && !re.intersects(centredRect(at(g_->s2Centre), measure(s2, f_.band, p_->device())));
            if (clear) drawLabelBoxed(p_, *equilibriumLabel_, e, f_.band, style::equilibriumSet(), u_);
        }
        if (g_->pid) {
            if (g_->hasS1) drawLabelBoxed(p_, at(g_->s1Centre), QStringLiteral("S<sub>1</sub>"), f_.band, look::bandLabel(), u_);
            if (g_->hasS2) drawLabelBoxed(p_, at(g_->s2Centre), QStringLiteral("S<sub>2</sub>"), f_.band, look::bandLabel(), u_);
        } else if (g_->hasS1) {
            drawLabelBoxed(p_, at(g_->s1Centre), QStringLiteral("E<sub>PD</sub>"), f_.band, look::bandLabel(), u_);
        }
    }

    void equilibrium() {
        if (!g_ || !g_->hasEquilibrium) return;
        QPen pen(style::equilibriumSet(), style::equilibriumPenWidth * style::lineScale() * u_);
        pen.setCapStyle(Qt::FlatCap);
        p_->setPen(pen);
        const QPointF a = at(g_->eLo), b = at(g_->eHi);
        p_->drawLine(a, b);
        // Label beside the segment, on the side away from the box centre, above it.
        const QPointF along = unit(b - a);
        QPointF normal(-along.y(), along.x());
        if (normal.y() > 0) normal = -normal;
        const QSizeF s = measure(QStringLiteral("E<sub>PID</sub>"), f_.band, p_->device());
        const QPointF end = a.x() > b.x() ? a : b;
        const QPointF c = end + normal * (extentAlong(s, normal) + 6 * u_) + QPointF(s.width() * 0.35, 0);
        equilibriumLabel_ = c;
    }

    // Orbits: sorted into polylines by side of the v = 0 plane, depth bin, mode and kind.
    struct Buckets {
        // [side: 0 far, 1 near][bin][launched][mode]
        std::vector<QPolygonF> polys[2][look::depthBins][2][3];
    };

    // With `decimate`, two reductions that leave the picture unchanged at the pixel level:
    // sub-pixel steps are dropped along each polyline (mode changes, v sign changes and the ends
    // are kept; events are mode changes), and a short segment is skipped when the cells it covers
    // were already drawn with the same pen (a converged limit cycle retraces itself every period).
    void collectOrbits(bool decimate, const QRectF& area, Buckets* out, std::size_t* drawn) const {
        if (!g_) return;
        const double tol2 = std::pow(look::decimationTolerancePx * u_, 2);
        // Coverage grid: one byte per cell holding the pen (1 + bucket index) that last drew it.
        const double cell = std::max(1.0, std::sqrt(area.width() * area.height() / 4.0e6));
        const int gw = decimate ? static_cast<int>(std::ceil(area.width() / cell)) + 1 : 0;
        const int gh = decimate ? static_cast<int>(std::ceil(area.height() / cell)) + 1 : 0;
        std::vector<std::uint8_t>& coverage = g_->scratch.coverage;
        coverage.assign(static_cast<std::size_t>(gw) * gh, 0);
        auto cellOf = [&](const QPointF& q) -> long {
            const int cx = static_cast<int>(std::floor((q.x() - area.left()) / cell));
            const int cy = static_cast<int>(std::floor((q.y() - area.top()) / cell));
            if (cx < 0 || cy < 0 || cx >= gw || cy >= gh) return -1;
            return static_cast<long>(cy) * gw + cx;
        };
        std::vector<QPointF>& s = g_->scratch.screen;
        std::vector<double>& d = g_->scratch.depth;
        std::vector<std::size_t>& keep = g_->scratch.keep;
        for (const auto& o : g_->orbits) {
            const std::size_t n = o.p.size();
            if (n < 2) continue;
            s.resize(n);
            d.resize(n);
            for (std::size_t i = 0; i < n; ++i) s[i] = pr_.project(o.p[i], &d[i]);
            keep.clear();
            keep.push_back(0);
            for (std::size_t i = 1; i < n; ++i) {
                const bool last = i + 1 == n;
                const bool change = o.mode[i] != o.mode[i - 1] || ((o.v[i] > 0) != (o.v[i - 1] > 0));
                const bool nextChange = !last && o.mode[i + 1] != o.mode[i];
                if (!decimate || last || change || nextChange) {
                    keep.push_back(i);
                    continue;
                }
                const QPointF delta = s[i] - s[keep.back()];
                if (delta.x() * delta.x() + delta.y() * delta.y() >= tol2) keep.push_back(i);
            }
            const int launched = o.launched ? 1 : 0;
            int curKey = -1;
            QPolygonF cur;
            auto flush = [&]() {
                if (curKey >= 0 && cur.size() >= 2) {
                    const int side = curKey / 1000, bin = (curKey / 10) % 100, mode = curKey % 10;
                    *drawn += cur.size();
                    out->polys[side][bin][launched][mode].push_back(cur);
                }
                cur.clear();
                curKey = -1;
            };
            for (std::size_t j = 0; j + 1 < keep.size(); ++j) {
                const std::size_t a = keep[j], b = keep[j + 1];
                const Mode m = o.mode[a];
                int side;
                if (m == Mode::Stick) {
                    side = 1;  // in the plane: drawn over the strip
                } else {
                    const bool above = o.v[a] + o.v[b] > 0;
                    side = above == eyeAbove_ ? 1 : 0;
                }
                const double f = (d[a] - dmin_) / dspan_;
                const int bin = std::clamp(static_cast<int>(f * look::depthBins), 0, look::depthBins - 1);
                const int key = side * 1000 + bin * 10 + static_cast<int>(m);
                if (decimate) {
                    const auto pen = static_cast<std::uint8_t>(
                        1 + ((side * look::depthBins + bin) * 2 + launched) * 3 + static_cast<int>(m));
                    const QPointF delta = s[b] - s[a];
                    const bool isShort = std::abs(delta.x()) + std::abs(delta.y()) <= 4.0 * cell;
                    const long c0 = cellOf(s[a]), c1 = cellOf((s[a] + s[b]) / 2), c2 = cellOf(s[b]);
                    if (isShort && c0 >= 0 && c1 >= 0 && c2 >= 0 && coverage[c0] == pen &&
                        coverage[c1] == pen && coverage[c2] == pen) {
                        flush();  // already drawn with this pen
                        continue;
                    }
                    for (long c : {c0, c1, c2})
                        if (c >= 0) coverage[static_cast<std::size_t>(c)] = pen;
                }
                if (key != curKey) {
                    flush();
                    curKey = key;
                    cur << s[a];
                }
                cur << s[b];
            }
            flush();
        }
    }

    void orbits(const Buckets& b, int side) {
        for (int bin = look::depthBins - 1; bin >= 0; --bin)
            for (int launched = 1; launched >= 0; --launched)
                for (int m = 0; m < 3; ++m) {
                    const auto& polys = b.polys[side][bin][launched][m];
                    if (polys.empty()) continue;
                    const QColor c = whiten(style::modeColor(static_cast<Mode>(m)), look::depthWhiten[bin]);
                    const double w = style::trajectoryPenWidth * style::lineScale() * look::depthWidth[bin] *
                                     (launched ? look::launchedWidth : look::mainWidth) * u_;
                    QPen pen(c, w);
                    pen.setCapStyle(Qt::FlatCap);
                    pen.setJoinStyle(Qt::BevelJoin);
                    p_->setPen(pen);
                    for (const QPolygonF& poly : polys) p_->drawPolyline(poly);
                }
    }

    // One period of the limit cycle: a wide translucent band under the orbits, one stroke.
    void cycleHighlight(const QRectF& area) {
        if (!g_ || g_->cycle.size() < 2) return;
        QPolygonF line;
        line.reserve(int(g_->cycle.size()));
        for (const Vector3d& v : g_->cycle) {
            const QPointF q = at(v);
            // Steps under 2 px do not show in a 13 px band.
            if (!line.isEmpty() && std::abs(q.x() - line.back().x()) + std::abs(q.y() - line.back().y()) < 2.0 * u_)
                continue;
            line << q;
        }
        if (line.size() >= 2 && line.back() != at(g_->cycle.back())) line << at(g_->cycle.back());
        // A wide stroke costs QPainter an outline per vertex: PolylineRaster where it can.
        if (PolylineRaster::usable(p_)) {
            RasterLayer layer;
            PolylineRaster raster(p_, area, &layer);
            const QTransform& t = raster.transform();
            for (QPointF& q : line) q = t.map(q);
            raster.stroke(line, overlay::cycleHighlightColor(),
                          raster.deviceWidth(QPen(Qt::black, overlay::cycleHighlightWidth * u_)));
            raster.finish(RasterLayer::Key{});
            return;
        }
        QPen pen(overlay::cycleHighlightColor(), overlay::cycleHighlightWidth * u_);
        pen.setCapStyle(Qt::RoundCap);
        pen.setJoinStyle(Qt::RoundJoin);
        p_->setPen(pen);
        p_->setBrush(Qt::NoBrush);
        p_->drawPolyline(line);
    }

    // The reference run: runs of one mode in the muted mode colours, dashed.
    void referenceOrbit() {
        if (!g_ || !g_->hasReference) return;
        const Phase3DView::Geometry::Orbit& o = g_->reference;
        const std::size_t n = o.p.size();
        const double tol2 = std::pow(0.7 * u_, 2);
        std::size_t start = 0;
        QPolygonF line;
        while (start + 1 < n) {
            const Mode m = o.mode[start];
            std::size_t end = start + 1;
            while (end + 1 < n && o.mode[end] == m) ++end;
            line.clear();
            for (std::size_t i = start; i <= end; ++i) {
                const QPointF q = at(o.p[i]);
                if (i != end && !line.isEmpty()) {
                    const QPointF d = q - line.back();
                    if (d.x() * d.x() + d.y() * d.y() < tol2) continue;
                }
                line << q;
            }
            if (line.size() >= 2) {
                p_->setPen(overlay::referencePen(overlay::referenceColor(m), style::trajectoryPenWidth * u_));
                p_->drawPolyline(line);
            }
            start = end;
        }
    }

    void markers() {
        if (!g_) return;
        p_->setPen(QPen(style::background(), 1.0 * u_));
        p_->setBrush(style::stickMarker());
        const double r = look::stickMarkerRadius * u_;
        // One marker per spot: a converged limit cycle sticks at the same place every period.
        std::unordered_set<std::uint64_t> used;
        for (const auto& o : g_->orbits) {
            const std::size_t n = o.stickEntries.size();
            const std::size_t every = n > std::size_t(look::maxStickMarkers) ? n / look::maxStickMarkers + 1 : 1;
            for (std::size_t i = 0; i < n; i += every) {
                const QPointF c = at(o.stickEntries[i]);
                const auto cx = static_cast<std::int64_t>(std::floor(c.x() / (2 * r)));
                const auto cy = static_cast<std::int64_t>(std::floor(c.y() / (2 * r)));
                if (!used.insert((static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy)).second)
                    continue;
                p_->drawEllipse(c, r, r);
            }
        }
        const double rs = look::startMarkerRadius * u_;
        for (const auto& o : g_->orbits) {
            if (!o.hasStart) continue;
            const QPointF c = at(o.start);
            p_->setBrush(Qt::NoBrush);
            p_->setPen(QPen(style::background(), 4.0 * u_));
            p_->drawEllipse(c, rs, rs);
            p_->setPen(QPen(o.launched ? style::launchedAccent() : style::ink(), 2.0 * u_));
            p_->drawEllipse(c, rs, rs);
        }
        p_->setBrush(Qt::NoBrush);
    }

    // Ticks, tick labels and the axis title of each axis, on the silhouette edge of the box that
    // is lowest on screen (y and x) or leftmost (v).
    void axes() {
        static const QString titles[3] = {QStringLiteral("y = \u222Bx dt (m\u00b7s)"), QStringLiteral("x (m)"),
                                          QStringLiteral("v (m/s)")};
        const QPointF centre = at(Vector3d::Zero());
        std::vector<QRectF> placed;  // tick labels of all axes: none may overlap another
        for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            int bestB = -1, bestC = -1;
            bool found = false;
            double bestScore = -std::numeric_limits<double>::infinity();
            // Silhouette edges first; when the view is along an axis there may be none.
            for (int pass = 0; pass < 2 && !found; ++pass) {
                for (int sb : {-1, 1})
                    for (int sc : {-1, 1}) {
                        const bool silhouette = pr_.faceFront(b, sb) != pr_.faceFront(c, sc);
                        if (pass == 0 && !silhouette) continue;
                        const QPointF mid = at(edgePoint(a, 0, sb, sc));
                        const double score = a == 2 ? -mid.x() : mid.y();
                        if (score > bestScore) bestScore = score, bestB = sb, bestC = sc, found = true;
                    }
            }
            const AxisScale& s = g_ ? g_->axis[a] : AxisScale();
            const std::vector<double> fallbackTicks{-1.0, 0.0, 1.0};
            const std::vector<double>& ticks = g_ ? s.ticks : fallbackTicks;
            Vector3d outward = Vector3d::Zero();
            outward[b] = bestB;
            outward[c] = bestC;
            const QPointF mid = at(edgePoint(a, 0, bestB, bestC));
            QPointF dir = unit(at(edgePoint(a, 0, bestB, bestC) + 0.1 * outward) - mid);
            // Keep the labels off the box: the direction must also point away from its centre.
            if (QPointF::dotProduct(dir, mid - centre) < 0) dir = unit(mid - centre);

            p_->setPen(QPen(look::backEdge(), 1.2 * u_));
            double maxExtent = 0.0;
            for (double tv : ticks) {
                const double t = g_ ? s.toUnit(tv) : tv;
                const QPointF q = at(edgePoint(a, t, bestB, bestC));
                p_->setPen(QPen(look::backEdge(), 1.2 * u_));
                p_->drawLine(q, q + dir * look::tickLength * u_);
                if (!g_) continue;
                const QString label = formatTick(tv, s);
                const QSizeF sz = measure(label, f_.tick, p_->device());
                const double ext = extentAlong(sz, dir);
                const QPointF lc = q + dir * ((look::tickLength + look::labelGap) * u_ + ext);
                const QRectF r = centredRect(lc, sz).adjusted(-2 * u_, -1 * u_, 2 * u_, 1 * u_);
                bool overlaps = false;
                for (const QRectF& o : placed) overlaps = overlaps || o.intersects(r);
                if (overlaps) continue;
                placed.push_back(r);
                maxExtent = std::max(maxExtent, 2 * ext);
                p_->setPen(look::text());
                drawLabelCentred(p_, lc, label, f_.tick);
            }
            const QSizeF ts = measure(titles[a], f_.axisTitle, p_->device());
            const QPointF tc = mid + dir * ((look::tickLength + 2 * look::labelGap + 4) * u_ + maxExtent +
                                            extentAlong(ts, dir));
            p_->setPen(look::text());
            drawLabelCentred(p_, tc, titles[a], f_.axisTitle);
        }
    }

private:
    QPainter* p_;
    const Projector& pr_;
    const Phase3DView::Geometry* g_;
    const Fonts& f_;
    double u_;
    double dmin_ = 0.0, dspan_ = 1.0;
    int back_[3] = {-1, -1, -1};
    bool eyeAbove_ = true;
    std::optional<QPointF> equilibriumLabel_;  // drawn with the other plane labels, over the orbits
};

// The legend entries as the plots' legends draw them: an icon, then the label, no frame.
void drawLegend(QPainter* p, const Layout& layout, const std::vector<LegendEntry>& entries, const QFont& font,
                double u) {
    for (const Layout::Placed& placed : layout.legend) {
        const LegendEntry& e = entries[placed.entry];
        const QRectF& icon = placed.icon;
        const double y = icon.center().y();
        const QPointF a(icon.left() + 1 * u, y), b(icon.right() - 1 * u, y), c = icon.center();
        switch (e.kind) {
        case LegendEntry::Line: {
            QPen pen(e.color, 3.0 * u);
            pen.setCapStyle(Qt::FlatCap);
            p->setPen(pen);
            p->drawLine(a, b);
            break;
        }
        case LegendEntry::ThickLine: {
            QPen pen(e.color, style::equilibriumPenWidth * u);
            pen.setCapStyle(Qt::FlatCap);
            p->setPen(pen);
            p->drawLine(a, b);
            break;
        }
        case LegendEntry::Dashed:
            p->setPen(overlay::referencePen(e.color, 2.5 * u));
            p->drawLine(a, b);
            break;
        case LegendEntry::Dot:
            p->setPen(QPen(style::background(), 1.0 * u));
            p->setBrush(e.color);
            p->drawEllipse(c, look::stickMarkerRadius * u, look::stickMarkerRadius * u);
            break;
        case LegendEntry::Ring:
            p->setBrush(Qt::NoBrush);
            p->setPen(QPen(e.color, 2.0 * u));
            p->drawEllipse(c, 0.8 * look::startMarkerRadius * u, 0.8 * look::startMarkerRadius * u);
            break;
        case LegendEntry::Swatch:
            p->setPen(Qt::NoPen);
            p->setBrush(e.color);
            p->drawRect(icon);
            p->setPen(QPen(style::stickingBandBorder(), 2.0 * u));
            p->drawLine(icon.topLeft(), icon.topRight());
            p->drawLine(icon.bottomLeft(), icon.bottomRight());
            break;
        }
        p->setBrush(Qt::NoBrush);
        p->setPen(look::text());
        drawLabelCentred(p, placed.labelCentre, e.label, font);
    }
}


}  // namespace

// ---------------------------------------------------------------------------------------------
// Phase3DView
// ---------------------------------------------------------------------------------------------
Phase3DView::Phase3DView(QWidget* parent) : View(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::OpenHandCursor);
    setToolTip(navigationHelp());
}

QString Phase3DView::navigationHelp() {
    return tr("Drag or arrow keys: rotate \u00b7 wheel or +/\u2212: zoom \u00b7 double-click or Home: "
              "reset view \u00b7 P: perspective/orthographic \u00b7 Shift+click: launch a trajectory "
              "from that point of the v = 0 plane");
}

Phase3DView::~Phase3DView() = default;

void Phase3DView::changeEvent(QEvent* event) {
    View::changeEvent(event);
    ++pictureVersion_;  // a palette, font or style change may change the picture
    update();
}

void Phase3DView::setScene(const ScenePtr& scene) {
    scene_ = scene;
    ++pictureVersion_;
    geometry_ = scene ? phase3d::buildGeometry(*scene) : nullptr;
    // The model line is the footer of a large view, and the tooltip always.
    const QString tip = geometry_ && !geometry_->subtitle.isEmpty()
                            ? geometry_->subtitle + QStringLiteral("\n") + navigationHelp()
                            : navigationHelp();
    if (tip != toolTip()) setToolTip(tip);
    update();
}

void Phase3DView::setLegendVisible(bool visible) {
    if (visible == legendVisible_) return;
    legendVisible_ = visible;
    ++pictureVersion_;
    update();
}

void Phase3DView::resetZoom() { setCamera(Camera3D::defaultView()); }

void Phase3DView::setCamera(const Camera3D& camera) {
    if (camera == camera_) return;
    camera_ = camera;
    ++pictureVersion_;
    update();
}

void Phase3DView::paint(QPainter* painter, const QRectF& rect, double dpi) const {
    paintPicture(painter, rect, dpi);
    paintPlayhead(painter, rect, dpi);
}

void Phase3DView::paintPlayhead(QPainter* painter, const QRectF& rect, double dpi) const {
    const Geometry* g = geometry_.get();
    if (!g || !scene_ || !hasPlayhead()) return;
    const std::optional<PlaybackSample> s = sampleAt(*scene_->main, playhead());
    if (!s) return;
    if (!(dpi > 0)) dpi = look::referenceDpi;
    const double u = dpi / look::referenceDpi;
    const Fonts fonts(dpi);
    const Layout layout = computeLayout(rect, u, fonts, g, legendVisible_, painter->device());
    const Projector pr = fittedProjector(camera_, layout.cube);
    // The main run's state at t, ringed in its mode's colour.
    const Vector3d q(g->axis[0].toUnit(s->z[0]), g->axis[1].toUnit(s->z[1]), g->axis[2].toUnit(s->z[2]));
    painter->save();
    painter->setClipRect(rect);
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setPen(QPen(style::ink(), 2.5 * u));
    painter->setBrush(style::modeColor(s->mode));
    painter->drawEllipse(pr.project(q), 9.0 * u, 9.0 * u);
    painter->restore();
}

void Phase3DView::paintPicture(QPainter* painter, const QRectF& rect, double dpi) const {
    QElapsedTimer timer;
    timer.start();
    if (!(dpi > 0)) dpi = look::referenceDpi;
    const double u = dpi / look::referenceDpi;
    const Fonts fonts(dpi);
    const Geometry* g = geometry_.get();

    painter->save();
    painter->setClipRect(rect);
    painter->fillRect(rect, look::background());
    painter->setRenderHint(QPainter::Antialiasing, true);
    painter->setRenderHint(QPainter::TextAntialiasing, true);

    const Layout layout = computeLayout(rect, u, fonts, g, legendVisible_, painter->device());
    const Projector pr = fittedProjector(camera_, layout.cube);
    Painter pt(painter, pr, g, fonts, u);

    pt.backPlanes();
    pt.boxEdges();
    std::size_t drawn = 0;
    Painter::Buckets buckets;
    const bool decimate = g && g->samples > decimationThreshold;
    pt.collectOrbits(decimate, rect, &buckets, &drawn);
    pt.cycleHighlight(rect);  // under everything of the motion
    pt.referenceOrbit();
    pt.orbits(buckets, 0);  // the far side of the v = 0 plane, seen through the strip
    pt.plane();
    pt.equilibrium();
    pt.orbits(buckets, 1);  // in the plane and on the near side
    pt.markers();
    pt.planeLabels();
    pt.axes();

    // Title (and warning), footer, legend, notes: placed as in the 2-D plots.
    painter->setPen(look::text());
    painter->setFont(fonts.title);
    const QFontMetricsF ft(fonts.title, painter->device()), fs(fonts.subtitle, painter->device());
    painter->drawText(QRectF(layout.title.left(), layout.title.top(), layout.title.width(), ft.height()),
                      Qt::AlignHCenter | Qt::AlignVCenter, viewTitle());
    if (g && !g->warning.isEmpty()) {
        painter->setFont(fonts.subtitle);
        painter->setPen(look::warning());
        painter->drawText(QRectF(layout.title.left(), layout.title.top() + ft.height(), layout.title.width(),
                                 fs.height()),
                          Qt::AlignHCenter | Qt::AlignVCenter, g->warning);
    }
    if (g && !layout.footer.isEmpty()) {
        painter->setFont(fonts.subtitle);
        painter->setPen(look::subtleText());
        painter->drawText(layout.footer, Qt::AlignHCenter | Qt::AlignVCenter, g->subtitle);
    }
    if (legendVisible_) drawLegend(painter, layout, legendEntries(g), fonts.legend, u);
    if (!layout.note.isEmpty()) {
        painter->setPen(QPen(look::noteBorder(), 1.0 * u));
        painter->setBrush(look::noteFill());
        painter->drawRoundedRect(layout.note, 4 * u, 4 * u);
        painter->setPen(look::text());
        drawLabelCentred(painter, layout.note.center(), pdNote(), fonts.legend);
    }
    if (!g || g->samples == 0) {
        painter->setPen(look::subtleText());
        drawLabelCentred(painter, layout.cube.center(), tr("No trajectory to show yet"), fonts.axisTitle);
    }
    painter->restore();

    stats_.samples = g ? g->samples : 0;
    stats_.drawn = drawn;
    stats_.milliseconds = timer.nsecsElapsed() / 1e6;
}


// ---------------------------------------------------------------------------------------------
// Interaction
// ---------------------------------------------------------------------------------------------
namespace {
constexpr double kDegreesPerPixel = 0.4;
constexpr double kKeyStepDeg = 5.0;
constexpr double kZoomPerNotch = 1.15;
constexpr int kClickSlopPx = 4;
}  // namespace

void Phase3DView::paintEvent(QPaintEvent*) {
    // The picture is rendered once per scene, size, camera and legend and kept; a playback tick
    // blits it and draws the marker over it.
    // The window's presentation mode: text and lines larger (style::textScale()).
    const double dpi = (logicalDpiY() > 0 ? logicalDpiY() : look::referenceDpi) * style::textScale();
    const qreal ratio = devicePixelRatioF();
    const PictureKey key{pictureVersion_, size(), ratio};
    if (picture_.isNull() || !(pictureKey_ == key)) {
        picture_ = QImage((QSizeF(size()) * ratio).toSize(), QImage::Format_ARGB32_Premultiplied);
        picture_.setDevicePixelRatio(ratio);
        picture_.fill(Qt::transparent);
        QPainter p(&picture_);
        paintPicture(&p, QRectF(rect()), dpi);
        pictureKey_ = key;
        ++pictureRenders_;
    }
    QPainter painter(this);
    painter.drawImage(QPointF(0, 0), picture_);
    paintPlayhead(&painter, QRectF(rect()), dpi);
}

void Phase3DView::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return View::mousePressEvent(event);
    dragging_ = true;
    dragMoved_ = false;
    pressPos_ = lastPos_ = event->position().toPoint();
    setCursor(Qt::ClosedHandCursor);
    event->accept();
}

void Phase3DView::mouseMoveEvent(QMouseEvent* event) {
    if (!dragging_) return View::mouseMoveEvent(event);
    const QPoint pos = event->position().toPoint();
    if ((pos - pressPos_).manhattanLength() > kClickSlopPx) dragMoved_ = true;
    if (dragMoved_) {
        const QPoint d = pos - lastPos_;
        Camera3D c = camera_;
        // The scene turns with the mouse: dragging right turns it right, dragging down tilts its
        // near side down (the camera rises).
        c.rotate(-d.x() * kDegreesPerPixel, d.y() * kDegreesPerPixel);
        setCamera(c);
        lastPos_ = pos;
    }
    event->accept();
}

void Phase3DView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return View::mouseReleaseEvent(event);
    dragging_ = false;
    setCursor(Qt::OpenHandCursor);
    if (!dragMoved_ && (event->modifiers() & Qt::ShiftModifier)) launchAt(event->position());
    event->accept();
}

void Phase3DView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return View::mouseDoubleClickEvent(event);
    resetZoom();
    event->accept();
}

void Phase3DView::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0) return View::wheelEvent(event);
    Camera3D c = camera_;
    c.zoom(std::pow(kZoomPerNotch, notches));
    setCamera(c);
    event->accept();
}

namespace {

// The keys keyPressEvent uses.
bool cameraKey(int key) {
    switch (key) {
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_Plus:
    case Qt::Key_Equal:
    case Qt::Key_Minus:
    case Qt::Key_Home:
    case Qt::Key_P: return true;
    default: return false;
    }
}

}  // namespace

bool Phase3DView::event(QEvent* event) {
    if (event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        const Qt::KeyboardModifiers mods = key->modifiers() & ~Qt::KeypadModifier;
        if ((mods == Qt::NoModifier || mods == Qt::ShiftModifier) && cameraKey(key->key())) {
            event->accept();  // the key press comes to keyPressEvent
            return true;
        }
    }
    return View::event(event);
}

void Phase3DView::keyPressEvent(QKeyEvent* event) {
    Camera3D c = camera_;
    switch (event->key()) {
    case Qt::Key_Left: c.rotate(kKeyStepDeg, 0); break;
    case Qt::Key_Right: c.rotate(-kKeyStepDeg, 0); break;
    case Qt::Key_Up: c.rotate(0, kKeyStepDeg); break;
    case Qt::Key_Down: c.rotate(0, -kKeyStepDeg); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: c.zoom(kZoomPerNotch); break;
    case Qt::Key_Minus: c.zoom(1.0 / kZoomPerNotch); break;
    case Qt::Key_Home: c = Camera3D::defaultView(); break;
    case Qt::Key_P: c.perspective = !c.perspective; break;
    default: return View::keyPressEvent(event);
    }
    setCamera(c);
    event->accept();
}

void Phase3DView::launchAt(const QPointF& devicePos) {
    if (!geometry_) return;
    const double dpi = logicalDpiY() > 0 ? logicalDpiY() : look::referenceDpi;
    const Fonts fonts(dpi);
    const Layout layout = computeLayout(QRectF(rect()), dpi / look::referenceDpi, fonts, geometry_.get(), legendVisible_, this);
    const Projector pr = fittedProjector(camera_, layout.cube);
    Vector3d o, d;
    pr.ray(devicePos, &o, &d);
    const double z = geometry_->planeZ;
    if (std::abs(d[2]) < 1e-9) return;
    const double s = (z - o[2]) / d[2];
    if (s <= 0) return;
    const Vector3d q = o + s * d;
    if (std::abs(q[0]) > 1.0 || std::abs(q[1]) > 1.0) return;  // outside the box
    emit launchRequested(State(geometry_->axis[0].fromUnit(q[0]), geometry_->axis[1].fromUnit(q[1]), 0.0));
}

}  // namespace stickslip::ui

#include "ui/views/plots/sticking_plane_view.h"

#include "ui/style/style.h"


#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {
enum TextBoxId { PdNote = 1 };

QwtPlotMarker* makeLabel(QwtPlot* plot) {
    auto* m = new QwtPlotMarker();
    m->setLineStyle(QwtPlotMarker::NoLine);
    m->setLabelAlignment(Qt::AlignCenter);
    m->setZ(35);
    m->attach(plot);
    return m;
}
}  // namespace

StickingPlaneView::StickingPlaneView(QWidget* parent)
    : PhasePlaneView(Quantity::Y, Quantity::X, parent) {
    band_ = new StickingBandItem();
    band_->setTitle(QwtText(QStringLiteral("sticking band S"), QwtText::PlainText));
    band_->attach(plot());

    QPen eqPen(style::equilibriumSet(), style::plotPenWidth(style::equilibriumPenWidth));
    eqPen.setCapStyle(Qt::FlatCap);
    equilibriumPID_ = addCurve(plot(), QString(), eqPen, 25);
    equilibriumPID_->setTitle(QwtText(QStringLiteral("E<sub>PID</sub> (x = 0)"), QwtText::RichText));
    equilibriumPID_->setItemAttribute(QwtPlotItem::Legend, true);

    labelS1_ = makeLabel(plot());
    labelS2_ = makeLabel(plot());
}

QString StickingPlaneView::plotTitle(const Scene& scene) const {
    const SceneGeometry& g = scene.geometry;
    if (g.stickingBand) return QStringLiteral("Sticking plane (y, x) \u00b7 PID");
    return g.pid ? QStringLiteral("Plane (y, x) \u00b7 PID, K\u1D62 = 0: no sticking band")
                 : QStringLiteral("Plane (y, x) \u00b7 PD: no sticking band");
}

QString StickingPlaneView::plotDetails(const Scene& scene) const {
    return scene.geometry.stickingBand
               ? QStringLiteral("S = {|y + (K<sub>p</sub>/K<sub>i</sub>) x| ≤ F<sub>s</sub>/K<sub>i</sub>}"
                                " (eq. 10): stuck states slide along y until they reach its border; "
                                "E<sub>PID</sub>: x = 0, y<sub>L</sub> ≤ y ≤ y<sub>H</sub>.")
               : QString::fromStdString(scene.geometry.noBandReason).toHtmlEscaped() + QStringLiteral(".");
}

void StickingPlaneView::updateDecorations(const Scene& scene) {
    const SceneGeometry& g = scene.geometry;
    const bool band = g.stickingBand;

    setItemShown(band_, band);
    setItemShown(equilibriumPID_, band);
    labelS1_->setVisible(band);
    labelS2_->setVisible(band);
    if (!band) {
        // The note says why there is no band: PD control, or PID with K_i = 0.
        const QString why = g.pid
            ? QStringLiteral("<b>No sticking band: K<sub>i</sub> = 0.</b><br>"
                             "Without the integral term y = ∫x dt does not act on the motion,<br>"
                             "so there is no band S (eq. 10). The mass sticks for good as soon<br>"
                             "as it stops with |x| ≤ F<sub>s</sub>/K<sub>p</sub> (E<sub>PD</sub>, see the "
                             "(x, v) view).<br>Raise K<sub>i</sub> to see S, S<sub>1</sub>, S<sub>2</sub> "
                             "and E<sub>PID</sub>.")
            : QStringLiteral(
                  "<b>The sticking band S is a PID notion.</b><br>"
                  "Under PD control (no integral term, K<sub>i</sub> = 0) y = ∫x dt is only<br>"
                  "recorded: it does not act on the motion. The mass sticks for good<br>"
                  "as soon as it stops with |x| ≤ F<sub>s</sub>/K<sub>p</sub> (the set E<sub>PD</sub>, "
                  "see the (x, v) view).<br>Switch to PID to see S, S<sub>1</sub>, S<sub>2</sub> "
                  "and E<sub>PID</sub>.");
        const QString shorter = g.pid
            ? QStringLiteral("<b>No sticking band: K<sub>i</sub> = 0</b><br>y does not act on the "
                             "motion. Raise K<sub>i</sub><br>to see S, S<sub>1</sub>, S<sub>2</sub> "
                             "and E<sub>PID</sub>.")
            : QStringLiteral("<b>No sticking band under PD</b> (K<sub>i</sub> = 0):<br>"
                             "y does not act on the motion. Switch to PID<br>"
                             "to see S, S<sub>1</sub>, S<sub>2</sub> and E<sub>PID</sub>.");
        const QString shortest = g.pid ? QStringLiteral("<b>K<sub>i</sub> = 0: no sticking band</b>")
                                       : QStringLiteral("<b>PD: no sticking band</b>");
        setTextBox(PdNote, Qt::AlignTop | Qt::AlignRight, why, {shorter, shortest},
                   [this](const QRectF& box, const QwtScaleMap& x, const QwtScaleMap& y) {
                       return boxAvoidsTrajectories(box, x, y);
                   },
                   {Qt::AlignTop | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignRight,
                    Qt::AlignBottom | Qt::AlignLeft});
        return;
    }
    setTextBox(PdNote, Qt::AlignTop | Qt::AlignRight, QString());

    const double r = g.bandRatio;
    band_->setBand(r, g.ePID.lo, g.ePID.hi);
    setPoints(equilibriumPID_, {QPointF(g.ePID.lo, 0.0), QPointF(g.ePID.hi, 0.0)});

    // The half-band labels sit on the band's centre line beyond the motion's reach (the scene
    // places them), so they do not sit on the orbits.
    const double xl = g.labelX;
    QFont f = font();
    f.setPointSize(style::points(style::axisTitlePointSize));
    f.setBold(true);
    const QColor ink = style::stickingBandInk();
    // Plain text with Unicode subscripts: the labels are drawn at every paint of the canvas.
    QwtText s1(QStringLiteral("S\u2081 (x > 0): stuck, y grows \u2192"), QwtText::PlainText);
    QwtText s2(QStringLiteral("\u2190 S\u2082 (x < 0): stuck, y falls"), QwtText::PlainText);
    for (QwtText* t : {&s1, &s2}) {
        t->setFont(f);
        t->setColor(ink);
        t->setBackgroundBrush(style::panel(225));
    }
    labelS1_->setLabel(s1);
    labelS1_->setValue(-r * xl, xl);
    labelS2_->setLabel(s2);
    labelS2_->setValue(r * xl, -xl);
}

}  // namespace stickslip::ui

#include "ui/views/frame/plot_view.h"

#include "ui/scene/parameter_text.h"
#include "ui/style/style.h"
#include "ui/views/items/plot_items.h"
#include "ui/views/items/trajectory_items.h"

#include "core/parameters.h"

#include <qwt_event_pattern.h>
#include <qwt_legend.h>
#include <qwt_picker_machine.h>
#include <qwt_plot.h>
#include <qwt_painter.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_map.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <qwt_text_label.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QPen>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stickslip::ui {

namespace {

QFont pointFont(const QFont& base, int pointSize, bool bold = false) {
    QFont f = base;
    f.setPointSize(style::points(pointSize));  // the window's presentation mode: larger
    f.setBold(bold);
    return f;
}

// A left click without a drag: Begin/Append/End on release when the pointer stayed within
// PlotView::clickTolerancePx of the press; any larger move cancels it (that drag is the zoomer's).
class ClickMachine : public QwtPickerMachine {
public:
    ClickMachine() : QwtPickerMachine(PointSelection) {}
    QList<Command> transition(const QwtEventPattern& pattern, const QEvent* e) override {
        QList<Command> commands;
        switch (e->type()) {
        case QEvent::MouseButtonPress: {
            const auto* me = static_cast<const QMouseEvent*>(e);
            if (pattern.mouseMatch(QwtEventPattern::MouseSelect1, me)) {
                press_ = me->position().toPoint();
                setState(1);
            } else {
                setState(0);
            }
            break;
        }
        case QEvent::MouseMove: {
            const auto* me = static_cast<const QMouseEvent*>(e);
            if (state() == 1 &&
                (me->position().toPoint() - press_).manhattanLength() > PlotView::clickTolerancePx)
                setState(0);
            break;
        }
        case QEvent::MouseButtonRelease: {
            const auto* me = static_cast<const QMouseEvent*>(e);
            if (state() == 1 && me->button() == Qt::LeftButton &&
                (me->position().toPoint() - press_).manhattanLength() <= PlotView::clickTolerancePx)
                commands << Begin << Append << End;
            setState(0);
            break;
        }
        default: break;
        }
        return commands;
    }

private:
    QPoint press_;
};

// The tracker: plot coordinates next to the cursor, in the view's words and units.
class CoordinateTracker : public QwtPlotPicker {
public:
    CoordinateTracker(QWidget* canvas)
        : QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand,
                        QwtPicker::AlwaysOn, canvas) {
        setStateMachine(new QwtPickerTrackerMachine());
    }
    std::function<QString(QPointF)> format;

protected:
    QwtText trackerTextF(const QPointF& pos) const override {
        QwtText text(format ? format(pos)
                            : QStringLiteral("%1, %2").arg(PlotView::num(pos.x()),
                                                           PlotView::num(pos.y())),
                     QwtText::RichText);
        text.setBackgroundBrush(style::panel(220));
        text.setColor(style::ink());
        return text;
    }
};

// Tick labels as in the rest of the explorer: a true minus sign, no exponent noise.
class NumberScaleDraw : public QwtScaleDraw {
public:
    QwtText label(double value) const override {
        if (qFuzzyCompare(value + 1.0, 1.0)) value = 0.0;
        return QwtText(PlotView::num(value, 6));
    }
};

// The plot of a PlotView, its canvas items in two layers: the picture (everything the scene and
// the scales decide), which the canvas keeps in its backing store and renders again only after a
// replot or a resize, and the playhead layer (the marker on the orbit, the time-series cursor, the
// current stick on the map), drawn over that picture at every paint. A playback tick then costs
// the blit of the picture and the few items of the layer, never a replot. Exports (QwtPlotRenderer
// calls drawItems directly) draw both layers, the playhead's last, as the widget shows them.
class LayeredPlot : public QwtPlot {
public:
    using QwtPlot::QwtPlot;

    void addPlayheadItem(const QwtPlotItem* item) {
        if (!isPlayheadItem(item)) playheadItems_.push_back(item);
    }
    bool isPlayheadItem(const QwtPlotItem* item) const {
        return std::find(playheadItems_.begin(), playheadItems_.end(), item) != playheadItems_.end();
    }
    // While set, drawItems draws the picture only (the canvas's paint of its backing store).
    void setPlayheadApart(bool apart) { playheadApart_ = apart; }
    int canvasRenders() const { return canvasRenders_; }
    double lastPaintMs = 0.0;  // the canvas's last paint event (benchmarks)

    void drawItems(QPainter* painter, const QRectF& canvasRect,
                   const QwtScaleMap maps[QwtAxis::AxisPositions]) const override {
        if (playheadApart_) ++canvasRenders_;
        drawLayer(painter, canvasRect, maps, false);
        if (!playheadApart_) drawLayer(painter, canvasRect, maps, true);
    }
    // The playhead layer over the canvas widget's picture (its contents rectangle).
    void drawPlayhead(QPainter* painter, const QRectF& canvasRect) const {
        QwtScaleMap maps[QwtAxis::AxisPositions];
        for (int axis = 0; axis < QwtAxis::AxisPositions; ++axis) maps[axis] = canvasMap(axis);
        drawLayer(painter, canvasRect, maps, true);
    }

private:
    void drawLayer(QPainter* painter, const QRectF& canvasRect,
                   const QwtScaleMap maps[QwtAxis::AxisPositions], bool playhead) const {
        for (QwtPlotItem* item : itemList()) {  // in z order
            if (!item || !item->isVisible() || isPlayheadItem(item) != playhead) continue;
            painter->save();
            painter->setRenderHint(QPainter::Antialiasing,
                                   item->testRenderHint(QwtPlotItem::RenderAntialiased));
            item->draw(painter, maps[item->xAxis()], maps[item->yAxis()], canvasRect);
            painter->restore();
        }
    }

    std::vector<const QwtPlotItem*> playheadItems_;
    bool playheadApart_ = false;
    mutable int canvasRenders_ = 0;
};

// The canvas of a LayeredPlot: its backing store holds the picture, the playhead layer is painted
// over it.
class LayeredCanvas : public QwtPlotCanvas {
public:
    using QwtPlotCanvas::QwtPlotCanvas;

    // Renders the picture into the backing store now, as paintEvent does after a replot (Qwt's
    // QwtPlotCanvas::paintEvent re-renders a backing store whose size is not the canvas's and
    // blits one that is), so that the coming paint event only blits it. Only for the plain canvas
    // the views use (no style sheet, square corners); false when nothing was rendered.
    bool prerender() {
        const QPixmap* store = backingStore();
        if (!testPaintAttribute(BackingStore) || !store || testAttribute(Qt::WA_StyledBackground) ||
            borderRadius() > 0.0)
            return false;
        auto& picture = const_cast<QPixmap&>(*store);  // the canvas's own, not const
        if (!picture.isNull() && picture.size() == size() * QwtPainter::devicePixelRatio(&picture))
            return false;  // valid: nothing changed since the last paint
        picture = QwtPainter::backingStore(this, size());
        auto* layered = static_cast<LayeredPlot*>(plot());
        layered->setPlayheadApart(true);
        QwtPainter::fillPixmap(this, picture);
        QPainter painter(&picture);
        drawCanvas(&painter);
        if (frameWidth() > 0) drawBorder(&painter);
        layered->setPlayheadApart(false);
        return true;
    }

protected:
    void paintEvent(QPaintEvent* event) override {
        QElapsedTimer clock;
        clock.start();
        auto* layered = static_cast<LayeredPlot*>(plot());
        layered->setPlayheadApart(true);
        QwtPlotCanvas::paintEvent(event);  // the picture: blitted, or rendered after a replot
        layered->setPlayheadApart(false);
        QPainter painter(this);
        painter.setClipRegion(event->region() & contentsRect());
        layered->drawPlayhead(&painter, QRectF(contentsRect()));
        layered->lastPaintMs = double(clock.nsecsElapsed()) / 1e6;
    }
};

QRectF withMargin(QRectF r, double margin) {
    // Degenerate extents get a small window of their own.
    auto widen = [](double& lo, double& hi) {
        if (!(hi > lo)) {
            const double c = 0.5 * (lo + hi);
            const double half = std::max(std::abs(c) * 0.1, 1e-3);
            lo = c - half;
            hi = c + half;
        }
    };
    double x0 = r.left(), x1 = r.right(), y0 = r.top(), y1 = r.bottom();
    widen(x0, x1);
    widen(y0, y1);
    const double mx = (x1 - x0) * margin, my = (y1 - y0) * margin;
    return QRectF(QPointF(x0 - mx, y0 - my), QPointF(x1 + mx, y1 + my));
}

bool finiteRect(const QRectF& r) {
    return std::isfinite(r.left()) && std::isfinite(r.right()) && std::isfinite(r.top()) &&
           std::isfinite(r.bottom()) && r.width() >= 0 && r.height() >= 0;
}

}  // namespace

PlotView::PlotView(QWidget* parent) : View(parent) {
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(0, 0, 0, 0);
    layout_->setSpacing(2);

    plot_ = new LayeredPlot(this);
    plot_->setAutoReplot(false);
    // The plot is a figure in the explorer's theme (ui/style/theme.h) whatever the desktop's: a desktop
    // theme's light text would vanish on a white figure (legend labels, tick labels, titles).
    QPalette pal = plot_->palette();
    pal.setColor(QPalette::Window, style::background());
    pal.setColor(QPalette::Base, style::background());
    for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        pal.setColor(role, style::ink());
    plot_->setPalette(pal);
    plot_->setAutoFillBackground(true);
    plot_->setContentsMargins(contentsMargins);
    layout_->addWidget(plot_, 1);

    auto* canvas = new LayeredCanvas();
    canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
    canvas->setLineWidth(1);
    canvas->setPalette(style::background());
    canvas->setFocusPolicy(Qt::StrongFocus);
    plot_->setCanvas(canvas);
    plot_->setCanvasBackground(style::background());

    const QFont base = font();
    for (QwtAxisId axis : {QwtAxis::XBottom, QwtAxis::YLeft, QwtAxis::YRight}) {
        plot_->setAxisFont(axis, pointFont(base, style::axisLabelPointSize));
        plot_->axisWidget(axis)->setMargin(2);
        plot_->setAxisScaleDraw(axis, new NumberScaleDraw());
    }
    plot_->setAxisVisible(QwtAxis::YRight, false);

    grid_ = new QwtPlotGrid();
    grid_->setMajorPen(QPen(style::grid(), 1.0, Qt::SolidLine));
    grid_->enableXMin(false);
    grid_->enableYMin(false);
    grid_->setZ(0);
    grid_->attach(plot_);

    legend_ = new CompactLegend();
    legend_->setFont(pointFont(base, style::legendPointSize));
    plot_->insertLegend(legend_, QwtPlot::BottomLegend);
    plot_->installEventFilter(this);  // resizes: footer shown or not

    // Navigation. The zoomer takes left drags; right and middle releases must not zoom out
    // (those buttons pan), so its other mouse patterns are switched off.
    zoomer_ = new QwtPlotZoomer(QwtAxis::XBottom, QwtAxis::YLeft, canvas, false);
    zoomer_->setTrackerMode(QwtPicker::AlwaysOff);
    zoomer_->setRubberBandPen(QPen(style::ink(), 1.0, Qt::DashLine));
    for (auto code : {QwtEventPattern::MouseSelect2, QwtEventPattern::MouseSelect3,
                      QwtEventPattern::MouseSelect6})
        zoomer_->setMousePattern(code, Qt::NoButton);
    zoomer_->setKeyPattern(QwtEventPattern::KeyHome, Qt::Key_Escape);
    connect(zoomer_, &QwtPlotZoomer::zoomed, this, [this](const QRectF&) {
        if (!autoscaling_) userNavigated_ = zoomer_->zoomRectIndex() > 0;
    });

    panner_ = new QwtPlotPanner(canvas);
    panner_->setMouseButton(Qt::RightButton);
    pannerMiddle_ = new QwtPlotPanner(canvas);
    pannerMiddle_->setMouseButton(Qt::MiddleButton);
    for (auto* p : {panner_, pannerMiddle_})
        connect(p, &QwtPanner::panned, this, [this](int, int) { userNavigated_ = true; });

    magnifier_ = new QwtPlotMagnifier(canvas);
    magnifier_->setMouseButton(Qt::NoButton);  // wheel only; right drags pan
    magnifier_->setWheelFactor(0.87);
    canvas->installEventFilter(this);

    tracker_ = new CoordinateTracker(canvas);
    tracker_->setTrackerFont(pointFont(base, style::axisLabelPointSize));

    message_ = new QwtPlotTextLabel();
    message_->setZ(100);
    message_->attach(plot_);
    message_->hide();

    updateToolTip();
}

PlotView::~PlotView() = default;

void PlotView::setScene(const ScenePtr& scene) {
    scene_ = scene;
    if (!scene_) {
        setMessage(QStringLiteral("no data"));
        plot_->replot();
        return;
    }
    // Texts are set only when they change: each new rich text costs a layout or two.
    const QString title = plotTitle(*scene_);
    if (title != titleText_) {
        titleText_ = title;
        fit_ = {};  // the title to fit again
        fitTo(QSizeF(plot_->size()));
    }
    const QString details = plotDetails(*scene_), parameters = parameterSummary(*scene_);
    if (details != detailsText_ || parameters != parametersText_) {
        detailsText_ = details;
        parametersText_ = parameters;
        setFooter(footer_);
        plot_->titleLabel()->setToolTip(footerText());
    }

    updateItems(*scene_);
    updatePlayhead(*scene_);
    if (!userNavigated_) autoscale(isVisible());
    plot_->replot();
    paintLayersAhead();
}

void PlotView::paintLayersAhead() {
    aheadSamples_ = 0;
    if (!isVisible() || !LayerAhead::enabled()) return;  // a hidden view paints when shown
    // The canvas and the scales of the coming paint: a layout still pending (new tick labels that
    // resize an axis) is done now, as the paint would do it first. replot() has just done the one
    // setScene caused, so this is usually nothing (a layout lays out the title, the footer and
    // every axis again).
    QCoreApplication::sendPostedEvents(plot_, QEvent::LayoutRequest);
    const QRectF canvasRect = plot_->canvas()->contentsRect();  // as QwtPlot::drawCanvas
    for (QwtPlotItem* item : plot_->itemList())
        if (auto* ahead = dynamic_cast<PaintsAhead*>(item))
            aheadSamples_ += ahead->paintAhead(plot_->canvasMap(item->xAxis()),
                                               plot_->canvasMap(item->yAxis()), canvasRect);
}

void PlotView::prepaint() {
    if (!isVisible()) return;
    QCoreApplication::sendPostedEvents(plot_, QEvent::LayoutRequest);  // the paint's layout
    static_cast<LayeredCanvas*>(plot_->canvas())->prerender();
}

void PlotView::playheadChanged() {
    if (!scene_) return;
    updatePlayhead(*scene_);
    // The picture stays: the canvas blits it and draws the playhead layer over it.
    plot_->canvas()->update(plot_->canvas()->contentsRect());
}

void PlotView::addToPlayheadLayer(QwtPlotItem* item) {
    static_cast<LayeredPlot*>(plot_)->addPlayheadItem(item);
}

int PlotView::canvasRenders() const { return static_cast<const LayeredPlot*>(plot_)->canvasRenders(); }

double PlotView::lastCanvasPaintMilliseconds() const {
    return static_cast<const LayeredPlot*>(plot_)->lastPaintMs;
}

QString PlotView::footerText() const {
    if (detailsText_.isEmpty()) return parametersText_;
    return detailsText_ + QStringLiteral("<br>") + parametersText_;
}

PlotView::Footer PlotView::footerFor(QSizeF plotSize) {
    if (plotSize.height() < footerMinHeight) return Footer::None;
    return plotSize.width() >= footerDetailsMinWidth ? Footer::Full : Footer::Parameters;
}

void PlotView::setFooter(Footer which) const {
    footer_ = which;
    const QString text = which == Footer::Full ? footerText()
                         : which == Footer::Parameters ? parametersText_
                                                       : QString();
    if (text.isEmpty()) {
        if (!plot_->footer().isEmpty()) plot_->setFooter(QwtText());
        return;
    }
    QwtText footer(text, QwtText::RichText);
    footer.setFont(pointFont(font(), style::axisLabelPointSize - 1));
    footer.setColor(style::subtleInk());
    footer.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
    if (plot_->footer() != footer) plot_->setFooter(footer);
}

void PlotView::updateFooterForSize() const {
    const Footer which = footerFor(QSizeF(plot_->size()));
    if (which != footer_) setFooter(which);
}

void PlotView::renderPlot(QPainter* painter, const QRectF& target) const {
    // QwtPlotRenderer lays the plot out in the target's size scaled to the plot's resolution.
    const double scale = painter->device() && plot_->logicalDpiY() > 0
                             ? double(painter->device()->logicalDpiY()) / plot_->logicalDpiY()
                             : 1.0;
    // The renderer's layout takes the axes' border distances from the plot's own scale widgets,
    // laid out for the widget's size. A view never shown was never laid out (its plot sits at a
    // default 200 x 200 with a footer taller than that: negative scale lengths), and every footer
    // or title switch of a render laid it out anew in that state, so that each render started from
    // the last one's leftovers (axes drifting from frame to frame). A hidden view is laid out
    // once, as if it had the target's size; a shown one keeps the layout of its size.
    if (!isVisible()) layOutHiddenFor(target.size() / scale);
    const Footer footer = footerFor(target.size() / scale);
    const Footer widgetFooter = footer_;
    if (footer != widgetFooter) setFooter(footer);
    // Title, legend, ticks and axis titles as the widget would have them at the target's size.
    const Fit widgetFit = fit_;
    Fit targetFit = fitFor(target.size() / scale);
    applyFit(targetFit);
    QwtPlotRenderer renderer;
    // The plot's own (white) background is kept: with it the renderer also keeps the plot's
    // contents margins.
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    renderer.setLayoutFlag(QwtPlotRenderer::FrameWithScales, true);
    renderer.render(plot_, painter, target);
    if (footer != widgetFooter) setFooter(widgetFooter);
    if (widgetFit.valid) applyFit(widgetFit);
}

void PlotView::layOutHiddenFor(QSizeF size) const {
    const QSize px = size.toSize();
    if (px.isEmpty() || (plot_->size() == px && fit_.valid)) return;
    plot_->resize(px);  // hidden: no resize event until shown, so what one would do, done here
    updateFooterForSize();
    fitTo(QSizeF(px));
    plot_->updateLayout();
}

void PlotView::resetZoom() {
    userNavigated_ = false;
    autoscale();
    plot_->replot();
}

void PlotView::autoscale(bool keep) {
    autoscaling_ = true;
    // Sets axis `slot` to [lo, hi], or keeps what the last autoscale set when that holds [lo, hi]
    // and [lo, hi] spans at least autoscaleKeepShare of it.
    auto setAxis = [&](QwtAxisId axis, int slot, double lo, double hi) {
        std::pair<double, double>& last = autoIntervals_[std::size_t(slot)];
        const bool held = keep && last.first < last.second && lo >= last.first && hi <= last.second &&
                          hi - lo >= autoscaleKeepShare * (last.second - last.first);
        if (!held) last = {lo, hi};
        plot_->setAxisScale(axis, last.first, last.second);
    };
    QRectF r = scene_ ? dataBounds() : QRectF();
    if (finiteRect(r) && !r.isNull()) {
        if (!boundsIncludeMargin()) r = withMargin(r, autoscaleMargin);
        else r = withMargin(r, 0.0);
        setAxis(QwtAxis::XBottom, 0, r.left(), r.right());
        setAxis(QwtAxis::YLeft, 1, r.top(), r.bottom());
    }
    if (plot_->isAxisVisible(QwtAxis::YRight)) {
        if (auto right = rightAxisBounds()) {
            QRectF rr(QPointF(0, right->first), QPointF(1, right->second));
            rr = withMargin(rr, boundsIncludeMargin() ? 0.0 : autoscaleMargin);
            setAxis(QwtAxis::YRight, 2, rr.top(), rr.bottom());
        }
    }
    plot_->updateAxes();
    zoomer_->setZoomBase(false);
    if (zoomerRight_) zoomerRight_->setZoomBase(false);
    autoscaling_ = false;
}

void PlotView::paint(QPainter* painter, const QRectF& target, double) const {
    renderPlot(painter, target);
}

void PlotView::setCanvasLegend(Qt::Alignment alignment) {
    if (canvasLegend_) return;
    plot_->insertLegend(nullptr);  // deletes the legend below the canvas
    legend_ = nullptr;
    auto* item = new CanvasLegendItem(pointFont(font(), style::legendPointSize), alignment);
    item->attach(plot_);
    canvasLegend_ = item;
    // Items attached before the legend item announce themselves again.
    plot_->updateLegend();
}

void PlotView::setAxisTitles(const QString& bottom, const QString& left, const QString& shortBottom,
                             const QString& shortLeft) {
    axisTitles_ = {bottom, left, shortBottom.isEmpty() ? bottom : shortBottom,
                   shortLeft.isEmpty() ? left : shortLeft};
    fit_ = {};
    fitTo(QSizeF(plot_->size()));
}

PlotView::Fit PlotView::fitFor(QSizeF size) const {
    Fit f;
    f.valid = true;
    // The title: in full when it fits the width, else the view's own title, else smaller type.
    const double room = size.width() - 40.0;
    const QFont titleFont = pointFont(font(), style::titlePointSize, true);
    auto width = [](const QString& text, const QFont& font) {
        return QwtText(text, QwtText::AutoText).textSize(font).width();
    };
    f.title = titleText_;
    f.titlePointSize = style::titlePointSize;
    if (!f.title.isEmpty() && width(f.title, titleFont) > room) {
        f.title = viewTitle();
        for (int pt = style::titlePointSize; pt >= 9; --pt) {
            f.titlePointSize = pt;
            if (width(f.title, pointFont(font(), pt, true)) <= room) break;
        }
    }
    // The legend below the canvas folds away before it would take more than a tenth of the
    // height (the toolbar's colour key and the title's tooltip still say what the colours mean).
    f.legend = true;
    if (size.width() < 100.0 || size.height() < 100.0) {
        // Not laid out yet: nothing to fold.
    } else if (legend_) {
        const int w = std::max(1, int(size.width()) - 20);
        f.legend = legend_->heightForWidth(w) <= legendMaxShare * size.height();
    } else if (legendFolded_ && legendHeightFor_) {
        f.legend = legendHeightFor_(int(size.width()) - 20) <= legendMaxShare * size.height();
    }
    // Tick labels about 90 px (horizontal) and 45 px (vertical) apart at least, so they never meet.
    f.xTicks = std::clamp(int(size.width() / 95.0), 3, 10);
    f.yTicks = std::clamp(int(size.height() / 48.0), 3, 10);
    f.shortAxisTitles = size.width() < 560.0 || size.height() < 420.0;
    return f;
}

void PlotView::applyFit(const Fit& f) const {
    if (!f.valid) return;
    if (f.title != fit_.title || f.titlePointSize != fit_.titlePointSize || !fit_.valid) {
        QwtText t(f.title, QwtText::AutoText);
        t.setFont(pointFont(font(), f.titlePointSize, true));
        plot_->setTitle(t);
    }
    if (f.xTicks != fit_.xTicks || f.yTicks != fit_.yTicks) {
        plot_->setAxisMaxMajor(QwtAxis::XBottom, f.xTicks);
        plot_->setAxisMaxMajor(QwtAxis::YLeft, f.yTicks);
        plot_->setAxisMaxMajor(QwtAxis::YRight, f.yTicks);
        plot_->updateAxes();  // the scale divisions with the new tick counts
    }
    if (!axisTitles_.isEmpty() && (f.shortAxisTitles != fit_.shortAxisTitles || !fit_.valid)) {
        const QFont font = pointFont(this->font(), style::axisTitlePointSize);
        // Plain text where there is no markup: the plain-text engine is much cheaper than rich text.
        QwtText b(axisTitles_[f.shortAxisTitles ? 2 : 0], QwtText::AutoText);
        QwtText l(axisTitles_[f.shortAxisTitles ? 3 : 1], QwtText::AutoText);
        b.setFont(font);
        l.setFont(font);
        plot_->setAxisTitle(QwtAxis::XBottom, b);
        plot_->setAxisTitle(QwtAxis::YLeft, l);
    }
    if (!canvasLegend_ && f.legend != !legendFolded_) {
        if (f.legend) {
            auto* legend = new CompactLegend();
            legend->setFont(pointFont(font(), style::legendPointSize));
            plot_->insertLegend(legend, QwtPlot::BottomLegend);
            legend_ = legend;
            plot_->updateLegend();
            legendFolded_ = false;
        } else {
            // Keep a measure of its height to know when it fits again.
            QwtLegend* old = legend_;
            const int rows = old ? old->heightForWidth(std::max(1, plot_->width() - 20)) : 0;
            const int width = std::max(1, plot_->width() - 20);
            legendHeightFor_ = [rows, width](int w) { return w >= width ? rows : rows * width / std::max(1, w); };
            plot_->insertLegend(nullptr);
            legend_ = nullptr;
            legendFolded_ = true;
        }
    }
    fit_ = f;
}

void PlotView::fitTo(QSizeF size) const {
    const Fit f = fitFor(size);
    if (fit_.valid && f.title == fit_.title && f.titlePointSize == fit_.titlePointSize &&
        f.legend == fit_.legend && f.xTicks == fit_.xTicks && f.yTicks == fit_.yTicks &&
        f.shortAxisTitles == fit_.shortAxisTitles)
        return;
    applyFit(f);
}

void PlotView::enableRightAxis(const QString& title) {
    plot_->setAxisVisible(QwtAxis::YRight, true);
    QwtText t(title, QwtText::AutoText);
    t.setFont(pointFont(font(), style::axisTitlePointSize));
    plot_->setAxisTitle(QwtAxis::YRight, t);
    if (!zoomerRight_) {
        // A second zoomer for the right axis: it sees the same mouse and key events as the
        // first one, so both axes zoom to the same rectangle.
        zoomerRight_ = new QwtPlotZoomer(QwtAxis::XBottom, QwtAxis::YRight, plot_->canvas(), false);
        zoomerRight_->setRubberBand(QwtPicker::NoRubberBand);
        zoomerRight_->setTrackerMode(QwtPicker::AlwaysOff);
        for (auto code : {QwtEventPattern::MouseSelect2, QwtEventPattern::MouseSelect3,
                          QwtEventPattern::MouseSelect6})
            zoomerRight_->setMousePattern(code, Qt::NoButton);
        zoomerRight_->setKeyPattern(QwtEventPattern::KeyHome, Qt::Key_Escape);
    }
}

QString PlotView::messageText() const { return message_->isVisible() ? messageText_ : QString(); }

void PlotView::setMessage(const QString& text) {
    messageText_ = text;
    if (text.isEmpty()) {
        message_->hide();
        return;
    }
    QwtText t(QStringLiteral("<table cellpadding=\"8\" cellspacing=\"0\"><tr><td align=\"center\">") +
                  text + QStringLiteral("</td></tr></table>"),
              QwtText::RichText);
    t.setFont(pointFont(font(), style::titlePointSize + 3));
    t.setColor(style::ink());
    t.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
    t.setBackgroundBrush(style::panel(235));
    t.setBorderPen(QPen(style::frame(), 1.0));
    t.setBorderRadius(6);
    message_->setText(t);
    message_->show();
}

void PlotView::setTextBox(int id, Qt::Alignment alignment, const QString& richText,
                          const QStringList& shorter,
                          std::function<bool(const QRectF&, const QwtScaleMap&, const QwtScaleMap&)> test,
                          const QList<Qt::Alignment>& otherCorners) {
    AdaptiveTextBox* box = nullptr;
    for (auto& [key, existing] : textBoxes_)
        if (key == id) box = existing;
    if (!box) {
        box = new AdaptiveTextBox();
        box->setZ(90);
        box->setMargin(10);
        box->attach(plot_);
        textBoxes_.emplace_back(id, box);
    }
    if (richText.isEmpty()) {
        box->hide();
        return;
    }
    // The box is placed by `alignment`; its text is always left-aligned. The box draws the
    // frame and the padding itself: a wrapping table for the padding made every layout of the
    // text (measured and drawn at each new scene) a table layout.
    QList<QwtText> variants;
    for (const QString& text : QStringList{richText} + shorter) {
        QwtText t(text, QwtText::RichText);
        t.setFont(pointFont(font(), style::axisLabelPointSize));
        t.setColor(style::ink());
        t.setRenderFlags(Qt::AlignLeft | Qt::AlignTop);
        variants << t;
    }
    box->setFrame(style::panel(225), QPen(style::frame(), 1.0), 4.0, 4.0);
    box->setVariants(variants, alignment);
    box->setTest(std::move(test));
    box->setAlternativeAlignments(otherCorners);
    box->show();
}

void PlotView::setTrackerFormat(std::function<QString(QPointF)> format) {
    static_cast<CoordinateTracker*>(tracker_)->format = std::move(format);
}

void PlotView::enableClickLaunch(std::function<State(QPointF)> toState) {
    clickToState_ = std::move(toState);
    if (!clickPicker_) {
        clickPicker_ = new QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand,
                                         QwtPicker::AlwaysOff, plot_->canvas());
        clickPicker_->setStateMachine(new ClickMachine());
        connect(clickPicker_, qOverload<const QPointF&>(&QwtPlotPicker::selected), this,
                [this](const QPointF& p) {
                    if (clickToState_) emit launchRequested(clickToState_(p));
                });
    }
    updateToolTip();
}

QHBoxLayout* PlotView::controlRow() {
    if (!controlRow_) {
        controlRow_ = new QHBoxLayout();
        controlRow_->setContentsMargins(6, 2, 6, 0);
        layout_->insertLayout(0, controlRow_);
    }
    return controlRow_;
}

bool PlotView::eventFilter(QObject* watched, QEvent* event) {
    if (watched == plot_->canvas() && event->type() == QEvent::Wheel) userNavigated_ = true;
    if (watched == plot_ && event->type() == QEvent::Resize) {
        updateFooterForSize();
        fitTo(QSizeF(plot_->size()));
    }
    return View::eventFilter(watched, event);
}

void PlotView::updateToolTip() {
    QString tip;
    if (clickToState_)
        tip += QStringLiteral("<b>Click</b>: launch a trajectory from this point "
                              "(the coordinate not shown is taken from the initial state)<br>");
    tip += QStringLiteral("<b>Drag</b>: zoom to a rectangle &nbsp; <b>Wheel</b>: zoom<br>"
                          "<b>Right or middle drag</b>: pan &nbsp; <b>Esc</b>: whole picture, "
                          "<b>&minus;</b>/<b>+</b>: zoom history");
    plot_->canvas()->setToolTip(tip);
}

QString PlotView::num(double value, int digits) {
    if (std::isnan(value)) return QStringLiteral("–");
    if (std::isinf(value)) return value > 0 ? QStringLiteral("∞") : QStringLiteral("\u2212∞");
    if (value == 0.0) return QStringLiteral("0");
    QString s = QString::number(value, 'g', digits);
    // 1e-05 -> 1×10⁻⁵ reads better on a projector than C's exponent notation.
    const int e = s.indexOf(QLatin1Char('e'));
    if (e >= 0) {
        const QString mantissa = s.left(e);
        int exponent = s.mid(e + 1).toInt();
        static const QString superscripts = QStringLiteral("⁰¹²³⁴⁵⁶⁷⁸⁹");
        QString sup;
        for (QChar c : QString::number(std::abs(exponent))) sup += superscripts[c.digitValue()];
        if (exponent < 0) sup.prepend(QChar(0x207B));
        s = (mantissa == QLatin1String("1") ? QString() : mantissa + QChar(0x00D7)) +
            QStringLiteral("10") + sup;
    }
    s.replace(QLatin1Char('-'), QChar(0x2212));
    return s;
}

QString PlotView::parameterSummary(const Scene& scene) {
    QString s = parameterSummaryHtml(scene.parameters, [](double v) { return num(v); });
    const Trajectory& t = *scene.main;
    // A run that did not finish as the physics would, or carries a numerical caution, says so
    // under every plot (the stop line carries the warnings).
    if (isFailure(t.stopReason) || t.stopReason == StopReason::Cancelled || !t.warnings.empty())
        s += QStringLiteral("<br><span style=\"color:%1\">%2</span>")
                 .arg(style::warning().name(), QString::fromStdString(describeStop(t)).toHtmlEscaped());
    return s;
}

}  // namespace stickslip::ui

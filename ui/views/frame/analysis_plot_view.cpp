#include "ui/views/frame/analysis_plot_view.h"

#include "ui/style/style.h"

#include "core/parameter_table.h"
#include "core/sweep.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_item.h>
#include <qwt_scale_div.h>
#include <qwt_scale_engine.h>

#include <QPainter>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stickslip::ui {

namespace {
QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

class VeilItem : public QwtPlotItem {
public:
    VeilItem() {
        setZ(95);  // above the data, below the message
        setItemAttribute(QwtPlotItem::AutoScale, false);
        setItemAttribute(QwtPlotItem::Legend, false);
    }
    void draw(QPainter* painter, const QwtScaleMap&, const QwtScaleMap&, const QRectF& canvasRect) const override {
        QColor c = style::background();  // the canvas's colour, translucent
        c.setAlpha(170);
        painter->fillRect(canvasRect, c);
    }
};
}  // namespace

// Major ticks at 1, 2, 3, 5 (or 1, 2, 5; 1, 3; 1) times the powers of ten within the range, as many as
// the axis allows; minor ticks at the integers between.
class ReadableLogScaleEngine : public QwtLogScaleEngine {
public:
    QwtScaleDiv divideScale(double x1, double x2, int maxMajorSteps, int maxMinorSteps,
                            double stepSize) const override {
        const double lo = std::min(x1, x2), hi = std::max(x1, x2);
        if (!(lo > 0) || !(hi / lo < 1e4))
            return QwtLogScaleEngine::divideScale(x1, x2, maxMajorSteps, maxMinorSteps, stepSize);
        const int e0 = int(std::floor(std::log10(lo))) - 1, e1 = int(std::ceil(std::log10(hi))) + 1;
        auto within = [&](std::initializer_list<double> mantissas) {
            QList<double> ticks;
            for (int e = e0; e <= e1; ++e)
                for (double m : mantissas) {
                    const double v = m * std::pow(10.0, e);
                    if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks << v;
                }
            return ticks;
        };
        QList<double> major;
        for (const auto& set : {std::initializer_list<double>{1, 2, 3, 5}, {1, 2, 5}, {1, 3}, {1}}) {
            major = within(set);
            if (major.size() <= std::max(3, maxMajorSteps + 1)) break;
        }
        if (major.size() < 2) return QwtLogScaleEngine::divideScale(x1, x2, maxMajorSteps, maxMinorSteps, stepSize);
        QList<double> minor = within({1, 2, 3, 4, 5, 6, 7, 8, 9});
        minor.erase(std::remove_if(minor.begin(), minor.end(), [&](double v) { return major.contains(v); }), minor.end());
        QList<double> ticks[QwtScaleDiv::NTickTypes];
        ticks[QwtScaleDiv::MajorTick] = major;
        ticks[QwtScaleDiv::MinorTick] = minor;
        QwtScaleDiv div(x1, x2, ticks);
        return div;
    }
};

QwtScaleEngine* AnalysisPlotView::readableLogScale() { return new ReadableLogScaleEngine(); }

void AnalysisPlotView::refresh() {
    if (scene()) setScene(scene());  // texts, items, autoscale and one replot
    else plot()->replot();
}

QwtPlotItem* AnalysisPlotView::addVeil() {
    auto* veil = new VeilItem();
    veil->attach(plot());
    veil->hide();
    return veil;
}

AnalysisPlotView::AnalysisPlotView(QWidget* parent) : PlotView(parent) {
    // The settings' rows on the left, Run / auto over the progress bar on the right, the status
    // line under both: narrow enough for a dock of 440 px.
    controls_ = new QWidget(this);
    auto* outer = new QVBoxLayout(controls_);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(2);
    auto* top = new QHBoxLayout();
    top->setContentsMargins(0, 0, 0, 0);
    top->setSpacing(6);
    controlRows_ = new QVBoxLayout();
    controlRows_->setContentsMargins(0, 0, 0, 0);
    controlRows_->setSpacing(2);
    top->addLayout(controlRows_, 1);
    runColumn_ = new QVBoxLayout();
    runColumn_->setContentsMargins(0, 0, 0, 0);
    runColumn_->setSpacing(2);
    top->addLayout(runColumn_, 0);
    outer->addLayout(top);
    controlRow()->addWidget(controls_, 1);

    status_ = new QLabel(controls_);
    status_->setObjectName(QStringLiteral("analysisStatus"));
    status_->setWordWrap(true);
    status_->setTextFormat(Qt::RichText);
    status_->hide();
    outer->addWidget(status_);

    // After PlotView's zoomer and pickers: this filter sees the canvas's events first.
    plot()->canvas()->installEventFilter(this);
}

AnalysisPlotView::~AnalysisPlotView() = default;

QHBoxLayout* AnalysisPlotView::addControlRow() {
    auto* row = new QHBoxLayout();
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(4);
    controlRows_->addLayout(row);
    return row;
}

void AnalysisPlotView::addRunControls() {
    auto* row = new QHBoxLayout();
    row->setSpacing(4);
    runColumn_->addLayout(row);
    runButton_ = new QPushButton(tr("Run"), controls_);
    runButton_->setObjectName(QStringLiteral("runButton"));
    runButton_->setToolTip(tr("Compute with these settings, or cancel the computation in flight "
                              "(what it has computed stays, marked as cancelled)"));
    row->addWidget(runButton_);
    progress_ = new QProgressBar(controls_);
    progress_->setObjectName(QStringLiteral("progress"));
    progress_->setRange(0, 100);
    progress_->setValue(0);
    progress_->setTextVisible(true);
    progress_->setFixedHeight(progress_->fontMetrics().height() + 4);
    runColumn_->addWidget(progress_);
    auto_ = new QCheckBox(tr("auto"), controls_);
    auto_->setObjectName(QStringLiteral("autoRun"));
    auto_->setChecked(true);
    auto_->setToolTip(tr("Re-run by itself when the model's parameters change (while this view is "
                         "shown); otherwise only on Run"));
    row->addWidget(auto_);

    connect(runButton_, &QPushButton::clicked, this, [this] {
        if (jobRunning_) emit cancelRequested();
        else emit runRequested();
    });
    connect(auto_, &QCheckBox::toggled, this, &AnalysisPlotView::autoRunToggled);
    updateRunButton();
}

void AnalysisPlotView::setAutoRunDelay(int milliseconds) {
    if (!auto_) return;
    auto_->setToolTip(tr("Re-run by itself when the model's parameters change (%1 ms after the last "
                         "change, while this view is shown); otherwise only on Run")
                          .arg(milliseconds));
}

void AnalysisPlotView::updateRunButton() {
    if (!runButton_) return;
    runButton_->setText(jobRunning_ ? tr("Cancel") : tr("Run"));
}

void AnalysisPlotView::setJobRunning(bool running) {
    jobRunning_ = running;
    if (running && progress_) progress_->setValue(0);
    updateRunButton();
    if (running) redrawNow();
}

void AnalysisPlotView::showProgress(int done, int total) {
    if (progress_) progress_->setValue(total > 0 ? int(std::lround(100.0 * done / total)) : 0);
}

void AnalysisPlotView::redrawNow() {
    redraw();
    plot()->replot();
}

void AnalysisPlotView::setAutoRun(bool on) {
    if (auto_) auto_->setChecked(on);
}

bool AnalysisPlotView::autoRun() const { return auto_ && auto_->isChecked(); }

QLineEdit* AnalysisPlotView::addNumberField(QHBoxLayout* row, const QString& objectName,
                                            const QString& tooltip, int widthChars) {
    auto* field = new QLineEdit(controls_);
    field->setObjectName(objectName);
    field->setToolTip(tooltip);
    field->setAlignment(Qt::AlignRight);
    field->setFixedWidth(field->fontMetrics().horizontalAdvance(QLatin1Char('0')) * widthChars + 12);
    row->addWidget(field);
    connect(field, &QLineEdit::editingFinished, this, [this, field] {
        if (field->isModified()) {
            field->setModified(false);
            settingEdited(field);
        }
    });
    return field;
}

QComboBox* AnalysisPlotView::addParameterChooser(QHBoxLayout* row, const QString& objectName,
                                                 const QString& tooltip) {
    auto* combo = new QComboBox(controls_);
    combo->setObjectName(objectName);
    combo->setToolTip(tooltip);
    for (const ParameterRow& r : parameterRows()) {
        if (!findSweepRow(r.key)) continue;
        combo->addItem(qs(r.symbol), qs(r.key));
        combo->setItemData(combo->count() - 1, qs(r.description), Qt::ToolTipRole);
    }
    row->addWidget(combo);
    connect(combo, qOverload<int>(&QComboBox::activated), this, [this, combo](int) { settingEdited(combo); });
    return combo;
}

QCheckBox* AnalysisPlotView::addCheck(QHBoxLayout* row, const QString& objectName, const QString& text,
                                      const QString& tooltip) {
    auto* check = new QCheckBox(text, controls_);
    check->setObjectName(objectName);
    check->setToolTip(tooltip);
    row->addWidget(check);
    connect(check, &QCheckBox::clicked, this, [this, check](bool) { settingEdited(check); });
    return check;
}

QLabel* AnalysisPlotView::addLabel(QHBoxLayout* row, const QString& text) {
    auto* label = new QLabel(text, controls_);
    row->addWidget(label);
    return label;
}

const ParameterRow* AnalysisPlotView::chosenRow(const QComboBox* chooser) {
    return findSweepRow(chooser->currentData().toString().toStdString());
}

void AnalysisPlotView::chooseRow(QComboBox* chooser, const ParameterRow* row) {
    if (!row) return;
    const int i = chooser->findData(qs(row->key));
    if (i >= 0) chooser->setCurrentIndex(i);
}

double AnalysisPlotView::fieldValue(const QLineEdit* field) {
    bool ok = false;
    const double v = QLocale::c().toDouble(field->text().trimmed(), &ok);
    return ok && std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
}

void AnalysisPlotView::setFieldValue(QLineEdit* field, double value) {
    field->setText(QLocale::c().toString(value, 'g', 6));
    field->setModified(false);
}

void AnalysisPlotView::setStatus(const QString& text, bool error) {
    statusPlain_ = text;
    statusError_ = error && !text.isEmpty();
    status_->setText(QStringLiteral("<span style=\"color:%1\">%2</span>")
                         .arg(statusError_ ? QStringLiteral("#C00000") : QStringLiteral("#444444"),
                              text.toHtmlEscaped()));
    status_->setVisible(!text.isEmpty());
}

QString AnalysisPlotView::statusText() const { return statusPlain_; }

void AnalysisPlotView::markField(QLineEdit* field, bool refused) {
    field->setStyleSheet(refused ? QStringLiteral("QLineEdit { border: 2px solid #C00000; }") : QString());
}

void AnalysisPlotView::refuseInForm(const QString& why, QWidget* field, const std::function<void()>& restore) {
    restore();
    if (auto* f = qobject_cast<QLineEdit*>(field)) markField(f, true);
    setStatus(tr("Refused: %1").arg(why), true);
}

QString AnalysisPlotView::formRefusalOf(const std::function<void()>& show, const std::function<QString()>& parse,
                                        const std::function<void()>& restore) {
    show();
    const QString why = parse();
    restore();
    return why;
}

QString AnalysisPlotView::outsideRange(const ParameterRow& row, double value) {
    if (value >= row.min && value <= row.max) return {};
    return tr("%1 = %2 is outside its range %3 … %4%5: not set")
        .arg(qs(row.symbol), QLocale::c().toString(value, 'g', 4), QLocale::c().toString(row.min, 'g', 4),
             QLocale::c().toString(row.max, 'g', 4),
             row.unit.empty() ? QString() : QStringLiteral(" ") + qs(row.unit));
}

double AnalysisPlotView::roundClicked(double value) {
    if (value == 0.0 || !std::isfinite(value)) return value;
    const double scale = std::pow(10.0, std::floor(std::log10(std::abs(value))) - 2);
    return std::round(value / scale) * scale;
}

void AnalysisPlotView::updateItems(const Scene& scene) {
    sceneArrived(scene);
    emit sceneReceived();  // a job of other inputs dropped, the reason set: before drawing
    redraw();
}

void AnalysisPlotView::showEvent(QShowEvent* event) {
    PlotView::showEvent(event);
    emit viewShown();
}

bool AnalysisPlotView::eventFilter(QObject* watched, QEvent* event) {
    if (watched == plot()->canvas()) {
        auto plotAt = [this](const QMouseEvent* me) {
            return QPointF(plot()->invTransform(QwtAxis::XBottom, me->position().x()),
                           plot()->invTransform(QwtAxis::YLeft, me->position().y()));
        };
        // A handle's drag: the view's alone (no rubber band), released as a click.
        if (event->type() == QEvent::MouseButtonPress) {
            const auto* me = static_cast<QMouseEvent*>(event);
            if (me->button() == Qt::LeftButton && me->modifiers() == Qt::NoModifier && grabsAt(me->position())) {
                dragging_ = true;
                return true;
            }
        } else if (event->type() == QEvent::MouseMove) {
            const auto* me = static_cast<QMouseEvent*>(event);
            if (dragging_) {
                dragTo(plotAt(me));
                return true;
            }
            if (!(me->buttons() & Qt::LeftButton)) {
                if (grabsAt(me->position())) plot()->canvas()->setCursor(Qt::SizeHorCursor);
                else plot()->canvas()->unsetCursor();
            }
        } else if (event->type() == QEvent::MouseButtonRelease && dragging_) {
            dragging_ = false;
            clicked(plotAt(static_cast<QMouseEvent*>(event)));
            return true;
        }
        if (event->type() == QEvent::MouseButtonPress) {
            const auto* me = static_cast<QMouseEvent*>(event);
            pressed_ = me->button() == Qt::LeftButton && me->modifiers() == Qt::NoModifier;
            press_ = me->position().toPoint();
        } else if (event->type() == QEvent::MouseButtonRelease && pressed_) {
            const auto* me = static_cast<QMouseEvent*>(event);
            pressed_ = false;
            if (me->button() == Qt::LeftButton &&
                (me->position().toPoint() - press_).manhattanLength() <= clickTolerancePx) {
                const QPointF p(plot()->invTransform(QwtAxis::XBottom, me->position().x()),
                                plot()->invTransform(QwtAxis::YLeft, me->position().y()));
                clicked(p);
            }
        }
    }
    return PlotView::eventFilter(watched, event);
}

}  // namespace stickslip::ui

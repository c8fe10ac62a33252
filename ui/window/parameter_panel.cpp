#include "ui/window/parameter_panel.h"

#include "ui/style/style.h"

#include "ui/model/explorer_model.h"

#include "core/parameter_table.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSet>
#include <QSignalBlocker>
#include <QSlider>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

namespace {

// A style sheet colour legible on the window colour of the application's palette (a dark desktop
// theme lightens the greys), with the rest of the style.
QString inkStyle(const QColor& c, const QString& rest, const QColor& window) {
    const QColor ink = style::legibleOn(window, c);
    return QStringLiteral("color: %1; %2").arg(ink.name(), rest);
}

// Sets the style and remembers what it was made of: a theme's palette makes it again
// (ParameterPanel::changeEvent).
void setInk(QWidget* w, const QColor& c, const QString& rest) {
    w->setProperty("inkColour", c);
    w->setProperty("inkRest", rest);
    w->setStyleSheet(inkStyle(c, rest, QApplication::palette().color(QPalette::Window)));
}

}  // namespace

namespace {

constexpr int sliderSteps = 1000;

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

// Shows and accepts numbers in %g form (1e-06, 0.001, 0.05); the arrows step by a tenth of a
// decade, so one spin box covers α from 1e-6 to 1e-1.
class LogSpinBox : public QDoubleSpinBox {
public:
    using QDoubleSpinBox::QDoubleSpinBox;

    QString textFromValue(double v) const override { return QLocale::c().toString(v, 'g', 4); }

    double valueFromText(const QString& text) const override {
        bool ok = false;
        const double v = QLocale::c().toDouble(strip(text), &ok);
        return ok ? v : value();
    }

    QValidator::State validate(QString& text, int&) const override {
        const QString t = strip(text);
        if (t.isEmpty()) return QValidator::Intermediate;
        for (QChar c : t)
            if (!(c.isDigit() || c == u'.' || c == u'e' || c == u'E' || c == u'-' || c == u'+'))
                return QValidator::Invalid;
        bool ok = false;
        const double v = QLocale::c().toDouble(t, &ok);
        if (!ok || !std::isfinite(v)) return QValidator::Intermediate;
        return (v >= minimum() && v <= maximum()) ? QValidator::Acceptable
                                                  : QValidator::Intermediate;
    }

    void fixup(QString& text) const override { text = textFromValue(value()); }

    void stepBy(int steps) override {
        const double v = value() * std::pow(10.0, 0.1 * steps);
        setValue(std::clamp(v, minimum(), maximum()));
    }

private:
    QString strip(const QString& text) const {
        QString t = text;
        if (!prefix().isEmpty() && t.startsWith(prefix())) t.remove(0, prefix().size());
        if (!suffix().isEmpty() && t.endsWith(suffix())) t.chop(suffix().size());
        return t.trimmed();
    }
};

// Core's parameter names compared loosely ("Fk", "F_k", "fk").
QString normalised(const QString& name) {
    QString n = name.toLower();
    n.remove(u'_');
    n.remove(u' ');
    n.remove(u'-');
    return n;
}

// The panel's controls in a lecture: the wheel scrolls the panel unless the control under the
// pointer has the keyboard focus (a click or Tab gives it), so scrolling past a slider, spin box or
// combo box never changes it; and Undo/Redo from a focused spin box reach the window's undo stack
// instead of the spin box's own line edit (Ctrl+Z after typing a value and Enter undoes it).
class PanelInputGuard : public QObject {
public:
    PanelInputGuard(QScrollArea* scroll, QObject* parent) : QObject(parent), scroll_(scroll) {}

    void guard(QWidget* w) {
        w->setFocusPolicy(Qt::StrongFocus);  // no focus from the wheel
        w->installEventFilter(this);
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        auto* w = qobject_cast<QWidget*>(watched);
        if (!w) return false;
        if (event->type() == QEvent::Wheel && !w->hasFocus()) {
            QCoreApplication::sendEvent(scroll_->verticalScrollBar(), event);
            return true;
        }
        if (event->type() == QEvent::ShortcutOverride) {
            auto* key = static_cast<QKeyEvent*>(event);
            if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo)) {
                event->ignore();  // not the line edit's: the window's shortcut takes it
                return true;
            }
        }
        return false;
    }

private:
    QScrollArea* scroll_;
};

void setItemEnabled(QComboBox* combo, int index, bool enabled) {
    if (auto* m = qobject_cast<QStandardItemModel*>(combo->model()))
        if (QStandardItem* item = m->item(index)) item->setEnabled(enabled);
}

// 1, 2, 5 times the powers of ten within [lo, hi].
std::vector<double> stepSeries(double lo, double hi) {
    std::vector<double> v;
    for (int e = int(std::floor(std::log10(lo))) - 1; e <= int(std::ceil(std::log10(hi))); ++e)
        for (double m : {1.0, 2.0, 5.0}) {
            const double h = m * std::pow(10.0, e);
            if (h >= lo * (1 - 1e-9) && h <= hi * (1 + 1e-9)) v.push_back(h);
        }
    return v;
}

// The panel's controls for the initial state of the main trajectory and the cobweb start: rows
// of the same kind as the parameter table's, but of no Parameters field.
const std::vector<ParameterRow>& initialStateRows() {
    static const std::vector<ParameterRow> rows = [] {
        auto row = [](std::string_view key, std::string_view label, std::string_view unit,
                      double min, double max, AppliesTo applies, std::string_view tooltip) {
            ParameterRow r;
            r.key = key;
            r.label = label;
            r.unit = unit;
            r.min = min;
            r.max = max;
            r.decimals = 3;
            r.singleStep = 0.01;
            r.appliesTo = applies;
            r.tooltip = tooltip;
            return r;
        };
        AppliesTo pidOnly;
        pidOnly.controls = 1u << int(Control::PID);
        return std::vector<ParameterRow>{
            row("y0", "y(0) = \u222Bx dt", "m\u00B7s", -2.0, 2.0, pidOnly,
                "Initial integral of the position error (PID only; y of eq. 2)."),
            row("x0", "x(0)", "m", -5.0, 5.0, {}, "Initial position."),
            row("vInit", "v(0)", "m/s", -3.0, 3.0, {}, "Initial velocity."),
        };
    }();
    return rows;
}

const ParameterRow& cobwebRow() {
    static const ParameterRow row = [] {
        ParameterRow r;
        r.key = "cobweb";
        r.richSymbol = "x<sub>0</sub>";
        r.label = "cobweb";
        r.unit = "m";
        r.min = 0.001;
        r.max = 1.0;
        r.decimals = 3;
        r.singleStep = 0.01;
        r.tooltip = "Start of the cobweb drawn on the iteration map: x of a stick in S1.";
        return r;
    }();
    return row;
}

QString choiceTitle(std::string_view key, int value) {
    if (const ChoiceRow* row = findChoiceRow(key))
        for (const Choice& c : row->choices)
            if (c.value == value) return qs(c.title);
    return {};
}

QString stepText(double h) { return QLocale::c().toString(h, 'g', 3) + QStringLiteral(" s"); }

}  // namespace

ParameterPanel::ParameterPanel(ExplorerModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
    setObjectName(QStringLiteral("parameterPanel"));

    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    outer->addWidget(scroll);
    auto* content = new QWidget(scroll);
    scroll->setWidget(content);
    auto* column = new QVBoxLayout(content);
    column->setContentsMargins(6, 6, 6, 6);
    column->setSpacing(8);

    auto* intro = new QLabel(tr("Drag a slider or type a value: every view follows. Try "
                                "K<sub>i</sub> to go from settling to hunting."),
                             content);
    intro->setObjectName(QStringLiteral("panel_intro"));
    intro->setWordWrap(true);
    setInk(intro, QColor(0x33, 0x33, 0x33), QStringLiteral("font-style: italic;"));
    column->addWidget(intro);

    generalError_ = new QLabel(content);
    generalError_->setObjectName(QStringLiteral("error_general"));
    generalError_->setWordWrap(true);
    setInk(generalError_, QColor(0xC0, 0x00, 0x00), QStringLiteral("font-weight: bold;"));
    generalError_->hide();
    column->addWidget(generalError_);

    auto makeGroup = [&](const QString& title) {
        auto* box = new QGroupBox(title, content);
        auto* grid = new QGridLayout(box);
        grid->setHorizontalSpacing(8);
        grid->setVerticalSpacing(4);
        grid->setColumnStretch(1, 1);
        column->addWidget(box);
        return grid;
    };

    // --- The parameter table: its rows by panel section, the choices of a section first ---------
    const std::pair<std::string_view, QString> sections[] = {
        {"friction", tr("Friction")},
        {"controller", tr("Mass and controller")},
        {"simulation", tr("Simulation")},
    };
    for (const auto& [group, title] : sections) {
        QGridLayout* grid = makeGroup(title);
        for (const ChoiceRow& row : choiceRows()) {
            if (row.group != group) continue;
            auto* combo = new QComboBox(content);
            combo->setObjectName(QStringLiteral("combo_") + qs(row.key));
            for (const Choice& c : row.choices) {
                combo->addItem(qs(c.title), c.value);
                if (!c.detail.empty())
                    combo->setItemData(combo->count() - 1, qs(c.detail), Qt::ToolTipRole);
            }
            addCombo(grid, combo, qs(row.label), qs(row.tooltip), qs(row.key));
            combos_.insert(qs(row.key), combo);
            if (row.key == "integrator") {
                integrator_ = combo;
                integratorNote_ = new QLabel(content);
                integratorNote_->setWordWrap(true);
                setInk(integratorNote_, QColor(0x55, 0x55, 0x55), QStringLiteral(""));
                grid->addWidget(integratorNote_, grid->rowCount(), 0, 1, 3);
            }
        }
        for (const ParameterRow& row : parameterRows()) {
            if (row.group != group) continue;
            if (row.key == "step") {
                // The step is chosen from a 1-2-5 series within the row's range.
                step_ = new QComboBox(content);
                step_->setObjectName(QStringLiteral("combo_step"));
                for (double h : stepSeries(row.min, row.max)) step_->addItem(stepText(h), h);
                stepLabel_ = addCombo(grid, step_, tr("step h"), qs(row.tooltip), qs(row.key));
                continue;
            }
            addQuantity(grid, row);
        }
    }

    // --- Initial state and cobweb: not model parameters, same kind of control ----------------
    QGridLayout* ic = makeGroup(tr("Initial state (main trajectory)"));
    for (const ParameterRow& row : initialStateRows()) addQuantity(ic, row);
    auto* hint = new QLabel(tr("Click in a phase plane to launch more trajectories."), content);
    hint->setWordWrap(true);
    setInk(hint, QColor(0x55, 0x55, 0x55), QStringLiteral(""));
    ic->addWidget(hint, ic->rowCount(), 0, 1, 3);

    QGridLayout* map = makeGroup(tr("Iteration map"));
    addQuantity(map, cobwebRow());

    auto* reset = new QPushButton(tr("Reset to preset"), content);
    reset->setObjectName(QStringLiteral("button_reset"));
    reset->setToolTip(tr("Back to every value of the chosen preset."));
    connect(reset, &QPushButton::clicked, model_, &ExplorerModel::resetToPreset);
    column->addWidget(reset);
    column->addStretch(1);
    auto* inputGuard = new PanelInputGuard(scroll, this);
    for (QWidget* w : content->findChildren<QWidget*>())
        if (qobject_cast<QAbstractSlider*>(w) || qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w))
            inputGuard->guard(w);
    // Never clip the controls: the panel is at least as wide as its content.
    scroll->setMinimumWidth(content->minimumSizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width() + 4);

    // --- Binding -------------------------------------------------------------------------------
    auto choiceChanged = [this](QComboBox* combo, const QString& key) {
        connect(combo, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, key] {
            if (!updating_) userChangedChoice(key);
        });
    };
    for (auto it = combos_.cbegin(); it != combos_.cend(); ++it) choiceChanged(it.value(), it.key());
    choiceChanged(step_, QStringLiteral("step"));

    connect(model_, &ExplorerModel::stateChanged, this, &ParameterPanel::syncFromModel);
    connect(model_, &ExplorerModel::rejected, this, &ParameterPanel::showRejection);
    connect(model_, &ExplorerModel::accepted, this, &ParameterPanel::clearRejections);

    syncFromModel();
}

QLabel* ParameterPanel::addCombo(QGridLayout* grid, QComboBox* combo, const QString& labelHtml,
                              const QString& tooltip, const QString& errorKey) {
    const int row = grid->rowCount();
    auto* label = new QLabel(labelHtml, combo->parentWidget());
    label->setToolTip(tooltip);
    combo->setToolTip(tooltip);
    label->setBuddy(combo);
    grid->addWidget(label, row, 0);
    grid->addWidget(combo, row, 1, 1, 2);
    auto* error = new QLabel(combo->parentWidget());
    error->setObjectName(QStringLiteral("error_") + errorKey);
    error->setWordWrap(true);
    setInk(error, QColor(0xC0, 0x00, 0x00), QStringLiteral(""));
    error->hide();
    grid->addWidget(error, row + 1, 0, 1, 3);
    comboErrors_.insert(errorKey, error);
    return label;
}

void ParameterPanel::addQuantity(QGridLayout* grid, const ParameterRow& row) {
    const QString key = qs(row.key);
    const QString labelHtml = row.richSymbol.empty()
                                  ? qs(row.label)
                                  : qs(row.richSymbol) + QLatin1Char(' ') + qs(row.label);
    const QString tooltip = qs(row.tooltip);
    const double min = row.min, max = row.max;
    const bool logarithmic = row.scale == Scale::Logarithmic;
    const int decimals = row.decimals;
    const double step = row.singleStep;
    const QString unit = row.unit.empty() ? QString() : QLatin1Char(' ') + qs(row.unit);
    Quantity q;
    q.key = key;
    q.min = min;
    q.max = max;
    q.logarithmic = logarithmic;
    q.appliesTo = row.appliesTo;
    QWidget* parent = grid->parentWidget();

    q.label = new QLabel(labelHtml, parent);
    q.label->setToolTip(tooltip);

    q.slider = new QSlider(Qt::Horizontal, parent);
    q.slider->setObjectName(QStringLiteral("slider_") + key);
    q.slider->setRange(0, sliderSteps);
    q.slider->setSingleStep(1);
    q.slider->setPageStep(sliderSteps / 20);
    q.slider->setTracking(true);  // live while dragged
    q.slider->setMinimumWidth(90);
    q.slider->setToolTip(tooltip);

    if (logarithmic) {
        auto* spin = new LogSpinBox(parent);
        spin->setDecimals(12);  // no rounding: LogSpinBox formats with %g
        q.spin = spin;
    } else {
        q.spin = new QDoubleSpinBox(parent);
        q.spin->setDecimals(decimals);
        q.spin->setSingleStep(step);
    }
    q.spin->setObjectName(QStringLiteral("spin_") + key);
    q.spin->setLocale(QLocale::c());
    q.spin->setRange(min, max);
    q.spin->setSuffix(unit);
    q.spin->setKeyboardTracking(false);  // typing "15" is one change, not "1" then "15"
    q.spin->setAccelerated(true);
    q.spin->setMinimumWidth(135);
    q.spin->setAlignment(Qt::AlignRight);
    q.spin->setToolTip(tooltip);
    q.label->setBuddy(q.spin);

    q.error = new QLabel(parent);
    q.error->setObjectName(QStringLiteral("error_") + key);
    q.error->setWordWrap(true);
    setInk(q.error, QColor(0xC0, 0x00, 0x00), QStringLiteral(""));
    q.error->hide();

    const int at = grid->rowCount();
    grid->addWidget(q.label, at, 0);
    grid->addWidget(q.slider, at, 1);
    grid->addWidget(q.spin, at, 2);
    grid->addWidget(q.error, at + 1, 0, 1, 3);

    QSlider* slider = q.slider;
    QDoubleSpinBox* spin = q.spin;
    connect(slider, &QSlider::valueChanged, this, [this, key, spin](int position) {
        if (updating_) return;
        const double v = sliderValue(quantities_[key], position);
        {
            const QSignalBlocker block(spin);
            spin->setValue(v);
        }
        userChangedValue(key, spin->value());  // the model gets what the spin box shows
    });
    connect(slider, &QSlider::sliderPressed, this, [this, key] { emit editStarted(key); });
    connect(slider, &QSlider::sliderReleased, this, [this, key] { emit editFinished(key); });
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, key, slider](double v) {
                if (updating_) return;
                {
                    const QSignalBlocker block(slider);
                    slider->setValue(sliderPosition(quantities_[key], v));
                }
                userChangedValue(key, v);
            });
    quantities_.insert(key, q);
}

int ParameterPanel::sliderPosition(const Quantity& q, double value) const {
    double f;
    if (q.logarithmic)
        f = std::log(std::max(value, q.min) / q.min) / std::log(q.max / q.min);
    else
        f = (value - q.min) / (q.max - q.min);
    return int(std::lround(std::clamp(f, 0.0, 1.0) * sliderSteps));
}

double ParameterPanel::sliderValue(const Quantity& q, int position) const {
    const double f = double(position) / sliderSteps;
    if (q.logarithmic) {
        // Round to 3 significant digits so that the spin box shows what the model gets.
        const double v = q.min * std::pow(q.max / q.min, f);
        const double scale = std::pow(10.0, std::floor(std::log10(v)) - 2);
        return std::clamp(std::round(v / scale) * scale, q.min, q.max);
    }
    return q.min + (q.max - q.min) * f;
}

QSlider* ParameterPanel::slider(const QString& key) const {
    auto it = quantities_.find(key);
    return it == quantities_.end() ? nullptr : it->slider;
}
QDoubleSpinBox* ParameterPanel::spinBox(const QString& key) const {
    auto it = quantities_.find(key);
    return it == quantities_.end() ? nullptr : it->spin;
}
QLabel* ParameterPanel::errorLabel(const QString& key) const {
    auto it = quantities_.find(key);
    if (it != quantities_.end()) return it->error;
    return comboErrors_.value(key, nullptr);
}

void ParameterPanel::setQuantityShown(Quantity& q, double value) {
    const QSignalBlocker b1(q.slider);
    const QSignalBlocker b2(q.spin);
    // A value beyond the usual range (a preset's x(0) = 3 m, a session) is shown as it is, not
    // clamped: the spin box widens to hold it, the slider stays at its end.
    // (setRange always asks for a new layout of the whole panel: only when the range differs.)
    if (std::isfinite(value)) {
        const double lo = std::min(q.min, value), hi = std::max(q.max, value);
        if (q.spin->minimum() != lo || q.spin->maximum() != hi) q.spin->setRange(lo, hi);
    }
    if (q.spin->value() != value) q.spin->setValue(value);
    q.slider->setValue(sliderPosition(q, value));
}

void ParameterPanel::changeEvent(QEvent* event) {
    // A new theme: the coloured notes made legible on its window colour again.
    if (event->type() == QEvent::PaletteChange) {
        const QColor window = palette().color(QPalette::Window);
        for (QWidget* w : findChildren<QWidget*>()) {
            const QVariant c = w->property("inkColour");
            if (c.isValid())
                w->setStyleSheet(inkStyle(c.value<QColor>(), w->property("inkRest").toString(), window));
        }
    }
    QWidget::changeEvent(event);
}

QStringList ParameterPanel::presentationKeys() {
    return {QStringLiteral("law"), QStringLiteral("control"), QStringLiteral("Kp"), QStringLiteral("Ki"),
            QStringLiteral("Kd")};
}

void ParameterPanel::setPresentationMode(bool on) {
    if (on == presentationMode_) return;
    presentationMode_ = on;
    constexpr int hitTarget = 44;  // pixels: MainWindow::presentationHitTarget
    constexpr double textScale = 1.3;  // the panel's text, read from the back of the room
    auto* scroll = findChild<QScrollArea*>();
    auto fitWidth = [scroll] {
        // Never clip the controls: the panel as wide as its content needs at this text size.
        if (scroll && scroll->widget())
            scroll->setMinimumWidth(scroll->widget()->minimumSizeHint().width() +
                                    scroll->verticalScrollBar()->sizeHint().width() + 4);
    };
    if (!on) {
        setFont(QFont());  // the application's again
        setAttribute(Qt::WA_SetFont, false);
        for (const QPointer<QWidget>& w : std::as_const(hiddenForPresentation_))
            if (w) w->show();
        hiddenForPresentation_.clear();
        for (auto it = minimumHeightBefore_.cbegin(); it != minimumHeightBefore_.cend(); ++it)
            it.key()->setMinimumHeight(it.value());
        minimumHeightBefore_.clear();
        fitWidth();
        return;
    }
    QFont large = font();
    large.setPointSizeF(large.pointSizeF() * textScale);
    setFont(large);
    // The lesson's controls: the quantities' label, slider and spin box, the choices' combo box
    // and its label; every error label stays as the rejections set it.
    QSet<QWidget*> kept, errors;
    for (const QString& key : presentationKeys()) {
        if (auto it = quantities_.constFind(key); it != quantities_.cend()) {
            kept << it->label << it->slider << it->spin;
        } else if (QComboBox* c = combos_.value(key)) {
            kept << c;
            for (QLabel* l : findChildren<QLabel*>())
                if (l->buddy() == c) kept << l;
        }
    }
    for (const Quantity& q : std::as_const(quantities_)) errors << q.error;
    for (QLabel* l : std::as_const(comboErrors_)) errors << l;
    errors << generalError_;
    auto hide = [this](QWidget* w) {
        if (!w || w->isHidden()) return;
        w->hide();
        hiddenForPresentation_ << w;
    };
    for (QGroupBox* box : findChildren<QGroupBox*>()) {
        bool any = false;
        for (QWidget* w : box->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
            if (kept.contains(w)) {
                any = true;
                minimumHeightBefore_.insert(w, w->minimumHeight());
                w->setMinimumHeight(std::max(w->minimumHeight(), hitTarget));
            } else if (!errors.contains(w)) {
                hide(w);
            }
        }
        if (!any) hide(box);
    }
    hide(findChild<QLabel*>(QStringLiteral("panel_intro")));
    if (auto* reset = findChild<QPushButton*>(QStringLiteral("button_reset"))) {
        minimumHeightBefore_.insert(reset, reset->minimumHeight());
        reset->setMinimumHeight(hitTarget);
    }
    fitWidth();
}

void ParameterPanel::syncFromModel() {
    if (updating_) return;
    updating_ = true;
    parameters_ = model_->parameters();
    simulation_ = model_->simulation();
    initialState_ = model_->initialState();
    cobweb_ = model_->cobwebStart();
    for (auto it = quantities_.begin(); it != quantities_.end(); ++it)
        setQuantityShown(*it, model_->value(it.key()));

    auto selectData = [](QComboBox* combo, int data) {
        const QSignalBlocker block(combo);
        combo->setCurrentIndex(std::max(0, combo->findData(data)));
    };
    for (const ChoiceRow& row : choiceRows())
        if (QComboBox* combo = combos_.value(qs(row.key)))
            selectData(combo, row.get(parameters_, simulation_));
    {
        const QSignalBlocker block(step_);
        int index = -1;
        for (int i = 0; i < step_->count(); ++i)
            if (std::abs(step_->itemData(i).toDouble() - simulation_.step) <=
                1e-12 * simulation_.step)
                index = i;
        if (index < 0) {
            // A step from a session or preset that the list lacks: add it in order.
            int at = 0;
            while (at < step_->count() && step_->itemData(at).toDouble() < simulation_.step) ++at;
            step_->insertItem(at, stepText(simulation_.step), simulation_.step);
            index = at;
        }
        step_->setCurrentIndex(index);
    }
    updating_ = false;
    updateApplicability();
}

void ParameterPanel::userChangedValue(const QString& key, double value) {
    if (key == QLatin1String("cobweb")) {
        cobweb_ = value;
        updating_ = true;
        model_->setCobwebStart(value);
        updating_ = false;
        return;
    }
    if (const ParameterRow* row = findParameterRow(key.toStdString()))
        row->set(parameters_, simulation_, value);
    else if (key == QLatin1String("y0")) initialState_[0] = value;
    else if (key == QLatin1String("x0")) initialState_[1] = value;
    else if (key == QLatin1String("vInit")) initialState_[2] = value;
    submit(key);
}

void ParameterPanel::userChangedChoice(const QString& key) {
    for (const ChoiceRow& row : choiceRows())
        if (QComboBox* combo = combos_.value(qs(row.key)))
            row.assign(parameters_, simulation_, combo->currentData().toInt());
    simulation_.step = step_->currentData().toDouble();
    updateApplicability();  // may fall back from an integrator that no longer applies
    submit(key);
}

void ParameterPanel::submit(const QString& changedKey) {
    // Guarded: the model's answer must not come back into the widgets being edited.
    updating_ = true;
    model_->setAll(parameters_, simulation_, initialState_, changedKey);
    updating_ = false;
    updateApplicability();
}

void ParameterPanel::updateApplicability() {
    const Parameters& p = parameters_;
    auto enable = [this](const QString& key, bool on) {
        const Quantity& q = quantities_[key];
        q.slider->setEnabled(on);
        q.spin->setEnabled(on);
        q.label->setEnabled(on);
    };
    // Which laws and controls a quantity acts in: the parameter table says.
    for (auto it = quantities_.cbegin(); it != quantities_.cend(); ++it)
        enable(it.key(), it->appliesTo(p));

    // Each integrator is offered where core accepts it for this law and formulation (tested on
    // Table 2 values, so that an unrelated bad value does not disable every integrator).
    Parameters probe;
    probe.law = p.law;
    probe.formulation = p.formulation;
    probe.control = p.control;
    bool fellBack = false;
    {
        const QSignalBlocker block(integrator_);
        for (int i = 0; i < integrator_->count(); ++i) {
            SimulationOptions o = simulation_;
            o.integrator = Integrator(integrator_->itemData(i).toInt());
            const bool ok = !validate(probe, o);
            setItemEnabled(integrator_, i, ok);
            if (o.integrator == Integrator::Automatic)
                integrator_->setItemText(
                    i, tr("Automatic (%1)")
                           .arg(choiceTitle("integrator",
                                            int(resolveIntegrator(p, Integrator::Automatic)))));
            if (!ok && i == integrator_->currentIndex()) fellBack = true;
        }
        if (fellBack) {
            integrator_->setCurrentIndex(integrator_->findData(int(Integrator::Automatic)));
            simulation_.integrator = Integrator::Automatic;
        }
    }
    const Integrator used = resolveIntegrator(p, simulation_.integrator);
    integratorNote_->setText(
        fellBack ? tr("That integrator does not apply here: switched to automatic.")
                 : QString());
    integratorNote_->setVisible(fellBack);
    if (stepLabel_)
        stepLabel_->setText(used == Integrator::RK4 ? tr("step h") : tr("sample \u0394t"));
}

void ParameterPanel::showRejection(const QString& parameter, const QString& message) {
    clearRejections();
    const QString wanted = normalised(parameter);
    QLabel* target = nullptr;
    for (auto it = quantities_.begin(); it != quantities_.end() && !target; ++it)
        if (normalised(it.key()) == wanted) target = it->error;
    for (auto it = comboErrors_.begin(); it != comboErrors_.end() && !target; ++it)
        if (normalised(it.key()) == wanted) target = it.value();
    if (!target) {
        // Names core may use for the initial state and the simulation.
        if (wanted == QLatin1String("tend") || wanted == QLatin1String("t")) target = errorLabel("tEnd");
        else if (wanted == QLatin1String("h")) target = errorLabel("step");
        else if (wanted == QLatin1String("v(0)") || wanted == QLatin1String("vinit"))
            target = errorLabel("vInit");
    }
    if (!target) target = generalError_;
    target->setText(QStringLiteral("\u26A0 ") + message +
                    tr(" \u2014 not applied; the plots show the last valid values."));
    target->show();
}

void ParameterPanel::clearRejections() {
    for (auto it = quantities_.begin(); it != quantities_.end(); ++it) {
        it->error->clear();
        it->error->hide();
    }
    for (QLabel* l : std::as_const(comboErrors_)) {
        l->clear();
        l->hide();
    }
    generalError_->clear();
    generalError_->hide();
}

}  // namespace stickslip::ui

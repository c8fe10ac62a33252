#include "ui/parameterpanel.h"

#include "ui/explorermodel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace stickslip::ui {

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

void setItemEnabled(QComboBox* combo, int index, bool enabled) {
    if (auto* m = qobject_cast<QStandardItemModel*>(combo->model()))
        if (QStandardItem* item = m->item(index)) item->setEnabled(enabled);
}

const double stepChoices[] = {1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2};

// Titles short enough for the panel's combo box (core's title() is the long form).
QString shortTitle(Integrator i) {
    switch (i) {
    case Integrator::Automatic: return QObject::tr("Automatic");
    case Integrator::RK4: return QObject::tr("RK4");
    case Integrator::DormandPrince: return QObject::tr("Dormand\u2013Prince");
    case Integrator::Exact: return QObject::tr("Exact");
    }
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
    intro->setStyleSheet(QStringLiteral("color: #333333; font-style: italic;"));
    column->addWidget(intro);

    generalError_ = new QLabel(content);
    generalError_->setObjectName(QStringLiteral("error_general"));
    generalError_->setWordWrap(true);
    generalError_->setStyleSheet(QStringLiteral("color: #C00000; font-weight: bold;"));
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

    // --- Friction ------------------------------------------------------------------------------
    QGridLayout* friction = makeGroup(tr("Friction"));
    law_ = new QComboBox(content);
    law_->setObjectName(QStringLiteral("combo_law"));
    for (SlipLaw l : {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential})
        law_->addItem(qs(title(l)), int(l));
    addCombo(friction, law_, tr("slip law"),
             tr("Slipping-friction law F_slip(v) (paper Fig. 3), each with viscous damping b v.\n"
                "Coulomb is not in the set U of eq. (11); stiction and exponential are, and they "
                "give limit cycles under PID control."),
             QStringLiteral("law"));
    formulation_ = new QComboBox(content);
    formulation_->setObjectName(QStringLiteral("combo_formulation"));
    for (Formulation f : {Formulation::KarnoppBand, Formulation::Ideal})
        formulation_->addItem(qs(title(f)), int(f));
    addCombo(friction, formulation_, tr("zero velocity"),
             tr("Karnopp band: eqs. (3)-(7), the mass counts as stuck while |v| <= alpha.\n"
                "Ideal: the alpha -> 0 limit with explicit stick and slip modes."),
             QStringLiteral("formulation"));
    addQuantity(friction, QStringLiteral("Fs"), tr("F<sub>s</sub> static"),
                tr("Static friction level F_s: the largest force a stuck mass resists."), 0.1, 20.0,
                2, 0.1, QStringLiteral(" N"));
    addQuantity(friction, QStringLiteral("Fk"), tr("F<sub>k</sub> kinetic"),
                tr("Kinetic friction level F_k of the stiction and exponential laws (F_k <= F_s)."),
                0.0, 20.0, 2, 0.1, QStringLiteral(" N"));
    addQuantity(friction, QStringLiteral("b"), tr("b viscous"),
                tr("Viscous damping coefficient b: friction grows by b v when slipping."), 0.0, 20.0,
                2, 0.1, QStringLiteral(" N\u00B7s/m"));
    addQuantity(friction, QStringLiteral("v0"), tr("v<sub>0</sub> decay"),
                tr("Velocity constant v\u2080 of the exponential law "
                   "F_k + (F_s - F_k) exp(-|v|/v\u2080)."),
                1e-3, 1.0, 3, 0.01, QStringLiteral(" m/s"), true);
    addQuantity(friction, QStringLiteral("alpha"), tr("\u03B1 band"),
                tr("Karnopp's artificial-zero band half-width \u03B1: |v| <= \u03B1 counts as "
                   "stuck (logarithmic slider)."),
                1e-6, 1e-1, 6, 1e-4, QStringLiteral(" m/s"), true);

    // --- Plant and controller ------------------------------------------------------------------
    QGridLayout* controller = makeGroup(tr("Mass and controller"));
    addQuantity(controller, QStringLiteral("m"), tr("m mass"), tr("Mass of the block."), 0.1,
                10.0, 2, 0.1, QStringLiteral(" kg"));
    control_ = new QComboBox(content);
    control_->setObjectName(QStringLiteral("combo_control"));
    control_->addItem(tr("PID"), int(Control::PID));
    control_->addItem(tr("PD (no integral)"), int(Control::PD));
    addCombo(controller, control_, tr("control"),
             tr("PID: u = -K_i y - K_p x - K_d v (eq. 1). PD drops the integral term: the phase "
                "space is the plane (x, v) and every trajectory ends on E_PD."),
             QStringLiteral("control"));
    addQuantity(controller, QStringLiteral("Kp"), tr("K<sub>p</sub> proportional"),
                tr("Proportional gain K_p."), 0.1, 100.0, 2, 0.5, QStringLiteral(" N/m"));
    addQuantity(controller, QStringLiteral("Ki"), tr("K<sub>i</sub> integral"),
                tr("Integral gain K_i (PID only). Drag it to watch the orbit go from settling to "
                   "hunting; the frictionless loop is stable while K_d K_p > m K_i."),
                0.0, 300.0, 1, 1.0, QStringLiteral(" N/(m\u00B7s)"));
    addQuantity(controller, QStringLiteral("Kd"), tr("K<sub>d</sub> derivative"),
                tr("Derivative gain K_d."), 0.0, 100.0, 2, 0.5, QStringLiteral(" N\u00B7s/m"));

    // --- Simulation ----------------------------------------------------------------------------
    QGridLayout* sim = makeGroup(tr("Simulation"));
    integrator_ = new QComboBox(content);
    integrator_->setObjectName(QStringLiteral("combo_integrator"));
    for (Integrator i : {Integrator::Automatic, Integrator::RK4, Integrator::DormandPrince,
                         Integrator::Exact}) {
        integrator_->addItem(shortTitle(i), int(i));
        integrator_->setItemData(integrator_->count() - 1, qs(title(i)), Qt::ToolTipRole);
    }
    addCombo(sim, integrator_, tr("integrator"),
             tr("Automatic: RK4 for the Karnopp band, exact for the ideal Coulomb/stiction laws, "
                "Dormand\u2013Prince for the ideal exponential law. Exact needs a piecewise-linear "
                "law (Coulomb or stiction)."),
             QStringLiteral("integrator"));
    integratorNote_ = new QLabel(content);
    integratorNote_->setWordWrap(true);
    integratorNote_->setStyleSheet(QStringLiteral("color: #555555;"));
    sim->addWidget(integratorNote_, sim->rowCount(), 0, 1, 3);
    step_ = new QComboBox(content);
    step_->setObjectName(QStringLiteral("combo_step"));
    for (double h : stepChoices) step_->addItem(stepText(h), h);
    stepLabel_ = addCombo(sim, step_, tr("step h"),
             tr("RK4: the fixed step h. Dormand\u2013Prince and exact: only the spacing of the "
                "output samples (they choose their own steps and locate every event)."),
             QStringLiteral("step"));
    addQuantity(sim, QStringLiteral("tEnd"), tr("end time"), tr("Length of every simulation."),
                0.5, 200.0, 1, 1.0, QStringLiteral(" s"), false);

    // --- Initial state -------------------------------------------------------------------------
    QGridLayout* ic = makeGroup(tr("Initial state (main trajectory)"));
    addQuantity(ic, QStringLiteral("y0"), tr("y(0) = \u222Bx dt"),
                tr("Initial integral of the position error (PID only)."), -2.0, 2.0, 3, 0.01,
                QStringLiteral(" m\u00B7s"));
    addQuantity(ic, QStringLiteral("x0"), tr("x(0)"), tr("Initial position."), -5.0, 5.0, 3,
                0.01, QStringLiteral(" m"));
    addQuantity(ic, QStringLiteral("vInit"), tr("v(0)"), tr("Initial velocity."), -3.0, 3.0, 3,
                0.01, QStringLiteral(" m/s"));
    auto* hint = new QLabel(tr("Click in a phase plane to launch more trajectories."), content);
    hint->setWordWrap(true);
    hint->setStyleSheet(QStringLiteral("color: #555555;"));
    ic->addWidget(hint, ic->rowCount(), 0, 1, 3);

    // --- Iteration map -------------------------------------------------------------------------
    QGridLayout* map = makeGroup(tr("Iteration map"));
    addQuantity(map, QStringLiteral("cobweb"), tr("cobweb x<sub>0</sub>"),
                tr("Start of the cobweb drawn on the iteration map: x of a stick in S1."), 0.001,
                1.0, 3, 0.01, QStringLiteral(" m"));

    auto* reset = new QPushButton(tr("Reset to preset"), content);
    reset->setObjectName(QStringLiteral("button_reset"));
    reset->setToolTip(tr("Back to every value of the chosen preset."));
    connect(reset, &QPushButton::clicked, model_, &ExplorerModel::resetToPreset);
    column->addWidget(reset);
    column->addStretch(1);
    // Never clip the controls: the panel is at least as wide as its content.
    scroll->setMinimumWidth(content->minimumSizeHint().width() +
                            scroll->verticalScrollBar()->sizeHint().width() + 4);

    // --- Binding -------------------------------------------------------------------------------
    auto choiceChanged = [this](QComboBox* combo, const QString& key) {
        connect(combo, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, key] {
            if (!updating_) userChangedChoice(key);
        });
    };
    choiceChanged(law_, QStringLiteral("law"));
    choiceChanged(formulation_, QStringLiteral("formulation"));
    choiceChanged(control_, QStringLiteral("control"));
    choiceChanged(integrator_, QStringLiteral("integrator"));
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
    error->setStyleSheet(QStringLiteral("color: #C00000;"));
    error->hide();
    grid->addWidget(error, row + 1, 0, 1, 3);
    comboErrors_.insert(errorKey, error);
    return label;
}

void ParameterPanel::addQuantity(QGridLayout* grid, const QString& key, const QString& labelHtml,
                                 const QString& tooltip, double min, double max, int decimals,
                                 double step, const QString& unit, bool logarithmic) {
    Quantity q;
    q.key = key;
    q.min = min;
    q.max = max;
    q.logarithmic = logarithmic;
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
    q.error->setStyleSheet(QStringLiteral("color: #C00000;"));
    q.error->hide();

    const int row = grid->rowCount();
    grid->addWidget(q.label, row, 0);
    grid->addWidget(q.slider, row, 1);
    grid->addWidget(q.spin, row, 2);
    grid->addWidget(q.error, row + 1, 0, 1, 3);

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
    selectData(law_, int(parameters_.law));
    selectData(formulation_, int(parameters_.formulation));
    selectData(control_, int(parameters_.control));
    selectData(integrator_, int(simulation_.integrator));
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
    if (key == QLatin1String("m")) parameters_.m = value;
    else if (key == QLatin1String("Fs")) parameters_.Fs = value;
    else if (key == QLatin1String("Fk")) parameters_.Fk = value;
    else if (key == QLatin1String("b")) parameters_.b = value;
    else if (key == QLatin1String("v0")) parameters_.v0 = value;
    else if (key == QLatin1String("alpha")) parameters_.alpha = value;
    else if (key == QLatin1String("Kp")) parameters_.Kp = value;
    else if (key == QLatin1String("Ki")) parameters_.Ki = value;
    else if (key == QLatin1String("Kd")) parameters_.Kd = value;
    else if (key == QLatin1String("tEnd")) simulation_.tEnd = value;
    else if (key == QLatin1String("y0")) initialState_[0] = value;
    else if (key == QLatin1String("x0")) initialState_[1] = value;
    else if (key == QLatin1String("vInit")) initialState_[2] = value;
    submit(key);
}

void ParameterPanel::userChangedChoice(const QString& key) {
    parameters_.law = SlipLaw(law_->currentData().toInt());
    parameters_.formulation = Formulation(formulation_->currentData().toInt());
    parameters_.control = Control(control_->currentData().toInt());
    simulation_.integrator = Integrator(integrator_->currentData().toInt());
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
        Quantity& q = quantities_[key];
        q.slider->setEnabled(on);
        q.spin->setEnabled(on);
        q.label->setEnabled(on);
    };
    const bool pid = p.control == Control::PID;
    enable(QStringLiteral("v0"), p.law == SlipLaw::Exponential);
    enable(QStringLiteral("Fk"), p.law != SlipLaw::Coulomb);
    enable(QStringLiteral("Ki"), pid);
    enable(QStringLiteral("y0"), pid);
    enable(QStringLiteral("alpha"), p.formulation == Formulation::KarnoppBand);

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
                    i, tr("Automatic (%1)").arg(shortTitle(resolveIntegrator(p, Integrator::Automatic))));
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

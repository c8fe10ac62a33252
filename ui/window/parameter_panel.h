// ParameterPanel: built from the parameter table (core/parameter_table.h): every number row as a
// slider bound two ways to a spin box with its unit, range, scale and tooltip, every choice row as
// a combo box, greyed out where the row does not apply. Bound to the ExplorerModel both ways with a guard flag
// so that a programmatic update does not echo back (LabPlot's BaseDock pattern).
//
// Values the spin boxes cannot hold cannot be typed (ranges, validators). A combination core
// rejects (F_k > F_s, ...) is shown in red next to the control core names; the panel keeps showing
// what the user chose, the model keeps the last good scene, and the next accepted change clears
// the message.
#pragma once

#include "core/parameter_table.h"

#include <QHash>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <functional>

class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QPushButton;
class QSlider;

namespace stickslip::ui {

class ExplorerModel;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(ExplorerModel* model, QWidget* parent = nullptr);

    // The widgets of one quantity (keys of ExplorerModel::valueKeys()); null for unknown keys.
    QSlider* slider(const QString& key) const;
    QDoubleSpinBox* spinBox(const QString& key) const;
    QLabel* errorLabel(const QString& key) const;  // red text beside the control; hidden if none
    // The combo box of a choice row of the parameter table ("law", "control", ...) or "step".
    QComboBox* combo(const QString& key) const {
        return key == QLatin1String("step") ? step_ : combos_.value(key, nullptr);
    }
    QComboBox* lawCombo() const { return combo(QStringLiteral("law")); }
    QComboBox* controlCombo() const { return combo(QStringLiteral("control")); }
    QComboBox* formulationCombo() const { return combo(QStringLiteral("formulation")); }
    QComboBox* integratorCombo() const { return combo(QStringLiteral("integrator")); }
    QComboBox* stepCombo() const { return step_; }
    // The message shown for a rejection that names no control of the panel.
    QLabel* generalErrorLabel() const { return generalError_; }

    // Re-read everything from the model (guarded: emits nothing to the model).
    void syncFromModel();

    // Presentation mode: only the controls a lesson needs (presentationKeys()), each at least
    // hitTarget pixels high; the rest hidden until it is left.
    void setPresentationMode(bool on);
    bool presentationMode() const { return presentationMode_; }
    static QStringList presentationKeys();  // "law", "control", "Kp", "Ki", "Kd"

signals:
    // A slider is held down / let go: the changes in between are one edit (one undo step).
    void editStarted(const QString& key);
    void editFinished(const QString& key);

protected:
    void changeEvent(QEvent* event) override;

private:
    struct Quantity {
        QString key;
        double min = 0.0, max = 1.0;
        bool logarithmic = false;
        AppliesTo appliesTo;  // greyed out where it does not act
        QSlider* slider = nullptr;
        QDoubleSpinBox* spin = nullptr;
        QLabel* label = nullptr;
        QLabel* error = nullptr;
    };

    // One slider and spin box for a row (ranges, scale, unit, tooltip from the row).
    void addQuantity(QGridLayout* grid, const ParameterRow& row);
    QLabel* addCombo(QGridLayout* grid, QComboBox* combo, const QString& labelHtml,
                  const QString& tooltip, const QString& errorKey);
    int sliderPosition(const Quantity& q, double value) const;
    double sliderValue(const Quantity& q, int position) const;
    void setQuantityShown(Quantity& q, double value);  // guarded

    // A control changed by the user: store the exact value, submit the whole candidate.
    void userChangedValue(const QString& key, double value);
    void userChangedChoice(const QString& errorKey);
    void submit(const QString& changedKey);
    void updateApplicability();
    void showRejection(const QString& parameter, const QString& message);
    void clearRejections();

    ExplorerModel* model_;
    bool updating_ = false;  // the guard: true while the panel writes its own widgets

    // Exact values behind the controls (spin boxes round to their decimals).
    Parameters parameters_;
    SimulationOptions simulation_;
    State initialState_ = State(0.0, 0.2, 0.0);
    double cobweb_ = 0.3;

    QHash<QString, Quantity> quantities_;
    QHash<QString, QLabel*> comboErrors_;
    QHash<QString, QComboBox*> combos_;  // by choice-row key
    QComboBox* integrator_ = nullptr;
    QComboBox* step_ = nullptr;
    QLabel* stepLabel_ = nullptr;
    QLabel* generalError_ = nullptr;
    QLabel* integratorNote_ = nullptr;
    bool presentationMode_ = false;
    QList<QPointer<QWidget>> hiddenForPresentation_;
    QHash<QWidget*, int> minimumHeightBefore_;
};

}  // namespace stickslip::ui

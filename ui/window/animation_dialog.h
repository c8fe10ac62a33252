// AnimationDialog: File ▸ Export animation. The view (or the mechanism beside it), the target (a
// .gif file or a folder for PNG frames), frames per second, speed, length and size; values
// outside their ranges cannot be typed (the ranges of ui/output/animation.h), and OK stays disabled while
// the target cannot be written, with the reason shown.
#pragma once

#include "ui/output/animation.h"

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace stickslip::ui {

class AnimationDialog : public QDialog {
    Q_OBJECT
public:
    // `names`/`titles`: the views; `current` preselected (as itself and beside the mechanism).
    AnimationDialog(const QStringList& names, const QStringList& titles, const QString& current,
                    double runLength, QWidget* parent = nullptr);

    QString viewSpec() const;  // as --view: "phase-xv" or "mechanism+phase-xv"
    QString target() const;
    void setTarget(const QString& target);
    AnimationSettings settings() const;

private:
    void validate();

    QComboBox* view_ = nullptr;
    QLineEdit* target_ = nullptr;
    QSpinBox* fps_ = nullptr;
    QDoubleSpinBox* speed_ = nullptr;
    QDoubleSpinBox* duration_ = nullptr;
    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QLabel* problem_ = nullptr;
    QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace stickslip::ui

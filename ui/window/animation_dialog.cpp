#include "ui/window/animation_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include <algorithm>

namespace stickslip::ui {

AnimationDialog::AnimationDialog(const QStringList& names, const QStringList& titles, const QString& current,
                                 double runLength, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Export animation"));
    auto* form = new QFormLayout;
    view_ = new QComboBox(this);
    view_->setObjectName(QStringLiteral("animationView"));
    const int mech = names.indexOf(QStringLiteral("mechanism"));
    for (int i = 0; i < names.size(); ++i) {
        view_->addItem(titles.value(i), names[i]);
        if (mech >= 0 && names[i] != QLatin1String("mechanism") && names[i] != QLatin1String("loop"))
            view_->addItem(tr("Mechanism beside %1").arg(titles.value(i)), QStringLiteral("mechanism+") + names[i]);
    }
    const int pre = view_->findData(mech >= 0 && current != QLatin1String("mechanism")
                                        ? QStringLiteral("mechanism+") + current
                                        : current);
    if (pre >= 0) view_->setCurrentIndex(pre);
    form->addRow(tr("View"), view_);

    target_ = new QLineEdit(this);
    target_->setObjectName(QStringLiteral("animationTarget"));
    target_->setToolTip(tr("A .gif file, or a folder (new or empty) for numbered PNG frames"));
    auto* browse = new QPushButton(tr("Browse\u2026"), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getSaveFileName(this, tr("Export animation"), target(),
                                                       tr("Animated GIF (*.gif)"));
        if (!f.isEmpty()) setTarget(f);
    });
    auto* row = new QHBoxLayout;
    row->addWidget(target_, 1);
    row->addWidget(browse);
    form->addRow(tr("File or folder"), row);

    fps_ = new QSpinBox(this);
    fps_->setObjectName(QStringLiteral("animationFps"));
    fps_->setRange(1, AnimationSettings::maxFps);
    fps_->setValue(AnimationSettings{}.fps);
    fps_->setSuffix(tr(" frames/s"));
    form->addRow(tr("Frame rate"), fps_);
    speed_ = new QDoubleSpinBox(this);
    speed_->setObjectName(QStringLiteral("animationSpeed"));
    speed_->setRange(0.1, 10.0);
    speed_->setDecimals(2);
    speed_->setSingleStep(0.25);
    speed_->setValue(1.0);
    speed_->setSuffix(QStringLiteral("\u00d7"));
    speed_->setToolTip(tr("Run seconds per second of animation (1\u00d7 is real time)"));
    form->addRow(tr("Speed"), speed_);
    duration_ = new QDoubleSpinBox(this);
    duration_->setObjectName(QStringLiteral("animationDuration"));
    duration_->setDecimals(1);
    duration_->setRange(0.1, AnimationSettings::maxFrames / double(AnimationSettings::maxFps));
    duration_->setValue(std::clamp(runLength, 0.1, AnimationSettings::defaultMaxDuration));
    duration_->setSuffix(tr(" s"));
    form->addRow(tr("Length"), duration_);
    width_ = new QSpinBox(this);
    height_ = new QSpinBox(this);
    for (QSpinBox* s : {width_, height_}) {
        s->setRange(16, 4000);
        s->setSuffix(tr(" px"));
    }
    width_->setValue(AnimationSettings{}.size.width());
    height_->setValue(AnimationSettings{}.size.height());
    auto* size = new QHBoxLayout;
    size->addWidget(width_);
    size->addWidget(new QLabel(QStringLiteral("\u00d7"), this));
    size->addWidget(height_);
    form->addRow(tr("Size"), size);
    // More frames than the limit cannot be asked for: the length follows the frame rate.
    connect(fps_, &QSpinBox::valueChanged, this, [this](int fps) {
        duration_->setMaximum(AnimationSettings::maxFrames / double(fps));
        validate();
    });

    problem_ = new QLabel(this);
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color: #B03000"));
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(target_, &QLineEdit::textChanged, this, &AnimationDialog::validate);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(problem_);
    layout->addWidget(buttons_);
    validate();
}

QString AnimationDialog::viewSpec() const { return view_->currentData().toString(); }
QString AnimationDialog::target() const { return target_->text(); }
void AnimationDialog::setTarget(const QString& target) { target_->setText(target); }

AnimationSettings AnimationDialog::settings() const {
    AnimationSettings s;
    s.fps = fps_->value();
    s.speed = speed_->value();
    s.duration = duration_->value();
    s.size = QSize(width_->value(), height_->value());
    return s;
}

void AnimationDialog::validate() {
    QString problem;
    const bool ok = checkAnimationTarget(target(), &problem);
    problem_->setText(ok ? QString() : problem);
    problem_->setVisible(!ok);
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(ok);
}

}  // namespace stickslip::ui

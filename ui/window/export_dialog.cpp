#include "ui/window/export_dialog.h"

#include "ui/output/export.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace stickslip::ui {

ExportDialog::ExportDialog(const QStringList& viewNames, const QStringList& viewTitles,
                           const QString& current, QWidget* parent)
    : QDialog(parent), names_(viewNames) {
    setWindowTitle(tr("Export view"));
    setObjectName(QStringLiteral("exportDialog"));
    auto* form = new QFormLayout(this);

    view_ = new QComboBox(this);
    view_->setObjectName(QStringLiteral("export_view"));
    for (int i = 0; i < viewNames.size(); ++i)
        view_->addItem(i < viewTitles.size() ? viewTitles[i] : viewNames[i], viewNames[i]);
    view_->setCurrentIndex(std::max(0, int(viewNames.indexOf(current))));
    form->addRow(tr("&View"), view_);

    auto* fileRow = new QHBoxLayout;
    file_ = new QLineEdit(this);
    file_->setObjectName(QStringLiteral("export_file"));
    file_->setMinimumWidth(380);
    file_->setPlaceholderText(tr("figure.png, figure.svg or figure.pdf"));
    auto* browse = new QPushButton(tr("&Browse\u2026"), this);
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    fileRow->addWidget(file_, 1);
    fileRow->addWidget(browse);
    // A row of several widgets gets no buddy from the form: the label names its field, so that
    // the mnemonic works (Alt+F) and the "&" is not shown.
    auto* fileLabel = new QLabel(tr("&File"), this);
    fileLabel->setBuddy(file_);
    form->addRow(fileLabel, fileRow);

    auto* sizeRow = new QHBoxLayout;
    width_ = new QSpinBox(this);
    width_->setObjectName(QStringLiteral("export_width"));
    width_->setRange(16, 16000);
    width_->setValue(1600);
    width_->setSuffix(QStringLiteral(" px"));
    height_ = new QSpinBox(this);
    height_->setObjectName(QStringLiteral("export_height"));
    height_->setRange(16, 16000);
    height_->setValue(1000);
    height_->setSuffix(QStringLiteral(" px"));
    sizeRow->addWidget(width_);
    sizeRow->addWidget(new QLabel(QStringLiteral("\u00D7"), this));
    sizeRow->addWidget(height_);
    sizeRow->addStretch(1);
    auto* sizeLabel = new QLabel(tr("&Size"), this);
    sizeLabel->setBuddy(width_);
    form->addRow(sizeLabel, sizeRow);

    dpi_ = new QSpinBox(this);
    dpi_->setObjectName(QStringLiteral("export_dpi"));
    dpi_->setRange(24, 2400);
    dpi_->setValue(150);
    dpi_->setSuffix(QStringLiteral(" dpi"));
    form->addRow(tr("&Resolution"), dpi_);

    info_ = new QLabel(this);
    info_->setStyleSheet(QStringLiteral("color: #555555;"));
    form->addRow(QString(), info_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    form->addRow(buttons);

    connect(width_, qOverload<int>(&QSpinBox::valueChanged), this, &ExportDialog::updateInfo);
    connect(height_, qOverload<int>(&QSpinBox::valueChanged), this, &ExportDialog::updateInfo);
    connect(dpi_, qOverload<int>(&QSpinBox::valueChanged), this, &ExportDialog::updateInfo);
    updateInfo();
}

QString ExportDialog::viewName() const { return view_->currentData().toString(); }
QString ExportDialog::fileName() const { return file_->text().trimmed(); }
QSize ExportDialog::sizePx() const { return QSize(width_->value(), height_->value()); }
int ExportDialog::dpi() const { return dpi_->value(); }
void ExportDialog::setFileName(const QString& fileName) { file_->setText(fileName); }
void ExportDialog::setSizePx(QSize size) {
    width_->setValue(size.width());
    height_->setValue(size.height());
}
void ExportDialog::setDpi(int dpi) { dpi_->setValue(dpi); }

void ExportDialog::browse() {
    QString selected;
    QString start = fileName();
    if (start.isEmpty()) start = QDir::home().filePath(viewName() + QStringLiteral(".png"));
    const QString f = QFileDialog::getSaveFileName(this, tr("Export view"), start,
                                                   exportFileFilter(), &selected);
    if (f.isEmpty()) return;
    QString name = f;
    // Add the suffix of the chosen filter when the name has none.
    if (QFileInfo(name).suffix().isEmpty()) {
        const int star = selected.indexOf(QStringLiteral("*."));
        if (star >= 0) name += QLatin1Char('.') + selected.mid(star + 2, 3);
    }
    file_->setText(name);
}

void ExportDialog::updateInfo() {
    const double inchesW = double(width_->value()) / dpi_->value();
    const double inchesH = double(height_->value()) / dpi_->value();
    info_->setText(tr("SVG/PDF page: %1 \u00D7 %2 mm; text is sized for %3 dpi")
                       .arg(QString::number(inchesW * 25.4, 'f', 0),
                            QString::number(inchesH * 25.4, 'f', 0))
                       .arg(dpi_->value()));
}

void ExportDialog::accept() {
    const QString suffix = QFileInfo(fileName()).suffix().toLower();
    if (fileName().isEmpty() || !supportedExportSuffixes().contains(suffix)) {
        info_->setText(tr("<span style='color:#C00000'>Choose a file ending in .png, .svg or "
                          ".pdf.</span>"));
        return;
    }
    QDialog::accept();
}

}  // namespace stickslip::ui

// ExportDialog: the "Export view…" dialog of the main window: which view, file (PNG/SVG/PDF by
// suffix, with a file browser), size in pixels and resolution. The export itself is exportView().
#pragma once

#include <QDialog>
#include <QSize>
#include <QStringList>

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace stickslip::ui {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    // viewNames/viewTitles in the same order; `current` preselected.
    ExportDialog(const QStringList& viewNames, const QStringList& viewTitles, const QString& current,
                 QWidget* parent = nullptr);

    QString viewName() const;
    QString fileName() const;
    QSize sizePx() const;
    int dpi() const;

    void setFileName(const QString& fileName);
    void setSizePx(QSize size);
    void setDpi(int dpi);

    void accept() override;  // refuses an empty name or an unsupported suffix, with a message

private:
    void browse();
    void updateInfo();

    QStringList names_;
    QComboBox* view_ = nullptr;
    QLineEdit* file_ = nullptr;
    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QSpinBox* dpi_ = nullptr;
    QLabel* info_ = nullptr;
};

}  // namespace stickslip::ui

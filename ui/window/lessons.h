// Guided lessons (Help ▸ Lessons): each a preset, a question for the class, what to change, and
// the answer, which stays hidden until the teacher reveals it (predict, then reveal).
#pragma once

#include "core/parameters.h"

#include <QDialog>
#include <QString>

#include <optional>
#include <utility>
#include <vector>

class QLabel;
class QListWidget;
class QPushButton;

namespace stickslip::ui {

class ExplorerModel;

struct Lesson {
    QString title;
    QString question;  // asked before anything is changed
    QString change;    // what to change, and what to watch
    QString reveal;    // the answer, in the paper's terms
    QString preset;    // a core preset (core/presets.h), applied first
    // Then these, in order: the model's value keys (ExplorerModel::valueKeys()) ...
    std::vector<std::pair<QString, double>> values;
    // ... and choices.
    std::optional<Control> control;
    std::optional<SlipLaw> law;
    std::optional<Formulation> formulation;
};

const std::vector<Lesson>& lessons();

// Puts the lesson's starting point into the model (its preset, then its values). False, with
// *error set and the model as the failed step left it, when a step is refused.
bool applyLesson(ExplorerModel& model, const Lesson& lesson, QString* error = nullptr);

// The lessons: a list, the question and what to change, and the answer behind Reveal.
class LessonsDialog : public QDialog {
    Q_OBJECT
public:
    explicit LessonsDialog(ExplorerModel* model, QWidget* parent = nullptr);

    int currentLesson() const;
    void selectLesson(int index);  // shows its question, hides the answer
    bool revealed() const { return revealed_; }
    void setRevealed(bool on);     // the answer shown or hidden (the R key in the dialog)
    // Loads the selected lesson into the model (the Start button).
    bool startLesson(QString* error = nullptr);

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    void showLesson();

    ExplorerModel* model_ = nullptr;
    QListWidget* list_ = nullptr;
    QLabel* text_ = nullptr;
    QLabel* answer_ = nullptr;
    QPushButton* reveal_ = nullptr;
    bool revealed_ = false;
};

}  // namespace stickslip::ui

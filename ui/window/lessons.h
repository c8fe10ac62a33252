// Guided lessons (Help ▸ Lessons): each a preset, a question for the class, what to change, and
// the answer, which stays hidden until the teacher reveals it (predict, then reveal). A running
// lesson is a narrow panel docked beside the views (MainWindow::startLesson), so the class sees
// the views it is asked to watch and the question together.
#pragma once

#include "core/parameters.h"

#include <QFont>
#include <QList>
#include <QString>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QAbstractButton;
class QButtonGroup;
class QLabel;
class QPushButton;
class QScrollArea;

namespace stickslip::ui {

class ExplorerModel;

struct Lesson {
    QString title;     // plain text, numbered: "6. Reading the iteration map"
    // Rich text in the paper's typeset notation (K<sub>i</sub>, x<sub>i+1</sub>, S₁):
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

// The running lesson, narrow enough for a dock beside the views at 1280 x 720: the lessons by
// number (their titles as tooltips), the title, the question and what to change (wrapped, and
// scrolled when the answer is long), the answer behind Reveal, Previous / Next, Start again
// (the lesson's starting point once more) and End lesson. The buttons are large targets for a
// lectern. R reveals from anywhere in the window (MainWindow's action_reveal).
class LessonPanel : public QWidget {
    Q_OBJECT
public:
    explicit LessonPanel(ExplorerModel* model, QWidget* parent = nullptr);

    int currentLesson() const { return index_; }
    // Shows lesson `index` with its answer hidden and loads its starting point into the model.
    // False with *error when the index is out of range or the model refused a step.
    bool selectLesson(int index, QString* error = nullptr);
    // Loads the current lesson's starting point again (Start again).
    bool startLesson(QString* error = nullptr);
    bool revealed() const { return revealed_; }
    void setRevealed(bool on);
    // Presentation mode: the text as large as the presentation bar's.
    void setPresentationMode(bool on);
    bool presentationMode() const { return presentation_; }

signals:
    void lessonChanged(int index);
    void revealedChanged(bool revealed);
    // The model refused a step of the lesson's starting point (the model says why too).
    void lessonFailed(const QString& error);
    void endRequested();

private:
    void showLesson();
    void showAnswer();
    void applyFonts();

    ExplorerModel* model_ = nullptr;
    int index_ = -1;
    bool revealed_ = false;
    bool presentation_ = false;
    QFont baseFont_;
    QButtonGroup* picks_ = nullptr;
    QLabel* title_ = nullptr;
    QLabel* text_ = nullptr;
    QLabel* answer_ = nullptr;
    QScrollArea* scroll_ = nullptr;
    QPushButton* reveal_ = nullptr;
    QPushButton* previous_ = nullptr;
    QPushButton* next_ = nullptr;
};

}  // namespace stickslip::ui

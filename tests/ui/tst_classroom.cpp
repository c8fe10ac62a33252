// The classroom: the lessons' presets load and their answers stay hidden until revealed; a lesson
// runs in a dock beside the views (at 1280 x 720 too) that stays while it runs, and a plain R
// reveals its answer from anywhere but a field that takes typed text; the title names the session
// file and marks unsaved changes; a click on a view's tab makes it the current view; Home and the
// playback bar's button go to the start. Damaged session files of several kinds are refused with
// the current session kept. Presentation mode in
// the window: text and pens at least 1.6x, the panel reduced to a lesson's controls with large
// hit targets, all back on Esc. Sessions that survive: the autosave appears after a change, is
// offered back after a crash, is gone after a clean close; closing with unsaved changes asks, and
// Cancel keeps the window open; a damaged autosave is ignored with a message. The window's
// questions are answered by the test (MainWindow::setAsker), so no dialog blocks.
#include "tests/ui/classroom_tolerances.h"

#include "ui/model/autosave.h"
#include "ui/model/explorer_model.h"
#include "ui/window/lessons.h"
#include "ui/window/main_window.h"
#include "ui/model/playback_clock.h"
#include "ui/scene/reveal.h"
#include "ui/window/parameter_panel.h"
#include "ui/window/playback_bar.h"
#include "ui/persist/settings.h"
#include "ui/style/style.h"
#include "ui/views/frame/plot_view.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include "core/presets.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QSlider>
#include <QToolBar>
#include <QApplication>
#include <QFile>
#include <QJsonDocument>
#include <QKeyEvent>
#include <QLabel>
#include <QPen>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QTemporaryDir>
#include <QTabBar>
#include <QToolButton>
#include <QWindow>
#include <QDockWidget>
#include <QtTest>

#include <algorithm>

#include <memory>

using namespace stickslip;
using namespace stickslip::ui;
using T = stickslip::ui::testing::UiTolerances;

namespace {
// The pixel size of a font on the screen.
int pixels(const QFont& f) { return QFontInfo(f).pixelSize(); }

QwtPlotCurve* curveTitled(QwtPlot* plot, const QString& part) {
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text().contains(part)) return static_cast<QwtPlotCurve*>(item);
    return nullptr;
}

// What a view's text and pens measure: tick labels, axis title, title, legend curve pen.
struct Sizes {
    int tick = 0, axisTitle = 0, title = 0;
    double pen = 0;
};
Sizes sizesOf(View* v) {
    Sizes s;
    auto* pv = qobject_cast<PlotView*>(v);
    if (!pv) return s;
    QwtPlot* plot = pv->plot();
    s.tick = pixels(plot->axisWidget(QwtAxis::XBottom)->font());
    s.axisTitle = pixels(plot->axisTitle(QwtAxis::XBottom).font());
    s.title = pixels(plot->title().font());
    if (QwtPlotCurve* c = curveTitled(plot, QStringLiteral("E<sub>PD"))) s.pen = c->pen().widthF();
    return s;
}

// Counts the presses of one key that reach the watched widget.
class KeyCounter : public QObject {
public:
    KeyCounter(int key, int* count) : key_(key), count_(count) {}
    bool eventFilter(QObject*, QEvent* event) override {
        if (event->type() == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == key_) ++*count_;
        return false;
    }

private:
    int key_;
    int* count_;
};

// The window's questions answered by the test; every question asked is kept.
struct Answers {
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    QStringList asked;
    MainWindow::Asker asker() {
        return [this](const QString&, const QString& text, QMessageBox::StandardButtons) {
            asked << text;
            return answer;
        };
    }
};
}  // namespace

class TstClassroom : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    void lessonsLoad_data() {
        QTest::addColumn<int>("index");
        for (int i = 0; i < int(lessons().size()); ++i) QTest::newRow(qPrintable(lessons()[std::size_t(i)].title)) << i;
    }
    // Every lesson's preset exists and its values are accepted; the model then holds them.
    void lessonsLoad() {
        QFETCH(int, index);
        const Lesson& lesson = lessons()[std::size_t(index)];
        QVERIFY(!lesson.question.isEmpty() && !lesson.change.isEmpty() && !lesson.reveal.isEmpty());
        ExplorerModel model;
        model.setValue(QStringLiteral("Kp"), 7.0);  // something the lesson must replace
        QString error;
        QVERIFY2(applyLesson(model, lesson, &error), qPrintable(error));
        QCOMPARE(model.presetName(), lesson.preset);
        const Preset* preset = findPreset(lesson.preset.toStdString());
        QVERIFY(preset);
        const bool setsKp = std::any_of(lesson.values.begin(), lesson.values.end(),
                                        [](const auto& kv) { return kv.first == QStringLiteral("Kp"); });
        if (!setsKp) QCOMPARE(model.parameters().Kp, preset->parameters.Kp);
        QCOMPARE(model.parameters().formulation, lesson.formulation.value_or(preset->parameters.formulation));
        QCOMPARE(model.parameters().law, lesson.law.value_or(preset->parameters.law));
        QCOMPARE(model.parameters().control, lesson.control.value_or(preset->parameters.control));
        for (const auto& [key, value] : lesson.values) QCOMPARE(model.value(key), value);
        // The lesson's starting point computes.
        QVERIFY(model.computeNow());
    }
    void sevenLessons() { QCOMPARE(int(lessons().size()), 7); }

    // Predict, then reveal: the answer is not on screen until Reveal, and is hidden again for the
    // next lesson, which loads its starting point.
    void revealHidesAndShows() {
        ExplorerModel model;
        LessonPanel panel(&model);
        auto* answer = panel.findChild<QLabel*>(QStringLiteral("lessonAnswer"));
        auto* reveal = panel.findChild<QPushButton*>(QStringLiteral("lessonReveal"));
        QVERIFY(answer && reveal);
        const QString secret = lessons()[0].reveal.left(30);
        QVERIFY(!panel.revealed());
        QVERIFY2(!answer->text().contains(secret), "the answer must be hidden before Reveal");
        reveal->click();
        QVERIFY(panel.revealed());
        QVERIFY2(answer->text().contains(secret), "Reveal must show the answer");
        reveal->click();
        QVERIFY2(!panel.revealed() && !answer->text().contains(secret), "Reveal again hides it");
        panel.setRevealed(true);
        QVERIFY(panel.selectLesson(3));
        QVERIFY2(!panel.revealed(), "a new lesson starts with its answer hidden");
        QVERIFY(!answer->text().contains(lessons()[3].reveal.left(30)));
        QCOMPARE(model.presetName(), lessons()[3].preset);
        QVERIFY(!panel.selectLesson(int(lessons().size())));
        QCOMPARE(panel.currentLesson(), 3);
    }

    // The lessons' texts in the views' notation: subscripts typeset (K<sub>i</sub>, never a raw
    // "K_i" or "x_{i+1}"), and no ASCII stand-ins for symbols.
    void lessonTextsTypeset() {
        const QRegularExpression raw(QStringLiteral("[A-Za-z]_[A-Za-z0-9{]|->|<=|>=|\\+/-|\\bS[12]\\b"));
        for (const Lesson& l : lessons()) {
            for (const QString& text : {l.title, l.question, l.change, l.reveal}) {
                const QRegularExpressionMatch m = raw.match(text);
                QVERIFY2(!m.hasMatch(), qPrintable(QStringLiteral("%1: raw notation '%2' in: %3")
                                                       .arg(l.title, m.captured(), text)));
            }
            QVERIFY2(!l.title.contains(QLatin1Char('<')), qPrintable(l.title + QStringLiteral(": a title is plain text")));
        }
        QVERIFY(lessons()[5].question.contains(QStringLiteral("x<sub>i+1</sub>")));
    }

    // The lesson is a dock beside the views, not a window over them: at 1280 x 720 it is in
    // the parameters' column, the phase plane and the iteration map keep their width beside it,
    // every button and the text are inside the screen and the dock, the text wraps.
    void lessonDockBesideTheViews() {
        ExplorerModel model;
        MainWindow window(&model);
        window.resize(1280, 720);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QApplication::setActiveWindow(&window);
        QTRY_VERIFY(window.isVisible());
        QTest::qWait(50);  // the first layout pass
        const int xvWidth = window.dock(QStringLiteral("phase-xv"))->width();
        const int mapWidth = window.dock(QStringLiteral("iteration-map"))->width();
        QDockWidget* dock = window.lessonDock();
        QVERIFY(dock && dock->isHidden());
        QVERIFY(!window.lessonRunning());

        QTest::keyClick(&window, Qt::Key_F2);
        QVERIFY2(window.lessonRunning() && dock->isVisible(), "F2 opens the lesson's dock");
        QVERIFY(!dock->isFloating());
        QTest::qWait(50);  // the dock's sizes are set once the layout has it
        QCOMPARE(model.presetName(), lessons()[0].preset);
        QCOMPARE(dock->windowTitle(), QStringLiteral("Lesson 1 of 7"));
        const QRect windowRect = window.rect();
        auto rectIn = [&window](QWidget* w) { return QRect(w->mapTo(&window, QPoint(0, 0)), w->size()); };
        const QRect lessonRect = rectIn(dock);
        QVERIFY2(windowRect.contains(lessonRect), "the dock is inside the window");
        for (const char* name : {"phase-xv", "iteration-map"}) {
            QVERIFY2(window.isViewShown(QLatin1String(name)), name);
            const QRect r = rectIn(window.dock(QLatin1String(name)));
            QVERIFY2(!r.intersects(lessonRect),
                     qPrintable(QStringLiteral("the lesson covers %1").arg(QLatin1String(name))));
        }
        QVERIFY2(window.dock(QStringLiteral("phase-xv"))->width() >= xvWidth - 8 &&
                     window.dock(QStringLiteral("iteration-map"))->width() >= mapWidth - 8,
                 qPrintable(QStringLiteral("the views gave up room: %1 and %2 px, were %3 and %4")
                                .arg(window.dock(QStringLiteral("phase-xv"))->width())
                                .arg(window.dock(QStringLiteral("iteration-map"))->width())
                                .arg(xvWidth)
                                .arg(mapWidth)));
        QVERIFY2(window.parameterPanel()->isVisible(), "the parameters stay in sight below the lesson");
        // Every control of the lesson inside the dock, on screen, large enough to hit.
        LessonPanel* panel = window.lessonPanel();
        QStringList names{QStringLiteral("lessonReveal"), QStringLiteral("lessonPrevious"), QStringLiteral("lessonNext"),
                          QStringLiteral("lessonRestart"), QStringLiteral("lessonEnd")};
        for (int i = 1; i <= int(lessons().size()); ++i) names << QStringLiteral("lessonPick_%1").arg(i);
        for (const QString& name : names) {
            auto* w = panel->findChild<QAbstractButton*>(name);
            QVERIFY2(w && w->isVisible(), qPrintable(name));
            QVERIFY2(lessonRect.contains(rectIn(w)), qPrintable(name + QStringLiteral(" is cut by the dock")));
            QVERIFY2(w->fontMetrics().horizontalAdvance(w->text()) <= w->contentsRect().width(),
                     qPrintable(name + QStringLiteral(": its text is cut")));
        }
        auto* reveal = panel->findChild<QPushButton*>(QStringLiteral("lessonReveal"));
        QVERIFY(reveal->height() >= T::minHitTarget);
        // The text wraps to the dock's width: nothing runs off to the right.
        for (const char* name : {"lessonTitle", "lessonText", "lessonAnswer"}) {
            auto* label = panel->findChild<QLabel*>(QLatin1String(name));
            QVERIFY2(label && label->wordWrap(), name);
            QVERIFY2(rectIn(label).right() <= lessonRect.right(), name);
        }
        auto* scroll = panel->findChild<QScrollArea*>(QStringLiteral("lessonScroll"));
        QVERIFY(scroll && !scroll->horizontalScrollBar()->isVisible());
        // The longest title wraps rather than being cut.
        QVERIFY(panel->selectLesson(6));
        QTest::qWait(20);
        auto* title = panel->findChild<QLabel*>(QStringLiteral("lessonTitle"));
        QVERIFY(title->height() >= title->heightForWidth(title->width()));
        // The lesson's question in sight without scrolling.
        auto* text = panel->findChild<QLabel*>(QStringLiteral("lessonText"));
        QVERIFY2(scroll->viewport()->height() >= std::min(text->height(), 4 * text->fontMetrics().height()),
                 "the question is scrolled out of sight");
    }

    // R reveals the lesson's answer wherever the focus is (a slider of the parameter panel, the
    // lesson's own buttons, a view), but a field that takes typed text keeps the key: "r" types.
    void plainRRevealsExceptInTextFields() {
        ExplorerModel model;
        MainWindow window(&model);
        window.resize(1280, 720);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QApplication::setActiveWindow(&window);
        window.startLesson(1);
        LessonPanel* panel = window.lessonPanel();
        QVERIFY(!panel->revealed());
        QAction* reveal = window.action(QStringLiteral("action_reveal"));
        QVERIFY2(reveal->isEnabled(), "R works while a lesson runs, presentation mode or not");

        QSlider* slider = window.parameterPanel()->slider(QStringLiteral("Kp"));
        slider->setFocus();
        QVERIFY(slider->hasFocus());
        const int sliderValue = slider->value();
        QTest::keyClick(slider, Qt::Key_R);
        QVERIFY2(panel->revealed(), "R with the focus in a slider reveals");
        QVERIFY(reveal->isChecked());
        QCOMPARE(slider->value(), sliderValue);
        QTest::keyClick(slider, Qt::Key_R);
        QVERIFY2(!panel->revealed(), "R again hides");

        auto* pick = panel->findChild<QAbstractButton*>(QStringLiteral("lessonPick_3"));
        pick->setFocus();
        QVERIFY(pick->hasFocus());
        QTest::keyClick(pick, Qt::Key_R);
        QVERIFY2(panel->revealed(), "R with the focus in the lesson's list reveals");
        QCOMPARE(panel->currentLesson(), 1);
        QTest::keyClick(pick, Qt::Key_R);
        QVERIFY(!panel->revealed());
        View* map = window.view(QStringLiteral("iteration-map"));
        map->setFocus();
        QTest::keyClick(map, Qt::Key_R);
        QVERIFY2(panel->revealed(), "R with the focus in a view reveals");
        panel->setRevealed(false);

        // A number field: the key goes to the field, the answer stays hidden.
        QDoubleSpinBox* spin = window.parameterPanel()->spinBox(QStringLiteral("Kd"));
        spin->setFocus();
        QVERIFY(spin->hasFocus());
        int keysInField = 0;
        KeyCounter counter(Qt::Key_R, &keysInField);
        spin->installEventFilter(&counter);
        QTest::keyClick(spin, Qt::Key_R);
        spin->removeEventFilter(&counter);
        QVERIFY2(!panel->revealed(), "R in a number field must not reveal");
        QCOMPARE(keysInField, 1);
        // A text field: "r" types.
        auto* field = new QLineEdit(window.parameterPanel());
        field->show();
        field->setFocus();
        QVERIFY(field->hasFocus());
        QTest::keyClicks(field, QStringLiteral("run r"));
        QCOMPARE(field->text(), QStringLiteral("run r"));
        QVERIFY2(!panel->revealed(), "typing r into a text field must not reveal");
        delete field;

        // Without a lesson (and outside presentation mode) R does nothing.
        window.endLesson();
        QVERIFY(!reveal->isEnabled());
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_R);
        QVERIFY(!panel->revealed());
    }

    // The dock stays while the lesson runs: through parameter changes, the next lesson, the
    // presentation layout and mode (where R reveals the lesson and the views together), a reset
    // of the layout; End lesson and the dock's close button end it.
    void lessonDockStaysWhileTheLessonRuns() {
        ExplorerModel model;
        MainWindow window(&model);
        Answers answers;
        window.setAsker(answers.asker());
        window.resize(1280, 720);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QApplication::setActiveWindow(&window);
        window.startLesson(0);
        QDockWidget* dock = window.lessonDock();
        LessonPanel* panel = window.lessonPanel();
        QVERIFY(dock->isVisible());
        QVERIFY(model.setValue(QStringLiteral("Kd"), 12.0));
        QVERIFY(dock->isVisible());
        auto* next = panel->findChild<QPushButton*>(QStringLiteral("lessonNext"));
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(panel->currentLesson(), 1);
        QCOMPARE(model.presetName(), lessons()[1].preset);
        QCOMPARE(dock->windowTitle(), QStringLiteral("Lesson 2 of 7"));
        QVERIFY(dock->isVisible());
        auto* pick = panel->findChild<QAbstractButton*>(QStringLiteral("lessonPick_6"));
        QTest::mouseClick(pick, Qt::LeftButton);
        QCOMPARE(panel->currentLesson(), 5);
        QCOMPARE(model.presetName(), lessons()[5].preset);
        auto* previous = panel->findChild<QPushButton*>(QStringLiteral("lessonPrevious"));
        QTest::mouseClick(previous, Qt::LeftButton);
        QCOMPARE(panel->currentLesson(), 4);

        window.setPresentationLayout(true);
        QTest::qWait(20);
        QVERIFY2(dock->isVisible(), "the lesson stays in the presentation layout");
        window.setPresentationLayout(false);
        QTest::qWait(20);
        QVERIFY(dock->isVisible());
        window.restoreDefaultLayout();
        QTest::qWait(20);
        QVERIFY2(dock->isVisible(), "the lesson stays through Reset layout");
        window.maximiseView(QStringLiteral("time"));
        QTest::qWait(20);
        QVERIFY(dock->isVisible());
        window.maximiseView(QString());
        QTest::qWait(20);
        QVERIFY(dock->isVisible());

        // Presentation mode: the lesson stays, its text larger, and R reveals its answer and the
        // views' together.
        auto* lessonText = panel->findChild<QLabel*>(QStringLiteral("lessonText"));
        const int normalText = pixels(lessonText->font());
        window.setPresentationMode(true);
        QTest::qWait(20);
        QVERIFY(dock->isVisible());
        QVERIFY2(pixels(lessonText->font()) > normalText, "the lesson's text is larger in presentation mode");
        QVERIFY(!window.revealed() && !panel->revealed());
        QAction* reveal = window.action(QStringLiteral("action_reveal"));
        reveal->trigger();
        QVERIFY(window.revealed() && panel->revealed());
        QTest::mouseClick(next, Qt::LeftButton);
        QVERIFY2(!window.revealed() && !panel->revealed(), "the next question hides both answers");
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("lessonReveal")), Qt::LeftButton);
        QVERIFY2(window.revealed() && panel->revealed(), "the lesson's Reveal reveals the views too");
        window.setPresentationMode(false);
        QTest::qWait(20);
        QVERIFY2(dock->isVisible(), "the lesson stays after presentation mode");
        QCOMPARE(pixels(lessonText->font()), normalText);
        QVERIFY(reveal->isEnabled());

        // End lesson: the dock goes, R is off; F2 brings the lesson back where it was.
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("lessonEnd")), Qt::LeftButton);
        QVERIFY(!window.lessonRunning() && dock->isHidden());
        QVERIFY(!reveal->isEnabled());
        window.setPresentationLayout(true);
        window.setPresentationLayout(false);
        QTest::qWait(20);
        QVERIFY2(dock->isHidden(), "an ended lesson does not come back with a restored layout");
        QTest::keyClick(&window, Qt::Key_F2);
        QVERIFY(window.lessonRunning() && dock->isVisible());
        QCOMPARE(panel->currentLesson(), 5);
        // The dock's own close button ends the lesson too.
        auto* close = dock->findChild<QToolButton*>(QStringLiteral("button_close"));
        QVERIFY(close);
        QTest::mouseClick(close, Qt::LeftButton);
        QTRY_VERIFY(!window.lessonRunning());
        QVERIFY(dock->isHidden());
        // Help ▸ Lesson by title starts that lesson.
        QAction* seventh = window.action(QStringLiteral("action_lesson_7"));
        QVERIFY(seventh);
        QCOMPARE(seventh->text(), lessons()[6].title);
        seventh->trigger();
        QVERIFY(window.lessonRunning() && dock->isVisible());
        QCOMPARE(panel->currentLesson(), 6);
        // The menu's tooltip counts the lessons.
        QVERIFY2(window.action(QStringLiteral("action_lessons"))->toolTip().startsWith(
                     QStringLiteral("%1 short lessons").arg(int(lessons().size()))),
                 qPrintable(window.action(QStringLiteral("action_lessons"))->toolTip()));
    }

    // Presentation mode hides the orbit and the map's fixed point until revealed (R), and shows
    // them again when it is left (Esc).
    void presentationModeRevealHidesAndShows() {
        ExplorerModel model;
        QVERIFY(model.applyPreset(QStringLiteral("table4-b2")));
        model.setMapWanted(true);
        QVERIFY(model.computeNow());
        MainWindow window(&model);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto sceneOf = [&window](const char* name) {
            auto* v = qobject_cast<PlotView*>(window.view(QLatin1String(name)));
            return v ? v->scene() : ScenePtr();
        };
        QVERIFY(sceneOf("phase-xv") && !isConcealed(*sceneOf("phase-xv")));
        QVERIFY(window.revealed());

        window.setPresentationMode(true);
        QVERIFY(window.presentationMode() && window.presentationLayout());
        QVERIFY(!window.revealed());
        for (const char* name : {"phase-xv", "iteration-map"}) {
            const ScenePtr s = sceneOf(name);
            QVERIFY2(s && isConcealed(*s), qPrintable(QStringLiteral("%1 should hide the answer").arg(QLatin1String(name))));
        }
        QVERIFY2(sceneOf("iteration-map")->map && !sceneOf("iteration-map")->map->points.empty(),
                 "the map's points stay: the class predicts from them");
        QAction* reveal = window.action(QStringLiteral("action_reveal"));
        QVERIFY(reveal && reveal->isEnabled());
        QCOMPARE(reveal->shortcut(), QKeySequence(Qt::Key_R));
        reveal->trigger();
        QVERIFY(window.revealed());
        QVERIFY(sceneOf("phase-xv") == model.scene());
        QVERIFY(sceneOf("iteration-map")->map && !sceneOf("iteration-map")->map->fixedPoints.empty());
        reveal->trigger();
        QVERIFY2(isConcealed(*sceneOf("phase-xv")), "R again hides the answer");

        // Space plays and pauses the clock, Left and Right step it.
        QAction* play = window.action(QStringLiteral("action_presentationPlay"));
        QVERIFY(play && play->isEnabled());
        QCOMPARE(play->shortcut(), QKeySequence(Qt::Key_Space));
        const bool wasPlaying = model.playback()->playing();
        play->trigger();
        QVERIFY2(model.playback()->playing() != wasPlaying, "Space should start or stop the playback");
        play->trigger();
        QCOMPARE(model.playback()->playing(), wasPlaying);
        QCOMPARE(window.action(QStringLiteral("action_presentationForward"))->shortcut(), QKeySequence(Qt::Key_Right));
        QCOMPARE(window.action(QStringLiteral("action_presentationBack"))->shortcut(), QKeySequence(Qt::Key_Left));

        QAction* leave = window.action(QStringLiteral("action_leavePresentation"));
        QVERIFY(leave && leave->isEnabled());
        QCOMPARE(leave->shortcut(), QKeySequence(Qt::Key_Escape));
        leave->trigger();
        QVERIFY(!window.presentationMode() && !window.presentationLayout());
        QVERIFY(window.revealed() && !isConcealed(*sceneOf("phase-xv")));
        QVERIFY(!reveal->isEnabled());
        QVERIFY(!play->isEnabled());
    }

    // In the window's presentation mode text and pens are at least 1.6x their normal size at the
    // same window size, the panel shows only a lesson's controls, each at least 44 px high, the
    // lesson's buttons too; Esc brings everything back.
    void presentationModeScalesAndReduces() {
        ExplorerModel model;
        QVERIFY(model.computeNow());
        MainWindow window(&model);
        window.resize(1600, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const Sizes normal = sizesOf(window.view(QStringLiteral("phase-xv")));
        QVERIFY(normal.tick > 0 && normal.pen > 0);
        ParameterPanel* panel = window.parameterPanel();
        QVERIFY(panel->spinBox(QStringLiteral("m"))->isVisibleTo(panel));
        const int panelText = pixels(panel->spinBox(QStringLiteral("Kp"))->font());

        window.setPresentationMode(true);
        const Sizes big = sizesOf(window.view(QStringLiteral("phase-xv")));
        auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
        const std::pair<const char*, double> measured[] = {
            {"tick labels", ratio(big.tick, normal.tick)},
            {"axis title", ratio(big.axisTitle, normal.axisTitle)},
            {"equilibrium pen", ratio(big.pen, normal.pen)}};
        for (const auto& [what, r] : measured)
            QVERIFY2(r >= T::minPresentationScale,
                     qPrintable(QStringLiteral("%1: %2x the normal size, expected >= %3x")
                                    .arg(QLatin1String(what))
                                    .arg(r)
                                    .arg(T::minPresentationScale)));
        // The lesson's controls stay, large; the others are hidden.
        for (const QString& key : {QStringLiteral("Kp"), QStringLiteral("Ki"), QStringLiteral("Kd")}) {
            QDoubleSpinBox* spin = panel->spinBox(key);
            QVERIFY2(spin->isVisibleTo(panel), qPrintable(key + QStringLiteral(" stays in presentation mode")));
            QVERIFY2(spin->minimumHeight() >= T::minHitTarget && panel->slider(key)->minimumHeight() >= T::minHitTarget,
                     qPrintable(key + QStringLiteral(": expected controls at least 44 px high")));
        }
        QVERIFY(panel->lawCombo()->isVisibleTo(panel));
        QVERIFY(panel->lawCombo()->minimumHeight() >= T::minHitTarget);
        QVERIFY2(pixels(panel->spinBox(QStringLiteral("Kp"))->font()) > panelText, "the panel's text is larger");
        for (const QString& key : {QStringLiteral("m"), QStringLiteral("Fs"), QStringLiteral("alpha"), QStringLiteral("x0"),
                                   QStringLiteral("cobweb")})
            QVERIFY2(!panel->spinBox(key)->isVisibleTo(panel), qPrintable(key + QStringLiteral(" is hidden")));
        QVERIFY2(!panel->integratorCombo()->isVisibleTo(panel), "the integrator is hidden");
        auto* bar = window.findChild<QToolBar*>(QStringLiteral("toolbar_presentation"));
        QVERIFY(bar && bar->isVisible());
        int buttons = 0;
        for (QAction* a : bar->actions())
            if (QWidget* w = bar->widgetForAction(a)) {
                ++buttons;
                QVERIFY2(w->width() >= T::minHitTarget && w->height() >= T::minHitTarget,
                         qPrintable(QStringLiteral("%1: %2 x %3 px, expected >= 44").arg(a->text()).arg(w->width()).arg(w->height())));
            }
        QCOMPARE(buttons, 6);  // go to start, step back, play, step forward, reveal, leave
        // The painted views take the scale too (their text is sized at paint time).
        QCOMPARE(style::textScale(), style::presentationScale);

        // Esc: back to normal.
        QApplication::setActiveWindow(&window);
        QTest::keyClick(&window, Qt::Key_Escape);
        QVERIFY2(!window.presentationMode(), "Esc leaves presentation mode");
        const Sizes back = sizesOf(window.view(QStringLiteral("phase-xv")));
        QCOMPARE(back.tick, normal.tick);
        QCOMPARE(back.pen, normal.pen);
        QCOMPARE(style::textScale(), 1.0);
        QVERIFY(panel->spinBox(QStringLiteral("m"))->isVisibleTo(panel));
        QVERIFY(panel->integratorCombo()->isVisibleTo(panel));
        QVERIFY(panel->spinBox(QStringLiteral("Kp"))->minimumHeight() < T::minHitTarget);
        QCOMPARE(pixels(panel->spinBox(QStringLiteral("Kp"))->font()), panelText);
        QVERIFY(!bar->isVisible());
    }

    // The autosave appears a few seconds after a change, is offered back after a crash (a new
    // window with the file left behind), and is gone after a clean close.
    void autosaveSurvivesACrash() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave.json"));
        QFile::remove(file);
        ExplorerModel model;
        auto window = std::make_unique<MainWindow>(&model);
        window->useAutosave(file);
        QVERIFY(!window->hasUnsavedChanges());
        QVERIFY(model.setValue(QStringLiteral("Kp"), 7.5));
        QVERIFY(window->hasUnsavedChanges());
        QVERIFY2(!QFileInfo::exists(file), "not written at once: a burst of changes is one write");
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(file), Autosave::delayMs + 3000);
        // Back to the saved values: nothing unsaved, nothing to restore.
        QVERIFY(model.setValue(QStringLiteral("Kp"), ExplorerModel().value(QStringLiteral("Kp"))));
        QVERIFY(!window->hasUnsavedChanges());
        QVERIFY2(!QFileInfo::exists(file), "back at the baseline the autosave goes");
        QVERIFY(model.setValue(QStringLiteral("Kp"), 7.5));
        QVERIFY(window->autosave()->writeNow());
        // The crash: the window goes without closing.
        window.reset();
        QVERIFY(QFileInfo::exists(file));

        ExplorerModel fresh;
        QVERIFY(fresh.value(QStringLiteral("Kp")) != 7.5);
        MainWindow again(&fresh);
        again.useAutosave(file);
        Answers answers;
        answers.answer = QMessageBox::Yes;  // Restore
        again.setAsker(answers.asker());
        QVERIFY(again.offerRestore());
        QCOMPARE(answers.asked.size(), 1);
        QVERIFY2(answers.asked.first().startsWith(QStringLiteral("Restore unsaved work from")), qPrintable(answers.asked.first()));
        QCOMPARE(fresh.value(QStringLiteral("Kp")), 7.5);
        QVERIFY2(again.hasUnsavedChanges(), "restored work is still unsaved");
        // A clean close (Discard the unsaved work): the autosave is gone.
        answers.answer = QMessageBox::Discard;
        again.show();
        QVERIFY(again.close());
        QVERIFY2(!QFileInfo::exists(file), "a clean exit removes the autosave");
    }

    // Discard at the restore question removes the file; Cancel at the close question keeps the
    // window open; Save writes the session and closes.
    void closingAsks() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave2.json"));
        ExplorerModel model;
        MainWindow window(&model);
        window.useAutosave(file);
        Answers answers;
        window.setAsker(answers.asker());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // Nothing changed: closing asks nothing.
        QVERIFY(model.setValue(QStringLiteral("Ki"), 3.0));
        answers.answer = QMessageBox::Cancel;
        QVERIFY2(!window.close(), "Cancel keeps the window open");
        QVERIFY(window.isVisible());
        QCOMPARE(answers.asked.size(), 1);
        QVERIFY(answers.asked.first().contains(QStringLiteral("Save")));
        const QString saved = dir_.filePath(QStringLiteral("closing.json"));
        window.setSaveFileChooser([saved] { return saved; });
        answers.answer = QMessageBox::Save;
        QVERIFY(window.close());
        QVERIFY(QFileInfo::exists(saved));
        QCOMPARE(window.sessionFile(), saved);
        ExplorerModel check;
        QVERIFY(check.loadSession(saved, nullptr));
        QCOMPARE(check.value(QStringLiteral("Ki")), 3.0);

        // A window with no changes closes without a question.
        ExplorerModel quiet;
        MainWindow plain(&quiet);
        plain.useAutosave(dir_.filePath(QStringLiteral("data/autosave3.json")));
        Answers none;
        plain.setAsker(none.asker());
        plain.show();
        QVERIFY(plain.close());
        QVERIFY(none.asked.isEmpty());

        // Discard at the start: the autosave goes, the model is untouched.
        ExplorerModel other;
        other.setValue(QStringLiteral("Kd"), 4.0);
        QVERIFY(other.saveSession(file, nullptr));
        ExplorerModel start;
        MainWindow w(&start);
        w.useAutosave(file);
        Answers discard;
        discard.answer = QMessageBox::Discard;
        w.setAsker(discard.asker());
        QVERIFY(!w.offerRestore());
        QCOMPARE(discard.asked.size(), 1);
        QVERIFY(!QFileInfo::exists(file));
        QVERIFY(start.value(QStringLiteral("Kd")) != 4.0);
    }

    // Loading a session (File ▸ Load, Recent sessions) over unsaved work, restored or not, asks
    // first: Cancel keeps the work and its autosave; Discard loads; Save writes the work first.
    void loadingOverUnsavedWorkAsks() {
        const QString autosave = dir_.filePath(QStringLiteral("data/autosave-load.json"));
        const QString other = dir_.filePath(QStringLiteral("other-session.json"));
        ExplorerModel seed;
        QVERIFY(seed.setValue(QStringLiteral("Kp"), 12.0));
        QVERIFY(seed.saveSession(other, nullptr));

        ExplorerModel model;
        MainWindow window(&model);
        window.useAutosave(autosave);
        Answers answers;
        window.setAsker(answers.asker());
        QVERIFY(model.setValue(QStringLiteral("Kp"), 7.5));
        QVERIFY(window.autosave()->writeNow());
        QVERIFY(window.hasUnsavedChanges());

        answers.answer = QMessageBox::Cancel;
        QString error;
        QVERIFY2(!window.loadSessionFrom(other, &error, true), "Cancel loads nothing");
        QCOMPARE(answers.asked.size(), 1);
        QVERIFY2(answers.asked.first().contains(QStringLiteral("before loading other-session.json")),
                 qPrintable(answers.asked.first()));
        QCOMPARE(model.value(QStringLiteral("Kp")), 7.5);
        QVERIFY2(QFileInfo::exists(autosave), "the unsaved work keeps its autosave");

        answers.answer = QMessageBox::Discard;
        QVERIFY(window.loadSessionFrom(other, &error, true));
        QCOMPARE(answers.asked.size(), 2);
        QCOMPARE(model.value(QStringLiteral("Kp")), 12.0);

        // Nothing unsaved: no question.
        QVERIFY(window.loadSessionFrom(other, &error, true));
        QCOMPARE(answers.asked.size(), 2);
        // Not interactive (the command line, the tests): no question either.
        QVERIFY(model.setValue(QStringLiteral("Kp"), 9.0));
        QVERIFY(window.loadSessionFrom(other, &error, false));
        QCOMPARE(answers.asked.size(), 2);
    }

    // A session the model was loaded from before the window existed (--session) is the
    // window's session file: Save on close writes back to it without asking for a name.
    void adoptedSessionSavedInPlace() {
        const QString file = dir_.filePath(QStringLiteral("adopted.json"));
        ExplorerModel seed;
        QVERIFY(seed.setValue(QStringLiteral("Kp"), 12.0));
        QVERIFY(seed.saveSession(file, nullptr));
        ExplorerModel model;
        QVERIFY(model.loadSession(file, nullptr));
        MainWindow window(&model);
        window.useAutosave(dir_.filePath(QStringLiteral("data/autosave-adopted.json")));
        window.adoptSessionFile(file);
        QCOMPARE(window.sessionFile(), file);
        QVERIFY2(!window.hasUnsavedChanges(), "the adopted session is the saved state");
        Answers answers;
        window.setAsker(answers.asker());
        bool chooserAsked = false;
        window.setSaveFileChooser([&chooserAsked] { chooserAsked = true; return QString(); });
        window.show();
        QVERIFY(model.setValue(QStringLiteral("Kp"), 14.0));
        answers.answer = QMessageBox::Save;
        QVERIFY(window.close());
        QVERIFY2(!chooserAsked, "Save asked for a file name although the session came from a file");
        ExplorerModel check;
        QVERIFY(check.loadSession(file, nullptr));
        QCOMPARE(check.value(QStringLiteral("Kp")), 14.0);
    }

    // An autosave older than the session saved last is not offered: that session is newer work.
    void olderAutosaveNotOffered() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave-old.json"));
        const QString session = dir_.filePath(QStringLiteral("newer-session.json"));
        ExplorerModel other;
        QVERIFY(other.saveSession(file, nullptr));
        QVERIFY(other.saveSession(session, nullptr));
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.setFileTime(QDateTime::currentDateTime().addSecs(-3600), QFileDevice::FileModificationTime));
        }
        ExplorerSettings settings(dir_.filePath(QStringLiteral("older.ini")));
        settings.addRecentSession(session);
        ExplorerModel model;
        MainWindow window(&model);
        window.useSettings(&settings);
        window.useAutosave(file);
        Answers answers;
        answers.answer = QMessageBox::Yes;
        window.setAsker(answers.asker());
        QVERIFY(!window.offerRestore());
        QVERIFY2(answers.asked.isEmpty(), "no question for an autosave older than the last saved session");
    }

    // A damaged autosave is ignored with a message naming the problem, never a crash.
    void damagedAutosaveIgnored() {
        const QString file = dir_.filePath(QStringLiteral("data/autosave-damaged.json"));
        QDir().mkpath(QFileInfo(file).absolutePath());
        ExplorerModel other;
        const QByteArray good = QJsonDocument(other.toJson()).toJson();
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(good.left(good.size() / 3));  // cut short by the crash
        f.close();
        ExplorerModel model;
        const ModelSnapshot before = model.snapshot();
        MainWindow window(&model);
        window.useAutosave(file);
        Answers answers;
        answers.answer = QMessageBox::Yes;
        window.setAsker(answers.asker());
        QVERIFY(!window.offerRestore());
        QCOMPARE(answers.asked.size(), 2);  // the question, then the message
        QVERIFY2(answers.asked.last().contains(QStringLiteral("truncated")), qPrintable(answers.asked.last()));
        QVERIFY(model.snapshot() == before);
        QVERIFY2(!QFileInfo::exists(file), "the damaged autosave is not offered again");
    }

    // The theme remembered in the settings.
    void themeRemembered() {
        ExplorerSettings settings(dir_.filePath(QStringLiteral("theme.ini")));
        QCOMPARE(settings.theme(), ThemeName::Light);
        settings.setTheme(ThemeName::Projector);
        settings.sync();
        ExplorerSettings again(dir_.filePath(QStringLiteral("theme.ini")));
        QCOMPARE(again.theme(), ThemeName::Projector);
    }

    void damagedSessionKeepsCurrent_data() {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("expected");
        ExplorerModel other;
        other.setValue(QStringLiteral("Kp"), 12.0);
        const QByteArray good = QJsonDocument(other.toJson()).toJson();
        QTest::newRow("empty") << QByteArray() << QStringLiteral("empty");
        QTest::newRow("truncated") << good.left(good.size() / 2) << QStringLiteral("truncated");
        QTest::newRow("binary") << QByteArray("\x89PNG\r\n\x1a\n\0\0", 10) << QStringLiteral("not valid JSON");
        QTest::newRow("foreign") << QByteArray("{\"name\": \"x\", \"version\": \"1.0\"}")
                                 << QStringLiteral("not a stickslip-explorer session");
        QByteArray newer = good;
        newer.replace("\"version\": 1", "\"version\": 2");
        QTest::newRow("newer version") << newer << QStringLiteral("newer");
        QByteArray array = "[1, 2, 3]";
        QTest::newRow("array") << array << QStringLiteral("JSON object");
        QByteArray badKey = good;
        badKey.replace("\"Kp\"", "\"Kq\"");
        QTest::newRow("unknown key") << badKey << QStringLiteral("Kq");
    }
    void damagedSessionKeepsCurrent() {
        QFETCH(QByteArray, content);
        QFETCH(QString, expected);
        const QString file = dir_.filePath(QStringLiteral("damaged.json"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(content);
        f.close();
        ExplorerModel model;
        QVERIFY(model.applyPreset(QStringLiteral("table4-b1")));
        QVERIFY(model.setValue(QStringLiteral("Kd"), 8.0));
        const ModelSnapshot before = model.snapshot();
        QString error;
        QVERIFY2(!model.loadSession(file, &error), "a damaged session must be refused");
        QVERIFY2(error.contains(expected), qPrintable(QStringLiteral("expected '%1' in: %2").arg(expected, error)));
        QVERIFY2(error.contains(file), qPrintable(QStringLiteral("the message should name the file: ") + error));
        QVERIFY2(model.snapshot() == before, "the current session must be kept");
    }

    // The title names the session file and marks unsaved changes as desktop programs do
    // ("a.json* — …"): unsaved relative to the last save or load, not "differs from the preset".
    void titleNamesTheSessionAndMarksUnsavedChanges() {
        ExplorerModel model;
        MainWindow window(&model);
        window.useAutosave(dir_.filePath(QStringLiteral("data/autosave-title.json")));
        Answers answers;
        answers.answer = QMessageBox::Discard;
        window.setAsker(answers.asker());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto shown = [&window] { return window.windowHandle()->title(); };
        QVERIFY2(!shown().contains(QLatin1Char('*')), qPrintable(shown()));
        QVERIFY2(shown().contains(QStringLiteral("table2")), qPrintable(shown()));
        QVERIFY(!shown().contains(QStringLiteral("(modified)")));

        QVERIFY(model.setValue(QStringLiteral("Kp"), 11.0));
        QVERIFY(window.isWindowModified());
        QVERIFY2(shown().startsWith(QStringLiteral("preset table2* \u2014 ")), qPrintable(shown()));
        QVERIFY2(!shown().contains(QStringLiteral("(modified)")), "\"modified\" in the title reads as unsaved");

        const QString file = dir_.filePath(QStringLiteral("lecture.json"));
        QVERIFY(window.saveSessionTo(file, nullptr));
        QCOMPARE(shown(), QStringLiteral("lecture.json \u2014 preset table2 \u2014 Stick-slip explorer"));
        QVERIFY(!window.isWindowModified());
        QVERIFY(model.setValue(QStringLiteral("Kp"), 12.0));
        QCOMPARE(shown(), QStringLiteral("lecture.json* \u2014 preset table2 \u2014 Stick-slip explorer"));
        // Back to the saved value: nothing unsaved.
        QVERIFY(model.setValue(QStringLiteral("Kp"), 11.0));
        QVERIFY2(!shown().contains(QLatin1Char('*')), qPrintable(shown()));
        // A launched trajectory is unsaved work too.
        model.launch(State(0.0, 0.3, 0.0));
        QVERIFY2(shown().startsWith(QStringLiteral("lecture.json*")), qPrintable(shown()));

        // Another session opened: its name, nothing unsaved.
        ExplorerModel seed;
        QVERIFY(seed.applyPreset(QStringLiteral("fig4-pd")));
        const QString other = dir_.filePath(QStringLiteral("pd-demo.json"));
        QVERIFY(seed.saveSession(other, nullptr));
        QVERIFY(window.loadSessionFrom(other, nullptr, true));
        QVERIFY2(shown().startsWith(QStringLiteral("pd-demo.json \u2014 ")), qPrintable(shown()));
        QVERIFY(!window.isWindowModified());
    }

    // A click on a view's tab in a tab group makes that view the current one (Export and Copy
    // act on it; the status bar says so), also on the tab already in front.
    void tabClickMakesTheViewCurrent() {
        ExplorerModel model;
        MainWindow window(&model);
        window.resize(1280, 720);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTest::qWait(50);
        QCOMPARE(window.currentView()->viewName(), QStringLiteral("phase-xv"));
        auto* status = window.findChild<QLabel*>(QStringLiteral("status_current"));
        QVERIFY(status);
        auto clickTab = [&window](const QString& title) {
            for (QTabBar* bar : window.findChildren<QTabBar*>()) {
                if (!bar->isVisible()) continue;
                for (int i = 0; i < bar->count(); ++i)
                    if (bar->tabText(i).endsWith(title)) {
                        QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
                        return true;
                    }
            }
            return false;
        };
        const QString timeTitle = window.view(QStringLiteral("time"))->viewTitle();
        QVERIFY2(clickTab(timeTitle), "no tab of the time series");
        QCOMPARE(window.currentView()->viewName(), QStringLiteral("time"));
        QVERIFY2(window.isViewShown(QStringLiteral("time")), "the click brings the tab to the front");
        QVERIFY2(status->text().contains(timeTitle), qPrintable(status->text()));
        // The tab already in front of the other group.
        const QString mapTitle = window.view(QStringLiteral("iteration-map"))->viewTitle();
        QVERIFY2(clickTab(mapTitle), "no tab of the iteration map");
        QCOMPARE(window.currentView()->viewName(), QStringLiteral("iteration-map"));
        QVERIFY2(status->text().contains(mapTitle), qPrintable(status->text()));
    }

    // Go to start: the bar's button and Home put the playback at the start of the run; a field
    // that takes typed text and the 3-D view keep Home for themselves.
    void goToStart() {
        ExplorerModel model;
        QVERIFY(model.computeNow());
        MainWindow window(&model);
        window.resize(1280, 720);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QApplication::setActiveWindow(&window);
        PlaybackClock* clock = model.playback();
        QVERIFY(clock->end() > clock->start());
        const double middle = 0.5 * (clock->start() + clock->end());
        QAction* start = window.playbackBar()->goToStartAction();
        QVERIFY(start);
        QCOMPARE(start->shortcut(), QKeySequence(Qt::Key_Home));
        QVERIFY(!start->toolTip().isEmpty());
        QWidget* button = window.playbackBar()->widgetForAction(start);
        QVERIFY(button && button->isVisible());
        QVERIFY(clock->setTime(middle));
        QTest::mouseClick(button, Qt::LeftButton);
        QCOMPARE(clock->time(), clock->start());

        // Home with the focus in a slider of the panel.
        QVERIFY(clock->setTime(middle));
        QSlider* slider = window.parameterPanel()->slider(QStringLiteral("Kp"));
        slider->setFocus();
        const int sliderValue = slider->value();
        QTest::keyClick(slider, Qt::Key_Home);
        QCOMPARE(clock->time(), clock->start());
        QCOMPARE(slider->value(), sliderValue);
        // Playing goes on from the start.
        QVERIFY(clock->setTime(middle));
        clock->play();
        QTest::keyClick(slider, Qt::Key_Home);
        QVERIFY(clock->time() < middle);
        QVERIFY(clock->playing());
        clock->pause();

        // A number field: Home moves its cursor, the playback stays.
        QVERIFY(clock->setTime(middle));
        QDoubleSpinBox* spin = window.parameterPanel()->spinBox(QStringLiteral("Kd"));
        spin->setFocus();
        QTest::keyClick(spin, Qt::Key_End);
        QTest::keyClick(spin, Qt::Key_Home);
        QCOMPARE(clock->time(), middle);
        // The 3-D view: Home is its default camera.
        window.dock(QStringLiteral("phase-3d"))->raise();
        View* p3d = window.view(QStringLiteral("phase-3d"));
        p3d->setFocus();
        QTest::keyClick(p3d, Qt::Key_Home);
        QCOMPARE(clock->time(), middle);
    }

    // Saved and opened: the same parameters, options, initial state, launched states.
    void sessionRoundTrip() {
        ExplorerModel a;
        QVERIFY(a.applyPreset(QStringLiteral("table5-b1-v0.10")));
        QVERIFY(a.setValue(QStringLiteral("x0"), 0.25));
        a.launch(State(0.0, -0.3, 0.0));
        const QString file = dir_.filePath(QStringLiteral("round.json"));
        QString error;
        QVERIFY2(a.saveSession(file, &error), qPrintable(error));
        ExplorerModel b;
        QVERIFY2(b.loadSession(file, &error), qPrintable(error));
        QVERIFY2(b.snapshot() == a.snapshot(), "expected the same state back from the session");
    }
};

QTEST_MAIN(TstClassroom)
#include "tst_classroom.moc"

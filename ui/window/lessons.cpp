// ui/window/lessons.h: seven short lessons on the paper's claims, and the panel that runs one.
#include "ui/window/lessons.h"

#include "ui/model/explorer_model.h"

#include <algorithm>

#include <QButtonGroup>
#include <QCoreApplication>
#include <QEvent>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

namespace stickslip::ui {

// The texts are rich text in the notation of the views: K<sub>i</sub>, F<sub>s</sub>,
// x<sub>i+1</sub>, E<sub>PD</sub>; a literal < or > is &lt; or &gt;. The titles are plain text
// (tooltips and menus), with Unicode subscripts where they need one.
const std::vector<Lesson>& lessons() {
    static const std::vector<Lesson> all = [] {
        std::vector<Lesson> v;
        {
            Lesson l;
            l.title = QStringLiteral("1. Settle or hunt: PD against PID");
            l.preset = QStringLiteral("table2");
            l.control = Control::PD;
            l.values = {{QStringLiteral("x0"), 1.0}};
            l.question = QStringLiteral(
                "PD control with stiction (Table 2), started at x = 1 m. Does the block come to rest at the "
                "target x = 0? And with PID control?");
            l.change = QStringLiteral("Watch the phase plane (x, v); then set <i>control</i> to PID.");
            l.reveal = QStringLiteral(
                "PD stops wherever it first sticks inside E<sub>PD</sub> = {v = 0, |x| \u2264 "
                "F<sub>s</sub>/K<sub>p</sub>} (eq. 8), here anywhere within 0.4 m of the target: it "
                "settles, off target. PID's integral term pushes it on, and with stiction it never "
                "settles: it hunts in a limit cycle around x = 0.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("2. The integral term winds up while stuck");
            l.preset = QStringLiteral("fig6-pid");
            l.question = QStringLiteral(
                "The block sticks at some x \u2260 0. While it does not move, does the control "
                "force u stay the same?");
            l.change = QStringLiteral(
                "Watch y and u in the time series and the (y, x) plane; then double K<sub>i</sub>.");
            l.reveal = QStringLiteral(
                "No: y = \u222Bx dt keeps growing while x \u2260 0, so |u| = |K<sub>i</sub> y + "
                "K<sub>p</sub> x| climbs until it reaches F<sub>s</sub> at the edge of the sticking "
                "band S (eq. 10). Then the block breaks free, with the wound-up force behind it, and "
                "jumps past the target.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("3. Coulomb against stiction: the set U decides");
            l.preset = QStringLiteral("table4-b0");
            l.question = QStringLiteral(
                "Stiction (F<sub>k</sub> &lt; F<sub>s</sub>) hunts. Would plain Coulomb friction "
                "(F<sub>k</sub> = F<sub>s</sub>) hunt too?");
            l.change = QStringLiteral(
                "Set the <i>slip law</i> to Coulomb; look at the friction law and the iteration map.");
            l.reveal = QStringLiteral(
                "Stiction is in the set U of eq. (11): the friction drops below F<sub>s</sub> as soon "
                "as the block slips, so it overshoots and sticks again on the other side: a limit "
                "cycle (Table 4). Coulomb friction is not in U (Table 1): the paper finds no limit "
                "cycle (Table 3); the ideal model settles, and the Karnopp band keeps only a tiny "
                "cycle of its own.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("4. Damping shrinks the cycle");
            l.preset = QStringLiteral("table4-b0");
            l.question = QStringLiteral(
                "Viscous damping b dissipates energy. Does adding it stop the hunting?");
            l.change = QStringLiteral(
                "Raise b from 0 to 1 and then 2 N\u00B7s/m; read the fixed point on the map.");
            l.reveal = QStringLiteral(
                "It shrinks the cycle but does not remove it: the fixed point falls from about "
                "0.22 m (b = 0) to 0.17 m (b = 1) and 0.14 m (b = 2), as in Table 4. Stiction stays "
                "in U for every b.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("5. The band \u03B1 and the ideal model");
            l.preset = QStringLiteral("table4-b2");
            l.question = QStringLiteral(
                "The paper treats |v| \u2264 \u03B1 = 0.001 m/s as stuck (Karnopp's band). Is such a "
                "small band harmless for the size of the cycle?");
            l.change = QStringLiteral(
                "Set <i>zero velocity</i> to ideal stick-slip; or make \u03B1 ten times smaller.");
            l.reveal = QStringLiteral(
                "Not quite: inside the band the block creeps at up to \u03B1, so the Karnopp cycles are "
                "larger. The ideal model (\u03B1 \u2192 0) gives a cycle about a tenth smaller for "
                "stiction with b = 2; both are right answers to different models.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("6. Reading the iteration map");
            l.preset = QStringLiteral("table5-b0-v0.10");
            l.question = QStringLiteral(
                "Each stick at x<sub>i</sub> &gt; 0 in S\u2081 leads to the next one at "
                "x<sub>i+1</sub>. Where will the sticks settle, and will a start near that point "
                "stay near it?");
            l.change = QStringLiteral(
                "Open the iteration map; move the cobweb start x<sub>0</sub> below and above the "
                "crossing of the diagonal.");
            l.reveal = QStringLiteral(
                "Where the map crosses the diagonal x<sub>i+1</sub> = x<sub>i</sub>, about x* = 0.34 m "
                "(Table 5): the fixed point, the amplitude of the limit cycle. Its slope there is "
                "below 1, so the cobweb converges to it from either side: the cycle is stable.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("7. Up and down in K\u209A: do cycles coexist?");
            l.preset = QStringLiteral("table4-b0");
            l.formulation = Formulation::Ideal;
            l.values = {{QStringLiteral("Kp"), 12.0}};
            l.question = QStringLiteral(
                "Raise K<sub>p</sub> step by step from 12 to 40 N/m, then lower it again to 12. Does "
                "the block start hunting at one K<sub>p</sub> on the way up and stop at another on "
                "the way down (hysteresis)? What would the iteration map need for that?");
            l.change = QStringLiteral(
                "Step K<sub>p</sub> up by 4 at a time and read the analysis panel (its attractors, "
                "whatever the start) and the iteration map; then step back down. Open the gain "
                "atlas: look for dotted (multistable) cells and magenta fold lines.");
            l.reveal = QStringLiteral(
                "Not here: the answers are the same both ways. At every K<sub>p</sub> the map has one "
                "fixed point, a stable cycle, and every start ends on it: x* = 0.113 m at "
                "K<sub>p</sub> = 12, 0.070 m at 16, 0.053 m at 20, 0.038 m at 28 and 0.027 m at "
                "40 N/m (ideal stiction, b = 0). Hysteresis needs two attractors at the same "
                "K<sub>p</sub>: a stable cycle beside rest or another cycle, with an unstable cycle "
                "between them as the basin boundary. Where such a pair is born or destroyed (a fold: "
                "the number of fixed points changes) hunting starts on the way up at one "
                "K<sub>p</sub> and stops on the way down at another, because the motion stays on the "
                "attractor it is on until that attractor vanishes. The atlas dots multistable cells "
                "and draws folds in magenta; over K<sub>p</sub> 1\u201340 \u00D7 K<sub>i</sub> "
                "10\u2013400 with the paper's stiction law (b = 0, 1, 2) none of its cells is "
                "multistable, so this servo has no such memory.");
            v.push_back(l);
        }
        return v;
    }();
    return all;
}

bool applyLesson(ExplorerModel& model, const Lesson& lesson, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (!model.applyPreset(lesson.preset)) return fail(QStringLiteral("unknown preset %1").arg(lesson.preset));
    if (lesson.control && !model.setControl(*lesson.control)) return fail(QStringLiteral("control refused"));
    if (lesson.law && !model.setLaw(*lesson.law)) return fail(QStringLiteral("slip law refused"));
    if (lesson.formulation && !model.setFormulation(*lesson.formulation))
        return fail(QStringLiteral("formulation refused"));
    for (const auto& [key, value] : lesson.values)
        if (!model.setValue(key, value)) return fail(QStringLiteral("%1 = %2 refused").arg(key).arg(value));
    return true;
}

namespace {

// The smallest side of the panel's main buttons, in pixels (a lectern, a touch screen).
constexpr int hitTarget = 44;

}  // namespace

LessonPanel::LessonPanel(ExplorerModel* model, QWidget* parent) : QWidget(parent), model_(model) {
    setObjectName(QStringLiteral("lessonPanel"));
    baseFont_ = font();

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 6, 8, 8);
    layout->setSpacing(6);

    // The lessons by number: one click to another; the title is the tooltip and the heading.
    auto* pickRow = new QHBoxLayout;
    pickRow->setSpacing(3);
    picks_ = new QButtonGroup(this);
    picks_->setExclusive(true);
    for (int i = 0; i < int(lessons().size()); ++i) {
        auto* b = new QToolButton(this);
        b->setObjectName(QStringLiteral("lessonPick_%1").arg(i + 1));
        b->setText(QString::number(i + 1));
        b->setCheckable(true);
        b->setToolTip(lessons()[std::size_t(i)].title);
        b->setMinimumSize(30, hitTarget - 4);
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        picks_->addButton(b, i);
        pickRow->addWidget(b);
    }
    layout->addLayout(pickRow);

    title_ = new QLabel(this);
    title_->setObjectName(QStringLiteral("lessonTitle"));
    title_->setWordWrap(true);
    title_->setTextFormat(Qt::PlainText);
    layout->addWidget(title_);

    // The question, what to change and the answer: wrapped to the panel's width, scrolled when
    // a long answer is more than the height.
    auto* body = new QWidget;
    body->setObjectName(QStringLiteral("lessonBody"));
    auto* bodyLayout = new QVBoxLayout(body);
    bodyLayout->setContentsMargins(0, 0, 4, 0);
    text_ = new QLabel(body);
    text_->setObjectName(QStringLiteral("lessonText"));
    text_->setWordWrap(true);
    text_->setTextFormat(Qt::RichText);
    text_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    answer_ = new QLabel(body);
    answer_->setObjectName(QStringLiteral("lessonAnswer"));
    answer_->setWordWrap(true);
    answer_->setTextFormat(Qt::RichText);
    answer_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    answer_->setFrameShape(QFrame::StyledPanel);
    answer_->setMargin(6);
    bodyLayout->addWidget(text_);
    bodyLayout->addWidget(answer_);
    bodyLayout->addStretch(1);
    scroll_ = new QScrollArea(this);
    scroll_->setObjectName(QStringLiteral("lessonScroll"));
    scroll_->setWidget(body);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll_->setFocusPolicy(Qt::NoFocus);
    layout->addWidget(scroll_, 1);

    // Reveal, and the lesson before and after, in one row of large buttons.
    auto* steps = new QHBoxLayout;
    steps->setSpacing(4);
    reveal_ = new QPushButton(this);
    reveal_->setObjectName(QStringLiteral("lessonReveal"));
    reveal_->setCheckable(true);
    reveal_->setToolTip(tr("Show the answer once the class has predicted; again to hide it (R)"));
    previous_ = new QPushButton(QStringLiteral("\u25C0"), this);
    previous_->setObjectName(QStringLiteral("lessonPrevious"));
    previous_->setToolTip(tr("The lesson before, from its starting point"));
    next_ = new QPushButton(QStringLiteral("\u25B6"), this);
    next_->setObjectName(QStringLiteral("lessonNext"));
    next_->setToolTip(tr("The next lesson, from its starting point"));
    reveal_->setMinimumHeight(hitTarget);
    for (QPushButton* b : {previous_, next_}) b->setFixedSize(hitTarget, hitTarget);
    steps->addWidget(reveal_, 1);
    steps->addWidget(previous_);
    steps->addWidget(next_);
    layout->addLayout(steps);

    auto* ends = new QHBoxLayout;
    ends->setSpacing(4);
    auto* restart = new QPushButton(tr("Start again"), this);
    restart->setObjectName(QStringLiteral("lessonRestart"));
    restart->setToolTip(tr("Load the lesson's starting point again: its preset and values"));
    auto* end = new QPushButton(tr("End lesson"), this);
    end->setObjectName(QStringLiteral("lessonEnd"));
    end->setToolTip(tr("Close the lesson; Help \u25B8 Lessons (F2) opens it again"));
    ends->addWidget(restart);
    ends->addWidget(end);
    layout->addLayout(ends);

    // Any report of a refused step goes to the window (lessonFailed).
    auto go = [this](int index) {
        QString error;
        if (!selectLesson(index, &error)) emit lessonFailed(error);
    };
    connect(picks_, &QButtonGroup::idClicked, this, go);
    connect(previous_, &QPushButton::clicked, this, [this, go] { go(index_ - 1); });
    connect(next_, &QPushButton::clicked, this, [this, go] { go(index_ + 1); });
    connect(restart, &QPushButton::clicked, this, [this] {
        QString error;
        if (!startLesson(&error)) emit lessonFailed(error);
    });
    connect(end, &QPushButton::clicked, this, &LessonPanel::endRequested);
    connect(reveal_, &QPushButton::toggled, this, [this](bool on) { setRevealed(on); });

    // Narrow: the picture gets the room. Wide enough for the row of numbers and the buttons.
    setMinimumWidth(260);
    applyFonts();
    index_ = 0;
    showLesson();
}

void LessonPanel::setPresentationMode(bool on) {
    if (on == presentation_) return;
    presentation_ = on;
    applyFonts();
}

void LessonPanel::applyFonts() {
    // A little larger than the panels' text, read from the back of the room; in presentation
    // mode as large as the presentation bar's.
    QFont f = baseFont_;
    f.setPointSizeF(baseFont_.pointSizeF() * (presentation_ ? 1.4 : 1.1));
    setFont(f);
    QFont heading = f;
    heading.setBold(true);
    title_->setFont(heading);
}

bool LessonPanel::selectLesson(int index, QString* error) {
    if (index < 0 || index >= int(lessons().size())) {
        if (error) *error = tr("there is no lesson %1").arg(index + 1);
        return false;
    }
    const bool changed = index != index_;
    index_ = index;
    showLesson();
    if (changed) emit lessonChanged(index_);
    return startLesson(error);
}

bool LessonPanel::startLesson(QString* error) {
    if (!model_ || index_ < 0 || index_ >= int(lessons().size())) {
        if (error) *error = tr("no lesson to start");
        return false;
    }
    return applyLesson(*model_, lessons()[std::size_t(index_)], error);
}

void LessonPanel::showLesson() {
    const Lesson& l = lessons()[std::size_t(index_)];
    if (QAbstractButton* b = picks_->button(index_)) {
        const QSignalBlocker block(picks_);
        b->setChecked(true);
    }
    title_->setText(l.title);
    // Paragraphs a line apart would cost the narrow panel a line each.
    text_->setText(tr("<p style='margin-top:0; margin-bottom:6px'><b>Ask the class:</b> %1</p>"
                      "<p style='margin:0'><b>Then change:</b> %2</p>")
                       .arg(l.question, l.change));
    previous_->setEnabled(index_ > 0);
    next_->setEnabled(index_ + 1 < int(lessons().size()));
    // A new question: the class predicts again.
    const bool was = revealed_;
    revealed_ = false;
    showAnswer();
    if (was) emit revealedChanged(false);
}

void LessonPanel::setRevealed(bool on) {
    if (on == revealed_) return;
    revealed_ = on;
    showAnswer();
    emit revealedChanged(on);
}

void LessonPanel::showAnswer() {
    answer_->setText(revealed_ ? tr("<b>Answer:</b> %1").arg(lessons()[std::size_t(index_)].reveal)
                               : tr("<i>Let the class predict first; then Reveal (R).</i>"));
    const QSignalBlocker block(reveal_);
    reveal_->setChecked(revealed_);
    reveal_->setText(revealed_ ? tr("Hide the answer (R)") : tr("Reveal the answer (R)"));
    if (!revealed_) return;
    // The answer's first line at the top: the labels' new heights laid out now, then the scroll
    // area's range from them.
    scroll_->widget()->layout()->activate();
    QEvent relayout(QEvent::LayoutRequest);
    QCoreApplication::sendEvent(scroll_, &relayout);
    scroll_->verticalScrollBar()->setValue(answer_->geometry().top());
}

}  // namespace stickslip::ui

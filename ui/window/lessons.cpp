// ui/window/lessons.h: seven short lessons on the paper's claims, and their dialog.
#include "ui/window/lessons.h"

#include "ui/model/explorer_model.h"

#include <algorithm>

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace stickslip::ui {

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
            l.change = QStringLiteral("Watch the phase plane (x, v); then set Control to PID.");
            l.reveal = QStringLiteral(
                "PD stops wherever it first sticks inside E_PD = {v = 0, |x| \u2264 F_s/K_p} (eq. 8), "
                "here anywhere within 0.4 m of the target: it settles, off target. PID's integral term "
                "pushes it on, and with stiction it never settles: it hunts in a limit cycle around "
                "x = 0.");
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
                "Watch y and u in the time series and the (y, x) plane; then double K_i.");
            l.reveal = QStringLiteral(
                "No: y = \u222B x dt keeps growing while x \u2260 0, so |u| = |K_i y + K_p x| climbs "
                "until it reaches F_s at the edge of the sticking band S (eq. 10). Then the block "
                "breaks free, with the wound-up force behind it, and jumps past the target.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("3. Coulomb against stiction: the set U decides");
            l.preset = QStringLiteral("table4-b0");
            l.question = QStringLiteral(
                "Stiction (F_k < F_s) hunts. Would plain Coulomb friction (F_k = F_s) hunt too?");
            l.change = QStringLiteral("Set the slip law to Coulomb; look at the friction law and the iteration map.");
            l.reveal = QStringLiteral(
                "Stiction is in the set U of eq. (11): the friction drops below F_s as soon as the "
                "block slips, so it overshoots and sticks again on the other side: a limit cycle "
                "(Table 4). Coulomb friction is not in U (Table 1): the paper finds no limit cycle "
                "(Table 3); the ideal model settles, and the Karnopp band keeps only a tiny cycle "
                "of its own.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("4. Damping shrinks the cycle");
            l.preset = QStringLiteral("table4-b0");
            l.question = QStringLiteral(
                "Viscous damping b dissipates energy. Does adding it stop the hunting?");
            l.change = QStringLiteral("Raise b from 0 to 1 and then 2 N s/m; read the fixed point on the map.");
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
            l.change = QStringLiteral("Set the formulation to ideal stick-slip; or make \u03B1 ten times smaller.");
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
                "Each stick at x_i > 0 leads to the next one at x_{i+1}. Where will the sticks settle, "
                "and will a start near that point stay near it?");
            l.change = QStringLiteral(
                "Open the iteration map; move the cobweb start below and above the crossing of the "
                "diagonal.");
            l.reveal = QStringLiteral(
                "Where the map crosses the diagonal x_{i+1} = x_i, about x = 0.34 m (Table 5): the "
                "fixed point, the amplitude of the limit cycle. Its slope there is below 1, so the "
                "cobweb converges to it from either side: the cycle is stable.");
            v.push_back(l);
        }
        {
            Lesson l;
            l.title = QStringLiteral("7. Up and down in K_p: do cycles coexist?");
            l.preset = QStringLiteral("table4-b0");
            l.formulation = Formulation::Ideal;
            l.values = {{QStringLiteral("Kp"), 12.0}};
            l.question = QStringLiteral(
                "Raise K_p step by step from 12 to 40 N/m, then lower it again to 12. Does the block "
                "start hunting at one K_p on the way up and stop at another on the way down (hysteresis)? "
                "What would the iteration map need for that?");
            l.change = QStringLiteral(
                "Step K_p up by 4 at a time and read the analysis panel (its attractors, whatever the "
                "start) and the iteration map; then step back down. Open the gain atlas: look for dotted "
                "(multistable) cells and magenta fold lines.");
            l.reveal = QStringLiteral(
                "Not here: the answers are the same both ways. At every K_p the map has one fixed point, "
                "a stable cycle, and every start ends on it: x* = 0.113 m at K_p = 12, 0.070 m at 16, "
                "0.053 m at 20, 0.038 m at 28 and 0.027 m at 40 N/m (ideal stiction, b = 0). Hysteresis "
                "needs two attractors at the same K_p: a stable cycle beside rest or another cycle, with "
                "an unstable cycle between them as the basin boundary. Where such a pair is born or "
                "destroyed (a fold: the number of fixed points changes) hunting starts on the way up at "
                "one K_p and stops on the way down at another, because the motion stays on the attractor "
                "it is on until that attractor vanishes. The atlas dots multistable cells and draws folds "
                "in magenta; over K_p 1-40 x K_i 10-400 with the paper's stiction law (b = 0, 1, 2) none "
                "of its cells is multistable, so this servo has no such memory.");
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

LessonsDialog::LessonsDialog(ExplorerModel* model, QWidget* parent) : QDialog(parent), model_(model) {
    setWindowTitle(tr("Lessons"));
    setObjectName(QStringLiteral("lessonsDialog"));
    QFont big = font();
    big.setPointSizeF(std::max(13.0, big.pointSizeF() * 1.25));
    setFont(big);

    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("lessonList"));
    for (const Lesson& l : lessons()) list_->addItem(l.title);
    list_->setMinimumWidth(320);

    text_ = new QLabel(this);
    text_->setObjectName(QStringLiteral("lessonText"));
    text_->setWordWrap(true);
    text_->setTextFormat(Qt::RichText);
    text_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    answer_ = new QLabel(this);
    answer_->setObjectName(QStringLiteral("lessonAnswer"));
    answer_->setWordWrap(true);
    answer_->setTextFormat(Qt::RichText);
    answer_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    answer_->setFrameShape(QFrame::StyledPanel);
    answer_->setMargin(10);

    auto* start = new QPushButton(tr("&Start this lesson"), this);
    start->setObjectName(QStringLiteral("lessonStart"));
    start->setToolTip(tr("Load the lesson's preset into the explorer"));
    reveal_ = new QPushButton(tr("&Reveal (R)"), this);
    reveal_->setObjectName(QStringLiteral("lessonReveal"));
    reveal_->setCheckable(true);
    for (QPushButton* b : {start, reveal_}) b->setMinimumHeight(44);  // large targets for a lectern
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(start, &QPushButton::clicked, this, [this] { startLesson(); });
    connect(reveal_, &QPushButton::toggled, this, [this](bool on) { setRevealed(on); });
    connect(list_, &QListWidget::currentRowChanged, this, [this](int) { showLesson(); });

    auto* right = new QVBoxLayout;
    right->addWidget(text_, 2);
    right->addWidget(answer_, 1);
    auto* row = new QHBoxLayout;
    row->addWidget(start);
    row->addWidget(reveal_);
    row->addStretch(1);
    row->addWidget(buttons);
    right->addLayout(row);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(list_);
    layout->addLayout(right, 1);
    resize(1000, 560);
    list_->setCurrentRow(0);
    showLesson();
}

int LessonsDialog::currentLesson() const { return list_->currentRow(); }

void LessonsDialog::selectLesson(int index) { list_->setCurrentRow(index); }

void LessonsDialog::showLesson() {
    const int i = list_->currentRow();
    if (i < 0 || i >= int(lessons().size())) return;
    const Lesson& l = lessons()[std::size_t(i)];
    text_->setText(QStringLiteral("<h3>%1</h3><p><b>Ask the class:</b> %2</p><p><b>Then change:</b> %3</p>")
                       .arg(l.title.toHtmlEscaped(), l.question.toHtmlEscaped(), l.change.toHtmlEscaped()));
    setRevealed(false);
}

void LessonsDialog::setRevealed(bool on) {
    revealed_ = on;
    const int i = list_->currentRow();
    const QString answer = i >= 0 && i < int(lessons().size()) ? lessons()[std::size_t(i)].reveal : QString();
    answer_->setText(on ? QStringLiteral("<b>Answer:</b> %1").arg(answer.toHtmlEscaped())
                        : tr("<i>Let the class predict first; then Reveal.</i>"));
    if (reveal_->isChecked() != on) {
        const QSignalBlocker block(reveal_);
        reveal_->setChecked(on);
    }
}

bool LessonsDialog::startLesson(QString* error) {
    const int i = list_->currentRow();
    if (!model_ || i < 0 || i >= int(lessons().size())) return false;
    return applyLesson(*model_, lessons()[std::size_t(i)], error);
}

void LessonsDialog::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_R && event->modifiers() == Qt::NoModifier) {
        setRevealed(!revealed_);
        return;
    }
    QDialog::keyPressEvent(event);
}

}  // namespace stickslip::ui

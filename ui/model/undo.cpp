#include "ui/model/undo.h"

#include "core/parameter_table.h"

#include <QAction>
#include <QLocale>
#include <QStyle>
#include <QUndoCommand>
#include <QUndoStack>
#include <QWidget>

namespace stickslip::ui {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

constexpr int gestureCommandId = 1;

}  // namespace

// One step: the snapshots before and after it.
class SnapshotCommand : public QUndoCommand {
public:
    SnapshotCommand(UndoController* owner, ModelSnapshot before, ModelSnapshot after,
                    const QString& text, int gesture)
        : QUndoCommand(text), owner_(owner), before_(std::move(before)),
          after_(std::move(after)), gesture_(gesture) {}

    void undo() override { owner_->put(before_, withLaunched()); }
    void redo() override {
        if (first_) {
            first_ = false;  // pushed after the model changed: it already shows `after`
            return;
        }
        owner_->put(after_, withLaunched());
    }
    int id() const override { return gesture_ ? gestureCommandId : -1; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = static_cast<const SnapshotCommand*>(other);
        if (o->gesture_ != gesture_) return false;
        after_ = o->after_;
        setText(o->text());
        if (after_ == before_) setObsolete(true);  // dragged back to where it started
        return true;
    }

private:
    bool withLaunched() const { return before_.launched != after_.launched; }

    UndoController* owner_;
    ModelSnapshot before_, after_;
    int gesture_;
    bool first_ = true;
};

UndoController::UndoController(ExplorerModel* model, QObject* parent)
    : QObject(parent), model_(model), stack_(new QUndoStack(this)), last_(model->snapshot()) {
    stack_->setUndoLimit(200);
    connect(model_, &ExplorerModel::stateChanged, this, &UndoController::onStateChanged);
    // Launching is not a step, but a later preset step must put the launched states back.
    connect(model_, &ExplorerModel::launchedCountChanged, this, [this] {
        if (!restoring_) last_.launched = model_->launchedStarts();
    });
}

std::pair<QAction*, QAction*> UndoController::createActions(QWidget* window) const {
    QAction* undo = stack_->createUndoAction(window, tr("&Undo"));
    undo->setObjectName(QStringLiteral("action_undo"));
    undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    undo->setIcon(window->style()->standardIcon(QStyle::SP_ArrowBack));
    QAction* redo = stack_->createRedoAction(window, tr("&Redo"));
    redo->setObjectName(QStringLiteral("action_redo"));
    redo->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    redo->setIcon(window->style()->standardIcon(QStyle::SP_ArrowForward));
    for (QAction* a : {undo, redo}) {
        a->setShortcutContext(Qt::WindowShortcut);
        window->addAction(a);
    }
    return {undo, redo};
}

void UndoController::beginGesture() { gesture_ = ++gestures_; }

void UndoController::endGesture() { gesture_ = 0; }

void UndoController::onStateChanged() {
    if (restoring_) return;
    ModelSnapshot now = model_->snapshot();
    if (now == last_) return;
    const QString text = describe(last_, now, model_->lastChange());
    // A gesture merges only changes of the values; a preset during a drag is its own step.
    const int gesture = model_->lastChange() == ExplorerModel::Change::Values ? gesture_ : 0;
    ModelSnapshot before = std::move(last_);
    last_ = now;
    stack_->push(new SnapshotCommand(this, std::move(before), std::move(now), text, gesture));
}

void UndoController::put(const ModelSnapshot& snapshot, bool withLaunched) {
    restoring_ = true;
    model_->restore(snapshot, withLaunched);
    restoring_ = false;
    last_ = model_->snapshot();
}

QString UndoController::describe(const ModelSnapshot& before, const ModelSnapshot& after,
                                 ExplorerModel::Change change) {
    if (change == ExplorerModel::Change::Preset)
        return after.preset.isEmpty() ? tr("Reset to Table 2")
                                      : tr("Preset %1").arg(after.preset);
    if (change == ExplorerModel::Change::Session) return tr("Load session");
    for (const ChoiceRow& row : choiceRows()) {
        const Choice* a = row.current(after.parameters, after.simulation);
        if (a && a != row.current(before.parameters, before.simulation))
            return QStringLiteral("%1: %2").arg(qs(row.label), qs(a->title));
    }
    for (const ParameterRow& row : parameterRows()) {
        const double v = row.value(after.parameters, after.simulation);
        if (v != row.value(before.parameters, before.simulation))
            return QStringLiteral("%1 = %2 %3")
                .arg(qs(row.symbol), QLocale::c().toString(v, 'g', 4), qs(row.unit))
                .trimmed();
    }
    if (after.initialState != before.initialState) return tr("Initial state");
    if (after.cobwebStart != before.cobwebStart) return tr("Cobweb start");
    return tr("Change");
}

}  // namespace stickslip::ui

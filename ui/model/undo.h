// UndoController: every accepted change of the ExplorerModel (a parameter, a choice, the initial
// state, the cobweb start, a preset, a loaded session) becomes one step of a QUndoStack. A slider
// drag is one step: the changes made between beginGesture() and endGesture() (the slider held
// down) merge into the step the gesture opened. Undo and redo put the model's snapshot back; the
// launched trajectories only for steps that changed them (a preset, a session).
#pragma once

#include "ui/model/explorer_model.h"

#include <QObject>
#include <QString>

#include <utility>

class QAction;
class QUndoStack;
class QWidget;

namespace stickslip::ui {

class UndoController : public QObject {
    Q_OBJECT
public:
    explicit UndoController(ExplorerModel* model, QObject* parent = nullptr);

    QUndoStack* stack() const { return stack_; }
    // Edit ▸ Undo (Ctrl+Z) and Redo (Ctrl+Shift+Z), named "action_undo", "action_redo", added
    // to `window` so that their shortcuts work while the menu bar is hidden.
    std::pair<QAction*, QAction*> createActions(QWidget* window) const;

    void beginGesture();
    void endGesture();
    bool inGesture() const { return gesture_ != 0; }

    // What a step from `before` to `after` is called in the Edit menu ("K_i = 120 N/(m·s)").
    static QString describe(const ModelSnapshot& before, const ModelSnapshot& after,
                            ExplorerModel::Change change);

private:
    friend class SnapshotCommand;
    void onStateChanged();
    void put(const ModelSnapshot& snapshot, bool withLaunched);

    ExplorerModel* model_;
    QUndoStack* stack_;
    ModelSnapshot last_;    // the model's state after the last step
    bool restoring_ = false;
    int gesture_ = 0;       // serial of the open gesture; 0 when none
    int gestures_ = 0;
};

}  // namespace stickslip::ui

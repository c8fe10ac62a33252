#include "ui/model/autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

namespace stickslip::ui {

QString Autosave::defaultFile() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir.isEmpty() ? QDir::tempPath() : dir).filePath(QStringLiteral("autosave.json"));
}

Autosave::Autosave(ExplorerModel* model, const QString& fileName, QObject* parent)
    : QObject(parent), model_(model), fileName_(fileName), baseline_(model->snapshot()) {
    timer_.setSingleShot(true);
    timer_.setInterval(delayMs);
    connect(&timer_, &QTimer::timeout, this, [this] {
        if (!unsaved()) return;
        QString error;
        // The previous autosave stays as it was (the write is all or nothing); said once until a
        // write succeeds again, not after every change.
        if (!writeNow(&error) && !warned_) {
            warned_ = true;
            emit failed(error);
        }
    });
    connect(model_, &ExplorerModel::stateChanged, this, &Autosave::onChanged);
    connect(model_, &ExplorerModel::launchedCountChanged, this, &Autosave::onChanged);
}

void Autosave::setBaseline() {
    baseline_ = model_->snapshot();
    onChanged();
}

// What a session holds that the user changes: the parameters, the options, the initial state, the
// launched trajectories and the cobweb's start (a preset's name or its "modified" mark alone is
// no unsaved work).
bool Autosave::unsaved() const {
    const ModelSnapshot now = model_->snapshot();
    return !(now.parameters == baseline_.parameters && now.simulation == baseline_.simulation &&
             now.initialState == baseline_.initialState && now.launched == baseline_.launched &&
             now.cobwebStart == baseline_.cobwebStart);
}

void Autosave::onChanged() {
    if (unsaved()) {
        // A few seconds after the first change of a burst, then again after the next change.
        if (!timer_.isActive()) timer_.start();
    } else {
        timer_.stop();
        remove();
    }
}

bool Autosave::writeNow(QString* error) {
    timer_.stop();
    const QFileInfo info(fileName_);
    if (!QDir().mkpath(info.absolutePath())) {
        if (error) *error = QStringLiteral("cannot create %1").arg(info.absolutePath());
        return false;
    }
    // Only a regular file is ever the autosave: a device or FIFO at its name is refused.
    if (!model_->saveSession(fileName_, error, files::SpecialFiles::Refuse)) return false;
    warned_ = false;
    emit written();
    return true;
}

void Autosave::remove() {
    if (QFile::exists(fileName_)) QFile::remove(fileName_);
}

bool Autosave::exists() const { return QFileInfo::exists(fileName_); }

QDateTime Autosave::writtenAt() const { return QFileInfo(fileName_).lastModified(); }

bool Autosave::restore(QString* error) {
    const ModelSnapshot baseline = baseline_;
    if (!model_->loadSession(fileName_, error)) return false;
    baseline_ = baseline;
    return true;
}

}  // namespace stickslip::ui

#include "ui/persist/settings.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QSettings>
#include <QTimer>

namespace stickslip::ui {

namespace {

const QString geometryKey = QStringLiteral("window/geometry");
const QString stateKey = QStringLiteral("window/dockState");
const QString directoryKey = QStringLiteral("files/lastDirectory");
const QString recentKey = QStringLiteral("files/recentSessions");
const QString themeKeyName = QStringLiteral("view/theme");

}  // namespace

ExplorerSettings::ExplorerSettings()
    : settings_(std::make_unique<QSettings>(QSettings::IniFormat, QSettings::UserScope,
                                            QStringLiteral("stickslip"),
                                            QStringLiteral("stickslip-explorer"))) {}

ExplorerSettings::ExplorerSettings(const QString& iniFile)
    : settings_(std::make_unique<QSettings>(iniFile, QSettings::IniFormat)) {}

ExplorerSettings::~ExplorerSettings() = default;

QByteArray ExplorerSettings::geometry() const { return settings_->value(geometryKey).toByteArray(); }
void ExplorerSettings::setGeometry(const QByteArray& g) { settings_->setValue(geometryKey, g); }
QByteArray ExplorerSettings::dockState() const { return settings_->value(stateKey).toByteArray(); }
void ExplorerSettings::setDockState(const QByteArray& s) { settings_->setValue(stateKey, s); }

QString ExplorerSettings::lastDirectory() const {
    const QString dir = settings_->value(directoryKey).toString();
    return !dir.isEmpty() && QFileInfo(dir).isDir() ? dir : QString();
}

void ExplorerSettings::setLastDirectory(const QString& directory) {
    settings_->setValue(directoryKey, directory);
}

ThemeName ExplorerSettings::theme() const {
    return themeFromKey(settings_->value(themeKeyName).toString()).value_or(ThemeName::Light);
}

void ExplorerSettings::setTheme(ThemeName theme) { settings_->setValue(themeKeyName, themeKey(theme)); }

QStringList ExplorerSettings::recentSessions() const {
    return settings_->value(recentKey).toStringList();
}

void ExplorerSettings::addRecentSession(const QString& fileName) {
    const QString path = QFileInfo(fileName).absoluteFilePath();
    QStringList list = recentSessions();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > maxRecentSessions) list.removeLast();
    settings_->setValue(recentKey, list);
}

void ExplorerSettings::removeRecentSession(const QString& fileName) {
    QStringList list = recentSessions();
    list.removeAll(QFileInfo(fileName).absoluteFilePath());
    settings_->setValue(recentKey, list);
}

void ExplorerSettings::saveWindow(const QMainWindow& window) {
    setGeometry(window.saveGeometry());
    setDockState(window.saveState(layoutVersion));
}

bool ExplorerSettings::restoreGeometry(QMainWindow& window) const {
    const QByteArray g = geometry();
    return !g.isEmpty() && window.restoreGeometry(g);
}

bool ExplorerSettings::restoreDockState(QMainWindow& window) const {
    const QByteArray s = dockState();
    return !s.isEmpty() && window.restoreState(s, layoutVersion);
}

bool ExplorerSettings::sync() {
    settings_->sync();
    return settings_->status() == QSettings::NoError;
}

QString ExplorerSettings::fileName() const { return settings_->fileName(); }

QMenu* addRecentSessionsMenu(QMenu* file, const std::function<ExplorerSettings*()>& settings,
                             const std::function<void(const QString&)>& open) {
    QMenu* menu = file->addMenu(QObject::tr("Recent &sessions"));
    menu->setObjectName(QStringLiteral("menu_recent"));
    menu->setToolTipsVisible(true);
    auto fill = [menu, settings, open] {
        fillRecentSessionsMenu(menu, settings(), [menu, open](const QString& f) {
            // Queued: loading changes the list this menu shows.
            QTimer::singleShot(0, menu, [open, f] { open(f); });
        });
    };
    QObject::connect(menu, &QMenu::aboutToShow, menu, fill);
    fill();
    return menu;
}

void fillRecentSessionsMenu(QMenu* menu, ExplorerSettings* settings,
                            const std::function<void(const QString&)>& open) {
    menu->clear();
    const QStringList files = settings ? settings->recentSessions() : QStringList();
    if (files.isEmpty()) {
        menu->addAction(QObject::tr("No recent sessions"))->setEnabled(false);
        return;
    }
    int n = 0;
    for (const QString& file : files) {
        ++n;
        const QString text = QStringLiteral("&%1 %2").arg(n).arg(QFileInfo(file).fileName());
        QAction* a = menu->addAction(text);
        a->setObjectName(QStringLiteral("recent_%1").arg(n));
        a->setData(file);
        a->setStatusTip(QDir::toNativeSeparators(file));
        a->setToolTip(QDir::toNativeSeparators(file));
        QObject::connect(a, &QAction::triggered, menu, [open, file] { open(file); });
    }
    menu->addSeparator();
    QAction* clear = menu->addAction(QObject::tr("&Clear list"));
    clear->setObjectName(QStringLiteral("recent_clear"));
    // The menu is filled each time it opens (not here: this action is the one being triggered).
    QObject::connect(clear, &QAction::triggered, menu, [settings] {
        for (const QString& f : settings->recentSessions()) settings->removeRecentSession(f);
    });
}

}  // namespace stickslip::ui

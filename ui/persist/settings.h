// What the explorer remembers between runs: window geometry, dock layout, the last directory of a
// file dialog, the recent sessions (File ▸ Recent sessions) and the theme (View ▸ Theme). Kept in QSettings: the user's
// (organisation "stickslip", application "stickslip-explorer") or, for tests, an INI file of their
// own, so that tests never touch the user's settings.
#pragma once

#include "ui/style/theme.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>

class QMainWindow;
class QMenu;
class QSettings;

namespace stickslip::ui {

class ExplorerSettings {
public:
    // The user's settings.
    ExplorerSettings();
    // Settings kept in this INI file (tests).
    explicit ExplorerSettings(const QString& iniFile);
    ~ExplorerSettings();

    static constexpr int maxRecentSessions = 8;
    // Bumped when the docks change so much that an old saved layout would not fit.
    static constexpr int layoutVersion = 1;

    QByteArray geometry() const;
    void setGeometry(const QByteArray& geometry);
    QByteArray dockState() const;  // QMainWindow::saveState(layoutVersion)
    void setDockState(const QByteArray& state);
    QString lastDirectory() const;
    void setLastDirectory(const QString& directory);

    // View ▸ Theme; light when none was saved (or an unknown one).
    ThemeName theme() const;
    void setTheme(ThemeName theme);

    // Newest first, at most maxRecentSessions, each once.
    QStringList recentSessions() const;
    void addRecentSession(const QString& fileName);
    void removeRecentSession(const QString& fileName);

    // Window geometry and dock layout.
    void saveWindow(const QMainWindow& window);
    // Each false (window unchanged) when nothing was saved or, for the docks, the saved layout is
    // of another version.
    bool restoreGeometry(QMainWindow& window) const;
    bool restoreDockState(QMainWindow& window) const;

    // Writes the settings file (QSettings: a temporary file renamed over the old one, which a
    // failure leaves as it was); false when it could not be written.
    bool sync();
    QString fileName() const;

private:
    std::unique_ptr<QSettings> settings_;
};

// Adds File ▸ Recent sessions ("menu_recent") to `file`, filled from settings() each time it
// opens; `open` gets the file chosen (after the menu has closed).
QMenu* addRecentSessionsMenu(QMenu* file, const std::function<ExplorerSettings*()>& settings,
                             const std::function<void(const QString&)>& open);

// Fills `menu` with the recent sessions (a disabled "No recent sessions" when none) and a
// "Clear list" item; `open` is called with the file chosen. Call it when the menu is about to
// show: a chosen item may change the list.
void fillRecentSessionsMenu(QMenu* menu, ExplorerSettings* settings,
                            const std::function<void(const QString&)>& open);

}  // namespace stickslip::ui

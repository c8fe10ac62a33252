// The session file of stickslip-explorer, read and written without widgets (QtCore and the
// core only), so that the window, the headless --session / --save-session and the fuzz target
// of tests/fuzz share one reader.
//
// A session is one JSON object:
//   {"format": "stickslip-explorer session", "version": 1, "preset": NAME,
//    "parameters": {choice and number rows of core/parameter_table.h that set Parameters},
//    "simulation": {the rows that set SimulationOptions}, "initialState": [y, x, v],
//    "launched": [[y, x, v], ...] (at most sessionMaxLaunched), "cobweb": x in (0, 10] m}
// Everything present must be valid (core validate()); what is absent takes Table 2's defaults.
// An unknown preset name is dropped (the values are still read).
#pragma once

#include "core/parameters.h"
#include "atomic_file.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace stickslip::ui {

// Launched trajectories a session may hold (the explorer keeps as many).
inline constexpr int sessionMaxLaunched = 64;
// A file larger than this is refused before it is parsed.
inline constexpr qint64 sessionMaxBytes = 4 * 1024 * 1024;

struct Session {
    Parameters parameters;
    SimulationOptions simulation;
    State initialState = State(0.0, 0.2, 0.0);
    std::vector<State> launched;
    double cobwebStart = 0.3;
    QString preset;  // empty, or the name of a core preset

    bool operator==(const Session& o) const {
        return parameters == o.parameters && simulation == o.simulation &&
               initialState == o.initialState && launched == o.launched &&
               cobwebStart == o.cobwebStart && preset == o.preset;
    }
    bool operator!=(const Session& o) const { return !(*this == o); }
};

QJsonObject sessionToJson(const Session& session);
// The indented JSON text a session file holds.
QByteArray sessionToText(const Session& session);

// Validates everything; on any problem returns nullopt with *error set to one line.
std::optional<Session> sessionFromJson(const QJsonObject& json, QString* error);

// The text of a session file named `fileName` (used in the messages): empty, truncated, not
// JSON, not an object, or refused by sessionFromJson. *error is one line starting with the name.
std::optional<Session> readSession(const QByteArray& bytes, const QString& fileName, QString* error);

// Reads the file and its text. Only a regular file is read (a FIFO, a device, a socket or a folder
// is refused with one line, never waited for), at most sessionMaxBytes + 1 bytes of it.
std::optional<Session> loadSessionFile(const QString& fileName, QString* error);
// Writes all or nothing, synced to disk (ui/persist/file_writer.h): on failure false with *error
// naming the file and the reason, and the old file untouched. `special`: whether a character
// device or FIFO is written in place (--save-session /dev/stdout) or refused (the autosave).
bool saveSessionFile(const Session& session, const QString& fileName, QString* error,
                     files::SpecialFiles special = files::SpecialFiles::WriteInPlace);

}  // namespace stickslip::ui

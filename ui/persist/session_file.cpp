#include "ui/persist/session_file.h"

#include "core/parameter_table.h"
#include "core/presets.h"
#include "ui/persist/file_writer.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QJsonValue>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <string>
#include <string_view>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace stickslip::ui {

namespace {

constexpr auto sessionFormat = "stickslip-explorer session";
constexpr int sessionVersion = 1;

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

QJsonArray stateToJson(const State& z) { return QJsonArray{z[0], z[1], z[2]}; }

bool stateFromJson(const QJsonValue& v, State* z, const QString& what, QString* error) {
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble()) {
        *error = QStringLiteral("%1 must be an array of three numbers [y, x, v]").arg(what);
        return false;
    }
    *z = State(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
    if (!z->allFinite()) {
        *error = QStringLiteral("%1 has a non-finite component").arg(what);
        return false;
    }
    return true;
}

}  // namespace

QJsonObject sessionToJson(const Session& s) {
    // Every row of the parameter table, in "parameters" or "simulation" by the field it sets.
    QJsonObject parameters, simulation;
    for (const ChoiceRow& row : choiceRows())
        if (const Choice* c = row.current(s.parameters, s.simulation))
            (row.ofSimulation ? simulation : parameters).insert(qs(row.key), qs(c->name));
    for (const ParameterRow& row : parameterRows())
        (row.simulation ? simulation : parameters)
            .insert(qs(row.key), row.value(s.parameters, s.simulation));
    QJsonArray launched;
    for (const State& z : s.launched) launched.append(stateToJson(z));
    return QJsonObject{
        {QStringLiteral("format"), QLatin1String(sessionFormat)},
        {QStringLiteral("version"), sessionVersion},
        {QStringLiteral("preset"), s.preset},
        {QStringLiteral("parameters"), parameters},
        {QStringLiteral("simulation"), simulation},
        {QStringLiteral("initialState"), stateToJson(s.initialState)},
        {QStringLiteral("launched"), launched},
        {QStringLiteral("cobweb"), s.cobwebStart},
    };
}

QByteArray sessionToText(const Session& session) {
    return QJsonDocument(sessionToJson(session)).toJson(QJsonDocument::Indented);
}

std::optional<Session> sessionFromJson(const QJsonObject& json, QString* error) {
    QString dummy;
    if (!error) error = &dummy;
    if (json.value(QStringLiteral("format")).toString() != QLatin1String(sessionFormat)) {
        *error = QStringLiteral("not a stickslip-explorer session (no \"format\": \"%1\")")
                     .arg(QLatin1String(sessionFormat));
        return std::nullopt;
    }
    const QJsonValue version = json.value(QStringLiteral("version"));
    if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) ||
        version.toDouble() < 1) {
        *error = QStringLiteral("no valid session format version (expected \"version\": %1)").arg(sessionVersion);
        return std::nullopt;
    }
    if (version.toDouble() > sessionVersion) {
        *error = QStringLiteral("written by a newer stickslip-explorer (session format version %1; this one "
                                "reads version %2)")
                     .arg(version.toDouble())
                     .arg(sessionVersion);
        return std::nullopt;
    }
    if (version.toInt() != sessionVersion) {
        *error = QStringLiteral("unsupported session format version %1 (expected %2)")
                     .arg(version.toInt())
                     .arg(sessionVersion);
        return std::nullopt;
    }

    // Start from Table 2 defaults: every field present must be valid, absent ones take defaults.
    Session s;
    Parameters& p = s.parameters;
    SimulationOptions& o = s.simulation;
    const QJsonValue pv = json.value(QStringLiteral("parameters"));
    if (!pv.isObject()) {
        *error = QStringLiteral("\"parameters\" must be an object");
        return std::nullopt;
    }
    // One reader for both objects: a key must be a row of the table that belongs there.
    auto read = [&p, &o, error](const QJsonObject& object, const QString& where,
                                bool simulationObject) {
        for (auto it = object.begin(); it != object.end(); ++it) {
            const QString key = it.key();
            const QJsonValue v = it.value();
            const std::string k = key.toStdString();
            if (const ChoiceRow* row = findChoiceRow(k); row && row->ofSimulation == simulationObject) {
                const Choice* c = v.isString() ? row->find(v.toString().toStdString()) : nullptr;
                if (!c) {
                    *error = QStringLiteral("%1.%2: unknown value %3 (expected %4)")
                                 .arg(where, key,
                                      QString::fromUtf8(QJsonDocument(QJsonArray{v}).toJson(
                                                            QJsonDocument::Compact))
                                          .mid(1)
                                          .chopped(1),
                                      qs(row->choiceList()));
                    return false;
                }
                row->assign(p, o, c->value);
                continue;
            }
            const ParameterRow* row = findParameterRow(k);
            if (!row || (row->simulation != nullptr) != simulationObject) {
                *error = QStringLiteral("%1: unknown key \"%2\"").arg(where, key);
                return false;
            }
            if (!v.isDouble() || !std::isfinite(v.toDouble())) {
                *error = QStringLiteral("%1.%2 must be a finite number").arg(where, key);
                return false;
            }
            row->set(p, o, v.toDouble());
        }
        return true;
    };
    if (!read(pv.toObject(), QStringLiteral("parameters"), false)) return std::nullopt;
    if (json.contains(QStringLiteral("simulation"))) {
        const QJsonValue sv = json.value(QStringLiteral("simulation"));
        if (!sv.isObject()) {
            *error = QStringLiteral("\"simulation\" must be an object");
            return std::nullopt;
        }
        if (!read(sv.toObject(), QStringLiteral("simulation"), true)) return std::nullopt;
    }

    if (auto e = validate(p); e) {
        *error = QStringLiteral("invalid parameters: %1").arg(qs(e->message));
        return std::nullopt;
    }
    if (auto e = validate(p, o); e) {
        *error = QStringLiteral("invalid simulation options: %1").arg(qs(e->message));
        return std::nullopt;
    }

    if (json.contains(QStringLiteral("initialState")) &&
        !stateFromJson(json.value(QStringLiteral("initialState")), &s.initialState,
                       QStringLiteral("initialState"), error))
        return std::nullopt;

    if (json.contains(QStringLiteral("launched"))) {
        const QJsonValue lv = json.value(QStringLiteral("launched"));
        if (!lv.isArray()) {
            *error = QStringLiteral("\"launched\" must be an array of states");
            return std::nullopt;
        }
        const QJsonArray la = lv.toArray();
        if (la.size() > sessionMaxLaunched) {
            *error = QStringLiteral("too many launched states (%1, at most %2)")
                         .arg(la.size())
                         .arg(sessionMaxLaunched);
            return std::nullopt;
        }
        for (int i = 0; i < la.size(); ++i) {
            State z;
            if (!stateFromJson(la[i], &z, QStringLiteral("launched[%1]").arg(i), error))
                return std::nullopt;
            s.launched.push_back(z);
        }
    }

    if (json.contains(QStringLiteral("cobweb"))) {
        const QJsonValue cv = json.value(QStringLiteral("cobweb"));
        s.cobwebStart = cv.toDouble(std::nan(""));
        if (!cv.isDouble() || !std::isfinite(s.cobwebStart) || s.cobwebStart <= 0.0 ||
            s.cobwebStart > 10.0) {
            *error = QStringLiteral("cobweb must be a number in (0, 10] m");
            return std::nullopt;
        }
    }

    s.preset = json.value(QStringLiteral("preset")).toString();
    if (!s.preset.isEmpty() && !findPreset(s.preset.toStdString())) s.preset.clear();
    return s;
}

std::optional<Session> readSession(const QByteArray& bytes, const QString& fileName, QString* error) {
    QString dummy;
    if (!error) error = &dummy;
    if (bytes.trimmed().isEmpty()) {
        *error = QStringLiteral("%1 is empty").arg(fileName);
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    // A parse that fails at the very end of the text: the file was cut short.
    if (parseError.error != QJsonParseError::NoError && parseError.offset >= bytes.trimmed().size() - 1 &&
        bytes.trimmed().startsWith('{')) {
        *error = QStringLiteral("%1 is truncated (the JSON text ends at byte %2 before the session is complete)")
                     .arg(fileName)
                     .arg(bytes.size());
        return std::nullopt;
    }
    if (parseError.error != QJsonParseError::NoError) {
        *error = QStringLiteral("%1 is not valid JSON: %2 at offset %3")
                     .arg(fileName, parseError.errorString())
                     .arg(parseError.offset);
        return std::nullopt;
    }
    if (!doc.isObject()) {
        *error = QStringLiteral("%1: a session is a JSON object").arg(fileName);
        return std::nullopt;
    }
    QString why;
    std::optional<Session> session = sessionFromJson(doc.object(), &why);
    if (!session) *error = QStringLiteral("%1: %2").arg(fileName, why);
    return session;
}

std::optional<Session> loadSessionFile(const QString& fileName, QString* error) {
    QString dummy;
    if (!error) error = &dummy;
    const QByteArray native = QFile::encodeName(fileName);
    auto refuse = [&](const QString& why) {
        *error = QStringLiteral("cannot read %1: %2").arg(fileName, why);
        return std::nullopt;
    };
    auto notRegular = [&](mode_t mode) {
        const QString kind = S_ISDIR(mode)    ? QStringLiteral("it is a directory")
                             : S_ISFIFO(mode) ? QStringLiteral("it is a FIFO")
                             : S_ISSOCK(mode) ? QStringLiteral("it is a socket")
                                              : QStringLiteral("it is a device");
        return refuse(kind + QStringLiteral(" (a session is a regular file)"));
    };
    // Only a regular file is opened: a FIFO would block the window for ever, a device such as
    // /dev/zero would never end. Checked before opening (opening some devices does something),
    // and again on what was opened (O_NONBLOCK: a FIFO put there meanwhile cannot block).
    struct stat before {};
    if (::stat(native.constData(), &before) != 0) return refuse(QString::fromLocal8Bit(files::reasonText(errno).c_str()));
    if (!S_ISREG(before.st_mode)) return notRegular(before.st_mode);
    const int fd = ::open(native.constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return refuse(QString::fromLocal8Bit(files::reasonText(errno).c_str()));
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
        ::close(fd);
        return notRegular(opened.st_mode);
    }
    // At most the limit and one byte more: enough to tell "too large" without reading it all.
    QByteArray bytes;
    bytes.resize(qsizetype(std::min<qint64>(opened.st_size, sessionMaxBytes) + 1));
    qsizetype have = 0;
    int readError = 0;
    while (have < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + have, std::size_t(bytes.size() - have));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) readError = errno;
        if (n <= 0) break;
        have += n;
        if (have == bytes.size() && have <= sessionMaxBytes) bytes.resize(std::min<qsizetype>(have * 2, sessionMaxBytes + 1));
    }
    ::close(fd);
    if (readError != 0) return refuse(QString::fromLocal8Bit(files::reasonText(readError).c_str()));
    if (have > sessionMaxBytes) {
        *error = QStringLiteral("%1 is too large to be a session file (more than %2 bytes)").arg(fileName).arg(sessionMaxBytes);
        return std::nullopt;
    }
    bytes.resize(have);
    return readSession(bytes, fileName, error);
}

bool saveSessionFile(const Session& session, const QString& fileName, QString* error, files::SpecialFiles special) {
    // Synced: a saved session survives a crash right after the save.
    return writeFileAtomically(fileName, sessionToText(session), files::Durability::Synced, special, error);
}

}  // namespace stickslip::ui

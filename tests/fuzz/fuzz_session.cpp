// Fuzz target: the session-file reader (ui/persist/session_file.h) on any bytes, as
// --session FILE and File ▸ Open session read a file. A refused text says why in one line
// naming the file; an accepted one written back (sessionToText) reads back as the same session.
#include "fuzz_check.h"

#include "ui/persist/session_file.h"

#include <QByteArray>
#include <QString>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace stickslip;
    if (size > fuzz::kMaxInputBytes) return 0;
    const QByteArray bytes(reinterpret_cast<const char*>(data), int(size));
    const QString name = QStringLiteral("input.json");
    QString error;
    const std::optional<ui::Session> session = ui::readSession(bytes, name, &error);
    if (!session) {
        STICKSLIP_FUZZ_EXPECT(error.startsWith(name), "the message names the file: " + error.toStdString());
        return 0;
    }
    STICKSLIP_FUZZ_EXPECT(int(session->launched.size()) <= ui::sessionMaxLaunched,
                          "at most sessionMaxLaunched launched states");
    const QByteArray written = ui::sessionToText(*session);
    QString again;
    const std::optional<ui::Session> reread = ui::readSession(written, name, &again);
    STICKSLIP_FUZZ_EXPECT(reread.has_value(), "a session written back reads again: " + again.toStdString());
    STICKSLIP_FUZZ_EXPECT(*reread == *session,
                          "a session written back reads as the same session:\n" + written.toStdString());
    return 0;
}

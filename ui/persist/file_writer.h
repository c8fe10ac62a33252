// The explorer's side of the one writer both programs share (app/common/atomic_file.h): Qt file
// names and byte arrays in, the same all-or-nothing write, checks and messages out. Everything the
// explorer writes (sessions, autosave, PNG/SVG/PDF exports, GIF and frame animations, figures) is
// first rendered into memory or streamed through files::AtomicFile, never written by Qt's own
// file classes, so that a full disk, a signal or a special file behaves as in stickslip.
#pragma once

#include "atomic_file.h"

#include <QByteArray>
#include <QString>

namespace stickslip::ui {

// The file name as the system takes it.
std::string nativePath(const QString& fileName);

// Writes `bytes` to `fileName` all or nothing. False with *error ("cannot write 'F': no space left
// on device") and *failure (Open: it cannot be written at all; Write: the writing failed).
bool writeFileAtomically(const QString& fileName, const QByteArray& bytes, files::Durability durability,
                         files::SpecialFiles special, QString* error, files::Failure* failure = nullptr);

// Whether the file can be written (files::checkWritable); *error set when not.
bool checkWritable(const QString& fileName, files::SpecialFiles special, QString* error);

}  // namespace stickslip::ui

#include "ui/persist/file_writer.h"

#include <QFile>

namespace stickslip::ui {

std::string nativePath(const QString& fileName) { return QFile::encodeName(fileName).toStdString(); }

bool writeFileAtomically(const QString& fileName, const QByteArray& bytes, files::Durability durability,
                         files::SpecialFiles special, QString* error, files::Failure* failure) {
    std::string message;
    files::Failure why = files::Failure::None;
    const bool ok = files::writeFileAtomically(nativePath(fileName), bytes.constData(), std::size_t(bytes.size()),
                                               durability, special, &why, &message);
    if (failure) *failure = why;
    if (!ok && error) *error = QString::fromLocal8Bit(message.c_str());
    return ok;
}

bool checkWritable(const QString& fileName, files::SpecialFiles special, QString* error) {
    std::string message;
    const bool ok = files::checkWritable(nativePath(fileName), special, &message);
    if (!ok && error) *error = QString::fromLocal8Bit(message.c_str());
    return ok;
}

}  // namespace stickslip::ui

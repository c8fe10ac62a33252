// A small tmpfs for the tests of "nothing lost" (a full disk on demand): mounted on a temporary
// folder by the test itself and always unmounted again. Needs root (CI runs as root); when the
// mount is refused the test QSKIPs with the reason.
#pragma once

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

namespace nothing_lost_test {

// The file system the tests fill: 64 KiB, as in the report of issue 17.
inline constexpr const char* kTmpfsSize = "size=64k";
// What "nearly full" leaves free: room for a small file, not for a picture or an animation.
inline constexpr off_t kNearlyFullFreeBytes = 8 * 1024;

class SmallTmpfs {
public:
    SmallTmpfs() {
        if (!dir_.isValid()) {
            why_ = QStringLiteral("no temporary folder");
            return;
        }
        const QByteArray path = QFile::encodeName(dir_.path());
        if (::mount("tmpfs", path.constData(), "tmpfs", 0, kTmpfsSize) != 0) {
            why_ = QStringLiteral("cannot mount a tmpfs on %1: %2 (the test needs root)")
                       .arg(dir_.path(), QString::fromLocal8Bit(std::strerror(errno)));
            return;
        }
        mounted_ = true;
    }
    ~SmallTmpfs() {
        if (mounted_) ::umount2(QFile::encodeName(dir_.path()).constData(), MNT_DETACH);
    }
    SmallTmpfs(const SmallTmpfs&) = delete;
    SmallTmpfs& operator=(const SmallTmpfs&) = delete;

    bool mounted() const { return mounted_; }
    QString whyNot() const { return why_; }
    QString path() const { return dir_.path(); }
    QString filePath(const QString& name) const { return QDir(dir_.path()).filePath(name); }

    // Fills the file system with "filler" until nothing is left, then gives back `freeBytes`.
    // True when the disk is then full (or has just `freeBytes` left).
    bool fill(off_t freeBytes = 0) {
        const QByteArray name = QFile::encodeName(filePath(QStringLiteral("filler")));
        const int fd = ::open(name.constData(), O_WRONLY | O_CREAT | O_APPEND, 0600);
        if (fd < 0) return false;
        char block[4096];
        std::memset(block, 'f', sizeof block);
        bool full = false;
        for (int i = 0; i < 100000 && !full; ++i) {
            const ssize_t n = ::write(fd, block, sizeof block);
            if (n < 0) full = errno == ENOSPC;
            else if (n < ssize_t(sizeof block)) {
                // a short write: the last bytes; the next write says ENOSPC
            }
        }
        // Single bytes into the last page, until that is gone too.
        while (full && ::write(fd, block, 1) == 1) {}
        const off_t size = ::lseek(fd, 0, SEEK_END);
        if (full && freeBytes > 0) full = ::ftruncate(fd, size > freeBytes ? size - freeBytes : 0) == 0;
        ::close(fd);
        return full;
    }

    // The entries of the file system but the filler (what a test may find there).
    QStringList entries() const {
        QStringList list = QDir(dir_.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::System |
                                                           QDir::NoDotAndDotDot,
                                                       QDir::Name);
        list.removeAll(QStringLiteral("filler"));
        return list;
    }

private:
    QTemporaryDir dir_;
    bool mounted_ = false;
    QString why_;
};

}  // namespace nothing_lost_test

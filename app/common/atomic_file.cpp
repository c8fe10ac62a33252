#include "atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace stickslip::files {
namespace {

// ---- the interrupt registry ----------------------------------------------------------------
// Fixed slots, so that the signal handler reads plain memory: a slot's path is complete before
// its state says so (release/acquire), and the handler only calls unlink, open, getdents64,
// unlinkat, close, rmdir and _exit.
enum SlotState : int { kFree = 0, kFilling = 1, kFile = 2, kFolder = 3 };
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
struct Slot {
    std::atomic<int> state{kFree};
    char path[kPathMax];
};
Slot slots[kSlots];

int registerPath(const std::string& path, SlotState kind) {
    if (path.size() >= kPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acq_rel)) {
            std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
            slots[i].state.store(kind, std::memory_order_release);
            return i;
        }
    }
    return -1;  // more than kSlots at once: still written, only not removed on a signal
}

void unregisterPath(int slot) {
    if (slot >= 0) slots[slot].state.store(kFree, std::memory_order_release);
}

// Removes the entries of an open folder with the raw system call (readdir may allocate).
void removeEntriesSignalSafe(int dirFd) {
    alignas(8) char buffer[4096];
    for (int pass = 0; pass < 64; ++pass) {
        ::lseek(dirFd, 0, SEEK_SET);
        bool removed = false;
        for (;;) {
            const long n = ::syscall(SYS_getdents64, dirFd, buffer, sizeof buffer);
            if (n <= 0) break;
            for (long offset = 0; offset < n;) {
                // struct linux_dirent64: u64 ino, s64 off, u16 reclen, u8 type, char name[].
                unsigned short reclen = 0;
                std::memcpy(&reclen, buffer + offset + 16, sizeof reclen);
                if (reclen == 0) break;
                const char* name = buffer + offset + 19;
                if (!(name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))))
                    removed = ::unlinkat(dirFd, name, 0) == 0 || removed;
                offset += reclen;
            }
        }
        if (!removed) return;
    }
}

void removeFolderSignalSafe(const char* path) {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
    if (fd >= 0) {
        removeEntriesSignalSafe(fd);
        ::close(fd);
    }
    ::rmdir(path);
}

void onInterrupt(int sig) {
    for (Slot& slot : slots) {
        const int state = slot.state.load(std::memory_order_acquire);
        if (state == kFile) ::unlink(slot.path);
        else if (state == kFolder) removeFolderSignalSafe(slot.path);
    }
    ::_exit(128 + sig);
}

// Blocks the interrupt signals in this thread while a temporary path is created and listed (so
// that none exists unlisted) or while a target is replaced.
class InterruptBlock {
public:
    InterruptBlock() {
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, SIGINT);
        sigaddset(&set, SIGTERM);
        sigaddset(&set, SIGHUP);
        pthread_sigmask(SIG_BLOCK, &set, &saved_);
    }
    ~InterruptBlock() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }
    InterruptBlock(const InterruptBlock&) = delete;
    InterruptBlock& operator=(const InterruptBlock&) = delete;

private:
    sigset_t saved_;
};

// ---- paths -------------------------------------------------------------------------------
std::string directoryOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string fileNameOf(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

// The file a path names once every symbolic link is followed; a dangling link (a file yet to be
// written) is followed as far as it goes. Empty with errno set on a loop or an unreadable link.
std::string resolveLinks(const std::string& path) {
    std::string target = path;
    for (int depth = 0; depth < 40; ++depth) {
        struct stat link {};
        if (::lstat(target.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return target;
        if (char* resolved = ::realpath(target.c_str(), nullptr)) {
            std::string out(resolved);
            std::free(resolved);
            return out;
        }
        std::vector<char> buffer(kPathMax);
        const ssize_t n = ::readlink(target.c_str(), buffer.data(), buffer.size());
        if (n <= 0 || static_cast<std::size_t>(n) >= buffer.size()) return {};
        std::string next(buffer.data(), static_cast<std::size_t>(n));
        if (next.front() != '/') next = directoryOf(target) + "/" + next;
        target = next;
    }
    errno = ELOOP;
    return {};
}

const char* kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "it is a directory";
    if (S_ISBLK(mode)) return "it is a block device (only regular files are replaced)";
    if (S_ISSOCK(mode)) return "it is a socket (only regular files are replaced)";
    if (S_ISCHR(mode)) return "it is a device (only regular files are written)";
    if (S_ISFIFO(mode)) return "it is a FIFO (only regular files are written)";
    return "it is not a regular file";
}

bool writeAll(int fd, const char* data, std::size_t size, int* error) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            *error = errno;
            return false;
        }
        if (n == 0) {
            *error = EIO;
            return false;
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

void syncFolder(const std::string& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);  // some file systems refuse (EINVAL): nothing more can be done there
    ::close(fd);
}

}  // namespace

std::string reasonText(int error) {
    std::string text = std::strerror(error);
    if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z' &&
        !(text.size() > 1 && text[1] >= 'A' && text[1] <= 'Z'))  // keep "I/O error" style acronyms
        text[0] = static_cast<char>(text[0] - 'A' + 'a');
    return text;
}

// ---- AtomicFile --------------------------------------------------------------------------
AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::fail(Failure failure, const std::string& reason) {
    failure_ = failure;
    message_ = "cannot write " + quoted(path_) + ": " + reason;
    discard();
    return false;
}

bool AtomicFile::open(const std::string& path, Durability durability, SpecialFiles special) {
    discard();
    path_ = path;
    durability_ = durability;
    failure_ = Failure::None;
    message_.clear();
    committed_ = false;
    inPlace_ = false;
    if (path_.empty() || path_.back() == '/') return fail(Failure::Open, "not a file name");

    struct stat existing {};
    const bool exists = ::stat(path_.c_str(), &existing) == 0;
    if (exists && !S_ISREG(existing.st_mode)) {
        const bool writable = S_ISCHR(existing.st_mode) || S_ISFIFO(existing.st_mode);
        if (!writable || special == SpecialFiles::Refuse) return fail(Failure::Open, kindOf(existing.st_mode));
        // Written in place, never replaced. Non-blocking open: a FIFO without a reader fails
        // (ENXIO) instead of waiting for one for ever.
        fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd_ < 0) {
            if (errno == ENXIO && S_ISFIFO(existing.st_mode))
                return fail(Failure::Open, "it is a FIFO that no process is reading");
            return fail(Failure::Open, reasonText(errno));
        }
        const int flags = ::fcntl(fd_, F_GETFL);
        if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
        inPlace_ = true;
        return true;
    }
    if (!exists && errno != ENOENT) return fail(Failure::Open, reasonText(errno));

    // Replace what a symbolic link points to, not the link itself.
    const std::string target = resolveLinks(path_);
    if (target.empty()) return fail(Failure::Open, reasonText(errno));

    std::string pattern = directoryOf(target) + "/." + fileNameOf(target) + ".XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    {
        const InterruptBlock block;
        fd_ = ::mkostemp(name.data(), O_CLOEXEC);
        if (fd_ < 0) return fail(Failure::Open, reasonText(errno));
        temporaryPath_.assign(name.data());
        slot_ = registerPath(temporaryPath_, kFile);
    }
    targetPath_ = target;

    // mkstemp creates the file 0600: keep the mode of the file being replaced, or give a new file
    // the mode a plain open() would (0666 less the umask).
    mode_t mode = existing.st_mode & 07777;
    if (!exists) {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    ::fchmod(fd_, mode);
    // And its owner, where allowed (root replacing a user's file); refused otherwise, harmlessly.
    if (exists && (existing.st_uid != ::geteuid() || existing.st_gid != ::getegid()))
        (void)!::fchown(fd_, existing.st_uid, existing.st_gid);
    return true;
}

bool AtomicFile::write(const void* data, std::size_t size) {
    if (fd_ < 0) return false;
    int error = 0;
    if (!writeAll(fd_, static_cast<const char*>(data), size, &error)) return fail(Failure::Write, reasonText(error));
    return true;
}

bool AtomicFile::commit() {
    if (fd_ < 0) return committed_;
    if (durability_ == Durability::Synced && !inPlace_ && ::fsync(fd_) != 0)
        return fail(Failure::Write, reasonText(errno));
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0 && errno != EINTR) return fail(Failure::Write, reasonText(errno));
    if (inPlace_) {
        committed_ = true;
        return true;
    }
    {
        // The signals are blocked meanwhile, so an interrupt cannot fall between the calls.
        const InterruptBlock block;
        bool replaced = false;
        if (durability_ == Durability::Fast) {
            // Renaming over a file makes ext4 (auto_da_alloc) write the new one out at once, a
            // quarter of a 200,000-row simulate run: the old file is moved aside first instead
            // (no rename replaces anything then), put back if the new one cannot take its name,
            // and removed once it has.
            const std::string aside = temporaryPath_ + ".old";
            if (::rename(targetPath_.c_str(), aside.c_str()) == 0) {
                if (::rename(temporaryPath_.c_str(), targetPath_.c_str()) != 0) {
                    const int error = errno;
                    ::rename(aside.c_str(), targetPath_.c_str());
                    return fail(Failure::Write, reasonText(error));
                }
                ::unlink(aside.c_str());
                replaced = true;
            }
        }
        if (!replaced && ::rename(temporaryPath_.c_str(), targetPath_.c_str()) != 0)
            return fail(Failure::Write, reasonText(errno));
        unregisterPath(slot_);
        slot_ = -1;
    }
    if (durability_ == Durability::Synced) syncFolder(directoryOf(targetPath_));
    committed_ = true;
    temporaryPath_.clear();
    return true;
}

void AtomicFile::discard() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!committed_ && !temporaryPath_.empty()) ::unlink(temporaryPath_.c_str());
    unregisterPath(slot_);
    slot_ = -1;
    temporaryPath_.clear();
}

bool writeFileAtomically(const std::string& path, const void* data, std::size_t size, Durability durability,
                         SpecialFiles special, Failure* failure, std::string* message) {
    AtomicFile file;
    const bool ok = file.open(path, durability, special) && file.write(data, size) && file.commit();
    if (failure) *failure = file.failure();
    if (message) *message = file.message();
    return ok;
}

bool checkWritable(const std::string& path, SpecialFiles special, std::string* message) {
    if (path == "-") return true;
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
        // A device or FIFO: only its kind is checked (opening a FIFO would consume its reader).
        if ((S_ISCHR(existing.st_mode) || S_ISFIFO(existing.st_mode)) && special == SpecialFiles::WriteInPlace)
            return true;
        if (message) *message = "cannot write " + quoted(path) + ": " + kindOf(existing.st_mode);
        return false;
    }
    AtomicFile file;
    const bool ok = file.open(path, Durability::Fast, special);
    if (!ok && message) *message = file.message();
    return ok;
}

// ---- TemporaryFolder ---------------------------------------------------------------------
TemporaryFolder::~TemporaryFolder() { discard(); }

bool TemporaryFolder::fail(Failure failure, const std::string& what, const std::string& reason) {
    failure_ = failure;
    message_ = "cannot write " + quoted(what) + ": " + reason;
    discard();
    return false;
}

bool TemporaryFolder::create(const std::string& target) {
    discard();
    target_ = target;
    while (target_.size() > 1 && target_.back() == '/') target_.pop_back();
    committed_ = false;
    failure_ = Failure::None;
    std::string pattern = directoryOf(target_) + "/." + fileNameOf(target_) + "-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const InterruptBlock block;
    if (!::mkdtemp(name.data())) return fail(Failure::Open, target, reasonText(errno));
    path_.assign(name.data());
    slot_ = registerPath(path_, kFolder);
    return true;
}

bool TemporaryFolder::writeFile(const std::string& name, const void* data, std::size_t size) {
    if (path_.empty()) return false;
    const std::string file = path_ + "/" + name;
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) return fail(Failure::Write, target_ + "/" + name, reasonText(errno));
    int error = 0;
    const bool written = writeAll(fd, static_cast<const char*>(data), size, &error);
    const int closed = ::close(fd);
    if (!written) return fail(Failure::Write, target_ + "/" + name, reasonText(error));
    if (closed != 0 && errno != EINTR) return fail(Failure::Write, target_ + "/" + name, reasonText(errno));
    return true;
}

bool TemporaryFolder::commit() {
    if (path_.empty()) return false;
    const InterruptBlock block;
    struct stat existing {};
    if (::lstat(target_.c_str(), &existing) == 0) {
        if (!S_ISDIR(existing.st_mode)) return fail(Failure::Open, target_, "it is not a folder");
        if (::rmdir(target_.c_str()) != 0)
            return fail(Failure::Open, target_, "the folder is not empty (" + reasonText(errno) + ")");
    }
    if (::rename(path_.c_str(), target_.c_str()) != 0) return fail(Failure::Write, target_, reasonText(errno));
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(target_.c_str(), 0777 & ~mask);
    unregisterPath(slot_);
    slot_ = -1;
    committed_ = true;
    path_.clear();
    return true;
}

void TemporaryFolder::discard() {
    if (!committed_ && !path_.empty()) removeFolderAndFiles(path_);
    unregisterPath(slot_);
    slot_ = -1;
    path_.clear();
}

void removeFolderAndFiles(const std::string& path) { removeFolderSignalSafe(path.c_str()); }

void installInterruptCleanup() {
    static std::atomic<bool> installed{false};
    if (installed.exchange(true)) return;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);
    sigaddset(&action.sa_mask, SIGTERM);
    sigaddset(&action.sa_mask, SIGHUP);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction previous {};
        // A signal the parent set to be ignored (nohup, a background job's SIGINT) stays ignored.
        if (::sigaction(sig, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &action, nullptr);
    }
}

InterruptRemovesFolder::InterruptRemovesFolder(const std::string& path) : slot_(registerPath(path, kFolder)) {}

void InterruptRemovesFolder::release() {
    unregisterPath(slot_);
    slot_ = -1;
}

}  // namespace stickslip::files

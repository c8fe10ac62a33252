#include "output_file.h"

#include "cli_error.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

// POSIX rather than QSaveFile: QSaveFile::commit() syncs the file to disk, which costs more than
// the whole 200,000-row simulate run is allowed to take. Nothing here needs crash durability; what
// matters is that an error never leaves a partial or stray file. Only regular files (or new ones)
// go through a temporary file and rename(); a device such as /dev/null is written in place.

namespace stickslip::cli {
namespace {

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

std::string reason(int error) { return std::strerror(error); }

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    if (isStandardOutput()) return;
    if (path_.empty() || path_.back() == '/')
        throw UsageError("cannot write '" + path_ + "': not a file name");

    // Replace what a symbolic link points to, not the link itself.
    std::string target = path_;
    struct stat link {};
    if (::lstat(path_.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
        if (char* resolved = ::realpath(path_.c_str(), nullptr)) {
            target = resolved;
            std::free(resolved);
        } else {
            // A link to a file yet to be written: follow it one step.
            std::vector<char> buffer(4096);
            const ssize_t n = ::readlink(path_.c_str(), buffer.data(), buffer.size());
            if (n <= 0 || static_cast<std::size_t>(n) >= buffer.size())
                throw UsageError("cannot write '" + path_ + "': " + reason(errno));
            target.assign(buffer.data(), static_cast<std::size_t>(n));
            if (target.front() != '/') target = directoryOf(path_) + "/" + target;
        }
    }
    struct stat existing {};
    const bool exists = ::stat(target.c_str(), &existing) == 0;
    if (exists && S_ISDIR(existing.st_mode))
        throw UsageError("cannot write '" + path_ + "': it is a directory");
    if (exists && !S_ISREG(existing.st_mode)) {
        // A device or a pipe (/dev/null, /dev/stdout, a FIFO): write to it directly; renaming a
        // file over it would replace the device node.
        fd_ = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd_ < 0) throw UsageError("cannot write '" + path_ + "': " + reason(errno));
        direct_ = true;
        return;
    }

    std::string pattern = directoryOf(target) + "/." + fileNameOf(target) + ".XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd_ < 0) throw UsageError("cannot write '" + path_ + "': " + reason(errno));
    temporaryPath_.assign(name.data());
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
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::write(const char* data, std::size_t size) {
    if (isStandardOutput()) {
        if (std::fwrite(data, 1, size, stdout) != size)
            throw RunError("cannot write to standard output: " + reason(errno));
        return;
    }
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw RunError("cannot write '" + path_ + "': " + reason(errno));
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

void OutputFile::commit() {
    if (isStandardOutput()) {
        if (std::fflush(stdout) != 0) throw RunError("cannot write to standard output: " + reason(errno));
        committed_ = true;
        return;
    }
    if (fd_ < 0) return;
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0) throw RunError("cannot write '" + path_ + "': " + reason(errno));
    committed_ = direct_;
    if (direct_) return;
    // Remove the file being replaced first: renaming over it makes ext4 (auto_da_alloc) start
    // writing the new file out there and then, about 6 ms for the 200,000-row CSV, a quarter of
    // the whole run. The price: the target is missing for the instant between the two calls.
    ::unlink(targetPath_.c_str());
    if (::rename(temporaryPath_.c_str(), targetPath_.c_str()) != 0)
        throw RunError("cannot write '" + path_ + "': " + reason(errno));
    committed_ = true;
}

void OutputFile::discard() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!committed_ && !temporaryPath_.empty()) ::unlink(temporaryPath_.c_str());
    temporaryPath_.clear();
}

}  // namespace stickslip::cli

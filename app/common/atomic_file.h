// The one writer of both programs (stickslip and stickslip-explorer): every file either program
// writes goes through here, plain POSIX and C++17 (no Qt, no core), so that the command line
// stays free of Qt and the explorer's sessions, autosave, exports, animations and figures get the
// same guarantee and the same messages.
//
// All or nothing
// - A regular file (or a name not yet taken) is written to a temporary file beside the real
//   target (".NAME.XXXXXX" in the target's folder, a symbolic link resolved first, so a regular
//   file behind a link is replaced through the link). Every write() is checked, and so are the
//   final fsync() (Durability::Synced) and close(); only then does the temporary file take the
//   target's name (Synced: renamed over it and the folder synced, so a crash cannot lose a saved
//   session; Fast: the old file is moved aside first and removed after, put back if the rename
//   fails). On any failure the temporary file is removed and the old target is untouched.
// - A character device or a FIFO (/dev/null, /dev/stdout, a pipe of the shell) is never replaced:
//   it is written in place (SpecialFiles::WriteInPlace), opened without blocking (a FIFO nobody
//   reads is refused, not waited for), or refused (SpecialFiles::Refuse, e.g. the autosave). A
//   block device, a socket or a folder is always refused.
// - Messages name the file and the reason: "cannot write 'PATH': no space left on device".
//
// Signals
// - Temporary files and folders are listed in a process-wide registry while they exist. After
//   installInterruptCleanup(), SIGINT, SIGTERM and SIGHUP remove every listed one (unlink, rmdir:
//   async-signal-safe calls only) and end the process with status 128 + signal (130, 143, 129).
//   A half-written output therefore never appears under its final name.
#pragma once

#include <cstddef>
#include <string>

namespace stickslip::files {

enum class Durability {
    Fast,    // checked writes and close; no fsync (command-line outputs, exports)
    Synced,  // fsync of the file and of its folder before and after the rename (sessions)
};

enum class SpecialFiles {
    WriteInPlace,  // a character device or FIFO is written in place (never replaced)
    Refuse,        // only regular files (or new names) are written
};

// Where a write failed: the destination cannot be written at all (bad input, exit status 2 in
// both programs), or the writing itself failed (a full disk, an I/O error: exit status 1).
enum class Failure { None, Open, Write };

// strerror(error) starting in lower case: ENOSPC -> "no space left on device".
std::string reasonText(int error);

class AtomicFile {
public:
    AtomicFile() = default;
    ~AtomicFile();  // discard() unless commit() succeeded
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Prepares the destination (see the contract above). False with failure() == Open and
    // message() set when it cannot be written.
    bool open(const std::string& path, Durability durability = Durability::Fast,
              SpecialFiles special = SpecialFiles::WriteInPlace);
    // Writes all of it (EINTR retried). False with failure() == Write; later calls do nothing.
    bool write(const void* data, std::size_t size);
    bool write(const std::string& text) { return write(text.data(), text.size()); }
    // Syncs (when asked), closes and renames over the target. False with failure() == Write and
    // the temporary file removed.
    bool commit();
    // Removes the temporary file (also what the destructor does before commit()).
    void discard();

    bool isOpen() const { return fd_ >= 0; }
    bool inPlace() const { return inPlace_; }
    Failure failure() const { return failure_; }
    const std::string& message() const { return message_; }
    const std::string& path() const { return path_; }
    const std::string& temporaryPath() const { return temporaryPath_; }

private:
    bool fail(Failure failure, const std::string& reason);

    std::string path_;           // as given (in the messages)
    std::string targetPath_;     // path_ with symbolic links resolved
    std::string temporaryPath_;  // beside targetPath_
    int fd_ = -1;
    int slot_ = -1;              // in the interrupt registry
    bool inPlace_ = false;
    bool committed_ = false;
    Durability durability_ = Durability::Fast;
    Failure failure_ = Failure::None;
    std::string message_;
};

// Writes `size` bytes to `path` all or nothing. False with *failure and *message set.
bool writeFileAtomically(const std::string& path, const void* data, std::size_t size,
                         Durability durability, SpecialFiles special, Failure* failure,
                         std::string* message);

// Whether `path` can be written (the checks of AtomicFile::open, the temporary file created and
// removed again): for a program that checks its outputs before computing. "-" is always fine.
bool checkWritable(const std::string& path, SpecialFiles special, std::string* message);

// A temporary folder beside `target` (".NAME-XXXXXX"), listed in the interrupt registry; files
// are written into it with writeFile(), and commit() renames it to `target` (which may be an
// existing empty folder). Removed with its files unless committed.
class TemporaryFolder {
public:
    TemporaryFolder() = default;
    ~TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;

    bool create(const std::string& target);
    // One file inside the folder, every write and the close checked.
    bool writeFile(const std::string& name, const void* data, std::size_t size);
    bool commit();
    void discard();

    const std::string& path() const { return path_; }
    Failure failure() const { return failure_; }
    const std::string& message() const { return message_; }

private:
    bool fail(Failure failure, const std::string& what, const std::string& reason);

    std::string target_;
    std::string path_;
    int slot_ = -1;
    bool committed_ = false;
    Failure failure_ = Failure::None;
    std::string message_;
};

// A folder this run created (--export-figures into a new folder): until release(), SIGINT,
// SIGTERM and SIGHUP remove it with the files in it, as they remove a TemporaryFolder.
class InterruptRemovesFolder {
public:
    explicit InterruptRemovesFolder(const std::string& path);
    ~InterruptRemovesFolder() { release(); }
    InterruptRemovesFolder(const InterruptRemovesFolder&) = delete;
    InterruptRemovesFolder& operator=(const InterruptRemovesFolder&) = delete;
    void release();

private:
    int slot_ = -1;
};

// Installs the SIGINT / SIGTERM / SIGHUP handler described above (once; later calls do nothing).
void installInterruptCleanup();

// Removes the folder `path` and the files directly in it (no recursion). For cleaning up.
void removeFolderAndFiles(const std::string& path);

}  // namespace stickslip::files

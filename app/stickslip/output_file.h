// An output destination that never leaves a partial file behind: standard output for "-",
// otherwise the all-or-nothing writer both programs share (app/common/atomic_file.h): a temporary
// file beside the target, renamed over it only by commit(). An existing character device or FIFO
// (/dev/null, /dev/stdout, a pipe) is written in place, never replaced; a block device, socket or
// folder is refused.
#pragma once

#include "atomic_file.h"

#include <cstddef>
#include <string>

namespace stickslip::cli {

class OutputFile {
public:
    // Opens the destination ("-" is standard output). Throws UsageError when the file cannot be
    // created (missing directory, no permission, a device that cannot be written), so callers
    // open every output before computing.
    explicit OutputFile(std::string path);
    ~OutputFile();  // discards the temporary file unless commit() succeeded
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Throws RunError when the write fails (e.g. "no space left on device").
    void write(const char* data, std::size_t size);
    void write(const std::string& text) { write(text.data(), text.size()); }
    // Renames the temporary file to the target (or flushes standard output). Throws RunError.
    void commit();
    // Removes the temporary file now (also what the destructor does).
    void discard();

    bool isStandardOutput() const { return path_ == "-"; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    files::AtomicFile file_;
};

}  // namespace stickslip::cli

// An output destination that never leaves a partial file behind: standard output for "-",
// otherwise a temporary file beside the target, renamed over it only by commit(). An existing
// device or pipe (/dev/null, a FIFO) is written in place instead.
#pragma once

#include <cstddef>
#include <string>

namespace stickslip::cli {

class OutputFile {
public:
    // Opens the destination ("-" is standard output). Throws UsageError when the file cannot be
    // created (missing directory, no permission), so callers open every output before computing.
    explicit OutputFile(std::string path);
    ~OutputFile();  // discards the temporary file unless commit() succeeded
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Throws RunError when the write fails (e.g. the disk is full).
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
    std::string targetPath_;     // path_ with a symbolic link resolved
    std::string temporaryPath_;  // beside targetPath_, renamed over it by commit()
    int fd_ = -1;
    bool direct_ = false;        // a device or pipe, written in place
    bool committed_ = false;
};

}  // namespace stickslip::cli

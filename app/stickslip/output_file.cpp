#include "output_file.h"

#include "cli_error.h"

#include <cerrno>
#include <cstdio>

// POSIX (app/common/atomic_file.h) rather than QSaveFile: the command line has no Qt, and
// QSaveFile::commit() syncs the file to disk, which costs more than the whole 200,000-row simulate
// run is allowed to take. Nothing here needs crash durability (Durability::Fast); what matters is
// that an error or an interrupt never leaves a partial or stray file.

namespace stickslip::cli {

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    if (isStandardOutput()) return;
    if (!file_.open(path_, files::Durability::Fast, files::SpecialFiles::WriteInPlace))
        throw UsageError(file_.message());
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::write(const char* data, std::size_t size) {
    if (isStandardOutput()) {
        if (std::fwrite(data, 1, size, stdout) != size)
            throw RunError("cannot write to standard output: " + files::reasonText(errno));
        return;
    }
    if (!file_.write(data, size)) throw RunError(file_.message());
}

void OutputFile::commit() {
    if (isStandardOutput()) {
        if (std::fflush(stdout) != 0 || std::ferror(stdout))
            throw RunError("cannot write to standard output: " + files::reasonText(errno));
        return;
    }
    if (!file_.commit()) throw RunError(file_.message());
}

void OutputFile::discard() {
    if (!isStandardOutput()) file_.discard();
}

}  // namespace stickslip::cli

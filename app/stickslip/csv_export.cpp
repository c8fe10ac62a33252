#include "csv_export.h"

#include "cli_error.h"
#include "number_format.h"
#include "output_file.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace stickslip::cli {
namespace {

// Five numbers, a mode name of at most five characters, five commas and a newline.
constexpr std::size_t kMaxSampleRowChars = 5 * kMaxNumberChars + 16;

struct ModeNames {
    char text[3][8] = {};
    std::size_t length[3] = {};
    ModeNames() {
        for (Mode m : {Mode::Stick, Mode::SlipPositive, Mode::SlipNegative}) {
            const std::string_view n = name(m);
            const auto i = static_cast<std::size_t>(m);
            length[i] = std::min(n.size(), sizeof text[i]);
            std::memcpy(text[i], n.data(), length[i]);
        }
    }
};

// `rows` samples stored column by column (t, y, x, v, friction at stride `stride`) as CSV text;
// `buffer` has room for kMaxSampleRowChars per row. Returns the size of the text.
std::size_t formatRows(const double* values, std::size_t stride, const Mode* modes,
                       std::size_t rows, char* buffer) {
    static const ModeNames names;
    char* p = buffer;
    for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t column = 0; column < 5; ++column) {
            p = formatShortG10(p, values[column * stride + i]);
            *p++ = ',';
        }
        const auto m = static_cast<std::size_t>(modes[i]);
        std::memcpy(p, names.text[m], 8);
        p += names.length[m];
        *p++ = '\n';
    }
    return static_cast<std::size_t>(p - buffer);
}

}  // namespace

SampleCsvWriter::SampleCsvWriter(OutputFile& out) : out_(out) {
    for (Chunk& chunk : chunks_) {
        chunk.values.reset(new double[5 * kChunkRows]);
        chunk.modes.reset(new Mode[kChunkRows]);
        chunk.text.reset(new char[kChunkRows * kMaxSampleRowChars]);
    }
    out_.write(std::string("t,y,x,v,friction,mode\n"));
    current_ = &chunks_[0];
    thread_ = std::thread([this] { writeChunks(); });
}

SampleCsvWriter::~SampleCsvWriter() {
    if (thread_.joinable()) {
        failed_ = true;  // drop whatever is left
        finished_ = true;
        wakeOthers();
        thread_.join();
    }
}

template <typename Ready>
void SampleCsvWriter::waitUntil(Ready ready) {
    if (ready()) return;
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, ready);
}

void SampleCsvWriter::wakeOthers() {
    // Taking the mutex orders this with a waiter between its check and its wait.
    { std::lock_guard<std::mutex> lock(mutex_); }
    changed_.notify_all();
}

void SampleCsvWriter::add(double t, const State& z, double friction, Mode mode) {
    const std::size_t i = current_->rows;
    double* values = current_->values.get();
    values[i] = t;
    values[kChunkRows + i] = z[0];
    values[2 * kChunkRows + i] = z[1];
    values[3 * kChunkRows + i] = z[2];
    values[4 * kChunkRows + i] = friction;
    current_->modes[i] = mode;
    if (++current_->rows == kChunkRows) handOver();
}

void SampleCsvWriter::handOver() {
    const std::size_t sequence = handedOver_.load(std::memory_order_relaxed);
    // With two chunks or more already waiting, the writing thread is behind: share its work.
    const std::size_t waiting = sequence - written_.load(std::memory_order_acquire);
    current_->formatted = waiting >= 2 && !failed_;
    if (current_->formatted) {
        current_->textSize = formatRows(current_->values.get(), kChunkRows, current_->modes.get(),
                                        current_->rows, current_->text.get());
    }
    handedOver_.store(sequence + 1, std::memory_order_release);
    wakeOthers();
    // The next chunk in the ring is free once the writing thread is done with chunk
    // sequence + 1 - kChunks.
    waitUntil([&] { return written_.load(std::memory_order_acquire) + kChunks > sequence + 1; });
    current_ = &chunks_[(sequence + 1) % kChunks];
    current_->rows = 0;
}

void SampleCsvWriter::finish() {
    const std::size_t sequence = handedOver_.load(std::memory_order_relaxed);
    if (current_->rows > 0) {
        current_->formatted = false;
        handedOver_.store(sequence + 1, std::memory_order_release);
    }
    finished_ = true;
    wakeOthers();
    thread_.join();
    if (error_) std::rethrow_exception(error_);
}

void SampleCsvWriter::writeChunks() {
    for (std::size_t sequence = 0;; ++sequence) {
        waitUntil([&] {
            return handedOver_.load(std::memory_order_acquire) > sequence ||
                   finished_.load(std::memory_order_acquire);
        });
        if (handedOver_.load(std::memory_order_acquire) <= sequence) return;  // finished
        Chunk& chunk = chunks_[sequence % kChunks];
        if (!failed_) {
            try {
                if (!chunk.formatted) {
                    chunk.textSize = formatRows(chunk.values.get(), kChunkRows, chunk.modes.get(),
                                                chunk.rows, chunk.text.get());
                }
                out_.write(chunk.text.get(), chunk.textSize);
            } catch (...) {
                error_ = std::current_exception();
                failed_ = true;  // the remaining chunks are dropped; the run is cancelled
            }
        }
        written_.store(sequence + 1, std::memory_order_release);
        wakeOthers();
    }
}

void writeEventsCsv(const Trajectory& trajectory, OutputFile& out) {
    std::string text = "t,kind,y,x,v\n";
    text.reserve(text.size() + trajectory.events.size() * (4 * kMaxNumberChars + 16));
    char number[kMaxNumberChars];
    const auto append = [&](double value) { text.append(number, formatRoundTrip(number, value)); };
    for (const Event& event : trajectory.events) {
        append(event.t);
        text += ',';
        text += name(event.kind);
        for (int k = 0; k < 3; ++k) {
            text += ',';
            append(event.z[k]);
        }
        text += '\n';
    }
    out.write(text);
}

}  // namespace stickslip::cli

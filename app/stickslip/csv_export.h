// CSV files of a simulation: the samples (t,y,x,v,friction,mode) and the events (t,kind,y,x,v).
#pragma once

#include "core/trajectory.h"

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace stickslip::cli {

class OutputFile;

// Writes header "t,y,x,v,friction,mode" and then one row per sample as the simulation produces
// them (core SampleSink); numbers with 10 significant digits (formatShortG10), mode as core
// name(Mode). The samples are copied into small chunks that a second thread formats and writes
// while the simulation goes on, so that neither the samples nor the text are ever held whole;
// when that thread falls behind, the simulating thread formats the chunk it hands over itself.
// Memory stays a few chunks whatever the length of the run.
class SampleCsvWriter {
public:
    explicit SampleCsvWriter(OutputFile& out);
    ~SampleCsvWriter();  // stops the writing thread if finish() was not called
    SampleCsvWriter(const SampleCsvWriter&) = delete;
    SampleCsvWriter& operator=(const SampleCsvWriter&) = delete;

    void add(double t, const State& z, double friction, Mode mode);
    // Writes what is left and waits for the thread; throws RunError if a write failed.
    void finish();
    // Set when a write failed: give it to the simulation as its cancel flag.
    const std::atomic<bool>* failureFlag() const { return &failed_; }

private:
    // Small chunks: fresh memory pages are expensive (on virtual machines especially), so a few
    // chunks are reused round the ring rather than large buffers touched once.
    static constexpr std::size_t kChunkRows = 2048;
    static constexpr std::size_t kChunks = 4;
    struct Chunk {
        std::unique_ptr<double[]> values;  // t, y, x, v, friction; kChunkRows of each
        std::unique_ptr<Mode[]> modes;
        std::unique_ptr<char[]> text;      // the rows as CSV when `formatted`
        std::size_t rows = 0;
        std::size_t textSize = 0;
        bool formatted = false;
    };

    void handOver();     // the filling chunk is full: pass it on, take the next one
    void writeChunks();  // the writing thread
    // Blocks until ready() holds (checked first without the mutex).
    template <typename Ready>
    void waitUntil(Ready ready);
    void wakeOthers();

    OutputFile& out_;
    Chunk chunks_[kChunks];
    Chunk* current_ = nullptr;
    // A single-producer single-consumer ring: chunk number s lives in chunks_[s % kChunks].
    std::atomic<std::size_t> handedOver_{0};  // chunks passed to the writing thread
    std::atomic<std::size_t> written_{0};     // chunks it is done with
    std::atomic<bool> finished_{false};       // no more chunks will be handed over
    std::atomic<bool> failed_{false};
    std::mutex mutex_;  // only for blocking; the ring itself is the atomics above
    std::condition_variable changed_;
    std::exception_ptr error_;
    std::thread thread_;
};

// Header "t,kind,y,x,v", then one row per event; kind as core name(EventKind); numbers with full
// (round-trip) precision, since event times and states are located to ~1e-13.
void writeEventsCsv(const Trajectory& trajectory, OutputFile& out);

}  // namespace stickslip::cli

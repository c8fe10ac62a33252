// The loop the analyses share their work with (core/parallel.h): every index once whatever the
// count and the threads, one thread in order on the caller, the caller one of the workers, the
// first exception on the caller after every thread ended, and no new index once cancelled.
#include "core/parallel.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace stickslip;

namespace {

// Waits (at most 10 s) until `entered` reaches `n`: bodies that meet here ran at the same time.
bool meet(std::atomic<int>& entered, int n) {
    ++entered;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (entered.load() < n) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::yield();
    }
    return true;
}

}  // namespace

class TestParallel : public QObject {
    Q_OBJECT
private slots:
    void everyIndexOnce_data() {
        QTest::addColumn<int>("count");
        QTest::addColumn<int>("threads");
        for (int count : {0, 1, 2, 3, 7, 64, 1000})
            for (int threads : {-1, 0, 1, 2, 3, 8})
                QTest::addRow("count %d, threads %d", count, threads) << count << threads;
    }

    void everyIndexOnce() {
        QFETCH(int, count);
        QFETCH(int, threads);
        const auto n = static_cast<std::size_t>(count);
        std::unique_ptr<std::atomic<int>[]> visits(new std::atomic<int>[n + 1]);
        for (std::size_t i = 0; i <= n; ++i) visits[i] = 0;
        std::atomic<int> outside{0};
        parallelFor(n, threads, [&](std::size_t i) {
            if (i >= n) ++outside;
            else ++visits[i];
        });
        QCOMPARE(outside.load(), 0);
        for (std::size_t i = 0; i < n; ++i)
            QVERIFY2(visits[i] == 1, qPrintable(QString("index %1 run %2 times").arg(i).arg(visits[i].load())));
    }

    void threadCount() {
        const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
        QCOMPARE(parallelThreads(1, 100), 1);
        QCOMPARE(parallelThreads(3, 100), 3);
        QCOMPARE(parallelThreads(8, 3), 3);  // no more threads than indices
        QCOMPARE(parallelThreads(0, 100000), std::min(cores, 100000));
        QCOMPARE(parallelThreads(-1, 100000), std::min(cores, 100000));
        QCOMPARE(parallelThreads(4, 0), 1);
        QCOMPARE(parallelThreads(0, 1), 1);
    }

    void oneThreadRunsInOrderOnTheCaller_data() {
        QTest::addColumn<int>("count");
        QTest::addColumn<int>("threads");
        QTest::newRow("one thread") << 50 << 1;
        QTest::newRow("one index, eight threads") << 1 << 8;
    }

    void oneThreadRunsInOrderOnTheCaller() {
        QFETCH(int, count);
        QFETCH(int, threads);
        const std::thread::id caller = std::this_thread::get_id();
        std::vector<std::size_t> order;
        std::vector<std::thread::id> ran;  // no lock: with one thread the bodies follow each other
        parallelFor(static_cast<std::size_t>(count), threads, [&](std::size_t i) {
            order.push_back(i);
            ran.push_back(std::this_thread::get_id());
        });
        QCOMPARE(order.size(), static_cast<std::size_t>(count));
        for (std::size_t i = 0; i < order.size(); ++i) {
            QCOMPARE(order[i], i);
            QVERIFY(ran[i] == caller);
        }
    }

    void callerIsOneOfTheWorkers() {
        // Two indices on two threads, each body waiting for the other: they run at the same
        // time, one of them on the calling thread.
        const std::thread::id caller = std::this_thread::get_id();
        std::atomic<int> entered{0};
        std::atomic<int> met{0};
        std::mutex lock;
        std::set<std::thread::id> ran;
        parallelFor(2, 2, [&](std::size_t) {
            if (meet(entered, 2)) ++met;
            const std::lock_guard<std::mutex> guard(lock);
            ran.insert(std::this_thread::get_id());
        });
        QCOMPARE(met.load(), 2);
        QCOMPARE(ran.size(), std::size_t(2));
        QVERIFY(ran.count(caller) == 1);
    }

    void exceptionReachesTheCaller_data() {
        QTest::addColumn<int>("threads");
        QTest::newRow("one thread") << 1;
        QTest::newRow("two threads") << 2;
        QTest::newRow("four threads") << 4;
    }

    void exceptionReachesTheCaller() {
        QFETCH(int, threads);
        std::atomic<int> running{0};
        std::atomic<int> started{0};
        std::string message;
        try {
            parallelFor(200, threads, [&](std::size_t i) {
                ++running;
                ++started;
                if (i == 5) {
                    --running;
                    throw std::runtime_error("index 5");
                }
                std::this_thread::sleep_for(std::chrono::microseconds(200));
                --running;
            });
        } catch (const std::runtime_error& e) {
            message = e.what();
            // Every thread has ended: no body is still running.
            QCOMPARE(running.load(), 0);
        }
        QCOMPARE(message, std::string("index 5"));
        // After the exception no new index is handed out.
        if (threads == 1) QCOMPARE(started.load(), 6);
        else QVERIFY2(started.load() < 200, qPrintable(QString::number(started.load())));
    }

    void firstOfManyExceptions() {
        // Every body throws; one exception arrives, that of an index that ran, whatever the type.
        std::atomic<int> ran{0};
        int caught = -1;
        try {
            parallelFor(100, 4, [&](std::size_t i) {
                ++ran;
                throw static_cast<int>(i);
            });
        } catch (int i) {
            caught = i;
        }
        QVERIFY(caught >= 0 && caught < 100);
        QVERIFY(ran.load() >= 1 && ran.load() <= 4);  // each thread stops after its first
    }

    void cancelledTokenStartsNoNewIndex_data() {
        QTest::addColumn<int>("threads");
        QTest::newRow("one thread") << 1;
        QTest::newRow("two threads") << 2;
        QTest::newRow("three threads") << 3;
    }

    void cancelledTokenStartsNoNewIndex() {
        QFETCH(int, threads);
        std::atomic<bool> stop{false};
        const CancelToken token(&stop);
        std::atomic<int> afterStop{0};
        std::atomic<int> visited{0};
        parallelFor(1000, threads, [&](std::size_t i) {
            if (stop.load()) ++afterStop;
            ++visited;
            if (i == 9) stop = true;
            else std::this_thread::sleep_for(std::chrono::microseconds(100));
        }, token);
        if (threads == 1) QCOMPARE(visited.load(), 10);
        // A thread that asked the token just before it was cancelled may start one more body.
        QVERIFY2(afterStop.load() <= threads - 1, qPrintable(QString::number(afterStop.load())));
        QVERIFY(visited.load() < 1000);
        // A token cancelled from the start: nothing runs.
        int none = 0;
        parallelFor(10, threads, [&](std::size_t) { ++none; }, token);
        QCOMPARE(none, 0);
    }

    void constAndTemporaryBodies() {
        std::atomic<int> sum{0};
        const auto add = [&](std::size_t i) { sum += static_cast<int>(i); };
        parallelFor(10, 2, add);
        parallelFor(10, 2, [&](std::size_t i) { sum += static_cast<int>(i); });
        QCOMPARE(sum.load(), 90);
    }
};

QTEST_GUILESS_MAIN(TestParallel)
#include "tst_parallel.moc"

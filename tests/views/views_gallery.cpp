// Not a test: exports every view of the PD and PID test scenes (and the PID scene before its map
// arrived) to PNG, for looking at the views by eye:
//   views_gallery <output dir> [width height [dpi [all]]]
// With "all", SVG and PDF are written beside each PNG.
#include "tests/views/viewscenes.h"

#include "ui/output/export.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/plots/phase_xv_view.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QTextStream>

#include <memory>

using namespace stickslip;
using namespace stickslip::ui;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const QStringList args = app.arguments();
    const QString outDir = args.size() > 1 ? args.at(1) : QStringLiteral("views-gallery");
    const QSize size = args.size() > 3 ? QSize(args.at(2).toInt(), args.at(3).toInt()) : QSize(1600, 1000);
    const int dpi = args.size() > 4 ? args.at(4).toInt() : defaultExportDpi;
    const bool allFormats = args.size() > 5 && args.at(5) == QLatin1String("all");
    QDir().mkpath(outDir);
    QTextStream out(stdout);

    const ScenePtr pd = testscenes::pdScene();
    const ScenePtr pid = testscenes::pidScene();
    const std::pair<const char*, ScenePtr> scenes[] = {
        {"pd", pd},
        {"pid", pid},
        {"pid-nomap", testscenes::pidSceneWithoutMap(pid)},
        {"coulomb", testscenes::pidScene("table3-b2")},
        {"exponential", testscenes::pidScene("table5-b0-v0.05")}};
    // Scenes other than pd and pid: only the views that differ with them.
    auto wanted = [](const QString& label, const QString& name) {
        if (label == QLatin1String("pd") || label == QLatin1String("pid")) return true;
        if (label == QLatin1String("pid-nomap")) return name == QLatin1String("iteration-map");
        return name == QLatin1String("iteration-map") || name == QLatin1String("friction-law") ||
               name == QLatin1String("time");
    };
    int failures = 0;
    for (const auto& [label, scene] : scenes) {
        for (const QString& name : viewNames()) {
            if (!wanted(QLatin1String(label), name)) continue;
            std::unique_ptr<View> view(createView(name));
            QElapsedTimer timer;
            timer.start();
            view->setScene(scene);
            const qint64 setSceneMs = timer.restart();
            const QString file = QDir(outDir).filePath(QStringLiteral("%1-%2.png").arg(QLatin1String(label), name));
            QString error;
            if (!exportView(*view, file, size, dpi, &error)) {
                out << "FAILED " << file << ": " << error << "\n";
                ++failures;
            } else {
                out << file << "  (setScene " << setSceneMs << " ms, export " << timer.elapsed() << " ms)\n";
            }
            for (const char* suffix : {"svg", "pdf"}) {
                if (!allFormats) break;
                QString other = file;
                other.replace(QStringLiteral(".png"), QStringLiteral(".") + QLatin1String(suffix));
                timer.restart();
                if (!exportView(*view, other, size, dpi, &error)) {
                    out << "FAILED " << other << ": " << error << "\n";
                    ++failures;
                } else {
                    out << other << "  (" << timer.elapsed() << " ms)\n";
                }
            }
        }
    }
    // The (x, v) plane with its direction field, for both scenes.
    for (const auto& [label, scene] : {std::pair<const char*, ScenePtr>{"pd", pd}, {"pid", pid}}) {
        PhaseXVView view;
        view.setDirectionFieldVisible(true);
        view.setScene(scene);
        const QString file = QDir(outDir).filePath(QStringLiteral("%1-phase-xv-field.png").arg(QLatin1String(label)));
        QString error;
        if (!exportView(view, file, size, dpi, &error)) {
            out << "FAILED " << file << ": " << error << "\n";
            ++failures;
        } else {
            out << file << "\n";
        }
    }
    return failures ? 1 : 0;
}

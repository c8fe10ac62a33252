// stickslip-explorer: the window, or one view rendered headless (--export).
//
// Exit status: 0 done; 2 bad input or no display (exactly one line on stderr,
// "stickslip-explorer: <problem>", and no file written); 1 the export itself failed.
#include "explorer_options.h"

#include "ui/computeworker.h"
#include "ui/explorermodel.h"
#include "ui/export.h"
#include "ui/mainwindow.h"
#include "ui/view.h"

#include "core/presets.h"

#include <QApplication>
#include <QFont>
#include <QIcon>
#include <QImage>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace {

constexpr auto programName = "stickslip-explorer";

int fail(const QString& message, int status = 2) {
    QString line = message.simplified();  // one line, whatever the message holds
    std::fprintf(stderr, "%s: %s\n", programName, line.toLocal8Bit().constData());
    return status;
}

bool envSet(const char* name) { return !qEnvironmentVariableIsEmpty(name); }

// Harmless noise of the offscreen platform that would break "one line on stderr".
void quietHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type != QtFatalMsg && type != QtCriticalMsg &&
        (message.contains(QLatin1String("XDG_RUNTIME_DIR")) ||
         message.contains(QLatin1String("propagateSizeHints")) || type == QtDebugMsg || type == QtInfoMsg))
        return;
    const QByteArray text = qFormatLogMessage(type, context, message).toLocal8Bit();
    std::fprintf(stderr, "%s\n", text.constData());
}

int exportHeadless(const stickslip::explorer::ExplorerOptions& o) {
    using namespace stickslip;
    std::unique_ptr<ui::View> view(ui::createView(o.view));
    if (!view) return fail(QStringLiteral("unknown --view '%1'").arg(o.view));

    ui::ComputeRequest request;
    request.parameters = o.parameters;
    request.simulation = o.simulation;
    request.initialState = o.initialState;
    request.wantMap = view->needsMap();
    request.mapThreads = 2;  // nothing else runs: use the cores
    if (const Preset* p = findPreset(o.preset.toStdString()); p && !p->paperCase.empty())
        if (const PaperCase* c = findPaperCase(p->paperCase);
            c && ui::sameParameters(c->parameters(), o.parameters))
            request.paperCase = *c;
    request.generation = 1;

    ui::ScenePtr scene;
    try {
        scene = ui::computeScene(request);
    } catch (const std::exception& e) {
        return fail(QStringLiteral("computation failed: %1").arg(QString::fromUtf8(e.what())), 1);
    }
    if (!scene) return fail(QStringLiteral("computation was cancelled"), 1);

    view->resize(o.size);
    view->setScene(scene);
    QString error;
    if (!ui::exportView(*view, o.exportFile, o.size, o.dpi, &error))
        return fail(error.isEmpty() ? QStringLiteral("export to %1 failed").arg(o.exportFile) : error, 1);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace stickslip;
    using Mode = explorer::ExplorerOptions::Mode;

    QCoreApplication::setApplicationName(QString::fromLatin1(programName));
    QCoreApplication::setOrganizationName(QStringLiteral("stickslip"));
    QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));

    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
    QString error;
    const std::optional<explorer::ExplorerOptions> parsed =
        explorer::parseExplorerOptions(arguments, &error);
    if (!parsed) return fail(error);
    const explorer::ExplorerOptions& o = *parsed;

    switch (o.mode) {
    case Mode::Help:
        std::fputs(o.helpText.toLocal8Bit().constData(), stdout);
        return 0;
    case Mode::Version:
        std::printf("%s %s\n", programName, "0.1.0");
        return 0;
    case Mode::ListPresets:
        for (const Preset& p : presets()) std::printf("%s\n", p.name.c_str());
        return 0;
    default:
        break;
    }

    const bool headless = o.mode == Mode::Export || o.mode == Mode::ListViews;
    if (headless) {
        // Before QApplication exists: no display is needed, whatever the environment says.
        qputenv("QT_QPA_PLATFORM", "offscreen");
        qInstallMessageHandler(quietHandler);
    } else if (!envSet("DISPLAY") && !envSet("WAYLAND_DISPLAY") && !envSet("QT_QPA_PLATFORM") &&
               !o.platformGiven) {
        return fail(QStringLiteral("no display available; run under a desktop or xvfb-run, or "
                                   "export headless with --export FILE --view NAME"));
    }

    QApplication app(argc, argv);
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")));

    if (o.mode == Mode::ListViews) {
        for (const QString& name : ui::viewNames()) std::printf("%s\n", name.toLocal8Bit().constData());
        return 0;
    }
    if (o.mode == Mode::Export) return exportHeadless(o);

    // The window. Projector-sized text for the panels (the plots size their own fonts).
    QFont font = QApplication::font();
    if (font.pointSizeF() < 11.0) {
        font.setPointSizeF(11.0);
        QApplication::setFont(font);
    }

    ui::ExplorerModel model;
    if (!o.preset.isEmpty()) model.applyPreset(o.preset);
    model.setAll(o.parameters, o.simulation, o.initialState);
    ui::MainWindow window(&model);
    window.show();

    if (!o.screenshot.isEmpty()) {
        // Grab once the first complete scene is drawn (a short settle for the layout), then quit.
        const QString file = o.screenshot;
        auto* poll = new QTimer(&window);
        poll->setInterval(100);
        QObject::connect(poll, &QTimer::timeout, &window, [&window, &model, poll, file] {
            if (model.busy() || !model.scene()) return;
            poll->stop();
            QTimer::singleShot(700, &window, [&window, file] {
                const QImage image = window.grab().toImage();
                if (!image.save(file))
                    std::fprintf(stderr, "%s: cannot write %s\n", programName,
                                 file.toLocal8Bit().constData());
                QApplication::quit();
            });
        });
        poll->start();
    }
    return app.exec();
}

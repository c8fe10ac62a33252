// stickslip-explorer: the window, one view rendered headless (--export), or the paper's figures
// (--export-figures).
//
// Exit status: 0 done; 2 bad input, an output that cannot be written at all, or no display
// (exactly one line on stderr, "stickslip-explorer: <problem>", and no file written); 1 the export
// itself failed (a full disk, a run that failed numerically: one line); 130 / 143 / 129 after
// SIGINT / SIGTERM / SIGHUP (the temporary file or folder of the write removed).
#include "display_check.h"
#include "explorer_options.h"

#include "ui/output/animation.h"
#include "ui/model/autosave.h"
#include "ui/compute/compute_worker.h"
#include "ui/model/explorer_model.h"
#include "ui/output/export.h"
#include "ui/output/figures.h"
#include "ui/window/main_window.h"
#include "ui/persist/settings.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"
#include "ui/views/frame/analysis_plot_view.h"
#include "ui/window/analysis_controller.h"

#include "core/presets.h"
#include "core/trajectory.h"
#include "ui/persist/file_writer.h"
#include "atomic_file.h"

#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QFont>
#include <QIcon>
#include <QImage>
#include <QTimer>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#if defined(__unix__)
#include <unistd.h>
#endif
#include <memory>
#include <optional>
#include <vector>

namespace {

constexpr auto programName = "stickslip-explorer";

int fail(const QString& message, int status = 2) {
    QString line = message.simplified();  // one line, whatever the message holds
    std::fprintf(stderr, "%s: %s\n", programName, line.toLocal8Bit().constData());
    return status;
}

bool envSet(const char* name) { return !qEnvironmentVariableIsEmpty(name); }

// What went to standard output must have arrived: --help into a full disk is a failure (1).
int flushStandardOutput(int status) {
    if (std::fflush(stdout) != 0 || std::ferror(stdout))
        return fail(QStringLiteral("cannot write to standard output: %1")
                        .arg(QString::fromLocal8Bit(stickslip::files::reasonText(errno ? errno : EIO).c_str())),
                    status == 0 ? 1 : status);
    return status;
}

// A run that failed numerically (a NaN or infinity, the step underflowing): the picture is still
// written, with the failure in its caption, and the export says so with status 1.
int reportNumericalFailure(const stickslip::ui::Scene& scene, const QString& file) {
    using stickslip::StopReason;
    const StopReason reason = scene.main->stopReason;
    if (reason != StopReason::NonFinite && reason != StopReason::StepUnderflow)
        return 0;
    return fail(QStringLiteral("the run failed numerically (%1); %2 was written with the failure in its caption")
                    .arg(QString::fromStdString(stickslip::describeStop(*scene.main)), file),
                1);
}

// Harmless noise of the offscreen platform that would break "one line on stderr".
void quietHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type != QtFatalMsg && type != QtCriticalMsg &&
        (message.contains(QLatin1String("XDG_RUNTIME_DIR")) ||
         message.contains(QLatin1String("propagateSizeHints")) || type == QtDebugMsg || type == QtInfoMsg))
        return;
    const QByteArray text = qFormatLogMessage(type, context, message).toLocal8Bit();
    std::fprintf(stderr, "%s\n", text.constData());
}

QString noDisplayMessage(const QString& detail = {}) {
    QString text = QStringLiteral("no display available");
    if (!detail.isEmpty()) text += QStringLiteral(" (%1)").arg(detail);
    return text + QStringLiteral("; run under a desktop or xvfb-run, or export headless with "
                                 "--export FILE --view NAME");
}

// Why the window cannot open, when that can be told before QApplication exists; nullopt when it
// may open (or only Qt can tell). The X server behind DISPLAY is probed only for the xcb platform.
std::optional<QString> displayProblem(const stickslip::explorer::ExplorerOptions& o) {
    using namespace stickslip::explorer;
    const QString platformEnv = qEnvironmentVariable("QT_QPA_PLATFORM");
    const bool wayland = envSet("WAYLAND_DISPLAY");
    if (!o.platformGiven && platformEnv.isEmpty() && !envSet("DISPLAY") && !wayland) return QString();
    if (!platformWouldBeXcb(o.platform, platformEnv, wayland)) return std::nullopt;
    const bool option = !o.display.isEmpty();
    const QString display = option ? o.display : qEnvironmentVariable("DISPLAY");
    if (display.isEmpty()) return QString();
    if (probeX11Display(display) == DisplayProbe::NoAnswer)
        return option ? QStringLiteral("nothing answers on -display %1").arg(display)
                      : QStringLiteral("nothing answers on DISPLAY=%1").arg(display);
    return std::nullopt;
}

// While QApplication opens the platform plugin: Qt's own lines about it (category qt.qpa.*) are
// held back; if it gives up (qFatal "no Qt platform plugin could be initialized"), one line of ours
// and exit status 2 instead of Qt's several lines and an abort. Held lines are replayed once the
// application exists.
struct HeldMessage {
    QtMsgType type;
    QByteArray file, function, category;
    int line;
    QString text;
};
std::vector<HeldMessage> heldMessages;
QtMessageHandler previousHandler = nullptr;

void replayHeld() {
    for (const HeldMessage& m : heldMessages) {
        const QMessageLogContext context(m.file.isEmpty() ? nullptr : m.file.constData(), m.line,
                                         m.function.isEmpty() ? nullptr : m.function.constData(),
                                         m.category.isEmpty() ? nullptr : m.category.constData());
        previousHandler(m.type, context, m.text);
    }
    heldMessages.clear();
}

// Xlib, under Qt's xcb plugin, writes a refusing server's reason ("Authorization required, but
// no authorization protocol specified") straight to stderr: while QApplication starts, stderr goes
// to a temporary file, copied back once the application exists.
struct StderrCapture {
    int saved = -1;
    std::FILE* file = nullptr;

    void start() {
#if defined(__unix__)
        std::fflush(stderr);
        file = std::tmpfile();
        saved = file ? ::dup(STDERR_FILENO) : -1;
        if (saved < 0 || ::dup2(::fileno(file), STDERR_FILENO) < 0) stop(false);
#endif
    }
    // Restores stderr; returns what was written meanwhile (copied to stderr when `replay`).
    QByteArray stop(bool replay) {
        QByteArray text;
#if defined(__unix__)
        std::fflush(stderr);
        if (saved >= 0) {
            ::dup2(saved, STDERR_FILENO);
            ::close(saved);
            saved = -1;
        }
        if (file) {
            std::rewind(file);
            char buffer[4096];
            for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;)
                text.append(buffer, qsizetype(n));
            std::fclose(file);
            file = nullptr;
        }
        if (replay && !text.isEmpty()) {
            std::fwrite(text.constData(), 1, std::size_t(text.size()), stderr);
            std::fflush(stderr);
        }
#else
        Q_UNUSED(replay);
#endif
        return text;
    }
};
StderrCapture startupStderr;

void startupHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    const QByteArray category(context.category ? context.category : "");
    // Installed only while QApplication is constructed: any fatal message there means the display
    // cannot be used (the platform plugin failed, or an X server that accepted the connection
    // dropped it), which is the one-line "no display" message and status 2, never an abort.
    if (type == QtFatalMsg) {
        (void)message;
        const QString written = QString::fromLocal8Bit(startupStderr.stop(false)).simplified();
        QString detail;
        for (const HeldMessage& m : heldMessages)
            if (m.category == "qt.qpa.xcb") {
                detail = QStringLiteral("Qt: %1").arg(m.text);
                break;
            }
        if (!written.isEmpty())
            detail += (detail.isEmpty() ? QString() : QStringLiteral(": ")) + written;
        fail(noDisplayMessage(detail));
        std::fflush(stderr);
        std::_Exit(2);
    }
    if (type != QtFatalMsg && category.startsWith("qt.qpa")) {
        heldMessages.push_back({type, QByteArray(context.file), QByteArray(context.function), category,
                                context.line, message});
        return;
    }
    replayHeld();
    previousHandler(type, context, message);
}

// The scene of the model options, computed in this thread; nullptr after a failure (reported).
stickslip::ui::ScenePtr headlessScene(const stickslip::explorer::ExplorerOptions& o, bool wantMap, int* status) {
    using namespace stickslip;
    ui::ComputeRequest request;
    if (!o.sessionFile.isEmpty()) {
        // The session's model, launched states and cobweb start, exactly as the window shows them.
        ui::ExplorerModel model;
        QString why;
        if (!model.loadSession(o.sessionFile, &why)) {
            *status = fail(QStringLiteral("session refused: %1").arg(why));
            return nullptr;
        }
        request = model.currentRequest();
    } else {
        request.parameters = o.parameters;
        request.simulation = o.simulation;
        request.initialState = o.initialState;
        if (const Preset* p = findPreset(o.preset.toStdString()); p && !p->paperCase.empty())
            if (const PaperCase* c = findPaperCase(p->paperCase);
                c && ui::sameParameters(c->parameters(), o.parameters))
                request.paperCase = *c;
    }
    request.wantMap = wantMap;
    request.mapThreads = 2;  // nothing else runs: use the cores
    request.generation = 1;

    ui::ScenePtr scene;
    try {
        scene = ui::computeScene(request);
    } catch (const std::exception& e) {
        *status = fail(QStringLiteral("computation failed: %1").arg(QString::fromUtf8(e.what())), 1);
        return nullptr;
    }
    if (!scene) *status = fail(QStringLiteral("computation was cancelled"), 1);
    return scene;
}

int exportHeadless(const stickslip::explorer::ExplorerOptions& o) {
    using namespace stickslip;
    std::unique_ptr<ui::View> view(ui::createView(o.view));
    if (!view) return fail(QStringLiteral("unknown --view '%1'").arg(o.view));
    int status = 0;
    const ui::ScenePtr scene = headlessScene(o, view->needsMap(), &status);
    if (!scene) return status;

    view->resize(o.size);
    view->setScene(scene);
    // The sweep and the atlas draw a job's result: computed here first by their controller, with
    // the view's default settings (a model they cannot sweep is drawn with the reason, as the map
    // view does).
    ui::AnalysisController analyses;
    if (analyses.attach(view.get())) {
        auto* analysis = qobject_cast<ui::AnalysisPlotView*>(view.get());
        analysis->setAutoRun(false);
        analyses.runToCompletion(analysis);
    }
    QString error;
    if (!ui::exportView(*view, o.exportFile, o.size, o.dpi, &error))
        return fail(error.isEmpty() ? QStringLiteral("export to %1 failed").arg(o.exportFile) : error, 1);
    return reportNumericalFailure(*scene, o.exportFile);
}

// The paper's figures and tables into o.figuresDir (checked writable by the parser).
int exportFigures(const stickslip::explorer::ExplorerOptions& o) {
    QString error;
    // A folder this run creates is removed again when the export fails (with what it wrote).
    const bool existed = QFileInfo::exists(o.figuresDir);
    auto removeCreated = [&](const QStringList& written) {
        if (existed) return;
        for (const QString& f : written) QFile::remove(f);
        QDir().rmdir(o.figuresDir);
    };
    if (!stickslip::ui::preparePaperFiguresDir(o.figuresDir, &error)) {
        removeCreated({});
        return fail(error);
    }
    // A signal during the export removes a folder it created, with what is in it.
    std::optional<stickslip::files::InterruptRemovesFolder> onSignal;
    if (!existed) onSignal.emplace(QFileInfo(o.figuresDir).absoluteFilePath().toStdString());
    QStringList written;
    if (!stickslip::ui::exportPaperFigures(o.figuresDir, o.figureFormats, o.size, o.dpi, &error, &written)) {
        if (onSignal) onSignal->release();
        removeCreated(written);
        return fail(error, 1);
    }
    return 0;
}

// --preset and the model options as a session file.
int saveSession(const stickslip::explorer::ExplorerOptions& o) {
    stickslip::ui::ExplorerModel model;
    if (!o.preset.isEmpty()) model.applyPreset(o.preset);
    if (!model.setAll(o.parameters, o.simulation, o.initialState))
        return fail(QStringLiteral("the model options were refused"));
    if (o.saveSessionFile == QLatin1String("-")) {
        // Standard output: the text as it is, the flush checked.
        const QByteArray text = stickslip::ui::sessionToText(model.currentSession());
        std::fwrite(text.constData(), 1, std::size_t(text.size()), stdout);
        return flushStandardOutput(0);
    }
    QString error;
    stickslip::files::Failure failure = stickslip::files::Failure::None;
    if (!stickslip::ui::writeFileAtomically(o.saveSessionFile, stickslip::ui::sessionToText(model.currentSession()),
                                            stickslip::files::Durability::Synced,
                                            stickslip::files::SpecialFiles::WriteInPlace, &error, &failure))
        return fail(error, failure == stickslip::files::Failure::Open ? 2 : 1);
    return 0;
}

int exportAnimationHeadless(const stickslip::explorer::ExplorerOptions& o) {
    using namespace stickslip;
    std::vector<std::unique_ptr<ui::View>> owned;
    std::vector<ui::View*> views;
    bool wantMap = false;
    for (const QString& name : o.animationViews) {
        owned.emplace_back(ui::createView(name));
        if (!owned.back()) return fail(QStringLiteral("unknown --view '%1'").arg(name));
        views.push_back(owned.back().get());
        wantMap = wantMap || owned.back()->needsMap();
    }
    int status = 0;
    const ui::ScenePtr scene = headlessScene(o, wantMap, &status);
    if (!scene) return status;
    const QSize cell(std::max(16, o.size.width() / int(views.size())), o.size.height());
    for (ui::View* v : views) {
        v->resize(cell);
        v->setScene(scene);
    }
    ui::AnimationSettings settings;
    settings.fps = o.fps;
    settings.speed = o.speed;
    settings.duration = o.duration;
    settings.size = o.size;
    settings.dpi = o.dpi;
    QString error;
    if (!ui::exportAnimation(views, *scene, settings, o.exportFile, &error))
        return fail(error.isEmpty() ? QStringLiteral("animation export to %1 failed").arg(o.exportFile) : error, 1);
    return reportNumericalFailure(*scene, o.exportFile);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace stickslip;
    using Mode = explorer::ExplorerOptions::Mode;
    // A peer that closes its end (an X server that accepts the connection and drops it, a closed
    // pipe on stdout) makes a write fail with EPIPE instead of killing the process: the failure is
    // then reported like any other (the one-line "no display" message and status 2).
    std::signal(SIGPIPE, SIG_IGN);
    // SIGINT, SIGTERM, SIGHUP during a write: its temporary file or folder is removed and the exit
    // status is 128 + the signal (app/common/atomic_file.h); the target is never half written.
    files::installInterruptCleanup();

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
        return flushStandardOutput(0);
    case Mode::Version:
        std::printf("%s %s\n", programName, "0.1.0");
        return flushStandardOutput(0);
    case Mode::ListPresets:
        for (const Preset& p : presets()) std::printf("%s\n", p.name.c_str());
        return flushStandardOutput(0);
    default:
        break;
    }

    const bool headless = o.mode == Mode::Export || o.mode == Mode::ExportAnimation ||
                          o.mode == Mode::ExportFigures || o.mode == Mode::SaveSession ||
                          o.mode == Mode::ListViews;
    if (headless) {
        // Before QApplication exists: no display is needed, whatever the environment says.
        qputenv("QT_QPA_PLATFORM", "offscreen");
        qInstallMessageHandler(quietHandler);
    } else if (const std::optional<QString> problem = displayProblem(o)) {
        return fail(noDisplayMessage(*problem));
    } else {
        previousHandler = qInstallMessageHandler(startupHandler);
        startupStderr.start();
    }

    QApplication app(argc, argv);
    if (!headless) {
        startupStderr.stop(true);
        qInstallMessageHandler(previousHandler);
        replayHeld();
    }
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/stickslip/icons/stickslip-explorer.svg")));
    // The installed desktop entry's id (resources/, cmake/Install.cmake): desktops match the
    // window to its menu entry and icon by it (the Wayland app id).
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.stickslip.Explorer"));

    // Every view and export takes its colours from the current theme (the window may take the
    // saved one instead, below).
    if (o.theme) ui::setCurrentTheme(*o.theme);

    if (o.mode == Mode::ListViews) {
        for (const QString& name : ui::viewNames()) std::printf("%s\n", name.toLocal8Bit().constData());
        return flushStandardOutput(0);
    }
    // Every output is checked writable before anything is computed: an unwritable path is bad
    // input (status 2), as in stickslip; a write that fails later is status 1.
    for (const QString& target : {o.mode == Mode::Export || o.mode == Mode::ExportAnimation ? o.exportFile : QString(),
                                  o.mode == Mode::SaveSession && o.saveSessionFile != QLatin1String("-") ? o.saveSessionFile
                                                                                                      : QString()}) {
        if (target.isEmpty() || (o.mode == Mode::ExportAnimation &&
                                 ui::animationFormat(target, nullptr) != ui::AnimationFormat::Gif))
            continue;
        QString why;
        if (!ui::checkWritable(target, files::SpecialFiles::WriteInPlace, &why)) return fail(why);
    }
    if (o.mode == Mode::Export) return exportHeadless(o);
    if (o.mode == Mode::ExportAnimation) return exportAnimationHeadless(o);
    if (o.mode == Mode::ExportFigures) return exportFigures(o);
    if (o.mode == Mode::SaveSession) return saveSession(o);

    // The window. Projector-sized text for the panels (the plots size their own fonts).
    QFont font = QApplication::font();
    if (font.pointSizeF() < 11.0) {
        font.setPointSizeF(11.0);
        QApplication::setFont(font);
    }

    ui::ExplorerModel model;
    if (!o.preset.isEmpty()) model.applyPreset(o.preset);
    model.setAll(o.parameters, o.simulation, o.initialState);
    if (!o.sessionFile.isEmpty()) {
        QString why;
        if (!model.loadSession(o.sessionFile, &why)) return fail(QStringLiteral("session refused: %1").arg(why));
    }
    // The user's geometry, layout, directory and recent sessions; not for a scripted screenshot,
    // which must look the same on every machine. (Declared first: it outlives the window.)
    ui::ExplorerSettings settings;
    // The theme before the window builds its views: --theme for this run, else the saved one.
    if (!o.theme && o.screenshot.isEmpty()) ui::setCurrentTheme(settings.theme());
    ui::MainWindow window(&model);
    if (o.screenshot.isEmpty()) window.useSettings(&settings);
    if (o.screenshot.isEmpty()) {
        // A crash-safe copy of unsaved work (ui/model/autosave.h); offered back at the next start.
        window.useAutosave(ui::Autosave::defaultFile());
    }
    if (!o.sessionFile.isEmpty()) window.adoptSessionFile(QFileInfo(o.sessionFile).absoluteFilePath());
    window.show();
    if (o.screenshot.isEmpty()) QTimer::singleShot(0, &window, [&window] { window.offerRestore(); });
    // After the window's first layout pass has sized the docks (queued by its show event), so
    // that leaving the presentation layout returns to the sized default.
    if (o.presentation)
        QTimer::singleShot(0, &window, [&window] { window.setPresentationLayout(true); });
    if (o.presentationMode)
        QTimer::singleShot(0, &window, [&window] { window.setPresentationMode(true); });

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
                // Encoded in memory, then written all or nothing like every other output.
                QByteArray bytes;
                QBuffer buffer(&bytes);
                buffer.open(QIODevice::WriteOnly);
                QString why = QStringLiteral("cannot write '%1': PNG encoding failed").arg(file);
                if (!image.save(&buffer, "PNG") ||
                    !ui::writeFileAtomically(file, bytes, files::Durability::Fast,
                                             files::SpecialFiles::WriteInPlace, &why))
                    fail(why, 1);
                QApplication::quit();
            });
        });
        poll->start();
    }
    return app.exec();
}

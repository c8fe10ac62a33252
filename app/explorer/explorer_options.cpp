#include "explorer_options.h"

#include "model_options.h"
#include "usage_error.h"

#include "ui/output/animation.h"
#include "ui/output/export.h"
#include "ui/style/style.h"
#include "ui/views/frame/view.h"
#include "ui/views/view_factory.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>

namespace stickslip::explorer {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

struct Fail {
    QString message;
};

// --size WxH and --dpi N, for both exports.
void parseSizeAndDpi(const QCommandLineParser& parser, const QCommandLineOption& sizeOpt,
                     const QCommandLineOption& dpiOpt, ExplorerOptions& r) {
    if (parser.isSet(sizeOpt)) {
        static const QRegularExpression re(QStringLiteral("^([0-9]{1,5})x([0-9]{1,5})$"));
        const QRegularExpressionMatch m = re.match(parser.value(sizeOpt));
        const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
        const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
        if (!m.hasMatch() || w < 16 || h < 16 || w > 16000 || h > 16000 || double(w) * h > 1e8)
            throw Fail{QStringLiteral("--size expects WxH in pixels, each 16..16000 and at most 100000000 "
                                          "pixels in all (e.g. 1600x1000), got '%1'")
                           .arg(parser.value(sizeOpt))};
        r.size = QSize(w, h);
    }
    if (parser.isSet(dpiOpt)) {
        bool ok = false;
        const int dpi = parser.value(dpiOpt).toInt(&ok);
        if (!ok || dpi < 24 || dpi > 2400)
            throw Fail{QStringLiteral("--dpi expects a whole number from 24 to 2400, got '%1'")
                           .arg(parser.value(dpiOpt))};
        r.dpi = dpi;
    }
}

double finiteNumber(const QCommandLineParser& parser, const QCommandLineOption& o, const QString& expected) {
    bool ok = false;
    const double value = parser.value(o).toDouble(&ok);
    if (!ok || !std::isfinite(value))
        throw Fail{QStringLiteral("--%1 expects %2, got '%3'").arg(o.names().first(), expected, parser.value(o))};
    return value;
}

ExplorerOptions parseAnimation(const QCommandLineParser& parser, const QCommandLineOption& animationOpt,
                               const QCommandLineOption& viewOpt, const QCommandLineOption& sizeOpt,
                               const QCommandLineOption& dpiOpt, const QCommandLineOption& fpsOpt,
                               const QCommandLineOption& speedOpt, const QCommandLineOption& durationOpt,
                               ExplorerOptions r) {
    r.mode = ExplorerOptions::Mode::ExportAnimation;
    r.exportFile = parser.value(animationOpt);
    QString problem;
    if (!ui::checkAnimationTarget(r.exportFile, &problem)) throw Fail{QStringLiteral("--export-animation: ") + problem};
    if (!parser.isSet(viewOpt))
        throw Fail{QStringLiteral("--export-animation needs --view NAME (one of %1, or two joined by +)")
                       .arg(ui::viewNames().join(QStringLiteral(", ")))};
    r.view = parser.value(viewOpt);
    r.animationViews = ui::animationViewNames(r.view, &problem);
    if (r.animationViews.isEmpty()) throw Fail{problem};
    ui::AnimationSettings s;
    r.size = s.size;
    parseSizeAndDpi(parser, sizeOpt, dpiOpt, r);
    if (parser.isSet(fpsOpt)) {
        bool ok = false;
        r.fps = parser.value(fpsOpt).toInt(&ok);
        if (!ok || r.fps <= 0 || r.fps > ui::AnimationSettings::maxFps)
            throw Fail{QStringLiteral("--fps expects a whole number from 1 to %1, got '%2'")
                           .arg(ui::AnimationSettings::maxFps)
                           .arg(parser.value(fpsOpt))};
    }
    if (parser.isSet(speedOpt)) r.speed = finiteNumber(parser, speedOpt, QStringLiteral("a number from 0.1 to 10"));
    if (parser.isSet(durationOpt))
        r.duration = finiteNumber(parser, durationOpt, QStringLiteral("a positive number of seconds"));
    s.fps = r.fps;
    s.speed = r.speed;
    s.duration = r.duration;
    s.size = r.size;
    s.dpi = r.dpi;
    if (const QString bad = ui::checkAnimationSettings(s); !bad.isEmpty()) throw Fail{bad};
    return r;
}

}  // namespace

std::optional<ExplorerOptions> parseExplorerOptions(const QStringList& arguments, QString* error) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Explore how friction models make a PID-controlled servo settle or hunt in a limit cycle."));
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help and exit."));
    const QCommandLineOption version(QStringLiteral("version"), QStringLiteral("Show the version."));
    parser.addOption(help);
    parser.addOption(version);

    auto valueOption = [&parser](const QString& name, const QString& description,
                                 const QString& valueName) {
        QCommandLineOption o(name, description, valueName);
        parser.addOption(o);
        return o;
    };
    const auto exportOpt = valueOption(QStringLiteral("export"),
                                       QStringLiteral("Render one view headless to FILE (.png, .svg, .pdf) and exit."),
                                       QStringLiteral("FILE"));
    const auto animationOpt = valueOption(
        QStringLiteral("export-animation"),
        QStringLiteral("Render an animation headless: an animated GIF (FILE.gif) or numbered PNG frames "
                       "(a FOLDER, created), and exit."),
        QStringLiteral("FILE"));
    const auto fpsOpt = valueOption(QStringLiteral("fps"),
                                    QStringLiteral("Animation frames per second, 1 to 50 (default 15)."),
                                    QStringLiteral("N"));
    const auto speedOpt = valueOption(QStringLiteral("speed"),
                                      QStringLiteral("Animation speed, 0.1 to 10 times real time (default 1)."),
                                      QStringLiteral("S"));
    const auto durationOpt = valueOption(
        QStringLiteral("duration"),
        QStringLiteral("Animation length in seconds (default: the whole run at that speed, at most 30 s)."),
        QStringLiteral("T"));
    const auto viewOpt = valueOption(QStringLiteral("view"),
                                     QStringLiteral("The view to export (see --list-views); for an animation also "
                                                    "two or three joined by +, e.g. mechanism+phase-xv."),
                                     QStringLiteral("NAME"));
    const auto sizeOpt = valueOption(QStringLiteral("size"), QStringLiteral("Export size in pixels (default 1600x1000)."),
                                     QStringLiteral("WxH"));
    const auto dpiOpt = valueOption(QStringLiteral("dpi"), QStringLiteral("Export resolution (default 96)."),
                                    QStringLiteral("N"));
    const auto figuresOpt = valueOption(
        QStringLiteral("export-figures"),
        QStringLiteral("Write the paper's figures (Figs. 1\u20139, each with a caption NAME.txt) and tables.md "
                       "into DIR (created if missing) and exit."),
        QStringLiteral("DIR"));
    const auto formatOpt = valueOption(QStringLiteral("format"),
                                       QStringLiteral("Formats of --export-figures, comma-separated (default png)."),
                                       QStringLiteral("png,svg,pdf"));
    const auto sessionOpt = valueOption(
        QStringLiteral("session"),
        QStringLiteral("Open the session FILE (instead of --preset and model options), in the window or "
                       "for --export."),
        QStringLiteral("FILE"));
    const auto saveSessionOpt = valueOption(
        QStringLiteral("save-session"),
        QStringLiteral("Write --preset and the model options as a session FILE (- for standard output), headless, and exit."),
        QStringLiteral("FILE"));
    const QCommandLineOption listPresets(QStringLiteral("list-presets"), QStringLiteral("Print the preset names."));
    const QCommandLineOption listViews(QStringLiteral("list-views"), QStringLiteral("Print the view names."));
    parser.addOption(listPresets);
    parser.addOption(listViews);
    // The model options and --ic, --t-end: the same as stickslip's, from the parameter table.
    std::vector<std::string> modelOptions;
    for (const auto* specs : {&cli::modelOptionSpecs(), &cli::runOptionSpecs()})
        for (const cli::ModelOptionSpec& spec : *specs) {
            valueOption(QString::fromStdString(spec.name), QString::fromStdString(spec.help) + QLatin1Char('.'),
                        QString::fromStdString(spec.valueName));
            modelOptions.push_back(spec.name);
        }
    const QCommandLineOption presentationOpt(
        QStringLiteral("presentation"),
        QStringLiteral("Open in the presentation layout: the phase plane and the iteration map large "
                       "(F5 in the window); with --export or --export-figures, text and lines at "
                       "projector size."));
    parser.addOption(presentationOpt);
    const auto themeOpt = valueOption(
        QStringLiteral("theme"),
        QStringLiteral("Colours and lines: light (default), dark or projector (high contrast, thick lines); "
                       "for the window and every export."),
        QStringLiteral("light|dark|projector"));
    QCommandLineOption presentationModeOpt(QStringLiteral("presentation-mode"),
                                           QStringLiteral("Open the window in presentation mode."));
    presentationModeOpt.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(presentationModeOpt);
    QCommandLineOption screenshotOpt(QStringLiteral("screenshot"),
                                     QStringLiteral("Grab the window to FILE after the first scene, then quit."),
                                     QStringLiteral("FILE"));
    screenshotOpt.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(screenshotOpt);
    // Qt's own options, consumed by QApplication later.
    QCommandLineOption platformOpt(QStringLiteral("platform"), QStringLiteral("Qt platform plugin."),
                                   QStringLiteral("NAME"));
    platformOpt.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(platformOpt);
    QCommandLineOption displayOpt(QStringLiteral("display"), QString(), QStringLiteral("X"));
    displayOpt.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(displayOpt);
    for (const QString& qtOption : {QStringLiteral("style"), QStringLiteral("geometry"),
                                    QStringLiteral("platformtheme")}) {
        QCommandLineOption o(qtOption, QString(), QStringLiteral("X"));
        o.setFlags(QCommandLineOption::HiddenFromHelp);
        parser.addOption(o);
    }

    ExplorerOptions r;
    try {
        if (!parser.parse(arguments)) throw Fail{parser.errorText()};
        if (!parser.positionalArguments().isEmpty())
            throw Fail{QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first())};
        // Parsed before any QCoreApplication exists, so Qt cannot know the program's name.
        r.helpText = parser.helpText().replace(QStringLiteral("<executable_name>"),
                                               QStringLiteral("stickslip-explorer"));
        if (parser.isSet(help)) {
            r.mode = ExplorerOptions::Mode::Help;
            return r;
        }
        if (parser.isSet(version)) {
            r.mode = ExplorerOptions::Mode::Version;
            return r;
        }
        // Options given twice are a mistake worth saying (QCommandLineParser keeps the last).
        for (const QString& name : parser.optionNames())
            if (parser.optionNames().count(name) > 1)
                throw Fail{QStringLiteral("--%1 given more than once").arg(name)};

        const int modes = int(parser.isSet(exportOpt)) + int(parser.isSet(animationOpt)) +
                          int(parser.isSet(listPresets)) + int(parser.isSet(listViews)) +
                          int(parser.isSet(figuresOpt)) + int(parser.isSet(saveSessionOpt));
        if (modes > 1)
            throw Fail{QStringLiteral("--export, --export-animation, --export-figures, --save-session, "
                                      "--list-presets and --list-views exclude each other")};
        if (parser.isSet(formatOpt) && !parser.isSet(figuresOpt))
            throw Fail{QStringLiteral("--format only applies with --export-figures")};
        r.platformGiven = parser.isSet(platformOpt);
        if (r.platformGiven) r.platform = parser.value(platformOpt);
        if (parser.isSet(displayOpt)) r.display = parser.value(displayOpt);
        if (parser.isSet(themeOpt)) {
            r.theme = ui::themeFromKey(parser.value(themeOpt));
            if (!r.theme)
                throw Fail{QStringLiteral("unknown --theme '%1' (expected light, dark or projector)")
                               .arg(parser.value(themeOpt))};
        }
        if (parser.isSet(listPresets)) {
            r.mode = ExplorerOptions::Mode::ListPresets;
            return r;
        }
        if (parser.isSet(listViews)) {
            r.mode = ExplorerOptions::Mode::ListViews;
            return r;
        }

        if (parser.isSet(sessionOpt)) {
            if (parser.isSet(saveSessionOpt) || parser.isSet(figuresOpt))
                throw Fail{QStringLiteral("--session applies to the window and --export only")};
            for (const std::string& name : modelOptions)
                if (parser.isSet(QString::fromStdString(name)))
                    throw Fail{QStringLiteral("--session and --%1 exclude each other (the session holds the model)")
                                   .arg(QString::fromStdString(name))};
            r.sessionFile = parser.value(sessionOpt);
            const QFileInfo info(r.sessionFile);
            if (!info.exists()) throw Fail{QStringLiteral("--session: no file '%1'").arg(r.sessionFile)};
            if (!info.isFile()) throw Fail{QStringLiteral("--session: '%1' is not a file").arg(r.sessionFile)};
        }
        if (parser.isSet(saveSessionOpt)) {
            r.saveSessionFile = parser.value(saveSessionOpt);
            const QFileInfo info(r.saveSessionFile);
            if (r.saveSessionFile.isEmpty()) throw Fail{QStringLiteral("--save-session needs a file name")};
            // "-" is standard output: no folder to check.
            if (r.saveSessionFile != QLatin1String("-")) {
                if (info.isDir())
                    throw Fail{QStringLiteral("--save-session: '%1' is a directory").arg(r.saveSessionFile)};
                const QFileInfo dir(info.absolutePath());
                if (!dir.isDir())
                    throw Fail{QStringLiteral("--save-session: directory '%1' does not exist").arg(info.path())};
                if (!dir.isWritable())
                    throw Fail{QStringLiteral("--save-session: directory '%1' is not writable").arg(info.path())};
            }
        }

        // The model: --preset (Table 2 when none) first, then the explicit options, read by the
        // parser stickslip uses.
        std::vector<cli::Option> given{{"preset", "table2"}};
        for (const std::string& name : modelOptions) {
            const QString option = QString::fromStdString(name);
            if (!parser.isSet(option)) continue;
            if (name == "preset") given.front().value = parser.value(option).toStdString();
            else given.push_back({name, parser.value(option).toStdString()});
        }
        try {
            const cli::ModelSetup setup = cli::readModelOptions(given);
            cli::requireValid(setup.parameters, setup.simulation);
            r.preset = qs(setup.preset->name);
            r.parameters = setup.parameters;
            r.simulation = setup.simulation;
            if (setup.initialState) r.initialState = *setup.initialState;
        } catch (const cli::UsageError& e) {
            throw Fail{QString::fromUtf8(e.what())};
        }

        if (!r.saveSessionFile.isEmpty()) {
            for (const QCommandLineOption* o : std::initializer_list<const QCommandLineOption*>{&viewOpt, &sizeOpt, &dpiOpt, &presentationOpt, &screenshotOpt, &themeOpt})
                if (parser.isSet(*o))
                    throw Fail{QStringLiteral("--%1 does not apply with --save-session").arg(o->names().first())};
            r.mode = ExplorerOptions::Mode::SaveSession;
            return r;
        }
        if (parser.isSet(screenshotOpt)) r.screenshot = parser.value(screenshotOpt);
        r.presentation = parser.isSet(presentationOpt);
        r.presentationMode = parser.isSet(presentationModeOpt);

        const bool animating = parser.isSet(animationOpt);
        const bool exporting = parser.isSet(exportOpt) || animating;
        const bool figures = parser.isSet(figuresOpt);
        for (const auto* o : {&sizeOpt, &dpiOpt})
            if (!exporting && !figures && parser.isSet(*o))
                throw Fail{QStringLiteral("--%1 only applies with --export").arg(o->names().first())};
        if (!exporting && parser.isSet(viewOpt)) throw Fail{QStringLiteral("--view only applies with --export")};
        for (const auto* o : {&fpsOpt, &speedOpt, &durationOpt})
            if (!animating && parser.isSet(*o))
                throw Fail{QStringLiteral("--%1 only applies with --export-animation").arg(o->names().first())};
        if (!exporting && !figures) return r;
        if (animating) {
            ExplorerOptions a = parseAnimation(parser, animationOpt, viewOpt, sizeOpt, dpiOpt, fpsOpt, speedOpt,
                                               durationOpt, std::move(r));
            // Slides: the same pixels, text and lines at the projector's scale.
            if (a.presentation) a.dpi = int(std::lround(a.dpi * ui::style::presentationScale));
            return a;
        }

        if (figures) {
            r.mode = ExplorerOptions::Mode::ExportFigures;
            r.size = QSize(1200, 900);
            r.figuresDir = parser.value(figuresOpt);
            if (r.figuresDir.isEmpty()) throw Fail{QStringLiteral("--export-figures needs a folder name")};
            // Whether it can be created and written is tried before anything is computed (main).
            const QFileInfo at(r.figuresDir);
            if (at.exists() && !at.isDir())
                throw Fail{QStringLiteral("--export-figures: '%1' is not a folder").arg(r.figuresDir)};
            if (parser.isSet(formatOpt)) {
                r.figureFormats.clear();
                for (const QString& f : parser.value(formatOpt).split(QLatin1Char(','))) {
                    const QString format = f.trimmed().toLower();
                    if (!ui::supportedExportSuffixes().contains(format))
                        throw Fail{QStringLiteral("--format: unknown format '%1' (expected png, svg or pdf, "
                                                  "comma-separated)").arg(f.trimmed())};
                    if (!r.figureFormats.contains(format)) r.figureFormats << format;
                }
            }
        } else {
            r.mode = ExplorerOptions::Mode::Export;
            r.exportFile = parser.value(exportOpt);
            if (r.exportFile.isEmpty()) throw Fail{QStringLiteral("--export needs a file name")};
            const QFileInfo info(r.exportFile);
            const QString suffix = info.suffix().toLower();
            if (!ui::supportedExportSuffixes().contains(suffix))
                throw Fail{QStringLiteral("--export: unsupported file type '%1' (expected .png, .svg or .pdf)")
                               .arg(info.suffix().isEmpty() ? info.fileName() : QStringLiteral(".") + info.suffix())};
            const QFileInfo dir(info.absolutePath());
            if (!dir.isDir()) throw Fail{QStringLiteral("--export: directory '%1' does not exist").arg(info.path())};
            if (!dir.isWritable()) throw Fail{QStringLiteral("--export: directory '%1' is not writable").arg(info.path())};
            if (info.isDir()) throw Fail{QStringLiteral("--export: '%1' is a directory").arg(r.exportFile)};

            if (!parser.isSet(viewOpt))
                throw Fail{QStringLiteral("--export needs --view NAME (one of %1)").arg(ui::viewNames().join(QStringLiteral(", ")))};
            r.view = parser.value(viewOpt);
            if (!ui::viewNames().contains(r.view))
                throw Fail{QStringLiteral("unknown --view '%1' (expected one of %2)")
                               .arg(r.view, ui::viewNames().join(QStringLiteral(", ")))};
        }

        parseSizeAndDpi(parser, sizeOpt, dpiOpt, r);
        // Slides: the same pixels, text and lines at the projector's scale.
        if (r.presentation) r.dpi = int(std::lround(r.dpi * ui::style::presentationScale));
        return r;
    } catch (const Fail& f) {
        if (error) *error = f.message;
        return std::nullopt;
    }
}

}  // namespace stickslip::explorer

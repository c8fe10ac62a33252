#include "explorer_options.h"

#include "ui/export.h"
#include "ui/view.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>

#include <cmath>
#include <initializer_list>

namespace stickslip::explorer {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

struct Fail {
    QString message;
};

template <typename Enum>
QString choices(std::initializer_list<Enum> values) {
    QString text;
    int i = 0;
    for (Enum e : values) {
        if (i > 0) text += (i + 1 == int(values.size())) ? QStringLiteral(" or ") : QStringLiteral(", ");
        text += qs(name(e));
        ++i;
    }
    return text;
}

template <typename Enum, typename Parse>
Enum parseChoice(const QString& option, const QString& value, Parse parse,
                 std::initializer_list<Enum> values) {
    if (const std::optional<Enum> e = parse(value.toStdString())) return *e;
    throw Fail{QStringLiteral("unknown --%1 '%2' (expected %3)").arg(option, value, choices(values))};
}

double number(const QString& option, const QString& text) {
    bool ok = false;
    const double v = QLocale::c().toDouble(text, &ok);
    if (!ok || !std::isfinite(v) || text.trimmed() != text)
        throw Fail{QStringLiteral("--%1 expects a finite number, got '%2'").arg(option, text)};
    return v;
}

State state(const QString& option, const QString& text) {
    const QStringList parts = text.split(QLatin1Char(','));
    if (parts.size() == 3) {
        State z;
        bool good = true;
        for (int k = 0; k < 3 && good; ++k) {
            bool ok = false;
            z[k] = QLocale::c().toDouble(parts[k], &ok);
            good = ok && std::isfinite(z[k]);
        }
        if (good) return z;
    }
    throw Fail{QStringLiteral("--%1 expects three finite numbers Y,X,V (m\u00B7s, m, m/s), got '%2'")
                   .arg(option, text)};
}

// core's parameter names (Fk, Kp) -> the option that sets them (--fk, --kp).
[[noreturn]] void validationFailed(const ValidationError& e) {
    const QString parameter = QString::fromStdString(e.parameter);
    const QString message = QString::fromStdString(e.message);
    static const QStringList options{QStringLiteral("m"),  QStringLiteral("fs"), QStringLiteral("fk"),
                                     QStringLiteral("b"),  QStringLiteral("v0"), QStringLiteral("kp"),
                                     QStringLiteral("ki"), QStringLiteral("kd"), QStringLiteral("alpha"),
                                     QStringLiteral("step"), QStringLiteral("t-end"),
                                     QStringLiteral("integrator")};
    const QString option = parameter.toLower();
    if (options.contains(option) && option != parameter)
        throw Fail{QStringLiteral("--%1: %2").arg(option, message)};
    throw Fail{message};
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
    const auto viewOpt = valueOption(QStringLiteral("view"), QStringLiteral("The view to export (see --list-views)."),
                                     QStringLiteral("NAME"));
    const auto sizeOpt = valueOption(QStringLiteral("size"), QStringLiteral("Export size in pixels (default 1600x1000)."),
                                     QStringLiteral("WxH"));
    const auto dpiOpt = valueOption(QStringLiteral("dpi"), QStringLiteral("Export resolution (default 96)."),
                                    QStringLiteral("N"));
    const QCommandLineOption listPresets(QStringLiteral("list-presets"), QStringLiteral("Print the preset names."));
    const QCommandLineOption listViews(QStringLiteral("list-views"), QStringLiteral("Print the view names."));
    parser.addOption(listPresets);
    parser.addOption(listViews);
    const auto presetOpt = valueOption(QStringLiteral("preset"), QStringLiteral("Start from a preset (see --list-presets)."),
                                       QStringLiteral("NAME"));
    const auto modelOpt = valueOption(QStringLiteral("model"), QStringLiteral("Slip law: coulomb, stiction or exponential."),
                                      QStringLiteral("LAW"));
    const auto controlOpt = valueOption(QStringLiteral("control"), QStringLiteral("pid or pd."), QStringLiteral("C"));
    const auto formulationOpt = valueOption(QStringLiteral("formulation"), QStringLiteral("karnopp or ideal."),
                                            QStringLiteral("F"));
    const auto integratorOpt = valueOption(QStringLiteral("integrator"), QStringLiteral("auto, rk4, dopri5 or exact."),
                                           QStringLiteral("I"));
    const auto stepOpt = valueOption(QStringLiteral("step"), QStringLiteral("RK4 step / output spacing (s)."),
                                     QStringLiteral("H"));
    struct Numeric {
        QString option;
        double Parameters::*field;
        QString description;
    };
    const std::vector<Numeric> numerics{
        {QStringLiteral("m"), &Parameters::m, QStringLiteral("Mass (kg).")},
        {QStringLiteral("fs"), &Parameters::Fs, QStringLiteral("Static friction F_s (N).")},
        {QStringLiteral("fk"), &Parameters::Fk, QStringLiteral("Kinetic friction F_k (N).")},
        {QStringLiteral("b"), &Parameters::b, QStringLiteral("Viscous damping (N s/m).")},
        {QStringLiteral("v0"), &Parameters::v0, QStringLiteral("Exponential law's velocity constant (m/s).")},
        {QStringLiteral("kp"), &Parameters::Kp, QStringLiteral("Proportional gain (N/m).")},
        {QStringLiteral("ki"), &Parameters::Ki, QStringLiteral("Integral gain (N/(m s)).")},
        {QStringLiteral("kd"), &Parameters::Kd, QStringLiteral("Derivative gain (N s/m).")},
        {QStringLiteral("alpha"), &Parameters::alpha, QStringLiteral("Karnopp band half-width (m/s).")},
    };
    for (const Numeric& n : numerics) valueOption(n.option, n.description, QStringLiteral("X"));
    const auto icOpt = valueOption(QStringLiteral("ic"), QStringLiteral("Initial state y,x,v (m s, m, m/s)."),
                                   QStringLiteral("Y,X,V"));
    const auto tEndOpt = valueOption(QStringLiteral("t-end"), QStringLiteral("End time (s)."), QStringLiteral("T"));
    const QCommandLineOption presentationOpt(
        QStringLiteral("presentation"),
        QStringLiteral("Open in the presentation layout: the phase plane and the iteration map large "
                       "(F5 in the window)."));
    parser.addOption(presentationOpt);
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
        r.helpText = parser.helpText();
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

        const int modes = int(parser.isSet(exportOpt)) + int(parser.isSet(listPresets)) +
                          int(parser.isSet(listViews));
        if (modes > 1) throw Fail{QStringLiteral("--export, --list-presets and --list-views exclude each other")};
        r.platformGiven = parser.isSet(platformOpt);
        if (r.platformGiven) r.platform = parser.value(platformOpt);
        if (parser.isSet(displayOpt)) r.display = parser.value(displayOpt);
        if (parser.isSet(listPresets)) {
            r.mode = ExplorerOptions::Mode::ListPresets;
            return r;
        }
        if (parser.isSet(listViews)) {
            r.mode = ExplorerOptions::Mode::ListViews;
            return r;
        }

        // The model: --preset first, then explicit options.
        r.preset = QStringLiteral("table2");
        if (parser.isSet(presetOpt)) {
            r.preset = parser.value(presetOpt);
            if (!findPreset(r.preset.toStdString())) {
                QStringList names;
                for (const Preset& p : presets()) names << qs(p.name);
                throw Fail{QStringLiteral("unknown --preset '%1' (expected one of %2)")
                               .arg(r.preset, names.join(QStringLiteral(", ")))};
            }
        }
        if (const Preset* p = findPreset(r.preset.toStdString())) {
            r.parameters = p->parameters;
            r.simulation = p->simulation;
            r.initialState = p->initialState;
        } else {
            r.preset.clear();
        }
        if (parser.isSet(modelOpt))
            r.parameters.law = parseChoice(QStringLiteral("model"), parser.value(modelOpt), parseSlipLaw,
                                           {SlipLaw::Coulomb, SlipLaw::Stiction, SlipLaw::Exponential});
        if (parser.isSet(controlOpt))
            r.parameters.control = parseChoice(QStringLiteral("control"), parser.value(controlOpt),
                                               parseControl, {Control::PID, Control::PD});
        if (parser.isSet(formulationOpt))
            r.parameters.formulation =
                parseChoice(QStringLiteral("formulation"), parser.value(formulationOpt), parseFormulation,
                            {Formulation::KarnoppBand, Formulation::Ideal});
        if (parser.isSet(integratorOpt))
            r.simulation.integrator =
                parseChoice(QStringLiteral("integrator"), parser.value(integratorOpt), parseIntegrator,
                            {Integrator::RK4, Integrator::DormandPrince, Integrator::Exact,
                             Integrator::Automatic});
        if (parser.isSet(stepOpt)) r.simulation.step = number(QStringLiteral("step"), parser.value(stepOpt));
        for (const Numeric& n : numerics)
            if (parser.isSet(n.option)) r.parameters.*(n.field) = number(n.option, parser.value(n.option));
        if (parser.isSet(icOpt)) r.initialState = state(QStringLiteral("ic"), parser.value(icOpt));
        if (parser.isSet(tEndOpt)) r.simulation.tEnd = number(QStringLiteral("t-end"), parser.value(tEndOpt));
        if (auto e = validate(r.parameters)) validationFailed(*e);
        if (auto e = validate(r.parameters, r.simulation)) validationFailed(*e);

        if (parser.isSet(screenshotOpt)) r.screenshot = parser.value(screenshotOpt);
        r.presentation = parser.isSet(presentationOpt);

        const bool exporting = parser.isSet(exportOpt);
        if (exporting && r.presentation)
            throw Fail{QStringLiteral("--presentation only applies to the window, not with --export")};
        for (const auto* o : {&viewOpt, &sizeOpt, &dpiOpt})
            if (!exporting && parser.isSet(*o))
                throw Fail{QStringLiteral("--%1 only applies with --export").arg(o->names().first())};
        if (!exporting) return r;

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

        if (parser.isSet(sizeOpt)) {
            static const QRegularExpression re(QStringLiteral("^([0-9]{1,5})x([0-9]{1,5})$"));
            const QRegularExpressionMatch m = re.match(parser.value(sizeOpt));
            const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
            const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
            if (!m.hasMatch() || w < 16 || h < 16 || w > 16000 || h > 16000 || double(w) * h > 1e8)
                throw Fail{QStringLiteral("--size expects WxH in pixels, each 16..16000 (e.g. 1600x1000), got '%1'")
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
        return r;
    } catch (const Fail& f) {
        if (error) *error = f.message;
        return std::nullopt;
    }
}

}  // namespace stickslip::explorer

// The command line of stickslip-explorer: parsed with QCommandLineParser before any QApplication
// exists (so that headless runs can pick the offscreen platform first); the model options are
// read by the parser stickslip uses (app/common/model_options.h), so a bad value gets the same
// message from both programs.
//
//   stickslip-explorer [--preset NAME] [--presentation] [model options]     the window
//   stickslip-explorer --export FILE --view NAME [--preset NAME] [--size WxH] [--dpi N]
//                      [model options]                                      one view, headless
//   stickslip-explorer --export-animation FILE.gif|FOLDER --view NAME[+NAME] [--fps N] [--speed S]
//                      [--duration T] [--size WxH] [--dpi N] [model options]
//                                                                           an animation, headless
//   stickslip-explorer --export-figures DIR [--format png,svg,pdf] [--size WxH] [--dpi N]
//                                                                           the paper's figures
//   stickslip-explorer --save-session FILE [--preset NAME] [model options]  a session, headless
//   --session FILE opens a session (instead of --preset and model options) in the window or for
//   --export.
//   stickslip-explorer --list-presets | --list-views
//   --theme light|dark|projector applies to the window and to every export.
//
// Model options, exactly as the stickslip command line: --model coulomb|stiction|exponential
// --control pid|pd --formulation karnopp|ideal --integrator auto|rk4|dopri5|exact --step H --m
// --fs --fk --b --v0 --kp --ki --kd --alpha, plus --ic Y,X,V and --t-end T. --preset is applied
// first, then the explicit options.
#pragma once

#include "core/parameters.h"
#include "core/presets.h"
#include "ui/style/theme.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <limits>
#include <optional>

namespace stickslip::explorer {

struct ExplorerOptions {
    enum class Mode { Window, Export, ExportAnimation, ExportFigures, SaveSession, ListPresets, ListViews, Help, Version };
    Mode mode = Mode::Window;

    QString preset;  // empty: Table 2 ("table2")
    Parameters parameters;
    SimulationOptions simulation;
    State initialState = State(0.0, 0.2, 0.0);

    QString exportFile;
    QString view;
    QSize size = QSize(1600, 1000);
    int dpi = 96;

    QString sessionFile;         // --session FILE: the model from a session (window, --export)
    QString saveSessionFile;     // --save-session FILE: the model options written as a session
    QString figuresDir;          // --export-figures DIR
    QStringList figureFormats = {QStringLiteral("png")};  // --format png,svg,pdf
    // --export-animation (ui/output/animation.h): the views of --view joined by '+', frames per second,
    // run seconds per animation second, the animation's length (NaN: the rest of the run).
    QStringList animationViews;
    int fps = 15;
    double speed = 1.0;
    double duration = std::numeric_limits<double>::quiet_NaN();

    std::optional<ui::ThemeName> theme;  // --theme light|dark|projector (window: else the saved one)
    bool presentation = false;   // --presentation: open in the presentation layout
    bool presentationMode = false;  // hidden --presentation-mode: open in presentation mode
    QString screenshot;          // hidden: grab the window after the first scene, then quit
    bool platformGiven = false;  // -platform NAME on the command line
    QString platform;            // its NAME
    QString display;             // -display NAME (xcb: instead of $DISPLAY)
    QString helpText;
};

// Parses argv (argv[0] included). On bad input returns nullopt with *error set to one line without
// the program name ("unknown --model 'foo' (expected ...)").
std::optional<ExplorerOptions> parseExplorerOptions(const QStringList& arguments, QString* error);

}  // namespace stickslip::explorer

// The paper's figures rebuilt (stickslip-explorer --export-figures DIR): each figure is a name
// ("fig3-friction-laws"), a caption stating its parameters and a painting of the export path
// (ui/output/export.h), so a figure is written to PNG, SVG or PDF exactly as a view is.
//
//   fig1-mechanism         the mechanism view at one moment: block, target, u, F_d, F_s  (Fig. 1)
//   fig2-loop              the loop view: the PID block diagram with its signals' values (Fig. 2)
//   fig3-friction-laws     the three slip laws F_slip(v) of eq. (7) on one plot, ±F_s, the stick
//                          segment at v = 0 (eq. 4)                         (Fig. 3)
//   fig4-pd-portrait       several PD trajectories in (x, v) spiralling clockwise into E_PD (eq. 8)
//   fig5-sticking-band     the (y, x) plane: the band S, S_1, S_2 and E_PID (eqs. 9, 10)
//   fig6-pid-trajectory    the PID trajectory in (y, x, v), sticking on both sides of the origin
//   fig7-coulomb-maps      the iteration maps x_i → x_{i+1} of the three columns of Table 3,
//   fig8-stiction-maps     of Table 4,
//   fig9-exponential-maps  of Table 5, each with its quadratic fit and the diagonal
//   tables.md              Tables 1, 3, 4 and 5 recomputed beside the paper's values
#pragma once

#include "ui/output/export.h"

#include "core/paper_tables.h"

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

namespace stickslip::ui {

// The figure names in the paper's order (without tables.md).
QStringList paperFigureNames();

// What a figure shows: everything, or only its frame (title, axes, legend, grid) with the data
// left out, the reference a test compares a figure with.
enum class FigureContent { Full, FrameOnly };

// One figure, built (trajectories and maps computed) and ready to paint at any size.
class PaperFigure {
public:
    virtual ~PaperFigure() = default;
    virtual QString name() const = 0;
    // Plain text, several lines: what the figure shows and every parameter it was computed with.
    virtual QString caption() const = 0;
    virtual PaintFunction painting(FigureContent content = FigureContent::Full) const = 0;
};

// The maps of Tables 3-5 (Karnopp band, as the paper computed them), shared by figs. 7-9 and
// tables.md so each is computed once.
struct PaperFigureData {
    std::vector<RecomputedCase> cases;
};
PaperFigureData computePaperFigureData(const CancelToken& cancel = {});

// Builds the named figure (nullptr for an unknown name). `data` is used by figs. 7-9.
std::unique_ptr<PaperFigure> makePaperFigure(const QString& name, const PaperFigureData& data);

// Tables 1, 3, 4, 5 in Markdown: the paper's values beside the recomputed ones.
QString paperTablesMarkdown(const PaperFigureData& data);

// The default size of a figure export (pixels at 96 dpi).
inline QSize paperFigureSize() { return QSize(1200, 900); }

// Creates `dir` when missing and checks a file can be written in it (a probe file, removed), so
// that an unwritable folder is refused before anything is computed. False with *error set.
bool preparePaperFiguresDir(const QString& dir, QString* error);

// Writes every figure in every format ("png", "svg", "pdf") into `dir` (created if missing), a
// caption NAME.txt beside each and tables.md. On failure returns false with *error set to one
// sentence naming the file or folder; files already written stay. `written` gets the file names.
bool exportPaperFigures(const QString& dir, const QStringList& formats, QSize sizePx, int dpi,
                        QString* error, QStringList* written = nullptr);

}  // namespace stickslip::ui

// ui/render/rich_text_lite.h: parse the views' rich-text subset once, lay it out with QFontMetricsF.
#include "ui/render/rich_text_lite.h"

#include <qwt_text.h>

#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QHash>
#include <QMutex>
#include <QMutexLocker>
#include <QPaintDevice>
#include <QPainter>
#include <QRectF>
#include <QScreen>
#include <QTextDocument>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <list>
#include <optional>
#include <utility>
#include <vector>

namespace stickslip::ui {

namespace {

// ---------------------------------------------------------------------------------------------
// The parsed text: blocks of lines of styled runs, or tables of such cells.

struct RunStyle {
    bool bold = false;
    bool italic = false;
    int smaller = 0;  // nested <small>: each scales the font by 0.8 (Qt's font-size adjustment -1)
    int script = 0;   // -1 subscript, +1 superscript, 0 on the baseline
    QColor color;     // invalid: the painter's pen
};

struct Run {
    QString text;
    RunStyle style;
};

struct Line {
    std::vector<Run> runs;
};

// A paragraph: lines separated by <br>. align: 0 = from the render flags, else Qt::AlignLeft /
// Qt::AlignRight / Qt::AlignHCenter.
struct Paragraph {
    std::vector<Line> lines{Line{}};
    int align = 0;
};

struct Cell {
    Paragraph paragraph;
};

struct Table {
    double spacing = 2.0;  // Qt's defaults for an HTML table
    double padding = 0.0;
    std::vector<std::vector<Cell>> rows;
};

struct Block {
    Paragraph paragraph;
    std::shared_ptr<Table> table;  // set: this block is a table
};

struct Parsed {
    QString error;  // not empty: not in the subset, fall back
    std::vector<Block> blocks;
};

// Named entities the views' strings use, and a few more of the same kind.
const QHash<QString, QChar>& entityTable() {
    static const QHash<QString, QChar> table = {
        {QStringLiteral("nbsp"), QChar(0x00A0)},   {QStringLiteral("lt"), QChar('<')},
        {QStringLiteral("gt"), QChar('>')},        {QStringLiteral("amp"), QChar('&')},
        {QStringLiteral("quot"), QChar('"')},      {QStringLiteral("apos"), QChar('\'')},
        {QStringLiteral("minus"), QChar(0x2212)},  {QStringLiteral("alpha"), QChar(0x03B1)},
        {QStringLiteral("beta"), QChar(0x03B2)},   {QStringLiteral("gamma"), QChar(0x03B3)},
        {QStringLiteral("delta"), QChar(0x03B4)},  {QStringLiteral("Delta"), QChar(0x0394)},
        {QStringLiteral("epsilon"), QChar(0x03B5)}, {QStringLiteral("mu"), QChar(0x03BC)},
        {QStringLiteral("omega"), QChar(0x03C9)},  {QStringLiteral("pi"), QChar(0x03C0)},
        {QStringLiteral("sigma"), QChar(0x03C3)},  {QStringLiteral("tau"), QChar(0x03C4)},
        {QStringLiteral("rarr"), QChar(0x2192)},   {QStringLiteral("larr"), QChar(0x2190)},
        {QStringLiteral("times"), QChar(0x00D7)},  {QStringLiteral("plusmn"), QChar(0x00B1)},
        {QStringLiteral("middot"), QChar(0x00B7)}, {QStringLiteral("deg"), QChar(0x00B0)},
        {QStringLiteral("le"), QChar(0x2264)},     {QStringLiteral("ge"), QChar(0x2265)},
        {QStringLiteral("ndash"), QChar(0x2013)},  {QStringLiteral("mdash"), QChar(0x2014)},
        {QStringLiteral("hellip"), QChar(0x2026)}, {QStringLiteral("infin"), QChar(0x221E)},
    };
    return table;
}

bool isHtmlSpace(QChar c) {
    return c == QLatin1Char(' ') || c == QLatin1Char('\t') || c == QLatin1Char('\n') || c == QLatin1Char('\r') ||
           c == QLatin1Char('\f');
}

struct Tag {
    QString name;  // lower case, without the slash
    bool closing = false;
    bool selfClosing = false;
    std::vector<std::pair<QString, QString>> attributes;  // names lower case
};

// Parses the tag at text[pos] == '<'; returns the index after '>' or -1.
int parseTag(const QString& text, int pos, Tag& tag) {
    const int n = text.size();
    int i = pos + 1;
    if (i < n && text[i] == QLatin1Char('/')) {
        tag.closing = true;
        ++i;
    }
    const int nameStart = i;
    while (i < n && (text[i].isLetterOrNumber())) ++i;
    if (i == nameStart) return -1;
    tag.name = text.mid(nameStart, i - nameStart).toLower();
    for (;;) {
        while (i < n && isHtmlSpace(text[i])) ++i;
        if (i >= n) return -1;
        if (text[i] == QLatin1Char('>')) return i + 1;
        if (text[i] == QLatin1Char('/')) {
            tag.selfClosing = true;
            ++i;
            continue;
        }
        const int keyStart = i;
        while (i < n && !isHtmlSpace(text[i]) && text[i] != QLatin1Char('=') && text[i] != QLatin1Char('>') &&
               text[i] != QLatin1Char('/'))
            ++i;
        if (i == keyStart) return -1;
        QString key = text.mid(keyStart, i - keyStart).toLower();
        QString value;
        while (i < n && isHtmlSpace(text[i])) ++i;
        if (i < n && text[i] == QLatin1Char('=')) {
            ++i;
            while (i < n && isHtmlSpace(text[i])) ++i;
            if (i >= n) return -1;
            if (text[i] == QLatin1Char('"') || text[i] == QLatin1Char('\'')) {
                const QChar quote = text[i];
                const int end = text.indexOf(quote, i + 1);
                if (end < 0) return -1;
                value = text.mid(i + 1, end - i - 1);
                i = end + 1;
            } else {
                const int valueStart = i;
                while (i < n && !isHtmlSpace(text[i]) && text[i] != QLatin1Char('>')) ++i;
                value = text.mid(valueStart, i - valueStart);
            }
        }
        tag.attributes.emplace_back(std::move(key), std::move(value));
    }
}

// A CSS colour or font-weight declaration list ("color:#c00000; font-weight:bold").
bool applyStyle(const QString& css, RunStyle& style, QString& error) {
    for (const QString& declaration : css.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const int colon = declaration.indexOf(QLatin1Char(':'));
        if (colon < 0) {
            if (declaration.trimmed().isEmpty()) continue;
            error = QStringLiteral("style declaration '%1'").arg(declaration);
            return false;
        }
        const QString property = declaration.left(colon).trimmed().toLower();
        const QString value = declaration.mid(colon + 1).trimmed();
        if (property == QLatin1String("color")) {
            const QColor c = QColor::fromString(value);
            if (!c.isValid()) {
                error = QStringLiteral("colour '%1'").arg(value);
                return false;
            }
            style.color = c;
        } else if (property == QLatin1String("font-weight")) {
            const QString v = value.toLower();
            if (v == QLatin1String("bold") || v == QLatin1String("600") || v == QLatin1String("700") ||
                v == QLatin1String("800") || v == QLatin1String("900"))
                style.bold = true;
            else if (v == QLatin1String("normal") || v == QLatin1String("400"))
                style.bold = false;
            else {
                error = QStringLiteral("font-weight '%1'").arg(value);
                return false;
            }
        } else {
            error = QStringLiteral("style property '%1'").arg(property);
            return false;
        }
    }
    return true;
}

int parseAlign(const QString& value) {
    const QString v = value.toLower();
    if (v == QLatin1String("left")) return Qt::AlignLeft;
    if (v == QLatin1String("right")) return Qt::AlignRight;
    if (v == QLatin1String("center")) return Qt::AlignHCenter;
    return -1;
}

// The parser: a stack of inline styles, the current paragraph (top level or a table cell), HTML's
// white-space collapsing (runs of spaces become one; none at the start or end of a line).
class Parser {
public:
    Parsed parse(const QString& text) {
        blocks_.push_back(Block{});
        styles_.push_back(RunStyle{});
        const int n = text.size();
        int i = 0;
        while (i < n && out_.error.isEmpty()) {
            const QChar c = text[i];
            if (c == QLatin1Char('<')) {
                Tag tag;
                const int next = parseTag(text, i, tag);
                if (next < 0) return failed(QStringLiteral("malformed tag at %1").arg(i));
                handleTag(tag);
                i = next;
            } else if (c == QLatin1Char('&')) {
                const int semi = text.indexOf(QLatin1Char(';'), i);
                if (semi < 0 || semi - i > 12) return failed(QStringLiteral("bare '&' at %1").arg(i));
                const QString name = text.mid(i + 1, semi - i - 1);
                if (name.startsWith(QLatin1Char('#'))) {
                    bool ok = false;
                    const uint code = (name.size() > 1 && (name[1] == QLatin1Char('x') || name[1] == QLatin1Char('X')))
                                          ? name.mid(2).toUInt(&ok, 16)
                                          : name.mid(1).toUInt(&ok, 10);
                    if (!ok || code == 0 || code > 0x10FFFF) return failed(QStringLiteral("entity &%1;").arg(name));
                    const char32_t cp = code;
                    appendText(QString::fromUcs4(&cp, 1));
                } else {
                    const auto it = entityTable().constFind(name);
                    if (it == entityTable().constEnd()) return failed(QStringLiteral("entity &%1;").arg(name));
                    appendText(QString(*it));
                }
                i = semi + 1;
            } else {
                int j = i;
                while (j < n && text[j] != QLatin1Char('<') && text[j] != QLatin1Char('&')) ++j;
                appendText(text.mid(i, j - i));
                i = j;
            }
        }
        if (!out_.error.isEmpty()) return std::move(out_);
        if (table_) return failed(QStringLiteral("unclosed <table>"));
        if (tagStack_.size() > 0) return failed(QStringLiteral("unclosed <%1>").arg(tagStack_.back()));
        // A table cell's trailing space counts in its column's width (QTextDocument's table
        // layout measures cells with it); a paragraph's does not.
        for (Block& b : blocks_) trimParagraph(b.paragraph);
        // QTextDocument keeps an empty block before a table that opens the text and one after a
        // table that ends it; neither takes any height.
        if (blocks_.size() > 1 && !blocks_.back().table && isEmpty(blocks_.back().paragraph))
            blocks_.pop_back();
        if (blocks_.size() > 1 && !blocks_.front().table && isEmpty(blocks_.front().paragraph) &&
            blocks_[1].table)
            blocks_.erase(blocks_.begin());
        out_.blocks = std::move(blocks_);
        return std::move(out_);
    }

private:
    void fail(const QString& why) {
        if (out_.error.isEmpty()) out_.error = why;
    }
    Parsed failed(const QString& why) {
        fail(why);
        return std::move(out_);
    }

    static bool isEmpty(const Paragraph& p) {
        return p.lines.size() == 1 && p.lines.front().runs.empty();
    }

    Paragraph& paragraph() {
        if (table_) {
            if (!inCell_) {
                static Paragraph sink;
                return sink;
            }
            return table_->rows.back().back().paragraph;
        }
        return blocks_.back().paragraph;
    }

    void appendText(const QString& raw) {
        if (table_ && !inCell_) {
            // Text between cells: white space only (QTextDocument drops it).
            for (QChar c : raw)
                if (!isHtmlSpace(c)) {
                    fail(QStringLiteral("text outside a table cell"));
                    return;
                }
            return;
        }
        QString collapsed;
        collapsed.reserve(raw.size());
        Line& line = paragraph().lines.back();
        bool lastSpace = lastWasSpace(line);
        for (QChar c : raw) {
            if (isHtmlSpace(c)) {
                if (!lastSpace) collapsed += QLatin1Char(' ');
                lastSpace = true;
            } else {
                collapsed += c;
                lastSpace = false;
            }
        }
        if (collapsed.isEmpty()) return;
        const RunStyle& style = styles_.back();
        if (!line.runs.empty() && sameStyle(line.runs.back().style, style))
            line.runs.back().text += collapsed;
        else
            line.runs.push_back(Run{collapsed, style});
    }

    static bool lastWasSpace(const Line& line) {
        // At the start of a line a space is dropped, as after another space.
        for (auto it = line.runs.rbegin(); it != line.runs.rend(); ++it)
            if (!it->text.isEmpty()) return it->text.back() == QLatin1Char(' ');
        return true;
    }

    static bool sameStyle(const RunStyle& a, const RunStyle& b) {
        return a.bold == b.bold && a.italic == b.italic && a.smaller == b.smaller && a.script == b.script &&
               a.color == b.color;
    }

    // No spaces at the end of a line: they take no width in QTextDocument's top-level lines.
    static void trimParagraph(Paragraph& p) {
        for (Line& line : p.lines) {
            while (!line.runs.empty()) {
                QString& t = line.runs.back().text;
                while (!t.isEmpty() && t.back() == QLatin1Char(' ')) t.chop(1);
                if (!t.isEmpty()) break;
                line.runs.pop_back();
            }
        }
    }

    void handleTag(const Tag& tag) {
        const QString& name = tag.name;
        static const QStringList inlineTags = {QStringLiteral("b"),    QStringLiteral("i"),
                                               QStringLiteral("small"), QStringLiteral("sub"),
                                               QStringLiteral("sup"),  QStringLiteral("span"),
                                               QStringLiteral("font"), QStringLiteral("strong"),
                                               QStringLiteral("em")};
        if (name == QLatin1String("br")) {
            if (tag.closing || !tag.attributes.empty()) {
                fail(QStringLiteral("<br> with attributes"));
                return;
            }
            if (table_ && !inCell_) {
                fail(QStringLiteral("<br> outside a table cell"));
                return;
            }
            if (!table_ && blocks_.size() > 1 && blocks_[blocks_.size() - 2].table && isEmpty(paragraph())) {
                // QTextDocument's line right after a table starts differently: its business.
                fail(QStringLiteral("<br> right after a table"));
                return;
            }
            paragraph().lines.push_back(Line{});
            return;
        }
        if (inlineTags.contains(name)) {
            if (tag.closing) {
                if (tagStack_.empty() || tagStack_.back() != name) {
                    fail(QStringLiteral("</%1> does not close the open tag").arg(name));
                    return;
                }
                tagStack_.pop_back();
                styles_.pop_back();
                return;
            }
            if (tag.selfClosing) {
                fail(QStringLiteral("self-closing <%1/>").arg(name));
                return;
            }
            if (table_ && !inCell_) {
                fail(QStringLiteral("<%1> outside a table cell").arg(name));
                return;
            }
            RunStyle style = styles_.back();
            if (name == QLatin1String("b") || name == QLatin1String("strong")) style.bold = true;
            else if (name == QLatin1String("i") || name == QLatin1String("em")) style.italic = true;
            else if (name == QLatin1String("small")) ++style.smaller;
            else if (name == QLatin1String("sub")) style.script = -1;
            else if (name == QLatin1String("sup")) style.script = 1;
            for (const auto& [key, value] : tag.attributes) {
                QString error;
                if (key == QLatin1String("style") && name != QLatin1String("font")) {
                    if (!applyStyle(value, style, error)) {
                        fail(error);
                        return;
                    }
                } else if (key == QLatin1String("color") && name == QLatin1String("font")) {
                    const QColor c = QColor::fromString(value);
                    if (!c.isValid()) {
                        fail(QStringLiteral("colour '%1'").arg(value));
                        return;
                    }
                    style.color = c;
                } else {
                    fail(QStringLiteral("attribute %1 of <%2>").arg(key, name));
                    return;
                }
            }
            tagStack_.push_back(name);
            styles_.push_back(style);
            return;
        }
        if (name == QLatin1String("table")) {
            if (tag.closing) {
                if (!table_) {
                    fail(QStringLiteral("</table> without <table>"));
                    return;
                }
                // </table> closes an open cell and row, as in HTML.
                if (inCell_ && !closeCell()) return;
                inRow_ = false;
                blocks_.push_back(Block{});
                table_.reset();
                return;
            }
            if (table_ || !tagStack_.empty()) {
                fail(QStringLiteral("nested <table>"));
                return;
            }
            for (const Block& b : blocks_)
                if (b.table) {
                    // What QTextDocument puts between two tables is not modelled here.
                    fail(QStringLiteral("a second <table>"));
                    return;
                }
            auto table = std::make_shared<Table>();
            for (const auto& [key, value] : tag.attributes) {
                bool ok = false;
                const double v = value.toDouble(&ok);
                if (!ok || v < 0) {
                    fail(QStringLiteral("attribute %1='%2' of <table>").arg(key, value));
                    return;
                }
                if (key == QLatin1String("cellspacing")) table->spacing = v;
                else if (key == QLatin1String("cellpadding")) table->padding = v;
                else {
                    fail(QStringLiteral("attribute %1 of <table>").arg(key));
                    return;
                }
            }
            // Text before the table stays a block of its own; an empty one is dropped above.
            Block block;
            block.table = table;
            blocks_.push_back(block);
            table_ = table;
            return;
        }
        if (name == QLatin1String("tr")) {
            if (!table_ || !tag.attributes.empty()) {
                fail(QStringLiteral("<tr> outside a table or with attributes"));
                return;
            }
            if (inCell_ && !closeCell()) return;
            if (tag.closing) {
                inRow_ = false;
                return;
            }
            table_->rows.emplace_back();
            inRow_ = true;
            return;
        }
        if (name == QLatin1String("td") || name == QLatin1String("th")) {
            if (!table_) {
                fail(QStringLiteral("<%1> outside a table").arg(name));
                return;
            }
            if (inCell_ && !closeCell()) return;
            if (tag.closing) return;
            if (!inRow_) {
                table_->rows.emplace_back();
                inRow_ = true;
            }
            Cell cell;
            // A header cell: bold, centred unless told otherwise (Qt's defaults for <th>).
            const bool header = name == QLatin1String("th");
            cell.paragraph.align = header ? int(Qt::AlignHCenter) : 0;
            for (const auto& [key, value] : tag.attributes) {
                const int a = key == QLatin1String("align") ? parseAlign(value) : -1;
                if (a < 0) {
                    fail(QStringLiteral("attribute %1='%2' of <%3>").arg(key, value, name));
                    return;
                }
                cell.paragraph.align = a;
            }
            table_->rows.back().push_back(cell);
            inCell_ = true;
            RunStyle style;
            style.bold = header;
            styles_.push_back(style);
            cellStyleDepth_ = styles_.size();
            return;
        }
        fail(QStringLiteral("unknown tag <%1%2>").arg(tag.closing ? QStringLiteral("/") : QString(), name));
    }

    bool closeCell() {
        inCell_ = false;
        if (!tagStack_.empty()) {
            fail(QStringLiteral("<%1> open at the end of a cell").arg(tagStack_.back()));
            return false;
        }
        styles_.resize(cellStyleDepth_ - 1);
        return true;
    }

    Parsed out_;
    std::vector<Block> blocks_;
    std::vector<RunStyle> styles_;
    std::vector<QString> tagStack_;
    std::shared_ptr<Table> table_;
    bool inRow_ = false, inCell_ = false;
    std::size_t cellStyleDepth_ = 1;
};

// ---------------------------------------------------------------------------------------------
// The layout for one font: positioned runs and the lines they sit on.

struct PlacedRun {
    QString text;
    QFont font;
    QColor color;
    double x = 0.0;      // from the start of its line
    double shift = 0.0;  // below the line's baseline (negative: above)
};

struct PlacedLine {
    std::vector<PlacedRun> runs;
    double width = 0.0;     // natural width of the line
    double baseline = 0.0;  // from the top of the text
    // The box the line is aligned in: x and width (width < 0: the whole text's width, as a
    // top-level paragraph is aligned across the drawing rectangle).
    double boxX = 0.0, boxWidth = -1.0;
    int align = 0;  // 0: the render flags' alignment
};

struct Layout {
    QSizeF size;
    std::vector<PlacedLine> lines;
};

QFont runFont(const QFont& base, const RunStyle& s) {
    QFont f = base;
    if (s.bold) f.setWeight(QFont::Bold);
    if (s.italic) f.setItalic(true);
    if (s.smaller > 0) {
        double size = f.pointSizeF();
        for (int k = 0; k < s.smaller; ++k) size *= 0.8;
        f.setPointSizeF(size);
    }
    return f;
}

// Qt shrinks sub- and superscripts to two thirds of the point size (QTextEngine::font).
QFont scriptFont(const QFont& f) {
    QFont small = f;
    if (f.pointSize() != -1) small.setPointSize(f.pointSize() * 2 / 3);
    else small.setPixelSize(f.pixelSize() * 2 / 3);
    return small;
}

struct LineMetrics {
    double ascent = 0.0, descent = 0.0, width = 0.0;
};

// Lays out one paragraph's lines from y = top; returns the height taken.
double layoutParagraph(const Paragraph& p, const QFont& font, double top, double boxX, double boxWidth,
                       std::vector<PlacedLine>& out, double* widest) {
    double y = top;
    for (const Line& line : p.lines) {
        PlacedLine placed;
        placed.boxX = boxX;
        placed.boxWidth = boxWidth;
        placed.align = p.align;
        double ascent = 0.0, descent = 0.0, x = 0.0;
        if (line.runs.empty()) {
            const QFontMetricsF fm(font);
            ascent = fm.ascent();
            descent = fm.descent();
        }
        for (const Run& run : line.runs) {
            const QFont base = runFont(font, run.style);
            const QFontMetricsF fm(base);
            // The line box holds the full-size font, also around a sub- or superscript.
            ascent = std::max(ascent, fm.ascent());
            descent = std::max(descent, fm.descent());
            PlacedRun r;
            r.text = run.text;
            r.color = run.style.color;
            r.x = x;
            if (run.style.script != 0) {
                r.font = scriptFont(base);
                const QFontMetricsF sm(r.font);
                const double h = sm.ascent() + sm.descent();
                // QTextCharFormat's default baselines: a subscript 1/6 of its height lower, a
                // superscript 1/2 of it higher.
                r.shift = run.style.script < 0 ? h / 6.0 : -h / 2.0;
                x += sm.horizontalAdvance(run.text);
            } else {
                r.font = base;
                x += fm.horizontalAdvance(run.text);
            }
            placed.runs.push_back(std::move(r));
        }
        // As QTextLine's natural width: the last glyph's overhang past its advance counts ("r").
        if (!placed.runs.empty() && !placed.runs.back().text.isEmpty()) {
            const PlacedRun& last = placed.runs.back();
            x += std::max(0.0, -QFontMetricsF(last.font).rightBearing(last.text.back()));
        }
        placed.width = x;
        placed.baseline = y + ascent;
        // QTextDocument's lines are whole pixels high.
        y += std::ceil(ascent + descent);
        if (widest) *widest = std::max(*widest, x);
        out.push_back(std::move(placed));
    }
    return y - top;
}

double paragraphWidth(const Paragraph& p, const QFont& font) {
    std::vector<PlacedLine> scratch;
    double widest = 0.0;
    layoutParagraph(p, font, 0.0, 0.0, 0.0, scratch, &widest);
    return widest;
}

Layout layoutText(const Parsed& parsed, const QFont& font) {
    Layout layout;
    double y = 0.0, width = 0.0;
    for (const Block& block : parsed.blocks) {
        if (!block.table) {
            y += layoutParagraph(block.paragraph, font, y, 0.0, -1.0, layout.lines, &width);
            continue;
        }
        const Table& t = *block.table;
        std::size_t columns = 0;
        for (const auto& row : t.rows) columns = std::max(columns, row.size());
        // Columns as wide as their widest cell, padding on both sides, spacing around them.
        std::vector<double> columnWidth(columns, 0.0);
        for (const auto& row : t.rows)
            for (std::size_t c = 0; c < row.size(); ++c)
                columnWidth[c] = std::max(columnWidth[c],
                                         std::ceil(paragraphWidth(row[c].paragraph, font)) + 2 * t.padding);
        std::vector<double> columnX(columns, 0.0);
        double x = t.spacing;
        for (std::size_t c = 0; c < columns; ++c) {
            columnX[c] = x;
            x += columnWidth[c] + t.spacing;
        }
        const double tableWidth = columns ? x : 0.0;
        double rowTop = y + t.spacing;
        for (const auto& row : t.rows) {
            double rowHeight = 0.0;
            for (std::size_t c = 0; c < row.size(); ++c) {
                const double inner = columnWidth[c] - 2 * t.padding;
                rowHeight = std::max(rowHeight, layoutParagraph(row[c].paragraph, font, rowTop + t.padding,
                                                                columnX[c] + t.padding, inner, layout.lines,
                                                                nullptr) +
                                                    2 * t.padding);
            }
            rowTop += rowHeight + t.spacing;
        }
        y = t.rows.empty() ? y : rowTop;
        width = std::max(width, tableWidth);
    }
    layout.size = QSizeF(width, y);
    return layout;
}

double lineOffset(const PlacedLine& line, double pageWidth, int flags) {
    const double box = line.boxWidth < 0 ? pageWidth : line.boxWidth;
    int align = line.align;
    if (align == 0) align = flags & (Qt::AlignLeft | Qt::AlignRight | Qt::AlignHCenter);
    double dx = 0.0;
    if (align & Qt::AlignRight) dx = box - line.width;
    else if (align & Qt::AlignHCenter) dx = (box - line.width) / 2;
    return line.boxX + dx;
}

QSize screenResolution() {
    static QSize resolution;
    if (!resolution.isValid()) {
        if (const QScreen* screen = QGuiApplication::primaryScreen())
            resolution = QSize(qRound(screen->logicalDotsPerInchX()), qRound(screen->logicalDotsPerInchY()));
        else
            resolution = QSize(96, 96);
    }
    return resolution;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct RichTextLite::Impl {
    QwtRichTextEngine fallback;

    // Parsed texts, most recent first (the same text is measured and then drawn, often several
    // times per scene, and its neighbours change with every scene).
    static constexpr std::size_t parseCacheSize = 64;
    struct Entry {
        QString text;
        std::shared_ptr<const Parsed> parsed;
        // The layout for the last font it was laid out with. QFont's == ignores the resolution a
        // font was made for (QFont(font, device)), its metrics do not.
        QFont font;
        double fontHeight = 0.0;
        std::shared_ptr<const Layout> layout;
    };
    mutable QMutex mutex;
    mutable std::list<Entry> cache;
    std::atomic<bool> bypass{false};
    mutable Path lastPath = Path::Lite;
    mutable QString lastReason;

    // The layout of `text` for `font`, or nullptr when the text is not in the subset.
    std::shared_ptr<const Layout> layoutFor(const QString& text, const QFont& font) const {
        QMutexLocker lock(&mutex);
        auto it = std::find_if(cache.begin(), cache.end(), [&](const Entry& e) { return e.text == text; });
        if (it == cache.end()) {
            Entry e;
            e.text = text;
            e.parsed = std::make_shared<const Parsed>(Parser().parse(text));
            cache.push_front(std::move(e));
            if (cache.size() > parseCacheSize) cache.pop_back();
        } else if (it != cache.begin()) {
            cache.splice(cache.begin(), cache, it);
        }
        Entry& e = cache.front();
        if (bypass) {
            lastReason = QStringLiteral("bypassed");
            return nullptr;
        }
        if (!e.parsed->error.isEmpty()) {
            lastReason = e.parsed->error;
            return nullptr;
        }
        if (font.pointSizeF() <= 0) {
            lastReason = QStringLiteral("font sized in pixels");
            return nullptr;
        }
        const double fontHeight = QFontMetricsF(font).height();
        if (!e.layout || e.font != font || e.font.resolveMask() != font.resolveMask() || e.fontHeight != fontHeight) {
            e.font = font;
            e.fontHeight = fontHeight;
            e.layout = std::make_shared<const Layout>(layoutText(*e.parsed, font));
        }
        return e.layout;
    }

    static bool unsupportedFlags(int flags) { return (flags & Qt::AlignJustify) != 0; }
};

RichTextLite::RichTextLite() : d_(std::make_unique<Impl>()) {}
RichTextLite::~RichTextLite() = default;

const QwtTextEngine& RichTextLite::fallback() const { return d_->fallback; }

void RichTextLite::setBypass(bool on) { d_->bypass = on; }

RichTextLite::Path RichTextLite::lastPath() const {
    QMutexLocker lock(&d_->mutex);
    return d_->lastPath;
}

QString RichTextLite::lastFallbackReason() const {
    QMutexLocker lock(&d_->mutex);
    return d_->lastReason;
}

RichTextLite::Path RichTextLite::pathFor(const QString& text, const QFont& font, int flags) const {
    if (Impl::unsupportedFlags(flags)) return Path::Fallback;
    return d_->layoutFor(text, font) ? Path::Lite : Path::Fallback;
}

bool RichTextLite::mightRender(const QString& text) const { return Qt::mightBeRichText(text); }

void RichTextLite::textMargins(const QFont&, const QString&, double& left, double& right, double& top,
                               double& bottom) const {
    left = right = top = bottom = 0.0;  // as QwtRichTextEngine
}

QSizeF RichTextLite::textSize(const QFont& font, int flags, const QString& text) const {
    // Measured without wrapping (as QwtRichTextEngine::textSize), so only the flags matter.
    std::shared_ptr<const Layout> layout = Impl::unsupportedFlags(flags) ? nullptr : d_->layoutFor(text, font);
    {
        QMutexLocker lock(&d_->mutex);
        d_->lastPath = layout ? Path::Lite : Path::Fallback;
        if (Impl::unsupportedFlags(flags)) d_->lastReason = QStringLiteral("justified text");
    }
    if (!layout) return d_->fallback.textSize(font, flags, text);
    return layout->size;
}

double RichTextLite::heightForWidth(const QFont& font, int flags, const QString& text, double width) const {
    std::shared_ptr<const Layout> layout = Impl::unsupportedFlags(flags) ? nullptr : d_->layoutFor(text, font);
    // Wrapping to a width narrower than the text is QTextDocument's job.
    if (layout && (flags & Qt::TextWordWrap) && width < layout->size.width()) {
        QMutexLocker lock(&d_->mutex);
        d_->lastReason = QStringLiteral("word wrap at width %1 < %2").arg(width).arg(layout->size.width());
        layout.reset();
    }
    {
        QMutexLocker lock(&d_->mutex);
        d_->lastPath = layout ? Path::Lite : Path::Fallback;
    }
    if (!layout) return d_->fallback.heightForWidth(font, flags, text, width);
    return layout->size.height();
}

void RichTextLite::draw(QPainter* painter, const QRectF& rect, int flags, const QString& text) const {
    // As QwtPainter::drawSimpleRichText: a font in points on a device of another resolution than
    // the screen is drawn in screen metrics, scaled to the device.
    const QFont font = painter->font();
    std::shared_ptr<const Layout> layout = Impl::unsupportedFlags(flags) ? nullptr : d_->layoutFor(text, font);
    if (layout && (flags & Qt::TextWordWrap) && rect.width() < layout->size.width()) {
        QMutexLocker lock(&d_->mutex);
        d_->lastReason = QStringLiteral("word wrap at width %1 < %2").arg(rect.width()).arg(layout->size.width());
        layout.reset();
    }
    {
        QMutexLocker lock(&d_->mutex);
        d_->lastPath = layout ? Path::Lite : Path::Fallback;
    }
    if (!layout) {
        d_->fallback.draw(painter, rect, flags, text);
        return;
    }

    painter->save();
    QRectF r = rect;
    if (font.pixelSize() < 0) {
        const QSize res = screenResolution();
        const QPaintDevice* pd = painter->device();
        if (pd && (pd->logicalDpiX() != res.width() || pd->logicalDpiY() != res.height())) {
            QTransform transform;
            transform.scale(res.width() / qreal(pd->logicalDpiX()), res.height() / qreal(pd->logicalDpiY()));
            painter->setWorldTransform(transform, true);
            r = transform.inverted().mapRect(rect);
        }
    }
    double top = r.top();
    if (flags & Qt::AlignBottom) top += r.height() - layout->size.height();
    else if (flags & Qt::AlignVCenter) top += (r.height() - layout->size.height()) / 2;
    const QColor ink = painter->pen().color();
    for (const PlacedLine& line : layout->lines) {
        const double x0 = r.left() + lineOffset(line, r.width(), flags);
        for (const PlacedRun& run : line.runs) {
            painter->setFont(run.font);
            painter->setPen(run.color.isValid() ? run.color : ink);
            painter->drawText(QPointF(x0 + run.x, top + line.baseline + run.shift), run.text);
        }
    }
    painter->restore();
}

namespace {
RichTextLite* installed = nullptr;
}

void installRichTextLite() {
    if (installed) return;
    installed = new RichTextLite();  // owned by Qwt's engine table from here on
    QwtText::setTextEngine(QwtText::RichText, installed);
}

RichTextLite* installedRichTextLite() { return installed; }

}  // namespace stickslip::ui

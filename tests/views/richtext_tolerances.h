// Every tolerance of tst_richtextlite in one place.
#pragma once

namespace richtexttolerance {

// The lite engine's text size against QwtRichTextEngine's (QTextDocument's layout), per dimension,
// in pixels: both lay out with the same font metrics; the rest is QTextDocument's 1/64-pixel
// fixed-point arithmetic and its rounding of the document size.
constexpr double size = 1.0;
// Ink outside the measured box: anti-aliasing and glyphs that overhang their advance (italics).
constexpr int inkOutside = 2;
// Where the lite render's ink sits against QwtRichTextEngine's render of the same text (pixels).
constexpr int inkPosition = 2;
// A sub- or superscript's ink is at least this far below / above the full-size glyph's (pixels).
constexpr int scriptShift = 1;
// A whole view rendered with this engine against the same view rendered with QwtRichTextEngine:
// the fraction of pixels whose colour differs by more than pixelLevel in a channel.
constexpr double viewPixels = 0.001;
constexpr int pixelLevel = 64;
// A pixel counts as ink when its grey level is below this (white background, dark text).
constexpr int inkThreshold = 200;

}  // namespace richtexttolerance

// The explanation model of `grainproof analyze --explain` (lib/explain): an explanation is computed once into a
// Doc -- headings, paragraphs, numbered equations and tables whose pieces are Spans -- and rendered twice, as
// Markdown (render_markdown) or as a LaTeX document (render_latex, `--explain-format latex`). A Span carries its
// two spellings (prose, or math in a Markdown and a LaTeX notation); numbers are formatted once (num(), the
// exact field's canonical form) and appear with the same digits in both (LaTeX: 1.5e-05 is written
// 1.5\times 10^{-05}, the same digits). Equation numbers are the thesis' (Drummen 2006).
#pragma once

#include <string>
#include <vector>

#include "lib/math/vec.hpp"
#include "theory/exact/q23.hpp"

namespace grainproof::explain {

// One piece of inline text. math = false: prose (md = tex = the words; LaTeX escapes them); math = true: a
// formula, md in the plain notation of the Markdown explanations (d^{1-8}, Delta u), tex in LaTeX math.
struct Span {
  std::string md, tex;
  bool math = false;
};
using Line = std::vector<Span>;

Span text(const std::string& words);
Span math(const std::string& md, const std::string& tex);
Span math(const std::string& both);  // the same spelling in both (x_m, e_{ij})
Span number(double x);               // num(x): 12 significant digits, -0 printed as 0
Span exact(const ::grainproof::exact::Q23& x);
Span vec3(const math::Vec3<double>& v);  // (x, y, z)
Span vec2(const math::Vec3<double>& v);  // (x, y): the x-y components of a planar vector
Span exact_vec(const std::vector<::grainproof::exact::Q23>& v);
Line operator+(Line a, const Line& b);
Line operator+(Line a, const Span& b);
Line operator+(const Span& a, const Span& b);

struct Block {
  enum class Kind { heading, paragraph, equation, table, figure };
  Kind kind = Kind::paragraph;
  int level = 2;                        // heading: 2 (the explanation) or 3 (a step)
  Line line;                            // heading, paragraph, equation
  std::string equation;                 // equation: the thesis' number ("20"), empty: none
  std::vector<Line> header;             // table
  std::vector<std::vector<Line>> rows;  // table
  std::string file;                     // figure: the SVG's name as linked (LaTeX: the same name with .pdf)
};

class Doc {
 public:
  void heading(int level, Line line) { blocks.push_back({Block::Kind::heading, level, std::move(line), {}, {}, {}, {}}); }
  void paragraph(Line line) { blocks.push_back({Block::Kind::paragraph, 0, std::move(line), {}, {}, {}, {}}); }
  // A displayed formula with the thesis' equation number (Markdown: "formula   (eq. N)").
  void equation(Line line, std::string number) {
    blocks.push_back({Block::Kind::equation, 0, std::move(line), std::move(number), {}, {}, {}});
  }
  void table(std::vector<Line> header, std::vector<std::vector<Line>> rows) {
    blocks.push_back({Block::Kind::table, 0, {}, {}, std::move(header), std::move(rows), {}});
  }
  // A matrix as a table with row and column indices 1..dimension (3D: 3, 2D: the 2x2 block).
  void matrix(const math::Mat3<double>& m, int dimension = 3);
  void matrix(const math::Mat3<::grainproof::exact::Q23>& m, int dimension = 3);
  // A picture (Markdown: an image link to `svg`; LaTeX: \includegraphics of `svg` with .pdf for .svg) and its caption.
  void figure(std::string svg, Line caption) {
    Block b;
    b.kind = Block::Kind::figure;
    b.line = std::move(caption);
    b.file = std::move(svg);
    blocks.push_back(std::move(b));
  }
  void append(const Doc& other) { blocks.insert(blocks.end(), other.blocks.begin(), other.blocks.end()); }

  std::vector<Block> blocks;
};

enum class Format { markdown, latex };
// "markdown" | "latex"; throws std::invalid_argument naming --explain-format and the value.
Format parse_format(const std::string& text);

std::string render_markdown(const Doc& doc);
// A standalone LaTeX document (article, amsmath, booktabs, longtable; graphicx when it has a figure): headings as sections, math in math
// mode, tables as longtables (a whole-sum table runs over pages) with \toprule/\midrule/\bottomrule, equations numbered with \tag{N} as in
// the thesis.
std::string render_latex(const Doc& doc);
std::string render(const Doc& doc, Format format);
// The PDF beside a figure's SVG that the LaTeX document includes: FILE.svg -> FILE.pdf (other names: + ".pdf").
std::string figure_pdf_name(const std::string& svg);

// The LaTeX spelling of an exact number's canonical form ("5*sqrt(2)/12" -> "5\sqrt{2}/12").
std::string latex_exact(const std::string& canonical);
// The LaTeX spelling of a num() number ("1.5e-05" -> "1.5\times 10^{-05}").
std::string latex_number(const std::string& plain);

}  // namespace grainproof::explain

// The explanation model and its two renderers (explain_doc.hpp).
#include "lib/explain/explain_doc.hpp"

#include <fmt/format.h>

#include <regex>
#include <stdexcept>

namespace grainproof::explain {

namespace {

std::string plain_number(double x) { return fmt::format("{:.12g}", x == 0 ? 0.0 : x); }

std::string latex_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '_':
        out += "\\_";
        break;
      case '%':
        out += "\\%";
        break;
      case '&':
        out += "\\&";
        break;
      case '#':
        out += "\\#";
        break;
      case '$':
        out += "\\$";
        break;
      case '{':
        out += "\\{";
        break;
      case '}':
        out += "\\}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '|':
        out += "\\textbar{}";
        break;
      case '<':
        out += "\\textless{}";
        break;
      case '>':
        out += "\\textgreater{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string md_line(const Line& line) {
  std::string s;
  for (const auto& sp : line) s += sp.md;
  return s;
}

// Prose escaped, each math span in $...$ (adjacent math spans share one pair).
std::string tex_line(const Line& line) {
  std::string s;
  bool in_math = false;
  for (const auto& sp : line) {
    if (sp.math != in_math) s += "$", in_math = sp.math;
    s += sp.math ? sp.tex : latex_escape(sp.tex);
  }
  if (in_math) s += "$";
  return s;
}

// A displayed formula: every span in math mode, prose as \text{}.
std::string tex_math_line(const Line& line) {
  std::string s;
  for (const auto& sp : line) s += sp.math ? sp.tex : "\\text{" + latex_escape(sp.tex) + "}";
  return s;
}

}  // namespace

Span text(const std::string& words) { return {words, words, false}; }
Span math(const std::string& md, const std::string& tex) { return {md, tex, true}; }
Span math(const std::string& both) { return {both, both, true}; }
Span number(double x) {
  const std::string p = plain_number(x);
  return {p, latex_number(p), true};
}
Span exact(const ::grainproof::exact::Q23& x) {
  const std::string s = x.str();
  return {s, latex_exact(s), true};
}
Span vec3(const math::Vec3<double>& v) {
  const Span a = number(v[0]), b = number(v[1]), c = number(v[2]);
  return {"(" + a.md + ", " + b.md + ", " + c.md + ")", "(" + a.tex + ",\\ " + b.tex + ",\\ " + c.tex + ")", true};
}
Span vec2(const math::Vec3<double>& v) {
  const Span a = number(v[0]), b = number(v[1]);
  return {"(" + a.md + ", " + b.md + ")", "(" + a.tex + ",\\ " + b.tex + ")", true};
}
Span exact_vec(const std::vector<::grainproof::exact::Q23>& v) {
  Span s{"(", "(", true};
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Span e = exact(v[k]);
    s.md += (k ? ", " : "") + e.md;
    s.tex += (k ? ",\\ " : "") + e.tex;
  }
  s.md += ")";
  s.tex += ")";
  return s;
}
Line operator+(Line a, const Line& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
Line operator+(Line a, const Span& b) {
  a.push_back(b);
  return a;
}
Line operator+(const Span& a, const Span& b) { return Line{a, b}; }

namespace {
// The d x d table of a matrix, rows and columns numbered 1..d, each entry rendered by cell(i, j).
template <class Cell>
void matrix_table(Doc& doc, int dimension, const Cell& cell) {
  std::vector<Line> header{{text("")}};
  std::vector<std::vector<Line>> rows;
  const auto d = static_cast<std::size_t>(dimension);
  for (std::size_t j = 0; j < d; ++j) header.push_back({text(std::to_string(j + 1))});
  for (std::size_t i = 0; i < d; ++i) {
    std::vector<Line> row{{text(std::to_string(i + 1))}};
    for (std::size_t j = 0; j < d; ++j) row.push_back({cell(i, j)});
    rows.push_back(row);
  }
  doc.table(header, rows);
}
}  // namespace

void Doc::matrix(const math::Mat3<double>& m, int dimension) {
  matrix_table(*this, dimension, [&](std::size_t i, std::size_t j) { return number(m(i, j)); });
}

void Doc::matrix(const math::Mat3<::grainproof::exact::Q23>& m, int dimension) {
  matrix_table(*this, dimension, [&](std::size_t i, std::size_t j) { return exact(m(i, j)); });
}

Format parse_format(const std::string& t) {
  if (t == "markdown") return Format::markdown;
  if (t == "latex") return Format::latex;
  throw std::invalid_argument("--explain-format " + t + ": must be markdown or latex");
}

std::string latex_exact(const std::string& c) {
  static const std::regex root(R"(\*?sqrt\((\d+)\))");
  return std::regex_replace(c, root, "\\sqrt{$1}");
}

std::string latex_number(const std::string& p) {
  const auto e = p.find('e');
  if (e == std::string::npos) return p;
  return p.substr(0, e) + "\\times 10^{" + p.substr(e + 1) + "}";
}

std::string render_markdown(const Doc& doc) {
  std::string out;
  for (const auto& b : doc.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        out += std::string(static_cast<std::size_t>(b.level), '#') + " " + md_line(b.line) + "\n\n";
        break;
      case Block::Kind::paragraph:
        out += md_line(b.line) + "\n\n";
        break;
      case Block::Kind::equation:
        out += "    " + md_line(b.line) + (b.equation.empty() ? "" : "    (eq. " + b.equation + ")") + "\n\n";
        break;
      case Block::Kind::table: {
        std::string head = "|", rule = "|";
        const auto cell = [](const Line& c) { return md_line(c).empty() ? std::string(" |") : " " + md_line(c) + " |"; };
        for (const auto& h : b.header) head += cell(h), rule += "---|";
        out += head + "\n" + rule + "\n";
        for (const auto& r : b.rows) {
          std::string row = "|";
          for (const auto& c : r) row += cell(c);
          out += row + "\n";
        }
        out += "\n";
        break;
      }
      case Block::Kind::figure:
        out += "![figure](" + b.file + ")\n\n" + md_line(b.line) + "\n\n";  // the caption after the picture, as in LaTeX
        break;
    }
  }
  return out;
}

std::string render_latex(const Doc& doc) {
  bool figure = false;
  for (const auto& b : doc.blocks) figure = figure || b.kind == Block::Kind::figure;
  std::string out =
      "\\documentclass[10pt]{article}\n\\usepackage[a4paper,margin=15mm,landscape]{geometry}\n"
      "\\usepackage{amsmath}\n\\usepackage{booktabs}\n\\usepackage{longtable}\n" +
      std::string(figure ? "\\usepackage{graphicx}\n" : "") +
      "\\setlength{\\parindent}{0pt}\n\\setlength{\\parskip}{4pt}\n"
      "\\begin{document}\n\\small\n";
  for (const auto& b : doc.blocks) {
    switch (b.kind) {
      case Block::Kind::heading:
        out += (b.level <= 2 ? "\\section*{" : "\\subsection*{") + tex_line(b.line) + "}\n\n";
        break;
      case Block::Kind::paragraph:
        out += tex_line(b.line) + "\n\n";
        break;
      case Block::Kind::equation:
        out += "\\begin{equation*}\n" + tex_math_line(b.line) + (b.equation.empty() ? "" : "\\tag{" + b.equation + "}") +
               "\n\\end{equation*}\n\n";
        break;
      case Block::Kind::table: {
        out += "\\begin{longtable}{" + std::string(b.header.size(), 'l') + "}\n\\toprule\n";
        std::string head;
        for (std::size_t k = 0; k < b.header.size(); ++k) head += (k ? " & " : "") + tex_line(b.header[k]);
        out += head + " \\\\\n\\midrule\n\\endhead\n";
        for (const auto& r : b.rows) {
          std::string row;
          for (std::size_t k = 0; k < r.size(); ++k) row += (k ? " & " : "") + tex_line(r[k]);
          out += row + " \\\\\n";
        }
        out += "\\bottomrule\n\\end{longtable}\n\n";
        break;
      }
      case Block::Kind::figure:
        out += "\\begin{center}\n\\includegraphics[width=\\linewidth,height=\\textheight,keepaspectratio]{" + figure_pdf_name(b.file) +
               "}\n\\end{center}\n" + tex_line(b.line) + "\n\n";
        break;
    }
  }
  return out + "\\end{document}\n";
}

std::string figure_pdf_name(const std::string& svg) {
  if (svg.size() > 4 && svg.compare(svg.size() - 4, 4, ".svg") == 0) return svg.substr(0, svg.size() - 4) + ".pdf";
  return svg + ".pdf";
}

std::string render(const Doc& doc, Format f) { return f == Format::latex ? render_latex(doc) : render_markdown(doc); }

}  // namespace grainproof::explain
